"""The one input layer: flat parameters -> a disk, a Young's modulus and a material.

The command line, parameter sweeps, the report and the renders all build their inputs here,
so the same words mean the same thing everywhere:

- **Disk**: a thesis disk by name (``bh-53``, ...) with geometry fields overriding it, or all
  four of ``rs``, ``ri``, ``t``, ``clamping`` [m, -] (:func:`disk_from`).
- **Young's modulus** (:func:`young_modulus`): an explicit ``E`` [Pa] wins; else a Shore A
  hardness through Gent's relation (thesis App. B); else the default of the model family.
  The analytical wall force model and the pig balance built on it take the named disk's
  ``E_fit``, the corrected modulus the uncorrected analytical model needs to match
  measurements (thesis Table 4.1). The finite element models and the
  EHL contact (whose Winkler stiffness is a material stiffness) take the thesis's material
  modulus :data:`~pigfem.core.constants.E_THESIS` (12.25 MPa), as the thesis's Table 5.1
  does: ``E_fit`` already contains the FE/analytical correction, so an FE model given
  ``E_fit`` would count it twice.
- **Material** (:func:`material_from`): one spelling per material (:data:`MATERIALS`) and
  one default, :data:`DEFAULT_MATERIAL` = Hencky. Hencky's logarithmic strain energy is the
  closest analogue to a commercial "linear elastic with large deformation" material and,
  unlike St.Venant-Kirchhoff, does not soften in compression (St.Venant-Kirchhoff's
  stress-stretch curve has a maximum at a principal stretch of ``1/sqrt(3)``, which the 76 %
  clamped disk passes between 2 and 3 % oversize).

Examples
--------
>>> from pigfem.core.inputs import disk_from, material_from, young_modulus
>>> disk = disk_from("bh-53", chamfer=0.001)
>>> round(young_modulus(disk="bh-53") / 1e6, 4), young_modulus(disk="bh-53", model="fem")
(17.7625, 12250000.0)
>>> type(material_from()).__name__, type(material_from("svk")).__name__
('Hencky', 'StVenantKirchhoff')
"""

from __future__ import annotations

import warnings

from pigfem.core.constants import CORRECTION_THESIS, E_THESIS, NU_THESIS
from pigfem.core.errors import GeometryError, InputError
from pigfem.core.materials import (
    MR_RATIO,
    Hencky,
    LinearElastic,
    MooneyRivlin,
    NeoHooke,
    StVenantKirchhoff,
    shore_to_E_gent,
)
from pigfem.core.sealing_disk import SealingDisk, get_disk, get_disk_spec

__all__ = [
    "DEFAULT_MATERIAL",
    "MATERIALS",
    "MATERIAL_ALIASES",
    "MAX_MODULUS",
    "MODEL_FAMILIES",
    "MU_MAX",
    "NONNEGATIVE_RESULTS",
    "PigfemDeprecationWarning",
    "check_finite",
    "check_mu",
    "disk_from",
    "material_from",
    "material_name",
    "young_modulus",
]

#: the material names, the same on the command line, in sweep specs and in the studies
MATERIALS = ("hencky", "svk", "neo-hooke", "mooney-rivlin", "linear")
#: the material every front end uses when none is named
DEFAULT_MATERIAL = "hencky"
#: old spellings that are still accepted, with a deprecation message
MATERIAL_ALIASES = {"stvk": "svk"}
#: model families with their own default Young's modulus (see :func:`young_modulus`)
MODEL_FAMILIES = ("analytical", "fem", "ehl")
_GEOMETRY = ("rs", "ri", "t", "clamping")
#: largest Coulomb friction coefficient [-] any model accepts: dry elastomer on steel
#: reaches about 1-2 (Roberts, Rubber Chem. Technol. 65, 1992); beyond it one constant
#: Coulomb coefficient no longer describes a sealing disk's contact
MU_MAX = 2.0


class PigfemDeprecationWarning(FutureWarning):
    """An input spelling that still works but will be removed (shown to users by default)."""


#: result fields that are physically >= 0 wherever a command or a sweep reports them (wall
#: forces and their friction, friction coefficients, loss coefficients and pressure drops of
#: a flow, moduli, counts, run times): a negative one is nonsense, never a result. Film
#: heights are not among them: a mean-plane separation below the asperities is negative.
NONNEGATIVE_RESULTS = frozenset(
    {
        "fwall",
        "fcirc",
        "ffriction",
        "faxial",
        "mu",
        "mu_asperity",
        "mu_fluid",
        "friction_asperity",
        "friction_fluid",
        "fanning",
        "darcy",
        "cd",
        "re",
        "E",
        "E_gent",
        "E_bs",
        "runtime_s",
        "dofs",
        "nodes",
        "iterations",
        "newton_iterations",
        "dp_drive",
        "dp_drive_unloaded",
        "cordell_K",
        "force",
        "half_width",
        "peak_pressure",
    }
)


