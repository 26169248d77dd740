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

from pigfem.core.constants import E_THESIS, NU_THESIS
from pigfem.core.errors import InputError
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
    "MODEL_FAMILIES",
    "PigfemDeprecationWarning",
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


class PigfemDeprecationWarning(FutureWarning):
    """An input spelling that still works but will be removed (shown to users by default)."""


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

    Raises
    ------
    InputError
        Without a name and without all of ``rs``, ``ri``, ``t``, ``clamping``.
    """
    geom = {"rs": rs, "ri": ri, "t": t, "clamping": clamping, "chamfer": chamfer}
    if disk is not None:
        return get_disk(disk, **geom)
    missing = [k for k in _GEOMETRY if geom[k] is None]
    if missing:
        raise InputError(
            f"give a disk name or all of rs, ri, t, clamping (missing: {', '.join(missing)})"
        )
    return SealingDisk(**{k: v for k, v in geom.items() if v is not None})


def young_modulus(
    *,
    E: float | None = None,
    shore: float | None = None,
    disk: str | None = None,
    model: str = "analytical",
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

    Raises
    ------
    InputError
        For ``E`` and ``shore`` together, an unknown family, or an analytical model with
        neither ``E``, ``shore`` nor a named disk.
    """
    if model not in MODEL_FAMILIES:
        raise InputError(f"model family must be one of {MODEL_FAMILIES}, got {model!r}")
    if E is not None and shore is not None:
        raise InputError("give E or shore, not both")
    if E is not None:
        return float(E)
    if shore is not None:
        return float(shore_to_E_gent(shore))
    if model != "analytical":
        return E_THESIS
    if disk is not None:
        return get_disk_spec(disk).E_fit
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
