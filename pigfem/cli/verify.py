"""``pigfem verify``, ``report``, ``render`` and ``bench``: verification and its outputs."""

from __future__ import annotations

import argparse
import sys

from pigfem.cli.common import emit, format_table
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
    p.add_argument("--level", choices=("quick", "full"), default="quick")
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
                        f"{run.runtime_s:.2f}",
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
                        f"{r.runtime_s:.3g}",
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
                        f"{s.runtime_s:.3g}",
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
            "time [s]",
        ]
        verdict = "all passed" if passed else "SOME FAILED"
        return format_table(head, rows) + f"\n\n{len(runs)} cases, {verdict}"

    emit(args, payload, table)
    return 0 if passed else 1


def add_report(sub) -> None:
    p = sub.add_parser("report", help="run the verification cases and write the report")
    p.add_argument("--level", choices=("quick", "full"), default="quick")
    p.add_argument("--out", default=None, help="output folder (default: reports/LEVEL)")
    p.add_argument("--cases", nargs="+", default=None, help="only these cases")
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
    from pathlib import Path

    from pigfem.report.build import render_all, run_cases, write_report

    out = Path(args.out) if args.out else Path("reports") / args.level
    cache = None if args.no_cache else Path("reports") / ".cache"
    runs = run_cases(
        args.cases, args.level, cache_dir=cache, progress=not args.json, workers=args.workers
    )
    renders, note = (
        ([], "left out (--no-render)")
        if args.no_render
        else render_all(out / "figures", None if cache is None else cache / "scenes")
    )
    bench = None
    if args.bench or (args.level == "full" and not args.cases):
        from pigfem.bench.registry import run_benches

        bench = run_benches(
            progress=None
            if args.json
            else (lambda n: print(f"bench {n} ...", file=sys.stderr, flush=True))
        )
    paths = write_report(runs, out, args.level, renders=renders, render_note=note, bench=bench)
    passed = all(r.passed for r in runs)
    payload = {
        "passed": passed,
        "level": args.level,
        "files": {k: str(v) for k, v in paths.items()},
        "cases": [
            {"case": r.case, "passed": r.passed, "runtime_s": r.runtime_s, "error": r.error}
            for r in runs
        ],
    }

    def table() -> str:
        rows = [
            [r.case, "pass" if r.passed else "FAIL", f"{r.runtime_s:.2f}", r.error or ""]
            for r in runs
        ]
        return (
            format_table(["case", "verdict", "time [s]", "error"], rows)
            + f"\n\nreport: {paths['html']}"
        )

    emit(args, payload, table)
    return 0 if passed else 1


def add_render(sub) -> None:
    from pigfem.report.scenes import SCENES

    p = sub.add_parser("render", help="off-screen PyVista render of a scene")
    p.add_argument("scene", choices=sorted(SCENES))
    p.add_argument("--out", default=None, help="PNG file (default: SCENE.png)")
    p.add_argument("--no-cache", action="store_true", help="recompute the scene's data")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_render)


def run_render(args) -> int:
    from pigfem.report.render import can_render
    from pigfem.report.scenes import CACHE, render_scene

    ok, reason = can_render()
    if not ok:
        raise InputError(
            f"off-screen rendering is not available here ({reason}); install "
            "libegl1 (Debian) or OSMesa"
        )
    out = render_scene(
        args.scene, args.out or f"{args.scene}.png", cache_dir=None if args.no_cache else CACHE
    )
    emit(args, {"scene": args.scene, "out": str(out)}, lambda: f"wrote {out}")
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
