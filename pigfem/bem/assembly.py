"""Direct collocation BEM for plane-strain elasticity (and 2D Stokes flow at nu = 0.5).

The boundary integral equation (Somigliana identity at a boundary node ``x0``)

    c_lk u_k(x0) + int T_lk u_k dS = int U_lk t_k dS

is collocated at the nodes of linear elements, giving ``H u = G t``. ``G`` and ``H`` are
assembled in blocks of collocation rows, each block fully vectorized over (row x element x
Gauss point): a 3-point Gauss rule on every pair, replaced by 4 points, 12 points or a graded
rule on the pairs closer than 10, 2.5 and 0.5 element lengths (:mod:`pigfem.bem.quadrature`);
the element-to-node scatter is one sparse product per block. The weakly
singular ``ln r`` part of ``G`` on a node's own elements is integrated in closed form; the
strongly singular diagonal blocks of ``H`` (free term ``c`` plus the Cauchy principal value)
follow from the rigid-body-motion identity ``sum_n H_in = 0`` (Brebbia, Telles & Wrobel 1984,
Sec. 11.5), so they are never integrated. Mixed conditions per node and component are moved
to one dense system solved by LAPACK (``getrf``/``getrs``).
"""

from __future__ import annotations

import warnings
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp

from pigfem.bem.geometry import BoundaryMesh
from pigfem.bem.kelvin import check_nu, kelvin_UT, kelvin_UT_components
from pigfem.bem.quadrature import (
    DISTANT_RATIO,
    NEAR_LIMIT,
    classify,
    distance_to_elements,
    integrate_dense_far,
    integrate_pairs,
    pair_rule,
)
from pigfem.core.errors import GeometryError, InputError
from pigfem.core.threads import thread_budget

__all__ = [
    "BemMatrices",
    "BemSolution",
    "BoundaryConditions",
    "assemble",
    "shear_modulus",
    "solve",
    "solve_system",
]

#: quadrature points per assembly block: bounds the memory of one vectorized block to about
#: 100 MB (two threads: 200 MB); larger blocks spend less of their time between array
#: operations, where the two threads wait for each other
_BLOCK_POINTS = 2**18
#: reciprocal condition number below which the system is refused as singular
RCOND_MIN = 1e-14


def shear_modulus(E: float, nu: float) -> float:
    """Shear modulus ``E / (2 (1 + nu))`` [Pa] after validating ``E`` [Pa] and ``nu`` [-]."""
    nu = check_nu(nu)
    if not (np.isfinite(E) and E > 0):
        raise InputError(f"Young's modulus E must be > 0, got {E}")
    return float(E) / (2.0 * (1.0 + nu))


@dataclass(frozen=True, eq=False)
class BemMatrices:
    """``G`` (per unit shear modulus) and ``H`` of ``H u = G t / G_mod``, shape (2N, 2N).

    Row ``2 i + l``: collocation node ``i``, force direction ``l``; column ``2 n + m``: node
    ``n``, component ``m``.
    """

    G: np.ndarray
    H: np.ndarray
    nu: float
    length_scale: float


@dataclass(frozen=True)
class BoundaryConditions:
    """Mixed boundary conditions per node and component.

    Parameters
    ----------
    displacement_known : ndarray of bool, shape (N, 2)
        True where the displacement component is prescribed, False where the traction is.
    value : ndarray, shape (N, 2)
        The prescribed displacement [m] or traction [Pa].
    """

    displacement_known: np.ndarray
    value: np.ndarray

    @classmethod
    def traction_free(cls, n_nodes: int) -> BoundaryConditions:
        """Every node traction free."""
        return cls(np.zeros((n_nodes, 2), bool), np.zeros((n_nodes, 2)))

    def _with(self, nodes, component, values, known: bool) -> BoundaryConditions:
        kind = self.displacement_known.copy()
        val = self.value.copy()
        nodes = np.atleast_1d(nodes)
        comps = [0, 1] if component is None else [int(component)]
        values = np.broadcast_to(
            np.asarray(values, float), (len(nodes), 2) if component is None else (len(nodes),)
        )
        for j, c in enumerate(comps):
            kind[nodes, c] = known
            val[nodes, c] = values[:, j] if component is None else values
        return BoundaryConditions(kind, val)

    def with_displacement(self, nodes, values, component=None) -> BoundaryConditions:
        """Prescribe displacement [m] (component 0, 1 or both) at ``nodes``."""
        return self._with(nodes, component, values, True)

    def with_traction(self, nodes, values, component=None) -> BoundaryConditions:
        """Prescribe traction [Pa] (component 0, 1 or both) at ``nodes``."""
        return self._with(nodes, component, values, False)


