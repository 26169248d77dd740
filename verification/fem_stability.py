"""Stability of the solid core: stiff and extreme inputs, limit points, tangent checks.

1. Consistent tangent: ``K v`` against central differences of the residual for every
   material, both kinematics and both formulations, with follower pressure (FD error).
2. Limit point: a plane-strain Hencky block in uniaxial tension has a maximum nominal stress
   ``E' / e`` at stretch ``e`` (``P = E' ln(lambda) / lambda``, ``E' = E / (1 - nu^2)``).
   Load control beyond it must raise ``ConvergenceError`` whose last converged load is the
   limit load; displacement control (bordered Newton) must pass the limit and land on the
   exact descending branch (the field is homogeneous, so to round-off).
3. Stability matrix: a disk-like annulus pushed in at the rim through a rigid coupling at
   nu = 0.45 (P2), 0.49, 0.499, 0.4999 and incompressible (mixed), a large stretch and a large
   rotation; each must converge with sane output or raise a named error.
"""

from __future__ import annotations

import math

import numpy as np

from pigfem.verify import Case, compare, probe, timed

NAME = "fem_stability"
E = 1.0e6  # [Pa]
#: central differences with step 1e-6 of the displacement scale: truncation ~1e-12,
#: round-off ~1e-10 on these O(1) states; 1e-6 flags any wrong tangent term
TANGENT_TOL = 1e-6
#: load control stops within the minimum step (1/1024 of the range) below the limit
LIMIT_TOL = 2e-3
#: homogeneous field: the bordered solve is exact to the Newton tolerance
BRANCH_TOL = 1e-8
#: Newton iterations per attempt in the probes meant to fail (keeps the cut-back cheap)
FAIL_ITER = 10


def _block(n=2, lo=0.0):
    from skfem import MeshTri

    return MeshTri.init_tensor(np.linspace(lo, lo + 1, n + 1), np.linspace(0, 1, n + 1))


def _materials():
    from pigfem.core.materials import (
        Hencky,
        LinearElastic,
        MooneyRivlin,
        NeoHooke,
        StVenantKirchhoff,
    )

    return {
        "LinearElastic": LinearElastic(E, 0.3),
        "StVenantKirchhoff": StVenantKirchhoff(E, 0.3),
        "Hencky": Hencky(E, 0.3),
        "NeoHooke": NeoHooke.from_E_nu(E, 0.3),
        "MooneyRivlin": MooneyRivlin.from_small_strain(E, 0.3, 0.25),
    }


def tangent_errors():
    """FD tangent error per (kinematics, formulation, material)."""
    from pigfem.fem.solid import Fix, Pressure, SolidProblem

    out = {}
    rng = np.random.default_rng(3)
    for kin in ("axisymmetric", "plane_strain"):
        mesh = _block(2, lo=1.0 if kin == "axisymmetric" else 0.0).with_defaults()
        for form in ("displacement", "mixed"):
            for name, mat in _materials().items():
                prob = SolidProblem(
                    mesh,
                    mat,
                    kinematics=kin,
                    formulation=form,
                    conditions=[
                        Fix("z", boundary="bottom"),
                        Pressure("right", 0.1 * E, follower=True),
                    ],
                )
                x = np.zeros(prob.ndofs)
                x[: prob.forms.nu] = 0.02 * rng.standard_normal(prob.forms.nu)
                x[prob.forms.nu :] = 0.1 * E * rng.standard_normal(prob.ndofs - prob.forms.nu)
                out[(kin, form, name)] = prob.tangent_error(x, 0.8)
    return out


def _fail_options():
    from pigfem.fem.newton import NewtonOptions

    return NewtonOptions(max_iter=FAIL_ITER)


def _hencky_block(load_scale, nu=0.3):
    from pigfem.core.materials import Hencky
    from pigfem.fem.solid import Couple, Fix, SolidProblem, Traction

    limit = E / (1.0 - nu**2) / math.e
    conds = [
        Fix("x", boundary="left"),
        Fix("y", boundary="bottom"),
        Couple("face", "right", "x"),
        Traction("right", (load_scale * limit, 0.0)),
    ]
    mesh = _block(2).with_defaults()
    return SolidProblem(mesh, Hencky(E, nu), kinematics="plane_strain", conditions=conds)


