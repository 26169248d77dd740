"""The buckling oversize of a sealing disk: the harmonic stability check along its sweep.

The disk model (tip load or rigid pipe) is swept to increasing oversizes; at every converged
state the smallest eigenvalues of ``K_n`` for ``n = 0..N`` are computed
(:class:`~pigfem.fem.buckling.stability.StabilityCheck`) with the disk seated and clamped
(:func:`~pigfem.fem.buckling.supports.mounted_disk`). The first oversize at which one of them
is negative brackets the critical oversize; the bracket is refined by a second sweep with
points inside it, and the critical oversize is where the smallest eigenvalue of the first
harmonic to cross interpolates to zero.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.fem.buckling.stability import StabilityCheck
from pigfem.fem.buckling.supports import mounted_disk

__all__ = ["BucklingResult", "disk_buckling"]

#: a contact node is active when it carries more than this fraction of the largest nodal
#: contact force (the smoothed edge of the penalty law carries ~1e-4 E* x area at most)
ACTIVE_FRACTION = 1e-6
#: an eigenvalue lambda rs^2 / mu of the unloaded disk below this is a zero mode (round-off
#: of K is ~1e-13 of its largest eigenvalues; a mounted disk's smallest is ~0.1)
ZERO_MODE = 1e-8
#: points inserted into the bracket by each refinement sweep
REFINE_POINTS = 4


@dataclass(frozen=True)
class BucklingResult:
    """The stability of a disk along its oversize sweep.

    Parameters
    ----------
    buckling_oversize_pct : float or None
        Critical oversize [%]; None when every checked state is stable.
    n : int or None
        Critical harmonic (number of waves; 0: axisymmetric, a limit point under the dead
        tip load).
    bracket_pct : tuple of float or None
        Last stable and first unstable checked oversize [%].
    max_oversize_pct : float
        Largest oversize checked [%] (the sweep may stop earlier, see ``failure``).
    oversizes_pct : tuple of float
        Oversizes of the checked states [%], the unloaded disk (0) first.
    harmonics : tuple of int
        Harmonics checked.
    eigenvalues : numpy.ndarray
        Smallest dimensionless eigenvalue ``lambda rs^2 / mu`` per state and harmonic,
        shape ``(len(oversizes_pct), len(harmonics))``.
    hoop_stress, radial_stress : float
        Membrane (volume-averaged over the free part ``rp < r < rs``) Cauchy hoop and radial
        stress [Pa] at the critical state (or the last checked state).
    mode : numpy.ndarray or None
        Critical mode (all harmonic DOFs) at the state nearest the critical oversize.
    load : str
        ``"tip"`` or ``"contact"``.
    dofs : int
        Harmonic DOFs (three displacement fields and the pressure).
    runtime_s : float
        Wall time [s].
    failure : str or None
        Why the sweep stopped before ``max_oversize_pct``.
    """

    buckling_oversize_pct: float | None
    n: int | None
    bracket_pct: tuple[float, float] | None
    max_oversize_pct: float
    oversizes_pct: tuple[float, ...]
    harmonics: tuple[int, ...]
    eigenvalues: np.ndarray = field(repr=False)
    hoop_stress: float
    radial_stress: float
    mode: np.ndarray | None = field(repr=False)
    load: str
    dofs: int
    runtime_s: float
    failure: str | None = None

    def eigenvalue_rows(self) -> dict[str, list[float]]:
        """``{"n=K": [smallest eigenvalue per oversize]}`` for tables and JSON."""
        return {f"{n}": self.eigenvalues[:, i].tolist() for i, n in enumerate(self.harmonics)}


def _load_kind(model) -> str:
    from pigfem.fem.disk.pipe import PipeContactModel
    from pigfem.fem.disk.tip import DiskModel

    if isinstance(model, PipeContactModel):
        return "contact"
    if isinstance(model, DiskModel):
        return "tip"
    raise InputError("model must be a DiskModel (tip load) or a PipeContactModel")


def _wall(model, check, x):
    """Contact nodes held radially (bilateral) and the wall's curvature stiffness."""
    c = model.contact
    fint = model.problem.forms.assemble(model.problem.model, x, tangent=False)[0]
    pw = -fint[c.dofs[0]]  # nodal normal force [N/rad]: f_int = f_contact at equilibrium
    if pw.max() <= 0.0:
        return None, None
    active = pw > ACTIVE_FRACTION * pw.max()
    forms = check.forms
    ur = np.asarray(forms.ur_dofs)
    inv = np.empty(forms.ndofs, dtype=np.int64)
    inv[ur] = np.arange(ur.size)
    held = c.dofs[0][active]
    extra = np.zeros(forms.ndofs)
    rc = c.X[0][active] + x[held]
    # a tangential move v of a node on the wall of radius rc penetrates by v^2 / (2 rc):
    # the normal force N adds N / rc to the circumferential stiffness
    extra[forms.nd + inv[held]] = pw[active] / rc
    return held, extra


