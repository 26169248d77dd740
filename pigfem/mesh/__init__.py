"""gmsh meshes with named boundaries as scikit-fem meshes, and their on-disk cache.

Only :mod:`pigfem.mesh.build` imports gmsh, and only when a mesh is not in the cache."""

from pigfem.core.lazy import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "MAX_ELEMENTS": "geometry",
        "MESH_CODE_VERSION": "geometry",
        "disk_mesh": "geometry",
        "half_cylinder_mesh": "geometry",
        "rectangle_mesh": "geometry",
        "MeshInfo": "data",
        "MeshResult": "data",
        "cache_dir": "data",
        "min_angles_deg": "data",
    },
)
