"""The axisymmetric sealing disk FEM (thesis Ch. 3.2): clamp, frictional rim load, sweeps.

The disk cross-section ``ri <= r <= rs``, ``-t/2 <= z <= t/2`` is clamped between the
spacer disks: the faces between ``ri`` and ``rp`` are fixed axially only (free radially, as
in the thesis). The pig travels in +z, so the wall pushes the rim inward (-r) and friction
pulls it back (-z): the load is a radial ring load ``Fcirc`` [N/rad] and an axial one
``mu Fcirc``, introduced as a dead traction spread over the rim face (uniformly, or over the
part of the face next to the front corner that touches the pipe), which avoids the point
singularity the thesis met with point loads. The rim centre (the thesis's load point) is
driven inward under displacement control, so the load factor is an unknown and limit points
(the 76 % disk) are passed. The oversize is measured where the disk meets the pipe: the outermost
point of the deformed rim, which every step checks.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from pigfem.core.axisym import R, Z
from pigfem.core.disk import SealingDisk
from pigfem.core.errors import ConvergenceError, InputError

__all__ = ["DiskFEM", "DiskModel", "DiskPoint", "DiskSweep", "TipLoad"]

#: the outermost point must coincide with the pipe radius to this fraction of rs: far below
#: the thesis's oversize resolution (0.1 %) and far above round-off
_OUTERMOST_RTOL = 1e-7
_MAX_OVERSIZE_CORRECTIONS = 12


@dataclass(frozen=True)
class TipLoad:
    """The thesis's frictional wall load at the rim.

    Parameters
    ----------
    mu : float
        Friction coefficient [-]: axial load ``mu`` times the radial one, pointing back (-z).
    patch : {"rim", "corner"}
        Spread the traction uniformly over the rim face, or as a linear ramp over the
        ``corner_fraction`` of the face next to the front (+z) corner, where the disk
        touches the pipe (the resultant acts ``corner_fraction t / 3`` from the corner).
    corner_fraction : float
        Part of the rim face loaded with ``patch="corner"`` [-].

    Notes
    -----
    With ``mu`` near 0 the radial load at the front corner bends the rim forward, and the
    pipe would then touch the back corner: the state is not the one the load assumes
    (``DiskPoint.tracked_is_outermost`` is False). For frictionless disks use
    ``patch="rim"`` or the pipe contact model.
    """

    mu: float = 0.3
    patch: str = "corner"
    corner_fraction: float = 0.3

    def __post_init__(self):
        if not np.isfinite(self.mu) or self.mu < 0:
            raise InputError(f"mu must be finite and >= 0, got {self.mu}")
        if self.patch not in ("rim", "corner"):
            raise InputError(f"patch must be 'rim' or 'corner', got {self.patch!r}")
        if not 0 < self.corner_fraction <= 1:
            raise InputError("corner_fraction must lie in (0, 1]")


@dataclass(frozen=True)
class DiskPoint:
    """One converged state of a disk sweep (SI units; forces per radian or per metre).

    ``oversize_pct`` and ``pipe_radius`` follow the sweep's ``measure``; both definitions are
    kept: ``oversize_outermost_pct`` at the outermost point of the deformed rim (where the
    pipe touches), ``oversize_load_point_pct`` at the rim face centre (the thesis's load
    point, ``dr / (rs - dr)``).
    ``rim_dr`` is the inward displacement [m] and ``rim_dz`` the axial one of the rim face
    centre; ``rim_rotation`` [rad] the rotation of the rim face (positive bending back).
    ``tracked_is_outermost`` says whether the front rim corner is the outermost point; from
    about 10 % oversize another point of the bent rim can lie further out (the oversize is
    always taken at the true outermost point).
    """

    oversize_pct: float
    pipe_radius: float
    fcirc: float
    fwall: float
    ffriction: float
    faxial: float
    rim_dr: float
    rim_dz: float
    rim_rotation: float
    oversize_outermost_pct: float
    oversize_load_point_pct: float
    tracked_is_outermost: bool
    newton_iterations: int
    steps: int

    def row(self) -> dict:
        return {
            k: (v if isinstance(v, (bool, int)) else float(v)) for k, v in self.__dict__.items()
        }


@dataclass(frozen=True)
class DiskSweep:
    """A Fcirc-oversize curve with its deformed states (full DOF vectors)."""

    points: tuple[DiskPoint, ...]
    dofs: int
    runtime_s: float
    states: tuple[np.ndarray, ...] = field(default=(), repr=False)
    #: with ``partial=True``: the message of the ConvergenceError that ended the sweep early
    failure: str | None = None

    def rows(self) -> list[dict]:
        return [p.row() for p in self.points]

    def column(self, name: str) -> np.ndarray:
        return np.array([getattr(p, name) for p in self.points], dtype=float)


class DiskFEM:
    """What the disk models share: the clamped, meshed cross-section and its rim geometry.

    Subclasses (:class:`DiskModel`, :class:`pigfem.fem.disk.pipe.PipeContactModel`) add the load
    and the sweep. The clamp faces (``ri..rp`` on both sides) are fixed axially only.
    """

    def _build(self, disk, material, size, refine, formulation, conditions=()):
        from pigfem.fem.solid import Fix, SolidProblem
        from pigfem.mesh.geometry import disk_mesh

        if not isinstance(disk, SealingDisk):
            raise InputError("disk must be a SealingDisk")
        self.disk, self.material = disk, material
        self.size = float(size) if size is not None else disk.t / 3.0
        self.mesh_result = disk_mesh(disk, size=self.size, refine=refine)
        mesh = self.mesh_result.mesh
        if formulation is None:
            mu_s, k = material.shear_modulus, material.bulk_modulus
            nu = 0.5 if not np.isfinite(k) else (3 * k - 2 * mu_s) / (2 * (3 * k + mu_s))
            formulation = "mixed" if nu > 0.45 + 1e-12 else "displacement"
        clamp = [Fix("z", 0.0, boundary="clamp_front"), Fix("z", 0.0, boundary="clamp_back")]
        self.problem = SolidProblem(
            mesh,
            material,
            kinematics="axisymmetric",
            formulation=formulation,
            order=2,
            conditions=[*clamp, *conditions],
        )
        self._split = self.problem.ubasis.split_indices()
        self._scalar = self.problem.ubasis.with_element(_scalar_element())
        rs, t = disk.rs, disk.t
        self._probe = self._scalar.probes(np.array([[rs, rs, rs], [-0.5 * t, 0.0, 0.5 * t]]))
        self._doflocs_r = self._scalar.doflocs[R]

    def _targets(self, oversizes_pct):
        """Validated increasing oversizes [%] and their pipe radii [m], before any solve."""
        targets = np.asarray(oversizes_pct, dtype=float)
        if targets.ndim != 1 or targets.size == 0 or np.any(~np.isfinite(targets)):
            raise InputError("oversizes must be a non-empty list of finite numbers")
        if np.any(targets <= 0) or np.any(np.diff(targets) <= 0):
            raise InputError("oversizes must be > 0 % and strictly increasing")
        return targets, np.atleast_1d(self.disk.pipe_radius(targets))

    @property
    def dofs(self) -> int:
        return int(self.problem.ndofs)

    def components(self, x) -> tuple[np.ndarray, np.ndarray]:
        """Radial and axial displacement at the scalar P2 DOFs [m]."""
        return x[self._split[0]], x[self._split[1]]

    def outermost_radius(self, x) -> float:
        """Largest deformed radius of the disk [m] (the pipe touches there)."""
        ur, _ = self.components(x)
        return float(np.max(self._doflocs_r + ur))

    def rim_probe(self, x):
        """Displacements (u_r, u_z) [m] at the back corner, rim centre and front corner."""
        ur, uz = self.components(x)
        return self._probe @ ur, self._probe @ uz

    def rim_kinematics(self, x) -> dict:
        """``rim_dr``, ``rim_dz``, ``rim_rotation`` and both oversize definitions of a state."""
        d = self.disk
        ur, uz = self.rim_probe(x)
        r_max = self.outermost_radius(x)
        r_load = d.rs + float(ur[1])
        return {
            "rim_dr": -float(ur[1]),
            "rim_dz": float(uz[1]),
            "rim_rotation": float(np.arctan2(ur[2] - ur[0], d.t + uz[2] - uz[0])),
            "oversize_outermost_pct": 100.0 * (d.rs - r_max) / r_max,
            "oversize_load_point_pct": 100.0 * (d.rs - r_load) / r_load,
            "outermost_radius": r_max,
            "load_point_radius": r_load,
            "front_corner_radius": d.rs + float(ur[2]),
        }

    # ------------------------------------------------------------------ fields
    def make_point(self, x, fcirc, r_pipe, tracked, iterations, steps) -> DiskPoint:
        """A :class:`DiskPoint` from a state ``x``, its Fcirc [N/rad] and pipe radius [m]."""
        kin = self.rim_kinematics(x)
        for k in ("outermost_radius", "load_point_radius", "front_corner_radius"):
            del kin[k]
        fwall = fcirc / r_pipe
        return DiskPoint(
            oversize_pct=100.0 * (self.disk.rs - r_pipe) / r_pipe,
            pipe_radius=float(r_pipe),
            fcirc=float(fcirc),
            fwall=fwall,
            ffriction=self.load.mu * fwall,
            faxial=2.0 * np.pi * self.load.mu * fcirc,
            **kin,
            tracked_is_outermost=bool(tracked),
            newton_iterations=int(iterations),
            steps=int(steps),
        )

    def von_mises(self, x) -> np.ndarray:
        """Cauchy von Mises stress [Pa] at the mesh vertices (L2 projection onto P1)."""
        from pigfem.fem.fields import cauchy_stress, vertex_field, von_mises

        return vertex_field(self.problem, von_mises(cauchy_stress(self.problem, x)))

    def vertex_displacement(self, x) -> np.ndarray:
        """Displacement (2, n_vertices) [m] at the mesh vertices."""
        from pigfem.fem.fields import vertex_displacement

        return vertex_displacement(self.problem, x)

    def midsurface(self, x, n: int = 41) -> np.ndarray:
        """Deformed mid-surface (z = 0 in the reference) from rp to rs, shape (2, n) [m]."""
        d = self.disk
        pts = np.vstack([np.linspace(d.rp, d.rs, n), np.zeros(n)])
        probe = self._scalar.probes(pts)
        ur, uz = self.components(x)
        return pts + np.vstack([probe @ ur, probe @ uz])


class DiskModel(DiskFEM):
    """The thesis's disk FEM in pigfem: P2 triangles (Taylor-Hood for nu > 0.45).

    Parameters
    ----------
    disk : SealingDisk
        Geometry (the chamfer is meshed when > 0).
    material : pigfem.core.materials object
        ``StVenantKirchhoff``, ``Hencky``, ``LinearElastic`` (small strain), ``NeoHooke`` or
        ``MooneyRivlin``.
    load : TipLoad
        Frictional rim load.
    size : float, optional
        Element size [m] (default ``t / 3``); the mesh is refined towards the rim and the
        spacer edge by ``refine`` levels.
    refine : int
        Refinement levels of the gmsh size field.
    formulation : {"displacement", "mixed"}, optional
        Default: mixed u/p when ``nu > 0.45`` (or incompressible), else displacement.
    """

    def __init__(
        self,
        disk: SealingDisk,
        material,
        load: TipLoad = TipLoad(),
        *,
        size: float | None = None,
        refine: int = 2,
        formulation: str | None = None,
    ):
        from pigfem.fem.solid import Traction

        if not isinstance(disk, SealingDisk):
            raise InputError("disk must be a SealingDisk")
        if not isinstance(load, TipLoad):
            raise InputError("load must be a TipLoad (pipe contact: pigfem.fem.disk.pipe)")
        self.load = load
        rs, t, mu = disk.rs, disk.t, load.mu
        z_front = 0.5 * t
        if load.patch == "rim":

            def traction(x):
                one = np.ones_like(x[R])
                return np.stack([-one, -mu * one])
        else:
            width = load.corner_fraction * t

            def traction(x):
                # a ramp rising to the corner: continuous, so quadrature stays accurate
                # where the patch ends inside a facet, and no point load at the corner
                w = np.clip((x[Z] - (z_front - width)) / width, 0.0, None)
                return np.stack([-w, -mu * w])

        self._build(disk, material, size, refine, formulation, [Traction("rim", traction)])
        p = self.problem
        # per-radian radial force of the unit load pattern (the traction integral)
        f1, _ = p.external(np.zeros(p.ndofs), 1.0, tangent=False)
        self._split = p.ubasis.split_indices()
        self._fr_unit = -float(f1[self._split[0]].sum())
        fz_unit = -float(f1[self._split[1]].sum())
        if not self._fr_unit > 0 or abs(fz_unit - mu * self._fr_unit) > 1e-9 * self._fr_unit:
            raise InputError("rim load pattern is not (-1, -mu): check the rim boundary")
        # the rim centre (the thesis's load point) moves inward monotonically with the load;
        # the front corner first moves outward as the rim rotates, so it cannot be driven.
        # The P2 DOF (vertex or edge midpoint) nearest the rim centre: meshes need not have
        # a vertex at z = 0
        loc = self._scalar.doflocs
        near = int(np.argmin((loc[R] - rs) ** 2 + loc[Z] ** 2))
        if abs(loc[R, near] - rs) > 1e-9 * rs or abs(loc[Z, near]) > 0.25 * t:
            raise InputError("no rim DOF near the rim centre to drive (mesh too coarse?)")
        self.control_dof = int(self._split[0][near])

    def _point(self, sol, steps: int, iterations: int, measure: str = "outermost"):
        kin = self.rim_kinematics(sol.x)
        r_max = kin["outermost_radius"]
        r_pipe = r_max if measure == "outermost" else kin["load_point_radius"]
        tracked = r_max - kin["front_corner_radius"] <= _OUTERMOST_RTOL * self.disk.rs
        fcirc = sol.load_factor * self._fr_unit
        return self.make_point(sol.x, fcirc, r_pipe, tracked, iterations, steps)

    # ------------------------------------------------------------------ solves
    def sweep(
        self,
        oversizes_pct,
        *,
        measure: str = "outermost",
        partial: bool = False,
        keep_states: bool = False,
        progress=None,
        options=None,
    ) -> DiskSweep:
        """Fcirc and the rim kinematics at given oversizes.

        Parameters
        ----------
        oversizes_pct : sequence of float
            Increasing oversizes [%] (> 0).
        measure : {"outermost", "load_point"}
            Where the oversize is measured: at the outermost point of the deformed rim (where
            the pipe touches; default) or at the rim face centre (the thesis's load point,
            ``delta = dr / (rs - dr)``).
        keep_states : bool
            Keep the full DOF vector of every point (for renders and shapes).
        partial : bool
            Return the points converged so far (with ``failure`` set) instead of raising.
        progress : callable, optional
            Called as ``progress(i, point)`` after each point.
        options : pigfem.fem.newton.NewtonOptions, optional
            Newton settings (``verbose=True`` prints residual norms).

        Raises
        ------
        ConvergenceError
            Naming the last converged oversize; also when the outermost point cannot reach
            the pipe (small-strain kinematics: the rotating rim corner moves outward).
        """
        from pigfem.fem.newton import NewtonOptions

        if measure not in ("outermost", "load_point"):
            raise InputError(f"measure must be 'outermost' or 'load_point', got {measure!r}")
        targets, r_pipes = self._targets(oversizes_pct)
        opts = options or NewtonOptions()
        t0 = time.perf_counter()
        d = self.disk
        sol, done, points, states = None, 0.0, [], []
        self._slope = 0.5  # d r_max / d u_centre, updated by secant steps
        for i, target in enumerate(targets):
            r_pipe = float(r_pipes[i])
            try:
                if measure == "load_point":
                    sol, n_steps, n_iter = self._drive(sol, -(d.rs - r_pipe), opts)
                else:
                    sol, n_steps, n_iter = self._drive_outermost(sol, r_pipe, target, done, opts)
            except ConvergenceError as exc:
                err = ConvergenceError(
                    f"disk sweep failed on the way to {target:g} % oversize: {exc.reason}",
                    last_converged=done,
                    history=exc.history,
                )
                if not partial:
                    raise err from None
                return DiskSweep(
                    tuple(points), self.dofs, time.perf_counter() - t0, tuple(states), str(err)
                )
            pt = self._point(sol, n_steps, n_iter, measure)
            points.append(pt)
            if keep_states:
                states.append(sol.x.copy())
            done = float(target)
            if progress is not None:
                progress(i, pt)
        return DiskSweep(tuple(points), self.dofs, time.perf_counter() - t0, tuple(states))

    def _drive(self, start, goal, opts, initial: float = 0.25):
        from pigfem.fem.newton import StepOptions

        sol = self.problem.solve_controlled(
            self.control_dof,
            goal,
            start=start,
            options=opts,
            steps=StepOptions(initial=initial, maximum=max(0.5, initial), minimum=1.0 / 512.0),
        )
        return sol, len(sol.path.steps), sol.iterations

    def _drive_outermost(self, sol, r_pipe, target, done, opts):
        """Drive the rim centre until the outermost point sits on the pipe (secant)."""
        d = self.disk
        if sol is None:
            goal = -(d.rs - r_pipe)
        else:
            goal = (
                float(sol.x[self.control_dof])
                - (self.outermost_radius(sol.x) - r_pipe) / self._slope
            )
        sol, n_steps, n_iter = self._drive(sol, goal, opts)
        prev, wrong_way = None, 0
        for _ in range(_MAX_OVERSIZE_CORRECTIONS):
            u_c = float(sol.x[self.control_dof])
            miss = self.outermost_radius(sol.x) - r_pipe
            if abs(miss) <= _OUTERMOST_RTOL * d.rs:
                return sol, n_steps, n_iter
            if prev is not None and u_c != prev[0]:
                s_new = (miss - prev[1]) / (u_c - prev[0])
                if s_new > 0:
                    self._slope = s_new
                else:
                    wrong_way += 1
                    if wrong_way >= 2:
                        raise ConvergenceError(
                            "the outermost rim point moves outward as the rim is pushed in "
                            "(with small-strain kinematics the rotating corner never comes "
                            "back); measure the oversize at the load point instead",
                            last_converged=done,
                        )
            prev = (u_c, miss)
            # a correction is a short move from a converged state: one step usually does
            sol, k, it = self._drive(sol, u_c - miss / self._slope, opts, initial=1.0)
            n_steps, n_iter = n_steps + k, n_iter + it
        raise ConvergenceError(
            f"outermost rim point did not settle on the pipe radius at {target:g} % oversize",
            last_converged=done,
        )


def _scalar_element():
    from skfem import ElementTriP2

    return ElementTriP2()
