"""Material models: parameters, small-strain moduli, Shore A conversions, Mooney-Rivlin fits.

The classes here hold parameters and their small-strain equivalents only; stresses and
tangents at quadrature points are evaluated in :mod:`pigfem.fem.constitutive`. Thesis
App. B.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import resources

import numpy as np
from scipy import linalg, special

from pigfem.core.constants import E_THESIS, NU_THESIS
from pigfem.core.errors import InputError

__all__ = [
    "Hencky",
    "LinearElastic",
    "MooneyRivlin",
    "MooneyRivlinFit",
    "NeoHooke",
    "StVenantKirchhoff",
    "default_mooney_rivlin",
    "fit_mooney_rivlin",
    "load_treloar",
    "mooney_rivlin_uniaxial",
    "shore_from_E_bs",
    "shore_to_E_bs",
    "shore_to_E_gent",
]


def _check_positive(name: str, value: float, allow_inf: bool = False) -> None:
    ok_inf = allow_inf and value == math.inf
    if not isinstance(value, (int, float, np.floating, np.integer)) or not (
        ok_inf or (math.isfinite(value) and value > 0)
    ):
        raise InputError(f"{name} must be a finite number > 0, got {value!r}")


def _check_nu(nu: float) -> None:
    if not isinstance(nu, (int, float, np.floating)) or not -1.0 < nu < 0.5:
        raise InputError(
            f"Poisson's ratio nu must lie in (-1, 0.5), got {nu!r}; nu = 0.5 is singular for "
            "an E, nu material (thesis Eq. B.3): use nu close to 0.5 with the mixed u/p "
            "formulation, or an incompressible MooneyRivlin(bulk=inf)"
        )


@dataclass(frozen=True)
class _IsotropicENu:
    """Isotropic material given by Young's modulus ``E`` [Pa] and Poisson's ratio ``nu``."""

    E: float
    nu: float

    def __post_init__(self):
        _check_positive("E", self.E)
        _check_nu(self.nu)

    @property
    def lame(self) -> tuple[float, float]:
        """Lame parameters ``(lambda, mu)`` [Pa]."""
        lam = self.E * self.nu / ((1.0 + self.nu) * (1.0 - 2.0 * self.nu))
        return lam, self.shear_modulus

    @property
    def shear_modulus(self) -> float:
        """``mu = E / (2 (1 + nu))`` [Pa]."""
        return self.E / (2.0 * (1.0 + self.nu))

    @property
    def bulk_modulus(self) -> float:
        """``K = E / (3 (1 - 2 nu))`` [Pa]."""
        return self.E / (3.0 * (1.0 - 2.0 * self.nu))

    @property
    def E_plane_strain(self) -> float:
        """Plane-strain modulus ``E* = E / (1 - nu^2)`` [Pa] (thesis App. D.1)."""
        return self.E / (1.0 - self.nu**2)


@dataclass(frozen=True)
class LinearElastic(_IsotropicENu):
    """Small-strain Hooke material (linearized kinematics).

    Parameters
    ----------
    E : float
        Young's modulus [Pa].
    nu : float
        Poisson's ratio [-], ``-1 < nu < 0.5``.

    Notes
    -----
    Hooke's law, thesis Eq. B.3 (singular at ``nu = 0.5``):

    .. math:: \\sigma = \\lambda \\operatorname{tr}(\\varepsilon) I + 2 \\mu \\varepsilon,
              \\quad \\mu = \\frac{E}{2 (1 + \\nu)},
              \\quad \\lambda = \\frac{E \\nu}{(1 + \\nu)(1 - 2 \\nu)}

    Examples
    --------
    The thesis's linear disk material (Ch. 3.2.1):

    >>> from pigfem.core import LinearElastic
    >>> m = LinearElastic(12.25e6, 0.45)
    >>> round(m.shear_modulus / 1e6, 4), round(m.bulk_modulus / 1e6, 3)
    (4.2241, 40.833)
    """


@dataclass(frozen=True)
class StVenantKirchhoff(_IsotropicENu):
    """Hooke's law between Green-Lagrange strain and second Piola-Kirchhoff stress.

    Notes
    -----
    .. math:: S = \\lambda \\operatorname{tr}(E) I + 2 \\mu E, \\quad E = (C - I)/2

    One of the two usual "linear material with large displacements" models of commercial
    codes; it softens without bound in compression (the stretch-energy has a maximum).
    """


@dataclass(frozen=True)
class Hencky(_IsotropicENu):
    """Hooke's law in logarithmic (Hencky) strain.

    Notes
    -----
    .. math:: \\psi = \\tfrac{\\lambda}{2} (\\operatorname{tr} \\ln U)^2
              + \\mu \\, \\ln U : \\ln U

    The other common "linear elastic + large displacement" model; well behaved in moderate
    compression, unlike St.Venant-Kirchhoff.
    """


@dataclass(frozen=True)
class NeoHooke:
    """Compressible neo-Hooke material.

    Parameters
    ----------
    mu : float
        Shear modulus [Pa].
    bulk : float
        Bulk modulus ``K`` [Pa]; ``inf`` for the incompressible limit (mixed u/p only).

    Notes
    -----
    .. math:: \\psi = \\tfrac{\\mu}{2} (\\bar I_1 - 3) + \\tfrac{K}{2} (J - 1)^2
    """

    mu: float
    bulk: float

    def __post_init__(self):
        _check_positive("mu", self.mu)
        _check_positive("bulk", self.bulk, allow_inf=True)

    @classmethod
    def from_E_nu(cls, E: float, nu: float) -> NeoHooke:
        """The neo-Hooke material with small-strain modulus ``E`` [Pa] and ratio ``nu``."""
        ref = LinearElastic(E, nu)
        return cls(ref.shear_modulus, ref.bulk_modulus)

    @property
    def shear_modulus(self) -> float:
        """Small-strain shear modulus [Pa]."""
        return self.mu

    @property
    def bulk_modulus(self) -> float:
        """Bulk modulus [Pa]."""
        return self.bulk


@dataclass(frozen=True)
class MooneyRivlin:
    """Compressible (or incompressible) Mooney-Rivlin material.

    Parameters
    ----------
    C10, C01 : float
        Mooney-Rivlin constants [Pa]; the small-strain shear modulus ``2 (C10 + C01)`` must
        be positive.
    bulk : float
        Bulk modulus ``K`` [Pa]; ``inf`` for the incompressible material (mixed u/p only).

    Notes
    -----
    Deviatoric invariants :math:`\\bar I_1 = J^{-2/3} I_1`, :math:`\\bar I_2 = J^{-4/3} I_2`:

    .. math:: \\psi = C_{10} (\\bar I_1 - 3) + C_{01} (\\bar I_2 - 3) + \\tfrac{K}{2} (J - 1)^2
    """

    C10: float
    C01: float
    bulk: float

    def __post_init__(self):
        for name in ("C10", "C01"):
            v = getattr(self, name)
            if not isinstance(v, (int, float, np.floating)) or not math.isfinite(v):
                raise InputError(f"{name} must be a finite number, got {v!r}")
        if not self.C10 + self.C01 > 0:
            raise InputError(
                f"Mooney-Rivlin needs C10 + C01 > 0 (positive shear modulus), got "
                f"C10={self.C10}, C01={self.C01}"
            )
        _check_positive("bulk", self.bulk, allow_inf=True)

    @classmethod
    def from_small_strain(cls, E: float, nu: float, ratio: float = 0.25) -> MooneyRivlin:
        """The Mooney-Rivlin material whose small-strain moduli are ``E``, ``nu``.

        Parameters
        ----------
        E : float
            Small-strain Young's modulus [Pa].
        nu : float
            Small-strain Poisson's ratio [-] (sets the bulk modulus).
        ratio : float
            ``C01 / C10`` [-], >= 0 (0 is neo-Hooke).

        Notes
        -----
        .. math:: \\mu = 2 (C_{10} + C_{01}) = \\frac{E}{2 (1 + \\nu)}, \\quad
                  K = \\frac{E}{3 (1 - 2 \\nu)}

        Examples
        --------
        >>> from pigfem.core import MooneyRivlin
        >>> mr = MooneyRivlin.from_small_strain(12.25e6, 0.45, ratio=0.25)
        >>> round(mr.C10 / 1e6, 4), round(mr.C01 / 1e6, 4), round(mr.E / 1e6, 6)
        (1.6897, 0.4224, 12.25)
        """
        if not isinstance(ratio, (int, float, np.floating)) or not 0 <= ratio < math.inf:
            raise InputError(f"ratio C01/C10 must be finite and >= 0, got {ratio!r}")
        ref = LinearElastic(E, nu)
        c10 = ref.shear_modulus / (2.0 * (1.0 + ratio))
        return cls(c10, ratio * c10, ref.bulk_modulus)

    @property
    def shear_modulus(self) -> float:
        """Small-strain shear modulus ``2 (C10 + C01)`` [Pa]."""
        return 2.0 * (self.C10 + self.C01)

    @property
    def bulk_modulus(self) -> float:
        """Bulk modulus [Pa]."""
        return self.bulk

    @property
    def E(self) -> float:
        """Small-strain Young's modulus ``9 K mu / (3 K + mu)`` [Pa]."""
        mu, k = self.shear_modulus, self.bulk
        return 3.0 * mu if k == math.inf else 9.0 * k * mu / (3.0 * k + mu)

    @property
    def nu(self) -> float:
        """Small-strain Poisson's ratio ``(3 K - 2 mu) / (2 (3 K + mu))`` [-]."""
        mu, k = self.shear_modulus, self.bulk
        return 0.5 if k == math.inf else (3.0 * k - 2.0 * mu) / (2.0 * (3.0 * k + mu))


