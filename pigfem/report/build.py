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
from collections.abc import Iterable, Sequence
from importlib import metadata
from pathlib import Path

from pigfem.report.pages import html_page, markdown_page
from pigfem.verify.case import Case, CaseRun, Result
from pigfem.verify.discovery import discover, get_case, source_digest

__all__ = ["case_cache_key", "environment", "run_cases", "write_report"]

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
) -> list[CaseRun]:
    """Run verification cases, reusing cached runs of unchanged cases.

    Parameters
    ----------
    names : sequence of str, optional
        Case names; all discovered cases by default.
    level : {"quick", "full"}
        Verification level.
    cache_dir : pathlib.Path, optional
        Where cached runs live (``None`` disables the cache).
    progress : bool
        Show a progress bar on stderr.
    """
    cases = [get_case(n) for n in names] if names else list(discover().values())
    runs = []
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(cases), desc=f"verify ({level})", unit="case", file=sys.stderr)
    for case in cases:
        if bar is not None:
            bar.set_postfix_str(case.name)
        cached = None
        if cache_dir is not None:
            path = Path(cache_dir) / f"{case.name}-{level}-{case_cache_key(case, level)}.json"
            if path.exists():
                cached = CaseRun.from_dict(json.loads(path.read_text()))
        if cached is None:
            run = case.run(level)
            if cache_dir is not None and run.error is None:
                Path(cache_dir).mkdir(parents=True, exist_ok=True)
                path.write_text(json.dumps(run.to_dict(), allow_nan=False))
        else:
            run = cached
        runs.append(run)
        if bar is not None:
            bar.update()
    if bar is not None:
        bar.close()
    return runs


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
) -> dict[str, Path]:
    """Write ``index.html``, ``report.md``, ``results.json`` and ``figures/`` to ``outdir``.

    ``renders`` are PNGs embedded in a section of their own (``render_note`` says why some
    are missing); ``bench`` is the output of :func:`pigfem.bench.registry.run_benches`.

    Returns
    -------
    dict
        Paths of the written files by kind.
    """
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    figs = _figures(runs, outdir / "figures")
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
    extra = {"renders": list(renders), "render_note": render_note, "bench": bench}
    md = markdown_page(runs, cases, figs, env, level, outdir, extra)
    (outdir / "report.md").write_text(md)
    (outdir / "index.html").write_text(html_page(runs, cases, figs, env, level, extra))
    return {
        "html": outdir / "index.html",
        "markdown": outdir / "report.md",
        "json": outdir / "results.json",
    }
