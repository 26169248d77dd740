"""``pigfem bench bem-dense``: pigfem's BEM assembly beside a plain dense reference assembly.

The reference assembles the same ``G`` and ``H`` as :func:`pigfem.bem.assembly.assemble` the
straightforward way: the Kelvin kernels :func:`pigfem.bem.kelvin.kelvin_U` and
:func:`pigfem.bem.kelvin.kelvin_T`, each evaluated once on the full (collocation node x
element x Gauss point) array, pigfem's rules per pair (the 3-point rule on every pair, then
4 points on the gathered far pairs closer than :data:`pigfem.bem.quadrature.DISTANT_RATIO`
element lengths and 12 points on the mid pairs), and ``numpy.add.at`` to scatter the element
integrals to their nodes. The near-singular and singular pairs are integrated with pigfem's
own functions (the graded rule of :func:`pigfem.bem.quadrature.integrate_pairs`, the
closed-form ``ln r`` integral of the node's own elements), so the two assemblies differ only in
how the far field is organised: pigfem works in row blocks of about ``2**17`` quadrature points,
evaluates ``U`` and ``T`` in one pass (:func:`pigfem.bem.kelvin.kelvin_UT`) and scatters by
one sparse product per block. The solves differ too: pigfem's column-equilibrated LU with a
condition check (:func:`pigfem.bem.assembly.solve_system`) against a bare
``numpy.linalg.solve``.
"""

from __future__ import annotations

import statistics
import time

import numpy as np

__all__ = ["BENCH_NODES", "REPEAT", "bench", "dense_assemble", "system"]

#: boundary node counts of the benchmark
BENCH_NODES = (300, 600, 1200)
#: timed repetitions per assembly and solve (the median is reported)
REPEAT = 3


