"""Volumetric locking: nearly incompressible cantilever, displacement P1 vs mixed P2/P1.

A plane-strain cantilever ``0 <= x <= L``, ``-D/2 <= y <= D/2`` with the exact displacement
of the Timoshenko-Goodier solution prescribed at the root ``x = 0`` and its parabolic shear
traction at the tip ``x = L`` (Timoshenko & Goodier, Theory of Elasticity, 1970, Sec. 21;
plane strain through ``E' = E / (1 - nu^2)``, ``nu' = nu / (1 - nu)``). The solution is smooth,
so every discretization converges as far as it does not lock. At ``nu = 0.4999`` the
displacement-only P1 solution locks (its tip deflection is a fraction of the exact one on
practical meshes: 0.1 to 0.17 at 4 to 16 cells through the depth; it creeps towards the exact
value only very slowly), while Taylor-Hood P2/P1 converges at order 3 in L2 with the tip deflection
right; at ``nu = 0.3`` P1 converges normally (order 2), the contrast that shows the locking
is volumetric.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare, order_result, timed

NAME = "locking"
L, D = 4.0, 1.0  # beam length and depth [m]
E, LOAD = 1.0e6, 100.0  # Young's modulus [Pa], tip shear force [N/m]
NU_LOCK = 0.4999
#: P2 L2 order 3 / P1 order 2, within 0.3 on pre-asymptotic rungs
ORDER_TOL = 0.3
#: mixed tip deflection error on the finest quick rung (observed ~1e-5; discretization)
TIP_TOL = 1e-3
#: P1 at nu = 0.4999 counts as locked when its tip deflection is below half the exact one
LOCKED_MAX = 0.5
#: error cap per rung of the converging runs: P1 in bending is coarse (0.18 at 4 cells
#: through the depth, nu = 0.3); P2/P1 has 4e-5 there
ERR_CAP = {1: 0.3, 2: 1e-3}
LADDERS = {"quick": (4, 8, 16), "full": (4, 8, 16, 32)}
#: rung (cells through the depth) at which the P1 locking is reported: P1 does converge,
#: slowly (tip ratio 0.17 at 16 cells, 0.6 at 64), so locking is a statement at fixed mesh
LOCK_RUNG = 16


def exact(nu):
    """Exact plane-strain displacement ``(u_x, u_y)`` [m] at points ``x`` (2, ...)."""
    Ep, nup = E / (1.0 - nu**2), nu / (1.0 - nu)
    inertia = D**3 / 12.0
    c = LOAD / (6.0 * Ep * inertia)

    def u(x):
        X, Y = x[0], x[1]
        ux = -c * Y * ((6.0 * L - 3.0 * X) * X + (2.0 + nup) * (Y**2 - D**2 / 4.0))
        uy = c * (3.0 * nup * Y**2 * (L - X) + (4.0 + 5.0 * nup) * D**2 * X / 4.0)
        uy = uy + c * (3.0 * L - X) * X**2
        return np.stack([ux, uy])

    return u


def tip_traction(x):
    """Parabolic shear traction at ``x = L`` [Pa] (resultant ``LOAD`` in +y)."""
    inertia = D**3 / 12.0
    return np.stack([0.0 * x[0], LOAD / (2.0 * inertia) * (D**2 / 4.0 - x[1] ** 2)])


def solve(nu, formulation, order, ny):
    """Relative L2 error, tip deflection ratio and DOFs on ``4 ny x ny`` cells."""
    from skfem import MeshTri

    from pigfem.core.materials import LinearElastic
    from pigfem.fem.solid import Fix, SolidProblem, Traction

    mesh = MeshTri.init_tensor(np.linspace(0, L, 4 * ny + 1), np.linspace(-D / 2, D / 2, ny + 1))
    mesh = mesh.with_defaults()
    u = exact(nu)
    conds = [
        Fix(0, lambda x: u(x)[0], boundary="left"),
        Fix(1, lambda x: u(x)[1], boundary="left"),
        Traction("right", tip_traction),
    ]
    prob = SolidProblem(
        mesh,
        LinearElastic(E, nu),
        kinematics="plane_strain",
        formulation=formulation,
        order=order,
        conditions=conds,
    )
    sol = prob.solve()
    err, norm = prob.l2_error(sol, u)
    tip = prob.displacement(sol)[prob.point_dof((L, 0.0), 1)]
    return err / norm, tip / u(np.array([L, 0.0]))[1], prob.ndofs


RUNS = (
    ("P1 nu=0.3", 0.3, "displacement", 1, 2.0),
    ("P1 nu=0.4999", NU_LOCK, "displacement", 1, None),
    ("P2 nu=0.4999", NU_LOCK, "displacement", 2, None),
    ("P2/P1 mixed nu=0.4999", NU_LOCK, "mixed", 2, 3.0),
)


def compute(level):
    ladder = LADDERS[level]
    results, series = [], {}
    tips = {}
    for label, nu, form, order, expected in RUNS:
        h, errs, tip = [], [], []
        for ny in ladder:
            (err, ratio, dofs), t = timed(solve, nu, form, order, ny)
            h.append(D / ny)
            errs.append(err)
            tip.append(ratio)
            if expected is not None:
                results.append(
                    compare(
                        NAME,
                        f"rel. L2 error u, {label} [-]",
                        err,
                        0.0,
                        ERR_CAP[order],
                        kind="abs",
                        resolution=D / ny,
                        dofs=dofs,
                        runtime_s=t,
                        source="Timoshenko-Goodier",
                        note=f"tip deflection ratio {ratio:.4f}",
                    )
                )
        if expected is not None:
            results.append(
                order_result(
                    NAME,
                    f"L2 order, {label}",
                    h,
                    errs,
                    expected,
                    ORDER_TOL,
                    source=f"order {expected:g} theory",
                )
            )
        tips[label] = tip
        series[label] = {"h": h, "error": errs, "tip_ratio": tip}
    results.append(
        compare(
            NAME,
            f"P2/P1 mixed tip deflection / exact, nu=0.4999, {LOCK_RUNG} cells deep [-]",
            tips["P2/P1 mixed nu=0.4999"][ladder.index(LOCK_RUNG)],
            1.0,
            TIP_TOL,
            source="Timoshenko-Goodier",
        )
    )
    results.append(
        compare(
            NAME,
            f"P1 (locks) tip deflection / exact, nu=0.4999, {LOCK_RUNG} cells deep [-]",
            tips["P1 nu=0.4999"][ladder.index(LOCK_RUNG)],
            0.0,
            LOCKED_MAX,
            kind="abs",
            source="volumetric locking of P1 (Hughes, The FEM, 1987, Sec. 4.1)",
            note="passes when P1 locks: deflection below half the exact one; shown beside "
            "the mixed result",
        )
    )
    return {"results": results, "series": series}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 4))
    for name, s in run.series.items():
        a1.loglog(s["h"], s["error"], "o-", label=name)
        a2.semilogx(s["h"], s["tip_ratio"], "o-", label=name)
    a1.set_xlabel("element size h [m]")
    a1.set_ylabel("relative L2 error of u [-]")
    a2.set_xlabel("element size h [m]")
    a2.set_ylabel("tip deflection / exact [-]")
    a2.axhline(1.0, color="k", lw=0.5)
    a1.legend(fontsize=7)
    fig.suptitle("Cantilever at nu = 0.4999: P1 locks, P2/P1 does not")
    path = outdir / "locking.png"
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Volumetric locking: P1 locks at nu = 0.4999, mixed P2/P1 does not",
    source="Timoshenko & Goodier (1970) Sec. 21, cantilever under end shear",
    description=__doc__.split("\n\n", 1)[1].replace("\n", " ").strip(),
    tolerance_reason="orders within 0.3 of theory; locked = tip deflection below half exact",
    compute=compute,
    ladders={k: f"{v} cells through the depth (4x as many along)" for k, v in LADDERS.items()},
    figures=figures,
)
