"""The verification report: run the cases (cached), write HTML, Markdown, JSON and figures.

``index.html`` is self-contained (figures embedded as base64 PNG) so it opens offline. A case
that fails is shown red; a case that raises is reported with its message and the report
still completes.
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import json
import math
import platform
import sys
import tempfile
from collections.abc import Iterable, Sequence
from concurrent.futures import Executor
from importlib import metadata
from pathlib import Path

from pigfem.report.htmlpage import html_page
from pigfem.report.pages import markdown_page
from pigfem.verify.case import Case, CaseRun, Result
from pigfem.verify.discovery import discover, get_case, source_digest
from pigfem.verify.parallel import run_parallel

__all__ = [
    "case_cache_key",
    "environment",
    "read_cached_run",
    "run_cases",
    "write_cached_run",
    "write_report",
]

_VERSIONS = (
    "pigfem",
    "numpy",
    "scipy",
    "scikit-fem",
    "gmsh",
    "meshio",
    "matplotlib",
    "vtk",
    "pyvista",
    "fluids",
)


def case_cache_key(case: Case, level: str) -> str:
    """Hash of the case module's source, every pigfem source file and the level.

    Any change to the library or to the case reruns it; an unchanged case is read back.
    """
    h = hashlib.sha256(level.encode())
    h.update(source_digest().encode())
    mod = sys.modules.get(case.compute.__module__)
    if mod is not None and getattr(mod, "__file__", None):
        h.update(Path(mod.__file__).read_bytes())
    return h.hexdigest()[:16]


def run_cases(
    names: Sequence[str] | None = None,
    level: str = "quick",
    cache_dir: Path | None = None,
    progress: bool = True,
    workers: int | None = None,
) -> list[CaseRun]:
    """Run verification cases, reusing cached runs of unchanged cases.

    The cached runs are read first; the other cases run side by side in worker processes
    (:func:`pigfem.verify.parallel.run_parallel`), and each run is written to the cache as
    it arrives, so an interrupted report keeps what finished. The runs come back in the
    order of ``names`` with the same checks, verdicts and values as a serial run, except
    for run times and for round-off in the dense solves of the BEM cases (a worker runs one
    BLAS thread, and a threaded BLAS sums in another order; see
    :mod:`pigfem.verify.parallel`).

    Parameters
    ----------
    names : sequence of str, optional
        Case names; all discovered cases by default.
    level : {"quick", "full"}
        Verification level.
    cache_dir : pathlib.Path, optional
        Where cached runs live (``None`` disables the cache).
    progress : bool
        Show a progress bar on stderr (one step per finished case, the running cases
        beside it).
    workers : int, optional
        Worker processes (default ``os.cpu_count()``); 1 runs the cases in this process,
        one after the other.

    Returns
    -------
    list of CaseRun
        One run per name, in the order of ``names``.
    """
    cases = [get_case(n) for n in names] if names else list(discover().values())
    paths: dict[str, Path] = {}
    runs: dict[str, CaseRun] = {}
    if cache_dir is not None:
        for case in cases:
            key = case_cache_key(case, level)
            paths[case.name] = Path(cache_dir) / f"{case.name}-{level}-{key}.json"
            if case.name not in runs and paths[case.name].exists():
                cached = read_cached_run(paths[case.name], case.name, level)
                if cached is not None:
                    runs[case.name] = cached
    # a case named twice runs once: its runs would differ in run times only
    todo = list(dict.fromkeys(c.name for c in cases if c.name not in runs))
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(cases), desc=f"verify ({level})", unit="case", file=sys.stderr)
        bar.update(len(cases) - sum(1 for c in cases if c.name in todo))

    def arrived(run: CaseRun | None, running: list[str]) -> None:
        if run is not None:
            if cache_dir is not None and run.error is None:
                write_cached_run(paths[run.case], run)
        if bar is not None:
            # the names first, unrendered, so that the bar never shows a finished case
            bar.set_postfix_str(", ".join(running), refresh=run is None)
            if run is not None:
                bar.update(sum(1 for c in cases if c.name == run.case))

    hints = _expected_runtimes(cache_dir, todo, level)
    fresh = run_parallel(todo, level, workers, progress=arrived, expected_s=hints)
    runs.update(zip(todo, fresh, strict=True))
    if bar is not None:
        bar.close()
    return [runs[c.name] for c in cases]


def _expected_runtimes(
    cache_dir: Path | None, names: Sequence[str], level: str
) -> dict[str, float]:
    """Run time [s] of each case's newest cache entry, stale or not: a scheduling hint.

    An entry of an older library version no longer counts as a result, but its run time
    still tells which cases are slow, so that those start first.
    """
    if cache_dir is None:
        return {}
    out: dict[str, float] = {}
    for name in names:
        entries = sorted(Path(cache_dir).glob(f"{name}-{level}-*.json"), key=_mtime)
        for path in reversed(entries):
            try:
                t = float(json.loads(path.read_text())["run"]["runtime_s"])
            except (OSError, ValueError, KeyError, TypeError):
                continue  # a torn or foreign file is no hint
            if math.isfinite(t) and t >= 0:
                out[name] = t
                break
    return out


def _canonical(d) -> bytes:
    """The one byte form of a cached run that its digest is taken of."""
    return json.dumps(d, sort_keys=True, separators=(",", ":"), allow_nan=False).encode()


def write_cached_run(path: Path, run: CaseRun) -> None:
    """Write ``run`` to the report cache with the SHA-256 of its canonical JSON, atomically
    (a temporary file in the same folder, then ``os.replace``); a cache that cannot be
    written is skipped with a one-line warning (the report does not need it)."""
    import os
    import tempfile
    import warnings

    from pigfem.core.errors import CacheWarning

    d = run.to_dict()
    entry = {"digest": hashlib.sha256(_canonical(d)).hexdigest(), "run": d}
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "w") as fh:
                fh.write(json.dumps(entry, allow_nan=False))
            os.replace(tmp, path)
        finally:
            Path(tmp).unlink(missing_ok=True)
    except OSError as exc:
        warnings.warn(f"report cache {path.parent} not written: {exc}", CacheWarning, stacklevel=2)


def read_cached_run(path: Path, case: str, level: str) -> CaseRun | None:
    """The cached run in ``path``, or None (with a one-line warning) when the entry is
    damaged: unreadable, not of this case and level, its digest does not match its content
    (a changed value), or a check in it passes with a non-finite value or error (a NaN is
    never a pass). The caller then runs the case again and overwrites the entry."""
    import warnings

    from pigfem.core.errors import CacheWarning

    try:
        entry = json.loads(path.read_bytes())
        d = entry["run"]
        if entry["digest"] != hashlib.sha256(_canonical(d)).hexdigest():
            raise ValueError("its digest does not match its content")
        run = CaseRun.from_dict(d)
        if run.case != case or run.level != level:
            raise ValueError(f"it holds {run.case} at {run.level}")
        for r in run.results:
            numbers = (r.value, r.error, r.tolerance)
            if r.passed and not (all(map(math.isfinite, numbers)) and r.error <= r.tolerance):
                raise ValueError(f"{r.quantity} passes with value {r.value}, error {r.error}")
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as exc:
        why = str(exc) if isinstance(exc, ValueError) else f"{type(exc).__name__}: {exc}"
        warnings.warn(
            f"report cache entry {path.name} is damaged ({' '.join(why.split())[:200]}); "
            f"{case} runs again",
            CacheWarning,
            stacklevel=2,
        )
        return None
    return run


def _mtime(path: Path) -> float:
    try:
        return path.stat().st_mtime
    except OSError:
        return 0.0


def environment() -> dict[str, str]:
    """Versions of pigfem and its stack, Python, the CPU and the date."""
    env = {"python": platform.python_version(), "platform": platform.platform()}
    for name in _VERSIONS:
        try:
            env[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            env[name] = "not installed"
    cpu = platform.processor() or "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import os

    env["cpu"] = f"{cpu} ({os.cpu_count()} cores)"
    env["date"] = _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%d %H:%M UTC")
    return env


def _ladders(run: CaseRun) -> dict[str, list[Result]]:
    groups: dict[str, list[Result]] = {}
    for r in run.results:
        if r.resolution is not None and r.error > 0 and math.isfinite(r.error):
            groups.setdefault(r.quantity, []).append(r)
    return {q: rs for q, rs in groups.items() if len(rs) >= 2}


def _ladder_figure(run: CaseRun, outdir: Path) -> Path | None:
    from pigfem.verify.plots import ladder_plot

    groups = _ladders(run)
    if not groups:
        return None
    curves = {}
    for q, rs in groups.items():
        rs = sorted(rs, key=lambda r: r.runtime_s)
        curves[q] = {"t": [max(r.runtime_s, 1e-6) for r in rs], "e": [r.error for r in rs]}
    return ladder_plot(
        curves,
        outdir / f"{run.case}_error_vs_time.png",
        xlabel="run time [s]",
        ylabel="error",
        title=f"{run.case}: error against run time",
        x="t",
        y="e",
    )


def _figures(runs: Iterable[CaseRun], figdir: Path) -> dict[str, list[Path]]:
    figdir.mkdir(parents=True, exist_ok=True)
    out: dict[str, list[Path]] = {}
    for run in runs:
        paths: list[Path] = []
        if run.error is None:
            try:
                case = get_case(run.case)
                if case.figures is not None:
                    paths += [Path(p) for p in case.figures(run, figdir) or ()]
            except Exception as exc:  # a broken figure must not stop the report
                print(f"report: figures of {run.case} failed: {exc}", file=sys.stderr)
            lad = _ladder_figure(run, figdir)
            if lad is not None:
                paths.append(lad)
        out[run.case] = paths
    return out


def render_all(figdir: Path, cache_dir: Path | None = None) -> tuple[list[Path], str]:
    """Render every scene into ``figdir``; returns the PNGs and why any are missing."""
    try:
        import pyvista  # noqa: F401
    except ImportError:
        return [], "PyVista is not installed (extra [render])"
    from pigfem.report.render import can_render
    from pigfem.report.scenes import SCENES, render_scene

    ok, reason = can_render()
    if not ok:
        return [], reason
    figdir.mkdir(parents=True, exist_ok=True)
    paths, failed = [], []
    for name in SCENES:
        try:
            paths.append(render_scene(name, figdir / f"render_{name}.png", cache_dir=cache_dir))
        except Exception as exc:  # a broken scene must not stop the report
            failed.append(f"{name}: {type(exc).__name__}: {exc}")
    return paths, "; ".join(failed)


def write_report(
    runs: Sequence[CaseRun],
    outdir: Path,
    level: str = "quick",
    renders: Sequence[Path] = (),
    render_note: str = "",
    bench: dict | None = None,
    figures_dir: Path | None = None,
    executor: Executor | None = None,
) -> dict[str, Path]:
    """Write ``index.html``, ``report.md`` and ``results.json`` to ``outdir``.

    ``renders`` are PNGs embedded in a section of their own (``render_note`` says why some
    are missing); ``bench`` is the output of :func:`pigfem.bench.registry.run_benches`.
    The case figures are embedded in ``index.html`` only, unless ``figures_dir`` asks for
    them as files too (then ``report.md`` links them). With ``executor`` (a process pool)
    every other case's figures are drawn there, beside this process.

    Returns
    -------
    dict
        Paths of the written files by kind.
    """
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="pigfem-figures-") as tmp:
        figdir = Path(figures_dir) if figures_dir is not None else Path(tmp)
        if executor is None:
            figs = _figures(runs, figdir)
        else:
            aside = executor.submit(_figures, list(runs[1::2]), figdir)
            figs = _figures(runs[0::2], figdir)
            figs.update(aside.result())
        return _write_pages(runs, outdir, level, figs, renders, render_note, bench, figures_dir)


def _write_pages(runs, outdir, level, figs, renders, render_note, bench, figures_dir):
    env = environment()
    cases = {}
    for run in runs:
        try:
            cases[run.case] = get_case(run.case)
        except Exception:  # a case whose module no longer imports still gets its row
            cases[run.case] = None
    payload = {
        "level": level,
        "passed": all(r.passed for r in runs),
        "environment": env,
        "cases": [r.to_dict() for r in runs],
        "bench": bench,
    }
    (outdir / "results.json").write_text(json.dumps(payload, indent=1, allow_nan=False))
    extra = {
        "renders": list(renders),
        "render_note": render_note,
        "bench": bench,
        "figures_kept": figures_dir is not None,
    }
    md = markdown_page(runs, cases, figs, env, level, outdir, extra)
    (outdir / "report.md").write_text(md)
    (outdir / "index.html").write_text(html_page(runs, cases, figs, env, level, extra))
    return {
        "html": outdir / "index.html",
        "markdown": outdir / "report.md",
        "json": outdir / "results.json",
    }
