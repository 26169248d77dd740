"""Stribeck curves mu(U) of the lubricated FE disk beside the Winkler-EHL curves of the same disk.

The Baker Hughes disk bh-53 (Hencky, E = 12.25 MPa, nu = 0.45) at 3 % oversize, and at
the full level also at 1 % and 6 %, the 76 % clamping disk bh-76 at 3 %, and bh-53 at 3 %
with its sharp (chamfer-free) rim for contrast; water (eta = 1e-3 Pa s), the thesis's
roughness (sigma 6.7 um, Ks 0.0115, mu_dry 0.9, thesis Table 5.1). Each FE curve is one
speed continuation of the coupled FE-film Newton from the dry pipe contact over five
decades (1e-3 to 1e2 m/s). The rims carry a 2 mm worn-edge chamfer: the sharp front
corner of the chamfer-free rim carries the wall force on its asperities over a contact one
node wide, the film never builds (boundary lubrication, mu = mu_dry at pig speeds), so a
Stribeck curve needs a land the lubricant can be dragged onto. Beside each FE curve, the
Winkler-EHL Stribeck curve of the same disk (thesis Ch. 5): the analytical footprint from
the wall force model's arc angle and the same 2 mm chamfer as the flat land, loaded with
the FE dry wall force.

Checks (each can fail): at 1e-3 m/s the FE wall force is the dry contact's within 1 % and
mu is mu_dry within 1e-3; the film's share of the wall force never falls as the speed
rises; where the film carries at least 1 % of the wall force by 10 m/s (the mixed regime)
mu never rises up to 10 m/s; the fluid friction ``mu - mu_dry (1 - film share)`` is never
negative (viscous shear opposes the sliding). The FE and Winkler values of mu at 0.1, 1
and 10 m/s are reported side by side with their difference, not checked: the two models
differ in how the contact surface deforms. At the full level one mesh ladder of the 3 %
curve (coarse, default, one rim refinement more) reports mu at 1 and 10 m/s against its run
time.

Findings. Every FE curve starts at mu_dry (within 3e-5 at 1e-3 m/s; the wall force within
0.4 % of the dry contact). bh-53 at 3 % with the 2 mm chamfer: the tilted land touches the
wall over 0.66 mm, the film's share of the wall force grows from 1e-5 at 1e-3 m/s to 1 % at
1 m/s, 8 % at 10 m/s and 28 % at 100 m/s, and mu falls monotonically from 0.900 to 0.893
(1 m/s), 0.842 (10 m/s) and 0.750 (100 m/s). bh-76 at 3 % (2.7 kN/m over 2.0 mm) shows the
whole Stribeck shape: mu falls to 0.694 at 32 m/s (film share 26 %) and rises to 0.724 at
100 m/s, as the Couette shear eta U / h grows linearly in U while the film barely
thickens. At 1 % (contact 0.11 mm at the corner of the land) and 6 % (the land pressed flat
over 1.9 mm) the film carries below 0.15 % of the wall force at 10 m/s and mu rises above
mu_dry with the viscous shear (1.015 and 1.027 at 100 m/s): boundary lubrication, like the
sharp rim (a 0.06 mm corner contact, mu 1.022 at 100 m/s). A flat land parallel to the
wall builds no Reynolds pressure; the 3 % land's tilt is the wedge. The wall force follows
mu: at 3 % it rises from 1024 to 1156 N/m as mu falls to 0.75 (the dry contact at
mu = 0.75 has 1153 N/m: the rim friction bends the disk back and unloads the wall).

The Winkler-EHL curves lie far below: mu 0.23 (3 %), 0.38 (1 %), 0.14 (6 %), 0.11 (bh-76)
and 0.11 (sharp rim on a 1 mm land) at 0.1 m/s, nearly flat up to 100 m/s, the film
carrying 58-88 % of the wall force already at 0.1 m/s (its Newton does not converge below
about 0.1 m/s on these lands). The two models share the film physics (Reynolds, the same
asperity law, mu_dry) and differ in how the contact surface moves: the Winkler footprint is
a flat land between two wedges (2.0 to 2.7 mm long) on independent springs of stiffness
1.013 E* / a, so lifting one node by sigma costs 0.1 MPa against a mean pressure of
0.5 MPa and the film shapes its own converging gap; the FE rim is a continuum whose surface
moves with its elements, and on the default mesh (1.25 mm rim elements) the loaded zone is
two to four film nodes wide, too coarse for a micron-scale wedge. At 6 % the FE land is as
long as the Winkler footprint (1.9 against 2.1 mm) and still carries no film. The FE curves
are not mesh converged and move towards the Winkler ones as the rim is refined: one rim
refinement more (0.625 mm elements) lowers mu at 10 m/s from 0.842 to 0.531 (film share
42 %), and at 6 % lets the film carry 4 % at 10 m/s; the ladder is reported, not checked.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare

from ._stribeck import NU, E, at, checks, listed, profile, profile_figure, side_by_side, winkler
from ._stribeck import series as curve_series

NAME = "fe_ehl_stribeck"
SOURCE = "pigfem dry PipeContactModel (same disk); thesis Ch. 5 (Winkler-EHL, Fig. 5.7)"
#: the worn-edge chamfer of the lubricated rims [m]: a land the film can be dragged onto
CHAMFER = 0.002
#: (disk, oversize [%], chamfer [m]) of each FE curve; the first is the reference curve
CURVES = {
    "quick": (("bh-53", 3.0, CHAMFER),),
    "full": (
        ("bh-53", 3.0, CHAMFER),
        ("bh-53", 1.0, CHAMFER),
        ("bh-53", 6.0, CHAMFER),
        ("bh-76", 3.0, CHAMFER),
        ("bh-53", 3.0, 0.0),
    ),
}
SPEEDS = {
    "quick": tuple(np.logspace(-3, 2, 6).tolist()),
    "full": tuple(np.logspace(-3, 2, 21).tolist()),
}
#: element size [m] (None: the model's default t/3)
SIZE = {"quick": 0.0075, "full": None}
#: speeds of the side-by-side FE/Winkler rows [m/s]
SIDE_BY_SIDE = (0.1, 1.0, 10.0)
#: speeds of the film and pressure profiles (second figure) [m/s]
PROFILES = (0.01, 1.0, 100.0)


def _label(disk, oversize, chamfer) -> str:
    rim = f"chamfer {chamfer * 1e3:g} mm" if chamfer > 0 else "sharp rim"
    return f"{disk} {oversize:g} %, {rim}"


def _fe_curve(disk_name, oversize, chamfer, speeds, size, refine=2):
    """One FE Stribeck curve: the model, its DiskEHL records, the dry state and run time."""
    from pigfem.core.materials import Hencky
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.lubricated.disk import LubricatedDisk
    from pigfem.verify import timed

    disk = get_disk(disk_name, chamfer=chamfer)
    model = LubricatedDisk(disk, Hencky(E, NU), oversize, size=size, refine=refine)
    rs, dt = timed(model.run, list(speeds))
    dry, _, dry_length, _ = model.dry_state()
    return model, rs, dry, dry_length, dt


def _winkler(disk_name, oversize, chamfer, fwall, speeds):
    """Winkler-EHL of the same disk, the chamfer as the land (at least the 1 mm of the
    thesis's code)."""
    from pigfem.core.sealing_disk import get_disk

    disk = get_disk(disk_name, chamfer=chamfer)
    return winkler(disk, oversize, fwall, speeds, max(chamfer, 0.001))


def _mesh_ladder(speeds, base):
    """The 3 % curve on the coarse mesh of the quick level, the default mesh (``base``:
    its model, records and run time) and one rim refinement more: mu at 1 and 10 m/s
    against the finest, with run times (reported, not checked)."""
    disk, oversize, chamfer = CURVES["full"][0]
    coarse = _fe_curve(disk, oversize, chamfer, speeds, SIZE["quick"])
    fine = _fe_curve(disk, oversize, chamfer, speeds, None, refine=3)
    runs = [
        (m, rs, dt, m.size / 2**refine)
        for (m, rs, dt), refine in (
            ((coarse[0], coarse[1], coarse[4]), 2),
            (base, 2),
            ((fine[0], fine[1], fine[4]), 3),
        )
    ]
    out, series = [], {}
    f_model, f_rs, f_dt, f_res = runs[-1]
    for u in (1.0, 10.0):
        ref = at([r.speed for r in f_rs], [r.mu for r in f_rs], u)
        for model, rs, dt, res in runs[:-1]:
            out.append(
                compare(
                    NAME,
                    f"mesh ladder {_label(disk, oversize, chamfer)}, rim element "
                    f"{res * 1e3:.3g} mm: mu at {u:g} m/s vs rim element {f_res * 1e3:.3g} mm [-]",
                    at([r.speed for r in rs], [r.mu for r in rs], u),
                    ref,
                    0.02,
                    resolution=res,
                    dofs=model.dofs,
                    runtime_s=dt,
                    informational=True,
                    note=f"finest: {f_model.dofs} DOFs, {f_dt:.1f} s; the film zone is two to "
                    "five film nodes wide: not converged",
                )
            )
    for model, rs, dt, res in runs:
        series[f"rim element {res * 1e3:.3g} mm"] = {
            "x": [r.speed for r in rs],
            "y": [r.mu for r in rs],
            "fluid_share": [r.fluid_share for r in rs],
            "resolution": res,
            "dofs": model.dofs,
            "runtime_s": dt,
        }
    profiles = {f"{r.speed:g}": profile(r) for r in f_rs if listed(r.speed, PROFILES)}
    return out, series, profiles


def compute(level):
    speeds = SPEEDS[level]
    results, curves, profiles = [], {}, {}
    for k, (disk, oversize, chamfer) in enumerate(CURVES[level]):
        label = _label(disk, oversize, chamfer)
        model, rs, dry, dry_length, dt = _fe_curve(disk, oversize, chamfer, speeds, SIZE[level])
        # the rim elements: the element size halved by the model's two rim refinements
        resolution = model.size / 4
        results += checks(NAME, label, model, rs, dry, dt, resolution, SOURCE)
        win = _winkler(disk, oversize, chamfer, dry.fwall, speeds)
        results += side_by_side(NAME, label, rs, win)
        curves[label] = curve_series(rs, model, dry, dry_length, win, dt)
        if k == 0:
            profiles = {f"{r.speed:g}": profile(r) for r in rs if listed(r.speed, PROFILES)}
            base = (model, rs, dt)
    series = {"curves": curves, "profiles": profiles}
    if level == "full":
        ladder, lseries, fine = _mesh_ladder(speeds, base)
        results += ladder
        series["ladder"] = lseries
        series["profiles_fine"] = fine
    return {"results": results, "series": series}


def figures(run, outdir):
    from pigfem.verify.plots import pyplot, save

    plt = pyplot()
    s = run.series
    curves = s.get("curves", {})
    fig, ax = plt.subplots(figsize=(8, 5))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (label, c) in enumerate(curves.items()):
        col = colors[i % len(colors)]
        ax.semilogx(c["x"], c["y"], "o-", ms=3, color=col, label=f"FE: {label}")
        w = c.get("winkler", {})
        if w.get("x"):
            ax.semilogx(
                w["x"], w["y"], "s--", ms=3, color=col, alpha=0.7, label="Winkler-EHL, same disk"
            )
    ladder = list(s.get("ladder", {}).items())
    for (name, c), style in zip(ladder[:1] + ladder[-1:], (":", "-."), strict=False):
        ax.semilogx(c["x"], c["y"], style, color="k", lw=1, label=f"FE 3 %, {name}")
    ax.axhline(0.9, color="r", lw=0.8, label="mu dry")
    ax.set(xlabel="pig speed U [m/s]", ylabel="coefficient of friction mu [-]")
    ax.set_title("Stribeck curves: lubricated FE disk (solid) vs Winkler-EHL (dashed)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6, ncol=2, loc="lower left")
    paths = [save(fig, outdir / "fe_ehl_stribeck.png")]

    prof = s.get("profiles", {})
    if prof:
        title = next(iter(curves), "")
        fig = profile_figure(plt, prof, title, s.get("profiles_fine"))
        paths.append(save(fig, outdir / "fe_ehl_stribeck_profiles.png"))
    return paths


CASE = Case(
    name=NAME,
    title="Lubricated FE disk: Stribeck curves mu(U) beside Winkler-EHL, film profiles",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "dry limit: Fwall 1 % (the asperity law replaces the penalty), mu_dry 1e-3 (film "
        "share below 1e-4 at 1e-3 m/s); monotone film share and mixed-regime mu to the "
        "Newton's tolerance (1e-6, 1e-5); FE vs Winkler and the mesh ladder informational"
    ),
    compute=compute,
    ladders={
        "quick": "bh-53 3 %, 2 mm chamfer; mesh 7.5 mm, 6 speeds over 5 decades",
        "full": "five curves (bh-53 1, 3, 6 %, bh-76 3 %, sharp bh-53 3 %) on the default "
        "mesh, 21 speeds over 5 decades; mesh ladder of the 3 % curve (7.5 mm, t/3, rim "
        "refined once more)",
    },
    figures=figures,
)
