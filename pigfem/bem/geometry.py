"""Boundary meshes of closed polygons: linear elements, per-edge node counts and grading.

Each polygon edge is a chain of straight linear elements. Corners are handled with
*discontinuous* corner elements: the element touching a corner keeps its geometric end at the
corner but carries its node a fraction ``corner_offset`` of its length inside, so the two edges
meeting at a corner have separate nodes. Tractions can then jump at a corner, the outward
normal is unique at every node, and no collocation point sits at a corner (where the free term
would depend on the angle and a double node would give two identical equations).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pigfem.core.errors import GeometryError, InputError

__all__ = ["BoundaryMesh", "graded_breaks", "polygon_mesh"]

#: default fraction of the corner element's length between the corner and its node
CORNER_OFFSET = 0.25


@dataclass(frozen=True, eq=False)
class BoundaryMesh:
    """A closed polygonal boundary discretized by straight linear elements.

    Attributes
    ----------
    vertices : ndarray, shape (V, 2)
        Polygon corners [m], counter-clockwise (the body lies to the left).
    ends : ndarray, shape (M, 2, 2)
        Geometric end points of every element [m].
    conn : ndarray of int, shape (M, 2)
        The two nodes carried by every element.
    xi : ndarray, shape (M, 2)
        Local coordinate in [-1, 1] of the two nodes on their element (-1 and 1 for a
        continuous element; moved inside at a corner).
    nodes : ndarray, shape (N, 2)
        Node (collocation point) positions [m].
    edge_of_element, edge_of_node : ndarray of int
        Polygon edge index of each element and node.
    """

    vertices: np.ndarray
    ends: np.ndarray
    conn: np.ndarray
    xi: np.ndarray
    nodes: np.ndarray
    edge_of_element: np.ndarray
    edge_of_node: np.ndarray

    @property
    def n_nodes(self) -> int:
        """Number of nodes ``N`` (the system has ``2 N`` unknowns)."""
        return int(self.nodes.shape[0])

    @property
    def n_elements(self) -> int:
        """Number of elements ``M``."""
        return int(self.conn.shape[0])

    @property
    def lengths(self) -> np.ndarray:
        """Element lengths [m], shape (M,)."""
        d = self.ends[:, 1] - self.ends[:, 0]
        return np.hypot(d[:, 0], d[:, 1])

    @property
    def element_normals(self) -> np.ndarray:
        """Outward unit normals of the elements, shape (M, 2)."""
        d = self.ends[:, 1] - self.ends[:, 0]
        return np.stack([d[:, 1], -d[:, 0]], axis=1) / self.lengths[:, None]

    @property
    def element_tangents(self) -> np.ndarray:
        """Unit tangents along the counter-clockwise traversal, shape (M, 2)."""
        d = self.ends[:, 1] - self.ends[:, 0]
        return d / self.lengths[:, None]

    @property
    def normals(self) -> np.ndarray:
        """Outward unit normal at every node (nodes never sit at corners), shape (N, 2)."""
        edge_n = _edge_normals(self.vertices)
        return edge_n[self.edge_of_node]

    @property
    def diameter(self) -> float:
        """Largest vertex-to-vertex distance [m]."""
        d = self.vertices[:, None, :] - self.vertices[None, :, :]
        return float(np.sqrt((d**2).sum(-1)).max())

    def nodes_on(self, edges) -> np.ndarray:
        """Indices of the nodes on the given polygon edge(s)."""
        return np.flatnonzero(np.isin(self.edge_of_node, np.atleast_1d(edges)))

    def shape(self, xi: np.ndarray) -> np.ndarray:
        """Linear shape functions of every element at local coordinates ``xi``.

        Parameters
        ----------
        xi : ndarray, shape (M, Q) or broadcastable
            Local coordinates in [-1, 1].

        Returns
        -------
        ndarray, shape (M, Q, 2)
        """
        x1 = self.xi[:, 0:1]
        x2 = self.xi[:, 1:2]
        n2 = (xi - x1) / (x2 - x1)
        return np.stack([1.0 - n2, n2], axis=-1)


def graded_breaks(n_elements: int, grading: float) -> np.ndarray:
    """Break points in [0, 1] of ``n_elements`` segments in geometric progression.

    Parameters
    ----------
    n_elements : int
        Number of segments (>= 1).
    grading : float
        Ratio of the last segment's length to the first's (> 0); 1 is uniform, > 1 refines
        towards 0, < 1 towards 1.

    Returns
    -------
    ndarray, shape (n_elements + 1,)
    """
    if n_elements < 1:
        raise InputError(f"an edge needs at least one element, got {n_elements}")
    if not (np.isfinite(grading) and grading > 0):
        raise InputError(f"grading must be a positive number, got {grading}")
    if n_elements == 1 or abs(grading - 1.0) < 1e-12:
        return np.linspace(0.0, 1.0, n_elements + 1)
    q = grading ** (1.0 / (n_elements - 1))
    s = np.concatenate([[0.0], np.cumsum(q ** np.arange(n_elements))])
    return s / s[-1]


def _edge_normals(v: np.ndarray) -> np.ndarray:
    d = np.roll(v, -1, axis=0) - v
    return np.stack([d[:, 1], -d[:, 0]], axis=1) / np.hypot(d[:, 0], d[:, 1])[:, None]


def _check_polygon(v: np.ndarray) -> None:
    if v.ndim != 2 or v.shape[1] != 2 or v.shape[0] < 3:
        raise GeometryError(f"a polygon needs at least three (x, y) vertices, got {v.shape}")
    if not np.all(np.isfinite(v)):
        raise GeometryError("polygon vertices must be finite")
    d = np.roll(v, -1, axis=0) - v
    length = np.hypot(d[:, 0], d[:, 1])
    if np.any(length <= 1e-12 * length.max()):
        raise GeometryError("polygon has a zero-length edge (repeated vertex)")
    area = 0.5 * np.sum(v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1])
    if area <= 0:
        raise GeometryError("polygon must be counter-clockwise (body on the left of each edge)")
    # proper intersections between non-adjacent edges (vectorized over edge pairs)
    a, b = v, np.roll(v, -1, axis=0)
    n = len(v)

    def orient(p, q, r):
        return np.sign(
            (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1])
            - (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0])
        )

    ai, bi = a[:, None], b[:, None]
    aj, bj = a[None, :], b[None, :]
    cross = (orient(ai, bi, aj) * orient(ai, bi, bj) < 0) & (
        orient(aj, bj, ai) * orient(aj, bj, bi) < 0
    )
    i, j = np.triu_indices(n, 2)
    adjacent = (j - i) % n == n - 1
    if np.any(cross[i, j] & ~adjacent):
        raise GeometryError("polygon edges intersect (not a simple polygon)")


def polygon_mesh(
    vertices,
    nodes_per_edge,
    grading=None,
    corner_offset: float = CORNER_OFFSET,
) -> BoundaryMesh:
    """Mesh a closed counter-clockwise polygon with linear boundary elements.

    Parameters
    ----------
    vertices : array_like, shape (V, 2)
        Polygon corners [m], counter-clockwise; edge ``e`` runs from vertex ``e`` to ``e + 1``.
    nodes_per_edge : int or sequence of int
        Nodes on each edge (>= 2); the edge gets ``nodes_per_edge - 1`` elements.
    grading : float or sequence of float, optional
        Per edge, ratio of the last element's length to the first's along the edge (1 is
        uniform, default).
    corner_offset : float
        Distance of a corner element's node from the corner, as a fraction of that element's
        length, in (0, 0.5).

    Returns
    -------
    BoundaryMesh
    """
    v = np.asarray(vertices, dtype=float)
    _check_polygon(v)
    n_edges = len(v)
    counts = np.broadcast_to(np.asarray(nodes_per_edge), (n_edges,)).astype(int)
    if np.any(counts < 2):
        raise InputError(f"every edge needs at least 2 nodes, got {counts.tolist()}")
    grades = np.broadcast_to(np.asarray(1.0 if grading is None else grading, float), (n_edges,))
    if not 0.0 < corner_offset < 0.5:
        raise InputError(f"corner_offset must lie in (0, 0.5), got {corner_offset}")

    ends, conn, xi, nodes, eoe, eon = [], [], [], [], [], []
    first = 0
    for e in range(n_edges):  # a loop over the few polygon edges, not over nodes
        p, q = v[e], v[(e + 1) % n_edges]
        s = graded_breaks(counts[e] - 1, grades[e])
        pts = p + s[:, None] * (q - p)
        m = counts[e] - 1
        ends.append(np.stack([pts[:-1], pts[1:]], axis=1))
        c = first + np.arange(m)
        conn.append(np.stack([c, c + 1], axis=1))
        x = np.tile([-1.0, 1.0], (m, 1))
        x[0, 0] = -1.0 + 2.0 * corner_offset
        x[-1, 1] = 1.0 - 2.0 * corner_offset
        xi.append(x)
        node_s = s.copy()
        node_s[0] = s[0] + corner_offset * (s[1] - s[0])
        node_s[-1] = s[-1] - corner_offset * (s[-1] - s[-2])
        nodes.append(p + node_s[:, None] * (q - p))
        eoe.append(np.full(m, e))
        eon.append(np.full(counts[e], e))
        first += counts[e]
    return BoundaryMesh(
        vertices=v,
        ends=np.concatenate(ends),
        conn=np.concatenate(conn),
        xi=np.concatenate(xi),
        nodes=np.concatenate(nodes),
        edge_of_element=np.concatenate(eoe),
        edge_of_node=np.concatenate(eon),
    )
