"""Linearized stability of axisymmetric states: Fourier-harmonic tangents ``K_n``, their
smallest eigenvalues, and the buckling oversize and wave number of the sealing disk."""

from pigfem.core.lazy import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "AxisRegularity": "supports",
        "BucklingResult": "disk",
        "FollowerStiffness": "follower",
        "HarmonicEigen": "stability",
        "HarmonicForms": "harmonic",
        "HarmonicTangent": "harmonic",
        "ReducedPattern": "reduced",
        "StabilityCheck": "stability",
        "Support": "supports",
        "constraint_map": "supports",
        "disk_buckling": "disk",
        "friction_row_map": "friction",
        "mounted_disk": "supports",
        "shear_tangent": "tangent",
        "smallest_with_friction": "friction",
    },
)
