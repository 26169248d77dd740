"""Lubricated FE disk with a chamfered rim: the rim refinement ladder does not converge.

The Baker Hughes disk (bh-53, Hencky E = 12.25 MPa, nu = 0.45) at 3 % oversize with a 2 mm
chamfer on its front rim corner (``get_disk("bh-53", chamfer=0.002)``), water
(eta = 1e-3 Pa s) and the thesis's roughness (sigma 6.7 um, Ks 0.0115, mu_dry 0.9, Table
5.1), at 10 m/s. The rim is refined by halving its element size (``size`` 5 mm away from
it, ``refine`` 2 to 6: rim elements 1.25 to 0.078 mm); the first rung starts from the dry
pipe contact, each finer one from the state of the one before
(:func:`~pigfem.fem.lubricated.disk.mesh_ladder`). The observed order of each quantity
is fitted to the successive differences of the rungs and the Richardson extrapolation at
that order estimates the error of the finest rung and of the default mesh (the first).

Checks: every rung reaches 10 m/s with sane output (finite mu, positive wall force and
film). The orders and the errors against the extrapolation are reported, not checked:
the contact pressure at a sharp corner is at worst the flat punch's :math:`r^{-1/2}`
singularity (Johnson, Contact Mechanics, 1985, Sec. 2.8), which bounds the error of its
integrals at :math:`O(h^{1/2})` once asymptotic, and this ladder is not.

Findings (full level). The film on the chamfered rim is not mesh-converged on any mesh
tried. At 3 % the bh-53 rim has rotated about 35 degrees, less than the 45 degrees at
which the chamfer lies parallel to the wall, so the chamfer is a wedge of about 10 degrees
whose back edge (the 135-degree corner with the rim face) touches the wall: the lubricant
is dragged in over the converging chamfer and the load is carried within a few film nodes
of that corner. Halving the rim mesh four times raises Fwall from 1071 to 1414, 1616, 1849
and 2057 N/m, lowers mu from 0.84 to 0.53, 0.41, 0.31 and 0.24 and h_min (at the corner)
from 0.35 to 0.10 um, and raises the film's share of the wall force from 8 % to 74 %: the
increments of Fwall (344, 202, 232, 208 N/m) do not shrink (fitted order 0.20; mu 0.67,
h_min 1.1), and the extrapolations (Fwall 3474 N/m, mu 0.12) leave even the finest rung
41 % and a factor 2 off. A sixth rung (rim 0.039 mm) fails in Newton. The same ladder
with the corner rounded (``fe_ehl_convergence``, 5 mm radius) converges at second order:
a lubricated rim needs an edge the mesh resolves, and the FE mu of a chamfered rim is a
mesh-dependent upper bound, not a value. The quick level runs a cheap coarse sub-ladder
(size 15 mm, refine 1-3, rims coarser than the chamfer) whose numbers are reported only.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare

NAME = "fe_ehl_chamfer"
SOURCE = "rim refinement ladder of the lubricated FE disk (Richardson extrapolation)"
E, NU, OVERSIZE, CHAMFER, SPEED = 12.25e6, 0.45, 3.0, 0.002, 10.0
#: rungs (size [m], refine [-]): the rim element size size / 2^refine halves per rung
LADDERS = {
    "quick": ((0.015, 1), (0.015, 2), (0.015, 3)),
    "full": ((0.005, 2), (0.005, 3), (0.005, 4), (0.005, 5), (0.005, 6)),
}
#: the corner's r^(-1/2) pressure bounds the integrated error at O(h^(1/2)) once the
#: ladder is asymptotic (reported beside the observed order, with the disk FEM ladder's
#: slack)
EXPECTED_ORDER, ORDER_TOL = 0.5, 0.25
#: a Richardson error within 5 % would read "agrees" (reported, not checked)
REPORT_TOL = 0.05
QUANTITIES = (("fwall", "Fwall [N/m]"), ("mu", "mu [-]"), ("h_min", "h_min [m]"))


def compute(level):
    from pigfem.core.materials import Hencky
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.lubricated.disk import mesh_ladder
    from pigfem.verify import order_result, richardson

    disk = get_disk("bh-53", chamfer=CHAMFER)
    full = level == "full"
    rungs = mesh_ladder(disk, Hencky(E, NU), OVERSIZE, SPEED, LADDERS[level])
    rows = [(g.h_rim, g.result, g.result.dofs, g.runtime_s, g.model) for g in rungs]
    results = []
    for h_rim, r, dofs, dt, model in rows:
        results.append(
            compare(
                NAME,
                f"rim h {h_rim * 1e3:.4g} mm: speed reached [m/s]",
                r.speed,
                SPEED,
                1e-9 * SPEED,
                kind="abs",
                resolution=h_rim,
                dofs=dofs,
                runtime_s=dt,
                note=f"{r.iterations} Newton iterations; film share "
                f"{r.fluid_share:.3f}; {model.contact.dofs.shape[1]} film nodes",
            )
        )
        if not (np.isfinite(r.mu) and r.fwall > 0 and r.h_min > 0):
            results.append(compare(NAME, f"sane output at rim h {h_rim:g} m", 0.0, 1.0, 0.0))
    h = [row[0] for row in rows]
    ladder = {
        "h_rim": h,
        "dofs": [row[2] for row in rows],
        "runtime_s": [row[3] for row in rows],
        "fluid_share": [row[1].fluid_share for row in rows],
    }
    total = float(sum(row[3] for row in rows))
    for key, label in QUANTITIES:
        f = np.array([float(getattr(row[1], key)) for row in rows])
        ladder[key] = f.tolist()
        for i in range(len(rows) - 1):
            results.append(
                compare(
                    NAME,
                    f"{label} at rim h {h[i] * 1e3:.4g} mm vs the finest rung",
                    f[i],
                    f[-1],
                    REPORT_TOL,
                    resolution=h[i],
                    dofs=rows[i][2],
                    runtime_s=rows[i][3],
                    source=f"finest rung (rim h {h[-1] * 1e3:.4g} mm)",
                    note=f"film share {rows[i][1].fluid_share:.3f} (finest "
                    f"{rows[-1][1].fluid_share:.3f})",
                    informational=True,
                )
            )
        d = np.abs(np.diff(f))
        if d.size < 3 or np.any(d == 0.0):
            continue  # the quick sub-ladder: values reported, no order
        res = order_result(
            NAME,
            f"observed order of {label.split()[0]} at {SPEED:g} m/s [-]",
            h[:-1],
            d.tolist(),
            EXPECTED_ORDER,
            ORDER_TOL,
            runtime_s=total,
            source="corner singularity r^(-1/2): O(h^(1/2)) or better, once asymptotic",
            note=f"successive differences of {len(f)} rungs, rim h {h[0] * 1e3:g} to "
            f"{h[-1] * 1e3:g} mm: " + ", ".join(f"{v:.3g}" for v in d) + " (reported: "
            "not in the asymptotic range)",
            informational=True,
        )
        results.append(res)
        p = res.value
        if not p > 0.0:
            continue
        # Richardson: the remaining error of the finest rung at the observed order
        f_inf = richardson(f[-1], f[-2], p)
        ladder[f"{key}_extrapolated"] = float(f_inf)
        for i in (0, len(rows) - 1):
            results.append(
                compare(
                    NAME,
                    f"{label} at rim h {h[i] * 1e3:.4g} mm vs Richardson extrapolation",
                    f[i],
                    f_inf,
                    REPORT_TOL,
                    resolution=h[i],
                    dofs=rows[i][2],
                    runtime_s=rows[i][3],
                    source=f"Richardson extrapolation at the observed order {p:.2f}",
                    note="error estimate (reported: the ladder is not in its asymptotic "
                    "range)" + ("; the default mesh" if i == 0 and full else ""),
                    informational=True,
                )
            )
    return {"results": results, "series": {"ladder": ladder}}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    c = run.series["ladder"]
    h = np.asarray(c["h_rim"]) * 1e3
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    for a, (key, label) in zip(ax, QUANTITIES, strict=True):
        a.semilogx(h, c[key], "o-", label="FE ladder")
        ext = c.get(f"{key}_extrapolated")
        if ext is not None and np.isfinite(ext):
            a.axhline(ext, color="k", ls=":", label="Richardson")
        a.set(xlabel="rim element size [mm]", ylabel=label, title=f"bh-53 3 %, {SPEED:g} m/s")
        a.invert_xaxis()
        a.legend(fontsize=7)
    fig.tight_layout()
    path = outdir / "fe_ehl_chamfer.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Lubricated FE disk with a 2 mm chamfer: the rim ladder does not converge (10 m/s)",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "every rung must reach the speed with sane output; the observed orders (0.5 "
        "expected once asymptotic: a corner's r^(-1/2) pressure) and the errors against the "
        "extrapolation are reported, not checked: the ladder is not in its asymptotic range"
    ),
    compute=compute,
    ladders={
        "quick": "size 15 mm, refine 1-3 (rim 7.5 to 1.9 mm), reported only",
        "full": "size 5 mm, refine 2-6 (rim 1.25 to 0.078 mm)",
    },
    figures=figures,
)
