"""Manufactured large-deformation solution in axisymmetry (St.Venant-Kirchhoff, Mooney-Rivlin).

A chosen smooth displacement field on ``1 <= R <= 2``, ``0 <= Z <= 1`` (stretches from about
0.8 to 1.35, shear up to 0.3) is prescribed on the whole boundary; the reference body force
that makes it an equilibrium is

    b = -Div P,  (Div P)_r = dP_rR/dR + dP_rZ/dZ + (P_rR - P_tt)/R,
                 (Div P)_z = dP_zR/dR + dP_zZ/dZ + P_zR/R

(axisymmetric divergence of the first Piola stress in reference cylindrical coordinates,
Bonet & Wood 2008 Sec. 4.5 written out for the meridian plane). ``P`` of the exact field is
differentiated by fourth-order central differences (step 1e-3: truncation ~1e-12, far below
the discretization error). The relative L2 displacement error of P2 must converge at order
3; for the incompressible Mooney-Rivlin (mixed P2/P1) an isochoric field and a chosen
pressure field are manufactured, and the P1 pressure must converge at order 2.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare, order_result, timed

NAME = "manufactured_axisym"
E = 1.0e6  # [Pa]
#: P2 L2 order 3; the tolerance allows pre-asymptotic coarse rungs
ORDER_TOL = 0.35
#: error cap per rung (coarsest rung, 4x4 elements, observed about 1e-4 .. 3e-4)
ERR_CAP = 2e-3
#: central-difference step of Div P [m]
FD_STEP = 1e-3
LADDERS = {"quick": (4, 8, 16), "full": (4, 8, 16, 32)}


def displacement(x):
    """The general (volume-changing) displacement ``(u_r, u_z)`` [m] at points ``x``."""
    R, Z = x[0], x[1]
    ur = 0.15 * R * np.sin(0.5 * np.pi * Z) + 0.1 * (R - 1.0) ** 3 - 0.1 * Z * (R - 1.0)
    uz = 0.2 * Z * np.sin(0.5 * np.pi * R) - 0.1 * Z**2 + 0.05 * np.cos(np.pi * Z) * (R - 1.0)
    return np.stack([ur, uz])


def isochoric_displacement(x):
    """An exactly volume-preserving displacement [m] (for the incompressible material).

    Composition of an axial shear ``z = Z + c(R)`` and the radial map
    ``r^2 = R^2 + 2 a(z)``, both with ``J = 1`` in axisymmetry.
    """
    R, Z = x[0], x[1]
    z = Z + 0.1 * (R - 1.0) ** 2 + 0.05 * np.sin(np.pi * R)
    a = 0.25 * z**2 + 0.1 * np.sin(np.pi * z)
    return np.stack([np.sqrt(R**2 + 2.0 * a) - R, z - Z])


def pressure_field(mu):
    """Manufactured pressure [Pa] of the incompressible run (order of the shear modulus)."""
    return lambda x: 0.5 * mu * (np.cos(np.pi * x[1]) + x[0] - 1.0)


def _gradient(x, field=displacement, h=FD_STEP):
    """3x3 deformation gradient of a manufactured field (4th-order differences)."""
    F = np.zeros((3, 3, *x.shape[1:]))
    for j in range(2):
        e = np.zeros((2,) + (1,) * (x.ndim - 1))
        e[j] = h
        d = (-field(x + 2 * e) + 8 * field(x + e) - 8 * field(x - e) + field(x - 2 * e)) / (12 * h)
        F[:2, j] = d
    F[0, 0] += 1.0
    F[1, 1] += 1.0
    F[2, 2] = 1.0 + field(x)[0] / x[0]
    return F


def first_piola(model, field=displacement, pressure=None):
    """``P(x)`` [Pa] of the manufactured state (``P_d + p dg/dF`` when ``pressure`` given)."""

    def P(x):
        F = _gradient(x, field)
        if pressure is None:
            return model.stress(F)
        return model.deviatoric(F)[1] + pressure(x) * model.volumetric(F)[1]

    return P


def body_force(P):
    """``b(x) = -Div P`` [N/m^3] (outer differences with step ``10 * FD_STEP``)."""

    def b(x, h=10 * FD_STEP):
        dP = []
        for j in range(2):
            e = np.zeros((2,) + (1,) * (x.ndim - 1))
            e[j] = h
            dP.append((-P(x + 2 * e) + 8 * P(x + e) - 8 * P(x - e) + P(x - 2 * e)) / (12 * h))
        P0 = P(x)
        div_r = dP[0][0, 0] + dP[1][0, 1] + (P0[0, 0] - P0[2, 2]) / x[0]
        div_z = dP[0][1, 0] + dP[1][1, 1] + P0[1, 0] / x[0]
        return -np.stack([div_r, div_z])

    return b


def solve(material, formulation, n):
    """Relative L2 errors of u and p, DOFs and iterations on an ``n x n`` mesh.

    The compressible runs prescribe the general field on the whole boundary; the
    incompressible run prescribes the isochoric field on three sides and the exact traction
    ``P N`` on ``R = 2`` (a fully prescribed boundary would leave the pressure level free).
    """
    from skfem import Basis, ElementTriP1, MeshTri

    from pigfem.fem.constitutive import model_for
    from pigfem.fem.solid import BodyForce, Fix, SolidProblem, Traction

    model = model_for(material)
    incompressible = not np.isfinite(model.bulk)
    field = isochoric_displacement if incompressible else displacement
    pex = pressure_field(model.shear_modulus) if incompressible else None
    P = first_piola(model, field, pex)
    mesh = MeshTri.init_tensor(np.linspace(1.0, 2.0, n + 1), np.linspace(0.0, 1.0, n + 1))
    facets = mesh.boundary_facets()
    conds = [BodyForce(body_force(P))]
    if incompressible:
        right = mesh.facets_satisfying(lambda x: np.isclose(x[0], 2.0), boundaries_only=True)
        facets = np.setdiff1d(facets, right)
        conds.append(Traction(right, lambda x: P(x)[:2, 0]))
    conds += [Fix(c, lambda x, c=c: field(x)[c], boundary=facets, ramp=True) for c in (0, 1)]
    prob = SolidProblem(
        mesh,
        model,
        kinematics="axisymmetric",
        formulation=formulation,
        conditions=conds,
        intorder=6,
    )
    sol = prob.solve()
    err, norm = prob.l2_error(sol, field)
    perr = np.nan
    if pex is not None:
        pb = Basis(mesh, ElementTriP1(), intorder=8)
        x = np.asarray(pb.global_coordinates())
        w = pb.dx * x[0]
        ph = np.asarray(pb.interpolate(prob.pressure(sol)))
        perr = np.sqrt(np.sum((ph - pex(x)) ** 2 * w) / np.sum(pex(x) ** 2 * w))
    return err / norm, float(perr), prob.ndofs, sol.iterations


def _runs():
    from pigfem.core.materials import MooneyRivlin, StVenantKirchhoff

    return (
        ("StVenantKirchhoff nu=0.3", StVenantKirchhoff(E, 0.3), "displacement"),
        ("MooneyRivlin nu=0.45", MooneyRivlin.from_small_strain(E, 0.45, 0.25), "displacement"),
        ("MooneyRivlin incompressible", MooneyRivlin(0.2 * E, 0.05 * E, np.inf), "mixed"),
    )


def compute(level):
    ladder = LADDERS[level]
    results, series = [], {}
    for label, mat, form in _runs():
        h, errs, perrs = [], [], []
        for n in ladder:
            (err, perr, dofs, its), t = timed(solve, mat, form, n)
            h.append(1.0 / n)
            errs.append(err)
            perrs.append(perr)
            results.append(
                compare(
                    NAME,
                    f"rel. L2 error u, {label} {form} [-]",
                    err,
                    0.0,
                    ERR_CAP,
                    kind="abs",
                    resolution=1.0 / n,
                    dofs=dofs,
                    runtime_s=t,
                    source="manufactured solution",
                    note=f"{its} Newton iterations",
                )
            )
        results.append(
            order_result(
                NAME,
                f"L2 order, {label} {form}",
                h,
                errs,
                3.0,
                ORDER_TOL,
                source="P2 theory: order 3",
            )
        )
        series[f"{label} {form}"] = {"h": h, "error": errs}
        if form == "mixed":
            results.append(
                order_result(
                    NAME,
                    f"L2 order of p, {label} {form}",
                    h,
                    perrs,
                    2.0,
                    ORDER_TOL,
                    source="P1 pressure theory: order 2",
                    note=f"finest rel. L2 pressure error {perrs[-1]:.2e}",
                )
            )
            series[f"{label} pressure"] = {"h": h, "error": perrs}
    return {"results": results, "series": series}


def figures(run, outdir):
    from pigfem.verify.plots import ladder_plot

    return [
        ladder_plot(
            run.series,
            outdir / "manufactured_axisym_convergence.png",
            xlabel="element size h [m]",
            ylabel="relative L2 error of u [-]",
            title="Manufactured large deformation, axisymmetric",
        )
    ]


CASE = Case(
    name=NAME,
    title="Manufactured large-deformation axisymmetric solution: P2 order 3",
    source="method of manufactured solutions (Roache, Verification and Validation, 1998)",
    description=__doc__.split("\n\n", 1)[1].replace("\n", " ").strip(),
    tolerance_reason="order within 0.35 of 3 (pre-asymptotic rungs); cap per rung",
    compute=compute,
    ladders={k: f"{v} elements per side" for k, v in LADDERS.items()},
    figures=figures,
)