#: C01/C10 of pigfem's assumed Mooney-Rivlin disk material (the thesis does not publish its
#: constants; a ratio typical of filled rubbers and polyurethanes, see default_mooney_rivlin)
MR_RATIO = 0.25


def default_mooney_rivlin(E: float = E_THESIS, nu: float = NU_THESIS, ratio: float = MR_RATIO):
    """pigfem's assumed Mooney-Rivlin disk material (the thesis's constants are unpublished).

    Parameters
    ----------
    E : float
        Small-strain Young's modulus [Pa]; 12.25 MPa is the thesis's linear material.
    nu : float
        Small-strain Poisson's ratio [-].
    ratio : float
        ``C01 / C10`` [-].

    Notes
    -----
    An assumption, not a thesis value: the Mooney-Rivlin material whose small-strain moduli
    equal the thesis's linear material (``E`` 12.25 MPa, ``nu`` 0.45), with
    ``C01/C10 = 0.25``. Pass your own :class:`MooneyRivlin` or fit one to uniaxial data with
    :func:`fit_mooney_rivlin`.

    Examples
    --------
    >>> from pigfem.core.materials import default_mooney_rivlin
    >>> mr = default_mooney_rivlin()
    >>> round(mr.shear_modulus / 1e6, 4), round(mr.nu, 6), mr.C01 / mr.C10
    (4.2241, 0.45, 0.25)
    """
    return MooneyRivlin.from_small_strain(E, nu, ratio)


