"""Limits of the Winkler-EHL model at Table 5.1: dry contact, the inlet-limited film, Stribeck.

- ``u -> 0``: the film pressure vanishes and ``Pt(h) = Pa(h)`` node by node (Lambert W, see
  :func:`pigfem.lubrication.footprint.dry_film_height`), so mu tends to
  ``mu_dry int Pa / Fwall``. That is above
  ``mu_dry`` because the Winkler springs add ``K int h`` to the load (conservation < 1).
- ``eta u -> inf``: the inlet node keeps ``K h = Pa(h)`` (``Pf(a+) = 0``, zero indentation),
  and the film can only converge from there, so the film tends to that inlet value
  ``h_e`` everywhere: Fwall / int Pt -> Fwall / (Fwall + K h_e (a+ - a-)) = 0.6515, and the
  Couette shear ``eta u (a+ - a-) / h_e`` dominates the friction. Together with the dry value
  (0.8717) this bounds the conservation of force the stated equations can give.
- mu falls monotonically along the Stribeck curve from 1e-2 m/s up to the thesis's 10 m/s; its
  minimum (about 60 m/s) marks the start of the hydrodynamic branch. Below 1e-2 m/s mu first
  rises by ~1e-6: the Couette shear grows linearly in u with a larger slope than the relief
  of the asperity friction.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare

NAME = "ehl_limits"
SOURCE = "thesis Ch. 5 (Eq. 5.12-5.24); closed-form limits of the stated equations"
#: u = 1e-6 m/s: the film pressure is O(u) (measured drift 3e-9 in mu), round-off beyond
TOL_DRY = 1e-7
#: eta u 1e6 times Table 5.1: the approach to the inlet film is O((eta u)^-1/2)-slow;
#: measured 2e-5 relative, x5 margin
TOL_INLET = 1e-4
#: the shear at eta u -> inf: same slow approach as the film (measured 5e-5), x10 margin
TOL_SHEAR = 5e-4
#: below 1e-2 m/s mu rises by the difference of two linear slopes: measured 1.0e-6 per
#: 1.6x step of speed, x10 margin
TOL_SLOW_RISE = 1e-5
NODES = {"quick": 400, "full": 1600}


def compute(level):
    from pigfem.lubrication import EHLParams, dry_film_height, geometry_of, solve_ehl, stribeck

    n = NODES[level]
    p = EHLParams()
    g = geometry_of(p)
    results, series = [], {}
    # dry limit
    sol = solve_ehl(p, 1e-6, n_nodes=n)
    hd = dry_film_height(p, sol.x)
    pa = p.asperity_pressure0 * np.exp(-hd / p.sigma)
    pt = g.stiffness * (g.delta_o - g.ho(sol.x) + hd)
    dx = np.diff(sol.x)
    mu_dry = p.mu_dry * np.sum(0.5 * (pa[1:] + pa[:-1]) * dx) / p.fwall
    cons_dry = p.fwall / np.sum(0.5 * (pt[1:] + pt[:-1]) * dx)
    kw = {"resolution": 1.0 / n, "dofs": 2 * n, "runtime_s": sol.runtime_s}
    results += [
        compare(
            NAME,
            "mu at 1e-6 m/s vs dry Lambert-W film [-]",
            sol.mu,
            mu_dry,
            TOL_DRY,
            source="Pt = Pa node by node",
            note="above mu_dry: Winkler adds K int h",
            **kw,
        ),
        compare(
            NAME,
            "conservation at 1e-6 m/s vs dry film [-]",
            sol.force_conservation,
            cons_dry,
            TOL_DRY,
            source="Pt = Pa node by node",
            **kw,
        ),
    ]
    # inlet-limited (hydrodynamic) limit, speed as the parameter: eta u = 1e6 x Table 5.1
    u_big = 1e6
    big = solve_ehl(p, u_big, n_nodes=n)
    he = float(dry_film_height(p, np.array([g.a_plus]))[0])
    length = g.a_plus - g.a_minus
    cons_inf = p.fwall / (p.fwall + g.stiffness * he * length)
    kw = {"resolution": 1.0 / n, "dofs": 2 * n, "runtime_s": big.runtime_s}
    results += [
        compare(
            NAME,
            "conservation at eta u -> inf vs inlet-film bound [-]",
            big.force_conservation,
            cons_inf,
            TOL_INLET,
            source="Fwall/(Fwall + K h_e (a+ - a-))",
            note="thesis 0.526 at 10 m/s is below",
            **kw,
        ),
        compare(
            NAME,
            "mean film at eta u -> inf vs inlet film h_e [m]",
            float(
                np.sum(0.5 * (big.film_height[1:] + big.film_height[:-1]) * np.diff(big.x))
                / length
            ),
            he,
            TOL_INLET,
            source="K h_e = Pa(h_e)",
            **kw,
        ),
        compare(
            NAME,
            "fluid friction at eta u -> inf vs Couette eta u L / h_e [N/m]",
            big.friction_fluid,
            p.eta * u_big * length / he,
            TOL_SHEAR,
            source="Couette shear of a uniform film",
            **kw,
        ),
    ]
    # Stribeck: monotone over the thesis range
    curve = stribeck(p, np.logspace(-3, 2, 26 if level == "quick" else 101), n_nodes=n)
    band = (curve.speed >= 1e-2) & (curve.speed <= 10.0)
    rises = int(np.sum(np.diff(curve.mu[band]) > 0.0))
    slow = curve.speed <= 1e-2
    results += [
        compare(
            NAME,
            "increases of mu along the Stribeck curve, 1e-2..10 m/s [count]",
            rises,
            0,
            0.0,
            kind="abs",
            runtime_s=curve.runtime_s,
            source="thesis Fig. 5.7 (falling branch)",
            note=(
                f"minimum mu {curve.mu.min():.4f} at {curve.speed[np.argmin(curve.mu)]:.3g} m/s"
            ),
        ),
        compare(
            NAME,
            "largest rise of mu below 1e-2 m/s [-]",
            max(0.0, float(np.max(np.diff(curve.mu[slow])))),
            0.0,
            TOL_SLOW_RISE,
            kind="abs",
            source="slopes of the two friction parts at u -> 0",
            note=(
                "Couette shear and asperity relief are both linear in u there and the "
                "shear's slope is larger: mu first rises by ~1e-6"
            ),
        ),
    ]
    series["stribeck"] = {k: v for k, v in curve.to_dict().items() if isinstance(v, list)}
    series["bounds"] = {
        "conservation_dry": float(cons_dry),
        "conservation_inlet": cons_inf,
        "mu_dry_limit": float(mu_dry),
        "inlet_film_over_sigma": he / p.sigma,
    }
    return {"results": results, "series": series}


def figures(run, outdir):
    from pigfem.lubrication import StribeckCurve, plot_stribeck

    s = run.series["stribeck"]
    curve = StribeckCurve.from_arrays(s, mu_dry=0.9)
    return [
        plot_stribeck(
            curve,
            outdir / "ehl_stribeck.png",
            title="Stribeck curve, Table 5.1 (cf. thesis Fig. 5.7)",
        )
    ]


CASE = Case(
    name=NAME,
    title="Winkler-EHL limits: dry contact, inlet-limited film, monotone Stribeck branch",
    source=SOURCE,
    description=__doc__.split("\n\n", 1)[1].replace("\n", " "),
    tolerance_reason=(
        "The limits are approached at finite speed: O(u) at 1e-6 m/s for the dry limit, the "
        "measured slow approach for the inlet film at 1e6 times the Table 5.1 eta u."
    ),
    compute=compute,
    ladders={k: (v,) for k, v in NODES.items()},
    figures=figures,
)
