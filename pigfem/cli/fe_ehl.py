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
from pigfem.cli.types import MAX_FWALL, MAX_KS, MAX_ROUGHNESS, MAX_VISCOSITY
from pigfem.core.errors import InputError
from pigfem.core.inputs import MAX_MODULUS

__all__ = [
    "FE_STRIBECK_FLAGS",
    "add_fe_ehl",
    "add_fe_stribeck_flags",
    "lubricated_disk_from",
    "plot_fe_stribeck",
    "run_fe_ehl",
    "run_fe_stribeck",
]

#: the flags only ``pigfem stribeck --model fe`` takes, as (attribute, flag); each is None
#: (False for a switch) unless given, so that the Winkler model can refuse them
FE_STRIBECK_FLAGS = (
    ("disk", "--disk"),
    ("clamping", "--clamping"),
    ("material", "--material"),
    ("size", "--size"),
    ("rim_refine", "--rim-refine"),
    ("edge_radius", "--edge-radius"),
    ("no_progress", "--no-progress"),
)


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
    _rim_refine_flag(d)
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
        speeds = sorted(args.speed)
        _progress(args, "fe-ehl disk: dry contact first ...")
        model, _ = lubricated_disk_from(args, disk_from_args(args), eta=args.viscosity, Ks=args.Ks)
        report = _progress(args, f"fe-ehl disk: {model.dofs} DOFs")
        results = model.run(speeds, progress=report)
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


def _rim_refine_flag(p) -> None:
    # None: the model's default mesh (and a flag the Winkler Stribeck can refuse)
    p.add_argument(
        "--rim-refine",
        type=whole("--rim-refine", 1, 7),
        default=None,
        help="halvings of the element size at the rim (default: the lubricated disk's "
        "default mesh; finer rims are started by mesh sequencing from it)",
    )


def lubricated_disk_from(args, disk, *, eta: float, Ks: float):
    """The lubricated FE disk of the flags, and the model holding its dry contact.

    ``--material`` (normalized in ``args``), ``--E``, ``--nu``, ``--oversize``,
    ``--sigma``, ``--mu-dry``, ``--dp``, ``--size`` and ``--rim-refine``; the viscosity
    ``eta`` [Pa s] and the Greenwood-Williamson number ``Ks`` [-] are passed, as
    ``fe-ehl disk`` and ``stribeck --model fe`` spell their flags differently. A rim
    refined beyond the default is started by mesh sequencing
    (:func:`~pigfem.fem.lubricated.disk.refined_disk`). Returns ``(model, dry_model)``.
    """
    from pigfem.core.inputs import DEFAULT_MATERIAL, material_from, material_name
    from pigfem.fem.lubricated.disk import START_REFINE, refined_disk

    args.material = material_name(args.material or DEFAULT_MATERIAL)
    material = material_from(args.material, young_from_args(args, "fem"), args.nu)
    kw = dict(eta=eta, sigma=args.sigma, Ks=Ks, mu_dry=args.mu_dry, dp=args.dp)
    refine = args.rim_refine if args.rim_refine is not None else START_REFINE
    return refined_disk(disk, material, args.oversize, refine, size=args.size, **kw)


def add_fe_stribeck_flags(p) -> None:
    """The FE disk's own flags of ``pigfem stribeck --model fe`` (the speeds, the film and
    the material moduli are the Winkler model's flags); all None unless given."""
    g = p.add_argument_group("FE disk (--model fe only)")
    g.add_argument("--disk", default=None, help="thesis disk: bh-53, bh-62, bh-76, rosen-75, ...")
    g.add_argument("--clamping", type=finite("--clamping"), help="clamping rate rp/rs [-]")
    add_material_flags(g)
    g.add_argument("--size", type=length("--size"), default=None, help="element size [m] (t/3)")
    _rim_refine_flag(g)
    g.add_argument(
        "--edge-radius",
        type=finite("--edge-radius"),
        default=None,
        help="radius of the rounded front rim corner [m] (in place of --chamfer)",
    )
    g.add_argument(
        "--no-progress", action="store_true", help="no line per converged speed on stderr"
    )
    # None marks "not given", so that the Winkler model can refuse the flag
    p.set_defaults(material=None)


