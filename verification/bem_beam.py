"""BEM cantilever of thesis Ch. 6 (Table 6.1): discretization error and model error.

(b) With boundary data from the exact plane-strain solution (Timoshenko & Goodier, Sec. 21)
the BEM tip deflection error is pure discretization error. Linear elements with collocation
interpolate displacement and traction linearly, so the error of the boundary data, and with it
the tip deflection, falls as ``h^2 ~ N^-2`` (the exact field is a smooth cubic: no corner
singularity limits the order). (a) With the thesis's conditions (clamped face fixed in ``x``,
one mid node fixed in ``y``, uniform end shear) against Bernoulli, as the thesis did: the
reference leaves out the shear deflection, 6.0 % of the total at ``L/h = 5`` and ``nu = 0.5``
for a clamp that keeps the end face vertical, and the single supporting node carries the whole
shear force as a point load, whose Flamant logarithm makes the deflection grow by
``2 P ln 2 / (pi E*)`` per halving of the element: that problem has no mesh limit.
"""

from __future__ import annotations

import math

import numpy as np

from pigfem.verify import Case, compare, order_result

NAME = "bem_beam"
LADDERS = {
    "quick": (24, 48, 96, 192, 384, 768),
    "full": (24, 48, 96, 192, 384, 768, 1536, 2048),
}
#: rungs below this node count have fewer than 4 elements across the height: pre-asymptotic
ASYMPTOTIC_NODES = 90
#: linear elements: second order in the element size ~ 1/N (module docstring)
EXPECTED_ORDER = 2.0
#: least-squares order over the asymptotic rungs, within 0.25 of 2
ORDER_TOL = 0.25
#: the finest exact-data rung within 0.1 % tip deflection error: a discretization error
#: well below the thesis's 0.7 % gap to Bernoulli, which is therefore model error
DONE_TOL = 1e-3
#: envelope of a rung's error, C / N^2: twice the asymptotic constant (about 170) measured on
#: this beam, so a rung outside it means the second-order behaviour was lost
ENVELOPE = 350.0
#: thesis BCs vs Bernoulli: the 6.0 % shear deflection Bernoulli ignores, plus at most 2 % of
#: point-support logarithm over the ladder (0.083 % per doubling)
MODEL_TOL = 0.08
#: shear share from the BEM at its finest rung vs closed form: the rung's 3e-4 error + margin
SHEAR_TOL = 1e-3
#: Flamant increment per doubling vs the last two thesis-BC rungs: the asymptote is reached
#: slowly (measured 21 % above it from 386 to 770 nodes, 3 % from 770 to 1538)
FLAMANT_TOL = 0.25


