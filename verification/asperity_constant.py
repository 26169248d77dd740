"""Constants of the EHL model recomputed by quadrature (thesis App. D.2-D.3).

- Greenwood-Williamson (App. D.3): with the thesis's exponential height density
  ``phi(z) = exp(-z/sigma) / (sigma sqrt(2 pi))`` and Hertzian asperities
  ``g(w) = 4/3 E* Ra^1/2 w^3/2``, the load is ``P = Na int_h^inf g(z - h) phi(z) dz``
  ``= C Ks E* exp(-h/sigma)`` with ``C = 4/3 Gamma(5/2) / sqrt(2 pi) = 1/sqrt(2)``; the
  thesis rounds it to 0.707. The double integral is done by quadrature at several ``h`` (so
  the ``exp(-h/sigma)`` law is checked too), not from the Gamma function.
- Winkler (App. D.2): ``K2 / E*`` that makes the Winkler line contact reproduce the Hertz
  half-width (3 pi / 8 = 1.178) or peak pressure (8 / (3 pi) = 0.848), found by root finding
  on load integrals done by quadrature; the thesis uses their mean 1.013.
"""

from __future__ import annotations

import math

from pigfem.verify import Case, compare

NAME = "asperity_constant"
SOURCE = "thesis App. D.2 (Eq. D.9-D.16), App. D.3 (Eq. D.19-D.26)"
#: the thesis prints three decimals: half a unit of the last digit (0.8488 -> 0.848 is a
#: truncation, one unit)
THESIS_DIGITS = 1e-3
#: adaptive quadrature with epsrel 1e-12 against the closed form
QUADRATURE = 1e-9
#: the film heights at which the GW integral is evaluated [sigma]
HEIGHTS = {"quick": (0.0, 1.0, 3.0), "full": (0.0, 0.5, 1.0, 2.0, 3.0, 5.0)}


def _gw_constant(h_over_sigma, sigma=6.7e-6):
    """``P / (Ks E* exp(-h/sigma))`` by quadrature of Eq. D.21 with E* = Ks = 1."""
    from scipy.integrate import quad

    h = h_over_sigma * sigma

    def integrand(z):
        w = z - h
        return 4.0 / 3.0 * w**1.5 * math.exp(-z / sigma) / (sigma * math.sqrt(2 * math.pi))

    # Ra^1/2 Na sigma^3/2 = Ks = 1: the integral carries sigma^3/2 through w^3/2
    val = quad(integrand, h, h + 60 * sigma, epsabs=0.0, epsrel=1e-13, limit=200)[0]
    return val / sigma**1.5 / math.exp(-h_over_sigma)


def _winkler_ratio(match):
    """K2 / E* from Winkler = Hertz (half-width or peak pressure), loads by quadrature."""
    from scipy.integrate import quad
    from scipy.optimize import brentq

    F, R, Es = 3.0e5, 2.0, 12.25e6 / (1 - 0.45**2)
    a_h = math.sqrt(4 * F * R / (math.pi * Es))
    p0_h = math.sqrt(F * Es / (math.pi * R))

    def winkler(ratio):
        K2 = ratio * Es

        # indentation d carrying F: int (K2/a)(d - x^2/2R) dx over |x| < a = sqrt(2 R d)
        def load(d):
            a = math.sqrt(2 * R * d)
            return quad(lambda x: K2 / a * (d - x * x / (2 * R)), -a, a, epsrel=1e-13)[0] - F

        d = brentq(load, 1e-12, 10.0, xtol=1e-16, rtol=1e-15)
        a = math.sqrt(2 * R * d)
        return a, K2 / a * d

    if match == "half_width":
        return brentq(lambda q: winkler(q)[0] / a_h - 1.0, 0.1, 10.0, xtol=1e-15, rtol=1e-14)
    return brentq(lambda q: winkler(q)[1] / p0_h - 1.0, 0.1, 10.0, xtol=1e-15, rtol=1e-14)


def compute(level):
    from pigfem.lubrication import GW_CONSTANT, WINKLER_CONSTANT
    from pigfem.verify import timed

    results = []
    for hs in HEIGHTS[level]:
        c, dt = timed(_gw_constant, hs)
        results += [
            compare(
                NAME,
                f"GW constant by quadrature at h = {hs} sigma vs 0.707 [-]",
                c,
                0.707,
                THESIS_DIGITS / 2,
                kind="abs",
                runtime_s=dt,
                source="thesis Eq. 5.14, D.26",
            ),
            compare(
                NAME,
                f"GW constant by quadrature at h = {hs} sigma vs 1/sqrt(2) [-]",
                c,
                1.0 / math.sqrt(2.0),
                QUADRATURE,
                runtime_s=dt,
                source="4/3 Gamma(5/2)/sqrt(2 pi)",
            ),
        ]
    results.append(
        compare(
            NAME,
            "pigfem.lubrication.footprint.GW_CONSTANT vs 1/sqrt(2) [-]",
            GW_CONSTANT,
            1.0 / math.sqrt(2.0),
            1e-15,
            source="closed form",
        )
    )
    k_a, dt_a = timed(_winkler_ratio, "half_width")
    k_p, dt_p = timed(_winkler_ratio, "peak")
    mean = 0.5 * (k_a + k_p)
    results += [
        compare(
            NAME,
            "K2/E* matching the Hertz half-width vs 1.178 [-]",
            k_a,
            1.178,
            THESIS_DIGITS,
            kind="abs",
            runtime_s=dt_a,
            source="thesis Eq. D.14",
        ),
        compare(
            NAME,
            "K2/E* matching the Hertz half-width vs 3 pi/8 [-]",
            k_a,
            3 * math.pi / 8,
            QUADRATURE,
            runtime_s=dt_a,
            source="closed form",
        ),
        compare(
            NAME,
            "K2/E* matching the Hertz peak pressure vs 0.848 [-]",
            k_p,
            0.848,
            THESIS_DIGITS,
            kind="abs",
            runtime_s=dt_p,
            source="thesis Eq. D.15",
        ),
        compare(
            NAME,
            "K2/E* matching the Hertz peak pressure vs 8/(3 pi) [-]",
            k_p,
            8 / (3 * math.pi),
            QUADRATURE,
            runtime_s=dt_p,
            source="closed form",
        ),
        compare(
            NAME,
            "K2/E* mean vs 1.013 used by the EHL model [-]",
            mean,
            WINKLER_CONSTANT,
            THESIS_DIGITS,
            kind="abs",
            source="thesis Eq. D.16, 5.6",
            note="exact mean 1.01346; the thesis rounds to 1.013",
        ),
    ]
    return results


CASE = Case(
    name=NAME,
    title="EHL constants by quadrature: GW 0.707, Winkler 1.178 / 0.848 / 1.013",
    source=SOURCE,
    description=__doc__.split("\n\n", 1)[1].replace("\n", " "),
    tolerance_reason=(
        "Against the thesis: its printed three decimals. Against the closed forms: the "
        "quadrature and root-finding accuracy (epsrel 1e-13, xtol 1e-15)."
    ),
    compute=compute,
    ladders={k: v for k, v in HEIGHTS.items()},
)
