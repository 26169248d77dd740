"""``pigfem mesh``, ``disk`` and ``hertz``: the finite element models."""

from __future__ import annotations

import sys

from pigfem.cli.common import (
    OVERSIZE_DEFINITIONS,
    _Parser,
    add_disk_flags,
    add_material_flags,
    assumed,
    assumed_line,
    check_folder,
    check_output,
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
from pigfem.core.errors import InputError
from pigfem.core.inputs import MAX_MODULUS

#: default largest disk mesh [unknowns]: 64k unknowns take about a minute per oversize
#: target on two cores (bh-53 at 0.0005 m, measured)
MAX_DOFS = 50_000
#: the P2 disk mesh's unknowns per cross-section area over size squared, and its constant
#: part from the refined corners (fitted on bh-53 at sizes 0.004, 0.002 and 0.0005 m)
DOFS_PER_AREA = 10.0
DOFS_BASE = 1000.0

__all__ = [
    "add_disk",
    "add_fe_material_flags",
    "add_hertz",
    "add_mesh",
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
            type=length("--size"),
            default=None,
            help="element size away from refined features [m]",
        )
        if refine is not None:
            q.add_argument(
                "--refine",
                type=whole("--refine", 0, 8),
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
    r.add_argument("--length", type=length("--length"), required=True, help="L [m]")
    r.add_argument("--height", type=length("--height"), required=True, help="h [m]")
    r.add_argument(
        "--origin",
        type=finite("--origin", -100.0, 100.0),
        nargs=2,
        default=(0.0, 0.0),
        metavar=("R", "Z"),
        help="lower-left corner [m]",
    )
    common(r, None)
    c = geo.add_parser("half-cylinder", help="half cylinder with a refined contact arc (Hertz)")
    c.add_argument("--radius", type=length("--radius"), required=True, help="R [m]")
    c.add_argument(
        "--contact-width",
        type=length("--contact-width"),
        default=None,
        help="half-width of the refined arc [m] (default R/4)",
    )
    c.add_argument("--quarter", action="store_true", help="mesh x >= 0 with a symmetry group")
    common(c, 3)


def run_mesh(args) -> int:
    from pigfem.mesh import geometry as mesh

    # output paths first: a bad one must not cost a mesh
    if args.out:
        import meshio

        common = (".msh", ".vtu", ".vtk", ".xdmf")
        others = sorted(set(meshio.extension_to_filetypes) - set(common))
        check_output(args.out, "--out", (*common, *others))
    if args.cache_dir and not args.no_cache:
        check_folder(args.cache_dir, "--cache-dir")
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
    p.add_argument("--mu", type=mu_value(), default=0.3, help="friction coefficient [-]")
    add_fe_material_flags(p)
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
    p.add_argument(
        "--size", type=length("--size"), default=None, help="element size [m] (default: t/3)"
    )
    p.add_argument(
        "--max-dofs",
        type=whole("--max-dofs", 100, 10_000_000),
        default=MAX_DOFS,
        metavar="N",
        help=f"refuse meshes with more unknowns (default {MAX_DOFS}, about a minute per "
        "oversize on two cores)",
    )
    p.add_argument("--out", default=None, help="write the deformed states (.vtu via meshio)")
    p.add_argument("--verbose", action="store_true", help="print Newton residual norms")
    p.add_argument(
        "--no-progress", action="store_true", help="no line per converged oversize on stderr"
    )
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_disk)


def add_fe_material_flags(p) -> None:
    """``--material``, ``--C10``/``--C01``, ``--E`` and ``--nu`` of a finite element disk
    (read back by :func:`_disk_material`)."""
    add_material_flags(p)
    p.add_argument(
        "--C10",
        type=finite("--C10", -MAX_MODULUS, MAX_MODULUS),
        help="Mooney-Rivlin C10 [Pa] (with --C01)",
    )
    p.add_argument(
        "--C01", type=finite("--C01", -MAX_MODULUS, MAX_MODULUS), help="Mooney-Rivlin C01 [Pa]"
    )
    p.add_argument(
        "--E",
        type=positive("--E", MAX_MODULUS),
        default=None,
        help="Young's modulus [Pa] (default 12.25 MPa, the thesis's disk material)",
    )
    p.add_argument(
        "--nu", type=finite("--nu", -1.0, 0.5), default=0.45, help="Poisson's ratio [-]"
    )


def _disk_material(args):
    from pigfem.core.inputs import material_from, material_name

    args.material = material_name(args.material)
    if (args.C10 is None) != (args.C01 is None) or (
        args.C10 is not None and args.material != "mooney-rivlin"
    ):
        raise InputError("--C10 and --C01 go together, with --material mooney-rivlin")
    E = young_from_args(args, "fem")
    return material_from(args.material, E, args.nu, C10=args.C10, C01=args.C01)


def _check_dofs(dofs: float, args, about: str) -> None:
    if dofs > args.max_dofs:
        raise InputError(
            f"the mesh of --size {args.size or 'default'} m has {about}{dofs:.0f} unknowns, more "
            f"than --max-dofs {args.max_dofs}; give a larger --size, or a larger --max-dofs "
            "to insist (the solve time grows faster than the unknowns)"
        )


def check_oversizes(oversizes, disks) -> None:
    """InputError unless the oversizes increase strictly and put each disk's pipe wall
    outside its spacer (checked before any mesh is built)."""
    from itertools import pairwise

    if any(b <= a for a, b in pairwise(oversizes)):
        shown = " ".join(f"{v:g}" for v in oversizes)
        raise InputError(f"--oversize values must increase strictly, got {shown}")
    for d in disks:
        d.pipe_radius(oversizes)


def run_disk(args) -> int:
    import time

    from pigfem.fem.disk.tip import DiskModel, TipLoad
    from pigfem.fem.newton import NewtonOptions

    t0 = time.perf_counter()
    if args.out:  # checked before the solve, which a bad path would otherwise lose
        check_output(args.out, "--out", (".vtu", ".vtk", ".xdmf"))
    disk = disk_from_args(args)
    material = _disk_material(args)
    check_oversizes(args.oversize, [disk])  # before the mesh and the DOF line
    if args.size is not None:
        # unknowns of the P2 disk mesh, fitted to bh-53 at 0.004-0.0005 m (within 15 %)
        est = DOFS_PER_AREA * (disk.rs - disk.ri) * disk.t / args.size**2 + DOFS_BASE
        _check_dofs(est, args, "about ")
    if args.load == "contact":
        from pigfem.fem.disk.pipe import PipeContact, PipeContactModel

        model = PipeContactModel(disk, material, PipeContact(args.mu), size=args.size)
        kw = {}
    else:
        model = DiskModel(disk, material, TipLoad(args.mu), size=args.size)
        kw = {"measure": args.measure}

    _check_dofs(model.dofs, args, "")
    inputs = _disk_inputs(args, disk, material, model)
    if not args.no_progress:
        print(
            f"disk: {len(args.oversize)} oversizes, {model.dofs} DOFs ...",
            file=sys.stderr,
            flush=True,
        )

    def progress(i, pt):
        if not args.no_progress:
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
        "inputs": inputs,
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
        text = assumed_line(inputs) + "\n" + text
        return text + f"\n{sw.dofs} DOFs, {payload['runtime_s']:.2f} s"

    emit(args, payload, table)
    return 0


def _disk_inputs(args, disk, material, model) -> dict:
    """What ``pigfem disk`` assumed (``inputs``), defaults included."""
    from pigfem.core.constants import E_THESIS

    if args.load == "contact":
        load, oversize = "rigid pipe wall, Coulomb friction", OVERSIZE_DEFINITIONS["contact"]
    else:
        load = "rim load: traction ramp on 0.3 t of the rim face at the front corner"
        oversize = OVERSIZE_DEFINITIONS[args.measure]
    E = getattr(material, "E", None)
    return assumed(
        disk,
        args.disk,
        material=args.material
        + ("" if args.C10 is None else f" (C10 {args.C10}, C01 {args.C01})"),
        E=float(args.E if args.E is not None else E if E is not None else E_THESIS),
        E_source="--E" if args.E is not None else "thesis material modulus (Ch. 3.2)",
        nu=float(args.nu),
        mu=float(args.mu),
        load=load,
        oversize_definition=oversize,
        mesh=f"element size {model.size:.4g} m"
        + (" (default t/3)" if args.size is None else "")
        + f", {model.dofs} DOFs",
    )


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


def add_hertz(sub) -> None:
    p = sub.add_parser(
        "hertz", help="Hertz cylinder by FEM: R = 2 m on a rigid flat (thesis App. D.2)"
    )
    # Hertz's closed form is small-strain: the linear material is this check's default
    p.add_argument("--material", default="linear", choices=("linear", "svk", "mooney-rivlin"))
    p.add_argument(
        "--size", type=length("--size"), default=0.1, help="element size off the contact [m]"
    )
    p.add_argument(
        "--indentation",
        type=length("--indentation"),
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
    first = rows[0] if rows else {}
    payload["inputs"] = assumed(
        material=args.material,
        E=first.get("E"),
        nu=first.get("nu"),
        mu=0.0,
        load="cylinder cut face pressed down by the indentation onto a rigid frictionless flat",
        radius=first.get("radius"),
        mesh=f"element size {args.size:g} m off the contact, {model.dofs} DOFs",
    )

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
        return assumed_line(payload["inputs"]) + "\n" + format_table(head, body)

    emit(args, payload, table)
    return 0
