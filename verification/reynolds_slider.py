"""Reynolds equation on the linear slider of thesis App. E.2: analytic pressure, observed order.

pigfem's conservative finite volumes are second order on uniform and on graded meshes; the
thesis's FDSCHEME (App. C.2.3) is first order. Inputs as App. E.2: L = 1 m, h0 = 1e-3 m,
h1 = 2e-3 m, U = 5 m/s, eta = 1e-3 Pa s, 100 nodes for the thesis's own comparison (Fig. E.1).
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare, order_result

NAME = "reynolds_slider"
L, H0, H1, U, ETA = 1.0, 1e-3, 2e-3, 5.0, 1e-3
SOURCE = "thesis App. E.2, Eq. E.19 (analytic linear slider)"
#: observed order of a second-order scheme fitted over >= 3 rungs: +-0.1
ORDER_TOL = 0.1
#: error cap of the second-order scheme at 100 nodes (measured C/N^2 with C ~ 0.45, x2 margin)
CAP_100 = 1e-4
#: error cap of the thesis scheme at 100 nodes (first order, C/N with C ~ 1, x2 margin)
CAP_THESIS_100 = 2e-2

LADDERS = {"quick": (25, 50, 100, 200, 400), "full": (25, 50, 100, 200, 400, 800, 1600, 3200)}


def _mesh(n, kind):
    xi = np.linspace(0.0, 1.0, n)
    if kind == "uniform":
        return L * xi
    # smooth grading towards both ends (cell ratio 1 + O(1/n))
    return L * 0.5 * (1.0 - np.cos(np.pi * xi)) * 0.7 + L * xi * 0.3


def _error(solver, n, kind):
    from pigfem.lubrication.reynolds import slider_pressure

    x = _mesh(n, kind)
    h = H1 - (H1 - H0) * x / L
    ref = slider_pressure(x, L, H0, H1, U, ETA)
    p = solver(x, h, ETA, U, 0.0, 0.0)
    return float(np.max(np.abs(p - ref)) / np.max(ref)), x, p, ref


def compute(level):
    from pigfem.lubrication.fixed_point import fd_pressure
    from pigfem.lubrication.reynolds import reynolds_pressure
    from pigfem.verify import timed

    results, series = [], {}
    ladder = LADDERS[level]
    for kind in ("uniform", "graded"):
        for label, solver, expected in (
            ("pigfem FV", reynolds_pressure, 2.0),
            ("thesis FDSCHEME", fd_pressure, 1.0),
        ):
            errs, times = [], []
            for n in ladder:
                (e, *_), dt = timed(_error, solver, n, kind)
                errs.append(e)
                times.append(dt)
                if label == "pigfem FV":
                    cap = CAP_100 * (100.0 / n) ** 2
                    results.append(
                        compare(
                            NAME,
                            f"{label} max |P - P_exact| / P_max, {kind} mesh [-]",
                            e,
                            0.0,
                            cap,
                            kind="abs",
                            resolution=1.0 / n,
                            dofs=n,
                            runtime_s=dt,
                            source=SOURCE,
                            note="cap C/N^2 from the second-order error constant",
                        )
                    )
            results.append(
                order_result(
                    NAME,
                    f"{label} observed order, {kind} mesh [-]",
                    [1.0 / n for n in ladder],
                    errs,
                    expected,
                    ORDER_TOL,
                    source=SOURCE,
                    note="least squares over the ladder"
                    + ("; the thesis reports first order" if expected == 1.0 else ""),
                )
            )
            series[f"error {label} {kind}"] = {"x": list(ladder), "y": errs, "runtime_s": times}
    e_th, x, p_th, ref = _error(fd_pressure, 100, "uniform")
    results.append(
        compare(
            NAME,
            "thesis FDSCHEME at 100 nodes (Fig. E.1) max rel. error [-]",
            e_th,
            0.0,
            CAP_THESIS_100,
            kind="abs",
            resolution=0.01,
            dofs=100,
            source=SOURCE,
            note="the thesis calls it 'very good agreement'; first order",
        )
    )
    _, _, p_fv, _ = _error(reynolds_pressure, 100, "uniform")
    series["pressure 100 nodes"] = {
        "x": x.tolist(),
        "analytic": ref.tolist(),
        "pigfem": p_fv.tolist(),
        "thesis": p_th.tolist(),
    }
    return {"results": results, "series": series}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    paths = []
    s = run.series["pressure 100 nodes"]
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    ax.plot(s["x"], s["analytic"], "k-", label="analytic (Eq. E.19)")
    ax.plot(s["x"][::4], s["pigfem"][::4], "bo", ms=3, label="pigfem FV")
    ax.plot(s["x"][::4], s["thesis"][::4], "r+", label="thesis FDSCHEME")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("P [Pa]")
    ax.legend()
    fig.tight_layout()
    paths.append(outdir / "reynolds_slider_pressure.png")
    fig.savefig(paths[-1], dpi=120)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    for name, c in run.series.items():
        if name.startswith("error"):
            ax.loglog(c["x"], c["y"], "o-", label=name[6:])
    ax.set_xlabel("nodes")
    ax.set_ylabel("max relative error [-]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    paths.append(outdir / "reynolds_slider_order.png")
    fig.savefig(paths[-1], dpi=120)
    plt.close(fig)
    return paths


CASE = Case(
    name=NAME,
    title="Reynolds equation: linear slider against Eq. E.19, observed order",
    source=SOURCE,
    description=(
        "The linear slider h = h1 - (h1 - h0) x / L with zero pressure at both ends has the "
        "closed-form pressure of Eq. E.19. pigfem's finite-volume scheme (midpoint flux, one "
        "constant flux like the exact solution) is checked for second order on a uniform and a "
        "smoothly graded mesh; the thesis's FDSCHEME is run on the same ladders and shows its "
        "first order (one-sided h^3 at the faces)."
    ),
    tolerance_reason=(
        "Orders within 0.1 of 2 (pigfem) and 1 (thesis scheme) from a least-squares fit; the "
        "error caps are the measured second-order constant times two."
    ),
    compute=compute,
    ladders=LADDERS,
    figures=figures,
)
