"""``pigfem mesh``, ``disk``, ``correction`` and ``hertz``: the finite element models."""

from __future__ import annotations

import sys

from pigfem.cli.common import (
    _Parser,
    add_disk_flags,
    add_material_flags,
    disk_from_args,
    emit,
    format_table,
    positive,
    young_from_args,
)
from pigfem.core.errors import InputError

__all__ = [
    "add_correction",
    "add_disk",
    "add_hertz",
    "add_mesh",
    "run_correction",
    "run_disk",
    "run_hertz",
    "run_mesh",
]


def add_mesh(sub) -> None:
    p = sub.add_parser("mesh", help="gmsh meshes with named boundaries (cached in meshes/)")
    geo = p.add_subparsers(dest="geometry", required=True, parser_class=_Parser)

    def common(q, refine: int | None) -> None:
        q.add_argument(
            "--size",
            type=positive("--size"),
            default=None,
            help="element size away from refined features [m]",
        )
        if refine is not None:
            q.add_argument(
                "--refine",
                type=int,
                default=refine,
                help=f"halvings of the size at refined features (default {refine})",
            )
        q.add_argument("--element", choices=("triangle", "quad"), default="triangle")
        q.add_argument(
            "--out",
            default=None,
            metavar="FILE",
            help="write the mesh (.msh as gmsh 2.2 with tags, .vtu, ...)",
        )
        q.add_argument("--cache-dir", default=None, help="mesh cache (default meshes/)")
        q.add_argument("--no-cache", action="store_true", help="neither read nor write the cache")
        q.add_argument("--json", action="store_true")
        q.set_defaults(func=run_mesh)

    d = geo.add_parser("disk", help="sealing disk cross-section in (r, z)")
    add_disk_flags(d)
    common(d, 2)
    r = geo.add_parser("rectangle", help="L x h rectangle (cantilever, Lame section)")
    r.add_argument("--length", type=positive("--length"), required=True, help="L [m]")
    r.add_argument("--height", type=positive("--height"), required=True, help="h [m]")
    r.add_argument(
        "--origin",
        type=float,
        nargs=2,
        default=(0.0, 0.0),
        metavar=("R", "Z"),
        help="lower-left corner [m]",
    )
    common(r, None)
    c = geo.add_parser("half-cylinder", help="half cylinder with a refined contact arc (Hertz)")
    c.add_argument("--radius", type=positive("--radius"), required=True, help="R [m]")
    c.add_argument(
        "--contact-width",
        type=positive("--contact-width"),
        default=None,
        help="half-width of the refined arc [m] (default R/4)",
    )
    c.add_argument("--quarter", action="store_true", help="mesh x >= 0 with a symmetry group")
    common(c, 3)


def run_mesh(args) -> int:
    from pigfem.mesh import geometry as mesh

    opts = {"element": args.element, "cache_dir": args.cache_dir, "use_cache": not args.no_cache}
    if args.geometry == "disk":
        if args.disk is None and args.rs is None:
            raise InputError("give --disk NAME (e.g. bh-53) or the geometry flags")
        res = mesh.disk_mesh(disk_from_args(args), args.size, args.refine, **opts)
    elif args.geometry == "rectangle":
        res = mesh.rectangle_mesh(
            args.length, args.height, args.size, origin=tuple(args.origin), **opts
        )
    else:
        res = mesh.half_cylinder_mesh(
            args.radius,
            args.size,
            args.refine,
            contact_width=args.contact_width,
            quarter=args.quarter,
            **opts,
        )
    out = str(res.write(args.out)) if args.out else None
    info = res.info
    facets = {k: int(v.size) for k, v in res.mesh.boundaries.items()}
    payload = {
        "geometry": args.geometry,
        "mesh": info.to_dict(),
        "boundary_facets": facets,
        "out": out,
    }

    def table() -> str:
        rows = [
            ["nodes", info.nodes],
            ["elements", f"{info.elements} {info.element}s"],
            ["min angle [deg]", info.min_angle_deg],
            ["size [m]", info.size],
            ["fine size [m]", info.fine_size],
            ["cache hit", info.cache_hit],
        ]
        rows += [[f"{k} facets", n] for k, n in facets.items()]
        rows.append(["written", out or "-"])
        return format_table([f"{args.geometry} mesh", "value"], rows)

    emit(args, payload, table)
    return 0