# ---------------------------------------------------------------- Shore A hardness
def _check_shore(shore) -> np.ndarray:
    s = np.asarray(shore, dtype=float)
    if s.size == 0 or np.any(~np.isfinite(s)) or np.any(s <= 0) or np.any(s >= 100):
        raise InputError(f"Shore A hardness must lie in (0, 100), got {shore!r}")
    return s


def shore_to_E_gent(shore):
    """Young's modulus from Shore A hardness by Gent's relation [Pa].

    Parameters
    ----------
    shore : float or array_like
        Shore A hardness, in (0, 100).

    Notes
    -----
    Thesis Eq. B.1 (Gent 1958), E in MPa:

    .. math:: E = \\frac{0.0981 (56 + 7.62336 S)}{0.137505 (254 - 2.54 S)}

    Examples
    --------
    Thesis Table B.1 (Gent row) in MPa:

    >>> from pigfem.core import shore_to_E_gent
    >>> [round(e / 1e6, 2) for e in shore_to_E_gent([65, 70, 75, 80, 85]).tolist()]
    [4.43, 5.52, 7.05, 9.35, 13.18]
    """
    s = _check_shore(shore)
    e_mpa = 0.0981 * (56.0 + 7.62336 * s) / (0.137505 * (254.0 - 2.54 * s))
    return _scalar_like(shore, 1e6 * e_mpa)


