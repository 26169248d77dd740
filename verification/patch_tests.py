"""Patch tests: a homogeneous large deformation is reproduced to round-off by every material.

A block with distorted interior nodes gets the displacement of a homogeneous deformation
gradient ``F0`` on its whole boundary; the exact solution of the interior is the same
homogeneous field (it is in equilibrium without body force, also in axisymmetry where the
hoop stretch equals the radial one), which P2 and P1 reproduce exactly. Checked: the largest
nodal displacement error, the largest deviation of ``F`` from ``F0`` at the quadrature
points and, for the mixed form, of the pressure from ``K g(F0)``.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare, timed

#: round-off: Newton is driven to a 1e-12 residual on O(1) data; 1e-9 leaves margin for
#: the condition number of nearly incompressible and distorted-mesh systems
PATCH_TOL = 1e-9
#: Newton tolerance used here (tighter than the default so round-off is what remains)
NEWTON_RTOL = 1e-12

NAME = "patch_tests"


def _block(r0, r1, z0, z1, n, seed=0, distort=0.25):
    from skfem import MeshTri

    m = MeshTri.init_tensor(np.linspace(r0, r1, n + 1), np.linspace(z0, z1, n + 1))
    p = m.p.copy()
    inner = np.ones(p.shape[1], dtype=bool)
    inner[m.boundary_nodes()] = False
    h = (r1 - r0) / n
    rng = np.random.default_rng(seed)
    p[:, inner] += distort * h * rng.uniform(-1.0, 1.0, (2, inner.sum()))
    return MeshTri(p, m.t)


def _materials(incompressible):
    from pigfem.core.materials import (
        Hencky,
        LinearElastic,
        MooneyRivlin,
        NeoHooke,
        StVenantKirchhoff,
    )

    E, nu = 1.0e6, 0.3
    mats = {
        "LinearElastic": LinearElastic(E, nu),
        "StVenantKirchhoff": StVenantKirchhoff(E, nu),
        "Hencky": Hencky(E, nu),
        "NeoHooke": NeoHooke.from_E_nu(E, nu),
        "MooneyRivlin": MooneyRivlin.from_small_strain(E, nu, 0.25),
    }
    if incompressible:
        mats["MooneyRivlin(incompressible)"] = MooneyRivlin(0.2e6, 0.05e6, np.inf)
    return mats


def _F0(kinematics, isochoric):
    """Homogeneous deformation gradient (3x3): large stretch, shear and rotation."""
    F = np.eye(3)
    if kinematics == "axisymmetric":
        lr = 1.4
        lz = 1.0 / lr**2 if isochoric else 0.75
        F[0, 0], F[1, 1], F[2, 2] = lr, lz, lr
        return F
    a = np.deg2rad(35.0)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    l1 = 1.5
    l2 = 1.0 / l1 if isochoric else 0.8
    F[:2, :2] = rot @ np.array([[l1, 0.3], [0.0, l2]])
    return F


def run_patch(kinematics, material, formulation, F0, n=3, order=2):
    """Solve one patch; returns (displacement error, F error, pressure error, dofs).

    The displacement of ``F0`` is prescribed on three sides; the fourth (``r`` or ``x``
    maximal) carries the exact dead traction ``P0 N``, so the pressure level is set also for
    the incompressible material (there ``p0 = 0.3 mu`` is chosen).
    """
    from pigfem.fem.constitutive import model_for
    from pigfem.fem.newton import NewtonOptions
    from pigfem.fem.solid import Fix, SolidProblem, Traction

    lo, hi = (1.0, 2.0) if kinematics == "axisymmetric" else (0.0, 1.0)
    m = _block(lo, hi, 0.0, 1.0, n)
    model = model_for(material)
    Fq = F0[:, :, None]
    if np.isfinite(model.bulk):
        p0 = model.bulk * model.volumetric(Fq)[0][0]
        P0 = model.stress(Fq)[:, :, 0]
    else:
        p0 = 0.3 * model.shear_modulus
        P0 = (model.deviatoric(Fq)[1] + p0 * model.volumetric(Fq)[1])[:, :, 0]
    H = F0[:2, :2] - np.eye(2)
    exact = [lambda x, c=c: H[c] @ x for c in (0, 1)]
    right = m.facets_satisfying(lambda x: np.isclose(x[0], hi), boundaries_only=True)
    fixed = np.setdiff1d(m.boundary_facets(), right)
    conds = [Fix(c, exact[c], boundary=fixed, ramp=True) for c in (0, 1)]
    conds.append(Traction(right, (P0[0, 0], P0[1, 0])))
    prob = SolidProblem(
        m,
        model,
        kinematics=kinematics,
        formulation=formulation,
        order=order,
        conditions=conds,
    )
    sol = prob.solve(options=NewtonOptions(rtol=NEWTON_RTOL))
    u = prob.displacement(sol)
    ub = prob.ubasis
    uex = np.empty_like(u)
    uex[0::2] = exact[0](ub.doflocs[:, 0::2])
    uex[1::2] = exact[1](ub.doflocs[:, 1::2])
    du = np.abs(u - uex).max() / np.abs(uex).max()
    F = prob.forms.deformation_gradient(sol.x)
    dF = np.abs(F - F0[:, :, None, None]).max() / np.abs(F0).max()
    dp = 0.0
    if formulation == "mixed":
        p = prob.pressure(sol)
        dp = float(np.abs(p - p0).max() / max(abs(p0), model.shear_modulus))
    return float(du), float(dF), float(dp), prob.ndofs


def compute(level):
    results = []
    forms = [
        ("axisymmetric", "displacement"),
        ("axisymmetric", "mixed"),
        ("plane_strain", "displacement"),
        ("plane_strain", "mixed"),
    ]
    if level == "full":
        forms.append(("plane_strain", "displacement-P1"))
        forms.append(("axisymmetric", "displacement-P1"))
    for kin, form in forms:
        order = 1 if form.endswith("P1") else 2
        formulation = form.split("-")[0]
        for name, mat in _materials(formulation == "mixed").items():
            iso = "incompressible" in name
            F0 = _F0(kin, iso)
            (du, dF, dp, dofs), t = timed(run_patch, kin, mat, formulation, F0, order=order)
            tag = f"{kin} {form} {name}"
            err = max(du, dF, dp)
            results.append(
                compare(
                    NAME,
                    f"{tag}: max rel. error of u, F, p [-]",
                    err,
                    0.0,
                    PATCH_TOL,
                    kind="abs",
                    dofs=dofs,
                    runtime_s=t,
                    source="exact homogeneous field",
                    note=f"u {du:.1e}, F {dF:.1e}, p {dp:.1e}",
                )
            )
    return {"results": results}


CASE = Case(
    name=NAME,
    title="Patch tests: homogeneous large stretch exact to round-off",
    source="exact homogeneous deformation (Zienkiewicz & Taylor, The FEM Vol. 1, Ch. 9)",
    description=__doc__.split("\n\n", 1)[1].replace("\n", " ").strip(),
    tolerance_reason="round-off of a Newton solve driven to 1e-12 on distorted meshes",
    compute=compute,
    ladders={"quick": "3x3 distorted block, P2 and P2/P1", "full": "+ P1"},
)
