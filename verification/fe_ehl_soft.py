"""Lubricated FE contact, soft limit: an elastomer cylinder in the soft-EHL regime.

The FE cylinder of the Hertz set-up (R = 10 mm, E = 12.25 MPa, nu = 0.45, linear
material, plane strain, load 1000 N/m, eta = 0.1 Pa s, smooth surfaces) sliding on a rigid
flat, solved with its film by the coupled Newton and continued down in speed from a nearly
rigid film. Its minimum and central film thickness are compared with the published
isoviscous-elastic line-contact results: Herrebrugh's minimum film in Johnson's and
Hamrock's regime form, :math:`g_H = 3.10 g_E^{0.8}`, and Moes's central-film asymptote
:math:`H_c = 2.621 M^{-1/5}`, over the speeds where the elasticity parameter
:math:`g_E = W/\\bar U^{1/2}` is 8 or more (the isoviscous-elastic regime); the exponent of
:math:`h_{min}(U)` against the regime's 0.6.

Findings. The FE film follows both asymptotes within a few percent over two decades of
speed (g_E from 8 to 81): h_min/fit from 1.05 to 0.97, h_c/fit from 1.04 to 0.96 on the
finest arc; the fitted exponent is 0.62 against 0.6 (the FE contact is finite: at g_E = 8
the film is still 5 % above the asymptote). h_c/h_min = 1.27 as the two asymptotes give
(1.28). The two ways of applying the film (follower pressure on the body surface with the
body-side shear, or wall-normal pressure with the wall-side shear) give the same friction
within 1 %, as the film's momentum balance requires.

Beside it, pigfem's Winkler-EHL line contact (:mod:`pigfem.lubrication.line_ehl`: the
same radius, load, viscosity, flooded inlet and Reynolds cavitation condition) with the
stiffness the thesis's rule gives the FE cylinder's Hertz contact (App. D.2:
:math:`k = K_2/a`, :math:`K_2 = 1.013 E^*`, ``a`` the Winkler half-width at the load;
the FE cylinder reproduces Hertz's half-width and peak pressure, case ``hertz_cylinder``),
not fitted to a film. Findings (full level): the two films agree at 1 m/s (h_min within
1 %, h_c within 8 %) and part as the speed falls: the Winkler film is 6 %, 15 %, 27 %,
41 % thicker in h_min at 0.3, 0.1, 0.03, 0.01 m/s (h_c 3 % to 25 %). The exponents
differ: 0.54 for the Winkler h_min(U) against 0.62 for the FE. This is the known
limitation of a Winkler foundation, not a stiffness choice: its deflection is local, so
the inlet gap closes linearly outside the dry contact and the film scales as
:math:`(\\eta U R/(k a))^{1/2}` (the Poiseuille flow at the dry edge's pressure slope
:math:`ka/R`), while the half-space deflects ahead of the contact (the inlet gap closes
as :math:`(|z|-a)^{3/2}`) and its film goes as :math:`U^{0.6}`. No constant stiffness
closes a gap in the exponent: the two Hertz matches that bracket the thesis's constant
(:math:`K_2 = 3\\pi/8\\,E^*` and :math:`8/(3\\pi)\\,E^*`) move the Winkler film by -7 %
and +9 % only. Checked: the exponent gap FE minus Winkler against the asymptotes' 0.1
(within 0.05: both exponents lie a few hundredths above their asymptotes at g_E 8-80);
the FE-Winkler differences themselves are reported.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare

NAME = "fe_ehl_soft"
SOURCE = (
    "Herrebrugh (1968) via Johnson (1985) / Hamrock (2004) regime fit g_H = 3.10 g_E^0.8; "
    "Moes (1992) central film H = 2.621 M^-1/5; pigfem Winkler-EHL line contact"
)
R, E, NU, LOAD, ETA = 0.01, 12.25e6, 0.45, 1000.0, 0.1
SPEEDS = {"quick": (1.0, 0.3, 0.1), "full": (1.0, 0.3, 0.1, 0.03, 0.01)}
REFINE = {"quick": 4, "full": 6}
#: the regime fits are asymptotes of g_E -> inf drawn through numerical solutions; the FE
#: contact at g_E = 8..80 is finite (5 % above at g_E = 8) and its arc discretized
FIT_TOL = 0.08
#: exponent of h_min(U) in the isoviscous-elastic regime and the accepted deviation
EXPONENT, EXPONENT_TOL = 0.6, 0.04
#: film momentum: surface and wall application of the film give one friction force
MOMENTUM_TOL = 0.02
#: the applied load is carried by the film: the Newton tolerance
LOAD_TOL = 1e-6
#: Winkler-EHL beside: nodes of its uniform grid on the FE film arc (h_min grid-converged
#: to 1e-4 at 1601 nodes down to 0.1 m/s, at 3201 down to 0.01 m/s)
WINKLER_NODES = {"quick": 1601, "full": 3201}
#: FE vs Winkler is reported, not checked (different elasticity): within 10 % reads
#: "agrees", beyond it "differs"
WINKLER_REPORT_TOL = 0.10
#: the soft-limit exponents of h_min(U): 0.6 for the half-space (Herrebrugh), 0.5 for the
#: Winkler foundation (line_ehl Notes); at g_E 8-80 each lies a few hundredths above its
#: asymptote (FE 0.03, Winkler 0.04-0.06 measured), so their gap is 0.1 within 0.05
EXPONENT_GAP, EXPONENT_GAP_TOL = 0.1, 0.05
#: K2/E* of the two Hertz matches (App. D.2) that bracket the thesis's mean 1.013
WINKLER_BRACKET = {"3 pi/8 (Hertz a)": 3 * np.pi / 8, "8/(3 pi) (Hertz p0)": 8 / (3 * np.pi)}


def compute(level):
    from pigfem.fem.lubricated.cylinder import LubricatedCylinder, ehl_line_film
    from pigfem.verify import timed

    cyl = LubricatedCylinder(R, E, NU, LOAD, eta=ETA, refine=REFINE[level])
    rs, dt = timed(cyl.run, list(SPEEDS[level]))
    results, series = [], {}
    hmin, hc, fit_min, fit_c, u = [], [], [], [], []
    for r in rs:
        f = ehl_line_film(R, E, NU, LOAD, r.speed, ETA)
        note = f"g_E {f['g_E']:.1f}; {r.iterations} Newton iterations"
        results.append(
            compare(
                NAME,
                f"h_min at {r.speed:g} m/s [m]",
                r.h_min,
                f["h_min_soft"],
                FIT_TOL,
                resolution=float(cyl.contact_width),
                dofs=cyl.dofs,
                runtime_s=r.runtime_s,
                source=SOURCE,
                note=note,
            )
        )
        results.append(
            compare(
                NAME,
                f"h_central at {r.speed:g} m/s [m]",
                r.h_central,
                f["h_central_soft"],
                FIT_TOL,
                dofs=cyl.dofs,
                runtime_s=r.runtime_s,
                source=SOURCE,
                note=note,
            )
        )
        results.append(
            compare(
                NAME,
                f"film load at {r.speed:g} m/s [N/m]",
                r.load,
                LOAD,
                LOAD_TOL,
                dofs=cyl.dofs,
                source="equilibrium",
            )
        )
        hmin.append(r.h_min)
        hc.append(r.h_central)
        fit_min.append(f["h_min_soft"])
        fit_c.append(f["h_central_soft"])
        u.append(r.speed)
    slope = float(np.polyfit(np.log(u), np.log(hmin), 1)[0])
    results.append(
        compare(
            NAME,
            "exponent of h_min(U) [-]",
            slope,
            EXPONENT,
            EXPONENT_TOL,
            kind="abs",
            runtime_s=dt,
            source="isoviscous-elastic regime, h ~ U^0.6",
            note=f"least squares over {len(u)} speeds ({u[0]:g} to {u[-1]:g} m/s)",
        )
    )
    series["h_min"] = {"x": u, "y": hmin, "fit": fit_min}
    series["h_central"] = {"x": u, "y": hc, "fit": fit_c}
    w_results, w_series = _winkler(level, cyl, rs, slope)
    results += w_results
    series.update(w_series)
    for r in (rs[0], rs[-1]):
        series[f"profile_{r.speed:g}"] = {"x": r.z.tolist(), "y": r.p.tolist(), "h": r.h.tolist()}
    if level == "full":
        mus = []
        for traction in ("surface", "wall"):
            c = LubricatedCylinder(
                R, E, NU, LOAD, eta=ETA, refine=REFINE["quick"], traction=traction
            )
            mus.append(c.run([1.0])[0].mu)
        results.append(
            compare(
                NAME,
                "friction at 1 m/s: surface vs wall application of the film [-]",
                mus[0],
                mus[1],
                MOMENTUM_TOL,
                source="film momentum balance",
            )
        )
    return {"results": results, "series": series}


def _winkler(level, cyl, rs, fe_slope):
    """pigfem's Winkler-EHL cylinder with the Hertz-matched stiffness, beside the FE film.

    Same radius, load, viscosity and speeds; its film spans the FE film arc (the same
    flooded inlet); stiffness :func:`~pigfem.lubrication.line_contact.winkler_stiffness`
    (thesis App. D.2, K2 = 1.013 E*, the FE cylinder's Hertz contact), not fitted to a film.
    """
    from pigfem.lubrication import WinklerCylinder, solve_line_ehl, winkler_stiffness
    from pigfem.lubrication.footprint import WINKLER_CONSTANT
    from pigfem.verify import timed

    e_star = E / (1.0 - NU**2)
    k_matched = winkler_stiffness(LOAD, R, e_star)
    n = WINKLER_NODES[level]
    w = cyl.contact_width

    def winkler(constant, speed):
        k = winkler_stiffness(LOAD, R, e_star, constant)
        return timed(
            solve_line_ehl,
            WinklerCylinder(R, k, LOAD, ETA, inlet=-w, outlet=w),
            speed,
            n_nodes=n,
        )

    results, hmin, hc, u, profiles = [], [], [], [], {}
    for r in rs:
        sol, dt = winkler(WINKLER_CONSTANT, r.speed)
        note = (
            f"Winkler k = {k_matched:.4g} Pa/m, {n} nodes, {sol.iterations} Newton "
            f"iterations; FE/Winkler - 1 = {{:+.3f}}"
        )
        for key, fe in (("h_min", r.h_min), ("h_central", r.h_central)):
            results.append(
                compare(
                    NAME,
                    f"Winkler-EHL vs FE: {key} at {r.speed:g} m/s [m]",
                    getattr(sol, key),
                    fe,
                    WINKLER_REPORT_TOL,
                    resolution=float(w / (n - 1)),
                    dofs=n,
                    runtime_s=dt,
                    source="pigfem Winkler-EHL line contact, Hertz-matched stiffness",
                    note=note.format(fe / getattr(sol, key) - 1.0),
                    informational=True,
                )
            )
        hmin.append(sol.h_min)
        hc.append(sol.h_central)
        u.append(r.speed)
        if r is rs[0] or r is rs[-1]:
            profiles[f"winkler_profile_{r.speed:g}"] = {"x": sol.z.tolist(), "y": sol.p.tolist()}
    slope = float(np.polyfit(np.log(u), np.log(hmin), 1)[0])
    results.append(
        compare(
            NAME,
            "Winkler-EHL: exponent of h_min(U) [-]",
            slope,
            0.5,
            EXPONENT_GAP_TOL,
            kind="abs",
            source="Winkler soft-limit scaling h ~ (eta U R / (k a))^(1/2)",
            note=f"least squares over {len(u)} speeds; the asymptote is reached below 1e-3 m/s",
            informational=True,
        )
    )
    results.append(
        compare(
            NAME,
            "exponent gap of h_min(U), FE minus Winkler [-]",
            fe_slope - slope,
            EXPONENT_GAP,
            EXPONENT_GAP_TOL,
            kind="abs",
            source="half-space U^0.6 (Herrebrugh) vs Winkler U^0.5",
            note="the nonlocal inlet deflection of the half-space: no stiffness closes it",
        )
    )
    slow = rs[-1]
    for label, constant in WINKLER_BRACKET.items():
        sol, dt = winkler(constant, slow.speed)
        results.append(
            compare(
                NAME,
                f"Winkler-EHL K2 = {label} vs FE: h_min at {slow.speed:g} m/s [m]",
                sol.h_min,
                slow.h_min,
                WINKLER_REPORT_TOL,
                dofs=n,
                runtime_s=dt,
                source="pigfem Winkler-EHL line contact",
                note="h ~ K2^(-1/2): the two Hertz matches move the film by -7 % and +9 %",
                informational=True,
            )
        )
    series = {
        "winkler_h_min": {"x": u, "y": hmin},
        "winkler_h_central": {"x": u, "y": hc},
        **profiles,
    }
    return results, series


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = run.series
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for key, style in (("h_min", "o"), ("h_central", "s")):
        c = s[key]
        ax[0].loglog(c["x"], np.asarray(c["y"]) * 1e6, style, label=f"FE {key}")
        ax[0].loglog(c["x"], np.asarray(c["fit"]) * 1e6, "--", label=f"fit {key}")
        wk = s.get(f"winkler_{key}")
        if wk:
            ax[0].loglog(wk["x"], np.asarray(wk["y"]) * 1e6, ":", label=f"Winkler {key}")
    ax[0].set(xlabel="sliding speed [m/s]", ylabel="film [um]", title="soft cylinder")
    ax[0].legend(fontsize=7)
    for key, c in s.items():
        if key.startswith("profile_"):
            z = np.asarray(c["x"]) * 1e3
            ax[1].plot(z, np.asarray(c["y"]) / 1e6, label=f"FE p at {key[8:]} m/s")
        elif key.startswith("winkler_profile_"):
            z = np.asarray(c["x"]) * 1e3
            ax[1].plot(z, np.asarray(c["y"]) / 1e6, ":", label=f"Winkler p at {key[16:]} m/s")
    ax[1].set(xlabel="x [mm]", ylabel="pressure [MPa]")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    path = outdir / "fe_ehl_soft.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title=(
        "Lubricated FE contact: soft cylinder vs the isoviscous-elastic line-contact fits "
        "and the Winkler-EHL cylinder"
    ),
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "8 %: the fits are g_E -> inf asymptotes, the FE contact at g_E 8-80 is finite and "
        "its arc discretized; exponent 0.6 within 0.04; "
        "load: Newton tolerance; film momentum 2 %; FE vs Winkler reported (10 % marks "
        "agreement), their exponent gap 0.1 within 0.05"
    ),
    compute=compute,
    ladders={
        "quick": "arc refine 4, 1 / 0.3 / 0.1 m/s; Winkler 1601 nodes",
        "full": "arc refine 6, 1 to 0.01 m/s (two decades); Winkler 3201 nodes",
    },
    figures=figures,
)
