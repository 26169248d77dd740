"""Sphinx configuration of the pigfem documentation.

Build (warnings are errors)::

    sphinx-build -W -b html docs docs/_build/html

The API pages are written here from each subpackage's ``__all__`` at every build, so a name
added to ``__all__`` gets its page without editing the docs, and a public name without a
docstring fails the build (see ``_report_missing_docstrings``). References to pigfem
names resolve to the pages that document them (see ``_missing_reference``). The gallery
scripts in ``gallery/`` run at every build; a failing one fails it.
"""

from __future__ import annotations

import importlib
import inspect
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pigfem

DOCS = Path(__file__).resolve().parent

project = "pigfem"
author = "the pigfem developers"
copyright = "the pigfem developers, BSD-3-Clause"
release = pigfem.__version__
version = ".".join(release.split(".")[:2])

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "numpydoc",
    "sphinx_gallery.gen_gallery",
    "sphinx_copybutton",
]

exclude_patterns = ["_build"]
templates_path = ["_templates"]
html_static_path: list[str] = []
html_theme = "pydata_sphinx_theme"
html_title = f"pigfem {release}"
html_theme_options = {
    "navigation_depth": 2,
    "show_toc_level": 2,
    "secondary_sidebar_items": ["page-toc"],
}
html_show_sourcelink = False

# ---------------------------------------------------------------- autodoc / numpydoc
autosummary_generate = True
# the stubs of module constants are written by _data_stub below and must stay; the folder is
# written anew at every build, so no stub goes stale
autosummary_generate_overwrite = False
autosummary_imported_members = True
autodoc_typehints = "none"  # the numpydoc sections carry the types and the units
numpydoc_show_class_members = False  # one page per public name, not per method
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
# numpydoc's validation checks are off: the docstrings write compact "name : description
# [unit]" attribute lists that its checks flag; the one check the project keeps on every
# public name, that it has a docstring, is ``_report_missing_docstrings`` below.

# broken cross-references inside the project fail the build; names of other projects are
# not resolved (no intersphinx: the docs build offline)
nitpicky = True
nitpick_ignore_regex = [
    (r"py:.*", r"(numpy|np|scipy|skfem|meshio|matplotlib|pyvista|dask|distributed)\b.*"),
    (r"py:.*", r"(concurrent|collections|pathlib|typing|dataclasses|argparse)\b.*"),
]

# ---------------------------------------------------------------- gallery
os.environ.setdefault("PYVISTA_OFF_SCREEN", "true")
os.environ.setdefault("MPLBACKEND", "agg")
os.environ.setdefault("OMP_NUM_THREADS", "1")
sphinx_gallery_conf = {
    "examples_dirs": "gallery",
    "gallery_dirs": "auto_examples",
    "filename_pattern": r"/plot_",
    "within_subsection_order": "FileNameSortKey",
    "download_all_examples": False,
    "remove_config_comments": True,
    "image_scrapers": ("matplotlib",),
    "matplotlib_animations": False,
    "reset_modules": ("matplotlib",),
    "abort_on_example_error": True,
    "show_memory": False,
    "write_computation_times": False,
    "doc_module": (),
}

# ---------------------------------------------------------------- API pages from __all__
#: the subpackages with an API page, in the order of the layers (front ends last)
SUBPACKAGES = [
    ("pigfem", "The package"),
    ("pigfem.core", "Core: disk, materials, errors"),
    ("pigfem.analytical", "Analytical models"),
    ("pigfem.lubrication", "Lubrication"),
    ("pigfem.flow", "Flow past the pig"),
    ("pigfem.mesh", "Meshes"),
    ("pigfem.fem", "Finite elements"),
    ("pigfem.fem.disk", "Disk FE models"),
    ("pigfem.fem.lubricated", "Lubricated FE contact"),
    ("pigfem.fem.buckling", "Buckling"),
    ("pigfem.bem", "Boundary elements"),
    ("pigfem.studies", "Studies"),
    ("pigfem.verify", "Verification machinery"),
    ("pigfem.report", "Report and renders"),
    ("pigfem.sweep", "Parameter sweeps"),
    ("pigfem.bench", "Benchmarks"),
    ("pigfem.cli", "Command line"),
]


