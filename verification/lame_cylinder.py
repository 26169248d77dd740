"""Thick cylinder under internal pressure (Lame), axisymmetric, small strain.

A cylinder ``a <= r <= b`` with plane-strain ends (``u_z = 0`` on both ends) under internal
pressure ``p``. Exact radial displacement (Timoshenko & Goodier, Theory of Elasticity, 1970,
Sec. 28, plane strain)

    u_r = (1 + nu) / E * p a^2 / (b^2 - a^2) * ((1 - 2 nu) r + b^2 / r),   u_z = 0.

P2 displacement at nu = 0.3 and 0.45, Taylor-Hood P2/P1 at nu = 0.499 and 0.4999; the relative
L2 displacement error (per-radian weight r) converges at order 3, and the mixed error at
nu = 0.4999 is about the error at nu = 0.3 (no locking).
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare, order_result, timed

NAME = "lame_cylinder"
A, B, HEIGHT = 1.0, 2.0, 0.25  # inner/outer radius, length of the slice [m]
E, PRESSURE = 1.0e6, 1.0e4  # [Pa]
#: P2 converges at order 3 in L2; 0.3 covers pre-asymptotic rungs (2.86 at 4-16 elements)
ORDER_TOL = 0.3
#: error cap per rung: the coarsest rung (4 radial elements) has 1.7e-4 at nu = 0.3;
#: 2e-3 also admits nu = 0.45 and the mixed rungs, and a locked solution (4e-2) fails it
ERR_CAP = 2e-3
#: "about as small": the mixed error at nu = 0.4999 within a factor 2 of the nu = 0.3 one
RATIO_TOL = 1.0
LADDERS = {"quick": (4, 8, 16), "full": (4, 8, 16, 32, 64)}
RUNS = ((0.3, "displacement"), (0.45, "displacement"), (0.499, "mixed"), (0.4999, "mixed"))
#: the full level adds unstructured gmsh meshes (element sizes (B - A) / n)
GMSH_RUNS = ((0.3, "displacement"), (0.4999, "mixed"))


def exact(nu):
    """Lame displacement field ``(u_r, u_z)`` [m] at points ``x`` (2, ...)."""
    c = (1.0 + nu) / E * PRESSURE * A**2 / (B**2 - A**2)
    return lambda x: np.stack([c * ((1.0 - 2.0 * nu) * x[0] + B**2 / x[0]), 0.0 * x[1]])


def solve(nu, formulation, n, unstructured=False):
    """Relative L2 displacement error and DOF count on ``n`` radial elements.

    ``unstructured=True`` meshes the section with gmsh
    (:func:`pigfem.mesh.geometry.rectangle_mesh`, element size ``(B - A) / n``, named
    boundaries from the physical groups).
    """
    from skfem import MeshTri

    from pigfem.core.materials import LinearElastic
    from pigfem.fem.solid import Fix, Pressure, SolidProblem

    if unstructured:
        from pigfem.mesh.geometry import rectangle_mesh

        size = (B - A) / n
        mesh = rectangle_mesh(B - A, HEIGHT, size, origin=(A, 0.0), structured=False).mesh
    else:
        nz = max(n // 4, 1)
        mesh = MeshTri.init_tensor(np.linspace(A, B, n + 1), np.linspace(0, HEIGHT, nz + 1))
        mesh = mesh.with_defaults()
    prob = SolidProblem(
        mesh,
        LinearElastic(E, nu),
        kinematics="axisymmetric",
        formulation=formulation,
        conditions=[
            Fix("z", boundary="bottom"),
            Fix("z", boundary="top"),
            Pressure("left", PRESSURE),
        ],
    )
    sol = prob.solve()
    err, norm = prob.l2_error(sol, exact(nu))
    return err / norm, prob.ndofs


def compute(level):
    ladder = LADDERS[level]
    results, series = [], {}
    finest = {}
    runs = [(nu, form, False) for nu, form in RUNS]
    if level == "full":
        runs += [(nu, form, True) for nu, form in GMSH_RUNS]
    for nu, form, unstructured in runs:
        h, errs = [], []
        mesh_name = " gmsh" if unstructured else ""
        for n in ladder:
            (err, dofs), t = timed(solve, nu, form, n, unstructured)
            h.append((B - A) / n)
            errs.append(err)
            results.append(
                compare(
                    NAME,
                    f"rel. L2 error u, nu={nu} {form}{mesh_name} [-]",
                    err,
                    0.0,
                    ERR_CAP,
                    kind="abs",
                    resolution=(B - A) / n,
                    dofs=dofs,
                    runtime_s=t,
                    source="Lame closed form",
                )
            )
        results.append(
            order_result(
                NAME,
                f"L2 order, nu={nu} {form}{mesh_name} P2",
                h,
                errs,
                3.0,
                ORDER_TOL,
                source="P2 theory: order 3",
                note=f"observed on {len(h)} rungs",
            )
        )
        if not unstructured:
            finest[nu] = errs[-1]
        series[f"nu={nu} {form}{mesh_name}"] = {"h": h, "error": errs}
    # locking contrast: displacement-only P2 at nu = 0.4999 (reported, not asserted)
    lock = [solve(0.4999, "displacement", n)[0] for n in ladder]
    series["nu=0.4999 displacement (locks)"] = {"h": [(B - A) / n for n in ladder], "error": lock}
    results.append(
        compare(
            NAME,
            "error ratio nu=0.4999 mixed / nu=0.3 at finest rung [-]",
            finest[0.4999] / finest[0.3],
            1.0,
            RATIO_TOL,
            kind="abs",
            source="no locking: same accuracy",
            note=f"P2-only at 0.4999: {lock[-1]:.2e}",
        )
    )
    return {"results": results, "series": series}


def figures(run, outdir):
    from pigfem.verify.plots import ladder_plot

    return [
        ladder_plot(
            run.series,
            outdir / "lame_cylinder_convergence.png",
            xlabel="element size h [m]",
            ylabel="relative L2 error of u [-]",
            title="Lame cylinder, axisymmetric P2 and P2/P1",
        )
    ]


CASE = Case(
    name=NAME,
    title="Lame thick cylinder: axisymmetric P2 order 3, mixed u/p without locking",
    source="Timoshenko & Goodier (1970) Sec. 28, plane-strain thick cylinder",
    description=__doc__.split("\n\n", 1)[1].replace("\n", " ").strip(),
    tolerance_reason="order within 0.3 of 3 (pre-asymptotic coarse rungs); error cap per rung",
    compute=compute,
    ladders={k: f"{v} radial elements" for k, v in LADDERS.items()},
    figures=figures,
)
