"""Winkler-EHL model at the Table 5.1 inputs against the thesis's film heights and forces.

Film height ``h`` is the thesis's ``h(x)`` of Eq. 5.12: the lift of the disk surface off the
mean plane of the wall asperities (``Pa ~ exp(-h/sigma)``). Over the whole footprint its
maximum sits at the inlet edge ``a+``, where ``Pf = 0`` and the indentation vanishes, so
``K h = Pa(h)`` fixes it at the dry edge value (1.05 sigma) for every speed. The thesis's
"maximum film height" tracks the film of the nearly flat zone between the edges (its own
conservation-of-force values imply footprint-mean films of 0.27, 0.50, 0.94, 1.77 sigma), so
pigfem's like-for-like number is the peak film on the chamfer ``[0, c]``; both are reported.

Table 5.1 says chamfer 0.005 m; the C.2 code uses 0.001 m. The table is run; the 1 mm chamfer
is a series. The thesis values lie outside what the stated equations can produce (see
``ehl_limits``: Fwall / int Pt is bounded by 0.6515 (eta u -> inf) and 0.8717 (u = 0), yet the
thesis reports 0.526 and 0.88), and pigfem's implementation of the thesis's own scheme
converges to pigfem's answer; the comparisons are therefore informational.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare

NAME = "ehl_table51"
SOURCE = "thesis Sec. 5.3, Table 5.1, Eq. 5.24"
SPEEDS = (0.31, 1.0, 3.1, 10.0)
THESIS_PEAK_FILM = (0.24, 0.48, 0.93, 1.8)  # [sigma]
THESIS_CONSERVATION = (0.88, 0.7984, 0.6756, 0.5263)
#: the converged balance, relative to the mean contact pressure: Newton stops at 1e-10
#: (pigfem.lubrication.ehl.RTOL), so 1e-8 certifies a converged state with margin
TOL_RESIDUAL = 1e-8
#: pigfem vs its own implementation of the thesis discretization: the first-order error of
#: that scheme at 400 nodes, measured up to 3.8e-3 (film at 10 m/s), plus a 30 % margin
TOL_SCHEME = 5e-3
#: thesis comparisons (informational, not checks): the thesis quotes two to three digits
#: read off its own solutions, so agreement would mean within 5 %; they lie outside the
#: range the stated equations can produce (ehl_limits), so they are reported, not asserted
TOL_THESIS_FILM = 0.05
TOL_THESIS_CONSERVATION = 0.05
NODES = {"quick": 400, "full": 1600}
#: mesh of the 1 mm chamfer series (resolves its outlet layer down to 0.31 m/s)
NODES_C1MM = 1600


def _chamfer_peak(sol):
    on = (sol.x >= 0.0) & (sol.x <= sol.params.chamfer)
    return float(sol.film_height[on].max())


def compute(level):
    import dataclasses

    from pigfem.lubrication import EHLParams, film_height_mean, solve_ehl

    n = NODES[level]
    p = EHLParams()
    results, series = [], {}
    for u, ref_h, ref_c in zip(SPEEDS, THESIS_PEAK_FILM, THESIS_CONSERVATION, strict=True):
        sol = solve_ehl(p, u, n_nodes=n)
        th = solve_ehl(p, u, n_nodes=n, scheme="thesis")
        kw = {"resolution": 1.0 / n, "dofs": 2 * n, "runtime_s": sol.runtime_s}
        sig = p.sigma
        results += [
            compare(
                NAME,
                f"relative residual at {u} m/s [-]",
                sol.residual,
                0.0,
                TOL_RESIDUAL,
                kind="abs",
                source="pigfem Newton convergence (residual 1e-8 of the mean pressure)",
                **kw,
            ),
            compare(
                NAME,
                f"mu, pigfem vs thesis discretization at {u} m/s [-]",
                sol.mu,
                th.mu,
                TOL_SCHEME,
                source="thesis FDSCHEME solved by Newton",
                **kw,
            ),
            compare(
                NAME,
                f"chamfer peak film / sigma vs thesis scheme at {u} m/s [-]",
                _chamfer_peak(sol) / sig,
                _chamfer_peak(th) / sig,
                TOL_SCHEME,
                source="thesis FDSCHEME solved by Newton",
                **kw,
            ),
            compare(
                NAME,
                f"peak film on the chamfer / sigma at {u} m/s [-]",
                _chamfer_peak(sol) / sig,
                ref_h,
                TOL_THESIS_FILM,
                source=SOURCE,
                informational=True,
                note=(
                    f"footprint peak {sol.film_height_max / sig:.3f} "
                    "(pinned at a+), mean "
                    f"{film_height_mean(sol) / sig:.3f}; pigfem's film is thinner"
                ),
                **kw,
            ),
            compare(
                NAME,
                f"conservation of force Fwall/int Pt at {u} m/s [-]",
                sol.force_conservation,
                ref_c,
                TOL_THESIS_CONSERVATION,
                source=SOURCE,
                informational=True,
                note="the stated equations admit only [0.6515, 0.8717] (ehl_limits)",
                **kw,
            ),
        ]
        series[f"film {u} m/s"] = {"x": sol.x.tolist(), "y": (sol.film_height / sig).tolist()}
        if u == 1.0:
            series["pressures 1 m/s"] = {
                "x": sol.x.tolist(),
                "Pt": sol.pressure_contact.tolist(),
                "Pa": sol.pressure_asperity.tolist(),
                "Pf": sol.pressure_fluid.tolist(),
            }
    rows = {
        "speed": list(SPEEDS),
        "thesis_peak_film": list(THESIS_PEAK_FILM),
        "thesis_conservation": list(THESIS_CONSERVATION),
    }
    for c in (0.005, 0.001):
        pc = dataclasses.replace(p, chamfer=c)
        # the 1 mm chamfer's outlet layer is thinner: 400 nodes leave it unresolved
        sols = [solve_ehl(pc, u, n_nodes=max(n, NODES_C1MM)) for u in SPEEDS]
        rows[f"chamfer {c} peak_film_chamfer"] = [_chamfer_peak(s) / p.sigma for s in sols]
        rows[f"chamfer {c} mean_film"] = [film_height_mean(s) / p.sigma for s in sols]
        rows[f"chamfer {c} conservation"] = [s.force_conservation for s in sols]
        rows[f"chamfer {c} mu"] = [s.mu for s in sols]
    series["table"] = rows
    return {"results": results, "series": series}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    paths = []
    fig, ax = plt.subplots(figsize=(6, 4))
    for name, c in run.series.items():
        if name.startswith("film"):
            ax.plot(np.asarray(c["x"]) * 1e3, c["y"], label=name[5:])
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("film height h / sigma [-]")
    ax.set_title("Table 5.1, chamfer 5 mm")
    ax.legend()
    fig.tight_layout()
    paths.append(outdir / "ehl_table51_film.png")
    fig.savefig(paths[-1], dpi=120)
    plt.close(fig)
    s = run.series["pressures 1 m/s"]
    fig, ax = plt.subplots(figsize=(6, 4))
    for key in ("Pt", "Pa", "Pf"):
        ax.plot(np.asarray(s["x"]) * 1e3, np.asarray(s[key]) * 1e-3, label=key)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("pressure [kPa]")
    ax.set_title("Table 5.1 at 1 m/s (cf. thesis Fig. 5.6)")
    ax.legend()
    fig.tight_layout()
    paths.append(outdir / "ehl_table51_pressures.png")
    fig.savefig(paths[-1], dpi=120)
    plt.close(fig)
    return paths


CASE = Case(
    name=NAME,
    title="Winkler-EHL at Table 5.1: film height and conservation of force vs the thesis",
    source=SOURCE,
    description=__doc__.split("\n\n", 1)[1].replace("\n", " "),
    tolerance_reason=(
        "Residual 1e-8 of the mean contact pressure (Newton stops at 1e-10: a converged "
        "state, with margin). pigfem vs the thesis's own "
        "discretization: the first-order error of that scheme at the mesh used. The thesis "
        "numbers are reported beside pigfem's (informational, 5 % would count as agreement), "
        "not asserted: they lie outside the range the stated equations can produce, and the "
        "thesis scheme run by pigfem agrees with pigfem."
    ),
    compute=compute,
    ladders={k: (v,) for k, v in NODES.items()},
    figures=figures,
)
