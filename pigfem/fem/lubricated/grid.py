"""The film grid on a body's boundary: node order along the surface path, the nodal
gradient along the wall and the placement of film rows among the body's DOFs."""

from __future__ import annotations

import numpy as np
from scipy import sparse

from pigfem.core.errors import InputError

__all__ = ["gradient_matrix", "path_order", "place_columns"]


def path_order(mesh, facets, X, t):
    """Node order along the boundary path of ``facets``, running towards ``+t`` [-].

    The film grid follows the surface (rim, corner, front face), not the wall coordinate
    of the reference nodes, which can repeat (a face normal to the wall).
    """
    edges = mesh.facets[:, facets]
    verts, counts = np.unique(edges, return_counts=True)
    if np.any(counts > 2):
        raise InputError("the film boundary branches; it must be one open path")
    ends = verts[counts == 1]
    if ends.size != 2:
        raise InputError("the film boundary must be one open path of facets")
    nxt = {}
    for a, b in edges.T:
        nxt.setdefault(int(a), []).append(int(b))
        nxt.setdefault(int(b), []).append(int(a))
    chain, prev = [int(ends[0])], None
    while len(chain) < verts.size:
        cand = [v for v in nxt[chain[-1]] if v != prev]
        prev = chain[-1]
        chain.append(cand[0])
    P = mesh.p[:, chain]
    if t @ (P[:, -1] - P[:, 0]) < 0:
        P = P[:, ::-1]
    L = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(P, axis=1), axis=0))])
    M = 0.5 * (P[:, 1:] + P[:, :-1])
    dv = np.linalg.norm(X[:, :, None] - P[:, None, :], axis=0)
    dm = np.linalg.norm(X[:, :, None] - M[:, None, :], axis=0)
    at_vertex = dv.min(axis=1) <= dm.min(axis=1)
    param = np.where(
        at_vertex, L[np.argmin(dv, axis=1)], 0.5 * (L[1:] + L[:-1])[np.argmin(dm, axis=1)]
    )
    order = np.argsort(param, kind="stable")
    if np.any(np.diff(param[order]) <= 0):
        raise InputError("internal: two film nodes at one place on the boundary path")
    return order


def place_columns(M, cols, ncols):
    """A sparse matrix with the columns of ``M`` moved to the global indices ``cols``."""
    M = M.tocoo()
    return sparse.csr_matrix((M.data, (M.row, cols[M.col])), shape=(M.shape[0], ncols))


def gradient_matrix(s, window=slice(None)):
    """Second-order nodal ``d/ds`` on a non-uniform grid (one-sided at the ends), on the
    nodes of ``window`` (zero rows and columns elsewhere)."""
    n_all = s.size
    idx = np.arange(n_all)[window]
    s = s[window]
    n = s.size
    hl = s[1:-1] - s[:-2]
    hr = s[2:] - s[1:-1]
    i = np.arange(1, n - 1)
    rows = np.concatenate([i, i, i, [0, 0, n - 1, n - 1]])
    cols = np.concatenate([i - 1, i, i + 1, [0, 1, n - 2, n - 1]])
    d0, d1 = 1.0 / (s[1] - s[0]), 1.0 / (s[-1] - s[-2])
    vals = np.concatenate(
        [
            -hr / (hl * (hl + hr)),
            (hr - hl) / (hl * hr),
            hl / (hr * (hl + hr)),
            [-d0, d0, -d1, d1],
        ]
    )
    return sparse.csr_matrix((vals, (idx[rows], idx[cols])), shape=(n_all, n_all))
