"""Boundary meshes of polygons (pigfem.bem.geometry)."""

import numpy as np
import pytest

from pigfem.bem.geometry import graded_breaks, polygon_mesh
from pigfem.core.errors import GeometryError, InputError


def test_graded_breaks_and_corner_nodes():
    s = graded_breaks(4, 8.0)
    d = np.diff(s)
    assert s[0] == 0 and s[-1] == 1 and d[-1] / d[0] == pytest.approx(8.0)
    mesh = polygon_mesh([[0, 0], [1, 0], [1, 1], [0, 1]], 5)
    corners = mesh.vertices
    dist = np.linalg.norm(mesh.nodes[:, None] - corners[None], axis=-1)
    assert dist.min() > 0.05  # no node at a corner
    np.testing.assert_allclose(mesh.normals[mesh.nodes_on(0)], [[0, -1]] * 5)


def test_bad_polygons_raise_named_errors():
    with pytest.raises(GeometryError, match="counter-clockwise"):
        polygon_mesh([[0, 0], [0, 1], [1, 1], [1, 0]], 3)
    with pytest.raises(GeometryError, match="intersect"):
        polygon_mesh([[0, 0], [1, 1], [1, 0], [0, 1], [-1, 0.5]], 3)
    with pytest.raises(InputError, match="at least 2 nodes"):
        polygon_mesh([[0, 0], [1, 0], [0, 1]], [3, 1, 3])
