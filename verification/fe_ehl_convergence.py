"""Lubricated FE disk: mesh convergence of mu, h_min and Fwall at one speed (rounded rim).

The Baker Hughes disk (bh-53, Hencky E = 12.25 MPa, nu = 0.45) at 3 % oversize with its
front rim corner rounded to a 5 mm radius (``get_disk("bh-53", edge_radius=0.005)``, the
length of the thesis's worn land, Table 5.1), water (eta = 1e-3 Pa s) and the thesis's
roughness (sigma 6.7 um, Ks 0.0115, mu_dry 0.9), at 10 m/s. The rounded edge is meshed as
a circular arc with its P2 mid-edge nodes on the circle. The rim is refined by halving its
element size (``size`` 5 mm away from it; ``refine`` 3 to 6 at the quick level, rim
elements 0.625 to 0.078 mm; 4 to 7 at the full level, 0.3125 to 0.039 mm); the film grid is
the rim's P2 nodes, so its spacing halves too. The first mesh (refine 2) starts from the dry
pipe contact and continues in speed; each finer one starts from the state of the one
before (:func:`~pigfem.fem.lubricated.disk.mesh_ladder`).

Checks. The observed order of each quantity, fitted (:func:`pigfem.verify.observed_order`)
to the successive differences :math:`|f_i - f_{i+1}|` of the four rungs (a Cauchy test:
no reference needed), must reach 2 within :data:`ORDER_TOL`: the film is solved by a
second-order finite-volume Reynolds scheme on the P2 boundary nodes of a smooth (curved,
isoparametric) surface, and the pressure of a lubricated smooth contact has no singular
edge. The error of the finest rung against the Richardson extrapolation at the observed
order, :math:`f_\\infty = f_4 + (f_4 - f_3)/(2^p - 1)`, must stay below
:data:`ERROR_CAP`. The default mesh of the lubricated disk (size t/3, refine 2) is
reported against the extrapolation.

Findings (full level). Fwall 1623, 1646, 1653.5, 1654.7 N/m, mu 0.3142, 0.3044, 0.3013,
0.3007, h_min 1.764, 1.841, 1.852, 1.855 um; observed orders 2.11 (Fwall), 2.01 (mu) and
2.39 (h_min); the finest rung lies within 0.02 % (Fwall), 0.07 % (mu) and 0.04 % (h_min)
of the extrapolation (12 s for the ladder). The default mesh is 12 % (Fwall), 32 % (mu) and
52 % (h_min) off: the rounded rim needs rim elements of about 0.3 mm (5 % in mu, 0.6 mm
gives 50 %) to resolve its film inlet. The quick level (rims 0.625 to 0.078 mm) finds
orders 2.6-2.9, its first rung still pre-asymptotic. A rounded edge
converges where the 2 mm chamfer does not (``fe_ehl_chamfer``): the film's load sits on a
smooth inlet and contact, not at a corner.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare

NAME = "fe_ehl_convergence"
SOURCE = "rim refinement ladder of the lubricated FE disk (Richardson extrapolation)"
E, NU, OVERSIZE, EDGE_RADIUS, SPEED = 12.25e6, 0.45, 3.0, 0.005, 10.0
#: element size away from the rim [m] (the default t/3); the first rung, on the default
#: rim refinement, starts from the dry contact
SIZE = 0.005
#: refine levels of the rungs (rim elements SIZE / 2^refine)
LADDERS = {"quick": (3, 4, 5, 6), "full": (4, 5, 6, 7)}
#: second order expected (module docstring); a quarter of it is pre-asymptotic slack, as
#: in the other ladders of the film
EXPECTED_ORDER, ORDER_TOL = 2.0, 0.5
#: the finest rung within 1 % of the extrapolation: the accuracy the dry limit of the same
#: model is checked to (``fe_ehl_disk``)
ERROR_CAP = 0.01
QUANTITIES = (("fwall", "Fwall [N/m]"), ("mu", "mu [-]"), ("h_min", "h_min [m]"))


def compute(level):
    from pigfem.core.materials import Hencky
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.lubricated.disk import START_REFINE, mesh_ladder
    from pigfem.verify import order_result, richardson

    disk = get_disk("bh-53", edge_radius=EDGE_RADIUS)
    material = Hencky(E, NU)
    levels = LADDERS[level]
    meshes = [(SIZE, r) for r in range(START_REFINE, levels[-1] + 1)]
    chain = mesh_ladder(disk, material, OVERSIZE, SPEED, meshes)
    # SIZE is the default t/3, so the start rung is the lubricated disk's default mesh
    default = chain[0]
    rungs = [r for r in chain if r.refine in levels]
    results = []
    for rung in rungs:
        r = rung.result
        results.append(
            compare(
                NAME,
                f"rim h {rung.h_rim * 1e3:.4g} mm: speed reached [m/s]",
                r.speed,
                SPEED,
                1e-9 * SPEED,
                kind="abs",
                resolution=rung.h_rim,
                dofs=r.dofs,
                runtime_s=rung.runtime_s,
                note=f"{r.iterations} Newton iterations from the rung before; film share "
                f"{r.fluid_share:.3f}; {rung.model.contact.dofs.shape[1]} film nodes",
            )
        )
        if not (np.isfinite(r.mu) and r.fwall > 0 and r.h_min > 0):
            results.append(compare(NAME, f"sane output at rim h {rung.h_rim:g} m", 0.0, 1.0, 0.0))
    h = [rung.h_rim for rung in rungs]
    total = float(sum(rung.runtime_s for rung in chain))
    ladder = {
        "h_rim": h,
        "dofs": [rung.result.dofs for rung in rungs],
        "runtime_s": [rung.runtime_s for rung in rungs],
        "fluid_share": [rung.result.fluid_share for rung in rungs],
        "profiles": [{"z": rung.result.z.tolist(), "h": rung.result.h.tolist()} for rung in rungs],
    }
    for key, label in QUANTITIES:
        f = np.array([float(getattr(rung.result, key)) for rung in rungs])
        ladder[key] = f.tolist()
        d = np.abs(np.diff(f))
        res = order_result(
            NAME,
            f"observed order of {label.split()[0]} at {SPEED:g} m/s [-]",
            h[:-1],
            d.tolist(),
            EXPECTED_ORDER,
            ORDER_TOL,
            runtime_s=total,
            source="second-order film scheme on a smooth P2 surface",
            note=f"successive differences of {len(f)} rungs, rim h {h[0] * 1e3:g} to "
            f"{h[-1] * 1e3:g} mm: " + ", ".join(f"{v:.3g}" for v in d),
        )
        results.append(res)
        p = max(res.value, 0.5)  # a failed order still gives an error estimate
        f_inf = richardson(f[-1], f[-2], p)
        ladder[f"{key}_extrapolated"] = float(f_inf)
        results.append(
            compare(
                NAME,
                f"{label} at rim h {h[-1] * 1e3:.4g} mm vs Richardson extrapolation",
                f[-1],
                f_inf,
                ERROR_CAP,
                resolution=h[-1],
                dofs=rungs[-1].result.dofs,
                runtime_s=rungs[-1].runtime_s,
                source=f"Richardson extrapolation at the observed order {res.value:.2f}",
                note="the finest rung's error estimate",
            )
        )
        results.append(
            compare(
                NAME,
                f"{label} on the default mesh (size t/3, refine 2) vs the extrapolation",
                float(getattr(default.result, key)),
                f_inf,
                ERROR_CAP,
                resolution=default.h_rim,
                dofs=default.result.dofs,
                runtime_s=default.runtime_s,
                source="Richardson extrapolation of the ladder",
                note="what the default mesh gives for a rounded rim (reported: it does not "
                "resolve the film's inlet)",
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
    fig, ax = plt.subplots(1, 4, figsize=(16, 3.8))
    for a, (key, label) in zip(ax[:3], QUANTITIES, strict=True):
        f = np.asarray(c[key])
        d = np.abs(np.diff(f))
        a.loglog(h[:-1], d, "o-", label="|f_i - f_(i+1)|")
        a.loglog(h[:-1], d[-1] * (h[:-1] / h[-2]) ** EXPECTED_ORDER, "k:", label="order 2")
        a.set(xlabel="rim element size [mm]", ylabel=f"change of {label}", title=label)
        a.invert_xaxis()
        a.legend(fontsize=7)
    for rung, prof in zip(h, c["profiles"], strict=True):
        z, film = np.asarray(prof["z"]), np.asarray(prof["h"])
        ax[3].semilogy(z * 1e3, film * 1e6, label=f"rim h {rung:.3g} mm")
    # zoom on the film: where the finest rung's gap is below 30 um, padded by a quarter
    z, film = (np.asarray(c["profiles"][-1][k]) for k in ("z", "h"))
    near = z[film < 30e-6] * 1e3
    if near.size:
        pad = 0.25 * max(np.ptp(near), 0.1)
        ax[3].set_xlim(near.min() - pad, near.max() + pad)
    ax[3].set(
        xlabel="z along the wall [mm]",
        ylabel="film thickness [um]",
        title=f"film at {SPEED:g} m/s",
        ylim=(0.5, 50.0),
    )
    ax[3].legend(fontsize=7)
    fig.tight_layout()
    path = outdir / "fe_ehl_convergence.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Lubricated FE disk: mesh convergence of mu, h_min and Fwall (5 mm rounded rim, 10 m/s)",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "second order expected (a second-order film scheme on a smooth P2 surface), a "
        "quarter of it slack; the finest rung within 1 % of the Richardson extrapolation "
        "(the accuracy of the dry limit of the same model)"
    ),
    compute=compute,
    ladders={
        "quick": "size 5 mm, refine 3-6 (rim 0.625 to 0.078 mm)",
        "full": "size 5 mm, refine 4-7 (rim 0.3125 to 0.039 mm)",
    },
    figures=figures,
)
