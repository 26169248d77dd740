"""Closed-form contact formulas of App. D: Winkler constants, Hertz and Johnson consistency.

Recomputes the thesis's Winkler constants K2 / E* (3 pi / 8 = 1.178 from Hertz's half-width,
8 / (3 pi) = 0.848 from its peak pressure, their mean 1.013) by solving the matching
conditions numerically, checks that Hertz's and Winkler's pressures integrate to their load
by quadrature, and that Johnson's approach of a cylinder equals the integrated axis strain
of the Hertz (McEwen) field. The series are the force-indentation curves of thesis Fig. D.3
for the thesis's cylinder (R = 2 m, E = 12.25 MPa, nu = 0.45) on a rigid flat.
"""

from __future__ import annotations

import math

import numpy as np

from pigfem.verify import Case, compare, probe

#: the thesis prints three decimals and truncates 0.8488 to 0.848: one unit of the last digit
THESIS_DIGITS = 1e-3
#: adaptive quadrature (scipy.integrate.quad, epsrel 1e-12) against a closed form
QUADRATURE = 1e-9
#: a numerical root (brentq, xtol 1e-15) against the closed-form constant
ROOT = 1e-10
#: Johnson's depth form is the d >> a limit: O((a/d)^2) at d = 1000 a
ASYMPTOTIC = 1e-5
#: Johnson's centre form replaces the Flamant load at the contact by Hertz's: O(a/R)
DISC = 1e-4

E, NU, R = 12.25e6, 0.45, 2.0
#: the thesis's indentation range of the FEM check [m] (App. D.2, Fig. D.2)
INDENTATIONS = (0.02, 0.5)
SOURCE = "thesis App. D.1-D.2 (Eq. D.9-D.16); Johnson (1985) Contact Mechanics"
NAME = "hertz_formulas"


def _matched_constants(F):
    """K2 / E* from Winkler = Hertz for the half-width and for the peak, by root finding."""
    from scipy.optimize import brentq

    from pigfem.analytical.hertz import effective_modulus, hertz_line_contact, winkler_line_contact

    Es = effective_modulus(E, NU)
    h = hertz_line_contact(F, R, Es)

    def mismatch(attr, ratio):
        K2 = ratio * Es
        w = winkler_line_contact(3.0 * F / (4.0 * K2), R, K2)  # the indentation carrying F
        return getattr(w, attr) / getattr(h, attr) - 1.0

    out = {}
    for attr in ("half_width", "peak_pressure"):
        out[attr] = brentq(lambda q, a=attr: mismatch(a, q), 0.1, 10.0, xtol=1e-15, rtol=1e-15)
    return out


def _axis_integral(F, nu, depth, disc):
    """Approach by quadrature of the plane-strain axis strain (McEwen; plus the disc terms)."""
    from scipy.integrate import quad

    from pigfem.analytical.hertz import hertz_line_contact

    h = hertz_line_contact(F, R, E / (1 - nu**2))
    a, p0 = h.half_width, h.peak_pressure

    def strain(z):
        s = math.sqrt(a * a + z * z)
        sx = -p0 * ((a * a + 2 * z * z) / (a * s) - 2 * z / a)
        sz = -p0 * a / s
        if disc:  # the opposite line load (Flamant) and the uniform tension that frees the disc
            sz += -2 * F / (math.pi * (2 * R - z)) + F / (math.pi * R)
            sx += F / (math.pi * R)
        return -((1 - nu**2) * sz - nu * (1 + nu) * sx) / E

    return quad(strain, 0, depth, points=[a, 10 * a, 100 * a], limit=200, epsrel=1e-12)[0], a


