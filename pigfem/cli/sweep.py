"""``pigfem sweep``: parameter studies on a process pool or a Dask cluster."""

from __future__ import annotations

import re

from pigfem.cli.common import check_output, emit, format_table, whole
from pigfem.core.errors import InputError

#: what a Dask scheduler address looks like: PROTOCOL://HOST:PORT
_SCHEDULER = re.compile(r"^(tcp|tls|ucx|ws|wss)://[A-Za-z0-9_.\-\[\]:]+:\d{1,5}$")

__all__ = ["add_sweep", "run_sweep"]


def add_sweep(sub) -> None:
    p = sub.add_parser("sweep", help="parameter sweep from a TOML spec (process pool or Dask)")
    p.add_argument(
        "spec", nargs="?", metavar="SPEC.toml", help="sweep spec (format: pigfem.sweep.run docs)"
    )
    where = p.add_mutually_exclusive_group()
    where.add_argument(
        "--workers",
        type=whole("--workers", 1, 1024),
        default=None,
        metavar="N",
        help="local processes (default: CPUs)",
    )
    where.add_argument(
        "--scheduler", default=None, metavar="tcp://HOST:PORT", help="a Dask scheduler"
    )
    where.add_argument(
        "--local-dask",
        type=whole("--local-dask", 1, 1024),
        default=None,
        metavar="N",
        help="a local Dask cluster, N workers",
    )
    p.add_argument("--out", default=None, metavar="FILE", help="output .csv or .parquet")
    p.add_argument("--plot", default=None, metavar="FILE.png", help="draw the sweep's chart")
    p.add_argument("--retry-failed", action="store_true", help="rerun failed points on disk")
    p.add_argument("--list-models", action="store_true", help="models and their parameters")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_sweep)


def run_sweep(args) -> int:
    from contextlib import nullcontext

    from pigfem.sweep import run as sweep
    from pigfem.sweep.models import MODELS

    if args.list_models:
        models = {
            m.name: {
                "description": m.description,
                "parameters": {
                    k: {"type": t.__name__, "default": d} for k, (t, d) in m.params.items()
                },
                "outputs": list(m.outputs),
            }
            for m in MODELS.values()
        }

        def listing() -> str:
            def par(k: str, d: dict) -> str:
                return k if d["default"] is None else f"{k}={d['default']}"

            return "\n".join(
                f"{n}: {m['description']}\n  parameters: "
                + " ".join(par(k, d) for k, d in m["parameters"].items())
                + "\n  outputs: "
                + " ".join(m["outputs"])
                for n, m in models.items()
            )

        emit(args, {"models": models}, listing)
        return 0
    if args.spec is None:
        raise InputError("give a sweep spec SPEC.toml (or --list-models)")
    spec = sweep.load_spec(args.spec)
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers must be >= 1, got {args.workers}")
    if args.scheduler is not None and not _SCHEDULER.match(args.scheduler):
        raise InputError(
            f"--scheduler must be a Dask scheduler address like tcp://HOST:PORT, got "
            f"{args.scheduler!r}"
        )
    # output paths before any point runs: a bad one must not cost the sweep
    check_output(
        args.out or spec.out or f"sweep_{spec.model.name}.csv", "--out", (".csv", ".parquet")
    )
    if args.plot:
        check_output(args.plot, "--plot", (".png", ".pdf", ".svg"))
    dask = args.scheduler is not None or args.local_dask is not None
    ctx = sweep.dask_executor(args.scheduler, args.local_dask) if dask else nullcontext((None, 0))
    with ctx as (executor, threads):
        res = sweep.run_sweep(
            spec,
            executor=executor,
            workers=args.workers,
            out=args.out,
            retry_failed=args.retry_failed,
            progress=not args.no_progress,
            in_flight=2 * threads if threads else None,
        )
    plot = str(sweep.plot_sweep(res, args.plot, **spec.plot)) if args.plot else None
    payload = {**res.to_dict(), "plot": plot}

    def table() -> str:
        keys = [*res.axes, *spec.model.outputs][:8]
        rows = [[r.get(k) for k in keys] + [r["status"]] for r in res.rows[:40]]
        more = f"\n... {len(res.rows) - 40} more rows in {res.out}" if len(res.rows) > 40 else ""
        head = (
            f"{res.model}: {len(res.rows)} points, {res.computed} computed, {res.skipped} "
            f"from {res.out}, {res.failed} failed, {res.runtime_s:.2f} s"
        )
        if plot:
            head += f"; chart: {plot}"
        return head + "\n" + format_table([*keys, "status"], rows) + more

    emit(args, payload, table)
    return 0
