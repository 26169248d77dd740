"""``pigfem ehl`` and ``pigfem stribeck``: the Winkler soft-EHL lubrication model."""

from __future__ import annotations

import argparse

from pigfem.cli.common import emit, format_table, positive, young_from_args
from pigfem.core.errors import InputError

__all__ = ["add_ehl", "add_stribeck", "run_ehl", "run_stribeck"]


def _add_ehl_flags(p: argparse.ArgumentParser) -> None:
    """Model inputs of the Winkler-EHL model (defaults: thesis Table 5.1)."""
    g = p.add_argument_group("EHL inputs (defaults: thesis Table 5.1)")
    src = g.add_mutually_exclusive_group()
    src.add_argument("--fwall", type=positive("--fwall"), help="wall force [N/m] (410)")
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
        help="oversize for --from-wall-force [%%] (1)",
    )
    g.add_argument(
        "--wall-mu",
        type=float,
        default=None,
        help="friction coefficient of the wall force model (default: --mu-dry)",
    )
    g.add_argument(
        "--chamfer",
        type=float,
        default=None,
        help="chamfer length [m] (0.005; the disk's with --from-wall-force)",
    )
    g.add_argument(
        "--E",
        type=positive("--E"),
        default=None,
        help="Young's modulus [Pa] (default 12.25 MPa, the thesis's disk material)",
    )
    g.add_argument("--nu", type=float, default=0.45, help="Poisson's ratio [-]")
    g.add_argument("--ks", type=positive("--ks"), default=0.0115, help="GW number Ks [-]")
    g.add_argument(
        "--sigma", type=positive("--sigma"), default=6.7e-6, help="wall roughness sigma [m]"
    )
    g.add_argument("--mu-dry", type=float, default=0.9, help="dry friction coefficient [-]")
    g.add_argument("--eta", type=positive("--eta"), default=1e-3, help="viscosity [Pa s]")
    g.add_argument("--dp", type=float, default=0.0, help="pressure drop over the gap [Pa]")
    g.add_argument("--nodes", type=int, default=400, help="mesh nodes on the footprint")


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
    p.add_argument("--speed", type=float, required=True, help="pig speed u >= 0 [m/s]")
    _add_ehl_flags(p)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_ehl)


def run_ehl(args) -> int:
    from pigfem.lubrication import solve_ehl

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
        return format_table(["quantity", "value"], [[k, payload[k]] for k in keys])

    emit(args, payload, table)
    return 0


def add_stribeck(sub) -> None:
    p = sub.add_parser("stribeck", help="Winkler-EHL Stribeck curve (thesis Fig. 5.7)")
    p.add_argument("--speed-min", type=positive("--speed-min"), default=1e-3, help="[m/s]")
    p.add_argument("--speed-max", type=positive("--speed-max"), default=1e2, help="[m/s]")
    p.add_argument("--points", type=int, default=50, help="speeds, log-spaced")
    _add_ehl_flags(p)
    p.add_argument("--plot", metavar="FILE.png", default=None, help="log-log plot of mu")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_stribeck)


def run_stribeck(args) -> int:
    import numpy as np

    from pigfem.lubrication import plot_stribeck, stribeck

    if args.points < 2 or not args.speed_max > args.speed_min:
        raise InputError("need --points >= 2 and --speed-max > --speed-min")
    params = _ehl_params(args)
    speeds = np.geomspace(args.speed_min, args.speed_max, args.points)
    curve = stribeck(params, speeds, n_nodes=args.nodes)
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