def limit_load_control():
    """Last converged load factor when loading to 1.2 x the limit load (expects an error)."""
    from pigfem.core.errors import ConvergenceError

    prob = _hencky_block(1.2)
    try:
        prob.solve(1.0, options=_fail_options())
    except ConvergenceError as exc:
        return exc.last_converged * 1.2, str(exc)
    return math.inf, "no error raised"


def limit_displacement_control(stretch=3.5):
    """Load factor (of the limit load) at the end of a displacement-controlled path."""
    prob = _hencky_block(1.0)
    master = int(prob.coupling_dofs("face")[0])
    sol = prob.solve_controlled(master, stretch - 1.0, keep_states=True)
    loads = [float(s[-1]) for s in sol.path.states]
    return sol.load_factor, max(loads), prob.ndofs


def _annulus(mat, formulation, push=0.1, options=None):
    from skfem import MeshTri

    from pigfem.fem.solid import Couple, Fix, SolidProblem

    mesh = MeshTri.init_tensor(np.linspace(0.025, 0.125, 17), np.linspace(0, 0.015, 4))
    mesh = mesh.with_defaults()
    conds = [
        Fix("r", boundary="left"),
        Fix("z", boundary="left"),
        Couple("rim", "right", "r"),
        Fix("r", -push * 0.125, coupling="rim", ramp=True),
    ]
    prob = SolidProblem(
        mesh, mat, kinematics="axisymmetric", formulation=formulation, conditions=conds
    )
    sol = prob.solve(options=options) if options is not None else prob.solve()
    return {
        "fcirc": prob.reaction(sol, coupling="rim", component="r"),
        "iterations": sol.iterations,
        "steps": len(sol.path.steps),
    }


def _stretch_block(stretch, mat):
    from pigfem.fem.solid import Couple, Fix, SolidProblem

    conds = [
        Fix("x", boundary="left"),
        Fix("y", boundary="bottom"),
        Couple("face", "right", "x"),
        Fix("x", stretch - 1.0, coupling="face", ramp=True),
    ]
    prob = SolidProblem(
        _block(2).with_defaults(), mat, kinematics="plane_strain", conditions=conds
    )
    sol = prob.solve()
    return {
        "force": prob.reaction(sol, coupling="face", component="x"),
        "iterations": sol.iterations,
    }


def _rotation(angle_deg, mat):
    from pigfem.fem.solid import Fix, SolidProblem

    a = np.deg2rad(angle_deg)
    H = np.array([[np.cos(a) - 1.0, -np.sin(a)], [np.sin(a), np.cos(a) - 1.0]])
    mesh = _block(2)
    f = mesh.boundary_facets()
    conds = [Fix(c, lambda x, c=c: H[c] @ x, boundary=f, ramp=True) for c in (0, 1)]
    prob = SolidProblem(mesh, mat, kinematics="plane_strain", conditions=conds)
    sol = prob.solve()
    P = prob.model.stress(prob.forms.deformation_gradient(sol.x))
    return {"max_stress_over_E": float(np.abs(P).max() / E), "iterations": sol.iterations}


