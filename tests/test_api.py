"""Every public name in every module's ``__all__`` resolves; physics never imports the UI."""

import importlib
import pkgutil
import subprocess
import sys

import pytest

import pigfem


def _modules():
    names = ["pigfem"]
    for info in pkgutil.walk_packages(pigfem.__path__, "pigfem."):
        names.append(info.name)
    return names


@pytest.mark.parametrize("name", _modules())
def test_all_resolves(name):
    if name.endswith("__main__"):
        pytest.skip("a __main__ module runs the CLI when imported")
    if name in ("pigfem.report.render", "pigfem.report.render_studies"):
        pytest.importorskip("pyvista")
    mod = importlib.import_module(name)
    exported = getattr(mod, "__all__", None)
    assert exported is not None, f"{name} has no __all__"
    for attr in exported:
        assert hasattr(mod, attr), f"{name}.__all__ names missing {attr!r}"


def test_light_import():
    """``import pigfem`` and the analytical model load neither gmsh, skfem nor pyvista."""
    code = (
        "import sys, pigfem, pigfem.analytical.wall, pigfem.core.materials;"
        "import pigfem.core.sealing_disk, pigfem.core.inputs;"
        "import pigfem.verify, pigfem.lubrication, pigfem.flow;"
        "bad = [m for m in ('gmsh', 'skfem', 'pyvista', 'vtk', 'matplotlib') if m in sys.modules];"
        "print(','.join(bad))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""