def compute(level):
    from scipy.integrate import quad

    from pigfem.analytical import hertz as hz

    results = []
    c = _matched_constants(3.0e5)
    f = hz.WINKLER_FACTORS
    mean = 0.5 * (c["half_width"] + c["peak_pressure"])
    for q, value, ref, eq in [
        ("K2/E* matching the half-width [-]", c["half_width"], 1.178, "D.14"),
        ("K2/E* matching the peak pressure [-]", c["peak_pressure"], 0.848, "D.15"),
        ("K2/E* mean of the two [-]", mean, 1.013, "D.16"),
    ]:
        results.append(
            compare(
                NAME,
                q,
                value,
                ref,
                THESIS_DIGITS,
                kind="abs",
                source=f"thesis Eq. {eq}",
                note="root of Winkler = Hertz; the thesis's printed three decimals",
            )
        )
    for q, value, ref in [
        ("K2/E* half-width root vs 3 pi/8 [-]", c["half_width"], f["half_width"]),
        ("K2/E* peak root vs 8/(3 pi) [-]", c["peak_pressure"], f["peak"]),
        ("K2/E* mean vs (3 pi/8 + 8/(3 pi))/2 = 1.01346 [-]", mean, f["mean"]),
    ]:
        results.append(compare(NAME, q, value, ref, ROOT, source="closed form"))

    Es = hz.effective_modulus(E, NU)
    loads = (1e4, 1e5, 1e6) if level == "quick" else tuple(np.geomspace(1e3, 1e7, 9))
    for F in loads:
        h = hz.hertz_line_contact(F, R, Es)
        total = quad(h.pressure, -h.half_width, h.half_width, epsabs=0, epsrel=1e-12)[0]
        results.append(
            compare(
                NAME,
                f"Hertz integral of p at F={F:.3g} N/m [N/m]",
                total,
                F,
                QUADRATURE,
                source="Eq. D.12-D.13 by quadrature",
            )
        )
        results.append(
            compare(
                NAME,
                f"Hertz p0 vs 2F/(pi a) at F={F:.3g} N/m [Pa]",
                h.peak_pressure,
                2 * F / (math.pi * h.half_width),
                ROOT,
                source="Eq. D.12-D.13",
            )
        )
    K2 = hz.winkler_stiffness(Es, "thesis")
    for d in INDENTATIONS:
        w = hz.winkler_line_contact(d, R, K2)
        total = quad(w.pressure, -w.half_width, w.half_width, epsabs=0, epsrel=1e-12)[0]
        results.append(
            compare(
                NAME,
                f"Winkler integral of p at delta={d} m [N/m]",
                total,
                4 * K2 * d / 3,
                QUADRATURE,
                source="Eq. D.7-D.9 by quadrature",
            )
        )

    F = 1e4
    a = hz.hertz_line_contact(F, R, Es).half_width
    integral, _ = _axis_integral(F, NU, 1000 * a, disc=False)
    results.append(
        compare(
            NAME,
            "Johnson approach at depth 1000 a vs axis strain [m]",
            hz.cylinder_approach(F, R, E, NU, reference="depth", depth=1000 * a),
            integral,
            ASYMPTOTIC,
            source="McEwen axis stresses by quadrature",
        )
    )
    integral, _ = _axis_integral(1e3, NU, R, disc=True)
    results.append(
        compare(
            NAME,
            "Johnson centre approach vs disc axis strain [m]",
            hz.cylinder_approach(1e3, R, E, NU),
            integral,
            DISC,
            source="McEwen + Flamant + uniform disc stress by quadrature",
        )
    )

    n = 7 if level == "quick" else 25
    delta = np.linspace(*INDENTATIONS, n)
    jc = hz.cylinder_on_flat(delta, R, E, NU)
    dmax = R * math.exp(-1 - NU / (1 - NU))  # the depth form's largest approach at d = R
    dd = delta[delta < 0.95 * dmax]
    jd = hz.cylinder_on_flat(dd, R, E, NU, reference="depth", depth=R)
    series = {
        "johnson_centre": {"x": delta.tolist(), "y": np.atleast_1d(jc.force).tolist()},
        "johnson_depth_R": {"x": dd.tolist(), "y": np.atleast_1d(jd.force).tolist()},
        "hertz_half_width": {"x": delta.tolist(), "y": np.atleast_1d(jc.half_width).tolist()},
        "winkler_a": {"x": delta.tolist(), "y": np.sqrt(2 * R * delta).tolist()},
    }
    for match in ("half_width", "peak", "mean"):
        w = hz.winkler_line_contact(delta, R, hz.winkler_stiffness(Es, match))
        series[f"winkler_force_{match}"] = {"x": delta.tolist(), "y": w.force.tolist()}

    stability = [
        probe(
            "hertz",
            "nu = 0.5 (incompressible)",
            lambda: hz.effective_modulus(E, 0.5),
            sane=lambda v: abs(v - 4 * E / 3) < 1e-6 * E,
        ),
        probe(
            "hertz",
            "F = 1e-9 N/m",
            lambda: hz.hertz_line_contact(1e-9, R, Es).half_width,
            sane=lambda v: 0 < v < 1e-6,
        ),
        probe(
            "hertz",
            "F = 1e12 N/m (a >> R)",
            lambda: hz.hertz_line_contact(1e12, R, Es).peak_pressure,
            sane=lambda v: v > 0,
        ),
        probe("johnson", "indentation 2 m > 4R/e^2", lambda: hz.cylinder_on_flat(2.0, R, E, NU)),
        probe(
            "johnson",
            "indentation 1e-9 m",
            lambda: hz.cylinder_on_flat(1e-9, R, E, NU).force,
            sane=lambda v: v > 0,
        ),
        probe("winkler", "indentation R (a > R)", lambda: hz.winkler_line_contact(R, R, K2)),
    ]
    return {"results": results, "series": series, "stability": stability}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = run.series
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    labels = {
        "johnson_centre": "Johnson, cylinder centre",
        "johnson_depth_R": "Johnson, depth R",
        "winkler_force_half_width": "Winkler K2 = 1.178 E*",
        "winkler_force_peak": "Winkler K2 = 0.848 E*",
        "winkler_force_mean": "Winkler K2 = 1.013 E*",
    }
    for k, lab in labels.items():
        if k in s:
            ax[0].plot(s[k]["x"], np.asarray(s[k]["y"]) / 1e3, label=lab)
    ax[0].set(xlabel="indentation [m]", ylabel="F [kN/m]", title="force vs indentation")
    ax[0].legend(fontsize=7)
    for k, lab in [
        ("hertz_half_width", "Hertz (Johnson force)"),
        ("winkler_a", "Winkler sqrt(2 R delta)"),
    ]:
        ax[1].plot(s[k]["x"], s[k]["y"], label=lab)
    ax[1].set(xlabel="indentation [m]", ylabel="a [m]", title="half-width")
    ax[1].legend(fontsize=7)
    fig.suptitle("cylinder R = 2 m, E = 12.25 MPa, nu = 0.45 on a rigid flat", fontsize=9)
    fig.tight_layout()
    path = outdir / "hertz_formulas.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Hertz line contact, Winkler K2 and Johnson's cylinder approach (closed forms)",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "thesis constants: one unit of the third printed decimal (0.8488 is printed 0.848); "
        "roots and closed forms: round-off; quadratures: their requested accuracy; "
        "Johnson's forms: their asymptotic remainders O((a/d)^2) and O(a/R)"
    ),
    compute=compute,
    ladders={"quick": "3 loads, 7 indentations", "full": "9 loads, 25 indentations"},
    figures=figures,
)
