"""Mesh-converged Stribeck curves mu(U) of the lubricated FE disk with a rounded rim.

The Baker Hughes disk bh-53 (Hencky, E = 12.25 MPa, nu = 0.45) at 3 % oversize, and at
the full level also at 1 % and 6 % and the 76 % clamping disk bh-76 at 3 %, each with its
front rim corner rounded to a 5 mm radius (the worn land of thesis Table 5.1); water
(eta = 1e-3 Pa s) and the thesis's roughness (sigma 6.7 um, Ks 0.0115, mu_dry 0.9). Each
curve is one speed continuation of the coupled FE-film Newton over five decades
(1e-3 to 1e2 m/s) on a rim mesh that ``fe_ehl_convergence`` shows converged: rim elements
of 0.156 mm (full level; mu within 1.3 % of the extrapolation at 10 m/s) or 0.3125 mm
(quick; 4.5 %). The curve's mesh starts from the dry pipe contact on the default mesh
(rim 1.25 mm) and is reached by mesh sequencing at 1e-3 m/s
(:func:`~pigfem.fem.lubricated.disk.mesh_ladder`). Beside each curve, the Winkler-EHL
Stribeck curve of the same disk (thesis Ch. 5): the wall force model's arc angle of the
sharp disk, a flat 5 mm land, the FE dry wall force.

Checks (each can fail): at 1e-3 m/s the wall force is the dry contact's within 1 % (both
on the start mesh: the dry contact's own mesh error, 0.1-0.7 % between rims of 1.25 and
0.31 mm, is not the film's) and mu is mu_dry within 1e-3; the film's share of the wall
force never falls as the speed rises; mu never rises up to 10 m/s where the film carries
at least 1 % by then; the fluid friction ``mu - mu_dry (1 - film share)`` is never
negative. The FE and Winkler values of mu at 0.1, 1 and 10 m/s are reported side by side,
not checked.

Findings (full level, 9k DOFs, 10-14 s a curve of 21 speeds). A rounded rim shows the
whole mixed regime, mesh-converged. bh-53 at 3 %: mu falls from mu_dry (0.900 at
1e-3 m/s) to 0.885 at 0.1 m/s, 0.739 at 1 m/s, 0.304 at 10 m/s and 0.081 at 100 m/s; the
film carries 18 %, 67 % and 93 % of the wall force at 1, 10 and 100 m/s, h_min grows
from 0.89 to 1.0, 1.8 and 4.9 um. At 1 % mu is 0.806 / 0.372 / 0.092 at 1 / 10 / 100 m/s,
at 6 % 0.659 / 0.262 / 0.073, bh-76 (76 % clamping) 0.579 / 0.221 / 0.062: the stiffer
the contact (more oversize, more clamping), the earlier the film takes over, with the
wider contact of the more loaded rim. No curve reaches its Stribeck minimum by
100 m/s: the film still thickens with speed. The wall force grows with the film (bh-53
3 %: 889 N/m dry, 1013 at 1 m/s, 1646 at 10 m/s, 2525 at 100 m/s): less friction bends
the rim back less, and the contact moves 4 mm forward along the wall (second figure).
The Winkler-EHL curves on a flat 5 mm land stay nearly flat (0.63 to 0.53 at 3 %, 0.99
to 0.85 at 1 %, 0.38 at 6 %, 0.26-0.32 for bh-76) and the FE curves fall through them: at
1 % the Winkler mu lies above the FE one at every speed, at 3 %, 6 % and for bh-76 below
it at 0.1-1 m/s and above it from a few m/s on (the 1 % Winkler curve above mu_dry: its
asperities carry more than Fwall, the conservation of force of ``ehl_limits``). The two
share the film physics and differ in the contact surface: a flat land on independent
springs against the curved, elastically flattened edge of a continuum. The chamfered rim
of ``fe_ehl_stribeck`` stays near mu_dry on the default mesh only because that mesh cannot
resolve its film (``fe_ehl_chamfer``).
"""

from __future__ import annotations

import time

import numpy as np

from pigfem.verify import Case

from ._stribeck import NU, E, checks, listed, profile, profile_figure, side_by_side, winkler
from ._stribeck import series as curve_series

