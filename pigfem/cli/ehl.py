"""``pigfem ehl`` and ``pigfem stribeck``: the Winkler soft-EHL lubrication model, and the
Stribeck curve of the lubricated FE disk (``stribeck --model fe``)."""

from __future__ import annotations

import argparse

from pigfem.cli.common import (
    MAX_PRESSURE,
    MAX_SPEED,
    assumed,
    assumed_line,
    check_output,
    emit,
    finite,
    format_table,
    mu_value,
    positive,
    whole,
    young_from_args,
)
from pigfem.cli.types import MAX_FWALL, MAX_KS, MAX_ROUGHNESS, MAX_VISCOSITY
from pigfem.core.errors import InputError
from pigfem.core.inputs import MAX_MODULUS

#: footprint nodes: from a resolved film (the Reynolds solve needs a few dozen) to a mesh
#: whose banded solves still take seconds
NODES = (20, 20_000)
#: footprint nodes of a Winkler Stribeck curve unless ``--nodes`` says otherwise
STRIBECK_NODES = 400
#: speeds of a Stribeck curve at most (each is one EHL solve, or one continuation step of
#: the FE disk)
MAX_POINTS = 2000
#: the Stribeck models: the Winkler film on the analytical footprint (thesis Ch. 5) and
#: the film on the deformed FE disk
STRIBECK_MODELS = ("winkler", "fe")
#: the flags only the Winkler model takes, as (attribute, flag); each None unless given
WINKLER_STRIBECK_FLAGS = (
    ("fwall", "--fwall"),
    ("from_wall_force", "--from-wall-force"),
    ("beta", "--beta"),
    ("wall_mu", "--wall-mu"),
    ("nodes", "--nodes"),
)

__all__ = [
    "MAX_FWALL",
    "MAX_KS",
    "MAX_ROUGHNESS",
    "MAX_VISCOSITY",
    "add_ehl",
    "add_stribeck",
    "run_ehl",
    "run_stribeck",
]


def _add_ehl_flags(p: argparse.ArgumentParser) -> None:
    """Model inputs of the Winkler-EHL model (defaults: thesis Table 5.1)."""
    g = p.add_argument_group("EHL inputs (defaults: thesis Table 5.1)")
    src = g.add_mutually_exclusive_group()
    src.add_argument(
        "--fwall", type=_wall_force, help=f"wall force [N/m] (410; at most {MAX_FWALL:g})"
    )
    src.add_argument(
        "--from-wall-force",
        metavar="DISK",
        default=None,
        help="take fwall and beta from the analytical wall force model of DISK "
        "(bh-53, ...) at --oversize with --wall-mu, E, nu",
    )
    g.add_argument("--beta", type=positive("--beta"), help="arc angle [rad] (0.6929)")
    g.add_argument(
        "--oversize",
        type=positive("--oversize"),
        default=1.0,
        help="oversize for --from-wall-force, the disk's with stribeck --model fe [%%] (1)",
    )
    g.add_argument(
        "--wall-mu",
        type=mu_value("--wall-mu"),
        default=None,
        help="friction coefficient of the wall force model (default: --mu-dry)",
    )
    g.add_argument(
        "--chamfer",
        type=finite("--chamfer", 0.0, 1.0),
        default=None,
        help="chamfer length [m] (0.005; the disk's with --from-wall-force and stribeck "
        "--model fe)",
    )
    g.add_argument(
        "--E",
        type=positive("--E", MAX_MODULUS),
        default=None,
        help="Young's modulus [Pa] (default 12.25 MPa, the thesis's disk material)",
    )
    g.add_argument(
        "--nu", type=finite("--nu", -1.0, 0.5), default=0.45, help="Poisson's ratio [-]"
    )
    g.add_argument("--ks", type=positive("--ks", MAX_KS), default=0.0115, help="GW number Ks [-]")
    g.add_argument(
        "--sigma",
        type=positive("--sigma", MAX_ROUGHNESS),
        default=6.7e-6,
        help="wall roughness sigma [m]",
    )
    g.add_argument(
        "--mu-dry", type=mu_value("--mu-dry"), default=0.9, help="dry friction coefficient [-]"
    )
    g.add_argument(
        "--eta", type=positive("--eta", MAX_VISCOSITY), default=1e-3, help="viscosity [Pa s]"
    )
    g.add_argument(
        "--dp",
        type=finite("--dp", -MAX_PRESSURE, MAX_PRESSURE),
        default=0.0,
        help="pressure drop over the gap [Pa]",
    )
    g.add_argument(
        "--nodes",
        type=whole("--nodes", *NODES),
        default=400,
        help=f"mesh nodes on the footprint ({NODES[0]} to {NODES[1]})",
    )