def _available(name: str) -> bool:
    try:
        importlib.import_module(name)
    except ImportError:
        return False
    return True


#: id(object) -> the full name under which its API page documents it
_DOCUMENTED: dict[int, str] = {}
#: defining path -> documented name, for constants (numbers, strings, tuples share ids)
_DOCUMENTED_PATH: dict[str, str] = {}
#: the packages that have an API page
_PAGES: list[str] = []
#: public names without a docstring (a warning at the start of the build, so -W fails)
_MISSING: list[str] = []
#: public constants whose ``#:`` comment is still to be written in a module that is being
#: edited; each is logged, not failed. A name here that has its comment is a warning, so the
#: set cannot go stale: remove it then.
_KNOWN_UNDOCUMENTED: set[str] = set()
#: longest value shown on the page of a module constant
_MAX_VALUE = 70


def _has_docstring(obj) -> bool:
    doc = inspect.getdoc(obj) or ""
    # a dataclass without a docstring gets its signature as __doc__
    return bool(doc.strip()) and not doc.startswith(f"{getattr(obj, '__name__', '')}(")


def _data_comment(package: str, name: str, obj) -> tuple[str, str | None]:
    """The ``#:`` comment of a module constant, and the submodule that defines it."""
    from sphinx.pycode import ModuleAnalyzer

    for sub in [package, *sorted(m for m in sys.modules if m.startswith(f"{package}."))]:
        module = sys.modules.get(sub)
        if module is None or vars(module).get(name, _MISSING) is not obj:
            continue
        try:
            docs = ModuleAnalyzer.for_module(sub).find_attr_docs()
        except Exception:  # a module without readable source: no comment to find
            continue
        if ("", name) in docs:
            return "\n".join(docs["", name]).strip(), sub
    return "", None


def _data_stub(package: str, name: str, obj) -> None:
    """``api/generated/<package>.<name>.rst`` for a module constant (autodoc reads the
    ``#:`` comment only in the module it documents, not where a re-export comes from)."""
    comment, where = _data_comment(package, name, obj)
    if not comment:
        _MISSING.append(f"{package}.{name}")
    value, keys = repr(obj), None
    if isinstance(obj, dict) and len(value) > _MAX_VALUE:
        value, keys = "", ", ".join(f"``{k!r}``" for k in obj)
    full = f"{package}.{name}"
    lines = [full, "=" * len(full), "", f".. currentmodule:: {package}", "", f".. data:: {name}"]
    if value and len(value) <= _MAX_VALUE * 2:
        lines += [f"   :value: {value}"]
    lines += ["", *[f"   {line}" for line in comment.splitlines()], ""]
    if keys:
        lines += [f"   A dictionary with the keys {keys}.", ""]
    if where and where != package:
        lines += [f"   Defined in ``{where}``.", ""]
        _DOCUMENTED_PATH[f"{where}.{name}"] = full
    stubs = DOCS / "api" / "generated"
    stubs.mkdir(parents=True, exist_ok=True)
    _write(stubs / f"{full}.rst", "\n".join(lines))


def _entries(package: str, module) -> tuple[list[str], list[tuple[str, str]]]:
    """Autosummary entries of a page, and (name, documented name) of re-exports."""
    entries, again = [], []
    for name in sorted((n for n in module.__all__ if not n.startswith("_")), key=str.lower):
        obj = getattr(module, name)
        if inspect.ismodule(obj) and hasattr(obj, name):
            # a function named like its own submodule (``pigfem.fem.newton``): after the
            # submodule is imported the package attribute is the module, so document the
            # function at its module path
            entry, obj = f"{name}.{name}", getattr(obj, name)
        else:
            entry = name
        if not isinstance(obj, (int, float, str, tuple)) and id(obj) in _DOCUMENTED:
            again.append((name, _DOCUMENTED[id(obj)]))
            continue
        if not isinstance(obj, (int, float, str, tuple)):
            _DOCUMENTED[id(obj)] = f"{package}.{entry}"
        if inspect.isclass(obj) or inspect.isroutine(obj) or inspect.ismodule(obj):
            if not _has_docstring(obj):
                _MISSING.append(f"{package}.{entry}")
        else:
            _data_stub(package, name, obj)
        entries.append(entry)
    return entries, again


