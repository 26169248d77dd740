"""Lubricated FE disk: mesh convergence of mu, h_min and Fwall at one speed.

The Baker Hughes disk (bh-53, Hencky E = 12.25 MPa, nu = 0.45) at 3 % oversize with a 2 mm
chamfer on its front rim corner (``get_disk("bh-53", chamfer=0.002)``), water
(eta = 1e-3 Pa s) and the thesis's roughness (sigma 6.7 um, Ks 0.0115, mu_dry 0.9, Table
5.1), continued from the dry pipe contact to 10 m/s by the coupled FE-film Newton
(:class:`~pigfem.fem.lubricated.disk.LubricatedDisk`). The rim is refined by halving its
element size (``size`` 5 mm away from it, ``refine`` 2 to 5: rim elements 1.25, 0.625,
0.3125, 0.156 mm; the film grid is the rim's P2 nodes, so its spacing halves too). The
observed order of each quantity is fitted (:func:`pigfem.verify.observed_order`) to the
successive differences :math:`|f_i - f_{i+1}|` of the four rungs (a Cauchy test, no
reference needed), and the Richardson extrapolation
:math:`f_\\infty = f_4 + (f_4 - f_3)/(2^p - 1)` at that order estimates the error of the
finest rung and of the default mesh (the first rung). The dry start state takes a fixed
contact penalty (:data:`PENALTY`); the lubricated state does not depend on it.

Checks: the continuation reaches 10 m/s on every rung with sane output (finite mu,
positive wall force and film). The observed orders and the errors against the
extrapolation are reported, not checked: the order expected in the asymptotic range is
0.5 or more (the contact pressure at a sharp corner of an elastic body pressed on a flat
is at worst the flat punch's :math:`r^{-1/2}` singularity, Johnson, Contact Mechanics,
1985, Sec. 2.8, which bounds the error of its integrals at :math:`O(h^{1/2})` on a mesh
of size ``h``), but the ladder below is not in that range (the Fwall increments grow), so
neither an order nor an error cap could be asserted honestly.

Findings (full level). The film on the chamfered rim is not mesh-converged on any
affordable mesh. At 3 % the bh-53 rim has rotated about 35 degrees, less than the 45
degrees at which the chamfer lies parallel to the wall, so the chamfer is a wedge of
about 10 degrees whose back edge (the 135-degree corner with the rim face) touches the
wall: the lubricant is dragged in over the converging chamfer and the load is carried
within a few film nodes of that corner, by asperities at the corner and by the film
just ahead of it. Halving the rim mesh three times raises Fwall from 1071 to 1414, 1616
and 1849 N/m, lowers mu from 0.84 to 0.53, 0.41 and 0.31 and h_min (at the corner) from
0.35 to 0.23, 0.16 and 0.12 um, and raises the film's share of the wall force from 8 %
to 42 %, 55 % and 66 %: the film near the corner is resolved better on every rung.
Observed orders: mu 0.80 and h_min 0.76 (the increments shrink by 0.4-0.9 per halving),
Fwall 0.28 (its last increment, 232 N/m, exceeds the one before, 202 N/m): Fwall is not
converging in this range. The extrapolations (Fwall
2925 N/m, mu 0.17, h_min 0.056 um) leave the finest rung 37 % (Fwall), 79 % (mu) and a
factor 2 (h_min) off, the default mesh 63 % (Fwall) and a factor 4.9 (mu): mu of the
chamfered disk from the default mesh is an upper bound, not a value. A fifth rung (rim
0.078 mm) was not tried: at refine 5 the dry start sweep runs only with the penalty
found by trial (3e11 Pa/m; the default, 1e11 and 3e12 fail) and takes 40 s.
At 5 % oversize the chamfer lies nearly parallel and touches over its whole 2 mm land,
but its two edges carry flat-punch pressure peaks, the rungs refine 2 and 3 differ by
4 % in Fwall and 7 % in mu at 10 m/s (13 % and 20 % at 1 m/s) and the continuation of
refine 4 stalls near 3 m/s; a rounded land (an edge radius resolved by the mesh) would be
needed for a converged lubricated rim. The quick level runs a cheap coarse sub-ladder
(size 15 mm, refine 1-3, rims coarser than the chamfer) whose numbers are reported only.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare

NAME = "fe_ehl_convergence"
SOURCE = "rim refinement ladder of the lubricated FE disk (Richardson extrapolation)"
E, NU, OVERSIZE, CHAMFER, SPEED = 12.25e6, 0.45, 3.0, 0.002, 10.0
#: rungs (size [m], refine [-]): the rim element size size / 2^refine halves per rung
LADDERS = {
    "quick": ((0.015, 1), (0.015, 2), (0.015, 3)),
    "full": ((0.005, 2), (0.005, 3), (0.005, 4), (0.005, 5)),
}
#: contact penalty of the dry start state [Pa/m]: the default 100 E*/h fails on the two
#: finest rungs (1e11 too soft for Uzawa, 3e12 too stiff for refine 5); the lubricated
#: state does not depend on it (refine 2 and 4 agree to 6 digits with 3e11 and 1e12)
PENALTY = 3e11
#: the corner's r^(-1/2) pressure bounds the integrated error at O(h^(1/2)) once the
#: ladder is asymptotic (reported beside the observed order, with the disk FEM ladder's
#: slack)
EXPECTED_ORDER, ORDER_TOL = 0.5, 0.25
#: a Richardson error within 5 % would read "agrees" (reported, not checked)
REPORT_TOL = 0.05
QUANTITIES = (("fwall", "Fwall [N/m]"), ("mu", "mu [-]"), ("h_min", "h_min [m]"))


def _rung(disk, size, refine):
    from pigfem.core.materials import Hencky
    from pigfem.fem.lubricated.disk import LubricatedDisk
    from pigfem.verify import timed

    model = LubricatedDisk(
        disk, Hencky(E, NU), OVERSIZE, size=size, refine=refine, penalty=PENALTY
    )
    _, t_dry = timed(model.dry_state)
    (r,), t_run = timed(model.run, [SPEED])
    return model, r, t_dry + t_run


def compute(level):
    from pigfem.core.sealing_disk import get_disk
    from pigfem.verify import order_result

    disk = get_disk("bh-53", chamfer=CHAMFER)
    full = level == "full"
    results, rows = [], []
    for size, refine in LADDERS[level]:
        model, r, dt = _rung(disk, size, refine)
        h_rim = size / 2**refine
        rows.append((h_rim, r, model.dofs, dt))
        results.append(
            compare(
                NAME,
                f"rim h {h_rim * 1e3:.4g} mm: speed reached [m/s]",
                r.speed,
                SPEED,
                1e-9 * SPEED,
                kind="abs",
                resolution=h_rim,
                dofs=model.dofs,
                runtime_s=dt,
                note=f"{r.iterations} Newton iterations from the dry state; film share "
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
        f_inf = f[-1] + (f[-1] - f[-2]) / (2.0**p - 1.0)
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
    path = outdir / "fe_ehl_convergence.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Lubricated FE disk: mesh convergence of mu, h_min and Fwall (chamfered rim, 10 m/s)",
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
        "full": "size 5 mm, refine 2-5 (rim 1.25, 0.625, 0.3125, 0.156 mm)",
    },
    figures=figures,
)
