"""What every model stands on: the sealing disk and its conversions, materials, the
axisymmetric convention, the thesis's constants, the named errors, and the one input layer
that turns flat parameters into a disk, a modulus and a material."""

from pigfem.core.errors import ConvergenceError, GeometryError, InputError, PigfemError
from pigfem.core.materials import (
    Hencky,
    LinearElastic,
    MooneyRivlin,
    NeoHooke,
    StVenantKirchhoff,
    shore_to_E_bs,
    shore_to_E_gent,
)
from pigfem.core.sealing_disk import (
    DISKS,
    DiskSpec,
    SealingDisk,
    disk_names,
    faxial,
    fcirc,
    ffriction,
    fwall,
    fwall_total,
    get_disk,
    get_disk_spec,
    mu_from_forces,
)

__all__ = [
    "DISKS",
    "ConvergenceError",
    "DiskSpec",
    "GeometryError",
    "Hencky",
    "InputError",
    "LinearElastic",
    "MooneyRivlin",
    "NeoHooke",
    "PigfemError",
    "SealingDisk",
    "StVenantKirchhoff",
    "disk_names",
    "faxial",
    "fcirc",
    "ffriction",
    "fwall",
    "fwall_total",
    "get_disk",
    "get_disk_spec",
    "mu_from_forces",
    "shore_to_E_bs",
    "shore_to_E_gent",
]