def _write(path: Path, text: str) -> None:
    if not path.exists() or path.read_text() != text:
        path.write_text(text)


def _write_api_pages() -> None:
    """``docs/api/<subpackage>.rst``: the module docstring and an autosummary of ``__all__``.

    The folder is written anew at every build (it is generated, and git-ignored), so a stub
    never outlives a name that changed kind or left ``__all__``.
    """
    api = DOCS / "api"
    shutil.rmtree(api, ignore_errors=True)
    api.mkdir()
    # the package page last: its names are re-exports of the subpackages'
    order = [*SUBPACKAGES[1:], SUBPACKAGES[0]]
    for package, title in order:
        if not _available(package):
            continue
        module = importlib.import_module(package)
        if not (module.__doc__ or "").strip():
            _MISSING.append(package)
        entries, again = _entries(package, module)
        heading = f"``{package}``: {title}"
        lines = [
            f".. _api-{package}:",
            "",
            heading,
            "=" * len(heading),
            "",
            f".. automodule:: {package}",
            "   :no-members:",
            "",
            f".. currentmodule:: {package}",
            "",
        ]
        if entries:
            lines += [
                ".. autosummary::",
                "   :toctree: generated",
                "   :nosignatures:",
                "",
                *[f"   {n}" for n in entries],
                "",
            ]
        if "__version__" in module.__all__:
            lines += [f"``{package}.__version__``: the installed version, a string.", ""]
        if again:
            lines += [
                f"Also importable from ``{package}``:",
                "",
                *[f"- ``{package}.{n}``: :obj:`{full}`" for n, full in again],
                "",
            ]
        _write(api / f"{package}.rst", "\n".join(lines))
        _PAGES.append(package)
    pages = sorted(_PAGES, key=[p for p, _ in SUBPACKAGES].index)
    index = [
        "API reference",
        "=============",
        "",
        "One page per subpackage, listing every name of its ``__all__``. The subpackages are",
        "in the order of the layers: a layer imports only the layers above it on this page.",
        "",
        ".. toctree::",
        "   :maxdepth: 1",
        "",
        *[f"   {n}" for n in pages],
        "",
    ]
    _write(api / "index.rst", "\n".join(index))


_write_api_pages()


def _resolve_object(target: str, context: list[str]):
    """The pigfem object a dotted name means, tried absolute and inside each context."""
    for base in [*context, ""]:
        full = f"{base}.{target}" if base else target
        if not full.startswith("pigfem"):
            continue
        parts = full.split(".")
        for i in range(len(parts), 0, -1):
            try:
                obj = importlib.import_module(".".join(parts[:i]))
            except ImportError:
                continue
            try:
                for part in parts[i:]:
                    obj = getattr(obj, part)
            except AttributeError:
                break
            return full, obj
    return None, None


