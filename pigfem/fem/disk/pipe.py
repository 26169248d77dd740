"""The sealing disk pressed into a rigid pipe wall with Coulomb friction (axisymmetric).

Instead of the thesis's point load at the rim, the pipe wall is a rigid cylinder
(:class:`~pigfem.fem.contact.RigidCylinder`) whose radius is stepped from ``rs`` down to the
pipe radius of each oversize, so the oversize is imposed exactly. The disk is clamped
axially between ``ri`` and ``rp`` on both faces (as in :class:`~pigfem.fem.disk.tip.DiskModel`).
The pig travels in +z, so the disk slides forward along the wall and full-slip friction
``mu p`` acts backward (-z) on it. Without friction (``mu = 0``) nothing is eccentric: the
pipe compresses the flat rim uniformly (hoop compression, the disk stays flat) until that
state buckles, and the path then jumps to a bent state. ``Fcirc`` is the integrated
contact pressure per radian, ``Fwall = Fcirc / r`` with ``r`` the pipe radius.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pigfem.core.errors import InputError
from pigfem.core.sealing_disk import SealingDisk
from pigfem.fem.disk.base import DiskFEM, DiskPoint, DiskSweep

__all__ = ["PipeContact", "PipeContactModel"]

#: the faces that may touch the wall: the rim, its chamfer or rounded edge and the front
#: face (when the rim rotates far, the front face turns towards the wall)
CONTACT_GROUPS = ("rim", "chamfer", "edge", "face_front")


@dataclass(frozen=True)
class PipeContact:
    """Load record: the disk pushed into a rigid pipe, Coulomb friction ``mu`` [-]."""

    mu: float = 0.3

    def __post_init__(self):
        from pigfem.core.inputs import check_mu

        check_mu(self.mu)  # the one physical range of every front end


class PipeContactModel(DiskFEM):
    """The disk FEM with the pipe wall as a rigid obstacle.

    Parameters
    ----------
    disk : SealingDisk
        Geometry (the chamfer or the rounded edge is meshed when > 0).
    material : pigfem.core.materials object
        Disk material (``Hencky`` or ``MooneyRivlin`` for large rotations).
    load : PipeContact
        Friction coefficient.
    size : float, optional
        Element size [m] (default ``t / 3``), refined by ``refine`` levels at the rim and
        the spacer edge.
    refine : int
        Refinement levels of the gmsh size field.
    formulation : {"displacement", "mixed"}, optional
        Default: mixed u/p when ``nu > 0.45``, else displacement (as DiskModel).
    penalty : float, optional
        Contact penalty [Pa/m] (default of :class:`~pigfem.fem.contact.RigidContact`).
    Notes
    -----
    Per radian: :math:`F_{circ} = \\sum_a p_a W_a` with the lumped weights
    :math:`W_a = \\int N_a r\\, dS`, :math:`F_{wall} = F_{circ} / r_{pipe}`,
    :math:`F_{friction} = \\mu F_{wall}`, :math:`F_{axial} = 2 \\pi \\mu F_{circ}`
    (thesis Eq. 3.1-3.4).

    Examples
    --------
    >>> from pigfem.core import Hencky, get_disk
    >>> from pigfem.fem.disk import PipeContact, PipeContactModel
    >>> disk, material = get_disk("bh-53"), Hencky(12.25e6, 0.45)
    >>> model = PipeContactModel(disk, material, PipeContact(0.3), size=0.015)
    >>> f"Fcirc {model.sweep([1.0]).points[0].fcirc:.3g} N/rad"
    'Fcirc 222 N/rad'
    """

    def __init__(
        self,
        disk: SealingDisk,
        material,
        load: PipeContact = PipeContact(),
        *,
        size: float | None = None,
        refine: int = 2,
        formulation: str | None = None,
        penalty: float | None = None,
    ):
        from pigfem.fem.contact import RigidContact, RigidCylinder

        if not isinstance(load, PipeContact):
            raise InputError("load must be a PipeContact")
        self.load = load
        self._build(disk, material, size, refine, formulation)
        mesh = self.mesh_result.mesh
        facets = np.concatenate(
            [mesh.boundaries[g] for g in CONTACT_GROUPS if g in mesh.boundaries]
        )
        self.contact = RigidContact(
            self.problem,
            facets,
            RigidCylinder(disk.rs),
            mu=load.mu,
            slip=(0.0, -1.0),
            penalty=penalty,
        )

    def contact_state(self, x, pipe_radius: float):
        """:class:`~pigfem.fem.contact.ContactState` at a pipe radius [m] (z along the wall)."""
        from pigfem.fem.contact import RigidCylinder

        self.contact.obstacle = RigidCylinder(float(pipe_radius))
        return self.contact.state(x, 1.0)

    def _point(self, x, r_pipe, steps, iterations) -> DiskPoint:
        st = self.contact_state(x, r_pipe)
        tracked = st.penetration <= 1e-3 * self.contact.h
        return self.make_point(x, st.normal_force, r_pipe, tracked, iterations, steps)

    def sweep(
        self,
        oversizes_pct,
        *,
        keep_states: bool = False,
        partial: bool = False,
        options=None,
        progress=None,
    ) -> DiskSweep:
        """Fcirc and rim kinematics at increasing oversizes [%] (pipe radius stepped down).

        Parameters
        ----------
        oversizes_pct : sequence of float
            Strictly increasing oversizes [%], > 0.
        keep_states : bool
            Keep the full DOF vector of every point.
        partial : bool
            Return the points converged so far (``failure`` set) instead of raising.
        options : pigfem.fem.newton.NewtonOptions, optional
            Newton settings.
        progress : callable, optional
            Called as ``progress(i, point)`` after each point.

        Raises
        ------
        ConvergenceError
            Naming the last converged oversize [%].
        """
        from pigfem.fem.contact import RigidCylinder, solve_contact
        from pigfem.fem.newton import StepOptions
        from pigfem.fem.solid import SolidSolution

        targets, radii = self._targets(oversizes_pct)
        self.contact.multiplier = np.zeros_like(self.contact.multiplier)
        state = {"x": np.zeros(self.problem.ndofs), "r_old": self.disk.rs, "started": False}
        steps = StepOptions(initial=0.5, maximum=1.0, minimum=1.0 / 1024.0)

        def advance(i, target, done):
            r_pipe = float(radii[i])
            self.contact.obstacle = RigidCylinder(r_pipe, start=float(state["r_old"]))
            start = SolidSolution(state["x"], 0.0, None) if state["started"] else None
            sol, _ = solve_contact(
                self.problem, [self.contact], 1.0, start=start, options=options, steps=steps
            )
            state.update(x=sol.x, r_old=r_pipe, started=True)
            return sol.x, self._point(sol.x, r_pipe, len(sol.path.steps), sol.iterations)

        def failed(i, target):
            return (
                f"pipe contact sweep failed on the way to {target:g} % oversize "
                f"(pipe radius {float(radii[i]):.6g} m)"
            )

        return self._sweep_loop(
            targets,
            advance,
            failed,
            partial=partial,
            keep_states=keep_states,
            progress=progress,
        )
