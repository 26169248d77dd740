"""Solid problems: boundary conditions, loads, rigid couplings, solves and reactions.

A :class:`SolidProblem` is a mesh, a material, a kinematic assumption, a formulation
(displacement or mixed u/p) and a tuple of conditions (:mod:`pigfem.fem.conditions`, which
this module re-exports). Every load
scales with the load factor; a :class:`Fix` with ``ramp=True`` scales too. Constraints are
eliminated by a sparse map ``x = T q + d``: fixed DOFs leave ``q``, the DOFs of a rigid
coupling share one master unknown, so a ring load on the master loads the whole rim and the
master's reaction is the rim force (per radian in axisymmetry: N/rad, plane strain: N/m).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import sparse

from pigfem.core.errors import InputError
from pigfem.fem.conditions import (
    BodyForce,
    Couple,
    Fix,
    PointLoad,
    Pressure,
    Traction,
    component_index,
    pair_field,
)
from pigfem.fem.constitutive import model_for
from pigfem.fem.control import bordered, secant_predictor
from pigfem.fem.forms import FacetForms, SolidForms, _check_kinematics, l2_error, scatter_vector
from pigfem.fem.newton import (
    DEFAULT_OPTIONS,
    DEFAULT_STEPS,
    NewtonOptions,
    PathResult,
    StepOptions,
    continuation,
    jacobian_error,
    sparse_solve,
)

# the conditions of pigfem.fem.conditions stay importable from here, where problems are built
__all__ = ["SolidProblem", "SolidSolution"]

#: displacement control advances in at most tenths of the target range
CONTROL_STEPS = StepOptions(initial=0.1, maximum=0.1)
#: floor of the force scale of the residual norm, relative to shear modulus x volume / length:
#: near a stress-free state rtol x floor is an imbalance of 1e-12 mu, above round-off
_FORCE_FLOOR = 1e-3


@dataclass(frozen=True)
class SolidSolution:
    """A converged state: full DOF vector ``x`` (displacements [m], pressures [Pa])."""

    x: np.ndarray
    load_factor: float
    path: PathResult

    @property
    def iterations(self) -> int:
        """Newton iterations over all steps."""
        return sum(s.iterations for s in self.path.steps)


class SolidProblem:
    """A hyperelastic solid in axisymmetry or plane strain on a scikit-fem triangle mesh.

    Parameters
    ----------
    mesh : skfem.MeshTri
        Order-1 mesh in the meridian/cross-section plane [m], boundaries named.
    material : pigfem.core.materials object or pigfem.fem.constitutive.Model
        Material [Pa].
    kinematics : {"axisymmetric", "plane_strain"}
        Kinematic assumption.
    formulation : {"displacement", "mixed"}
        Displacement only, or Taylor-Hood u/p (continuous pressure one order lower).
    order : {1, 2}
        Polynomial order of the displacement (the mixed form needs 2).
    conditions : sequence
        :class:`Fix`, :class:`Couple`, :class:`PointLoad`, :class:`Pressure`,
        :class:`Traction`, :class:`BodyForce` records.
    intorder : int, optional
        Quadrature order, default ``2 * order``.
    """

    def __init__(
        self,
        mesh,
        material,
        *,
        kinematics: str = "axisymmetric",
        formulation: str = "displacement",
        order: int = 2,
        conditions: Sequence = (),
        intorder: int | None = None,
    ):
        from skfem import Basis, ElementTriP1, ElementTriP2, ElementVector

        _check_kinematics(kinematics)
        if formulation not in ("displacement", "mixed"):
            raise InputError(f"formulation must be 'displacement' or 'mixed', not {formulation!r}")
        if order not in (1, 2) or (formulation == "mixed" and order != 2):
            raise InputError("order must be 1 or 2 (and 2 for the mixed Taylor-Hood form)")
        self.model = model_for(material)
        if formulation == "displacement" and not np.isfinite(self.model.bulk):
            raise InputError("an incompressible material (bulk = inf) needs formulation='mixed'")
        self.mesh, self.kinematics = mesh, kinematics
        self.formulation, self.order = formulation, order
        self.intorder = intorder or 2 * order
        scalar = ElementTriP2() if order == 2 else ElementTriP1()
        self.uelement = ElementVector(scalar)
        self.ubasis = Basis(mesh, self.uelement, intorder=self.intorder)
        self.pbasis = self.ubasis.with_element(ElementTriP1()) if formulation == "mixed" else None
        self.forms = SolidForms(self.ubasis, kinematics, self.pbasis)
        self.ndofs = self.forms.ndofs
        self.conditions = tuple(conditions)
        self._setup()

    # ------------------------------------------------------------------ selection
    def _facets(self, boundary):
        if isinstance(boundary, str):
            if not self.mesh.boundaries or boundary not in self.mesh.boundaries:
                known = sorted(self.mesh.boundaries or {})
                raise InputError(f"unknown boundary {boundary!r} (mesh has {known})")
            return self.mesh.boundaries[boundary]
        facets = np.asarray(boundary, dtype=np.int64)
        if facets.ndim != 1 or facets.size == 0:
            raise InputError("a boundary must be a name or a non-empty array of facet indices")
        return facets

    def boundary_dofs(self, boundary, component) -> np.ndarray:
        """Displacement DOFs of one component on a boundary (nodal and edge DOFs)."""
        c = component_index(component)
        return self.ubasis.get_dofs(self._facets(boundary)).all(f"u^{c + 1}")

    def point_dof(self, point, component) -> int:
        """The DOF of one component at the node at ``point`` (r, z) [m]."""
        c = component_index(component)
        dofs = self.ubasis.nodal_dofs[c]
        d = np.linalg.norm(self.mesh.p - np.asarray(point, dtype=float)[:, None], axis=0)
        i = int(np.argmin(d))
        size = float(np.ptp(self.mesh.p, axis=1).max())
        if d[i] > 1e-9 * size:
            raise InputError(f"no mesh node at {tuple(point)} (nearest at distance {d[i]:.3g} m)")
        return int(dofs[i])

    def coupling_dofs(self, name) -> np.ndarray:
        """DOFs of a rigid coupling (the first is its master)."""
        if name not in self._couplings:
            raise InputError(f"unknown coupling {name!r} (have {sorted(self._couplings)})")
        return self._couplings[name]

    def _select(self, cond):
        boundary = getattr(cond, "boundary", None)
        given = [boundary is not None, cond.point is not None, cond.coupling is not None]
        if isinstance(cond, PointLoad):
            given = given[1:]
        if sum(given) != 1:
            raise InputError(f"{cond!r}: give exactly one of boundary, point, coupling")
        if boundary is not None:
            return self.boundary_dofs(boundary, cond.component)
        if cond.point is not None:
            return np.array([self.point_dof(cond.point, cond.component)])
        dofs = self.coupling_dofs(cond.coupling)
        if component_index(cond.component) != self._coupling_comp[cond.coupling]:
            raise InputError(f"coupling {cond.coupling!r} acts on another component")
        return dofs

    # ------------------------------------------------------------------ setup
    def _setup(self):
        from skfem import FacetBasis

        n = self.ndofs
        self._couplings, self._coupling_comp = {}, {}
        for c in self.conditions:
            if isinstance(c, Couple):
                self._couplings[c.name] = self.boundary_dofs(c.boundary, c.component)
                self._coupling_comp[c.name] = component_index(c.component)
        fixed_value = np.zeros(n)
        fixed_ramp = np.zeros(n, dtype=bool)
        fixed = np.zeros(n, dtype=bool)
        self._dead = np.zeros(n)
        self._followers = []
        self._state_forces = []
        x_dofs = self.ubasis.doflocs
        for c in self.conditions:
            if isinstance(c, Fix):
                dofs = self._select(c)
                if c.coupling is None and any(
                    np.intersect1d(dofs, g[1:]).size for g in self._couplings.values()
                ):
                    raise InputError(f"{c!r} fixes DOFs of a rigid coupling; fix the coupling")
                v = c.value(x_dofs[:, dofs]) if callable(c.value) else np.full(dofs.size, c.value)
                fixed_value[dofs] = v
                fixed_ramp[dofs] = c.ramp
                fixed[dofs] = True
            elif isinstance(c, PointLoad):
                dofs = self._select(c)
                self._dead[dofs[0]] += float(c.value)
            elif isinstance(c, (Pressure, Traction)):
                fb = FacetBasis(
                    self.mesh,
                    self.uelement,
                    facets=self._facets(c.boundary),
                    intorder=self.intorder + 1,
                )
                ff = FacetForms(fb, self.kinematics, n)
                if isinstance(c, Pressure) and c.follower:
                    self._followers.append((ff, float(c.value)))
                elif isinstance(c, Pressure):
                    self._dead += ff.dead_pressure(float(c.value))
                else:
                    t = c.value(ff.x) if callable(c.value) else pair_field(c.value, ff.x)
                    self._dead += ff.traction(t)
            elif isinstance(c, BodyForce):
                b = (
                    c.value(self.forms.x)
                    if callable(c.value)
                    else pair_field(c.value, self.forms.x)
                )
                fe = np.einsum("aiEq,iEq,Eq->aE", self._values(), b, self.forms.wdx)
                self._dead += scatter_vector(self.forms.udofs, fe, n)
            elif not isinstance(c, Couple):
                raise InputError(f"unknown condition {c!r}")
        # constraint map x = T q + d
        master = np.arange(n)
        for name, g in self._couplings.items():
            if fixed[g].any() and not fixed[g].all():
                raise InputError(f"coupling {name!r} is partly fixed; fix it as a whole")
            master[g] = g[0]
        reduced = np.flatnonzero((master == np.arange(n)) & ~fixed)
        red_index = -np.ones(n, dtype=np.int64)
        red_index[reduced] = np.arange(reduced.size)
        rows = np.flatnonzero(~fixed)
        cols = red_index[master[rows]]
        self.T = sparse.csr_matrix((np.ones(rows.size), (rows, cols)), shape=(n, reduced.size))
        # without couplings T only selects the free DOFs: T^T K T is then a submatrix
        self._selection = reduced if np.array_equal(rows, reduced) else None
        self._red_index = red_index
        self._fixed, self._fixed_value, self._fixed_ramp = fixed, fixed_value, fixed_ramp
        self._is_p = reduced >= self.forms.nu
        size = float(np.sqrt(np.ptp(self.mesh.p, axis=1).prod()))
        self._force_floor = _FORCE_FLOOR * self.model.shear_modulus * self.forms.volume() / size
        self._length = size
        if self.forms.mixed:
            q = np.einsum("aEq,Eq->aE", self.forms.Np, self.forms.wdx)
            self._p_scale = float(np.linalg.norm(scatter_vector(self.forms.pdofs, q, n)))

    def reduce_matrix(self, K) -> sparse.csr_matrix:
        """``T^T K T``: the matrix on the reduced unknowns (a submatrix without couplings)."""
        if self._selection is not None:
            s = self._selection
            return K[s][:, s].tocsr()
        return (self.T.T @ K @ self.T).tocsr()

    def _values(self):
        return np.stack([np.asarray(self.ubasis.basis[a][0]) for a in range(self.ubasis.Nbfun)])

    # ------------------------------------------------------------------ evaluation
    def prescribed(self, load_factor: float) -> np.ndarray:
        """The vector ``d``: prescribed values at fixed DOFs [m], zero elsewhere."""
        return np.where(self._fixed_ramp, load_factor, 1.0) * self._fixed_value

    def expand(self, q, load_factor: float) -> np.ndarray:
        """Full DOF vector from the reduced unknowns."""
        return self.T @ q + self.prescribed(load_factor)

    def reduce(self, x) -> np.ndarray:
        """Reduced unknowns of a full DOF vector (masters and free DOFs)."""
        return x[np.flatnonzero(self._red_index >= 0)]

    def add_state_force(self, force: Callable) -> None:
        """Add an external force that depends on the state (contact), with its tangent.

        Parameters
        ----------
        force : callable
            ``force(x, load_factor, tangent) -> (f, K)``: force vector on all DOFs
            [N/rad or N/m] at the full DOF vector ``x`` and its tangent ``df/dx`` (sparse,
            or None with ``tangent=False``). It is not scaled by the load factor (it may
            use it, e.g. to move an obstacle).
        """
        if not callable(force):
            raise InputError("a state force must be callable as force(x, load_factor, tangent)")
        self._state_forces.append(force)

    def _proportional(self, x, load_factor: float, tangent: bool):
        """The load-proportional external forces (dead loads, follower pressures)."""
        f = load_factor * self._dead
        K = None
        for ff, p in self._followers:
            fi, Ki = ff.follower_pressure(p, x, tangent)
            f = f + load_factor * fi
            if tangent:
                K = load_factor * Ki if K is None else K + load_factor * Ki
        return f, K

    def external(self, x, load_factor: float, tangent: bool = True):
        """External forces [N/rad or N/m] at load factor and their tangent ``df/dx``."""
        f, K = self._proportional(x, load_factor, tangent)
        for force in self._state_forces:
            fi, Ki = force(x, load_factor, tangent)
            f = f + fi
            if tangent and Ki is not None:
                K = Ki if K is None else K + Ki
        return f, K

    def full_residual(self, x, load_factor: float, tangent: bool = True):
        """Out-of-balance forces ``f_int - f_ext`` on all DOFs, the tangent, and a scale."""
        fint, K, _ = self.forms.assemble(self.model, x, tangent)
        fext, Kext = self.external(x, load_factor, tangent)
        if Kext is not None:
            K = K - Kext
        nu = self.forms.nu
        scale = np.linalg.norm(fint[:nu]) + np.linalg.norm(fext[:nu]) + self._force_floor
        return fint - fext, K, scale

    def _norm(self, r, scale):
        ru = np.linalg.norm(r[~self._is_p]) / scale
        if not self.forms.mixed:
            return float(ru)
        return float(max(ru, np.linalg.norm(r[self._is_p]) / self._p_scale))

    def system(self, load_factor: float):
        """``fun(q) -> (r, J, rnorm)`` of the reduced equilibrium at a load factor."""
        T = self.T

        def fun(q, tangent=True):
            R, K, scale = self.full_residual(self.expand(q, load_factor), load_factor, tangent)
            r = T.T @ R
            return r, self.reduce_matrix(K) if tangent else None, self._norm(r, scale)

        return fun

    def _predict(self, q, t_old, t_new, history):
        """Tangent predictor for ramped prescribed displacements (boundary layers stay sane)."""
        dd = self.prescribed(t_new) - self.prescribed(t_old)
        if not np.any(dd):
            return q
        R, K, _ = self.full_residual(self.expand(q, t_old), t_new)
        T = self.T
        return q - sparse_solve(self.reduce_matrix(K), T.T @ (R + K @ dd))

    # ------------------------------------------------------------------ solves
    def solve(
        self,
        load_factor: float = 1.0,
        *,
        start: SolidSolution | None = None,
        options: NewtonOptions = DEFAULT_OPTIONS,
        steps: StepOptions = DEFAULT_STEPS,
    ) -> SolidSolution:
        """Load-controlled solve from the unloaded state (or ``start``) to ``load_factor``.

        Raises
        ------
        ConvergenceError
            With the last converged load factor.
        """
        t0 = start.load_factor if start is not None else 0.0
        q0 = self.reduce(start.x) if start is not None else np.zeros(self.T.shape[1])
        path = continuation(
            self.system,
            q0,
            t0,
            float(load_factor),
            predictor=self._predict,
            options=options,
            steps=steps,
        )
        return SolidSolution(self.expand(path.z, path.parameter), path.parameter, path)

    def solve_controlled(
        self,
        dof: int,
        target: float,
        *,
        start: SolidSolution | None = None,
        options: NewtonOptions = DEFAULT_OPTIONS,
        steps: StepOptions = CONTROL_STEPS,
        keep_states: bool = False,
        history: Sequence[SolidSolution] = (),
    ) -> SolidSolution:
        """Displacement control: drive DOF ``dof`` to ``target`` [m], the load factor free.

        Parameters
        ----------
        dof : int
            Full DOF index (a free DOF or a coupling master, see :meth:`point_dof`,
            :meth:`coupling_dofs`).
        target : float
            Final value of that displacement [m].
        start : SolidSolution, optional
            Converged state to start from (default: unloaded).
        options, steps : NewtonOptions, StepOptions
            Newton and step settings.
        keep_states : bool
            Keep the converged states of the path.
        history : sequence of SolidSolution
            Converged states before ``start`` (oldest first): the first step's predictor
            extrapolates along their secant (in the value of ``dof``) instead of starting
            from ``start`` with only ``dof`` moved.

        Notes
        -----
        The bordered Newton system of :func:`pigfem.fem.control.bordered` (Crisfield 1991,
        Sec. 9.2) in ``(q, lambda)`` stays nonsingular at load limit points.
        """
        k = int(self._red_index[dof]) if 0 <= dof < self.ndofs else -1
        if k < 0:
            raise InputError(f"DOF {dof} is fixed or a coupling slave; cannot control it")
        lam0 = start.load_factor if start is not None else 0.0
        q0 = self.reduce(start.x) if start is not None else np.zeros(self.T.shape[1])
        z0 = np.append(q0, lam0)
        past = [np.append(self.reduce(s.x), s.load_factor) for s in history]
        T = self.T
        ramp = np.where(self._fixed_ramp, self._fixed_value, 0.0)

        def augmented(q, lam, tangent=True):
            x = self.expand(q, lam)
            R, K, scale = self.full_residual(x, lam, tangent)
            r = T.T @ R
            if not tangent:
                return r, None, None, self._norm(r, scale)
            # the state forces do not scale with the load factor
            dR = -self._proportional(x, 1.0, tangent=False)[0] + K @ ramp
            return r, self.reduce_matrix(K), T.T @ dR, self._norm(r, scale)

        path = continuation(
            bordered(augmented, k, self._length),
            z0,
            float(q0[k]),
            float(target),
            predictor=secant_predictor(k),
            options=options,
            steps=steps,
            name=f"u[{dof}]",
            keep_states=keep_states,
            history=[(float(z[k]), z) for z in past],
        )
        lam = float(path.z[-1])
        return SolidSolution(self.expand(path.z[:-1], lam), lam, path)

    # ------------------------------------------------------------------ output
    def reaction(self, solution: SolidSolution, *, boundary=None, component=0, coupling=None):
        """Sum of support forces on the selected DOFs [N/rad axisymmetric, N/m plane strain].

        The force the supports exert on the body, ``f_int - f_ext`` at constrained DOFs
        (for a coupling: the force transmitted by the rigid link).
        """
        sel = Fix(component=component, boundary=boundary, coupling=coupling)
        dofs = self._select(sel)
        R, _, _ = self.full_residual(solution.x, solution.load_factor, tangent=False)
        return float(R[dofs].sum())

    def tangent_error(self, x, load_factor: float = 1.0, h: float = 1e-6, seed: int = 0):
        """Finite-difference check of the tangent at the full DOF vector ``x`` [-].

        See :func:`pigfem.fem.newton.jacobian_error`; the pressure part of the random
        direction is scaled by the shear modulus so both fields are probed.
        """
        scale = np.ones(self.ndofs)
        scale[self.forms.nu :] = max(self.model.shear_modulus, 1.0)
        step = h * max(np.abs(x[: self.forms.nu]).max(), self._length * 1e-3)

        def fun(z, tangent=True):
            R, K, _ = self.full_residual(z, load_factor, tangent)
            return R, K

        return jacobian_error(fun, x, step, scale, seed)

    def l2_error(self, solution: SolidSolution, exact, intorder: int | None = None):
        """L2 norms ``||u_h - exact||`` and ``||exact||`` (see :func:`forms.l2_error`)."""
        return l2_error(
            self.mesh,
            self.uelement,
            self.displacement(solution),
            exact,
            self.kinematics,
            intorder or 2 * self.order + 4,
        )

    def displacement(self, solution: SolidSolution) -> np.ndarray:
        """Displacement DOFs [m] (skfem ordering of the vector basis)."""
        return solution.x[: self.forms.nu]

    def pressure(self, solution: SolidSolution) -> np.ndarray:
        """Pressure DOFs [Pa] of the mixed formulation (positive in tension)."""
        if not self.forms.mixed:
            raise InputError("the displacement formulation has no pressure field")
        return solution.x[self.forms.nu :]
