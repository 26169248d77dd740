"""The lubricated sealing disk in the pipe: the FE disk sliding on a lubricant film.

The disk state is that of :class:`~pigfem.fem.disk.pipe.PipeContactModel` (the rigid pipe
closed on the clamped disk, Coulomb friction ``mu_dry``): its converged dry state is the
start. The dry contact is then replaced by the lubricated contact of
:class:`~pigfem.fem.lubricated.contact.LubricatedContact` on the rim, its chamfer and the
front face next to the front corner (the film grid follows that boundary path), and the
speed is continued from nearly dry (``1e-4`` m/s) to the targets. The pig travels in
``+z``, so in the disk's frame the wall moves in ``-z``: lubricant is dragged in at the
front, the pressure drop ``dp`` acts at the back end of the film.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace

import numpy as np

from pigfem.core.errors import GeometryError, InputError
from pigfem.core.sealing_disk import SealingDisk
from pigfem.fem.disk.base import DiskFEM, element_size

__all__ = ["DiskEHL", "LadderRung", "LubricatedDisk", "mesh_ladder", "refined_disk"]

#: the continuation starts nearly dry: the film carries a negligible share at this speed
START_SPEED = 1e-4
#: rim refinement of the default mesh, where the dry contact of a refined rim is solved
START_REFINE = 2
#: front-face band beside the front corner included in the film [fraction of t]: the
#: lubricant enters there, and the gap beyond has grown to millimetres
FRONT_BAND = 0.3


@dataclass(frozen=True)
class DiskEHL:
    """One converged speed of the lubricated disk (SI units, per metre of circumference).

    ``fcirc`` [N/rad] is the wall-normal film plus asperity force, ``fwall = fcirc / r``,
    ``ffriction`` the friction force opposing the pig [N/m], ``mu = ffriction / fwall``;
    ``contact_length`` the length along the wall where the mean planes touch (asperity
    pressure above its value at zero gap) [m]; ``z``, ``h``, ``p`` the film profiles.
    """

    speed: float
    fcirc: float
    fwall: float
    ffriction: float
    mu: float
    h_min: float
    h_central: float
    fluid_share: float
    contact_length: float
    iterations: int
    runtime_s: float
    dofs: int
    z: np.ndarray = field(repr=False)
    h: np.ndarray = field(repr=False)
    p: np.ndarray = field(repr=False)

    @property
    def load(self) -> float:
        """The wall force [N/m] (the key ``load`` of the cylinder's records)."""
        return self.fwall

    def summary(self) -> dict:
        keys = (
            "speed",
            "fcirc",
            "fwall",
            "ffriction",
            "mu",
            "h_min",
            "h_central",
            "fluid_share",
            "contact_length",
        )
        out = {k: float(getattr(self, k)) for k in keys}
        out.update(
            load=float(self.fwall),
            iterations=int(self.iterations),
            runtime_s=float(self.runtime_s),
            dofs=int(self.dofs),
            z=self.z.tolist(),
            h=self.h.tolist(),
            p=self.p.tolist(),
        )
        return out


class LubricatedDisk(DiskFEM):
    """The clamped disk in the pipe with a lubricated, rough rim contact.

    Parameters
    ----------
    disk : SealingDisk
        Geometry (the chamfer or the rounded edge is meshed when > 0).
    material : pigfem.core.materials object
        Disk material.
    oversize_pct : float
        Oversize [%], > 0.
    eta : float
        Viscosity [Pa s].
    sigma, Ks, mu_dry : float
        Roughness [m], Greenwood-Williamson number [-], asperity friction [-]
        (thesis Table 5.1: 6.7e-6, 0.0115, 0.9).
    dp : float
        Pressure drop over the disk [Pa] (the back end of the film is at ``dp``).
    size, refine, formulation, penalty
        Mesh and dry-contact settings as in :class:`~pigfem.fem.disk.pipe.PipeContactModel`.

    Examples
    --------
    The Baker Hughes disk at 3 % oversize on a coarse mesh; ``model.run([1.0])`` then
    solves the dry contact and continues to 1 m/s (a few seconds: ``mu`` 0.90, the sharp
    corner carries the wall force on its asperities):

    >>> from pigfem.core import Hencky, get_disk
    >>> from pigfem.fem.lubricated.disk import LubricatedDisk
    >>> model = LubricatedDisk(get_disk("bh-53"), Hencky(12.25e6, 0.45), 3.0, size=0.0075)
    >>> round(model.pipe_radius, 5), model.contact.dofs.shape[1]  # [m], film nodes
    (0.1568, 21)
    """

    def __init__(
        self,
        disk: SealingDisk,
        material,
        oversize_pct: float,
        *,
        eta: float = 1e-3,
        sigma: float = 6.7e-6,
        Ks: float = 0.0115,
        mu_dry: float = 0.9,
        dp: float = 0.0,
        size: float | None = None,
        refine: int = 2,
        formulation: str | None = None,
        penalty: float | None = None,
    ):
        from pigfem.fem.contact import RigidCylinder
        from pigfem.fem.lubricated.contact import LubricatedContact
        from pigfem.fem.lubricated.film import Lubricant

        if not (np.isfinite(oversize_pct) and oversize_pct > 0):
            raise InputError(f"oversize must be > 0 %, got {oversize_pct}")
        self.oversize_pct = float(oversize_pct)
        self._settings = dict(size=size, refine=refine, formulation=formulation, penalty=penalty)
        try:
            self._build(disk, material, size, refine, formulation)
        except ValueError as exc:
            # a rim probe outside the mesh: a geometry the disk base cannot follow
            raise GeometryError(
                f"the FE disk model cannot probe this rim: {exc} (chamfer {disk.chamfer:g} m)"
            ) from exc
        self.pipe_radius = float(disk.pipe_radius(self.oversize_pct))
        self.lubricant = Lubricant(
            eta=eta, speed=-START_SPEED, sigma=sigma, Ks=Ks, mu_dry=mu_dry, p_start=dp
        )
        mesh = self.mesh_result.mesh
        facets = [mesh.boundaries["rim"]]
        for name in ("chamfer", "edge"):
            if name in mesh.boundaries:
                facets.append(mesh.boundaries[name])
        front = mesh.boundaries["face_front"]
        mid = mesh.p[:, mesh.facets[:, front]].mean(axis=1)
        facets.append(front[mid[0] >= disk.rs - FRONT_BAND * disk.t])
        self.contact = LubricatedContact(
            self.problem,
            np.concatenate(facets),
            RigidCylinder(self.pipe_radius),
            self.lubricant,
            traction="wall",
        )
        self.dry = None
        self.q = None
        self.q_speed = None
        # Newton iterations and seconds of a start not yet reported by run()
        self._pending = (0, 0.0)
        self.mu_dry = float(mu_dry)

    def dry_state(self):
        """The dry pipe contact at the same oversize and ``mu_dry`` (solved once).

        Returns ``(point, x, contact_length)`` of
        :class:`~pigfem.fem.disk.pipe.PipeContactModel`.
        """
        if self.dry is None:
            from pigfem.fem.disk.pipe import PipeContact, PipeContactModel

            s = self._settings
            model = PipeContactModel(
                self.disk,
                self.material,
                PipeContact(self.mu_dry),
                size=s["size"],
                refine=s["refine"],
                formulation=s["formulation"],
                penalty=s["penalty"],
            )
            sw = model.sweep([self.oversize_pct], keep_states=True)
            point, x = sw.points[0], sw.states[0]
            length = model.contact_state(x, point.pipe_radius).length
            self.dry = (point, x, length, sw.runtime_s)
        return self.dry

    def start_from(self, coarse: LubricatedDisk) -> int:
        """Start from the last converged state of the same disk on another mesh.

        Mesh sequencing: the state of ``coarse`` is interpolated onto this mesh
        (:func:`~pigfem.fem.fields.transfer`) and Newton solves it at ``coarse``'s speed;
        :meth:`run` continues from there. A fine rim, on which the dry contact's first
        steps stall, starts this way from a coarser one.

        Parameters
        ----------
        coarse : LubricatedDisk
            The same disk, material, oversize and lubricant on another mesh, solved.

        Returns
        -------
        int
            Newton iterations of the start (also counted in the first result of
            :meth:`run`).

        Raises
        ------
        InputError
            When ``coarse`` is another problem or has no converged state.
        ConvergenceError
            When Newton fails from the interpolated state.
        """
        from pigfem.fem.fields import transfer
        from pigfem.fem.lubricated.solver import solve_at_speed

        if not isinstance(coarse, LubricatedDisk) or coarse.q is None:
            raise InputError("start_from needs a solved LubricatedDisk (call run() on it)")
        mine = (self.disk, self.material, self.oversize_pct, self.lubricant)
        # the lubricant may differ in its speed only: the start takes the coarse one's
        theirs = (coarse.disk, coarse.material, coarse.oversize_pct)
        if (*theirs, replace(coarse.lubricant, speed=self.lubricant.speed)) != mine:
            raise InputError("start_from needs the same disk, material, oversize and lubricant")
        t0 = time.perf_counter()
        x = transfer(coarse.problem, coarse.state(), self.problem)
        self.contact.set_window(x)
        self.q, its = solve_at_speed(
            self.problem, self.contact, coarse.q_speed, self.problem.reduce(x)
        )
        self.q_speed = coarse.q_speed
        self._pending = (its, time.perf_counter() - t0)
        return its

    def run(self, speeds, *, progress=None) -> list[DiskEHL]:
        """Solve at increasing pig speeds [m/s] by continuation from the dry state.

        Raises
        ------
        ConvergenceError
            Naming the last converged speed [m/s].
        """
        from pigfem.fem.lubricated.solver import solve_at_speed, speed_continuation

        u = np.asarray(speeds, dtype=float)
        if u.ndim != 1 or u.size == 0 or np.any(~np.isfinite(u)) or np.any(u <= 0):
            raise InputError("speeds must be a non-empty list of positive numbers [m/s]")
        if np.any(np.diff(u) <= 0):
            raise InputError("speeds must increase")
        t0 = time.perf_counter()
        its0, t_pending = self._pending
        self._pending = (0, 0.0)
        if self.q is None or self.q_speed > u[0]:
            its0, t_pending = 0, 0.0
            _, x_dry, _, _ = self.dry_state()
            t0 = time.perf_counter()
            self.contact.set_window(x_dry)
            start = min(START_SPEED, float(u[0]))
            self.q, its0 = solve_at_speed(
                self.problem, self.contact, start, self.problem.reduce(x_dry)
            )
            self.q_speed = start
        out = {}
        mark = [time.perf_counter()]

        def record(speed, q, its):
            now = time.perf_counter()
            out[speed] = (q.copy(), its, now - mark[0])
            mark[0] = now
            if progress is not None:
                # the first speed reports the start's iterations too, as its record does
                progress(speed, q, its + (its0 if len(out) == 1 else 0))

        path = speed_continuation(
            self.problem, self.contact, self.q, self.q_speed, u, progress=record
        )
        self.q, self.q_speed = path.states[-1], path.speeds[-1]
        results = []
        for i, speed in enumerate(path.speeds):
            q, its, dt = out[speed]
            if i == 0:
                its += its0
                dt += mark[0] - t0 - sum(v[2] for v in out.values()) + t_pending
            results.append(self._result(speed, q, its, max(dt, 0.0)))
        return results

    def _result(self, speed, q, iterations, runtime) -> DiskEHL:
        self.contact.set_lubricant(speed=-float(speed))
        x = self.problem.expand(q, 1.0)
        st = self.contact.film(x, 1.0)
        r = self.pipe_radius
        fwall = st.normal_force / r
        ffriction = -st.friction_force / r
        pa0 = self.lubricant.asperity(0.0, self.contact.E_star)[0]
        return DiskEHL(
            speed=float(speed),
            fcirc=st.normal_force,
            fwall=fwall,
            ffriction=ffriction,
            mu=ffriction / fwall,
            h_min=st.h_min,
            h_central=st.h_central(),
            fluid_share=st.fluid_force / st.normal_force,
            contact_length=st.contact_length(float(pa0)),
            iterations=int(iterations),
            runtime_s=float(runtime),
            dofs=self.dofs,
            z=st.s,
            h=st.h,
            p=st.pressure,
        )

    def state(self):
        """Full DOF vector of the last converged speed."""
        if self.q is None:
            raise InputError("state() needs a solved speed: call run() first")
        return self.problem.expand(self.q, 1.0)


@dataclass(frozen=True)
class LadderRung:
    """One mesh of :func:`mesh_ladder`: ``size`` [m], ``refine``, the converged ``result``,
    the ``model`` (its state for the next rung, profiles) and ``runtime_s``, the wall time
    of the rung [s] (meshing, the dry contact of the first rung, its start and solve)."""

    size: float
    refine: int
    result: DiskEHL
    runtime_s: float
    model: LubricatedDisk = field(repr=False)

    @property
    def h_rim(self) -> float:
        """Rim element size ``size / 2**refine`` [m]."""
        return self.size / 2**self.refine


def mesh_ladder(disk, material, oversize_pct, speed, meshes, *, progress=None, **options):
    """The lubricated disk at one speed on a sequence of meshes, each started from the last.

    The first mesh starts from the dry pipe contact and continues in speed
    (:meth:`LubricatedDisk.run`); every further mesh starts from the converged state of
    the one before (:meth:`LubricatedDisk.start_from`) at ``speed``: a few Newton
    iterations instead of a dry contact on a fine rim, whose first steps stall.

    Parameters
    ----------
    disk, material, oversize_pct
        As in :class:`LubricatedDisk`.
    speed : float
        Pig speed [m/s].
    meshes : sequence of (float, int)
        ``(size [m], refine [-])`` per rung; the rim elements are ``size / 2**refine``.
    progress : callable, optional
        ``progress(rung)`` after each converged rung.
    **options
        Further :class:`LubricatedDisk` arguments (``eta``, ``penalty``, ...).

    Returns
    -------
    list of LadderRung

    Raises
    ------
    ConvergenceError
        Naming the rung that failed; the rungs before it are in ``exc.rungs``.

    Examples
    --------
    Two coarse rungs of the Baker Hughes disk with a 5 mm rounded edge at 1 m/s
    (a few seconds):

    >>> from pigfem.core import Hencky, get_disk
    >>> from pigfem.fem.lubricated.disk import mesh_ladder
    >>> disk = get_disk("bh-53", edge_radius=0.005)
    >>> rungs = mesh_ladder(disk, Hencky(12.25e6, 0.45), 3.0, 1.0, [(0.0075, 1), (0.0075, 2)])
    >>> [r.h_rim * 1e3 for r in rungs], rungs[1].result.iterations < rungs[0].result.iterations
    ([3.75, 1.875], True)
    """
    from pigfem.core.errors import ConvergenceError

    rungs, prev = [], None
    for size, refine in meshes:
        t0 = time.perf_counter()
        model = LubricatedDisk(disk, material, oversize_pct, size=size, refine=refine, **options)
        try:
            if prev is not None:
                model.start_from(prev)
            (result,) = model.run([speed])
        except ConvergenceError as exc:
            err = ConvergenceError(
                f"mesh ladder: the rung size {size:g} m, refine {refine} failed ({exc.reason})",
                last_converged=exc.last_converged,
                history=exc.history,
            )
            err.rungs = tuple(rungs)
            raise err from exc
        rung = LadderRung(float(size), int(refine), result, time.perf_counter() - t0, model)
        rungs.append(rung)
        if progress is not None:
            progress(rung)
        prev = model
    return rungs


def refined_disk(disk, material, oversize_pct, refine, *, size=None, speed=START_SPEED, **options):
    """The lubricated disk on a refined rim, started by mesh sequencing at ``speed``.

    The dry contact is solved on the coarsest mesh that resolves the rim: the default
    (``START_REFINE``), or finer where a rounded edge is smaller than its rim elements.
    From there :func:`mesh_ladder` carries the state at ``speed`` (nearly dry by default,
    where the meshes' states differ least) to the mesh below ``refine``, and the model on
    ``refine`` starts from it (:meth:`LubricatedDisk.start_from`); its
    :meth:`LubricatedDisk.run` then continues in speed.

    Parameters
    ----------
    disk, material, oversize_pct
        As in :class:`LubricatedDisk`.
    refine : int
        Rim refinement of the model [-] (rim elements ``size / 2**refine``).
    size : float, optional
        Element size away from the rim [m] (default ``t / 3``).
    speed : float
        Pig speed of the sequencing [m/s].
    **options
        Further :class:`LubricatedDisk` arguments (``eta``, ``sigma``, ``dp``, ...).

    Returns
    -------
    tuple
        ``(model, start)``: the started model and the start mesh's model, which holds the
        dry contact (:meth:`LubricatedDisk.dry_state`).

    Examples
    --------
    A 1 mm rounded edge on a coarse mesh (elements of 7.5 mm): the dry contact on rim
    elements of 0.94 mm (the default's 1.9 mm do not resolve the edge), then 0.47 mm:

    >>> from pigfem.core import Hencky, get_disk
    >>> from pigfem.fem.lubricated.disk import refined_disk
    >>> disk = get_disk("bh-53", edge_radius=0.001)
    >>> model, start = refined_disk(disk, Hencky(12.25e6, 0.45), 3.0, 4, size=0.0075)
    >>> start.refine, model.refine, round(model.size / 2**model.refine * 1e3, 3)  # [mm]
    (3, 4, 0.469)
    """
    import math

    size = element_size(disk, size)
    first = START_REFINE
    if disk.edge_radius > 0:
        first = max(first, math.ceil(math.log2(size / disk.edge_radius)))
    if refine <= first:
        model = LubricatedDisk(disk, material, oversize_pct, size=size, refine=refine, **options)
        return model, model
    meshes = [(size, k) for k in range(first, refine)]
    rungs = mesh_ladder(disk, material, oversize_pct, speed, meshes, **options)
    model = LubricatedDisk(disk, material, oversize_pct, size=size, refine=refine, **options)
    model.start_from(rungs[-1].model)
    return model, rungs[0].model