@dataclass(frozen=True, eq=False)
class BemSolution:
    """Boundary displacement [m] and traction [Pa] at every node, shape (N, 2)."""

    mesh: BoundaryMesh
    u: np.ndarray
    t: np.ndarray
    nu: float
    shear_modulus: float
    length_scale: float


def _singular_G(mesh: BoundaryMesh, elems, own_local, nu: float, ls: float) -> np.ndarray:
    """Closed-form ``int N_k U dS`` over a node's own straight element.

    Notes
    -----
    On a straight element ``r_,l r_,k = t_l t_k`` is constant and the shape functions are
    linear in the distance ``s`` from the node, so with
    :math:`\\int_0^a \\ln s\\,ds = a\\ln a - a` and
    :math:`\\int_0^a s\\ln s\\,ds = \\tfrac{a^2}{2}\\ln a - \\tfrac{a^2}{4}` the integral is exact.
    """
    L = mesh.lengths[elems]
    xk = mesh.xi[elems]
    xi0 = xk[np.arange(len(elems)), own_local]
    s0 = 0.5 * (1.0 + xi0) * L  # arc length of the node from the element start
    left, right = s0, L - s0

    def f0(a):
        return np.where(a > 0, a * np.log(np.where(a > 0, a, 1.0)) - a, 0.0)

    def f1(a):
        return np.where(a > 0, 0.5 * a**2 * np.log(np.where(a > 0, a, 1.0)) - 0.25 * a**2, 0.0)

    dxi = xk[:, 1] - xk[:, 0]
    n2_at = (xi0 - xk[:, 0]) / dxi
    c0 = np.stack([1.0 - n2_at, n2_at], axis=1)  # N_k at the node
    c1 = np.stack([-2.0 / (dxi * L), 2.0 / (dxi * L)], axis=1)  # dN_k/ds
    log_int = c0 * (f0(right) + f0(left))[:, None] + c1 * (f1(right) - f1(left))[:, None]
    plain = c0 * L[:, None] + c1 * (0.5 * L**2 - s0 * L)[:, None]
    log_int = log_int - np.log(ls) * plain
    t = mesh.element_tangents[elems]
    c = 1.0 / (8.0 * np.pi * (1.0 - nu))
    tt = t[:, :, None] * t[:, None, :]
    eye = np.eye(2)
    return c * (
        -(3.0 - 4.0 * nu) * log_int[:, :, None, None] * eye + plain[:, :, None, None] * tt[:, None]
    )


