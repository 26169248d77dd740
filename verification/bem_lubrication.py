"""BEM lubrication model of thesis Ch. 7 on the node ladder of Fig. 7.4 (Table 7.1).

The disk cross-section (plane strain, nu = 0.5) is clamped between the spacers and pressed
0.5 mm into the wall; asperity and Reynolds fluid pressures act on the rim face (thesis
traction law, Eq. 7.3-7.4). Newton on the film height converges when the film that makes the
tractions and the gap they produce agree to 1e-3 sigma (asperity pressure to 0.1 %).

Checked: radial equilibrium of the BEM (clamp reaction against contact load), mesh
convergence of the wall force, and the film height beside the thesis's 5.2 sigma
(informational). pigfem finds a film of a fraction of sigma, the land largely in asperity
contact: the 0.5 mm interference needs about 950 N/m, while a rigid chamfer-and-land face at
5.2 sigma carries only about 5 N/m hydrodynamically at 1 m/s, so the thesis's 5.2 sigma is not
a solution of the stated equations with the stated inputs. The full level adds a speed sweep
(0.1-10 m/s, 137 nodes): the fluid share of the load rises from 0.4 % to 56 %.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare

NAME = "bem_lubrication"
LADDERS = {"quick": (29, 65, 137), "full": (29, 65, 137, 281, 561)}
#: full level: speed sweep on the 137-node mesh (film height, mu, fluid share vs speed)
SWEEP_SPEEDS = tuple(np.geomspace(0.1, 10.0, 9))
SWEEP_NODES = 137
THESIS_FILM_SIGMA = 5.2
#: BEM equilibrium of the clamped body: measured 2.9e-3 at 29 nodes, falling with the mesh
BALANCE_TOL = 5e-3
#: wall force against the finest rung: measured 3 % at 29 nodes (first order at the corners)
FWALL_TOL = 0.05
#: thesis comparison (informational, not a check): agreement would mean within 10 %, the
#: accuracy of reading Fig. 7.4; pigfem's film lies far below it (module docstring)
THESIS_FILM_TOL = 0.10


def _rigid_capacity(inp, h_land: float) -> float:
    """Hydrodynamic load [N/m] of the undeformed chamfer-and-land face at a land film."""
    from pigfem.lubrication.reynolds import reynolds_pressure

    land = inp.t - inp.tw * np.cos(inp.alpha)
    x = np.linspace(0.0, inp.t, 4001)
    h = h_land + np.where(x > land, (x - land) * np.tan(inp.alpha), 0.0)
    p = np.maximum(reynolds_pressure(x, h, inp.eta, -inp.u, 0.0, 0.0), 0.0)
    return float(np.trapezoid(p, x))


def compute(level: str):
    from pigfem.bem.lubrication import TABLE_7_1, solve_lubrication

    inp = TABLE_7_1
    sig = inp.sigma
    runs = [solve_lubrication(inp, n, law="thesis") for n in LADDERS[level]]
    ref = runs[-1]
    cap = _rigid_capacity(inp, THESIS_FILM_SIGMA * sig)
    results, series = [], {}
    for r in runs:
        kw = {"resolution": float(r.nodes), "dofs": 2 * r.nodes, "runtime_s": r.runtime_s}
        results.append(
            compare(
                NAME,
                f"radial equilibrium |reaction + load| / fwall, {r.nodes} nodes [-]",
                r.reaction_balance,
                0.0,
                BALANCE_TOL,
                kind="abs",
                source="global equilibrium of the clamped BEM body",
                **kw,
            )
        )
        if r is not ref:
            results.append(
                compare(
                    NAME,
                    f"fwall vs finest rung ({ref.nodes} nodes), {r.nodes} nodes [N/m]",
                    r.fwall,
                    ref.fwall,
                    FWALL_TOL,
                    source="mesh convergence",
                    **kw,
                )
            )
        results.append(
            compare(
                NAME,
                f"mean land film height / sigma vs thesis Fig. 7.4, {r.nodes} nodes [-]",
                r.film_height / sig,
                THESIS_FILM_SIGMA,
                THESIS_FILM_TOL,
                source="thesis Sec. 7.3, Fig. 7.4 (5.2 sigma)",
                informational=True,
                note=(
                    f"min {r.film_height_min / sig:.2f}, max "
                    f"{r.film_height_max / sig:.1f} sigma; a rigid face at 5.2 sigma carries "
                    f"{cap:.1f} N/m vs fwall {r.fwall:.0f} N/m; mu = faxial/fwall = "
                    f"{r.mu:.4f}, fluid share {r.fluid_fraction:.3f}, {r.branch} branch"
                ),
                **kw,
            )
        )
        series[f"film {r.nodes} nodes"] = {"x": r.x.tolist(), "y": (r.h / sig).tolist()}
    series["ladder"] = {
        "x": [r.nodes for r in runs],
        "film_height_sigma": [r.film_height / sig for r in runs],
        "fwall": [r.fwall for r in runs],
        "mu": [r.mu for r in runs],
        "fluid_fraction": [r.fluid_fraction for r in runs],
        "runtime_s": [r.runtime_s for r in runs],
        "branch": [r.branch for r in runs],
    }
    if level == "full":
        from dataclasses import replace

        sweep = [solve_lubrication(replace(inp, u=u), SWEEP_NODES) for u in SWEEP_SPEEDS]
        series["speed sweep"] = {
            "x": list(SWEEP_SPEEDS),
            "film_height_sigma": [r.film_height / sig for r in sweep],
            "mu": [r.mu for r in sweep],
            "fluid_fraction": [r.fluid_fraction for r in sweep],
            "branch": [r.branch for r in sweep],
        }
    series["pressures finest"] = {
        "x": ref.x.tolist(),
        "p_fluid": ref.p_fluid.tolist(),
        "p_asperity": ref.p_asperity.tolist(),
    }
    return {"results": results, "series": series}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sweep = run.series.get("speed sweep")
    fig, ax = plt.subplots(1, 3 if sweep else 2, figsize=(15 if sweep else 10, 4))
    if sweep:
        ax[2].semilogx(sweep["x"], sweep["film_height_sigma"], "o-", label="mean land h/sigma")
        ax[2].semilogx(sweep["x"], sweep["fluid_fraction"], "s-", label="fluid share of load")
        ax[2].set_xlabel("pig speed u [m/s]")
        ax[2].legend()
    for key, s in run.series.items():
        if key.startswith("film "):
            ax[0].plot(np.array(s["x"]) * 1e3, s["y"], label=key[5:])
    ax[0].axhline(THESIS_FILM_SIGMA, color="k", ls="--", label="thesis 5.2 sigma")
    ax[0].set_xlabel("axial position x [mm]")
    # a negative gap is asperity overlap: a linear axis with the zero line shows it as such
    ax[0].axhline(0.0, color="0.5", lw=0.8)
    ax[0].set_ylabel("film height h / sigma (h < 0: asperity overlap)")
    ax[0].legend(fontsize=7)
    p = run.series["pressures finest"]
    ax[1].plot(np.array(p["x"]) * 1e3, np.array(p["p_fluid"]) / 1e3, label="fluid")
    ax[1].plot(np.array(p["x"]) * 1e3, np.array(p["p_asperity"]) / 1e3, label="asperity")
    ax[1].set_xlabel("axial position x [mm]")
    ax[1].set_ylabel("pressure [kPa]")
    ax[1].legend()
    fig.tight_layout()
    path = outdir / "bem_lubrication.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="BEM lubrication (Table 7.1): node ladder, wall force, film height vs 5.2 sigma",
    source="thesis Ch. 7, Table 7.1, Fig. 7.4",
    description=__doc__,
    tolerance_reason=(
        "Equilibrium to 5e-3 of fwall; fwall within 5 % of the finest rung; the thesis's "
        "film height is reported beside the thesis's (informational, 10 % would count as "
        "agreement), not asserted: pigfem disagrees and explains why."
    ),
    compute=compute,
    ladders={k: list(v) for k, v in LADDERS.items()},
    figures=figures,
)
