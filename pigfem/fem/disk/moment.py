"""The clamped sealing disk under a pure rim moment (the thesis's moment-only check, Ch. 3.2.2).

The disk of :class:`pigfem.fem.disk.base.DiskFEM` (faces between ``ri`` and ``rp`` fixed
axially only) carries on its rim face a radial traction linear in ``z``, ``t_r = q z / (t/2)``:
zero net force, a bending couple that puts the front (+z) face in tension, so the rim bends
back toward -z as under the wall load, without the radial compression the wall adds. The
traction is dead (fixed direction, per reference area), so its couple on the deformed rim is
evaluated from the deformed positions of the loaded nodes: that is the moment the disk resists.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from pigfem.core.axisym import R, Z
from pigfem.core.errors import InputError
from pigfem.core.sealing_disk import SealingDisk
from pigfem.fem.disk.base import DiskFEM

__all__ = ["MomentModel", "MomentPoint", "MomentSweep"]

#: the unit pattern must have zero net radial force to this fraction of its absolute sum
#: (P2 quadrature of an odd linear function: round-off)
_NET_FORCE_RTOL = 1e-10


@dataclass(frozen=True)
class MomentPoint:
    """One converged pure-moment state (per radian of circumference).

    ``moment_ref`` [N m/rad] is the couple of the traction on the undeformed rim (the load
    factor times the unit couple), ``moment`` the couple on the deformed rim (what the disk
    carries); ``beta`` [rad] the rim face rotation (positive bending back), ``beta_tangent``
    the end slope of the deformed mid-surface, ``rim_dr`` / ``rim_dz`` [m] the inward and
    axial displacement of the rim face centre.
    """

    moment_ref: float
    moment: float
    beta: float
    beta_tangent: float
    rim_dr: float
    rim_dz: float
    newton_iterations: int

    def row(self) -> dict:
        return {k: (v if isinstance(v, int) else float(v)) for k, v in self.__dict__.items()}


@dataclass(frozen=True)
class MomentSweep:
    """Pure-moment states at increasing load (with the full DOF vectors)."""

    points: tuple[MomentPoint, ...]
    dofs: int
    runtime_s: float
    states: tuple[np.ndarray, ...] = ()

    def column(self, name: str) -> np.ndarray:
        return np.array([getattr(p, name) for p in self.points], dtype=float)


class MomentModel(DiskFEM):
    """The clamped disk loaded by a pure couple on its rim face (P2, Taylor-Hood for nu > 0.45).

    Parameters
    ----------
    disk : SealingDisk
        Geometry.
    material : pigfem.core.materials object
        Disk material [Pa].
    size : float, optional
        Element size [m] (default ``t / 3``, as :class:`~pigfem.fem.disk.tip.DiskModel`).
    refine : int
        Refinement levels at the rim and spacer edge.
    formulation : {"displacement", "mixed"}, optional
        Default: mixed u/p when ``nu > 0.45``.

    Notes
    -----
    Unit pattern (load factor 1): :math:`t_r = z / (t/2)` [Pa] on the rim ``r = r_s``; per
    radian its couple is

    .. math:: M_1 = r_s \\int_{-t/2}^{t/2} \\frac{2 z}{t} z \\, dz = \\frac{r_s t^2}{6}

    and on the deformed rim :math:`M = \\lambda \\sum_i f_{1,r,i} (Z_i + u_{z,i})`, exact for
    the P2 interpolation of the face because the traction has no net force.

    Examples
    --------
    A small couple: the rim rotation [rad] is close to Kirchhoff's annular plate
    (:func:`pigfem.analytical.plate.plate_rotation`), a little softer (transverse shear):

    >>> from pigfem.analytical.plate import plate_rotation
    >>> from pigfem.core import LinearElastic, get_disk
    >>> from pigfem.fem.disk import MomentModel
    >>> disk = get_disk("bh-53")
    >>> model = MomentModel(disk, LinearElastic(12.25e6, 0.45), size=0.015)
    >>> point = model.solve([1e-3 * 12.25e6 * model.unit_moment]).points[0]
    >>> 1.0 < point.beta / plate_rotation(disk, point.moment, 12.25e6, 0.45) < 1.2
    True
    """

    def __init__(
        self,
        disk: SealingDisk,
        material,
        *,
        size: float | None = None,
        refine: int = 2,
        formulation: str | None = None,
    ):
        from pigfem.fem.solid import Traction

        if not isinstance(disk, SealingDisk):
            raise InputError("disk must be a SealingDisk")
        half = 0.5 * disk.t

        def traction(x):
            return np.stack([x[Z] / half, 0.0 * x[Z]])

        self._build(disk, material, size, refine, formulation, [Traction("rim", traction)])
        p = self.problem
        f1, _ = p.external(np.zeros(p.ndofs), 1.0, tangent=False)
        split = p.ubasis.split_indices()
        self._split = split
        fr = f1[split[0]]
        self._loaded = np.flatnonzero(fr)
        self._f_r = fr[self._loaded]
        zr = p.ubasis.doflocs[Z][split[0]]
        self._z_loaded = zr[self._loaded]
        self.net_force = float(self._f_r.sum())
        self.unit_moment = float(self._f_r @ self._z_loaded)
        if abs(self.net_force) > _NET_FORCE_RTOL * np.abs(self._f_r).sum():
            raise InputError("rim moment pattern has a net force: check the rim boundary")

    def moment(self, x, load_factor: float) -> float:
        """Couple of the applied traction on the deformed rim [N m/rad]."""
        uz = x[self._split[1]][self._loaded]
        return float(load_factor * (self._f_r @ (self._z_loaded + uz)))

    def _point(self, sol) -> MomentPoint:
        d, x = self.disk, sol.x
        ur, uz = self.rim_probe(x)
        v_r, v_z = ur[2] - ur[0], d.t + uz[2] - uz[0]
        mid = self.midsurface(x, 81)
        tangent = mid[:, -1] - mid[:, -2]
        return MomentPoint(
            moment_ref=sol.load_factor * self.unit_moment,
            moment=self.moment(x, sol.load_factor),
            beta=float(np.arctan2(v_r, v_z)),
            beta_tangent=float(np.arctan2(-tangent[Z], tangent[R])),
            rim_dr=-float(ur[1]),
            rim_dz=float(uz[1]),
            newton_iterations=sol.iterations,
        )

    def solve(self, moments_ref, *, keep_states: bool = False, options=None) -> MomentSweep:
        """Load control through increasing reference couples.

        Parameters
        ----------
        moments_ref : sequence of float
            Couples of the traction on the undeformed rim [N m/rad], > 0, increasing.
        keep_states : bool
            Keep the full DOF vector of every point.
        options : pigfem.fem.newton.NewtonOptions, optional
            Newton settings.

        Raises
        ------
        InputError
            Bad load list.
        ConvergenceError
            With the last converged load factor.
        """
        from pigfem.fem.newton import DEFAULT_OPTIONS

        m = np.asarray(moments_ref, dtype=float)
        if m.ndim != 1 or m.size == 0 or np.any(~np.isfinite(m)):
            raise InputError("moments must be a non-empty list of finite numbers")
        if np.any(m <= 0) or np.any(np.diff(m) <= 0):
            raise InputError("moments must be > 0 and strictly increasing")
        t0 = time.perf_counter()
        sol, points, states = None, [], []
        for target in m / self.unit_moment:
            sol = self.problem.solve(float(target), start=sol, options=options or DEFAULT_OPTIONS)
            points.append(self._point(sol))
            if keep_states:
                states.append(sol.x.copy())
        return MomentSweep(tuple(points), self.dofs, time.perf_counter() - t0, tuple(states))
