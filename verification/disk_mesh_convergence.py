"""Mesh convergence of the disk FEM: Fcirc at 3 % oversize over a refinement ladder.

St.Venant-Kirchhoff, bh-53 (t = 15 mm, 53.25 % clamping), mu = 0.3, the default corner
load ramp. The error of each rung is taken against the finest mesh of the ladder; the
observed order is fitted over the other rungs. The spacer edge (where the axial support
ends) and the corner load end are r^(1/2)-type singularities, so Fcirc, a reaction-like
quantity, converges at about first order on these graded meshes, not at the P2 rate of a
smooth solution. The default mesh of DiskModel (size t/3) must be within 1 % of the finest.
"""

from __future__ import annotations

from pigfem.verify import Case

NAME = "disk_mesh_convergence"
T = 0.015
#: element sizes [m] per level; the last one is the reference
LADDERS = {"quick": (T, T / 2, T / 4, T / 8), "full": (T, T / 2, T / 4, T / 8, T / 16)}
#: singular spacer edge and load end: first order expected for Fcirc (module docstring)
EXPECTED_ORDER = 1.0
TOL_ORDER = 0.25
#: the mesh the quick level of every disk case uses must be this close to the finest
TOL_DEFAULT_MESH = 0.01


def compute(level: str):
    from pigfem.core.materials import StVenantKirchhoff
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.disk.tip import DiskModel, TipLoad
    from pigfem.verify import compare, order_result

    disk = get_disk("bh-53")
    mat = StVenantKirchhoff(12.25e6, 0.45)
    runs = []
    for size in LADDERS[level]:
        m = DiskModel(disk, mat, TipLoad(0.3), size=size)
        sw = m.sweep([3.0])
        runs.append((size, sw.points[0].fcirc, sw.runtime_s, m.dofs))
    default = DiskModel(disk, mat, TipLoad(0.3))
    f_default = default.sweep([3.0]).points[0].fcirc
    ref = runs[-1][1]
    results = []
    h, err = [], []
    for size, f, dt, dofs in runs[:-1]:
        e = abs(f - ref) / ref
        h.append(size)
        err.append(e)
        results.append(
            compare(
                NAME,
                "Fcirc at 3 % vs finest mesh [N/rad]",
                f,
                ref,
                TOL_DEFAULT_MESH,
                resolution=size,
                dofs=dofs,
                runtime_s=dt,
                source="finest rung of the ladder",
            )
        )
    results.append(
        order_result(
            NAME,
            "observed order of Fcirc [-]",
            h,
            err,
            EXPECTED_ORDER,
            TOL_ORDER,
            source="r^(1/2) singularities: first order",
        )
    )
    results.append(
        compare(
            NAME,
            "Fcirc, default mesh (size t/3) vs finest [N/rad]",
            f_default,
            ref,
            TOL_DEFAULT_MESH,
            dofs=default.dofs,
            source="finest rung of the ladder",
        )
    )
    series = {
        "ladder": {
            "size": [r[0] for r in runs],
            "fcirc": [r[1] for r in runs],
            "runtime_s": [r[2] for r in runs],
            "dofs": [r[3] for r in runs],
        }
    }
    return {"results": results, "series": series}


CASE = Case(
    name=NAME,
    title="Disk FEM mesh convergence of Fcirc at 3 % oversize",
    source="refinement ladder (finest rung as reference)",
    description=__doc__.split("\n\n", 1)[1].replace("\n", " "),
    tolerance_reason=(
        "Observed order within 0.25 of 1 (or above): singular spacer edge and load end. The "
        "default mesh, and every rung down to size t, within 1 % of the finest: the disk "
        "cases run on meshes of this range, so 1 % bounds the discretization error they "
        "carry."
    ),
    compute=compute,
    ladders=LADDERS,
)
