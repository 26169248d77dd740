"""``pigfem fe-ehl``: lubricated finite element contact (soft EHL on the deformed body).

``pigfem fe-ehl cylinder`` solves an elastic cylinder on a sliding rigid flat through a
lubricant film; ``pigfem fe-ehl disk`` the sealing disk in the pipe sliding on its film,
continued in speed from the dry pipe contact.
"""

from __future__ import annotations

import sys
import time

from pigfem.cli.common import (
    MAX_PRESSURE,
    MAX_SPEED,
    _Parser,
    add_disk_flags,
    add_material_flags,
    disk_from_args,
    emit,
    finite,
    format_table,
    length,
    mu_value,
    positive,
    whole,
    young_from_args,
)
from pigfem.cli.ehl import MAX_FWALL, MAX_KS, MAX_ROUGHNESS, MAX_VISCOSITY
from pigfem.core.inputs import MAX_MODULUS

__all__ = ["add_fe_ehl", "run_fe_ehl"]


def _film_flags(p, *, eta: float, sigma: float, Ks: float, mu_dry: float) -> None:
    p.add_argument(
        "--speed",
        type=positive("--speed", MAX_SPEED),
        nargs="+",
        required=True,
        metavar="U",
        help="sliding (pig) speed [m/s]; several: a Stribeck curve by one continuation",
    )
    p.add_argument(
        "--viscosity",
        type=positive("--viscosity", MAX_VISCOSITY),
        default=eta,
        help=f"[Pa s] (default {eta})",
    )
    p.add_argument(
        "--sigma",
        type=positive("--sigma", MAX_ROUGHNESS),
        default=sigma,
        help=f"roughness [m] (default {sigma})",
    )
    p.add_argument(
        "--Ks",
        type=finite("--Ks", 0.0, MAX_KS),
        default=Ks,
        help=f"Greenwood-Williamson number [-] (default {Ks})",
    )
    p.add_argument(
        "--mu-dry",
        type=mu_value("--mu-dry"),
        default=mu_dry,
        help=f"asperity friction coefficient [-] (default {mu_dry})",
    )
    p.add_argument("--json", action="store_true")
    p.add_argument(
        "--no-progress", action="store_true", help="no line per converged speed on stderr"
    )


def add_fe_ehl(sub) -> None:
    p = sub.add_parser(
        "fe-ehl", help="lubricated FE contact: film, pressure, wall force and mu(speed)"
    )
    geo = p.add_subparsers(dest="model", required=True, parser_class=_Parser)
    c = geo.add_parser("cylinder", help="elastic cylinder on a sliding rigid flat (plane strain)")
    c.add_argument("--radius", type=length("--radius"), required=True, help="cylinder radius [m]")
    c.add_argument(
        "--E", type=positive("--E", MAX_MODULUS), required=True, help="Young's modulus [Pa]"
    )
    c.add_argument("--nu", type=finite("--nu", -1.0, 0.5), default=0.45, help="Poisson's ratio")
    c.add_argument("--load", type=positive("--load", MAX_FWALL), required=True, help="load [N/m]")
    c.add_argument(
        "--refine", type=whole("--refine", 1, 8), default=4, help="halvings on the film arc"
    )
    # smooth surfaces unless asked: the classical EHL line contact
    _film_flags(c, eta=1e-3, sigma=1e-7, Ks=0.0, mu_dry=0.0)
    c.set_defaults(func=run_fe_ehl)
    d = geo.add_parser("disk", help="the sealing disk in the pipe on its lubricant film")
    add_disk_flags(d)
    d.add_argument("--oversize", type=positive("--oversize"), required=True, help="oversize [%%]")
    add_material_flags(d)
    d.add_argument(
        "--E", type=positive("--E", MAX_MODULUS), default=None, help="Young's modulus [Pa]"
    )
    d.add_argument("--nu", type=finite("--nu", -1.0, 0.5), default=0.45, help="Poisson's ratio")
    d.add_argument(
        "--dp",
        type=finite("--dp", -MAX_PRESSURE, MAX_PRESSURE),
        default=0.0,
        help="pressure drop over the disk [Pa]",
    )
    d.add_argument(
        "--size", type=length("--size"), default=None, help="element size [m] (default t/3)"
    )
    # the thesis's rough rim (Table 5.1) in water
    _film_flags(d, eta=1e-3, sigma=6.7e-6, Ks=0.0115, mu_dry=0.9)
    d.set_defaults(func=run_fe_ehl)


