"""The smallest eigenvalues of the harmonic tangents of one state: is it stable, in which n.

For each harmonic ``n`` the generalized eigenproblem ``K_n phi = lambda M phi`` on the free
amplitudes, with ``M`` the displacement mass matrix ``int U . U r dA`` (zero on the pressure
of the mixed form), is solved for its eigenvalues nearest zero by shift-invert around a small
negative shift. One numeric LDL^T of ``K_n - sigma M`` per harmonic (the ordering kept per
support class: the pattern is the same for every ``n`` and state) counts the negative
eigenvalues (Sylvester's law of inertia), so a negative eigenvalue far from zero is not
missed, and serves a shift-invert Lanczos iteration in the M-inner product, started from the
mode of the previous harmonic. Where the Lanczos iteration does not settle (or the mixed
form's M is singular) ARPACK (``scipy.sparse.linalg.eigsh``) takes over with the same
factorization; where the LDL^T loses accuracy, SuperLU and ARPACK (then only the parity of
the negative count is known from the sign of the LU's determinant).
:meth:`StabilityCheck.stable` gives the inertia alone.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import qdldl
from scipy import sparse
from scipy.sparse.csgraph import connected_components
from scipy.sparse.linalg import LinearOperator, eigsh, splu

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.fem.buckling.harmonic import HarmonicForms
from pigfem.fem.buckling.reduced import ReducedPattern
from pigfem.fem.buckling.supports import constraint_map

__all__ = ["HarmonicEigen", "StabilityCheck"]

#: shift sigma = -SHIFT mu / L^2: far below the smallest physical eigenvalue of a disk or a
#: plate with t/L >= 1e-3 (bending, ~ mu (t/L)^2 / L^2), large enough that K - sigma M of a
#: free body (exact zero modes) factorizes
SHIFT = 1e-7
#: eigenvalues computed per harmonic: the smallest (a far negative one is counted by the
#: inertia of the factorization)
EIGENVALUES = 1
#: ARPACK relative tolerance: the eigenvalues are tracked to sign changes and interpolated
#: to their zero, 1e-9 is far below the oversize resolution
ARPACK_TOL = 1e-9
#: an LDL^T is used when it solves a probe to this relative residual (no pivoting: an
#: indefinite matrix near a singular point can lose digits; SuperLU takes over then)
LDL_RTOL = 1e-6
#: a follower pressure is conservative on the free amplitudes when the skew part of its
#: reduced load stiffness is below this fraction of its largest entry (the end terms of the
#: loaded curve vanish; what remains is the facet quadrature of the integration by parts)
FOLLOWER_SKEW_RTOL = 1e-6
#: Lanczos steps before ARPACK takes over (the disks need about 7 to LANCZOS_RTOL; a
#: cluster of eigenvalues at the smallest takes more)
MAX_LANCZOS = 24
#: Lanczos stop: Ritz residual below this fraction of the Ritz value. The eigenvalue error
#: is about the residual squared over the relative gap (Parlett 1998, Sec. 11.7): below
#: 1e-10 for gaps down to 1e-4, as ARPACK's 1e-9 on its residual
LANCZOS_RTOL = 1e-7
#: weight of the random part of the start vector beside the previous harmonic's mode: a
#: mode of another family that becomes the smallest keeps a fair share of the start
START_MIX = 0.1
#: constraint maps and LDL^T orderings kept (three support classes x a few contact sets)
_CACHE_SIZE = 9


@dataclass(frozen=True)
class HarmonicEigen:
    """Smallest eigenvalues of ``K_n`` at one state.

    ``eigenvalues`` are dimensionless, :math:`\\hat\\lambda = \\lambda L^2 / \\mu` (``L`` the
    largest radius of the mesh, ``mu`` the shear modulus), ascending. ``odd_negative`` is
    True when ``K_n`` has an odd number of negative eigenvalues; ``negative_count`` is their
    number (from the LDL^T factors by Sylvester's law of inertia; None where only the sign
    of the determinant of an LU is known). ``mode`` is the eigenvector of the smallest (all
    harmonic DOFs).
    """

    n: int
    eigenvalues: np.ndarray
    odd_negative: bool
    mode: np.ndarray | None = field(default=None, repr=False)
    negative_count: int | None = None

    @property
    def smallest(self) -> float:
        return float(self.eigenvalues[0])

    @property
    def stable(self) -> bool:
        """No negative eigenvalue among those computed, none (or an even count) overall."""
        if self.negative_count is not None:
            return self.smallest > 0.0 and self.negative_count == 0
        return self.smallest > 0.0 and not self.odd_negative


def _permutation_sign(perm) -> int:
    n = perm.size
    graph = sparse.csr_matrix((np.ones(n), (np.arange(n), perm)), shape=(n, n))
    cycles = connected_components(graph, directed=True, connection="weak")[0]
    return -1 if (n - cycles) % 2 else 1


class StabilityCheck:
    """Smallest eigenvalues of the harmonic tangents of states of one problem.

    Parameters
    ----------
    problem : pigfem.fem.solid.SolidProblem
        Axisymmetric problem.
    supports : sequence of Support or AxisRegularity
        Held harmonic amplitudes (:mod:`pigfem.fem.buckling.supports`).
    eigenvalues : int
        Eigenvalues per harmonic.

    Examples
    --------
    The free, unloaded annulus has two zero modes for n = 1 (lateral translation, tilt):

    >>> import numpy as np
    >>> from skfem import MeshTri
    >>> from pigfem.core.materials import Hencky
    >>> from pigfem.fem.solid import SolidProblem
    >>> mesh = MeshTri.init_tensor(np.linspace(1.0, 2.0, 5), [-0.1, 0.0, 0.1])
    >>> check = StabilityCheck(SolidProblem(mesh, Hencky(1e6, 0.3)), eigenvalues=3)
    >>> (e,) = check.check(np.zeros(check.forms.nd), [1])
    >>> int(np.sum(np.abs(e.eigenvalues) < 1e-8))
    2
    """

    def __init__(self, problem, supports: Sequence = (), *, eigenvalues: int = EIGENVALUES):
        if int(eigenvalues) < 1:
            raise InputError("eigenvalues must be >= 1")
        self.forms = HarmonicForms(problem)
        self.supports = tuple(supports)
        self.k = int(eigenvalues)
        self.length = float(problem.mesh.p[0].max())
        self.scale = float(problem.model.shear_modulus) / self.length**2
        self._np = problem.forms.np
        self._maps: dict = {}
        self._ldl: dict = {}
        pattern = self.forms.mass  # every harmonic form is stored on this pattern
        self._indptr, self._indices = pattern.indptr, pattern.indices
        rows = np.repeat(np.arange(pattern.shape[0]), np.diff(pattern.indptr))
        self._diagonal = np.flatnonzero(pattern.indices == rows)
        if self._diagonal.size != pattern.shape[0]:
            raise InputError("internal: the harmonic pattern misses a diagonal entry")

    def check(
        self,
        x,
        harmonics: Sequence[int],
        *,
        held=None,
        extra=None,
        modes: bool = False,
        load_factor=None,
    ) -> tuple[HarmonicEigen, ...]:
        """Smallest eigenvalues of ``K_n`` at state ``x`` for each ``n`` in ``harmonics``.

        Parameters
        ----------
        x : numpy.ndarray
            Converged state of the problem (full DOF vector) [m, Pa].
        harmonics : sequence of int
            Harmonics ``n >= 0``.
        held : array_like of int, optional
            Further harmonic DOFs held at zero at this state (contact nodes).
        extra : numpy.ndarray, optional
            Diagonal stiffness [N/m] on the harmonic DOFs (the wall's curvature term).
        modes : bool
            Keep the eigenvector of the smallest eigenvalue.
        load_factor : float, optional
            Load factor of the state [-] (needed with follower pressures).

        Raises
        ------
        ConvergenceError
            When the Lanczos iteration or the factorization fails.
        InputError
            When a follower pressure is not conservative on the free amplitudes (its load
            stiffness is not symmetric there: hold the loaded curve's ends or close it).
        """
        start: dict = {}
        out = []
        for n, key, T, red, kdata, mdata, M in self._harmonics(
            x, harmonics, held, extra, load_factor
        ):
            e, start[key] = self._eigen_reduced(
                n, red, kdata, mdata, M, T, modes, key, start.get(key)
            )
            out.append(e)
        return tuple(out)

    def stable(
        self, x, harmonics: Sequence[int], *, held=None, extra=None, load_factor=None
    ) -> tuple[bool, ...]:
        """Is ``K_n`` positive definite, for each ``n``: the inertia alone, no eigenvalues.

        One numeric LDL^T of ``K_n - sigma M`` per harmonic: stable when it has no
        negative pivot beyond the pressure DOFs' (Sylvester's law of inertia). Where the
        LDL^T loses accuracy, :meth:`check` decides. Parameters as in :meth:`check`.

        Examples
        --------
        >>> import numpy as np
        >>> from skfem import MeshTri
        >>> from pigfem.core.materials import Hencky
        >>> from pigfem.fem.solid import SolidProblem
        >>> from pigfem.fem.buckling import Support
        >>> mesh = MeshTri.init_tensor(np.linspace(1.0, 2.0, 5), [-0.1, 0.0, 0.1])
        >>> mesh = mesh.with_boundaries({"bore": lambda x: x[0] < 1.0 + 1e-9})
        >>> check = StabilityCheck(SolidProblem(mesh, Hencky(1e6, 0.3)),
        ...                        [Support(f, "bore") for f in "rzt"])
        >>> check.stable(np.zeros(check.forms.nd), [0, 1, 2])
        (True, True, True)
        """
        sigma = -SHIFT * self.scale
        out = []
        for n, key, T, red, kdata, mdata, M in self._harmonics(
            x, harmonics, held, extra, load_factor
        ):
            negatives = None
            if red.shape[0] > 2:
                factored = self._ldl_solve(red, kdata, mdata, M, sigma)
                if factored is not None:
                    negatives = int(np.sum(factored[1] < 0)) - self._np
            if negatives is None:
                e = self._eigen_reduced(n, red, kdata, mdata, M, T, False, key, None)[0]
                out.append(bool(e.stable))
            else:
                out.append(negatives == 0)
        return tuple(out)

    def _harmonics(self, x, harmonics, held, extra, load_factor):
        """``(n, key, T, reduced pattern, K_n data, M data, M)`` for each harmonic."""
        tangent = self.forms.at(x, extra=extra, load_factor=load_factor)
        data = self._full_data(tangent)
        reduced: dict = {}
        for n in harmonics:
            n = int(n)
            if n < 0:
                raise InputError(f"harmonic n must be >= 0, got {n}")
            key = self._map_key(n, held)
            if key not in reduced:
                # K_n = K_a + n K_b + n^2 K_c: reduce the three parts once per support class
                T, red, mdata, M = self._map(n, held)
                parts = [red.reduce(d) for d in data]
                if tangent.follower is not None:
                    parts = self._conservative(red, tangent.follower, parts)
                reduced[key] = (T, red, parts, mdata, M)
            T, red, (a, b, c), mdata, M = reduced[key]
            yield n, key, T, red, a + n * b + (n * n) * c, mdata, M

    @staticmethod
    def _conservative(red, follower, parts):
        """Test the follower stiffness for symmetry on the free amplitudes, symmetrize."""
        tr = red.transpose
        for f in follower:
            fr = red.reduce(f)
            scale = float(np.abs(fr).max())
            if scale > 0 and float(np.abs(fr - fr[tr]).max()) > FOLLOWER_SKEW_RTOL * scale:
                raise InputError(
                    "the follower pressure is not conservative on these supports (its load "
                    "stiffness is not symmetric): hold the ends of the loaded boundary"
                )
        a, b, c = parts
        return [0.5 * (a + a[tr]), 0.5 * (b + b[tr]), c]

    def _full_data(self, tangent):
        """Data of ``K_a`` (with the diagonal ``extra``), ``K_b``, ``K_c`` on the pattern."""
        a, b, c = tangent._data
        if tangent.extra is not None:
            a = a.copy()
            a[self._diagonal] += tangent.extra
        return a, b, c

    @staticmethod
    def _map_key(n, held):
        # the supports distinguish n = 0, 1 and >= 2 only; the held DOFs change per state
        return (min(n, 2), None if held is None else np.asarray(held).tobytes())

    def _map(self, n, held):
        key = self._map_key(n, held)
        if key not in self._maps:
            if len(self._maps) > _CACHE_SIZE:
                self._maps.clear()
                self._ldl.clear()
            T = constraint_map(self.forms, self.supports, n, held)
            red = ReducedPattern(self._indptr, self._indices, T)
            mdata = red.reduce(self.forms.mass.data)
            # the mass couples like fields only: without the stored zeros of the shared
            # pattern its products (several per Lanczos step) cost a third
            M = red.matrix(mdata).copy()  # not in place: the index arrays are shared
            M.eliminate_zeros()
            self._maps[key] = (T, red, mdata, M)
        return self._maps[key]

    def _eigen_reduced(self, n, red, kdata, mdata, M, T, modes, key, start):
        """``_eigen`` on the shared reduced pattern: one numeric LDL^T, then Lanczos.

        Returns the result and the mode that starts the Lanczos iteration of the next
        harmonic of the class (the modes of neighbouring harmonics are close).
        """
        sigma = -SHIFT * self.scale
        size = red.shape[0]
        K = red.matrix(kdata)
        solve = None
        if size > 2:
            factored = self._ldl_solve(red, kdata, mdata, M, sigma)
            if factored is not None:
                solve, d = factored
        if solve is None:
            return self._eigen(n, K.tocsc(), M.tocsc(), T, modes, ("lu", key)), None
        negatives = int(np.sum(d < 0)) - self._np
        return self._lanczos(n, K, M, T, modes, solve, negatives, None, start)

    @staticmethod
    def _ldl_solve(red, kdata, mdata, M, sigma):
        """``(solve, d)`` of the LDL^T of ``K - sigma M``, or None where it is not accurate."""
        try:
            solve, d = red.factor(kdata - sigma * mdata)
        except (RuntimeError, ValueError):
            return None
        probe = np.random.default_rng(1).standard_normal(red.shape[0])
        y = solve(probe)
        resid = red.matrix(kdata) @ y - sigma * (M @ y) - probe
        if np.all(np.isfinite(y)) and np.linalg.norm(resid) <= LDL_RTOL * np.linalg.norm(probe):
            return solve, d
        return None

    def _factor(self, A, key):
        """Solve and the number of negative eigenvalues of ``A`` (None: only the parity).

        LDL^T (QDLDL, the ordering kept per constraint map) gives the inertia exactly by
        Sylvester's law; where it breaks down or loses accuracy, SuperLU gives the parity of
        the negative count from the sign of the determinant.
        """
        upper = sparse.triu(A, format="csc")
        solver = self._ldl.get(key)
        try:
            if solver is None or solver[1] != upper.nnz:
                solver = (qdldl.Solver(upper, upper=True), upper.nnz)
            else:
                solver[0].update(upper, upper=True)
            self._ldl[key] = solver
            d = solver[0].factors()[1]
            probe = np.random.default_rng(1).standard_normal(A.shape[0])
            y = solver[0].solve(probe)
            if np.all(np.isfinite(y)) and np.linalg.norm(
                A @ y - probe
            ) <= LDL_RTOL * np.linalg.norm(probe):
                return solver[0].solve, int(np.sum(d < 0)) - self._np, None
        except (RuntimeError, ValueError):
            self._ldl.pop(key, None)
        try:
            lu = splu(A.tocsc())
        except RuntimeError as exc:
            raise ConvergenceError(f"K_n - sigma M is singular ({exc})") from None
        sign = _permutation_sign(lu.perm_r) * _permutation_sign(lu.perm_c)
        sign *= int(np.prod(np.sign(lu.U.diagonal())))
        # the mixed form's pressure block adds one negative eigenvalue per pressure DOF
        return lu.solve, None, (sign < 0) != (self._np % 2 == 1)

    def _eigen(self, n, K, M, T, modes, key):
        sigma = -SHIFT * self.scale
        try:
            solve, negatives, odd = self._factor(K - sigma * M, key)
        except ConvergenceError as exc:
            raise ConvergenceError(f"harmonic n={n}: {exc.reason}") from None
        return self._lanczos(n, K, M, T, modes, solve, negatives, odd)[0]

    def _lanczos(self, n, K, M, T, modes, solve, negatives, odd, start=None):
        """Shift-invert Lanczos (ARPACK) with a given solve of ``K - sigma M``.

        Returns the result and the eigenvector of the smallest eigenvalue (free amplitudes).
        """
        sigma = -SHIFT * self.scale
        if negatives is not None:
            odd = negatives % 2 == 1
        size = K.shape[0]
        k = min(self.k, size - self._np - 1)
        op = LinearOperator(K.shape, matvec=solve, dtype=float)
        # a fixed start vector: the same state gives the same eigenvalues, run after run
        v0 = np.random.default_rng(0).standard_normal(size)
        if start is not None and start.shape == (size,):
            # the previous harmonic's mode, with a little of every other direction
            v0 = start / np.linalg.norm(start) + START_MIX * v0 / np.linalg.norm(v0)
        found = None
        if self._np == 0:  # M definite: the plain M-inner product Lanczos applies
            found = _lanczos(solve, M, v0, max(k, 1))
        if found is not None:
            vals, vecs = found
            vals = sigma + 1.0 / vals
            order = np.argsort(vals)
            vals, vecs = vals[order], vecs[:, order]
            mode = np.asarray(T @ vecs[:, 0]) if modes else None
            return HarmonicEigen(n, vals / self.scale, bool(odd), mode, negatives), vecs[:, 0]
        try:
            vals, vecs = eigsh(
                K,
                k=max(k, 1),
                M=M,
                sigma=sigma,
                OPinv=op,
                tol=ARPACK_TOL,
                v0=v0,
                ncv=min(size - 1, 2 * max(k, 1) + 4),
            )
        except Exception as exc:  # ARPACK raises its own error types
            raise ConvergenceError(
                f"harmonic n={n}: eigenvalue iteration failed ({exc})"
            ) from None
        order = np.argsort(vals)
        vals, vecs = vals[order], vecs[:, order]
        mode = np.asarray(T @ vecs[:, 0]) if modes else None
        return HarmonicEigen(n, vals / self.scale, bool(odd), mode, negatives), vecs[:, 0]


def _lanczos(solve, M, v0, k):
    """The ``k`` largest-magnitude eigenpairs of ``S = (K - sigma M)^{-1} M``, or None.

    Lanczos in the M-inner product with full reorthogonalization (Parlett, The Symmetric
    Eigenvalue Problem, SIAM 1998, Ch. 13; Ericsson & Ruhe 1980 for the shift-invert
    form): ``S`` is self-adjoint in that product, the Ritz values ``nu`` of the tridiagonal
    ``T_j`` approximate ``1 / (lambda - sigma)``, and a Ritz pair is converged when its
    residual :math:`\\beta_j |s_{j}|` is below ``LANCZOS_RTOL |nu|`` (ARPACK's criterion). One
    solve and one product with ``M`` per step. Returns ``(nu, vectors)`` with M-orthonormal
    vectors, or None when :data:`MAX_LANCZOS` steps do not converge.
    """
    from scipy.linalg import eigh_tridiagonal

    size = v0.shape[0]
    steps = min(MAX_LANCZOS, size - 1)
    Q = np.zeros((steps + 1, size))
    MQ = np.zeros_like(Q)
    Mv = M @ v0
    norm = np.sqrt(v0 @ Mv)
    Q[0], MQ[0] = v0 / norm, Mv / norm
    alpha, beta = np.zeros(steps), np.zeros(steps)
    for j in range(steps):
        w = solve(MQ[j])
        if not np.all(np.isfinite(w)):
            return None
        for _ in range(2):  # full reorthogonalization, twice is enough (Parlett Sec. 6.9)
            h = MQ[: j + 1] @ w
            w -= h @ Q[: j + 1]
            if _ == 0:
                alpha[j] = h[j]
            else:
                alpha[j] += h[j]
        Mw = M @ w
        beta[j] = np.sqrt(max(float(w @ Mw), 0.0))
        if j + 1 >= k:
            nu, s = eigh_tridiagonal(alpha[: j + 1], beta[:j])
            pick = np.argsort(-np.abs(nu))[:k]
            resid = beta[j] * np.abs(s[-1, pick])
            if np.all(resid <= LANCZOS_RTOL * np.abs(nu[pick])):
                return nu[pick], Q[: j + 1].T @ s[:, pick]
        if beta[j] == 0.0:
            return None
        Q[j + 1], MQ[j + 1] = w / beta[j], Mw / beta[j]
    return None
