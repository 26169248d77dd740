"""``pigfem verify``, ``report``, ``render`` and ``bench``: verification and its outputs."""

from __future__ import annotations

import argparse
import sys

from pigfem.cli.common import MAX_SPEED, check_folder, check_output, emit, format_table, positive
from pigfem.core.errors import InputError

__all__ = [
    "add_bench",
    "add_render",
    "add_report",
    "add_verify",
    "run_bench",
    "run_render",
    "run_report",
    "run_verify",
]


def add_verify(sub) -> None:
    p = sub.add_parser("verify", help="run verification cases and print their results")
    p.add_argument("cases", nargs="*", help="case names (default: all in verification/)")
    p.add_argument(
        "--level",
        choices=("quick", "full"),
        default="quick",
        help="verification level: quick (CI, minutes) or full (finer ladders)",
    )
    _add_workers(p)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_verify)


def _add_workers(p) -> None:
    p.add_argument(
        "--workers",
        type=_worker_count,
        default=None,
        metavar="N",
        help="cases run side by side in N processes (default: all cores; 1: one by one here)",
    )


def _worker_count(text: str) -> int:
    """argparse type: a whole number >= 1."""
    try:
        n = int(text)
    except ValueError:
        msg = f"must be a whole number, got {text!r}"
        raise argparse.ArgumentTypeError(msg) from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {n}")
    return n


def run_verify(args) -> int:
    from collections import Counter

    from pigfem.verify.discovery import discover
    from pigfem.verify.parallel import run_parallel

    names = list(args.cases) if args.cases else list(discover())
    started: Counter[str] = Counter()
    finished: Counter[str] = Counter()

    def announce(run, running: list[str]) -> None:
        # one line per case as it starts, as a serial run prints them; a case named twice
        # is announced twice
        if run is not None:
            finished[run.case] += 1
        now = Counter(running)
        for name in running:
            if started[name] < finished[name] + now[name]:
                started[name] += 1
                print(f"running {name} ({args.level}) ...", file=sys.stderr, flush=True)

    runs = run_parallel(names, args.level, args.workers, progress=None if args.json else announce)
    passed = all(r.passed for r in runs)
    payload = {
        "level": args.level,
        "passed": passed,
        "results": [res.to_dict() for run in runs for res in run.results],
        "cases": [
            {"case": r.case, "passed": r.passed, "runtime_s": r.runtime_s, "error": r.error}
            for r in runs
        ],
    }

    def table() -> str:
        from pigfem.report.pages import format_seconds

        rows = []
        for run in runs:
            if run.error:
                rows.append(
                    [
                        run.case,
                        "ERROR: " + run.error,
                        "",
                        "",
                        "",
                        "",
                        "FAIL",
                        format_seconds(run.runtime_s),
                    ]
                )
            for r in run.results:
                rows.append(
                    [
                        r.case,
                        r.quantity,
                        r.value,
                        r.reference,
                        r.error,
                        r.tolerance,
                        r.verdict,
                        format_seconds(r.runtime_s),
                    ]
                )
            for s in run.stability:
                rows.append(
                    [
                        run.case,
                        f"stability {s.model}: {s.inputs}",
                        s.outcome,
                        "",
                        "",
                        "",
                        "pass" if s.ok else "FAIL",
                        format_seconds(s.runtime_s),
                    ]
                )
        head = [
            "case",
            "quantity",
            "value",
            "reference",
            "error",
            "tolerance",
            "verdict",
            "time",
        ]
        verdict = "all passed" if passed else "SOME FAILED"
        return format_table(head, rows) + f"\n\n{len(runs)} cases, {verdict}"

    emit(args, payload, table)
    return 0 if passed else 1


def add_report(sub) -> None:
    p = sub.add_parser("report", help="run the verification cases and write the report")
    p.add_argument(
        "--level",
        choices=("quick", "full"),
        default="quick",
        help="verification level: quick (CI, minutes) or full (finer ladders)",
    )
    p.add_argument("--out", default=None, help="output folder (default: reports/LEVEL)")
    p.add_argument(
        "--figures-dir",
        default=None,
        metavar="DIR",
        help="also keep the figures as PNG files in DIR (default: embedded in index.html only)",
    )
    p.add_argument("--cases", nargs="+", default=None, help="only these cases (default: all)")
    p.add_argument("--no-cache", action="store_true", help="rerun every case")
    p.add_argument("--no-render", action="store_true", help="leave out the PyVista renders")
    p.add_argument(
        "--bench",
        action="store_true",
        help="run pigfem bench into the report (default with --level full)",
    )
    _add_workers(p)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_report)