def shore_to_E_bs(shore):
    """Young's modulus from Shore A hardness by the British standard relation [Pa].

    Parameters
    ----------
    shore : float or array_like
        Shore A hardness, in (0, 100).

    Notes
    -----
    Thesis Eq. B.2 (BS 903), E in Pa:

    .. math:: S = 100 \\operatorname{erf}(3.186 \\times 10^{-4} \\sqrt{E}) \\;\\Rightarrow\\;
              E = \\left(\\operatorname{erf}^{-1}(S/100) / 3.186 \\times 10^{-4}\\right)^2

    Examples
    --------
    Thesis Table B.1 (British standard row) in MPa:

    >>> from pigfem.core import shore_to_E_bs
    >>> [round(e / 1e6, 2) for e in shore_to_E_bs([65, 70, 75, 80, 85]).tolist()]
    [4.3, 5.29, 6.52, 8.09, 10.21]
    """
    s = _check_shore(shore)
    return _scalar_like(shore, (special.erfinv(s / 100.0) / 3.186e-4) ** 2)


def shore_from_E_bs(E):
    """Shore A hardness from Young's modulus by the British standard (thesis Eq. B.2).

    Parameters
    ----------
    E : float or array_like
        Young's modulus [Pa], > 0.

    Returns
    -------
    float or numpy.ndarray
        Shore A hardness [-].

    Notes
    -----
    .. math:: S = 100 \\operatorname{erf}(3.186 \\times 10^{-4} \\sqrt{E})

    Examples
    --------
    The inverse of :func:`shore_to_E_bs`:

    >>> from pigfem.core.materials import shore_from_E_bs, shore_to_E_bs
    >>> round(shore_from_E_bs(shore_to_E_bs(75.0)), 6)
    75.0
    """
    e = np.asarray(E, dtype=float)
    if np.any(~np.isfinite(e)) or np.any(e <= 0):
        raise InputError("E must be finite and > 0")
    return _scalar_like(E, 100.0 * special.erf(3.186e-4 * np.sqrt(e)))


# ---------------------------------------------------------------- Mooney-Rivlin fit
def mooney_rivlin_uniaxial(stretch, C10: float, C01: float):
    """Nominal stress of an incompressible Mooney-Rivlin material in uniaxial tension.

    Parameters
    ----------
    stretch : array_like
        Stretch ``lambda`` [-], > 0.
    C10, C01 : float
        Constants [Pa]; the stress comes out in the same unit.

    Notes
    -----
    .. math:: P = 2 (\\lambda - \\lambda^{-2}) (C_{10} + C_{01} / \\lambda)
    """
    lam = np.asarray(stretch, dtype=float)
    return 2.0 * (lam - lam**-2) * (C10 + C01 / lam)


@dataclass(frozen=True)
class MooneyRivlinFit:
    """Result of :func:`fit_mooney_rivlin`: constants [stress unit], RMS residual, range."""

    C10: float
    C01: float
    rms_residual: float
    n_points: int
    max_stretch: float

    def material(self, bulk: float) -> MooneyRivlin:
        """The fitted constants with a bulk modulus ``bulk`` [same unit]."""
        return MooneyRivlin(self.C10, self.C01, bulk)


