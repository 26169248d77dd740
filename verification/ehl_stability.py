"""Stiff and extreme inputs of the Winkler-EHL solver: converge or stop with a named error.

Speeds 1e-3 to 1e2 m/s, roughness sigma 1e-7 to 1e-4 m, Ks over two decades around Table 5.1
(0.00115 to 0.115), a pressure drop over the gap up to 1 bar and chamfers 0 and 5 mm. Each
entry must converge (final residual below 1e-8 of the mean contact pressure, positive film,
0 < Fwall / int Pt <= 1) or raise ``ConvergenceError`` naming the last converged speed. The
quick level varies one input at a time around Table 5.1 plus the corners; the full level runs
the whole factorial matrix.

Where a film below the asperity mean plane is the dry answer (short or no chamfer, small
sigma), the fluid must carry the load as ``u -> 0`` with a film that thins like ``u^1/2``
and an outlet layer thinner than the mesh resolves; those entries stop with a named error.
"""

from __future__ import annotations

import itertools

from pigfem.verify import Case, stability_summary

NAME = "ehl_stability"
SOURCE = "pigfem stability matrix"
#: the converged balance, relative to the mean contact pressure: Newton stops at 1e-10
#: (pigfem.lubrication.ehl.RTOL), so 1e-8 certifies a converged state with margin
TOL_RESIDUAL = 1e-8
SPEEDS = (1e-3, 1e-1, 1e1, 1e2)
SIGMAS = (1e-7, 1e-6, 1e-5, 1e-4)
KS = (0.00115, 0.0115, 0.115)
DPS = (0.0, 1e5)
CHAMFERS = (0.0, 0.005)
NODES = 400


def _sane(sol):
    return (
        sol.residual < TOL_RESIDUAL
        and sol.film_height_min > 0.0
        and 0.0 < sol.force_conservation <= 1.0
    )


def _describe(sol):
    return (
        f"mu {sol.mu:.4g}, h {sol.film_height_min:.3g}..{sol.film_height_max:.3g} m, "
        f"cons {sol.force_conservation:.4f}, residual {sol.residual:.1e}"
    )


def _inputs(level):
    base = {"speed": 1.0, "sigma": 6.7e-6, "Ks": 0.0115, "dp": 0.0, "chamfer": 0.005}
    if level == "full":
        for u, s, k, dp, c in itertools.product(SPEEDS, SIGMAS, KS, DPS, CHAMFERS):
            yield {"speed": u, "sigma": s, "Ks": k, "dp": dp, "chamfer": c}
        return
    for key, values in (
        ("speed", SPEEDS),
        ("sigma", SIGMAS),
        ("Ks", KS),
        ("dp", DPS),
        ("chamfer", CHAMFERS),
    ):
        for v in values:
            yield {**base, key: v}
    for u, s, c in itertools.product((SPEEDS[0], SPEEDS[-1]), (SIGMAS[0], SIGMAS[-1]), CHAMFERS):
        yield {"speed": u, "sigma": s, "Ks": KS[-1], "dp": DPS[-1], "chamfer": c}


def compute(level):
    from pigfem.lubrication import EHLParams, solve_ehl
    from pigfem.verify import probe

    entries = []
    seen = set()
    for inp in _inputs(level):
        key = tuple(sorted(inp.items()))
        if key in seen:
            continue
        seen.add(key)
        speed = inp["speed"]
        p = EHLParams(sigma=inp["sigma"], Ks=inp["Ks"], dp=inp["dp"], chamfer=inp["chamfer"])
        label = (
            f"u={speed:g} m/s sigma={inp['sigma']:g} m Ks={inp['Ks']:g} "
            f"dP={inp['dp']:g} Pa c={inp['chamfer']:g} m"
        )
        entries.append(
            probe(
                "ehl",
                label,
                lambda p=p, u=speed: solve_ehl(p, u, n_nodes=NODES),
                sane=_sane,
                describe=_describe,
                iterations=lambda s: s.iterations,
            )
        )
    results = [stability_summary(NAME, entries, SOURCE)]
    return {"results": results, "stability": entries}


CASE = Case(
    name=NAME,
    title="Winkler-EHL stability matrix: speed, roughness, Ks, pressure drop, chamfer",
    source=SOURCE,
    description=__doc__.split("\n\n", 1)[0].replace("\n", " "),
    tolerance_reason="Every entry acceptable: converged with a sane state or a named error.",
    compute=compute,
    ladders={"quick": "one at a time + corners", "full": "full factorial (192 entries)"},
)
