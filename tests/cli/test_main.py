"""The ``pigfem`` entry point (pigfem.cli): errors as one line, console script, lazy loads."""

import pytest

from pigfem.cli import main


@pytest.mark.parametrize(
    "argv",
    [
        [
            "wall-force",
            "--disk",
            "bh-53",
            "--thickness",
            "-0.01",
            "--oversize",
            "1",
            "--mu",
            "0.3",
        ],
        ["wall-force", "--disk", "bh-53", "--clamping", "1", "--oversize", "1", "--mu", "0.3"],
        ["wall-force", "--disk", "bh-53", "--oversize", "0", "--mu", "0.3"],
        ["wall-force", "--disk", "bh-53", "--oversize", "1", "--mu", "0.3", "--nu", "0.5"],
        ["wall-force", "--disk", "nope", "--oversize", "1", "--mu", "0.3"],
        ["wall-force", "--rs", "0.1", "--oversize", "1", "--mu", "0.3"],
        ["shore", "120"],
        ["verify", "no_such_case"],
    ],
)
def test_bad_input_one_line_exit_2(capsys, argv):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("pigfem:")
    assert "Traceback" not in err[0]


def test_console_script_installed():
    import shutil
    import subprocess
    import sys
    from pathlib import Path

    beside = Path(sys.executable).with_name("pigfem")
    exe = str(beside) if beside.exists() else shutil.which("pigfem")
    if exe is None:
        pytest.skip("console script not installed (package not installed)")
    res = subprocess.run([exe, "shore", "75", "--json"], capture_output=True, text=True)
    assert res.returncode == 0 and "E_gent" in res.stdout


def test_cli_loads_only_what_a_command_needs():
    """Building the whole parser and running ``shore`` loads no solver, mesher or renderer."""
    import subprocess
    import sys

    code = (
        "import sys\nfrom pigfem.cli import main\nmain(['shore', '75', '--json'])\n"
        "heavy = ('gmsh', 'skfem', 'pyvista', 'vtk', 'matplotlib', 'dask')\n"
        "print('MODULES=' + ','.join(m for m in heavy if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip().splitlines()[-1] == "MODULES="