def fit_mooney_rivlin(stretch, nominal_stress, max_stretch: float | None = None):
    """Least-squares Mooney-Rivlin constants from uniaxial tension data.

    Parameters
    ----------
    stretch : array_like
        Stretch ``lambda`` [-] of each point (>= 1 for tension, > 0 in general).
    nominal_stress : array_like
        Nominal (first Piola) stress [Pa, or any unit: the constants come out in it].
    max_stretch : float, optional
        Fit only points with ``lambda <= max_stretch`` (Mooney-Rivlin cannot follow the
        upturn of rubber beyond lambda ~ 4, so the result depends on this range).

    Returns
    -------
    MooneyRivlinFit

    Notes
    -----
    Least squares as in thesis App. B (which fitted its constants to its own tension tests):

    .. math:: \\min_{C_{10}, C_{01}} \\sum_i \\big(P(\\lambda_i; C_{10}, C_{01}) - P_i\\big)^2

    The model is linear in the constants (:func:`mooney_rivlin_uniaxial`); the normal
    equations are solved by Cholesky after column scaling.

    Examples
    --------
    Treloar's natural rubber up to 100 % stretch:

    >>> from pigfem.core.materials import fit_mooney_rivlin, load_treloar
    >>> fit = fit_mooney_rivlin(*load_treloar(), max_stretch=2.0)
    >>> fit.n_points, round(fit.C10 / 1e6, 3), round(fit.C01 / 1e6, 3)
    (7, 0.083, 0.137)
    """
    lam = np.asarray(stretch, dtype=float).ravel()
    p = np.asarray(nominal_stress, dtype=float).ravel()
    if lam.shape != p.shape:
        raise InputError("stretch and nominal_stress must have the same length")
    if np.any(~np.isfinite(lam)) or np.any(~np.isfinite(p)) or np.any(lam <= 0):
        raise InputError("stretch must be finite and > 0, stress finite")
    if max_stretch is not None:
        keep = lam <= max_stretch
        lam, p = lam[keep], p[keep]
    g = 2.0 * (lam - lam**-2)
    a = np.column_stack([g, g / lam])
    informative = np.abs(g) > 0
    if np.count_nonzero(informative) < 2 or np.unique(lam[informative]).size < 2:
        raise InputError("a Mooney-Rivlin fit needs at least two distinct stretches != 1")
    scale = np.linalg.norm(a, axis=0)
    a_s = a / scale
    c, low = linalg.cho_factor(a_s.T @ a_s)
    coef = linalg.cho_solve((c, low), a_s.T @ p) / scale
    resid = a @ coef - p
    return MooneyRivlinFit(
        C10=float(coef[0]),
        C01=float(coef[1]),
        rms_residual=float(np.sqrt(np.mean(resid**2))),
        n_points=int(lam.size),
        max_stretch=float(lam.max()),
    )


def load_treloar() -> tuple[np.ndarray, np.ndarray]:
    """Treloar's (1944) uniaxial tension data of natural rubber shipped with pigfem.

    Returns
    -------
    stretch : numpy.ndarray
        Stretch [-].
    nominal_stress : numpy.ndarray
        Nominal stress [Pa].

    Notes
    -----
    Treloar, L.R.G. (1944), Trans. Faraday Soc. 40:59-70, doi:10.1039/tf9444000059; see
    ``pigfem/data/README.md``.
    """
    path = resources.files("pigfem") / "data" / "treloar1944_uniaxial.csv"
    with path.open() as fh:
        data = np.loadtxt(fh, delimiter=",", comments="#", skiprows=4)
    return data[:, 0], 1e6 * data[:, 1]


def _scalar_like(template, values):
    return float(values) if np.ndim(template) == 0 else np.asarray(values, dtype=float)