def dense_assemble(mesh, nu: float, length_scale: float | None = None):
    """``G`` and ``H`` of the BEM by whole-array expressions (the reference assembly).

    Parameters
    ----------
    mesh : pigfem.bem.geometry.BoundaryMesh
        The boundary [m].
    nu : float
        Poisson's ratio [-], up to and including 0.5.
    length_scale : float, optional
        Length [m] in ``ln(r / length_scale)``; default, as pigfem, twice the diameter.

    Returns
    -------
    pigfem.bem.assembly.BemMatrices
        ``G`` per unit shear modulus [m] and ``H`` [-], shape (2N, 2N).

    Notes
    -----
    Per pair of collocation node :math:`x_0` and element :math:`e` with Gauss points
    :math:`\\xi_q`, weights :math:`w_q` and length :math:`L_e`:

    .. math:: \\hat G_{e k} = \\sum_q w_q \\frac{L_e}{2} N_k(\\xi_q)\\, U(x_q - x_0), \\qquad
              \\hat H_{e k} = \\sum_q w_q \\frac{L_e}{2} N_k(\\xi_q)\\, T(x_q - x_0)

    summed into the columns of the element's nodes; the diagonal blocks of ``H`` follow
    from rigid-body motion, :math:`H_{ii} = -\\sum_{n \\ne i} H_{in}` (Brebbia, Telles &
    Wrobel 1984, Sec. 11.5). Memory grows as :math:`N M Q`: about 0.2 GB per kernel at
    1,200 nodes.
    """
    from pigfem.bem.assembly import BemMatrices, _singular_G
    from pigfem.bem.kelvin import check_nu, kelvin_T, kelvin_U, kelvin_UT
    from pigfem.bem.quadrature import (
        DISTANT_RATIO,
        classify,
        distance_to_elements,
        integrate_pairs,
        pair_rule,
    )

    nu = check_nu(nu)
    ls = 2.0 * mesh.diameter if length_scale is None else float(length_scale)
    n, m = mesh.n_nodes, mesh.n_elements
    x0 = mesh.nodes
    a, b = mesh.ends[:, 0], mesh.ends[:, 1]
    normal = mesh.element_normals
    jac = 0.5 * mesh.lengths
    ii, ee = np.repeat(np.arange(n), m), np.tile(np.arange(m), n)
    dist, xfoot = distance_to_elements(mesh, x0[ii], ee)
    cls = classify(dist, mesh.lengths[ee], allow_on_element=True)

    def weights(xq, wq, elems):
        """``w_q L/2 N_k(xi_q)`` of each element, shape (..., Q, 2)."""
        xk = mesh.xi[elems]
        n2 = (xq - xk[..., :1]) / (xk[..., 1:] - xk[..., :1])
        wj = wq * jac[elems][..., None]
        return np.stack([(1.0 - n2) * wj, n2 * wj], axis=-1)

    # the distant rule on every pair: (node, element, Gauss point) arrays
    xq, wq = pair_rule("distant")
    xg = a[:, None] + (b - a)[:, None] * (0.5 * (1.0 + xq))[None, :, None]  # (M, Q, 2)
    r = xg[None] - x0[:, None, None]  # (N, M, Q, 2)
    wk = weights(xq[None], wq[None], np.arange(m))  # (M, Q, 2)
    Ge = np.einsum("mqk,nmqlj->nmklj", wk, kelvin_U(r, nu, ls))
    He = np.einsum("mqk,nmqlj->nmklj", wk, kelvin_T(r, normal[None, :, None], nu))
    Ge, He = Ge.reshape(n * m, 2, 2, 2), He.reshape(n * m, 2, 2, 2)
    # the far rule on the closer far pairs, the mid rule on the mid pairs
    closer_far = (cls == 0) & (dist < DISTANT_RATIO * mesh.lengths[ee])
    for sel, kind in ((closer_far, "far"), (cls == 1, "mid")):
        sel = np.flatnonzero(sel)
        xq, wq = pair_rule(kind)
        e = ee[sel]
        xg = a[e, None] + (b - a)[e, None] * (0.5 * (1.0 + xq))[None, :, None]  # (P, Q, 2)
        r = xg - x0[ii[sel], None]
        wk = weights(xq[None], wq[None], e)
        Ge[sel] = np.einsum("pqk,pqlj->pklj", wk, kelvin_U(r, nu, ls))
        He[sel] = np.einsum("pqk,pqlj->pklj", wk, kelvin_T(r, normal[e, None], nu))
    # near and singular pairs: pigfem's graded rule and closed form
    sel = np.flatnonzero(cls == 2)
    xq, wq = pair_rule("near", xfoot[sel])
    near = integrate_pairs(
        mesh, x0[ii[sel]], ee[sel], xq, wq, lambda r, nr: kelvin_UT(r, nr, nu, ls)
    )
    Ge[sel], He[sel] = near[:, :, 0], near[:, :, 1]
    own = mesh.conn[ee] == ii[:, None]
    pair, local = np.nonzero(own)
    Ge[pair] = _singular_G(mesh, ee[pair], local, nu, ls)
    He[pair, local] = 0.0  # the strongly singular part: from the rigid-body identity
    G = np.zeros((n, 2, n, 2))
    H = np.zeros((n, 2, n, 2))
    Ge, He = Ge.reshape(n, m, 2, 2, 2), He.reshape(n, m, 2, 2, 2)
    for k in range(2):
        cols = (slice(None), slice(None), mesh.conn[:, k])
        np.add.at(G, cols, Ge[:, :, k].transpose(0, 2, 1, 3))
        np.add.at(H, cols, He[:, :, k].transpose(0, 2, 1, 3))
    idx = np.arange(n)
    H[idx, :, idx, :] = -H.sum(axis=2)
    return BemMatrices(G.reshape(2 * n, -1), H.reshape(2 * n, -1), nu, ls)


def system(mats, known, value, gmod: float):
    """The mixed system ``A x = b`` of :func:`pigfem.bem.assembly.solve`.

    Parameters
    ----------
    mats : pigfem.bem.assembly.BemMatrices
        ``G`` [m] and ``H`` [-].
    known : numpy.ndarray of bool, shape (N, 2)
        Where the displacement is prescribed.
    value : numpy.ndarray, shape (N, 2)
        Prescribed displacement [m] or traction [Pa].
    gmod : float
        Shear modulus [Pa].

    Returns
    -------
    A : numpy.ndarray, shape (2N, 2N)
    b : numpy.ndarray, shape (2N,)
        Columns of unknown tractions scaled by ``1/gmod``; ``b`` in metres.
    """
    k = np.asarray(known, bool).ravel()
    val = np.asarray(value, float).ravel()
    A = np.where(k[None, :], -mats.G / gmod, mats.H)
    b = -mats.H[:, k] @ val[k] + mats.G[:, ~k] @ val[~k] / gmod
    return A, b