def compute(level: str):
    from pigfem.bem.beam import TABLE_6_1, solve_cantilever, tip_deflection

    pb = TABLE_6_1
    exact, thesis = [], []
    for n in LADDERS[level]:
        exact.append(solve_cantilever(n, "exact", pb))
        thesis.append(solve_cantilever(n, "thesis", pb))
    results = []
    for r in exact:
        results.append(
            compare(
                NAME,
                f"tip deflection, exact boundary data, {r.nodes} nodes [m]",
                r.tip_deflection,
                r.reference,
                ENVELOPE / r.nodes**2,
                resolution=float(r.nodes),
                dofs=2 * r.nodes,
                runtime_s=r.runtime_s,
                source="Timoshenko & Goodier Sec. 21, plane strain, face clamp",
                note="pure discretization error; tolerance: second-order envelope 350/N^2",
            )
        )
    asym = [r for r in exact if r.nodes >= ASYMPTOTIC_NODES]
    results.append(
        order_result(
            NAME,
            "observed order of the exact-data tip deflection error in 1/N [-]",
            [1.0 / r.nodes for r in asym],
            [r.rel_error for r in asym],
            EXPECTED_ORDER,
            ORDER_TOL,
            runtime_s=sum(r.runtime_s for r in asym),
            source="linear elements: O(h^2) interpolation of u and t",
        )
    )
    finest = exact[-1]
    results.append(
        compare(
            NAME,
            "tip deflection error at the finest rung (target <= 0.1 %) [-]",
            finest.rel_error,
            0.0,
            DONE_TOL,
            kind="abs",
            resolution=float(finest.nodes),
            dofs=2 * finest.nodes,
            runtime_s=finest.runtime_s,
            source="Timoshenko & Goodier (1970) Sec. 21, exact solution",
        )
    )
    bern = tip_deflection(pb, "bernoulli")
    for r in thesis:
        results.append(
            compare(
                NAME,
                f"tip deflection, thesis BCs vs Bernoulli, {r.nodes} nodes [m]",
                r.tip_deflection,
                bern,
                MODEL_TOL,
                resolution=float(r.nodes),
                dofs=2 * r.nodes,
                runtime_s=r.runtime_s,
                source="thesis Eq. 6.32, Table 6.1 (0.7 % on its finest mesh)",
                note="error = shear deflection (6 %) + point-support log - discretization",
            )
        )
    # the model part: shear deflection that Bernoulli leaves out, BEM vs closed form
    c = pb.h / 2.0
    shear_exact = 3.0 * pb.E_plane_strain * c**2 / (2.0 * pb.shear_modulus * pb.L**2)
    results.append(
        compare(
            NAME,
            "shear share of the tip deflection, BEM (finest exact rung) / Bernoulli - 1 [-]",
            finest.tip_deflection / bern - 1.0,
            shear_exact,
            SHEAR_TOL,
            kind="abs",
            resolution=float(finest.nodes),
            runtime_s=finest.runtime_s,
            source="Timoshenko & Goodier Sec. 21: P c^2 L / (2 I G) over P L^3 / (3 E* I)",
            note="the thesis's 0.7 % is not discretization error: the model gap is 6 %",
        )
    )
    flamant = 2.0 * pb.P * math.log(2.0) / (math.pi * pb.E_plane_strain)
    n_last = np.array([r.nodes for r in thesis[-2:]], dtype=float)
    dv = (thesis[-1].tip_deflection - thesis[-2].tip_deflection) / math.log2(n_last[1] / n_last[0])
    results.append(
        compare(
            NAME,
            "thesis-BC deflection growth per mesh doubling [m]",
            dv,
            flamant,
            FLAMANT_TOL,
            resolution=float(thesis[-1].nodes),
            runtime_s=thesis[-1].runtime_s + thesis[-2].runtime_s,
            source="Flamant point load: u = -(2 P / (pi E*)) ln r",
            note="the one-node support makes the thesis problem log-divergent",
        )
    )
    series = {
        "exact_error": {"x": [r.nodes for r in exact], "y": [r.rel_error for r in exact]},
        "thesis_vs_bernoulli": {
            "x": [r.nodes for r in thesis],
            "y": [r.tip_deflection / bern - 1.0 for r in thesis],
        },
        "error_vs_runtime": {
            "x": [r.runtime_s for r in exact],
            "y": [r.rel_error for r in exact],
        },
    }
    return {"results": results, "series": series}


def figures(run, outdir):
    import matplotlib
    import matplotlib.ticker

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = run.series
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ex = s["exact_error"]
    ax[0].loglog(ex["x"], ex["y"], "o-", label="exact boundary data")
    n = np.array(ex["x"], float)
    ax[0].loglog(n, ex["y"][-1] * (n / n[-1]) ** -2, "k--", label="slope -2")
    th = s["thesis_vs_bernoulli"]
    ax[0].semilogx(th["x"], np.abs(th["y"]), "s-", label="thesis BCs vs Bernoulli")
    ax[0].xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax[0].set_xlabel("boundary nodes")
    ax[0].set_ylabel("relative tip deflection error")
    ax[0].legend()
    rt = s["error_vs_runtime"]
    ax[1].loglog(rt["x"], rt["y"], "o-")
    ax[1].set_xlabel("run time [s]")
    ax[1].set_ylabel("relative tip deflection error")
    fig.tight_layout()
    path = outdir / "bem_beam.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="BEM cantilever: second-order discretization error and the thesis's Bernoulli check",
    source="thesis Ch. 6, Table 6.1; Timoshenko & Goodier (1970) Sec. 21",
    description=__doc__,
    tolerance_reason=(
        "Order within 0.25 of 2 over the rungs with >= 4 elements across the height; the "
        "finest rung within 0.1 % (well below the thesis's 0.7 % gap, so that gap is model "
        "error, not discretization); every rung inside a 350/N^2 envelope; the "
        "thesis comparison within the 6 % shear deflection plus the point-support logarithm."
    ),
    compute=compute,
    ladders={k: list(v) for k, v in LADDERS.items()},
    figures=figures,
)
