"""Mesh convergence of the Winkler-EHL model at Table 5.1, 1 m/s: observed orders, cost.

pigfem's finite volumes on the edge-graded mesh (exponentially fitted Couette flux, the
default; and central) converge at second order in mu, the mean and minimum film height and
the conservation of force; the thesis's discretization (FDSCHEME,
solved here by Newton, which gives the same discrete answer as its fixed-point iteration)
converges at first order, as the thesis found (Fig. 5.3, 510-node reference). The footprint
peak film height sits at the inlet node, where the balance ``K h = Pa(h)`` with ``Pf = 0``
fixes it independently of the mesh: its "error" is round-off, so the thesis's convergence
quantity is replaced by the peak on the chamfer.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare, order_result

NAME = "ehl_convergence"
SOURCE = "thesis Sec. 5.2 (Eq. 5.23, Fig. 5.3: first order); pigfem fine-mesh reference"
SPEED = 1.0
LADDERS = {"quick": (100, 200, 400, 800), "full": (100, 200, 400, 800, 1600, 3200)}
REF_NODES = {"quick": 3200, "full": 12800}
LABELS = {"fitted": "pigfem FV (fitted)", "fv": "pigfem FV (central)", "thesis": "thesis FDSCHEME"}
#: fitted order within 0.3 of the expected one (the reference's own error and the
#: pre-asymptotic coarse rungs bend the fit)
ORDER_TOL = 0.3
#: error cap on mu per rung: C / N^2 with the measured C = 0.19 times two
CAP_MU = 0.4
#: round-off level of a quantity that does not depend on the mesh [sigma]
ROUNDOFF = 1e-10


def _quantities(sol):
    from pigfem.lubrication import film_height_mean

    sig = sol.params.sigma
    on = (sol.x >= 0.0) & (sol.x <= sol.params.chamfer)
    return {
        "mu [-]": sol.mu,
        "mean film height / sigma [-]": film_height_mean(sol) / sig,
        "chamfer peak film height / sigma [-]": float(sol.film_height[on].max()) / sig,
        "min film height / sigma [-]": sol.film_height_min / sig,
        "conservation of force [-]": sol.force_conservation,
        "footprint peak film height / sigma [-]": sol.film_height_max / sig,
    }


def compute(level):
    from pigfem.lubrication import EHLParams, solve_ehl
    from pigfem.verify import timed

    p = EHLParams()
    ladder = LADDERS[level]
    ref = _quantities(solve_ehl(p, SPEED, n_nodes=REF_NODES[level]))
    results, series = [], {}
    for scheme, expected in (("fitted", 2.0), ("fv", 2.0), ("thesis", 1.0)):
        errs = {k: [] for k in ref}
        times = []
        for n in ladder:
            sol, dt = timed(solve_ehl, p, SPEED, n_nodes=n, scheme=scheme)
            q = _quantities(sol)
            for k in ref:
                errs[k].append(abs(q[k] - ref[k]))
            times.append(dt)
            if scheme == "fitted":
                results.append(
                    compare(
                        NAME,
                        f"mu error at {n} nodes [-]",
                        q["mu [-]"],
                        ref["mu [-]"],
                        CAP_MU / n**2,
                        kind="abs",
                        resolution=1.0 / n,
                        dofs=2 * n,
                        runtime_s=dt,
                        source=f"pigfem at {REF_NODES[level]} nodes",
                        note="cap C/N^2 from the measured second-order constant",
                    )
                )
        label = LABELS[scheme]
        for k, e in errs.items():
            series[f"{label}: {k}"] = {"x": list(ladder), "y": e, "runtime_s": times}
            if k.startswith("footprint"):
                if scheme == "fitted":
                    results.append(
                        compare(
                            NAME,
                            f"{label} {k}: largest change over the ladder",
                            max(e),
                            0.0,
                            ROUNDOFF,
                            kind="abs",
                            source="Pf(a+) = 0 fixes h(a+)",
                            note="the inlet node carries the peak; mesh-independent by the BC",
                        )
                    )
                continue
            if scheme != "fitted" and k != "mu [-]":
                continue
            results.append(
                order_result(
                    NAME,
                    f"{label} observed order of {k}",
                    [1.0 / n for n in ladder],
                    e,
                    expected,
                    ORDER_TOL,
                    source=SOURCE,
                    runtime_s=float(sum(times)),
                    note=f"least squares over {len(ladder)} rungs",
                )
            )
    return {"results": results, "series": series}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    for name, c in run.series.items():
        if "footprint" in name or min(c["y"]) <= 0:
            continue
        style = "o-" if name.startswith("pigfem") else "s--"
        a1.loglog(c["x"], c["y"], style, label=name, ms=3)
        if "mu" in name:
            a2.loglog(c["runtime_s"], c["y"], style, label=name.split(":")[0])
    n = np.asarray(next(iter(run.series.values()))["x"], dtype=float)
    a1.loglog(n, 1e-1 / n, "k:", label="first order")
    a1.loglog(n, 1e1 / n**2, "k-.", label="second order")
    a1.set_xlabel("nodes")
    a1.set_ylabel("error against the fine mesh")
    a1.legend(fontsize=6)
    a2.set_xlabel("run time [s]")
    a2.set_ylabel("error in mu [-]")
    a2.legend(fontsize=8)
    fig.tight_layout()
    path = outdir / "ehl_convergence.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Winkler-EHL mesh convergence: second order (pigfem) vs first order (thesis)",
    source=SOURCE,
    description=__doc__.split("\n\n", 1)[1].replace("\n", " "),
    tolerance_reason=(
        "Orders within 0.3 of 2 and 1 (least squares, reference error included); the mu "
        "caps are the measured second-order constant times two."
    ),
    compute=compute,
    ladders=LADDERS,
    figures=figures,
)