def _membrane_stress(model, x):
    from pigfem.fem.fields import cauchy_stress

    p = model.problem
    s = cauchy_stress(p, x)
    w = p.forms.wdx * (p.forms.x[0] > model.disk.rp)
    return float(np.sum(s[2, 2] * w) / w.sum()), float(np.sum(s[0, 0] * w) / w.sum())


def _states(model, targets):
    sw = model.sweep(targets, keep_states=True, partial=True)
    return [p.oversize_pct for p in sw.points], list(sw.states), sw.failure


def disk_buckling(
    model,
    max_oversize_pct: float,
    *,
    step_pct: float = 1.0,
    harmonics=range(21),
    refinements: int = 1,
    supports=None,
) -> BucklingResult:
    """Critical oversize, harmonic and mode of a sealing disk model.

    Parameters
    ----------
    model : DiskModel or PipeContactModel
        The disk with its load (tip load with friction, or the rigid pipe).
    max_oversize_pct : float
        Largest oversize to check [%].
    step_pct : float
        Oversize step of the first sweep [%].
    harmonics : iterable of int
        Harmonics ``n`` to check (default 0..20).
    refinements : int
        Refinement sweeps of the bracket (each inserts :data:`REFINE_POINTS` points).
    supports : sequence, optional
        Held harmonic amplitudes (default :func:`mounted_disk`).

    Returns
    -------
    BucklingResult

    Notes
    -----
    In the pipe the wall holds the contact nodes radially: bilateral on the active set of each
    state (the mode may not lift off the wall), with the wall's curvature stiffness ``N/r``
    on their circumferential amplitude. The friction tangent is left out, which keeps
    ``K_n`` symmetric (exact at ``mu = 0``). It is not small: full slip makes the axial
    friction force follow the normal force, which the bending modes change
    (:mod:`pigfem.fem.buckling.friction`); at ``mu = 0.3`` it raises the smallest eigenvalue
    of ``n = 1..4`` of bh-53 at 2 % oversize by 60-160 %, so there the check without it
    is a lower bound (conservative), not the friction's own critical oversize. The tip load is
    dead, as in the solver, so it has no stiffness, and the free rim's ``n = 0`` crossing is
    the limit point of the dead load.

    Examples
    --------
    >>> from pigfem.core import Hencky, get_disk
    >>> from pigfem.fem.disk import DiskModel, TipLoad
    >>> model = DiskModel(get_disk("bh-53"), Hencky(12.25e6, 0.45), TipLoad(0.3), size=0.0075)
    >>> res = disk_buckling(model, 0.5, harmonics=[3], refinements=0)
    >>> res.n, res.bracket_pct[0], res.eigenvalues.shape  # the free rim under the dead load
    (3, 0.0, (2, 1))
    """
    t0 = time.perf_counter()
    load = _load_kind(model)
    max_oversize_pct = float(max_oversize_pct)
    if not (np.isfinite(max_oversize_pct) and max_oversize_pct > 0):
        raise InputError(f"max_oversize_pct must be > 0, got {max_oversize_pct}")
    if not (np.isfinite(step_pct) and step_pct > 0):
        raise InputError(f"step_pct must be > 0, got {step_pct}")
    harmonics = tuple(int(n) for n in harmonics)
    if not harmonics or min(harmonics) < 0:
        raise InputError("harmonics must be a non-empty list of n >= 0")
    check = StabilityCheck(model.problem, mounted_disk() if supports is None else supports)
    nstep = max(1, int(np.ceil(max_oversize_pct / step_pct - 1e-9)))
    targets = list(np.linspace(max_oversize_pct / nstep, max_oversize_pct, nstep))

    def evaluate(x, oversize, modes=False, only=None):
        held = extra = None
        if load == "contact":
            held, extra = _wall(model, check, x)
        try:
            return check.check(x, only or harmonics, held=held, extra=extra, modes=modes)
        except ConvergenceError as exc:
            raise ConvergenceError(
                f"stability check at {oversize:g} % oversize failed: {exc.reason}",
                last_converged=done[-1],
            ) from None

    x0 = np.zeros(model.problem.ndofs)
    done, states = [0.0], [x0]
    rows = [evaluate(x0, 0.0)]
    bad = [h.n for h in rows[0] if not (h.stable and h.smallest > ZERO_MODE)]
    if bad:
        raise InputError(f"the supports leave the unloaded disk unstable for n = {bad}")
    failure = None

    def extend(new_targets):
        """Sweep through the checked oversizes to ``new_targets``, check the new states up to
        the first unstable one; its index (or None)."""
        nonlocal failure
        prefix = done[1:]
        ov, xs, failure = _states(model, prefix + list(new_targets))
        for o, x in zip(ov[len(prefix) :], xs[len(prefix) :], strict=True):
            e = evaluate(x, o)
            done.append(float(o))
            states.append(x)
            rows.append(e)
            if not all(h.stable for h in e):
                return len(done) - 1
        return None

    first = extend(targets)
    for _ in range(refinements):
        if first is None:
            break
        a, b = done[first - 1], done[first]
        # the state at b is solved again on the finer path: a coarse step can land on
        # another (unstable) equilibrium branch that the finer path does not reach
        del done[first:], states[first:], rows[first:]
        first = extend(list(np.linspace(a, b, REFINE_POINTS + 2)[1:]))
        if first is None and failure is None:
            first = extend([t for t in targets if t > b * (1 + 1e-12)])
    eig = np.array([[h.smallest for h in e] for e in rows])
    crit_pct, crit_n, bracket, mode, xc = None, None, None, None, states[-1]
    if first is not None:
        a, b = done[first - 1], done[first]
        bracket = (a, b)
        roots = []
        for i, n in enumerate(harmonics):
            la, lb = eig[first - 1, i], eig[first, i]
            if not rows[first][i].stable:
                roots.append((a + (b - a) * la / (la - lb) if lb < 0 < la else 0.5 * (a + b), n))
        crit_pct, crit_n = min(roots)
        crit_pct = float(crit_pct)
        near = first if (crit_pct - a) > 0.5 * (b - a) else first - 1
        xc = states[near]
        mode = evaluate(xc, done[near], modes=True, only=[crit_n])[0].mode
    hoop, radial = _membrane_stress(model, xc)
    return BucklingResult(
        buckling_oversize_pct=crit_pct,
        n=crit_n,
        bracket_pct=bracket,
        max_oversize_pct=float(done[-1]),
        oversizes_pct=tuple(done),
        harmonics=harmonics,
        eigenvalues=eig,
        hoop_stress=hoop,
        radial_stress=radial,
        mode=mode,
        load=load,
        dofs=int(check.forms.ndofs),
        runtime_s=time.perf_counter() - t0,
        failure=failure,
    )