def _progress(args, label):
    def report(speed, q, its):
        if not args.no_progress:
            print(f"  {speed:10.4g} m/s  ({its} Newton iterations)", file=sys.stderr, flush=True)

    if not args.no_progress:
        print(label, file=sys.stderr, flush=True)
    return report


def _fluid_share(q) -> float:
    """The share of the load the film carries [-] (a disk record has it, a cylinder's has
    the fluid load)."""
    share = getattr(q, "fluid_share", None)
    return share if share is not None else q.fluid_load / q.load


def run_fe_ehl(args) -> int:
    t0 = time.perf_counter()
    if args.model == "cylinder":
        from pigfem.fem.lubricated.cylinder import LubricatedCylinder

        model = LubricatedCylinder(
            args.radius,
            args.E,
            args.nu,
            args.load,
            eta=args.viscosity,
            sigma=args.sigma,
            Ks=args.Ks,
            mu_dry=args.mu_dry,
            refine=args.refine,
        )
        report = _progress(args, f"fe-ehl cylinder: {model.dofs} DOFs ...")
        results = model.run(sorted(args.speed), progress=report)
        r = results[-1]
        payload = r.summary()
        payload.update(inputs={"radius": args.radius, "E": args.E, "nu": args.nu})
        rows = [["h_min [m]", r.h_min], ["h_central [m]", r.h_central], ["mu [-]", r.mu]]
        rows += [["load [N/m]", r.load], ["iterations", r.iterations], ["dofs", r.dofs]]
    else:
        from pigfem.core.inputs import material_from, material_name
        from pigfem.fem.lubricated.disk import LubricatedDisk

        disk = disk_from_args(args)
        args.material = material_name(args.material)
        material = material_from(args.material, young_from_args(args, "fem"), args.nu)
        model = LubricatedDisk(
            disk,
            material,
            args.oversize,
            eta=args.viscosity,
            sigma=args.sigma,
            Ks=args.Ks,
            mu_dry=args.mu_dry,
            dp=args.dp,
            size=args.size,
        )
        report = _progress(args, f"fe-ehl disk: {model.dofs} DOFs, dry contact first ...")
        results = model.run(sorted(args.speed), progress=report)
        r = results[-1]
        payload = r.summary()
        payload.update(oversize_pct=args.oversize, material=args.material)
        rows = [["fwall [N/m]", r.fwall], ["fcirc [N/rad]", r.fcirc], ["mu [-]", r.mu]]
        rows += [["ffriction [N/m]", r.ffriction], ["h_min [m]", r.h_min]]
        rows += [["contact_length [m]", r.contact_length], ["iterations", r.iterations]]
    payload["runtime_s"] = time.perf_counter() - t0
    if len(results) == 1:
        emit(args, payload, lambda: format_table(["quantity", "value"], rows))
        return 0
    # a Stribeck curve: every speed's record, the top-level keys those of the fastest
    payload["curve"] = [
        {k: v for k, v in q.summary().items() if k not in ("z", "h", "p")} for q in results
    ]
    head = ["speed [m/s]", "mu [-]", "fwall [N/m]", "h_min [m]", "fluid share", "iterations"]
    table = [[q.speed, q.mu, q.load, q.h_min, _fluid_share(q), q.iterations] for q in results]
    emit(args, payload, lambda: format_table(head, table))
    return 0
