"""The package as users get it: every subpackage is shipped, and a wheel installed into a
fresh virtual environment finds its verification cases (installed as pigfem_verification)."""

from __future__ import annotations

import os
import subprocess
import sys
import tomllib
import venv
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _pyproject() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())


def test_every_subpackage_is_shipped():
    listed = set(_pyproject()["tool"]["setuptools"]["packages"])
    on_disk = {
        ".".join(p.parent.relative_to(ROOT).parts) for p in (ROOT / "pigfem").rglob("__init__.py")
    }
    assert on_disk <= listed, f"not in pyproject packages: {sorted(on_disk - listed)}"
    assert "pigfem_verification" in listed
    assert _pyproject()["tool"]["setuptools"]["package-dir"]["pigfem_verification"] == (
        "verification"
    )


def test_no_generic_verification_package_is_installed():
    """The cases must not claim the top-level name ``verification`` in a user's environment."""
    import pigfem_verification

    assert Path(pigfem_verification.__file__).parent == ROOT / "verification"
    listed = _pyproject()["tool"]["setuptools"]["packages"]
    assert not any(p == "verification" or p.startswith("verification.") for p in listed)


def test_version_is_read_from_the_metadata():
    from importlib.metadata import version

    import pigfem

    assert pigfem.__version__ == version("pigfem") == _pyproject()["project"]["version"]


@pytest.fixture(scope="module")
def wheel_env(tmp_path_factory):
    """A fresh venv with the pigfem wheel (no editable install) and this venv's dependencies.

    The dependencies come from this environment's site-packages through a ``.pth`` path
    entry: a path entry does not run the ``.pth`` files inside it, so the editable pigfem
    of this environment stays invisible and the wheel's copy is the one imported.
    """
    tmp = tmp_path_factory.mktemp("wheel")
    dist = tmp / "dist"
    build = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(dist), str(ROOT)],
        capture_output=True,
        text=True,
    )
    if build.returncode != 0:
        pytest.skip(f"cannot build the wheel here: {build.stderr.strip()[-300:]}")
    wheel = next(dist.glob("pigfem-*.whl"))
    env = tmp / "venv"
    venv.EnvBuilder(with_pip=False).create(env)
    py = env / "bin" / "python"
    site = subprocess.run(
        [str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    deps = [p for p in sys.path if p.endswith("site-packages")]
    Path(site, "pigfem_test_deps.pth").write_text("\n".join(deps) + "\n")
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "--python",
            str(py),
            "install",
            "--no-deps",
            "-q",
            str(wheel),
        ],
        check=True,
        capture_output=True,
    )
    return env, tmp


def _run(env: Path, cwd: Path, *args: str) -> subprocess.CompletedProcess:
    clean = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH",)}
    return subprocess.run(
        [str(env / "bin" / "pigfem"), *args], cwd=cwd, capture_output=True, text=True, env=clean
    )


def test_wheel_imports_its_own_copy(wheel_env):
    env, tmp = wheel_env
    out = subprocess.run(
        [
            str(env / "bin" / "python"),
            "-c",
            "import pigfem, pigfem_verification; print(pigfem.__file__);"
            "print(pigfem_verification.__file__)",
        ],
        cwd=tmp,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    assert all(str(env) in path for path in out), out


def test_wheel_runs_verify_and_report(wheel_env):
    import json

    env, tmp = wheel_env
    res = _run(env, tmp, "verify", "shore_table_b1", "--json")
    assert res.returncode == 0, res.stderr
    payload = json.loads(res.stdout)
    assert payload["passed"] and {c["case"] for c in payload["cases"]} == {"shore_table_b1"}
    out = tmp / "report"
    res = _run(env, tmp, "report", "--cases", "shore_table_b1", "--out", str(out), "--no-render")
    assert res.returncode == 0, res.stderr
    page = (out / "index.html").read_text()
    assert "shore_table_b1" in page
