"""Lubricated FE contact, rigid limit: a very stiff cylinder on a sliding flat vs Martin.

Two checks of the film solver and the coupled FE model. (1) The film solver alone
(finite-volume Reynolds with the Swift-Stieber cavitation condition) in Martin's parabolic
gap against his closed-form load with the Reynolds condition, on grids refined by 2: the
observed order. (2) The FE cylinder of the Hertz set-up (R = 10 mm, E raised by 1e4 to
1.2e11 Pa, nu 0.45, plane strain, load 100 N/m, eta 0.1 Pa s, U = 1 m/s) solved with its
film by the coupled Newton: the load its film carries against Martin's load at the FE
minimum film, and against the film solver on the exact circular gap (fine grid) at the
same film, over a ladder of arc refinements.

Findings. The film solver converges to Martin's load at an observed order near 2 (the
cavitation point moves node by node, which makes the error ladder ragged). The stiff FE
cylinder's load agrees with the film on the exact circle to 0.02 % at the finest arc; it
lies 0.66 % below Martin's because the film arc (|x| <= 0.3 R) is a circle, not Martin's
parabola (the film solver on the two gaps differs by the same 0.65 %), and the elastic
approach is a few 1e-5 of the film.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare, order_result

NAME = "fe_ehl_rigid"
SOURCE = "Martin (1916), rigid isoviscous cylinder, Reynolds condition (Hamrock 2004, Ch. 17)"
R, E_STIFF, NU, LOAD, ETA, SPEED = 0.01, 12.25e6 * 1e4, 0.45, 100.0, 0.1, 1.0
#: film-solver ladder (nodes over [-30, 10] sqrt(2 R h0)) and its expected order
GRIDS = {"quick": (101, 201, 401, 801, 1601), "full": (101, 201, 401, 801, 1601, 3201)}
#: second order nominally; the node-by-node cavitation point makes the fit ragged
ORDER, ORDER_TOL = 2.0, 0.5
#: error cap of the film solver's load per grid: C / N^1.5, twice the measured C = 34
CAP_C, CAP_P = 70.0, 1.5
#: FE arc refinements (halvings of R/8 on the film arc)
REFINE = {"quick": (2, 3, 4), "full": (2, 3, 4, 5)}
#: FE vs the film on the exact circle: the arc's discretization error on the finest rung
CIRCLE_TOL = 0.01
#: FE vs Martin: the circle-parabola difference of the film arc (0.65 %) plus mesh error
MARTIN_TOL = 0.02


def _film_ladder(level):
    from pigfem.fem.lubricated.film import Lubricant, martin_load, solve_film
    from pigfem.verify import timed

    h0 = 1e-6
    b = np.sqrt(2 * R * h0)
    ref = martin_load(R, h0, ETA, SPEED, inlet=-30 * b)
    lub = Lubricant(eta=ETA, speed=SPEED)
    errs, times, results = [], [], []
    for n in GRIDS[level]:
        s = np.linspace(-30.0, 10.0, n) * b
        sol, dt = timed(solve_film, s, h0 + s**2 / (2 * R), lub)
        w = float(np.trapezoid(sol.pressure, s))
        errs.append(abs(w / ref - 1))
        times.append(dt)
        results.append(
            compare(
                NAME,
                f"film solver: load at {n} nodes [N/m]",
                w,
                ref,
                CAP_C / n**CAP_P,
                resolution=1.0 / n,
                dofs=n,
                runtime_s=dt,
                source=SOURCE + ", finite inlet at -30 sqrt(2 R h0)",
                note="error cap 70 / N^1.5",
            )
        )
    results.append(
        order_result(
            NAME,
            "film solver: observed order of the load [-]",
            [1.0 / n for n in GRIDS[level]],
            errs,
            ORDER,
            ORDER_TOL,
            source=SOURCE,
            runtime_s=float(sum(times)),
            note=f"least squares over {len(errs)} grids",
        )
    )
    return results, {"film_solver": {"x": list(GRIDS[level]), "y": errs, "runtime_s": times}}


def _circle_load(h0, width):
    from pigfem.fem.lubricated.film import Lubricant, solve_film

    x = np.linspace(-width, width, 3201)
    h = h0 + R - np.sqrt(R * R - x * x)
    p = solve_film(x, h, Lubricant(eta=ETA, speed=SPEED)).pressure
    return float(np.trapezoid(p, x))


def compute(level):
    from pigfem.fem.lubricated.cylinder import LubricatedCylinder
    from pigfem.verify import timed

    results, series = _film_ladder(level)
    errs, hs, times, dofs = [], [], [], []
    for ref in REFINE[level]:
        cyl = LubricatedCylinder(R, E_STIFF, NU, LOAD, eta=ETA, refine=ref)
        (r,), dt = timed(cyl.run, [SPEED])
        w_martin = cyl.martin(r.h_min, SPEED)
        w_circle = _circle_load(r.h_min, cyl.contact_width)
        errs.append(abs(r.load / w_circle - 1))
        hs.append(R / 8 / 2**ref)
        times.append(dt)
        dofs.append(cyl.dofs)
        last = ref == REFINE[level][-1]
        results.append(
            compare(
                NAME,
                f"FE stiff cylinder, refine {ref}: load vs the film on the exact circle [N/m]",
                r.load,
                w_circle,
                CIRCLE_TOL if last else 0.05,
                resolution=hs[-1],
                dofs=cyl.dofs,
                runtime_s=dt,
                source="pigfem film solver on the circular gap, 3201 nodes",
                note=f"{r.iterations} Newton iterations; h_min {r.h_min * 1e6:.3f} um",
            )
        )
        if last:
            results.append(
                compare(
                    NAME,
                    "FE stiff cylinder: load vs Martin's at the FE minimum film [N/m]",
                    r.load,
                    w_martin,
                    MARTIN_TOL,
                    dofs=cyl.dofs,
                    runtime_s=dt,
                    source=SOURCE,
                    note="the film arc is a circle, Martin's gap a parabola (0.65 % apart)",
                )
            )
            series["fe_profile"] = {
                "x": r.z.tolist(),
                "y": r.p.tolist(),
                "h": r.h.tolist(),
            }
    results.append(
        order_result(
            NAME,
            "FE stiff cylinder: observed order of the load vs the circle film [-]",
            hs,
            errs,
            ORDER,
            ORDER_TOL,
            source="pigfem film solver on the circular gap",
            runtime_s=float(sum(times)),
            note=f"P2 arc, least squares over {len(errs)} refinements",
        )
    )
    series["fe_cylinder"] = {"x": hs, "y": errs, "runtime_s": times, "dofs": dofs}
    return {"results": results, "series": series}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = run.series
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    c = s["film_solver"]
    ax[0].loglog(c["x"], c["y"], "o-", label="film solver vs Martin")
    n = np.asarray(c["x"], dtype=float)
    ax[0].loglog(n, 30.0 / n**2, "k:", label="second order")
    ax[0].set(xlabel="nodes", ylabel="relative load error [-]")
    ax[0].legend(fontsize=7)
    c = s["fe_cylinder"]
    ax[1].loglog(c["runtime_s"], c["y"], "s-", label="FE stiff cylinder vs circle film")
    ax[1].set(xlabel="run time [s]", ylabel="relative load error [-]")
    ax[1].legend(fontsize=7)
    c = s.get("fe_profile")
    if c:
        ax[2].plot(np.asarray(c["x"]) * 1e3, np.asarray(c["y"]) / 1e3, "-")
        ax[2].set(xlabel="x [mm]", ylabel="film pressure [kPa]", title="stiff cylinder, 1 m/s")
    fig.tight_layout()
    path = outdir / "fe_ehl_rigid.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Lubricated FE contact: rigid limit vs Martin's cylinder (Reynolds condition)",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "film solver: order 2 within 0.5 (ragged by the moving cavitation node) and a cap "
        "70/N^1.5; FE: 1 % against the film on the exact circle on the finest arc, 2 % "
        "against Martin's parabola (the arc is a circle: 0.65 %)"
    ),
    compute=compute,
    ladders={
        "quick": "film solver 101-1601 nodes; FE arc refine 2-4",
        "full": "film solver 101-3201 nodes; FE arc refine 2-5",
    },
    figures=figures,
)