def _timed(fn, repeat):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def bench(nodes=BENCH_NODES, repeat: int = REPEAT) -> dict:
    """Assembly and solve time of pigfem's BEM and of the dense reference (Table 6.1).

    Parameters
    ----------
    nodes : sequence of int
        Approximate boundary node counts of the exact-data cantilever.
    repeat : int
        Timed repetitions of each assembly and solve (medians).

    Returns
    -------
    dict
        Lists over the node counts: ``nodes``; ``pigfem_assembly_s``, ``dense_assembly_s``,
        ``pigfem_solve_s``, ``dense_solve_s`` [s] (medians); ``dense_over_pigfem_assembly``
        and ``dense_over_pigfem_solve`` (time ratios); ``G_max_rel_diff`` and
        ``H_max_rel_diff`` (max entry difference over the max entry [-]) and
        ``u_max_rel_diff``, ``t_max_rel_diff`` of the boundary displacements and tractions
        of the two solutions [-]: round-off where the two assemblies agree.

    Notes
    -----
    The codes are timed alternately (pigfem, reference, pigfem, ...) in one process. Both
    solves are LAPACK ``getrf``/``getrs``; pigfem's adds the column scaling and a
    ``gecon`` condition estimate.
    """
    from pigfem.bem.assembly import assemble, shear_modulus, solve_system
    from pigfem.bem.beam import TABLE_6_1, cantilever_mesh, exact_boundary_conditions

    pb = TABLE_6_1
    gmod = shear_modulus(pb.E, pb.nu)
    keys = (
        "nodes",
        "pigfem_assembly_s",
        "dense_assembly_s",
        "pigfem_solve_s",
        "dense_solve_s",
        "G_max_rel_diff",
        "H_max_rel_diff",
        "u_max_rel_diff",
        "t_max_rel_diff",
    )
    out: dict = {k: [] for k in keys}
    for n in nodes:
        mesh = cantilever_mesh(pb, n)
        bc = exact_boundary_conditions(pb, mesh)
        ta = {"pigfem": [], "dense": []}
        ts = {"pigfem": [], "dense": []}
        for _ in range(repeat):
            t, mp = _timed(lambda mesh=mesh: assemble(mesh, pb.nu), 1)
            ta["pigfem"].append(t)
            t, md = _timed(lambda mesh=mesh: dense_assemble(mesh, pb.nu), 1)
            ta["dense"].append(t)
            Ap, bp = system(mp, bc.displacement_known, bc.value, gmod)
            Ad, bd = system(md, bc.displacement_known, bc.value, gmod)
            t, xp = _timed(lambda Ap=Ap, bp=bp: solve_system(Ap, bp), 1)
            ts["pigfem"].append(t)
            t, xd = _timed(lambda Ad=Ad, bd=bd: np.linalg.solve(Ad, bd), 1)
            ts["dense"].append(t)
        k = bc.displacement_known.ravel()
        val = bc.value.ravel()
        u_p, u_d = np.where(k, val, xp), np.where(k, val, xd)
        t_p, t_d = np.where(k, xp, val), np.where(k, xd, val)
        out["nodes"].append(mesh.n_nodes)
        for code in ("pigfem", "dense"):
            out[f"{code}_assembly_s"].append(statistics.median(ta[code]))
            out[f"{code}_solve_s"].append(statistics.median(ts[code]))
        out["G_max_rel_diff"].append(_rel(md.G, mp.G))
        out["H_max_rel_diff"].append(_rel(md.H, mp.H))
        out["u_max_rel_diff"].append(_rel(u_d, u_p))
        out["t_max_rel_diff"].append(_rel(t_d, t_p))
    out["dense_over_pigfem_assembly"] = [
        d / p for d, p in zip(out["dense_assembly_s"], out["pigfem_assembly_s"], strict=True)
    ]
    out["dense_over_pigfem_solve"] = [
        d / p for d, p in zip(out["dense_solve_s"], out["pigfem_solve_s"], strict=True)
    ]
    return out


def _rel(x, ref) -> float:
    """Max entry difference over the max entry of the reference [-]."""
    return float(np.abs(x - ref).max() / np.abs(ref).max())