def run_report(args) -> int:
    import tempfile
    from concurrent.futures import ProcessPoolExecutor
    from multiprocessing import get_context
    from pathlib import Path

    from pigfem.report.build import render_all, run_cases, write_report

    # output folders first: a bad one must not cost the cases
    out = check_folder(args.out or Path("reports") / args.level, "--out")
    cache = None if args.no_cache else Path("reports") / ".cache"
    keep = check_folder(args.figures_dir, "--figures-dir") if args.figures_dir else None
    with tempfile.TemporaryDirectory(prefix="pigfem-renders-") as tmp:
        # the renders need no case result: they run in a process of their own beside the
        # cases, filling the cores the case pool leaves idle near its end
        with ProcessPoolExecutor(1, mp_context=get_context("spawn")) as renderer:
            rendering = (
                None
                if args.no_render
                else renderer.submit(
                    render_all, keep or Path(tmp), None if cache is None else cache / "scenes"
                )
            )
            runs = run_cases(
                args.cases,
                args.level,
                cache_dir=cache,
                progress=not args.json,
                workers=args.workers,
            )
            bench = None
            if args.bench or (args.level == "full" and not args.cases):
                from pigfem.bench.registry import run_benches

                bench = run_benches(
                    progress=None
                    if args.json
                    else (lambda n: print(f"bench {n} ...", file=sys.stderr, flush=True))
                )
            renders, note = (
                ([], "left out (--no-render)") if rendering is None else rendering.result()
            )
            # half of the figures are drawn in the (now idle) render process
            paths = write_report(
                runs,
                out,
                args.level,
                renders=renders,
                render_note=note,
                bench=bench,
                figures_dir=keep,
                executor=renderer,
            )
    passed = all(r.passed for r in runs)
    payload = {
        "passed": passed,
        "level": args.level,
        "files": {k: str(v) for k, v in paths.items()},
        "figures_dir": None if keep is None else str(keep),
        "cases": [
            {"case": r.case, "passed": r.passed, "runtime_s": r.runtime_s, "error": r.error}
            for r in runs
        ],
    }

    def table() -> str:
        from pigfem.report.pages import format_seconds

        rows = [
            [r.case, "pass" if r.passed else "FAIL", format_seconds(r.runtime_s), r.error or ""]
            for r in runs
        ]
        return (
            format_table(["case", "verdict", "time", "error"], rows)
            + f"\n\nreport: {paths['html']}"
        )

    emit(args, payload, table)
    return 0 if passed else 1


def add_render(sub) -> None:
    from pigfem.core.inputs import DEFAULT_MATERIAL, MATERIALS
    from pigfem.report.scenes import SCENES

    p = sub.add_parser("render", help="off-screen PyVista render of a scene")
    p.add_argument("scene", choices=sorted(SCENES))
    p.add_argument("--out", default=None, help="PNG file (default: SCENE.png)")
    p.add_argument(
        "--disk", default=None, help="thesis disk (disk, oversize-shapes; default bh-53)"
    )
    p.add_argument(
        "--oversize",
        type=float,
        nargs="+",
        default=None,
        metavar="PCT",
        help="oversize [%%] (disk: one, default 6; oversize-shapes: several, default 1-6)",
    )
    p.add_argument(
        "--material",
        choices=MATERIALS,
        default=None,
        help=f"disk material (disk, oversize-shapes; default {DEFAULT_MATERIAL}; hertz: linear)",
    )
    p.add_argument("--mu", type=float, default=None, help="friction coefficient [-] (default 0.3)")
    p.add_argument(
        "--speed",
        type=positive("--speed", MAX_SPEED),
        default=None,
        help="pig speed [m/s] (fe-ehl-pressure; default 10)",
    )
    p.add_argument("--no-cache", action="store_true", help="recompute the scene's data")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_render)


def _scene_params(args) -> dict:
    """The scene's data parameters from the flags; a flag the scene does not take is an error."""
    import inspect

    from pigfem.report.scenes import SCENES

    takes = inspect.signature(SCENES[args.scene].data).parameters
    params = {}
    if args.oversize is not None:
        if "oversize_pct" in takes:
            if len(args.oversize) != 1:
                raise InputError(f"render {args.scene} takes one --oversize")
            params["oversize_pct"] = float(args.oversize[0])
        elif "oversizes" in takes:
            params["oversizes"] = tuple(sorted(float(o) for o in args.oversize))
        else:
            raise InputError(f"render {args.scene} has no oversize")
    for flag in ("disk", "material", "mu", "speed"):
        value = getattr(args, flag)
        if value is not None:
            if flag not in takes:
                raise InputError(f"render {args.scene} does not take --{flag}")
            params[flag] = value
    return params


def run_render(args) -> int:
    from pigfem.report.render import can_render
    from pigfem.report.scenes import CACHE, render_scene

    params = _scene_params(args)  # bad flags before the render probe
    out = check_output(args.out or f"{args.scene}.png", "--out", (".png",))
    ok, reason = can_render()
    if not ok:
        raise InputError(
            f"off-screen rendering is not available here ({reason}); install "
            "libegl1 (Debian) or OSMesa"
        )
    out = render_scene(
        args.scene,
        out,
        cache_dir=None if args.no_cache else CACHE,
        **params,
    )
    payload = {"scene": args.scene, "inputs": params, "out": str(out)}
    emit(args, payload, lambda: f"wrote {out} ({args.scene}, {params or 'defaults'})")
    return 0


def add_bench(sub) -> None:
    from pigfem.bench.registry import BENCHES

    p = sub.add_parser("bench", help="time each model beside its baseline (ratios)")
    p.add_argument(
        "models",
        nargs="*",
        default=[],
        metavar="MODEL",
        help=f"any of {', '.join(BENCHES)} (default: all)",
    )
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_bench)


def run_bench(args) -> int:
    from pigfem.bench.registry import run_benches

    res = run_benches(
        args.models or None,
        progress=None
        if args.json
        else (lambda n: print(f"bench {n} ...", file=sys.stderr, flush=True)),
    )

    def table() -> str:
        rows = []
        for name, d in res.items():
            for k, v in d.items():
                if isinstance(v, (list, tuple)):
                    v = ", ".join(f"{x:.3g}" if isinstance(x, float) else str(x) for x in v)
                rows.append([name, k, v])
        return format_table(["model", "quantity", "value"], rows)

    emit(args, {"results": res}, table)
    return 0