#: stiffest Young's modulus accepted [Pa]: above diamond's (about 1.05e12 Pa)
MAX_MODULUS = 1.0e12


def check_mu(mu: float, name: str = "mu") -> float:
    """``mu`` as a float when it is a physical friction coefficient, ``0 <= mu <= MU_MAX``.

    Parameters
    ----------
    mu : float
        Coulomb friction coefficient [-].
    name : str
        The name the user gave it (``"mu"``, ``"--wall-mu"``, ...), used in the message.

    Raises
    ------
    InputError
        Outside ``[0, MU_MAX]`` (:data:`MU_MAX`), or not a finite number.

    Examples
    --------
    >>> check_mu(0.9)
    0.9
    """
    try:
        v = float(mu)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number, got {mu!r}") from None
    if not 0.0 <= v <= MU_MAX:
        raise InputError(
            f"{name} (friction coefficient) must lie in [0, {MU_MAX:g}] (dry rubber on "
            f"steel reaches about 1-2), got {mu}"
        )
    return v


def check_finite(name: str, value, *, positive: bool = False, nonnegative: bool = False):
    """``value`` if every entry is finite (and of the sign asked for), else ``InputError``.

    Parameters
    ----------
    name : str
        What the value is, in the user's words (``"wall force fwall"``).
    value : float or array_like
        The value(s) to check, in the unit of ``name``.
    positive, nonnegative : bool
        Also require ``> 0`` or ``>= 0``.

    Examples
    --------
    >>> check_finite("thickness", 0.013, positive=True)
    0.013
    """
    import numpy as np

    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number, got {value!r}") from None
    if not np.all(np.isfinite(a)):
        raise InputError(f"{name} must be finite, got {value}")
    if positive and not np.all(a > 0):
        raise InputError(f"{name} must be > 0, got {value}")
    if nonnegative and not np.all(a >= 0):
        raise InputError(f"{name} must be >= 0, got {value}")
    return value


def material_name(name: str) -> str:
    """The canonical name of a material, accepting the old spellings of :data:`MATERIAL_ALIASES`.

    Parameters
    ----------
    name : str
        A name of :data:`MATERIALS` or an alias.

    Raises
    ------
    InputError
        For an unknown name.

    Examples
    --------
    >>> material_name("hencky")
    'hencky'
    """
    if name in MATERIAL_ALIASES:
        new = MATERIAL_ALIASES[name]
        warnings.warn(
            f"material {name!r} is deprecated; use {new!r}", PigfemDeprecationWarning, stacklevel=2
        )
        return new
    if name not in MATERIALS:
        raise InputError(f"material must be one of {', '.join(MATERIALS)}, got {name!r}")
    return name


def disk_from(
    disk: str | None = None,
    *,
    rs: float | None = None,
    ri: float | None = None,
    t: float | None = None,
    clamping: float | None = None,
    chamfer: float | None = None,
    edge_radius: float | None = None,
) -> SealingDisk:
    """The sealing disk of a named thesis disk with overrides, or of its four geometry values.

    Parameters
    ----------
    disk : str, optional
        Thesis disk name (:func:`pigfem.core.sealing_disk.disk_names`).
    rs, ri, t : float, optional
        Outer radius, inner radius and thickness [m]; override the named disk.
    clamping : float, optional
        Clamping rate ``rp / rs`` [-].
    chamfer : float, optional
        Worn-edge chamfer length [m].
    edge_radius : float, optional
        Radius of the rounded front rim corner [m] (finite element models only).

    Raises
    ------
    InputError
        Without a name and without all of ``rs``, ``ri``, ``t``, ``clamping``.
    GeometryError
        For a disk that is no plate: ``t`` not smaller than the free length ``rs - rp``.
    """
    geom = {"rs": rs, "ri": ri, "t": t, "clamping": clamping, "chamfer": chamfer}
    geom["edge_radius"] = edge_radius
    if disk is not None:
        if not isinstance(disk, str):
            raise InputError(f"disk must be a thesis disk name, got {disk!r}")
        return _plate(get_disk(disk, **geom))
    missing = [k for k in _GEOMETRY if geom[k] is None]
    if missing:
        raise InputError(
            f"give a disk name or all of rs, ri, t, clamping (missing: {', '.join(missing)})"
        )
    return _plate(SealingDisk(**{k: v for k, v in geom.items() if v is not None}))


def _plate(disk: SealingDisk) -> SealingDisk:
    """``disk`` if it is a plate: thinner than its free (bent) length ``rs - rp``."""
    if not disk.t < disk.free_length:
        raise GeometryError(
            f"thickness t = {disk.t:g} m is not smaller than the free length rs - rp = "
            f"{disk.free_length:.4g} m: the disk is no plate, and every model here bends a "
            "plate (thesis Ch. 3.1)"
        )
    return disk


