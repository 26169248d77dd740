"""Lubricated FE disk in the pipe: dry limit, speed continuation and mu(U) beside Winkler.

The Baker Hughes disk (bh-53, Hencky E = 12.25 MPa, nu = 0.45) at 3 % oversize, water
(eta = 1e-3 Pa s), the thesis's roughness (sigma 6.7 um, Ks 0.0115, mu_dry 0.9, Table 5.1),
solved by the coupled FE-film Newton from the converged dry pipe contact and continued in
speed over six decades (1e-4 to 1e2 m/s). Checks: at 1e-4 m/s the wall force and the
friction coefficient tend to the dry pipe contact (same disk, oversize, mu = mu_dry); the
contact length (where the mean planes touch) against the dry contact zone, both bounded by
one film node; the continuation reaches every speed. The friction curve mu(U) is shown
beside pigfem's Winkler-EHL Stribeck curve of the same disk (analytical footprint from the
wall force model's arc angle with the 1 mm land of the thesis's code, FE dry wall force).

Findings. The dry limit holds to 0.2 % in the wall force (0.1 % with one rim refinement
more); mu is mu_dry to 1e-6. The rim of the chamfer-free disk touches the wall at its
sharp front corner (one node wide on the default mesh, 0.6 mm with one refinement more,
dry and lubricated alike), the lubricant enters over the steep front face, and the film
carries 2e-4 of the wall force at 1 m/s and 2 % at 100 m/s: mu stays at mu_dry (0.90)
and rises with the viscous shear at high speed. The Winkler-EHL footprint (the wall force
model's arc angle against a 1 mm land) builds a full film and gives mu = 0.11 at 1 m/s:
the two models differ in the contact geometry (a sharp corner against a wedge footprint
with a flat land), not in the film physics. A chamfered FE rim (``get_disk(...,
chamfer=c)``, a worn land parallel to the wall) lets the film in: with a 2 mm chamfer on
the coarse mesh the film carries several percent of the wall force at 10 m/s and mu falls
below mu_dry, the way towards the Winkler footprint; these chamfered-rim numbers are not
mesh-converged (they move by a factor of 2 or more as the rim is refined,
``fe_ehl_chamfer``; a rounded rim converges, ``fe_ehl_convergence``).
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare

NAME = "fe_ehl_disk"
SOURCE = "pigfem dry PipeContactModel (same disk and oversize); thesis Ch. 5 (Winkler-EHL)"
E, NU, OVERSIZE = 12.25e6, 0.45, 3.0
#: dry limit: the film's wall force within 1 % of the dry contact's (the asperity law
#: stands in for the penalty: an approach of a few sigma moves Fwall by about 0.2 %)
DRY_TOL = 0.01
#: at 1e-4 m/s the fluid shear is below 1e-5 of the asperity friction
MU_TOL = 1e-4
SPEEDS = {"quick": (1e-4, 1e-2, 1.0, 100.0), "full": tuple(np.logspace(-4, 2, 13).tolist())}
SIZE = {"quick": 0.0075, "full": None}
#: the Winkler footprint of a chamfer-free rim has no land and its Newton stalls below
#: about 1 m/s; the thesis's code uses a 1 mm land (App. C.2), taken here
WINKLER_CHAMFER = 0.001
#: Winkler-EHL beside (nodes of its graded footprint mesh)
WINKLER_NODES = {"quick": 100, "full": 400}


def compute(level):
    from pigfem.core.materials import Hencky
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.lubricated.disk import LubricatedDisk
    from pigfem.verify import timed

    disk = get_disk("bh-53")
    model = LubricatedDisk(disk, Hencky(E, NU), OVERSIZE, size=SIZE[level])
    (dry, _, dry_length, dry_time) = model.dry_state()
    speeds = SPEEDS[level]
    rs, dt = timed(model.run, list(speeds))
    results, series = [], {}
    slow = rs[0]
    results.append(
        compare(
            NAME,
            f"Fwall at {slow.speed:g} m/s vs dry contact [N/m]",
            slow.fwall,
            dry.fwall,
            DRY_TOL,
            dofs=model.dofs,
            runtime_s=slow.runtime_s,
            source=SOURCE,
            note=f"dry solve {dry_time:.2f} s; {slow.iterations} Newton iterations from it",
        )
    )
    results.append(
        compare(
            NAME,
            f"mu at {slow.speed:g} m/s vs mu_dry [-]",
            slow.mu,
            model.mu_dry,
            MU_TOL,
            kind="abs",
            source="asperity friction mu_dry p_asp",
        )
    )
    i = int(np.argmax(slow.p))
    z = slow.z
    film_node = float(max(z[min(i + 1, z.size - 1)] - z[i], z[i] - z[max(i - 1, 0)]))
    results.append(
        compare(
            NAME,
            f"contact length at {slow.speed:g} m/s vs dry contact zone [m]",
            slow.contact_length,
            dry_length,
            film_node,
            kind="abs",
            source=SOURCE,
            note="a corner contact: both within one film node "
            f"({film_node * 1e3:.2f} mm) of each other; mesh-bound, not converged",
        )
    )
    results.append(
        compare(
            NAME,
            "speed continuation reached [m/s]",
            rs[-1].speed,
            speeds[-1],
            1e-9 * speeds[-1],
            kind="abs",
            runtime_s=dt,
            dofs=model.dofs,
            note=f"{len(rs)} speeds over {np.log10(speeds[-1] / speeds[0]):.0f} decades, "
            f"{sum(r.iterations for r in rs)} Newton iterations in all",
        )
    )
    for r in rs:
        if not (np.isfinite(r.mu) and r.fwall > 0):
            results.append(compare(NAME, f"sane output at {r.speed:g} m/s", 0.0, 1.0, 0.0))
    series["stribeck_fe"] = {
        "x": [r.speed for r in rs],
        "y": [r.mu for r in rs],
        "fwall": [r.fwall for r in rs],
        "h_min": [r.h_min for r in rs],
        "fluid_share": [r.fluid_share for r in rs],
        "iterations": [r.iterations for r in rs],
        "runtime_s": [r.runtime_s for r in rs],
    }
    for r in rs[:: max(1, len(rs) // 3)]:
        series[f"film_{r.speed:g}"] = {"x": r.z.tolist(), "y": r.p.tolist(), "h": r.h.tolist()}
    series["stribeck_winkler"] = _winkler(disk, dry.fwall, speeds, WINKLER_NODES[level])
    if level == "full":
        results += _mesh_rungs(disk, rs)
    return {"results": results, "series": series}


def _mesh_rungs(disk, coarse):
    """One rim refinement more at 1 m/s beside the default mesh (reported, not checked).

    The sharp corner is singular and the dry sweep fails beyond ``refine = 3`` (see the
    pipe-contact case), so no three-rung ladder with an observed order exists here.
    """
    from pigfem.core.materials import Hencky
    from pigfem.fem.lubricated.disk import LubricatedDisk

    ref1 = next(r for r in coarse if abs(r.speed - 1.0) < 1e-9)
    fine = LubricatedDisk(disk, Hencky(E, NU), OVERSIZE, refine=3)
    slow, r = fine.run([1e-4, 1.0])
    dry_fine = fine.dry_state()
    out = []
    for q, a, b in (
        ("Fwall [N/m]", r.fwall, ref1.fwall),
        ("mu [-]", r.mu, ref1.mu),
        ("h_min [m]", r.h_min, ref1.h_min),
    ):
        out.append(
            compare(
                NAME,
                f"rim refine 3 vs 2 at 1 m/s: {q}",
                a,
                b,
                0.05,
                dofs=fine.dofs,
                runtime_s=r.runtime_s,
                informational=True,
                note="two rungs only: the corner contact is singular",
            )
        )
    out.append(
        compare(
            NAME,
            "rim refine 3, 1e-4 m/s: Fwall vs dry contact [N/m]",
            slow.fwall,
            dry_fine[0].fwall,
            DRY_TOL,
            dofs=fine.dofs,
            source=SOURCE,
            note=f"contact zone: dry {dry_fine[2] * 1e3:.3f} mm, film "
            f"{slow.contact_length * 1e3:.3f} mm (the front face folds back behind the "
            "corner: the film window starts at it)",
        )
    )
    return out


def _winkler(disk, fwall, speeds, n_nodes):
    """Winkler-EHL of the same disk: the arc angle of the wall force model, FE Fwall."""
    from pigfem.analytical import wall_force
    from pigfem.core.errors import PigfemError
    from pigfem.lubrication import EHLParams, stribeck

    wf = wall_force(disk, OVERSIZE, E=E, nu=NU, mu=0.9)
    chamfer = max(disk.chamfer, WINKLER_CHAMFER)
    params = EHLParams(fwall=fwall, beta=float(wf.beta), chamfer=chamfer, E=E, nu=NU)
    try:
        curve = stribeck(params, [s for s in speeds if s >= 0.1], n_nodes=n_nodes)
    except PigfemError as exc:
        return {"x": [], "y": [], "failure": str(exc)}
    return {"x": curve.speed.tolist(), "y": curve.mu.tolist()}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = run.series
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    c = s["stribeck_fe"]
    ax[0].semilogx(c["x"], c["y"], "o-", label="FE disk (lubricated corner)")
    w = s.get("stribeck_winkler", {})
    if w.get("x"):
        ax[0].semilogx(w["x"], w["y"], "s--", label="Winkler-EHL (analytical footprint)")
    ax[0].set(xlabel="pig speed [m/s]", ylabel="mu [-]", title="bh-53, 3 %")
    ax[0].legend(fontsize=7)
    for key, f in s.items():
        if key.startswith("film_"):
            ax[1].semilogy(np.asarray(f["x"]) * 1e3, np.asarray(f["h"]) * 1e6, label=key[5:])
    ax[1].set(xlabel="z along the wall [mm]", ylabel="film h [um]")
    ax[1].legend(fontsize=7, title="m/s")
    fig.tight_layout()
    path = outdir / "fe_ehl_disk.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Lubricated FE disk: dry limit, six-decade continuation, mu(U) beside Winkler-EHL",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "dry limit 1 % (the asperity law replaces the penalty: a few sigma of approach); "
        "mu_dry to 1e-4; contact length within one film node (a corner contact)"
    ),
    compute=compute,
    ladders={
        "quick": "mesh 7.5 mm, 4 speeds over 6 decades",
        "full": "default mesh (t/3, refine 2), 13 speeds over 6 decades",
    },
    figures=figures,
)
