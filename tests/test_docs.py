"""The documentation: its structure (fast) and the warnings-as-errors build (slow)."""

from __future__ import annotations

import ast
import importlib
import importlib.util
import pkgutil
import subprocess
import sys
from pathlib import Path

import pytest

import pigfem

DOCS = Path(__file__).resolve().parents[1] / "docs"
GALLERY = DOCS / "gallery"
#: the issue asks for at least this many gallery examples
MIN_EXAMPLES = 10

pytestmark = pytest.mark.skipif(not DOCS.is_dir(), reason="no docs/ folder in this install")


def _subpackages_in_conf() -> list[str]:
    """``SUBPACKAGES`` of docs/conf.py, read without running conf.py (it writes pages)."""
    tree = ast.parse((DOCS / "conf.py").read_text())
    for node in tree.body:
        target = node.target if isinstance(node, ast.AnnAssign) else None
        if isinstance(node, ast.Assign):
            target = node.targets[0]
        if isinstance(target, ast.Name) and target.id == "SUBPACKAGES":
            return [name for name, _ in ast.literal_eval(node.value)]
    raise AssertionError("docs/conf.py defines no SUBPACKAGES")


def test_every_subpackage_with_a_public_api_has_a_page():
    listed = set(_subpackages_in_conf())
    found = {"pigfem"}
    for info in pkgutil.walk_packages(pigfem.__path__, "pigfem."):
        if info.ispkg and hasattr(importlib.import_module(info.name), "__all__"):
            found.add(info.name)
    assert found - listed == set(), "add these subpackages to SUBPACKAGES in docs/conf.py"


def test_gallery_has_enough_titled_examples():
    scripts = sorted(GALLERY.glob("plot_*.py"))
    assert len(scripts) >= MIN_EXAMPLES
    for script in scripts:
        doc = ast.get_docstring(ast.parse(script.read_text()))
        assert doc, f"{script.name} has no docstring"
        title, underline = doc.splitlines()[:2]
        assert set(underline) == {"="} and len(underline) >= len(title), script.name


def test_gallery_uses_only_public_names():
    """Every ``from pigfem.X import name`` in an example names something public."""
    for script in GALLERY.glob("plot_*.py"):
        for node in ast.walk(ast.parse(script.read_text())):
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("pigfem"):
                module = importlib.import_module(node.module)
                for alias in node.names:
                    assert alias.name in module.__all__, f"{script.name}: {alias.name}"


@pytest.mark.slow
@pytest.mark.skipif(
    importlib.util.find_spec("sphinx") is None
    or importlib.util.find_spec("sphinx_gallery") is None
    or importlib.util.find_spec("numpydoc") is None,
    reason="the docs extra is not installed: pip install -e '.[docs]'",
)
def test_docs_build_without_warnings(tmp_path):
    """``sphinx-build -W``: broken references and public names without docstrings fail."""
    out = tmp_path / "html"
    proc = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "-q", "-b", "html", str(DOCS), str(out)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr[-4000:]
    assert (out / "index.html").is_file()
    for script in GALLERY.glob("plot_*.py"):
        assert (out / "auto_examples" / f"{script.stem}.html").is_file(), script.name
        assert list((out / "_images").glob(f"sphx_glr_{script.stem}_*.png")), script.name
