"""The thesis's moment-only check: the clamped disk under a pure rim moment, FEM vs analytical.

Thesis Ch. 3.2.2: "the analytical model is also validated by applying a moment (therefore
not applying radial compression). The deviation between the moment loaded FEM model and the
analytical model was less than 3 %." pigfem loads the rim face with a radial traction linear
in z (zero net force, :class:`pigfem.fem.disk.moment.MomentModel`), reads the rim rotation
``beta`` from the FEM, and compares the couple the deformed rim carries with the analytical
internal moment ``Mc + Mt + Mtheta`` at that ``beta`` (:func:`pigfem.analytical.wall.moments`;
with no wall the arc end is free, so the arc geometry ``R = l / beta`` alone sets the hoop
term). The linear material in both large-deformation forms (SVK and Hencky), E 12.25 MPa,
nu 0.45, Baker Hughes disk at 53.25 %.

Checks pigfem can make exactly: the load pattern (couple ``rs t^2 / 6`` per unit peak
traction, no net force), mesh independence of ``beta``, and the thin-plate limit: at a small
moment the FEM rim rotation tends to the Kirchhoff annular plate's (inner edge clamped,
outer edge moment) at first order in ``t / l`` as the disk gets thinner.
"""

from __future__ import annotations

import numpy as np

from pigfem.analytical.plate import analytical_beta, analytical_moment, plate_rotation
from pigfem.verify import Case, compare, order_result

NAME = "pure_moment"
E = 12.25e6  # [Pa]
NU = 0.45
#: the thesis's stated agreement of the moment-loaded FEM with the analytical model
THESIS_TOL = 0.03
#: analytical arc angles [rad] whose moments load the FEM (from nearly flat to ~60 deg)
BETAS = (0.2, 0.5, 0.8, 1.1)
#: P2 on the graded disk mesh: beta changes by < 1 % between meshes (the thesis's own
#: grid criterion, 108 -> 432 elements)
MESH_TOL = 0.01
#: small-moment load: peak rim traction 1e-3 E, strains ~1e-3, linear regime
SMALL_LOAD = 1e-3
#: the Kirchhoff plate neglects transverse shear and the clamp's through-thickness
#: flexibility: an O(t/l) error, fitted order 1 within 0.15 over t, t/2, t/4 ...
PLATE_ORDER_TOL = 0.15
#: ... and capped at t / l itself (first-order term with a unit coefficient)
PLATE_THICKNESSES = (0.015, 0.0075, 0.00375)  # [m]
#: the consistent rim loads reproduce the couple of a linear traction to round-off
PATTERN_TOL = 1e-12
SIZES = {"quick": (1 / 3, 1 / 4.5), "full": (1 / 3, 1 / 6)}  # [t]
FORMS = ("svk", "hencky")


def moment_sweep(disk, form, size_t, betas=BETAS):
    """FEM pure-moment states loaded with the analytical moments of ``betas``."""
    from pigfem.fem.disk.moment import MomentModel
    from pigfem.studies.efit import linear_material

    model = MomentModel(disk, linear_material(form, E, NU), size=size_t * disk.t)
    return model, model.solve(analytical_moment(disk, betas, E, NU))


def plate_limit():
    """FEM and Kirchhoff rim rotation at a small moment for decreasing thickness."""
    from pigfem.core.materials import LinearElastic
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.disk.moment import MomentModel

    rows = []
    for t in PLATE_THICKNESSES:
        disk = get_disk("bh-53", t=t)
        model = MomentModel(disk, LinearElastic(E, NU))
        moment = SMALL_LOAD * E * model.unit_moment
        sw = model.solve([moment])
        ref = plate_rotation(disk, sw.points[0].moment, E, NU)
        rows.append((t, sw.points[0].beta, ref, sw.dofs, sw.runtime_s, disk.free_length))
    return rows


