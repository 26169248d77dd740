"""Tests of pigfem.mesh.data: element quality and the mesh files a MeshResult writes."""

import math

import numpy as np
import pytest

pytest.importorskip("gmsh")
skfem = pytest.importorskip("skfem")

from pigfem.core.sealing_disk import get_disk  # noqa: E402
from pigfem.mesh import geometry as pm  # noqa: E402
from pigfem.mesh.data import min_angles_deg  # noqa: E402


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("PIGFEM_MESH_CACHE", str(tmp_path / "cache"))
    return tmp_path / "cache"


def test_min_angles():
    p = np.array([[0.0, 1.0, 0.5, 0.0], [0.0, 0.0, math.sqrt(3) / 2, 1.0]])
    assert min_angles_deg(p, np.array([[0], [1], [2]]))[0] == pytest.approx(60.0)
    assert min_angles_deg(p, np.array([[0], [1], [3]]))[0] == pytest.approx(45.0)
    sq = np.array([[0.0, 1.0, 1.0, 0.0], [0.0, 0.0, 1.0, 1.0]])
    assert min_angles_deg(sq, np.arange(4)[:, None])[0] == pytest.approx(90.0)


def test_write_round_trip_keeps_tags(cache, tmp_path):
    res = pm.disk_mesh(get_disk("bh-53", chamfer=0.001), size=0.004, refine=1)
    path = res.write(tmp_path / "disk.msh")
    loaded = skfem.MeshTri.load(str(path))
    assert set(loaded.boundaries) == set(res.mesh.boundaries)
    for k, f in res.mesh.boundaries.items():
        a = np.sort(np.sort(res.mesh.facets[:, f], axis=0), axis=1)
        b = np.sort(np.sort(loaded.facets[:, loaded.boundaries[k]], axis=0), axis=1)
        assert np.array_equal(a, b), k
    # node coordinates of a 0.16 m disk through the text file: its 16 significant digits
    np.testing.assert_allclose(loaded.p, res.mesh.p, rtol=0, atol=1e-15 * 0.1615)
    vtu = res.write(tmp_path / "disk.vtu")
    assert vtu.stat().st_size > 0