def assemble(mesh: BoundaryMesh, nu: float, length_scale: float | None = None) -> BemMatrices:
    """Assemble ``G`` and ``H`` for a closed body (the body inside the polygon).

    Parameters
    ----------
    mesh : BoundaryMesh
        The boundary.
    nu : float
        Poisson's ratio [-], up to and including 0.5 (2D Stokes flow).
    length_scale : float, optional
        Length [m] in ``ln(r / length_scale)``; default twice the body's diameter, which keeps
        the body well below the degenerate scale of the single-layer operator.

    Returns
    -------
    BemMatrices

    Notes
    -----
    Brebbia, Telles & Wrobel (1984), Eq. (11.49); thesis Eq. (6.30):

    .. math:: H_{in} = \\hat H_{in} \\;(n \\ne i), \\qquad
              H_{ii} = -\\sum_{n \\ne i} H_{in}, \\qquad G_{in} = \\int U N_n\\, dS
    """
    nu = check_nu(nu)
    ls = 2.0 * mesh.diameter if length_scale is None else float(length_scale)
    n_nodes, n_el = mesh.n_nodes, mesh.n_elements
    G = np.zeros((n_nodes, 2, n_nodes, 2))
    H = np.zeros((n_nodes, 2, n_nodes, 2))
    incid = sp.csr_matrix(
        (np.ones(2 * n_el), (mesh.conn.ravel(), np.arange(2 * n_el))), shape=(n_nodes, 2 * n_el)
    )

    def kernel(r, n):
        return kelvin_UT(r, n, nu, ls)

    def kernel_first(dx, dy, nx, ny, w):
        return kelvin_UT_components(dx, dy, nx, ny, nu, ls, scale=w)

    # rows per block: the dense (distant) rule's points over all elements of a row
    block = max(1, _BLOCK_POINTS // (pair_rule("distant")[0].size * n_el))

    L = mesh.lengths
    mid = 0.5 * (mesh.ends[:, 0] + mesh.ends[:, 1])
    # a pair whose element midpoint lies this far away is distant: the element lies within
    # L/2 of its midpoint (with a margin of round-off, so that a pair exactly at the ratio,
    # a node in line with a straight side, is classified by its exact distance)
    reach2 = ((DISTANT_RATIO + 0.5) * (1.0 + 1e-9) * L) ** 2

    def assemble_rows(start):
        """The rows of one block: one array expression over (row x element x Gauss point)."""
        rows = np.arange(start, min(start + block, n_nodes))
        nr = len(rows)
        x0 = mesh.nodes[rows]
        # the pairs that may be closer than DISTANT_RATIO: only they need the exact distance
        dm2 = (x0[:, None, 0] - mid[None, :, 0]) ** 2 + (x0[:, None, 1] - mid[None, :, 1]) ** 2
        cand = np.flatnonzero(dm2 < reach2[None, :])  # pair p = local row * n_el + element
        ii, ee = rows[cand // n_el], cand % n_el
        dist, xf = distance_to_elements(mesh, mesh.nodes[ii], ee)
        cls = classify(dist, L[ee], allow_on_element=True)
        # (local node, U/T, l, m, pair), components first so that every sum and copy runs
        # on contiguous rows: the distant rule everywhere, then the closer pairs
        out = integrate_dense_far(mesh, x0, kernel_first, kind="distant")
        out = out.reshape(16, nr * n_el)
        closer_far = (cls == 0) & (dist < DISTANT_RATIO * L[ee])
        for sel, kind in ((closer_far, "far"), (cls == 1, "mid"), (cls == 2, "near")):
            sel = np.flatnonzero(sel)
            if sel.size:
                xq, wq = pair_rule(kind, xf[sel] if kind == "near" else None)
                vals = integrate_pairs(mesh, mesh.nodes[ii[sel]], ee[sel], xq, wq, kernel)
                out[:, cand[sel]] = vals.reshape(sel.size, 16).T
        own = mesh.conn[ee] == ii[:, None]
        touching = (dist < NEAR_LIMIT * L[ee]) & ~own.any(axis=1)
        if np.any(touching):
            raise GeometryError(
                "a boundary node lies on (or within 4e-9 element lengths of) an element it "
                "does not belong to: the boundary touches itself"
            )
        sp_pair, sp_local = np.nonzero(own)
        out = out.reshape(2, 2, 2, 2, nr * n_el)
        out[:, 0, :, :, cand[sp_pair]] = _singular_G(mesh, ee[sp_pair], sp_local, nu, ls)
        # strongly singular: from the rigid-body identity
        out[sp_local, 1, :, :, cand[sp_pair]] = 0.0
        for kind, target in ((0, G), (1, H)):
            # rows (element, local node) of the incidence product, columns (node, l, m)
            x = out[:, kind].reshape(2, 2, 2, nr, n_el).transpose(4, 0, 3, 1, 2)
            glob = (incid @ x.reshape(2 * n_el, nr * 4)).reshape(n_nodes, nr, 2, 2)
            target[rows] = glob.transpose(1, 2, 0, 3)

    starts = range(0, n_nodes, block)
    workers = min(thread_budget(), len(starts))
    if workers > 1:
        # numpy releases the GIL in its array loops: the blocks write disjoint rows of G, H
        with ThreadPoolExecutor(workers) as pool:
            list(pool.map(assemble_rows, starts))
    else:
        for start in starts:
            assemble_rows(start)
    idx = np.arange(n_nodes)
    H[idx, :, idx, :] = 0.0
    H[idx, :, idx, :] = -H.sum(axis=2)
    return BemMatrices(G.reshape(2 * n_nodes, -1), H.reshape(2 * n_nodes, -1), nu, ls)


def solve_system(A: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Column-equilibrated LU solve of a dense system (LAPACK), refusing singular ones.

    Parameters
    ----------
    A : ndarray, shape (n, n)
    b : ndarray, shape (n,) or (n, k)

    Returns
    -------
    ndarray
        ``A^-1 b``.

    Raises
    ------
    InputError
        If the reciprocal condition number is below ``RCOND_MIN`` (typically a body without
        enough displacement constraints to remove its rigid-body motions).
    """
    absA = np.abs(A)
    scale = absA.max(axis=0)
    # a NaN or inf entry makes its column's maximum NaN or inf
    if not np.all(np.isfinite(scale)):
        raise InputError("BEM system has non-finite entries")
    if np.any(scale == 0):
        raise InputError("BEM system has an empty column (an unconstrained unknown)")
    # the 1-norm of the column-equilibrated matrix, for the condition estimate
    anorm = float((absA.sum(axis=0) / scale).max())
    del absA
    # the scaled copy (C order) is, read in Fortran order, its transpose M = As^T: LAPACK
    # factorizes M in place with no transposing copy, and As x = M^T x = b is solved with
    # the transposed factors; the 1-norm of As is the infinity norm of M
    As = np.divide(A, scale)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sla.LinAlgWarning)
        lu, piv = sla.lu_factor(As.T, overwrite_a=True, check_finite=False)
    rcond, _ = sla.lapack.dgecon(lu, anorm, norm="I")
    if not rcond > RCOND_MIN:
        raise InputError(
            f"BEM system is singular (rcond {rcond:.1e}): constrain the rigid-body motions "
            "with displacement conditions"
        )
    x = sla.lu_solve((lu, piv), b, trans=1)
    return x / (scale if x.ndim == 1 else scale[:, None])


def solve(
    mesh: BoundaryMesh,
    bc: BoundaryConditions,
    E: float,
    nu: float,
    matrices: BemMatrices | None = None,
) -> BemSolution:
    """Solve the mixed boundary value problem of a plane-strain body.

    Parameters
    ----------
    mesh : BoundaryMesh
    bc : BoundaryConditions
        Prescribed displacement [m] or traction [Pa] per node and component.
    E : float
        Young's modulus [Pa] (for Stokes flow: ``E = 3 eta`` at ``nu = 0.5`` gives viscosity
        ``eta`` [Pa s] and velocities for displacements).
    nu : float
        Poisson's ratio [-], up to and including 0.5.
    matrices : BemMatrices, optional
        Reuse an assembly of the same mesh and ``nu``.

    Returns
    -------
    BemSolution

    Notes
    -----
    Columns of prescribed displacement move to the right-hand side, columns of unknown
    traction to the left:

    .. math:: [H_{:,u}\\; -G_{:,t}/G_m]\\,[u_u; t_t]
              = -H_{:,\\bar u}\\bar u + G_{:,\\bar t}\\bar t/G_m
    """
    gmod = shear_modulus(E, nu)
    n = mesh.n_nodes
    known = np.asarray(bc.displacement_known, bool)
    if known.shape != (n, 2) or np.shape(bc.value) != (n, 2):
        raise InputError(f"boundary conditions must have shape ({n}, 2)")
    if not np.all(np.isfinite(bc.value)):
        raise InputError("boundary condition values must be finite")
    mats = assemble(mesh, nu) if matrices is None else matrices
    if mats.nu != check_nu(nu) or mats.H.shape[0] != 2 * n:
        raise InputError("matrices were assembled for another mesh or Poisson ratio")
    k = known.ravel()
    val = np.asarray(bc.value, float).ravel()
    A = np.where(k[None, :], -mats.G / gmod, mats.H)
    b = -mats.H[:, k] @ val[k] + mats.G[:, ~k] @ val[~k] / gmod
    x = solve_system(A, b)
    u = np.where(k, val, x).reshape(n, 2)
    t = np.where(k, x, val).reshape(n, 2)
    return BemSolution(mesh, u, t, float(nu), gmod, mats.length_scale)