def run_fe_stribeck(args, speeds) -> int:
    """``pigfem stribeck --model fe``: the Stribeck curve of the lubricated FE disk.

    One continuation in speed from the dry pipe contact (solved first) through ``speeds``
    [m/s], a progress line per converged speed on stderr.
    """
    from pigfem.core.inputs import disk_from

    if args.disk is None:
        raise InputError("stribeck --model fe needs --disk NAME (bh-53, bh-76, ...)")
    t0 = time.perf_counter()
    disk = disk_from(
        args.disk, chamfer=args.chamfer, clamping=args.clamping, edge_radius=args.edge_radius
    )
    rim = (
        f"rounded {disk.edge_radius * 1e3:g} mm"
        if disk.edge_radius
        else f"chamfer {disk.chamfer * 1e3:g} mm"
    )
    _progress(
        args,
        f"stribeck (FE): {args.disk} at {args.oversize:g} % oversize, {rim}, "
        f"{len(speeds)} speeds, dry contact first ...",
    )
    model, dry_model = lubricated_disk_from(args, disk, eta=args.eta, Ks=args.ks)
    report = _progress(args, f"stribeck (FE): {model.dofs} DOFs")
    results = model.run([float(u) for u in speeds], progress=report)
    dry, _, dry_length, dry_time = dry_model.dry_state()
    fields = ("fwall", "ffriction", "h_min", "h_central", "fluid_share", "contact_length")
    payload = {
        "model": "fe",
        "disk": args.disk,
        "oversize_pct": float(args.oversize),
        "chamfer": float(disk.chamfer),
        "edge_radius": float(disk.edge_radius),
        "clamping": float(disk.clamping),
        "material": args.material,
        "speed": [r.speed for r in results],
        "lubrication": [args.eta * r.speed / r.fwall for r in results],
        "mu": [r.mu for r in results],
        **{k: [float(getattr(r, k)) for r in results] for k in fields},
        "iterations": [r.iterations for r in results],
        "point_runtime_s": [r.runtime_s for r in results],
        "mu_dry": float(args.mu_dry),
        "dry": {"fwall": float(dry.fwall), "contact_length": float(dry_length)},
        "dry_runtime_s": float(dry_time),
        "dofs": int(model.dofs),
        "runtime_s": time.perf_counter() - t0,
        "plot": args.plot,
    }
    if args.plot:
        title = f"FE soft-EHL Stribeck curve: {args.disk}, {args.oversize:g} % oversize, {rim}"
        plot_fe_stribeck(results, args.plot, mu_dry=args.mu_dry, title=title)

    def table() -> str:
        head = ["speed [m/s]", "eta u/Fwall [m]", "mu", "fwall [N/m]", "h_min [m]"]
        head += ["fluid share", "iterations"]
        rows = [
            [r.speed, lam, r.mu, r.fwall, r.h_min, r.fluid_share, r.iterations]
            for r, lam in zip(results, payload["lubrication"], strict=True)
        ]
        return (
            format_table(head, rows)
            + f"\n\ndry contact: fwall {dry.fwall:.4g} N/m ({dry_time:.3g} s); "
            f"{payload['runtime_s']:.3g} s in all, {model.dofs} DOFs"
        )

    emit(args, payload, table)
    return 0


def plot_fe_stribeck(results, path, *, mu_dry: float, title: str = ""):
    """``mu`` of the lubricated FE disk and the film's share of the wall force against the
    pig speed (log axis); ``results`` are :class:`~pigfem.fem.lubricated.disk.DiskEHL`
    records; returns ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    u = [r.speed for r in results]
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.semilogx(u, [r.mu for r in results], "ko-", ms=3, label="mu (FE disk)")
    ax.axhline(mu_dry, color="r", lw=0.8, label="mu dry")
    ax.set_xlabel("pig speed U [m/s]")
    ax.set_ylabel("coefficient of friction mu [-]")
    ax.grid(True, which="both", alpha=0.3)
    share = ax.twinx()
    share.semilogx(u, [r.fluid_share for r in results], "b--", label="film share of Fwall")
    share.set_ylabel("film share of the wall force [-]", color="b")
    lines = ax.get_legend_handles_labels()
    more = share.get_legend_handles_labels()
    ax.legend(lines[0] + more[0], lines[1] + more[1], fontsize=8, loc="lower left")
    ax.set_title(title or "FE soft-EHL Stribeck curve", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
