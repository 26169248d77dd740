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
within 1 %, as the film's momentum balance requires. Not done: the comparison with a
Winkler film of matching stiffness (pigfem's Winkler-EHL has the rim's wedge footprint,
not a cylinder).
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare

NAME = "fe_ehl_soft"
SOURCE = (
    "Herrebrugh (1968) via Johnson (1985) / Hamrock (2004) regime fit g_H = 3.10 g_E^0.8; "
    "Moes (1992) central film H = 2.621 M^-1/5"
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
    ax[0].set(xlabel="sliding speed [m/s]", ylabel="film [um]", title="soft cylinder")
    ax[0].legend(fontsize=7)
    for key, c in s.items():
        if key.startswith("profile_"):
            z = np.asarray(c["x"]) * 1e3
            ax[1].plot(z, np.asarray(c["y"]) / 1e6, label=f"p at {key[8:]} m/s")
    ax[1].set(xlabel="x [mm]", ylabel="pressure [MPa]")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    path = outdir / "fe_ehl_soft.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Lubricated FE contact: soft cylinder vs the isoviscous-elastic line-contact fits",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "8 %: the fits are g_E -> inf asymptotes, the FE contact at g_E 8-80 is finite and "
        "its arc discretized; exponent 0.6 within 0.04; "
        "load: Newton tolerance; film momentum 2 %"
    ),
    compute=compute,
    ladders={
        "quick": "arc refine 4, 1 / 0.3 / 0.1 m/s",
        "full": "arc refine 6, 1 to 0.01 m/s (two decades)",
    },
    figures=figures,
)
