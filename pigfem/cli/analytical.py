"""``pigfem wall-force`` and ``pigfem shore``: the models that need no mesh."""

from __future__ import annotations

from pigfem.cli.common import (
    MAX_PRESSURE,
    OVERSIZE_DEFINITIONS,
    add_correction_flag,
    add_disk_flags,
    analytical_young,
    assumed,
    assumed_line,
    disk_from_args,
    emit,
    finite,
    format_table,
    mu_value,
    positive,
)
from pigfem.core.inputs import MAX_MODULUS

__all__ = ["add_shore", "add_wall_force", "run_shore", "run_wall_force"]


def add_wall_force(sub) -> None:
    p = sub.add_parser("wall-force", help="analytical wall force model (thesis Ch. 3.1)")
    add_disk_flags(p)
    p.add_argument(
        "--oversize",
        type=finite("--oversize"),
        nargs="+",
        required=True,
        metavar="PCT",
        help="oversize [%%]",
    )
    p.add_argument("--mu", type=mu_value(), required=True, help="friction coefficient [-]")
    p.add_argument(
        "--E",
        type=positive("--E", MAX_MODULUS),
        default=None,
        help="Young's modulus [Pa] (default: the disk's E_fit with --disk)",
    )
    p.add_argument(
        "--nu", type=finite("--nu", -1.0, 0.5), default=0.45, help="Poisson's ratio [-]"
    )
    p.add_argument(
        "--dp",
        type=finite("--dp", -MAX_PRESSURE, MAX_PRESSURE),
        default=0.0,
        help="pressure drop over the disk [Pa]",
    )
    p.add_argument("--moving", action="store_true", help="moving pig: dp = 2 mu Fwall / r")
    add_correction_flag(p)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_wall_force)


def run_wall_force(args) -> int:
    from pigfem.analytical.wall import wall_force

    disk = disk_from_args(args)
    E, cor, used = analytical_young(args, disk)
    res = wall_force(
        disk,
        args.oversize,
        E=E,
        nu=args.nu,
        mu=args.mu,
        dp=args.dp,
        moving=args.moving,
        correction=cor,
    )
    rows = res.rows()
    inputs = assumed(
        disk,
        args.disk,
        material="linear elastic (analytical model, thesis Ch. 3.1)",
        E=res.E,
        E_source=used.pop("E_source"),
        nu=res.nu,
        mu=res.mu,
        load=f"wall force at the rim, dp {args.dp:g} Pa" + (", moving" if args.moving else ""),
        oversize_definition=OVERSIZE_DEFINITIONS["analytical"],
        correction=used,
    )
    payload = {
        "disk": {
            "rs": disk.rs,
            "ri": disk.ri,
            "t": disk.t,
            "clamping": disk.clamping,
            "chamfer": disk.chamfer,
        },
        "E": res.E,
        "nu": res.nu,
        "mu": res.mu,
        "inputs": inputs,
        "results": rows,
    }

    def table() -> str:
        head = [
            "oversize [%]",
            "beta [rad]",
            "R [m]",
            "fwall [N/m]",
            "fcirc [N/rad]",
            "ffriction [N/m]",
            "faxial [N]",
            "beta > pi/2",
        ]
        keys = [
            "oversize_pct",
            "beta",
            "R",
            "fwall",
            "fcirc",
            "ffriction",
            "faxial",
            "beta_beyond_half_pi",
        ]
        text = (
            assumed_line(inputs) + "\n" + format_table(head, [[r[k] for k in keys] for r in rows])
        )
        if any(row["beta_beyond_half_pi"] for row in rows):
            text += "\nnote: beta > pi/2 lies outside the thesis's stated validity (0, pi/2]"
        return text

    emit(args, payload, table)
    return 0


def add_shore(sub) -> None:
    p = sub.add_parser("shore", help="Shore A hardness -> Young's modulus (thesis App. B)")
    p.add_argument("shore", type=finite("shore"), nargs="+", help="Shore A hardness")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_shore)


def run_shore(args) -> int:
    from pigfem.core.materials import shore_to_E_bs, shore_to_E_gent

    rows = [
        {"shore": s, "E_gent": shore_to_E_gent(s), "E_bs": shore_to_E_bs(s)} for s in args.shore
    ]

    def table() -> str:
        return format_table(
            ["Shore A", "E Gent [MPa]", "E BS [MPa]"],
            [[r["shore"], r["E_gent"] / 1e6, r["E_bs"] / 1e6] for r in rows],
        )

    emit(args, {"results": rows}, table)
    return 0