def compute(level: str):
    from pigfem.core.sealing_disk import get_disk

    disk = get_disk("bh-53")
    results, series = [], {}
    for form in FORMS:
        model, sw = moment_sweep(disk, form, SIZES[level][0])
        beta = sw.column("beta")
        m_fem = sw.column("moment")
        m_an = analytical_moment(disk, beta, E, NU)
        for i in range(beta.size):
            results.append(
                compare(
                    NAME,
                    f"analytical / FEM moment, {form}, beta {beta[i]:.3f} rad [N m/rad]",
                    m_an[i],
                    m_fem[i],
                    THESIS_TOL,
                    dofs=sw.dofs,
                    runtime_s=sw.runtime_s / beta.size,
                    resolution=SIZES[level][0] * disk.t,
                    informational=True,
                    source="thesis Ch. 3.2.2 (within 3 %)",
                    note=f"ratio {m_an[i] / m_fem[i]:.3f}; Mc + Mt = E t^3 rp / (12 R) is a "
                    "beam at rp: no plate modulus E/(1-nu^2), no hoop curvature",
                )
            )
        beta_an = analytical_beta(disk, m_fem, E, NU)
        for i in range(beta.size):
            results.append(
                compare(
                    NAME,
                    f"analytical / FEM beta at the FEM couple, {form}, {m_fem[i]:.3g} N m/rad "
                    "[rad]",
                    beta_an[i],
                    beta[i],
                    THESIS_TOL,
                    dofs=sw.dofs,
                    runtime_s=sw.runtime_s / beta.size,
                    informational=True,
                    source="thesis Ch. 3.2.2 (within 3 %)",
                    note="the same comparison read as a rotation at a given moment",
                )
            )
        series[f"moment_fem_{form}"] = {"x": beta.tolist(), "y": m_fem.tolist()}
        # the load factor's couple on the undeformed rim (a dead load loses lever arm)
        series[f"moment_ref_{form}"] = {"x": beta.tolist(), "y": sw.column("moment_ref").tolist()}
        if form == "svk":
            grid = np.linspace(0.02, max(1.2, float(beta.max())), 60)
            series["moment_analytical"] = {
                "x": grid.tolist(),
                "y": analytical_moment(disk, grid, E, NU).tolist(),
            }
            results.append(
                compare(
                    NAME,
                    "couple of the unit rim traction [N m/rad]",
                    model.unit_moment,
                    disk.rs * disk.t**2 / 6.0,
                    PATTERN_TOL,
                    source="closed form rs t^2 / 6",
                )
            )
            results.append(
                compare(
                    NAME,
                    "net radial force of the unit rim traction [N/rad]",
                    model.net_force,
                    0.0,
                    PATTERN_TOL * disk.rs * disk.t,
                    kind="abs",
                    source="odd traction in z",
                )
            )
            _, fine = moment_sweep(disk, form, SIZES[level][1])
            results.append(
                compare(
                    NAME,
                    f"rim rotation at the largest moment, size t/{1 / SIZES[level][1]:g} [rad]",
                    fine.column("beta")[-1],
                    beta[-1],
                    MESH_TOL,
                    resolution=SIZES[level][1] * disk.t,
                    dofs=fine.dofs,
                    runtime_s=fine.runtime_s,
                    source=f"pigfem mesh t/{1 / SIZES[level][0]:g}",
                )
            )
    rows = plate_limit()
    errs = [abs(b / ref - 1.0) for _, b, ref, *_ in rows]
    ts = [r[0] for r in rows]
    results.append(
        order_result(
            NAME,
            "order in t of FEM vs Kirchhoff plate rim rotation [-]",
            ts,
            errs,
            1.0,
            PLATE_ORDER_TOL,
            runtime_s=sum(r[4] for r in rows),
            source="Kirchhoff annular plate (Timoshenko & Woinowsky-Krieger Sec. 17)",
        )
    )
    for t, b, ref, dofs, dt, l in rows:
        results.append(
            compare(
                NAME,
                f"FEM vs Kirchhoff rim rotation, t {t * 1e3:g} mm [rad]",
                b,
                ref,
                t / l,
                resolution=t,
                dofs=dofs,
                runtime_s=dt,
                source="Kirchhoff annular plate, small moment",
                note="cap t/l: transverse shear and clamp flexibility are O(t/l)",
            )
        )
    series["plate_error"] = {"x": ts, "y": errs}
    return {"results": results, "series": series}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = run.series
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    if "moment_analytical" in s:
        c = s["moment_analytical"]
        ax.plot(c["x"], c["y"], "k-", label="analytical Mc + Mt + Mtheta")
    for j, form in enumerate(FORMS):
        c = s.get(f"moment_fem_{form}")
        if c:
            ax.plot(c["x"], c["y"], "o", color=f"C{j}", label=f"FEM {form}")
    ax.set_xlabel("rim rotation beta [rad]")
    ax.set_ylabel("moment [N m/rad]")
    ax.set_title("pure rim moment, BH disk 53.25 %")
    ax.grid(alpha=0.3)
    ax.legend()
    if "plate_error" in s:
        c = s["plate_error"]
        ax2.loglog(1e3 * np.asarray(c["x"]), c["y"], "o-", label="|FEM / Kirchhoff - 1|")
        ax2.set_xlabel("thickness t [mm]")
        ax2.set_ylabel("relative difference [-]")
        ax2.grid(alpha=0.3, which="both")
        ax2.legend()
    fig.tight_layout()
    path = outdir / "pure_moment.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Pure rim moment: disk FEM (SVK, Hencky) vs the analytical moment balance",
    source="thesis Ch. 3.2.2 (moment-only check, 'within 3 %')",
    description=(
        "A couple on the rim face (radial traction linear in z, no net force) bends the "
        "clamped BH disk (53.25 %, t 15 mm, E 12.25 MPa, nu 0.45) back; the FEM rim "
        "rotation beta sets the analytical internal moment Mc + Mt + Mtheta, compared with "
        "the couple on the deformed rim, for SVK and Hencky kinematics. Checks: the load "
        "pattern, mesh independence, and the thin-plate (Kirchhoff) limit at small moment."
    ),
    tolerance_reason=(
        "3 % is the thesis's claim (informational: pigfem does not reproduce it); beta mesh "
        "change < 1 % as the thesis's grid criterion; the Kirchhoff plate differs at O(t/l) "
        "(fitted order 1 +- 0.15, capped at t/l); the load pattern is exact to round-off."
    ),
    compute=compute,
    ladders={k: list(v) for k, v in SIZES.items()},
    figures=figures,
)