def add_disk(sub) -> None:
    p = sub.add_parser("disk", help="axisymmetric disk FEM: Fcirc vs oversize (thesis Ch. 3.2)")
    add_disk_flags(p)
    p.add_argument(
        "--oversize",
        type=positive("--oversize"),
        nargs="+",
        required=True,
        metavar="PCT",
        help="increasing oversizes [%%]",
    )
    p.add_argument("--mu", type=float, default=0.3, help="friction coefficient [-]")
    add_material_flags(p)
    p.add_argument("--C10", type=float, help="Mooney-Rivlin C10 [Pa] (with --C01)")
    p.add_argument("--C01", type=float, help="Mooney-Rivlin C01 [Pa]")
    p.add_argument(
        "--E",
        type=positive("--E"),
        default=None,
        help="Young's modulus [Pa] (default 12.25 MPa, the thesis's disk material)",
    )
    p.add_argument("--nu", type=float, default=0.45, help="Poisson's ratio [-]")
    p.add_argument(
        "--load",
        choices=("tip", "contact"),
        default="tip",
        help="tip: the thesis's rim load; contact: a rigid pipe wall",
    )
    p.add_argument(
        "--measure",
        choices=("outermost", "load_point"),
        default="outermost",
        help="where the oversize is measured",
    )
    p.add_argument("--size", type=positive("--size"), default=None, help="element size [m]")
    p.add_argument("--out", default=None, help="write the deformed states (.vtu via meshio)")
    p.add_argument("--verbose", action="store_true", help="print Newton residual norms")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_disk)


def _disk_material(args):
    from pigfem.core.inputs import material_from, material_name

    args.material = material_name(args.material)
    if (args.C10 is None) != (args.C01 is None) or (
        args.C10 is not None and args.material != "mooney-rivlin"
    ):
        raise InputError("--C10 and --C01 go together, with --material mooney-rivlin")
    E = young_from_args(args, "fem")
    return material_from(args.material, E, args.nu, C10=args.C10, C01=args.C01)


def run_disk(args) -> int:
    import time

    from pigfem.fem.disk.tip import DiskModel, TipLoad
    from pigfem.fem.newton import NewtonOptions

    t0 = time.perf_counter()
    disk = disk_from_args(args)
    material = _disk_material(args)
    if args.load == "contact":
        from pigfem.fem.disk.pipe import PipeContact, PipeContactModel

        model = PipeContactModel(disk, material, PipeContact(args.mu), size=args.size)
        kw = {}
    else:
        model = DiskModel(disk, material, TipLoad(args.mu), size=args.size)
        kw = {"measure": args.measure}

    def progress(i, pt):
        if not args.json:
            print(
                f"  {pt.oversize_pct:7.3f} %  fcirc {pt.fcirc:10.4g} N/rad  "
                f"({pt.newton_iterations} Newton iterations)",
                file=sys.stderr,
                flush=True,
            )

    sw = model.sweep(
        args.oversize,
        keep_states=args.out is not None,
        progress=progress,
        options=NewtonOptions(verbose=args.verbose),
        **kw,
    )
    keys = (
        "oversize_pct",
        "fcirc",
        "fwall",
        "ffriction",
        "faxial",
        "rim_dr",
        "rim_dz",
        "rim_rotation",
        "newton_iterations",
    )
    rows = [{k: r[k] for k in keys} for r in sw.rows()]
    payload = {
        "material": args.material,
        "load": args.load,
        "results": rows,
        "dofs": sw.dofs,
        "runtime_s": time.perf_counter() - t0,
    }
    if args.out:
        payload["out"] = str(_write_states(model, sw, args.out))

    def table() -> str:
        head = [
            "oversize [%]",
            "fcirc [N/rad]",
            "fwall [N/m]",
            "ffriction [N/m]",
            "faxial [N]",
            "rim dr [m]",
            "rim dz [m]",
            "rotation [rad]",
            "Newton it.",
        ]
        text = format_table(head, [[r[k] for k in keys] for r in rows])
        return text + f"\n{sw.dofs} DOFs, {payload['runtime_s']:.2f} s"

    emit(args, payload, table)
    return 0


def _write_states(model, sw, out):
    """Deformed states as point data on the mesh (one file; fields per oversize)."""
    from pathlib import Path

    import meshio
    import numpy as np

    mesh = model.problem.mesh
    pts = np.column_stack([mesh.p.T, np.zeros(mesh.p.shape[1])])
    data = {}
    for pt, x in zip(sw.points, sw.states, strict=True):
        u = model.vertex_displacement(x)
        tag = f"{pt.oversize_pct:.3f}pct"
        data[f"u_{tag}"] = np.column_stack([u.T, np.zeros(u.shape[1])])
        data[f"von_mises_{tag}"] = model.von_mises(x)
    path = Path(out)
    if path.suffix not in (".vtu", ".vtk", ".xdmf"):
        raise InputError("--out must end in .vtu, .vtk or .xdmf")
    meshio.write(path, meshio.Mesh(pts, [("triangle", mesh.t.T)], point_data=data))
    return path