def _wall_force(text: str) -> float:
    """argparse type: a wall force in (0, MAX_FWALL] N/m."""
    v = positive("--fwall")(text)
    if v > MAX_FWALL:
        raise argparse.ArgumentTypeError(
            f"--fwall (the wall force) must be at most {MAX_FWALL:g} N/m, got {text}"
        )
    return v


def _ehl_params(args):
    from pigfem.lubrication import EHLParams

    args.E = young_from_args(args, "ehl")
    kw = {
        "E": args.E,
        "nu": args.nu,
        "Ks": args.ks,
        "sigma": args.sigma,
        "mu_dry": args.mu_dry,
        "eta": args.eta,
        "dp": args.dp,
    }
    if args.from_wall_force:
        from pigfem.analytical.wall import wall_force
        from pigfem.core.sealing_disk import get_disk

        if args.beta is not None:
            raise InputError("--beta comes from the wall force model with --from-wall-force")
        disk = get_disk(args.from_wall_force, chamfer=args.chamfer)
        mu = args.mu_dry if args.wall_mu is None else args.wall_mu
        wf = wall_force(disk, args.oversize, E=args.E, nu=args.nu, mu=mu)
        return EHLParams.from_wall_force(wf, chamfer=disk.chamfer, **kw)
    return EHLParams(
        fwall=410.0 if args.fwall is None else args.fwall,
        beta=0.6929 if args.beta is None else args.beta,
        chamfer=0.005 if args.chamfer is None else args.chamfer,
        **kw,
    )


def add_ehl(sub) -> None:
    p = sub.add_parser("ehl", help="Winkler-EHL lubrication at one pig speed (thesis Ch. 5)")
    p.add_argument(
        "--speed",
        type=finite("--speed"),
        required=True,
        help="pig speed u >= 0 [m/s]",
    )
    _add_ehl_flags(p)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_ehl)


def run_ehl(args) -> int:
    from pigfem.lubrication import solve_ehl

    if not 0.0 <= args.speed <= MAX_SPEED:
        raise InputError(
            f"--speed (the pig speed) must lie in [0, {MAX_SPEED:g}] m/s, got {args.speed:g}"
        )
    params = _ehl_params(args)
    sol = solve_ehl(params, args.speed, n_nodes=args.nodes)
    g = sol.geometry
    payload = {
        **sol.summary(),
        "fwall": params.fwall,
        "beta": params.beta,
        "chamfer": params.chamfer,
        "delta_o": g.delta_o,
        "a_minus": g.a_minus,
        "a_plus": g.a_plus,
        "a": g.a,
    }
    payload["inputs"] = _ehl_inputs(args, params)

    def table() -> str:
        keys = [
            "speed",
            "fwall",
            "beta",
            "delta_o",
            "film_height_max",
            "film_height_min",
            "mu",
            "friction_asperity",
            "friction_fluid",
            "force_conservation",
            "iterations",
            "residual",
            "runtime_s",
        ]
        return (
            assumed_line(payload["inputs"])
            + "\n"
            + format_table(["quantity", "value"], [[k, payload[k]] for k in keys])
        )

    emit(args, payload, table)
    return 0