def young_modulus(
    *,
    E: float | None = None,
    shore: float | None = None,
    disk: str | None = None,
    model: str = "analytical",
    correction: float | None = None,
) -> float:
    """Young's modulus [Pa] by pigfem's one rule (see the module notes).

    Parameters
    ----------
    E : float, optional
        Explicit Young's modulus [Pa]; wins over everything else.
    shore : float, optional
        Shore A hardness [-], converted by Gent's relation (thesis Eq. B.1); not with ``E``.
    disk : str, optional
        Name of a thesis disk whose ``E_fit`` is the analytical default.
    model : {"analytical", "fem", "ehl"}
        The model family that will use the modulus: the analytical wall force model (and the
        pig balance), or a model of the material itself (finite elements, EHL contact).
    correction : float, optional
        The factor C [-] in a Baker Hughes disk's ``E_fit = C E`` (thesis Table 4.1
        caption: C = 1.45, E = 12.25 MPa), for the analytical default only; ``None`` keeps
        the thesis's C. A disk whose ``E_fit`` was measured (Rosen) has no such factor.

    Raises
    ------
    InputError
        For ``E`` and ``shore`` together, an unknown family, or an analytical model with
        neither ``E``, ``shore`` nor a named disk; a ``correction`` for a disk whose
        ``E_fit`` is not ``1.45 E``.

    Examples
    --------
    >>> round(young_modulus(disk="bh-53", correction=1.3) / 1e6, 4)
    15.925
    """
    if model not in MODEL_FAMILIES:
        raise InputError(f"model family must be one of {MODEL_FAMILIES}, got {model!r}")
    if E is not None and shore is not None:
        raise InputError("give E or shore, not both")
    if E is not None:
        E = float(check_finite("E (Young's modulus) [Pa]", E, positive=True))
        if E > MAX_MODULUS:
            raise InputError(f"E (Young's modulus) must be at most {MAX_MODULUS:g} Pa, got {E:g}")
        return E
    if shore is not None:
        return float(shore_to_E_gent(shore))
    if model != "analytical":
        return E_THESIS
    if disk is not None:
        E_fit = get_disk_spec(disk).E_fit
        if correction is None:
            return E_fit
        # only an E_fit that is the thesis's factor times the material modulus has a factor
        if abs(E_fit / (CORRECTION_THESIS * E_THESIS) - 1.0) > 1e-12:
            raise InputError(
                f"disk {disk!r} has a measured E_fit ({E_fit / 1e6:g} MPa), not "
                f"{CORRECTION_THESIS} x {E_THESIS / 1e6:g} MPa: a correction factor does not apply"
            )
        return float(check_finite("correction factor [-]", correction, positive=True)) * E_THESIS
    raise InputError("give E [Pa] or shore (Shore A) when no named disk gives E_fit")


def material_from(
    name: str = DEFAULT_MATERIAL,
    E: float = E_THESIS,
    nu: float = NU_THESIS,
    *,
    C10: float | None = None,
    C01: float | None = None,
    mr_ratio: float = MR_RATIO,
):
    """A material from its name and small-strain moduli, or Mooney-Rivlin constants.

    Parameters
    ----------
    name : str
        One of :data:`MATERIALS` (or an alias): Hencky, St.Venant-Kirchhoff, neo-Hooke with
        the same small-strain moduli, Mooney-Rivlin, or small-strain Hooke.
    E : float
        Small-strain Young's modulus [Pa].
    nu : float
        Small-strain Poisson's ratio [-].
    C10, C01 : float, optional
        Mooney-Rivlin constants [Pa], both or neither, only with ``"mooney-rivlin"``; the
        bulk modulus then comes from ``E`` and ``nu``.
    mr_ratio : float
        ``C01 / C10`` [-] of the Mooney-Rivlin material built from ``E`` and ``nu``.

    Notes
    -----
    Without ``C10`` and ``C01`` the Mooney-Rivlin material is pigfem's assumption (the thesis
    does not publish its constants): small-strain moduli ``E``, ``nu`` and
    ``C01/C10 = mr_ratio`` (:meth:`pigfem.core.materials.MooneyRivlin.from_small_strain`).
    """
    name = material_name(name)
    if C10 is not None or C01 is not None:
        if name != "mooney-rivlin" or C10 is None or C01 is None:
            raise InputError("C10 and C01 go together, with the mooney-rivlin material")
        return MooneyRivlin(C10, C01, LinearElastic(E, nu).bulk_modulus)
    makers = {
        "svk": lambda: StVenantKirchhoff(E, nu),
        "hencky": lambda: Hencky(E, nu),
        "linear": lambda: LinearElastic(E, nu),
        "neo-hooke": lambda: NeoHooke.from_E_nu(E, nu),
        "mooney-rivlin": lambda: MooneyRivlin.from_small_strain(E, nu, mr_ratio),
    }
    return makers[name]()