NAME = "fe_ehl_rounded"
SOURCE = "pigfem dry PipeContactModel (same disk); thesis Ch. 5 (Winkler-EHL, Fig. 5.7)"
#: the rounded edge [m]: the length of the thesis's worn land (Table 5.1)
EDGE_RADIUS = 0.005
#: (disk, oversize [%]) of each curve; the first gives the profiles
CURVES = {
    "quick": (("bh-53", 3.0),),
    "full": (("bh-53", 3.0), ("bh-53", 1.0), ("bh-53", 6.0), ("bh-76", 3.0)),
}
SPEEDS = {
    "quick": tuple(np.logspace(-3, 2, 6).tolist()),
    "full": tuple(np.logspace(-3, 2, 21).tolist()),
}
#: element size [m] (the default t/3) and the rim refinement of the curve's mesh
SIZE, REFINE = 0.005, {"quick": 4, "full": 5}
#: speeds of the film and pressure profiles (second figure) [m/s]
PROFILES = (0.01, 1.0, 100.0)


def _label(disk, oversize) -> str:
    return f"{disk} {oversize:g} %, rounded {EDGE_RADIUS * 1e3:g} mm"


def _curve(disk_name, oversize, speeds, refine):
    """The curve on the refined rim: mesh sequencing at the first speed, then the speeds;
    also the start mesh's record at the first speed (for the dry limit on its mesh)."""
    from pigfem.core.materials import Hencky
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.lubricated.disk import refined_disk

    disk = get_disk(disk_name, edge_radius=EDGE_RADIUS)
    t0 = time.perf_counter()
    model, start = refined_disk(disk, Hencky(E, NU), oversize, refine, size=SIZE, speed=speeds[0])
    rs = model.run(list(speeds))
    dry, _, dry_length, _ = start.dry_state()
    (slow,) = start.run([speeds[0]])
    return model, rs, dry, dry_length, time.perf_counter() - t0, slow


def compute(level):
    from pigfem.core.sealing_disk import get_disk

    speeds, refine = SPEEDS[level], REFINE[level]
    results, curves, profiles = [], {}, {}
    for k, (disk, oversize) in enumerate(CURVES[level]):
        label = _label(disk, oversize)
        model, rs, dry, dry_length, dt, start = _curve(disk, oversize, speeds, refine)
        resolution = SIZE / 2**refine
        results += checks(NAME, label, model, rs, dry, dt, resolution, SOURCE, start=start)
        win = winkler(get_disk(disk), oversize, dry.fwall, speeds, EDGE_RADIUS)
        results += side_by_side(NAME, label, rs, win)
        curves[label] = curve_series(rs, model, dry, dry_length, win, dt)
        if k == 0:
            profiles = {f"{r.speed:g}": profile(r) for r in rs if listed(r.speed, PROFILES)}
    return {"results": results, "series": {"curves": curves, "profiles": profiles}}


def figures(run, outdir):
    from pigfem.verify.plots import pyplot, save

    plt = pyplot()
    s = run.series
    curves = s.get("curves", {})
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    for i, (label, c) in enumerate(curves.items()):
        col = colors[i % len(colors)]
        ax[0].semilogx(c["x"], c["y"], "o-", ms=3, color=col, label=f"FE: {label}")
        ax[1].semilogx(c["x"], c["fluid_share"], "o-", ms=3, color=col, label=label)
        w = c.get("winkler", {})
        if w.get("x"):
            ax[0].semilogx(w["x"], w["y"], "s--", ms=3, color=col, alpha=0.7, label="Winkler")
    ax[0].axhline(0.9, color="r", lw=0.8, label="mu dry")
    ax[0].set(xlabel="pig speed U [m/s]", ylabel="coefficient of friction mu [-]")
    ax[0].set_title("rounded rim: FE (solid), Winkler-EHL on a flat land (dashed)", fontsize=9)
    ax[1].set(xlabel="pig speed U [m/s]", ylabel="film share of Fwall [-]")
    for a in ax:
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=6)
    paths = [save(fig, outdir / "fe_ehl_rounded.png")]
    prof = s.get("profiles", {})
    if prof:
        fig = profile_figure(plt, prof, next(iter(curves), ""))
        paths.append(save(fig, outdir / "fe_ehl_rounded_profiles.png"))
    return paths


CASE = Case(
    name=NAME,
    title="Lubricated FE disk with a rounded rim: mesh-converged Stribeck curves mu(U)",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "dry limit: Fwall 1 % (the asperity law replaces the penalty; the dry contact is on "
        "the start mesh), mu_dry 1e-3; monotone film share and mixed-regime mu to the "
        "Newton's tolerance (1e-6, 1e-5); FE vs Winkler informational"
    ),
    compute=compute,
    ladders={
        "quick": "bh-53 3 %, rim 0.3125 mm, 6 speeds over 5 decades",
        "full": "bh-53 1, 3, 6 %, bh-76 3 %, rim 0.156 mm, 21 speeds over 5 decades",
    },
    figures=figures,
)
