"""``pigfem buckling``: the oversize at which a sealing disk buckles, and into how many waves."""

from __future__ import annotations

import sys

from pigfem.cli.common import (
    add_disk_flags,
    assumed,
    assumed_line,
    disk_from_args,
    emit,
    format_table,
    length,
    mu_value,
    positive,
    whole,
)
from pigfem.cli.fem import add_fe_material_flags

#: largest oversize the buckling scan takes [%]: the disk models' pipe-contact range (a
#: larger oversize pushes the rim past the spacer in the thesis disks)
MAX_OVERSIZE_PCT = 30.0

__all__ = ["add_buckling", "run_buckling"]


def add_buckling(sub) -> None:
    p = sub.add_parser(
        "buckling",
        help="harmonic stability of the disk FEM: buckling oversize and wave number n",
    )
    add_disk_flags(p)
    add_fe_material_flags(p)
    p.add_argument("--mu", type=mu_value(), default=0.3, help="friction coefficient [-]")
    p.add_argument(
        "--load",
        choices=("tip", "contact"),
        default="contact",
        help="contact: a rigid pipe wall holds the rim (default); tip: the thesis's dead rim "
        "load on a free rim",
    )
    p.add_argument(
        "--max-oversize",
        type=positive("--max-oversize", MAX_OVERSIZE_PCT),
        default=8.0,
        metavar="PCT",
        help="largest oversize to check [%%] (default 8)",
    )
    p.add_argument(
        "--step",
        type=positive("--step", MAX_OVERSIZE_PCT),
        default=None,
        metavar="PCT",
        help="oversize step of the sweep [%%] (default 1, or --max-oversize if smaller)",
    )
    p.add_argument(
        "--harmonics",
        type=whole("--harmonics", lo=0, hi=200),
        default=20,
        metavar="N",
        help="check the harmonics n = 0..N (default 20)",
    )
    p.add_argument(
        "--refinements",
        type=whole("--refinements", lo=0, hi=5),
        default=2,
        help="refinement sweeps of the bracket, each 5x narrower (default 2)",
    )
    p.add_argument("--size", type=length("--size"), default=None, help="element size [m]")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_buckling)


def run_buckling(args) -> int:
    import time

    from pigfem.cli.fem import _disk_material, check_oversizes
    from pigfem.core.errors import InputError
    from pigfem.fem.buckling import disk_buckling

    t0 = time.perf_counter()
    disk = disk_from_args(args)
    # every input checked before the mesh: the scan itself runs for minutes
    check_oversizes([args.max_oversize], [disk])
    if args.step is None:
        args.step = min(1.0, args.max_oversize)
    if args.step > args.max_oversize:
        raise InputError(
            f"--step ({args.step:g} %) must not exceed --max-oversize ({args.max_oversize:g} %)"
        )
    material = _disk_material(args)
    if args.load == "contact":
        from pigfem.fem.disk.pipe import PipeContact, PipeContactModel

        model = PipeContactModel(disk, material, PipeContact(args.mu), size=args.size)
    else:
        from pigfem.fem.disk.tip import DiskModel, TipLoad

        model = DiskModel(disk, material, TipLoad(args.mu), size=args.size)
    if not args.json:
        print(f"  checking n = 0..{args.harmonics} up to {args.max_oversize:g} %", file=sys.stderr)
    res = disk_buckling(
        model,
        args.max_oversize,
        step_pct=args.step,
        harmonics=range(args.harmonics + 1),
        refinements=args.refinements,
    )
    inputs = assumed(
        disk,
        args.disk,
        material=args.material,
        nu=args.nu,
        mu=args.mu,
        load=args.load,
    )
    payload = {
        "inputs": inputs,
        "buckling_oversize_pct": res.buckling_oversize_pct,
        "n": res.n,
        "bracket_pct": list(res.bracket_pct) if res.bracket_pct else None,
        "max_oversize_pct": res.max_oversize_pct,
        "oversizes_pct": list(res.oversizes_pct),
        "eigenvalues": res.eigenvalue_rows(),
        "hoop_stress": res.hoop_stress,
        "radial_stress": res.radial_stress,
        "failure": res.failure,
        "runtime_s": time.perf_counter() - t0,
        "dofs": res.dofs,
    }

    def table() -> str:
        show = [n for n in res.harmonics if n <= 6 or n % 5 == 0]
        head = ["oversize [%]"] + [f"n={n}" for n in show]
        rows = [
            [o] + [res.eigenvalues[i, res.harmonics.index(n)] for n in show]
            for i, o in enumerate(res.oversizes_pct)
        ]
        lines = [assumed_line(inputs), "smallest eigenvalue lambda rs^2/mu of K_n:"]
        lines.append(format_table(head, rows))
        if res.buckling_oversize_pct is None:
            lines.append(f"no buckling up to {res.max_oversize_pct:.3g} %")
        else:
            lines.append(
                f"buckles at {res.buckling_oversize_pct:.3g} % oversize into n = {res.n} "
                f"(bracket {res.bracket_pct[0]:.3g}-{res.bracket_pct[1]:.3g} %)"
            )
        lines.append(
            f"membrane stresses there: hoop {res.hoop_stress:.4g} Pa, radial "
            f"{res.radial_stress:.4g} Pa"
        )
        if res.failure:
            lines.append(f"sweep stopped early: {res.failure}")
        lines.append(f"{res.dofs} DOFs, {payload['runtime_s']:.2f} s")
        return "\n".join(lines)

    emit(args, payload, table)
    return 0