def add_correction(sub) -> None:
    p = sub.add_parser("correction", help="derive the FEM / analytical correction factor")
    add_material_flags(p, choices=("hencky", "svk", "neo-hooke", "mooney-rivlin"))
    p.add_argument(
        "--oversize",
        type=positive("--oversize"),
        nargs="+",
        default=[1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
        metavar="PCT",
    )
    p.add_argument("--measure", choices=("outermost", "load_point"), default="outermost")
    p.add_argument("--size", type=positive("--size"), default=None, help="element size [m]")
    p.add_argument("--workers", type=int, default=1, help="parallel processes")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_correction)


def run_correction(args) -> int:
    from pigfem.core.inputs import material_name
    from pigfem.studies.correction import correction_study

    args.material = material_name(args.material)

    def progress(c):
        if not args.json:
            print(
                f"  clamping {c.clamping:.4f}, t {c.thickness * 1e3:g} mm: "
                f"{len(c.fcirc_fem)} points, {c.runtime_s:.1f} s",
                file=sys.stderr,
            )

    kw = {"oversizes_pct": args.oversize, "size": args.size, "measure": args.measure}
    if args.workers > 1:
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(args.workers) as ex:
            study = correction_study(args.material, executor=ex, **kw)
    else:
        study = correction_study(args.material, progress=progress, **kw)
    d = study.to_dict()
    payload = {
        "material": d["material"],
        "measure": d["measure"],
        "correction_factor": d["correction_factor"],
        "constant": d["constant"],
        "spread": d["spread"],
        "runtime_s": d["runtime_s"],
        "cases": [
            {
                k: c[k]
                for k in (
                    "clamping",
                    "thickness",
                    "oversize_pct",
                    "fcirc_fem",
                    "fcirc_analytical",
                    "ratio",
                    "failure",
                )
            }
            for c in d["cases"]
        ],
    }

    def table() -> str:
        rows = [
            [
                c["clamping"],
                c["thickness"],
                len(c["ratio"]),
                min(c["ratio"]) if c["ratio"] else "",
                max(c["ratio"]) if c["ratio"] else "",
                (c["failure"] or "")[:60],
            ]
            for c in payload["cases"]
        ]
        text = format_table(
            ["clamping", "t [m]", "points", "ratio min", "ratio max", "stopped"], rows
        )
        sp = payload["spread"]
        return (
            text + f"\n\ncorrection factor C = {payload['correction_factor']:.4f} "
            f"({study.material}, oversize at the {study.measure} point); ratios "
            f"{sp['min']:.3f}-{sp['max']:.3f}, CV {sp['cv']:.3f}; "
            + ("constant" if study.constant else "not constant")
            + " within 5 %"
            + " (thesis: 1.45, constant)"
        )

    emit(args, payload, table)
    return 0


def add_hertz(sub) -> None:
    p = sub.add_parser(
        "hertz", help="Hertz cylinder by FEM: R = 2 m on a rigid flat (thesis App. D.2)"
    )
    # Hertz's closed form is small-strain: the linear material is this check's default
    p.add_argument("--material", default="linear", choices=("linear", "svk", "mooney-rivlin"))
    p.add_argument(
        "--size", type=positive("--size"), default=0.1, help="element size off the contact [m]"
    )
    p.add_argument(
        "--indentation",
        type=positive("--indentation"),
        nargs="+",
        default=(0.02, 0.05, 0.1, 0.2, 0.3, 0.5),
        metavar="M",
        help="increasing indentations of the cylinder's cut face [m]",
    )
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_hertz)


def run_hertz(args) -> int:
    from pigfem.fem.hertz import HertzFEM

    deltas = [float(d) for d in args.indentation]
    model = HertzFEM(args.material, size=args.size, max_indentation=max(deltas))
    keys = (
        "indentation",
        "force",
        "half_width",
        "peak_pressure",
        "half_width_hertz",
        "peak_pressure_hertz",
        "radius",
        "E",
        "nu",
    )
    rows = [{k: p.row()[k] for k in keys} for p in model.run(deltas)]
    payload = {"material": args.material, "size": args.size, "dofs": model.dofs, "results": rows}

    def table():
        head = ["delta [m]", "F [N/m]", "a [m]", "a Hertz", "p0 [Pa]", "p0 Hertz"]
        body = [
            [
                r["indentation"],
                r["force"],
                r["half_width"],
                r["half_width_hertz"],
                r["peak_pressure"],
                r["peak_pressure_hertz"],
            ]
            for r in rows
        ]
        return format_table(head, body)

    emit(args, payload, table)
    return 0
