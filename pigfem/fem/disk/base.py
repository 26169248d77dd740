"""What the sealing disk models share: the clamped, meshed cross-section, its rim geometry,
the converged states and the one oversize sweep loop.

The disk cross-section ``ri <= r <= rs``, ``-t/2 <= z <= t/2`` is clamped between the spacer
disks: the faces between ``ri`` and ``rp`` are fixed axially only (free radially, as in the
thesis, Ch. 3.2). P2 triangles, Taylor-Hood u/p when ``nu > 0.45``. The models built on this
base differ only in their load: the thesis's rim load (:mod:`pigfem.fem.disk.tip`), the
rigid pipe wall (:mod:`pigfem.fem.disk.pipe`) and a pure rim moment
(:mod:`pigfem.fem.disk.moment`).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from pigfem.core.axisym import R, Z
from pigfem.core.errors import ConvergenceError, InputError
from pigfem.core.sealing_disk import SealingDisk

__all__ = ["DiskFEM", "DiskPoint", "DiskSweep", "element_size"]


def element_size(disk: SealingDisk, size: float | None = None) -> float:
    """Element size away from the rim and the spacer edge [m]: ``size``, or ``t / 3``."""
    return float(size) if size is not None else disk.t / 3.0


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
        self.size = element_size(disk, size)
        self.refine = int(refine)
        # a rounded edge is meshed curved: its P2 mid-edge nodes on the circle
        order = 2 if disk.edge_radius > 0 else 1
        self.mesh_result = disk_mesh(disk, size=self.size, refine=refine, order=order)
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
        rs = disk.rs
        # the rim face ends at the corners, or where a chamfer cuts the front corner off
        rim_nodes = mesh.facets[:, mesh.boundaries["rim"]].ravel()
        z_rim = mesh.p[Z, rim_nodes]
        z_lo, z_hi = float(z_rim.min()), float(z_rim.max())
        self._rim_span = z_hi - z_lo
        self._probe = self._probes(np.array([[rs, rs, rs], [z_lo, 0.5 * (z_lo + z_hi), z_hi]]))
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
            "rim_rotation": float(np.arctan2(ur[2] - ur[0], self._rim_span + uz[2] - uz[0])),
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

    def _probes(self, pts):
        """Interpolation matrix of the scalar P2 field at points (2, n) [m].

        skfem finds no elements on a curved ``MeshTri2``; the points probed (the straight
        rim face, the mid-surface) lie where its map and that of its straight mesh agree
        (:func:`pigfem.mesh.data.straight_mesh`), so the straight mesh finds them.
        """
        from skfem import Basis

        from pigfem.mesh.data import straight_mesh

        mesh = self.problem.mesh
        straight = straight_mesh(mesh)
        if straight is mesh:
            return self._scalar.probes(pts)
        return Basis(straight, _scalar_element()).probes(pts)

    def vertex_displacement(self, x) -> np.ndarray:
        """Displacement (2, n_vertices) [m] at the mesh vertices."""
        from pigfem.fem.fields import vertex_displacement

        return vertex_displacement(self.problem, x)

    def midsurface(self, x, n: int = 41) -> np.ndarray:
        """Deformed mid-surface (z = 0 in the reference) from rp to rs, shape (2, n) [m]."""
        d = self.disk
        pts = np.vstack([np.linspace(d.rp, d.rs, n), np.zeros(n)])
        probe = self._probes(pts)
        ur, uz = self.components(x)
        return pts + np.vstack([probe @ ur, probe @ uz])

    # ------------------------------------------------------------------ the sweep loop
    def _sweep_loop(
        self,
        targets,
        advance: Callable[[int, float, float], tuple[np.ndarray, DiskPoint]],
        failed: Callable[[int, float], str],
        *,
        partial: bool,
        keep_states: bool,
        progress=None,
    ) -> DiskSweep:
        """Run ``advance(i, target, done) -> (state, point)`` over the target oversizes.

        A ``ConvergenceError`` becomes one naming ``failed(i, target)`` and the last converged
        oversize; with ``partial`` the points so far are returned with ``failure`` set.
        """
        t0 = time.perf_counter()
        done, points, states = 0.0, [], []
        for i, target in enumerate(targets):
            try:
                x, pt = advance(i, float(target), done)
            except ConvergenceError as exc:
                err = ConvergenceError(
                    f"{failed(i, float(target))}: {exc.reason}",
                    last_converged=done,
                    history=exc.history,
                )
                if not partial:
                    raise err from None
                return DiskSweep(
                    tuple(points), self.dofs, time.perf_counter() - t0, tuple(states), str(err)
                )
            points.append(pt)
            if keep_states:
                states.append(x.copy())
            done = float(target)
            if progress is not None:
                progress(i, pt)
        return DiskSweep(tuple(points), self.dofs, time.perf_counter() - t0, tuple(states))


def _scalar_element():
    from skfem import ElementTriP2

    return ElementTriP2()