def _ehl_inputs(args, params) -> dict:
    """What ``pigfem ehl`` assumed (``inputs``), defaults included."""
    from pigfem.core.constants import E_THESIS

    if args.from_wall_force:
        load = (
            f"fwall {params.fwall:.4g} N/m and beta {params.beta:.4g} rad from the wall force "
            f"model of {args.from_wall_force} at {args.oversize:g} % oversize"
        )
    else:
        load = f"fwall {params.fwall:.4g} N/m, beta {params.beta:.4g} rad (thesis Table 5.1)"
    return assumed(
        material=f"Winkler layer with Greenwood-Williamson asperities, Ks {params.Ks:g}",
        E=float(params.E),
        E_source="thesis material modulus (default)" if params.E == E_THESIS else "given",
        nu=float(params.nu),
        mu=float(params.mu_dry),
        load=load,
        chamfer=float(params.chamfer),
        sigma=float(params.sigma),
        eta=float(params.eta),
        mesh=f"{args.nodes} nodes on the footprint",
    )


def add_stribeck(sub) -> None:
    from pigfem.cli.fe_ehl import add_fe_stribeck_flags

    p = sub.add_parser(
        "stribeck",
        help="Stribeck curve mu(speed): Winkler-EHL (thesis Fig. 5.7) or the lubricated FE disk",
    )
    p.add_argument(
        "--model",
        choices=STRIBECK_MODELS,
        default="winkler",
        help="winkler: the Winkler film on the analytical footprint (thesis Ch. 5); fe: "
        "the film on the deformed FE disk in the pipe by speed continuation from the dry "
        "contact (needs --disk; --oversize, --chamfer, --clamping set its state) "
        "(default winkler)",
    )
    p.add_argument(
        "--speed-min", type=positive("--speed-min", MAX_SPEED), default=1e-3, help="[m/s]"
    )
    p.add_argument(
        "--speed-max", type=positive("--speed-max", MAX_SPEED), default=1e2, help="[m/s]"
    )
    p.add_argument(
        "--points",
        type=whole("--points", 2, MAX_POINTS),
        default=50,
        help=f"speeds, log-spaced (2 to {MAX_POINTS})",
    )
    _add_ehl_flags(p)
    # None marks "not given", so that the FE model can refuse it
    p.set_defaults(nodes=None)
    add_fe_stribeck_flags(p)
    p.add_argument(
        "--plot",
        metavar="FILE.png",
        default=None,
        help="plot of mu (winkler: log-log against eta u/Fwall; fe: against the speed)",
    )
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_stribeck)


def run_stribeck(args) -> int:
    import numpy as np

    from pigfem.cli.fe_ehl import FE_STRIBECK_FLAGS, run_fe_stribeck
    from pigfem.lubrication import plot_stribeck, stribeck

    if args.points < 2 or not args.speed_max > args.speed_min:
        raise InputError("need --points >= 2 and --speed-max > --speed-min")
    other = WINKLER_STRIBECK_FLAGS if args.model == "fe" else FE_STRIBECK_FLAGS
    given = [flag for attr, flag in other if getattr(args, attr) not in (None, False)]
    if given:
        raise InputError(
            f"stribeck --model {args.model} does not take {', '.join(given)} "
            f"(flags of --model {'winkler' if args.model == 'fe' else 'fe'})"
        )
    if args.plot:
        check_output(args.plot, "--plot", (".png", ".pdf", ".svg"))
    speeds = np.geomspace(args.speed_min, args.speed_max, args.points)
    if args.model == "fe":
        return run_fe_stribeck(args, speeds)
    params = _ehl_params(args)
    curve = stribeck(params, speeds, n_nodes=args.nodes or STRIBECK_NODES)
    if args.plot:
        plot_stribeck(curve, args.plot)
    payload = {**curve.to_dict(), "plot": args.plot}

    def table() -> str:
        rows = [
            [u, lam, m, ma, mf, c]
            for u, lam, m, ma, mf, c in zip(
                curve.speed,
                curve.lubrication,
                curve.mu,
                curve.mu_asperity,
                curve.mu_fluid,
                curve.force_conservation,
                strict=True,
            )
        ]
        head = ["speed [m/s]", "eta u/Fwall [m]", "mu", "mu asperity", "mu fluid", "Fwall/int Pt"]
        return format_table(head, rows) + f"\n\n{curve.runtime_s:.3g} s"

    emit(args, payload, table)
    return 0
