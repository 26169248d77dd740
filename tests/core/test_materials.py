import numpy as np
import pytest

from pigfem.core import materials as mat
from pigfem.core.errors import InputError

#: Treloar fit range fixed so the oracle comparison is meaningful (MR cannot follow the upturn)
TRELOAR_MAX_STRETCH = 3.5
#: two least-squares solvers on a well-conditioned 2-column problem: round-off (relative)
TOL_LSTSQ = 1e-9
#: a conversion and its inverse (E, nu <-> Mooney-Rivlin constants, Shore <-> E): round-off
ROUND_TRIP = 1e-12


def test_linear_elastic_moduli():
    m = mat.LinearElastic(12.25e6, 0.45)
    lam, mu = m.lame
    assert mu == pytest.approx(12.25e6 / 2.9)
    assert lam == pytest.approx(12.25e6 * 0.45 / (1.45 * 0.1))
    assert m.bulk_modulus == pytest.approx(lam + 2 * mu / 3)
    assert m.E_plane_strain == pytest.approx(12.25e6 / (1 - 0.45**2))


@pytest.mark.parametrize("nu", [0.5, 0.6, -1.0])
def test_nu_out_of_range(nu):
    with pytest.raises(InputError, match="nu"):
        mat.LinearElastic(1e6, nu)


def test_mooney_rivlin_small_strain_round_trip():
    m = mat.MooneyRivlin.from_small_strain(12.25e6, 0.45, ratio=0.25)
    assert m.E == pytest.approx(12.25e6, rel=ROUND_TRIP)
    assert m.nu == pytest.approx(0.45, rel=ROUND_TRIP, abs=0)
    assert m.C01 / m.C10 == pytest.approx(0.25)
    inc = mat.MooneyRivlin(1e6, 0.2e6, float("inf"))
    assert inc.nu == 0.5 and inc.E == pytest.approx(3 * 2.4e6)
    with pytest.raises(InputError):
        mat.MooneyRivlin(-1.0, 0.5, 1e9)
    with pytest.raises(InputError):
        mat.MooneyRivlin(1.0, 0.5, -1e9)


def test_neo_hooke_from_e_nu():
    m = mat.NeoHooke.from_E_nu(3e6, 0.49)
    assert m.shear_modulus == pytest.approx(3e6 / 2.98)


def test_shore_relations_invert_and_refuse_bad_input():
    s = np.array([60.0, 75.0, 90.0])
    np.testing.assert_allclose(mat.shore_from_E_bs(mat.shore_to_E_bs(s)), s, rtol=ROUND_TRIP)
    assert np.all(np.diff(mat.shore_to_E_gent(s)) > 0)
    for bad in (0.0, 100.0, float("nan")):
        with pytest.raises(InputError):
            mat.shore_to_E_gent(bad)


def test_fit_recovers_known_constants():
    rng = np.random.default_rng(1)
    lam = np.linspace(1.0, 3.0, 25)
    p = mat.mooney_rivlin_uniaxial(lam, 0.35e6, 0.08e6)
    fit = mat.fit_mooney_rivlin(lam, p)
    assert fit.C10 == pytest.approx(0.35e6, rel=1e-10)
    assert fit.C01 == pytest.approx(0.08e6, rel=1e-9)
    noisy = mat.fit_mooney_rivlin(lam, p + rng.normal(0, 1e3, lam.size))
    assert noisy.C10 == pytest.approx(0.35e6, rel=0.02)


def test_fit_treloar_against_numpy_lstsq_oracle():
    lam, p = mat.load_treloar()
    assert lam.size > 20 and p.max() > 1e6  # in Pa
    fit = mat.fit_mooney_rivlin(lam, p, max_stretch=TRELOAR_MAX_STRETCH)
    keep = lam <= TRELOAR_MAX_STRETCH
    g = 2 * (lam[keep] - lam[keep] ** -2)
    oracle = np.linalg.lstsq(np.column_stack([g, g / lam[keep]]), p[keep], rcond=None)[0]
    np.testing.assert_allclose([fit.C10, fit.C01], oracle, rtol=TOL_LSTSQ)
    assert fit.n_points == int(keep.sum())
    # natural rubber: the small-strain shear modulus 2 (C10 + C01) is a few tenths of a MPa
    assert 0.2e6 < 2 * (fit.C10 + fit.C01) < 1.0e6
    # the fit depends on the range: the full range gives different constants
    full = mat.fit_mooney_rivlin(lam, p)
    assert abs(full.C01 - fit.C01) > 1e-3 * abs(fit.C01)


def test_fit_bad_input():
    with pytest.raises(InputError):
        mat.fit_mooney_rivlin([1.0, 1.0], [0.0, 0.0])
    with pytest.raises(InputError):
        mat.fit_mooney_rivlin([1.1, 1.2], [1.0])


def test_default_mooney_rivlin_small_strain_moduli():
    mr = mat.default_mooney_rivlin()
    assert mr.E == pytest.approx(12.25e6, rel=ROUND_TRIP)
    assert mr.nu == pytest.approx(0.45, rel=ROUND_TRIP, abs=0)
    assert mr.C01 / mr.C10 == pytest.approx(0.25)
