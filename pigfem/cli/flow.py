"""``pigfem pig`` and ``pigfem bypass``: the pig force balance and bypass pressure drop."""

from __future__ import annotations

import argparse

from pigfem.cli.common import (
    MAX_LENGTH,
    MAX_SPEED,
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
    length,
    mu_value,
    positive,
    whole,
)
from pigfem.core.inputs import MAX_MODULUS

__all__ = ["add_bypass", "add_pig", "run_bypass", "run_pig"]


def _add_fluid_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--density",
        type=positive("--density"),
        default=998.0,
        help="fluid density [kg/m^3] (default: water, 998)",
    )
    p.add_argument(
        "--viscosity",
        type=positive("--viscosity"),
        default=1e-3,
        help="fluid (and lubricant) viscosity [Pa s] (default: water, 1e-3)",
    )
    p.add_argument(
        "--friction-on",
        choices=("bypass", "pipe"),
        default="bypass",
        help="diameter under L in the bypass friction term: the bore's d "
        "(default) or the pipe's D (thesis Eq. 8.4 as printed)",
    )


def add_pig(sub) -> None:
    p = sub.add_parser("pig", help="pig force balance: driving pressure, speed, Cordell K")
    add_disk_flags(p)
    p.add_argument(
        "--oversize",
        type=positive("--oversize"),
        default=None,
        metavar="PCT",
        help="disk oversize [%%] (or give --pipe-diameter)",
    )
    p.add_argument(
        "--pipe-diameter",
        type=length("--pipe-diameter"),
        default=None,
        metavar="D",
        help="pipe inner diameter [m] (or give --oversize)",
    )
    p.add_argument(
        "--disks", type=whole("--disks", 1, 100), required=True, metavar="N", help="sealing disks"
    )
    fric = p.add_mutually_exclusive_group(required=True)
    fric.add_argument("--mu", type=mu_value(), help="fixed friction coefficient [-]")
    fric.add_argument(
        "--ehl",
        nargs="?",
        const="winkler",
        default=None,
        choices=("winkler", "fe"),
        help="friction at the pig speed (needs --mixture-velocity; lubricant viscosity "
        "--viscosity) from the Winkler-EHL model (--ehl, --ehl winkler) or from the "
        "lubricated FE disk in the pipe (--ehl fe, seconds per pig-speed iteration)",
    )
    p.add_argument(
        "--E",
        type=positive("--E", MAX_MODULUS),
        default=None,
        help="Young's modulus [Pa] (default: the disk's E_fit with --disk)",
    )
    p.add_argument(
        "--nu", type=finite("--nu", -1.0, 0.5), default=0.45, help="Poisson's ratio [-]"
    )
    add_correction_flag(p)
    p.add_argument(
        "--bypass-diameter",
        type=finite("--bypass-diameter", 0.0, MAX_LENGTH),
        default=0.0,
        metavar="d",
        help="bypass diameter [m] (default 0: no bypass)",
    )
    p.add_argument(
        "--bypass-length",
        type=length("--bypass-length"),
        default=None,
        metavar="L",
        help="bypass length [m] (default: Table 8.1's L/D times D)",
    )
    p.add_argument(
        "--roughness",
        type=finite("--roughness", 0.0, MAX_LENGTH),
        default=1e-6,
        help="bypass roughness [m]",
    )
    p.add_argument(
        "--deflector-diameter",
        type=length("--deflector-diameter"),
        default=None,
        help="deflector disk diameter [m] (disk bypass pig)",
    )
    p.add_argument(
        "--deflector-gap",
        type=length("--deflector-gap"),
        default=None,
        help="deflector disk distance from the bypass [m] (disk bypass pig)",
    )
    p.add_argument(
        "--mixture-velocity",
        type=finite("--mixture-velocity", 0.0, MAX_SPEED),
        default=None,
        metavar="U",
        help="fluid mixture velocity [m/s]; gives the pig speed",
    )
    _add_fluid_flags(p)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_pig)


