"""pigfem: open, verified simulation of pipeline-pig sealing disks.

The package is built in one-way layers that follow the data flow: :mod:`pigfem.core`
(disk, materials, inputs, errors), the models (:mod:`pigfem.analytical`,
:mod:`pigfem.lubrication`, :mod:`pigfem.flow`, :mod:`pigfem.mesh`, then :mod:`pigfem.fem`
and :mod:`pigfem.bem`), :mod:`pigfem.studies`, :mod:`pigfem.verify`, and the front ends
(:mod:`pigfem.report`, :mod:`pigfem.sweep`, :mod:`pigfem.bench`, :mod:`pigfem.cli`). Heavy
dependencies (gmsh, scikit-fem, PyVista) are imported lazily by the modules that need them,
so ``import pigfem`` and the analytical models stay light.

Examples
--------
>>> import pigfem
>>> from pigfem.analytical import wall_force
>>> from pigfem.core import get_disk
>>> res = wall_force(get_disk("bh-53", chamfer=0.001), 1.0, E=12.25e6, nu=0.45, mu=0.9)
>>> round(float(res.beta), 4), round(float(res.fwall))
(0.6929, 410)
"""

from importlib.metadata import PackageNotFoundError, version

from pigfem.core.errors import ConvergenceError, GeometryError, InputError, PigfemError

try:
    __version__ = version("pigfem")
except PackageNotFoundError:  # a source tree that was never installed
    __version__ = "0+unknown"

__all__ = ["ConvergenceError", "GeometryError", "InputError", "PigfemError", "__version__"]
