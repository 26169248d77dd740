import numpy as np
import pytest

from pigfem.core import sealing_disk as dk
from pigfem.core.errors import GeometryError, InputError

#: the thesis's clamping rates (four digits) give its spacer radii to 0.1 mm
SPACER_TOL = 1e-4


def test_thesis_disks_match_spacer_diameters():
    assert dk.get_disk("bh-53").rp == pytest.approx(dk.SPACER_172 / 2, abs=SPACER_TOL)
    assert dk.get_disk("bh-62").rp == pytest.approx(dk.SPACER_2012 / 2, abs=SPACER_TOL)
    assert dk.get_disk("rosen-75").clamping == pytest.approx(0.558, abs=1e-3)
    assert dk.get_disk("rosen-75-13mm").t == 0.013
    assert dk.get_disk_spec("bh-53").E_fit == pytest.approx(17.7625e6)
    assert set(dk.disk_names()) == {
        "bh-53",
        "bh-62",
        "bh-76",
        "rosen-75",
        "rosen-65",
        "rosen-75-13mm",
    }


def test_oversize_round_trip_and_thesis_experiment_values():
    d = dk.get_disk("bh-53")
    r = d.pipe_radius(np.array([0.9, 1.9, 2.8]))
    np.testing.assert_allclose(d.oversize_pct(r), [0.9, 1.9, 2.8], rtol=1e-13)
    # the thesis's experiment: 1.5 and 8.6 mm radial displacement give 0.9 and 5.6 %
    np.testing.assert_allclose(
        d.oversize_from_rim_displacement([1.5e-3, 8.6e-3]), [0.9, 5.6], atol=0.05
    )
    assert isinstance(d.pipe_radius(1.0), float)


def test_force_conversions():
    r, fw, mu = 0.16, 1000.0, 0.3
    assert dk.fcirc(fw, r) == pytest.approx(160.0)
    assert dk.fwall(160.0, r) == pytest.approx(fw)
    assert dk.fwall_total(fw, r) == pytest.approx(2 * np.pi * 160.0)
    assert dk.ffriction(fw, mu) == pytest.approx(300.0)
    assert dk.faxial(fw, r, mu) == pytest.approx(2 * np.pi * r * 300.0)
    assert dk.mu_from_forces(dk.faxial(fw, r, mu), dk.fcirc(fw, r)) == pytest.approx(mu)
    with pytest.raises(InputError):
        dk.mu_from_forces(1.0, 0.0)


@pytest.mark.parametrize(
    "kw",
    [
        {"t": 0.0},
        {"t": -0.01},
        {"clamping": 1.0},
        {"clamping": 0.2},  # rp below ri
        {"chamfer": 0.015},
        {"chamfer": -0.001},
        {"ri": 0.0},
        {"edge_radius": -0.001},
        {"edge_radius": 0.0075},  # t / 2: the arc would reach the back half
        {"edge_radius": 0.002, "chamfer": 0.001},  # one worn edge or the other
    ],
)
def test_bad_geometry_is_refused(kw):
    base = {"rs": 0.1615, "ri": 0.0585, "t": 0.015, "clamping": 0.5325}
    with pytest.raises(GeometryError):
        dk.SealingDisk(**{**base, **kw})


def test_bad_values():
    with pytest.raises(InputError):
        dk.SealingDisk(rs=float("nan"), ri=0.05, t=0.01, clamping=0.5)
    with pytest.raises(InputError, match="unknown disk"):
        dk.get_disk("nope")
    d = dk.get_disk("bh-53")
    with pytest.raises(InputError):
        d.pipe_radius(0.0)
    with pytest.raises(GeometryError):
        d.pipe_radius(100.0)


def test_edge_radius_is_a_field_like_the_chamfer():
    d = dk.get_disk("bh-53", edge_radius=0.005)
    assert (d.edge_radius, d.chamfer) == (0.005, 0.0)
    assert dk.get_disk("bh-53").edge_radius == 0.0
