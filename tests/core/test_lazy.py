"""Lazy re-exports (PEP 562): names resolve on first access, unknown names stay unknown."""

import importlib
import pkgutil
import subprocess
import sys

import pytest

import pigfem
from pigfem.core.lazy import lazy_exports


def _lazy_packages():
    names = []
    for info in pkgutil.walk_packages(pigfem.__path__, "pigfem."):
        if info.ispkg:
            getter = getattr(importlib.import_module(info.name), "__getattr__", None)
            if getattr(getter, "__module__", None) == "pigfem.core.lazy":
                names.append(info.name)
    return names


LAZY = _lazy_packages()


def test_names_resolve_to_the_submodule_objects():
    all_, getattr_, dir_ = lazy_exports(
        "pigfem.analytical", {"wall_force": "wall", "hertz_line_contact": "hertz"}
    )
    from pigfem.analytical.hertz import hertz_line_contact
    from pigfem.analytical.wall import wall_force

    assert getattr_("wall_force") is wall_force
    assert getattr_("hertz_line_contact") is hertz_line_contact
    assert all_ == ["hertz_line_contact", "wall_force"]
    assert dir_() == all_


def test_unknown_name_raises_attribute_error():
    _, getattr_, _ = lazy_exports("pigfem.analytical", {"wall_force": "wall"})
    with pytest.raises(AttributeError, match=r"'pigfem\.analytical' has no attribute 'nope'"):
        getattr_("nope")
    # a name mapped to a module that lacks it is an AttributeError too, not an ImportError
    _, getattr_, _ = lazy_exports("pigfem.analytical", {"hertz_line_contact": "wall"})
    with pytest.raises(AttributeError):
        getattr_("hertz_line_contact")


def test_every_lazy_package_is_found():
    assert {"pigfem.analytical", "pigfem.fem", "pigfem.lubrication", "pigfem.flow"} <= set(LAZY)


@pytest.mark.parametrize("name", LAZY)
def test_package_dir_lists_all_and_refuses_unknown_names(name):
    mod = importlib.import_module(name)
    assert mod.__all__ == sorted(mod.__all__)
    assert dir(mod) == mod.__all__
    assert not hasattr(mod, "no_such_name")
    with pytest.raises(AttributeError, match="no_such_name"):
        getattr(mod, "no_such_name")  # noqa: B009 - the lookup under test


def test_submodule_is_imported_on_first_access_only():
    code = (
        "import sys, pigfem.analytical as a\n"
        "before = 'pigfem.analytical.hertz' in sys.modules\n"
        "a.hertz_line_contact\n"
        "print(before, 'pigfem.analytical.hertz' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "True"]
