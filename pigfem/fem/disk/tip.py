"""The thesis's sealing disk FEM (Ch. 3.2): the clamped disk under a frictional rim load.

The clamp and the mesh are those of :class:`pigfem.fem.disk.base.DiskFEM`. The pig travels in
+z, so the wall pushes the rim inward (-r) and friction pulls it back (-z): the load is a
radial ring load ``Fcirc`` [N/rad] and an axial one ``mu Fcirc``, introduced as a dead traction
spread over the rim face (uniformly, or over the part of the face next to the front corner that
touches the pipe), which avoids the point singularity the thesis met with point loads. The rim
centre (the thesis's load point) is driven inward under displacement control, so the load
factor is an unknown and limit points (the 76 % disk) are passed. The oversize is measured
where the disk meets the pipe: the outermost point of the deformed rim, which every step
checks.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pigfem.core.axisym import R, Z
from pigfem.core.errors import ConvergenceError, InputError
from pigfem.core.sealing_disk import SealingDisk
from pigfem.fem.disk.base import DiskFEM, DiskSweep

__all__ = ["DiskModel", "TipLoad"]

#: the outermost point must coincide with the pipe radius to this fraction of rs: far below
#: the thesis's oversize resolution (0.1 %) and far above round-off
_OUTERMOST_RTOL = 1e-7
_MAX_OVERSIZE_CORRECTIONS = 12
#: first step of a drive, as a fraction of the move: the whole move, halved on failure (with
#: the secant of two converged targets as predictor, or the tangent step from one state)
_FIRST_STEP = 1.0
#: smallest step of a drive before it gives up, as a fraction of the move
_MIN_STEP = 1.0 / 512.0
#: the outermost point is driven directly once it moves inward at least this fast with the
#: rim centre (d r_max / d u_centre); below, it is near the turn from its first outward
#: motion, where its displacement is a poor control parameter
_HANDOVER_SLOPE = 0.1
#: Newton tolerances of the rim-centre drives that only lead the first target towards the
#: hand-over (their state is never a result): a residual of 1 % of the load's scale moves
#: the outermost point by about 1 % of the move, well inside the error of the secant
#: estimate the state serves, and saves the last, quadratic iterations
_LEAD_RTOL, _LEAD_ETOL = 1e-2, 1e-4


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
        from pigfem.core.inputs import check_mu

        check_mu(self.mu)  # the one physical range of every front end
        if self.patch not in ("rim", "corner"):
            raise InputError(f"patch must be 'rim' or 'corner', got {self.patch!r}")
        if not 0 < self.corner_fraction <= 1:
            raise InputError("corner_fraction must lie in (0, 1]")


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

    Notes
    -----
    Total Lagrangian, axisymmetric, per radian: the rim reaction of the unit load pattern
    times the load factor is Fcirc, and (thesis Eq. 3.1-3.4)

    .. math:: F_{wall} = F_{circ} / r_{pipe}, \\quad F_{friction} = \\mu F_{wall},
              \\quad F_{axial} = 2 \\pi \\mu F_{circ}

    Examples
    --------
    The Baker Hughes disk at 1 % oversize on a coarse mesh (one element through the
    thickness away from the refined rim and spacer edge):

    >>> from pigfem.core import Hencky, get_disk
    >>> from pigfem.fem.disk import DiskModel, TipLoad
    >>> model = DiskModel(get_disk("bh-53"), Hencky(12.25e6, 0.45), TipLoad(0.3), size=0.015)
    >>> point = model.sweep([1.0]).points[0]
    >>> f"{point.oversize_pct:.3f} %, Fcirc {point.fcirc:.3g} N/rad"
    '1.000 %, Fcirc 220 N/rad'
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
        d = self.disk
        converged = []  # the last two converged targets: the predictor's secant
        self._slope = 0.5  # d r_max / d u_centre of the secant fallback

        def advance(i, target, done):
            r_pipe = float(r_pipes[i])
            if measure == "load_point":
                sol, n_steps, n_iter = self._drive(
                    self.control_dof, -(d.rs - r_pipe), converged, opts
                )
            else:
                sol, n_steps, n_iter = self._drive_outermost(converged, r_pipe, target, done, opts)
            converged.append(sol)
            del converged[:-2]
            return sol.x, self._point(sol, n_steps, n_iter, measure)

        return self._sweep_loop(
            targets,
            advance,
            lambda i, target: f"disk sweep failed on the way to {target:g} % oversize",
            partial=partial,
            keep_states=keep_states,
            progress=progress,
        )

    def _drive(self, dof, goal, converged, opts, lead: bool = False):
        """Drive ``dof`` to ``goal`` [m] from the last converged state (unloaded if none).

        The whole move is tried in one step (halved on failure), predicted along the secant
        of two converged states or, from one, by the tangent step of the bordered Newton.
        With ``lead`` the Newton tolerances are those of a state that only leads towards
        the target (``_LEAD_RTOL``).
        """
        from dataclasses import replace

        from pigfem.fem.newton import StepOptions

        if lead:
            loose = {"rtol": max(opts.rtol, _LEAD_RTOL), "etol": max(opts.etol, _LEAD_ETOL)}
            # at least one iteration: the moved constraint alone may lie below the loose rtol
            opts = replace(opts, **loose, min_iterations=max(opts.min_iterations, 1))
        start = converged[-1] if converged else None
        sol = self.problem.solve_controlled(
            dof,
            goal,
            start=start,
            history=converged[:-1],
            options=opts,
            steps=StepOptions(initial=_FIRST_STEP, maximum=1.0, minimum=_MIN_STEP),
        )
        return sol, len(sol.path.steps), sol.iterations

    def _handover_slope(self, converged) -> float:
        """``d r_max / d u_centre`` [-] between the last two converged states."""
        a, b = converged[-2].x, converged[-1].x
        du = float(b[self.control_dof] - a[self.control_dof])
        if du == 0.0:
            return 0.0
        return (self.outermost_radius(b) - self.outermost_radius(a)) / du

    def _outermost_dof(self, x) -> tuple[int, float]:
        """Full DOF index of the radial displacement of the outermost point and its
        reference radius [m]."""
        ur, _ = self.components(x)
        j = int(np.argmax(self._doflocs_r + ur))
        return int(self._split[0][j]), float(self._doflocs_r[j])

    def _drive_outermost(self, converged, r_pipe, target, done, opts):
        """Bring the outermost point of the rim onto the pipe radius ``r_pipe`` [m].

        The point that touches the pipe is driven directly (its radial displacement is the
        controlled unknown, the load factor free), from the last converged target along the
        secant of the last two. From the unloaded disk the front corner first moves outward
        as the rim rotates, so the first target is approached with the rim centre and then
        handed over. Where the outermost point moves to another node, or the driven point
        would move against the rim, the secant correction on the rim centre takes over.
        """
        d = self.disk
        if not converged:
            # the corner moves outward first: these rim-centre states only lead the way
            sol, steps, its = self._drive(self.control_dof, -(d.rs - r_pipe), (), opts, True)
            sol, k, it = self._drive_outermost_secant(sol, r_pipe, target, done, opts, True)
            return sol, steps + k, its + it
        sol = converged[-1]
        if len(converged) < 2 or self._handover_slope(converged) < _HANDOVER_SLOPE:
            # near the start the driven corner turns from outward to inward: a poor control
            return self._drive_outermost_secant(sol, r_pipe, target, done, opts)
        new, steps, its, ok = self._drive_direct(converged, r_pipe, opts)
        if ok:
            return new, steps, its
        # another node is outermost now: correct from this nearby state (if it is one)
        sol, k, it = self._drive_outermost_secant(new or sol, r_pipe, target, done, opts)
        return sol, steps + k, its + it

    def _drive_direct(self, path, r_pipe, opts):
        """Drive the outermost point of the last state of ``path`` onto ``r_pipe`` [m],
        predicted along the secant of ``path`` (its tangent from one state).

        Returns ``(state, steps, iterations, done)``: ``done`` when the driven point is still
        the outermost one and the rim centre moved with it (inward, or back outward where
        the point had overshot the pipe); otherwise ``state`` is the converged state nearby
        (the rim centre moved with the point) or ``None``.
        """
        x0 = path[-1].x
        u_c0 = float(x0[self.control_dof])
        dof, r_ref = self._outermost_dof(x0)
        try:
            new, k, it = self._drive(dof, r_pipe - r_ref, path, opts)
        except ConvergenceError:
            return None, 0, 0, False
        # the rim centre follows the driven point on the branch the sweep is on
        along = (float(new.x[self.control_dof]) - u_c0) * (r_pipe - r_ref - float(x0[dof]))
        if along >= 0.0 and self._outermost_dof(new.x)[0] == dof:
            return new, k, it, True
        return (new if along >= 0.0 else None), k, it, False

    def _drive_outermost_secant(self, sol, r_pipe, target, done, opts, lead=False):
        """Drive the rim centre until the outermost point sits on the pipe (secant).

        With ``lead`` (first target) the moves before the hand-over to the outermost point
        only lead towards it: their states are converged to the lead tolerances and, should
        one already lie on the pipe, polished to the full ones.
        """
        d = self.disk
        goal = (
            float(sol.x[self.control_dof]) - (self.outermost_radius(sol.x) - r_pipe) / self._slope
        )
        # the corrections move the rim centre back and forth along one path: each starts on
        # the secant of the last two states of that path, a free predictor
        path = [sol]
        sol, n_steps, n_iter = self._drive(self.control_dof, goal, path, opts, lead)
        path = [path[-1], sol]
        prev, wrong_way, direct = None, 0, True
        for _ in range(_MAX_OVERSIZE_CORRECTIONS):
            u_c = float(sol.x[self.control_dof])
            miss = self.outermost_radius(sol.x) - r_pipe
            if abs(miss) <= _OUTERMOST_RTOL * d.rs:
                if not lead:
                    return sol, n_steps, n_iter
                # a leading state on the pipe: converge it fully where it is, then re-check
                lead = False
                sol, k, it = self._drive(self.control_dof, u_c, [sol], opts)
                n_steps, n_iter = n_steps + k, n_iter + it
                continue
            if direct and self._handover_slope(path) >= _HANDOVER_SLOPE:
                # the corner has turned inward: drive it onto the pipe itself, from this
                # state's tangent (the secant of the corner's values along the rim-centre
                # path is a poor predictor so close to the turn)
                direct = lead = False
                new, k, it, ok = self._drive_direct([sol], r_pipe, opts)
                n_steps, n_iter = n_steps + k, n_iter + it
                if ok:
                    return new, n_steps, n_iter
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
            sol, k, it = self._drive(self.control_dof, u_c - miss / self._slope, path, opts, lead)
            path = [path[-1], sol]
            n_steps, n_iter = n_steps + k, n_iter + it
        raise ConvergenceError(
            f"outermost rim point did not settle on the pipe radius at {target:g} % oversize",
            last_converged=done,
        )