def stability_entries():
    from pigfem.core.materials import Hencky, MooneyRivlin, NeoHooke

    entries = []
    for nu in (0.45, 0.49, 0.499, 0.4999):
        form = "displacement" if nu <= 0.45 else "mixed"
        mat = MooneyRivlin.from_small_strain(E, nu, 0.25)
        entries.append(
            probe(
                "fem",
                f"annulus rim pushed in 10 %, Mooney-Rivlin nu={nu} ({form})",
                lambda m=mat, f=form: _annulus(m, f),
                sane=lambda o: o["fcirc"] < 0,
                describe=lambda o: f"fcirc {o['fcirc']:.4g} N/rad",
                iterations=lambda o: o["iterations"],
            )
        )
    entries.append(
        probe(
            "fem",
            "annulus rim pushed in 10 %, incompressible Mooney-Rivlin (mixed)",
            lambda: _annulus(MooneyRivlin(0.2 * E, 0.05 * E, np.inf), "mixed"),
            sane=lambda o: o["fcirc"] < 0,
            describe=lambda o: f"fcirc {o['fcirc']:.4g} N/rad",
            iterations=lambda o: o["iterations"],
        )
    )
    entries.append(
        probe(
            "fem",
            "plane-strain block stretched to 4x, neo-Hooke nu=0.45",
            lambda: _stretch_block(4.0, NeoHooke.from_E_nu(E, 0.45)),
            sane=lambda o: o["force"] > 0,
            describe=lambda o: f"force {o['force']:.4g} N/m",
            iterations=lambda o: o["iterations"],
        )
    )
    entries.append(
        probe(
            "fem",
            "rigid rotation by 120 deg, Hencky nu=0.3 (stress must vanish)",
            lambda: _rotation(120.0, Hencky(E, 0.3)),
            sane=lambda o: o["max_stress_over_E"] < 1e-8,
            describe=lambda o: f"max |P|/E {o['max_stress_over_E']:.2e}",
            iterations=lambda o: o["iterations"],
        )
    )
    entries.append(
        probe(
            "fem",
            "Hencky tension to 1.2x its limit load (load control): must fail, named",
            lambda: _hencky_block(1.2).solve(1.0, options=_fail_options()),
        )
    )
    entries.append(
        probe(
            "fem",
            "rim pushed in 60 % (inverts elements)",
            lambda: _annulus(
                MooneyRivlin.from_small_strain(E, 0.45, 0.25), "displacement", 0.6, _fail_options()
            ),
            sane=lambda o: o["fcirc"] < 0,
            describe=lambda o: f"fcirc {o['fcirc']:.4g} N/rad",
        )
    )
    return entries


def compute(level):
    results = []
    errs, t = timed(tangent_errors)
    for (kin, form, name), err in errs.items():
        results.append(
            compare(
                NAME,
                f"tangent FD error, {kin} {form} {name} [-]",
                err,
                0.0,
                TANGENT_TOL,
                kind="abs",
                runtime_s=t / len(errs),
                source="central differences of the residual",
            )
        )
    (last, msg), t = timed(limit_load_control)
    results.append(
        compare(
            NAME,
            "load control: last converged load / limit load E'/e [-]",
            last,
            1.0,
            LIMIT_TOL,
            runtime_s=t,
            source="P = E' ln(l)/l, maximum at l = e",
            note=msg[:160],
        )
    )
    stretch = 3.5
    (lam, peak, dofs), t = timed(limit_displacement_control, stretch)
    exact = math.e * math.log(stretch) / stretch
    results.append(
        compare(
            NAME,
            f"displacement control: load / limit load at stretch {stretch} [-]",
            lam,
            exact,
            BRANCH_TOL,
            dofs=dofs,
            runtime_s=t,
            source="P = E' ln(l)/l (descending branch)",
            note=f"largest load factor on the path {peak:.6f} (limit 1)",
        )
    )
    results.append(
        compare(
            NAME,
            "displacement control: largest load on the path / limit load [-]",
            peak,
            1.0,
            LIMIT_TOL,
            runtime_s=0.0,
            source="limit point passed",
        )
    )
    stability = stability_entries() if level in ("quick", "full") else []
    return {"results": results, "stability": stability}


CASE = Case(
    name=NAME,
    title="FEM stability: tangent checks, a limit point, stiff and extreme inputs",
    source="closed-form homogeneous Hencky tension; central differences",
    description=__doc__.split("\n\n", 1)[1].replace("\n", " ").strip(),
    tolerance_reason="FD truncation/round-off; load-control step resolution at the limit",
    compute=compute,
    ladders={"quick": "2x2 blocks, 16x3 annulus", "full": "same"},
)
