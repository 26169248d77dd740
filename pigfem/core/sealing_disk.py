"""Sealing disk geometry, the thesis's disks, and the oversize and force conversions.

Thesis Ch. 2.1.3, Fig. 3.6, Eq. 4.1-4.2. SI units: lengths in m,
``fwall`` and ``ffriction`` in N per metre of circumference, ``fcirc`` in N/rad, totals in N.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

import numpy as np

from pigfem.core.constants import CORRECTION_THESIS, E_THESIS
from pigfem.core.errors import GeometryError, InputError

__all__ = [
    "DISKS",
    "DiskSpec",
    "SealingDisk",
    "disk_names",
    "faxial",
    "fcirc",
    "ffriction",
    "fwall",
    "fwall_total",
    "get_disk",
    "get_disk_spec",
    "mu_from_forces",
]


@dataclass(frozen=True)
class SealingDisk:
    """An annular sealing disk clamped between rigid spacer disks.

    Parameters
    ----------
    rs : float
        Outer (sealing) radius [m].
    ri : float
        Inner (bore) radius [m].
    t : float
        Thickness [m].
    clamping : float
        Clamping rate ``rp / rs`` [-], between ``ri / rs`` and 1 (exclusive).
    chamfer : float, optional
        Worn-edge chamfer length ``c`` parallel to the pipe wall [m], ``0 <= c < t``.
    edge_radius : float, optional
        Radius of a rounded front rim corner [m], ``0 <= R_e < t / 2`` and below the free
        length ``rs - rp``: a circular arc tangent to the rim face and the front face, the
        worn edge without the chamfer's two sharp corners. The finite element models mesh
        it; the analytical wall force model describes the sharp or chamfered rim only and
        refuses it. A disk has a chamfer or a rounded edge, not both.

    Notes
    -----
    Thesis Eq. 2.1-2.2 (restated as Eq. 3.1-3.2) and Fig. 3.1:

    .. math:: \\zeta = r_p / r_s, \\qquad \\delta = (r_s - r) / r

    Examples
    --------
    The Baker Hughes disk of thesis Ch. 3 in a pipe at 2 % oversize, and back:

    >>> from pigfem.core import SealingDisk
    >>> disk = SealingDisk(rs=0.1615, ri=0.0585, t=0.015, clamping=0.5325)
    >>> r = disk.pipe_radius(2.0)
    >>> round(r, 5), round(disk.oversize_pct(r), 6)
    (0.15833, 2.0)
    """

    rs: float
    ri: float
    t: float
    clamping: float
    chamfer: float = 0.0
    edge_radius: float = 0.0

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if not isinstance(v, (int, float, np.floating, np.integer)) or not math.isfinite(v):
                raise InputError(f"SealingDisk.{f.name} must be a finite number, got {v!r}")
        if self.t <= 0:
            raise GeometryError(f"thickness t must be > 0, got {self.t} m")
        if not 0 < self.clamping < 1:
            raise GeometryError(f"clamping rp/rs must lie in (0, 1), got {self.clamping}")
        if not 0 < self.ri < self.rp < self.rs:
            raise GeometryError(
                f"need 0 < ri < rp < rs, got ri={self.ri}, rp={self.rp:.6g}, rs={self.rs} m"
            )
        if not 0 <= self.chamfer < self.t:
            raise GeometryError(f"chamfer must lie in [0, t={self.t}), got {self.chamfer} m")
        if not 0 <= self.edge_radius < min(0.5 * self.t, self.free_length):
            raise GeometryError(
                f"edge_radius must lie in [0, min(t / 2, rs - rp) = "
                f"{min(0.5 * self.t, self.free_length):.4g}) m, got {self.edge_radius} m"
            )
        if self.chamfer > 0 and self.edge_radius > 0:
            raise GeometryError("a disk has a chamfer or a rounded edge (edge_radius), not both")

    @property
    def rp(self) -> float:
        """Spacer (clamp) radius ``clamping * rs`` [m]."""
        return self.clamping * self.rs

    @property
    def free_length(self) -> float:
        """Length of the unclamped, bending part ``l = rs - rp`` [m] (thesis Eq. 3.6)."""
        return self.rs - self.rp

    def pipe_radius(self, oversize_pct):
        """Pipe inner radius for an oversize, ``r = rs / (1 + delta)`` [m].

        Parameters
        ----------
        oversize_pct : float or array_like
            Oversize ``delta = (rs - r) / r`` in percent, > 0 (and ``r > rp``).
        """
        d = _as_oversize(oversize_pct)
        r = self.rs / (1.0 + d / 100.0)
        if np.any(r <= self.rp):
            raise GeometryError(
                f"oversize {np.max(d):.4g} % puts the pipe wall inside the spacer radius "
                f"rp = {self.rp:.4g} m"
            )
        return _like(oversize_pct, r)

    def oversize_pct(self, pipe_radius):
        """Oversize in percent for a pipe inner radius ``r`` [m], ``100 (rs - r) / r``."""
        r = np.asarray(pipe_radius, dtype=float)
        if np.any(~np.isfinite(r)) or np.any(r <= 0):
            raise InputError("pipe radius must be finite and > 0")
        return _like(pipe_radius, 100.0 * (self.rs - r) / r)

    def oversize_from_rim_displacement(self, dr):
        """Oversize in percent from the inward rim displacement ``dr`` [m] (FEM convention).

        Parameters
        ----------
        dr : float or array_like
            Inward radial displacement of the rim [m], ``< rs``.

        Notes
        -----
        The rim moves inward by ``dr``, so the pipe radius is ``r = rs - dr`` and

        .. math:: \\delta = \\Delta r / (r_s - \\Delta r)

        Examples
        --------
        The thesis's 3.0 mm radial displacement of the Baker Hughes disk is 1.9 % oversize:

        >>> from pigfem.core import get_disk
        >>> round(get_disk("bh-53").oversize_from_rim_displacement(0.003), 1)
        1.9
        """
        dr = np.asarray(dr, dtype=float)
        if np.any(~np.isfinite(dr)) or np.any(dr >= self.rs):
            raise InputError("rim displacement must be finite and smaller than rs")
        return _like(dr, 100.0 * dr / (self.rs - dr))

    def with_(self, **changes) -> SealingDisk:
        """A copy with some fields changed (``None`` values are ignored)."""
        return replace(self, **{k: v for k, v in changes.items() if v is not None})


@dataclass(frozen=True)
class DiskSpec:
    """A named thesis disk with its material data.

    Parameters
    ----------
    name : str
        Short name used on the command line.
    disk : SealingDisk
        Geometry.
    E_fit : float
        Fitted (corrected) Young's modulus of the thesis [Pa] (Table 4.1): the one the
        uncorrected analytical model needs to match measurements.
    shore : float
        Nominal Shore A hardness.
    description : str
        Where the disk comes from in the thesis.
    """

    name: str
    disk: SealingDisk
    E_fit: float
    shore: float
    description: str


_BH = {"rs": 0.1615, "ri": 0.0585, "t": 0.015}
_ROSEN = {"rs": 0.154, "ri": 0.050, "t": 0.015}
#: spacer disk diameters of the thesis experiments [m] (Table 4.1)
SPACER_172 = 0.172
SPACER_2012 = 0.2012
#: Baker Hughes Efit = Cor * E = 1.45 * 12.25 MPa (Table 4.1 caption)
_E_FIT_BH = CORRECTION_THESIS * E_THESIS


def _spec(name, geom, clamping, E_fit, shore, text):
    return DiskSpec(name, SealingDisk(clamping=clamping, **geom), E_fit, shore, text)


#: the thesis's disks by their command-line name (``bh-53``, ``bh-62``, ``bh-76``,
#: ``rosen-75``, ``rosen-65``, ``rosen-75-13mm``), each with its fitted modulus (Table 4.1)
DISKS: dict[str, DiskSpec] = {
    s.name: s
    for s in (
        _spec("bh-53", _BH, 0.5325, _E_FIT_BH, 75, "Baker Hughes 12 in, 172 mm spacer (Ch. 3)"),
        _spec("bh-62", _BH, 0.6228, _E_FIT_BH, 75, "Baker Hughes 12 in, 201.2 mm spacer"),
        _spec("bh-76", _BH, 0.76, _E_FIT_BH, 75, "Baker Hughes 12 in, 76 % clamping (FEM only)"),
        _spec(
            "rosen-75",
            _ROSEN,
            SPACER_172 / 2 / _ROSEN["rs"],
            12.5e6,
            75,
            "Rosen 12 in standard disk, 172 mm spacer (Table 4.1)",
        ),
        _spec(
            "rosen-65",
            _ROSEN,
            SPACER_172 / 2 / _ROSEN["rs"],
            7.0e6,
            65,
            "Rosen 12 in, 65 Shore A (Table 4.1)",
        ),
        _spec(
            "rosen-75-13mm",
            {**_ROSEN, "t": 0.013},
            SPACER_172 / 2 / _ROSEN["rs"],
            12.5e6,
            75,
            "Rosen 12 in, 13 mm thick (Table 4.1)",
        ),
    )
}


def disk_names() -> list[str]:
    """Names of the thesis disks."""
    return list(DISKS)


def get_disk_spec(name: str) -> DiskSpec:
    """The :class:`DiskSpec` of a thesis disk by name (``InputError`` if unknown).

    Parameters
    ----------
    name : str
        One of :func:`disk_names` (thesis Table 4.1 and the Ch. 3 FEM disks).

    Examples
    --------
    >>> from pigfem.core import get_disk_spec
    >>> spec = get_disk_spec("rosen-65")
    >>> spec.shore, spec.E_fit / 1e6, spec.disk.rs
    (65, 7.0, 0.154)
    """
    try:
        return DISKS[name]
    except KeyError:
        raise InputError(f"unknown disk {name!r} (known: {', '.join(DISKS)})") from None


def get_disk(name: str, **overrides) -> SealingDisk:
    """A thesis disk's geometry by name, with optional field overrides (``None`` ignored).

    Parameters
    ----------
    name : str
        One of :func:`disk_names` (thesis Table 4.1 and the Ch. 3 FEM disks).
    **overrides : float or None
        :class:`SealingDisk` fields to change: ``rs``, ``ri``, ``t``, ``chamfer``,
        ``edge_radius`` [m], ``clamping`` [-].

    Examples
    --------
    >>> from pigfem.core import get_disk
    >>> disk = get_disk("bh-53", chamfer=0.001)
    >>> disk.rs, disk.t, disk.chamfer, round(disk.rp, 4)
    (0.1615, 0.015, 0.001, 0.086)
    """
    return get_disk_spec(name).disk.with_(**overrides)


# ---------------------------------------------------------------- force conversions
def fcirc(fwall_n_per_m, pipe_radius):
    """Ring load-cell force ``Fcirc = Fwall r`` [N/rad] from ``fwall`` [N/m], ``r`` [m]."""
    return np.multiply(fwall_n_per_m, pipe_radius)


def fwall(fcirc_n_per_rad, pipe_radius):
    """Wall force per metre of circumference ``Fwall = Fcirc / r`` [N/m]."""
    return np.divide(fcirc_n_per_rad, pipe_radius)


def fwall_total(fwall_n_per_m, pipe_radius):
    """Total wall force ``2 pi r Fwall = 2 pi Fcirc`` [N]."""
    return 2.0 * np.pi * np.multiply(pipe_radius, fwall_n_per_m)


def ffriction(fwall_n_per_m, mu):
    """Coulomb friction force per metre of circumference ``mu Fwall`` [N/m]."""
    return np.multiply(mu, fwall_n_per_m)


def faxial(fwall_n_per_m, pipe_radius, mu):
    """Pull force ``Faxial = 2 pi r mu Fwall = 2 pi mu Fcirc`` [N]."""
    return 2.0 * np.pi * np.multiply(pipe_radius, ffriction(fwall_n_per_m, mu))


def mu_from_forces(faxial_n, fcirc_n_per_rad):
    """Friction coefficient from the two load cells, ``mu = Faxial / (2 pi Fcirc)`` [-].

    Parameters
    ----------
    faxial_n : float or array_like
        Pull force ``Faxial`` [N].
    fcirc_n_per_rad : float or array_like
        Ring load-cell force ``Fcirc`` [N/rad], > 0.

    Notes
    -----
    Thesis Eq. 4.2, with :math:`F_{friction} = F_{axial} / (2 \\pi r)` and
    :math:`F_{circ} = F_{wall} r` (Eq. 4.1):

    .. math:: \\mu = \\frac{F_{friction}}{F_{wall}} = \\frac{F_{axial}}{2 \\pi F_{circ}}

    Examples
    --------
    The inverse of :func:`faxial`:

    >>> from pigfem.core import faxial, fcirc, mu_from_forces
    >>> fa = faxial(1000.0, 0.158, 0.3)  # Fwall [N/m], r [m], mu [-]
    >>> round(float(mu_from_forces(fa, fcirc(1000.0, 0.158))), 6)
    0.3
    """
    fc = np.asarray(fcirc_n_per_rad, dtype=float)
    if np.any(fc <= 0):
        raise InputError("Fcirc must be > 0 to infer a friction coefficient")
    return np.divide(faxial_n, 2.0 * np.pi * fc)


def _as_oversize(oversize_pct) -> np.ndarray:
    d = np.asarray(oversize_pct, dtype=float)
    if d.size == 0:
        raise InputError("no oversize given")
    if np.any(~np.isfinite(d)) or np.any(d <= 0):
        bad = d[~(np.isfinite(d) & (d > 0))]
        raise InputError(f"oversize must be finite and > 0 %, got {bad.ravel()[0]:g} %")
    return d


def _like(template, values):
    """Return a float for scalar input, an array otherwise."""
    return float(values) if np.ndim(template) == 0 else np.asarray(values, dtype=float)