def run_pig(args) -> int:
    from pigfem.studies.pig import BYPASS_FIELDS, pig_from_inputs

    disk = disk_from_args(args)
    E, cor, used = analytical_young(args, disk)
    design, bal = pig_from_inputs(
        disk,
        args.disks,
        E=E,
        oversize_pct=args.oversize,
        pipe_diameter=args.pipe_diameter,
        nu=args.nu,
        correction=cor,
        mu=args.mu,
        ehl=args.ehl or False,
        mixture_velocity=args.mixture_velocity,
        density=args.density,
        viscosity=args.viscosity,
        friction_on=args.friction_on,
        **{k: getattr(args, k) for k in BYPASS_FIELDS},
    )
    payload = bal.to_dict()
    if args.mixture_velocity is None:
        payload["stuck"] = None  # no flow given: speed and sticking are not computed
    payload["bypass_diameter"] = design.bypass_diameter
    payload["bypass_kind"] = design.bypass_kind if design.bypass_diameter > 0 else None
    payload["inputs"] = assumed(
        disk,
        args.disk,
        material="linear elastic (analytical wall force model, thesis Ch. 3.1)",
        E=E,
        E_source=used.pop("E_source"),
        nu=float(args.nu),
        mu=float(args.mu)
        if args.mu is not None
        else (
            "lubricated FE disk at the pig speed (Hencky, 12.25 MPa)"
            if args.ehl == "fe"
            else "Winkler-EHL at the pig speed (thesis Ch. 5)"
        ),
        load=f"{args.disks} sealing disks, force balance (thesis Ch. 8)",
        oversize_definition=OVERSIZE_DEFINITIONS["analytical"],
        correction=used,
    )

    def table() -> str:
        rows = [
            ["disks N", bal.n_disks, ""],
            ["pipe diameter D", bal.pipe_diameter, "m"],
            ["oversize", bal.oversize_pct, "%"],
            ["mu", bal.mu, "-"],
            ["fwall per disk (in motion)", bal.fwall, "N/m"],
            ["ffriction per disk", bal.ffriction_per_disk, "N/m"],
            ["driving pressure dP (in motion)", bal.dp_drive, "Pa"],
            ["dP, unloaded disks (pull test)", bal.dp_drive_unloaded, "Pa"],
            ["Cordell K = dP D", bal.cordell_K, "N/m"],
        ]
        if bal.pig_velocity is not None:
            rows += [
                ["mixture velocity umix", bal.mixture_velocity, "m/s"],
                ["pig velocity upig", bal.pig_velocity, "m/s"],
                ["stuck", bal.stuck, ""],
                ["pressure over the pig", bal.dp_pig, "Pa"],
            ]
            if bal.stuck_bypass_diameter is not None:
                rows.append(["pig sticks for bypass d >", bal.stuck_bypass_diameter, "m"])
        text = assumed_line(payload["inputs"]) + "\n"
        text += format_table(["quantity", "value", "unit"], rows)
        if bal.stuck:
            text += (
                "\nnote: the pig is stuck: the whole flow through the bypass builds "
                "less than the driving pressure"
            )
        return text

    emit(args, payload, table)
    return 0


def add_bypass(sub) -> None:
    from pigfem.flow.pressure_drop import TABLE_8_1 as g

    p = sub.add_parser("bypass", help="bypass pressure drop, Churchill + Idelchik (Ch. 8)")
    flow = p.add_mutually_exclusive_group(required=True)
    flow.add_argument(
        "--re",
        type=positive("--re"),
        nargs="+",
        metavar="RE",
        help="Reynolds number on the bypass diameter and velocity",
    )
    flow.add_argument(
        "--velocity",
        type=positive("--velocity", MAX_SPEED),
        nargs="+",
        metavar="U",
        help="bulk velocity in the bypass [m/s]",
    )
    p.add_argument("--kind", choices=("plain", "disk", "both"), default="both")
    p.add_argument(
        "--pipe-diameter",
        type=length("--pipe-diameter"),
        default=g.D,
        metavar="D",
        help=f"pipe (flow tube) diameter [m] (default {g.D})",
    )
    p.add_argument(
        "--bypass-diameter",
        type=length("--bypass-diameter"),
        default=g.d,
        metavar="d",
        help=f"bypass diameter [m] (default {g.d})",
    )
    p.add_argument(
        "--bypass-length",
        type=length("--bypass-length"),
        default=g.L,
        metavar="L",
        help=f"bypass length [m] (default {g.L})",
    )
    p.add_argument(
        "--roughness",
        type=finite("--roughness", 0.0, MAX_LENGTH),
        default=g.roughness,
        help=f"roughness [m] (default {g.roughness})",
    )
    p.add_argument(
        "--deflector-diameter",
        type=length("--deflector-diameter"),
        default=g.dplate,
        help=f"deflector disk diameter [m] (default {g.dplate})",
    )
    p.add_argument(
        "--deflector-gap",
        type=length("--deflector-gap"),
        default=g.wplate,
        help=f"deflector disk distance [m] (default {g.wplate})",
    )
    _add_fluid_flags(p)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_bypass)


def run_bypass(args) -> int:
    from pigfem.flow.pressure_drop import BypassGeometry, Fluid, bypass_pressure_drop

    geom = BypassGeometry(
        D=args.pipe_diameter,
        d=args.bypass_diameter,
        L=args.bypass_length,
        roughness=args.roughness,
        dplate=args.deflector_diameter,
        wplate=args.deflector_gap,
    )
    fluid = Fluid(rho=args.density, viscosity=args.viscosity)
    kinds = ("plain", "disk") if args.kind == "both" else (args.kind,)
    rows = []
    for kind in kinds:
        res = bypass_pressure_drop(
            geom,
            fluid,
            re=args.re,
            velocity=args.velocity,
            kind=kind,
            friction_on=args.friction_on,
        )
        for i in range(res.re.size):
            rows.append(
                {
                    "kind": kind,
                    "re": float(res.re[i]),
                    "velocity": float(res.velocity[i]),
                    "fanning": float(res.fanning[i]),
                    "darcy": float(res.darcy[i]),
                    "cd": float(res.cd[i]),
                    "dp": float(res.dp[i]),
                }
            )
    payload = {
        "geometry": {
            "D": geom.D,
            "d": geom.d,
            "L": geom.L,
            "roughness": geom.roughness,
            "dplate": geom.dplate,
            "wplate": geom.wplate,
        },
        "fluid": {"rho": fluid.rho, "viscosity": fluid.viscosity},
        "friction_on": args.friction_on,
        "results": rows,
    }

    def table() -> str:
        head = [
            "kind",
            "Re [-]",
            "u bypass [m/s]",
            "f Fanning [-]",
            "f Darcy [-]",
            "Cd [-]",
            "dP [Pa]",
        ]
        keys = ["kind", "re", "velocity", "fanning", "darcy", "cd", "dp"]
        return format_table(head, [[r[k] for k in keys] for r in rows])

    emit(args, payload, table)
    return 0
