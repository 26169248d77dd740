"""Speed of the BEM: assembly (expected ~N^2) and dense LU solve (~N^3) against node count."""

from __future__ import annotations

import time

import numpy as np

__all__ = ["BENCH_NODES", "FIT_FROM", "bench"]

#: node counts of the benchmark (the 1,000-node rung is the target: under 2 s in total)
BENCH_NODES = (125, 250, 500, 1000, 2000)
#: exponents are fitted over rungs from this node count up (below it, fixed costs dominate)
FIT_FROM = 500


def bench(nodes=BENCH_NODES) -> dict:
    """Time assembly and solve of the Table 6.1 cantilever against the node count.

    Parameters
    ----------
    nodes : sequence of int
        Approximate boundary node counts.

    Returns
    -------
    dict
        ``nodes``, ``assembly_s``, ``solve_s``, ``total_s`` (lists), the fitted exponents
        ``assembly_exponent`` and ``solve_exponent`` (log-log slope over the rungs from
        ``FIT_FROM`` nodes), and ``crossover_nodes``: where the fitted solve time overtakes
        assembly (None if it does not within the fits).

    Notes
    -----
    Assembly evaluates ``O(N M Q)`` kernel values (``M ~ N`` elements, ``Q`` Gauss points),
    LU factorization costs ``(2/3) (2N)^3`` flops, so the solve overtakes assembly at large
    ``N``; the cross-over comes from the two fitted power laws. On an oversubscribed machine
    OpenBLAS threads spin and small LU solves slow down by orders of magnitude; run with
    ``OPENBLAS_NUM_THREADS=1`` for reproducible figures.
    """
    from pigfem.bem.assembly import assemble, solve_system
    from pigfem.bem.beam import TABLE_6_1, cantilever_mesh, exact_boundary_conditions

    pb = TABLE_6_1
    rows = []
    for n in nodes:
        mesh = cantilever_mesh(pb, n)
        bc = exact_boundary_conditions(pb, mesh)
        t0 = time.perf_counter()
        mats = assemble(mesh, pb.nu)
        t1 = time.perf_counter()
        k = bc.displacement_known.ravel()
        A = np.where(k[None, :], -mats.G, mats.H)
        solve_system(A, A.sum(axis=1))
        t2 = time.perf_counter()
        rows.append((mesh.n_nodes, t1 - t0, t2 - t1))
    n_arr, ta, ts = (np.array(c, dtype=float) for c in zip(*rows, strict=True))
    fit = n_arr >= FIT_FROM if np.count_nonzero(n_arr >= FIT_FROM) >= 2 else n_arr > 0
    pa = np.polyfit(np.log(n_arr[fit]), np.log(ta[fit]), 1)
    ps = np.polyfit(np.log(n_arr[fit]), np.log(ts[fit]), 1)
    crossover = None
    if ps[0] > pa[0]:
        crossover = float(np.exp((pa[1] - ps[1]) / (ps[0] - pa[0])))
    return {
        "nodes": n_arr.astype(int).tolist(),
        "assembly_s": ta.tolist(),
        "solve_s": ts.tolist(),
        "total_s": (ta + ts).tolist(),
        "assembly_exponent": float(pa[0]),
        "solve_exponent": float(ps[0]),
        "crossover_nodes": crossover,
    }