def _missing_reference(app, env, node, contnode):
    """Resolve references to pigfem names by where the API pages document them.

    Docstrings name objects at their defining module (``pigfem.fem.newton.NewtonOptions``)
    or relative to it; the pages document the public names of each subpackage. A reference to
    a public object, a method of one, or a module links to its page; a reference to a name
    that exists but is not public (a module constant, a private helper) is shown as code
    without a link; a name that does not exist stays a warning, so ``-W`` fails on it.
    """
    if node.get("refdomain") != "py":
        return None
    target = node["reftarget"]
    module, klass = node.get("py:module"), node.get("py:class")
    context = [c for c in (f"{module}.{klass}" if module and klass else None, module) if c]
    # inside a docstring, names are relative to where the object is defined
    source = node.source or ""
    if "docstring of " in source:
        owner = source.rpartition("docstring of ")[2].strip()
        while owner.count(".") > 1:
            context.insert(0, owner)
            owner = owner.rpartition(".")[0]
    full, obj = _resolve_object(target, context)
    if full is None and "." not in target:
        # a bare name in an autosummary table row (no docstring context): the one pigfem
        # module that defines it
        found = {
            id(getattr(m, target)): name
            for name, m in list(sys.modules.items())
            if name.startswith("pigfem.") and m is not None and target in vars(m)
        }
        inside = {k: v for k, v in found.items() if module and v.startswith(f"{module}.")}
        if len(found) == 1 or len(inside) == 1:
            full, obj = _resolve_object(target, list((inside or found).values()))
    if full is None and node.get("reftype") == "attr":
        # an instance attribute (set in ``__init__``) of a pigfem class cannot be imported
        for base in context:
            _, owner = _resolve_object(base, [])
            if inspect.isclass(owner):
                from sphinx.util import logging

                logging.getLogger(__name__).info(
                    "reference to an instance attribute, shown as code: %s (%s)", target, base
                )
                return contnode
    if full is None:
        return None
    domain = env.get_domain("py")
    candidates = []
    if inspect.ismodule(obj):
        name = obj.__name__
        while name and name not in _PAGES:
            name = name.rpartition(".")[0]
        if name:
            candidates.append(("mod", name))
    elif full in _DOCUMENTED_PATH:
        candidates.append(("obj", _DOCUMENTED_PATH[full]))
    elif id(obj) in _DOCUMENTED:
        candidates.append(("obj", _DOCUMENTED[id(obj)]))
    else:
        owner, _, attr = full.rpartition(".")
        _, owner_obj = _resolve_object(owner, [])
        if owner_obj is not None and id(owner_obj) in _DOCUMENTED:
            candidates.append(("obj", f"{_DOCUMENTED[id(owner_obj)]}.{attr}"))
    for typ, name in candidates:
        ref = domain.resolve_xref(env, node["refdoc"], app.builder, typ, name, node, contnode)
        if ref is not None:
            return ref
    from sphinx.util import logging

    logging.getLogger(__name__).info(
        "reference to a name that is not public, shown as code: %s (%s)", target, node.source
    )
    return contnode


def _report_missing_docstrings(app) -> None:
    """A public name without a docstring is a warning, so ``-W`` fails the build."""
    from sphinx.util import logging

    log = logging.getLogger(__name__)
    for name in _MISSING:
        if name in _KNOWN_UNDOCUMENTED:
            log.info("public name without a docstring (known, to be written): %s", name)
        else:
            log.warning("public name without a docstring: %s", name)
    for name in sorted(_KNOWN_UNDOCUMENTED - set(_MISSING)):
        log.warning("%s has a docstring now: remove it from _KNOWN_UNDOCUMENTED", name)


#: ``PIGFEM_DOCS_REPORT=quick`` (or ``full``) runs ``pigfem report`` into the site's
#: ``report/`` folder after a successful build; without it an existing ``reports/quick``
#: (from ``pigfem report --level quick``) is copied there
REPORT_ENV = "PIGFEM_DOCS_REPORT"


def _add_report(app, exception) -> None:
    """The verification report in the site's output, under ``report/``."""
    if exception is not None or app.builder.format != "html":
        return
    from sphinx.util import logging

    log = logging.getLogger(__name__)
    out = Path(app.outdir) / "report"
    level = os.environ.get(REPORT_ENV)
    if level:
        cmd = [sys.executable, "-m", "pigfem.cli", "report", "--level", level, "--out", str(out)]
        log.info("writing the verification report: %s", " ".join(cmd))
        subprocess.run(cmd, check=True, cwd=DOCS.parent)
        return
    built = DOCS.parent / "reports" / "quick"
    if (built / "index.html").is_file():
        shutil.copytree(built, out, dirs_exist_ok=True)
        log.info("copied the verification report from %s", built)


def setup(app) -> None:
    app.connect("build-finished", _add_report)
    app.connect("builder-inited", _report_missing_docstrings)
    app.connect("missing-reference", _missing_reference)
