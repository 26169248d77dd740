"""``pigfem stribeck --model fe``: the Stribeck curve of the lubricated FE disk (and the flags
each Stribeck model refuses)."""

import json

import pytest

from pigfem.cli import main

#: the FE disk of the test: the coarse mesh of the quick verification level, a 2 mm land
FE = ["stribeck", "--model", "fe", "--disk", "bh-53", "--oversize", "3", "--chamfer", "0.002"]
FE += ["--size", "0.0075"]


def test_fe_stribeck_json_plot_and_progress(capsys, tmp_path):
    pytest.importorskip("gmsh")
    pytest.importorskip("skfem")
    pytest.importorskip("matplotlib")
    png = tmp_path / "fe.png"
    argv = [*FE, "--points", "3", "--speed-min", "0.01", "--speed-max", "100"]
    assert main([*argv, "--plot", str(png), "--json"]) == 0
    cap = capsys.readouterr()
    out = json.loads(cap.out)
    assert out["model"] == "fe" and out["chamfer"] == 0.002
    assert out["speed"] == pytest.approx([0.01, 1.0, 100.0], rel=1e-12)
    for k in ("mu", "fwall", "ffriction", "h_min", "fluid_share", "iterations", "lubrication"):
        assert len(out[k]) == 3, k
    # nearly dry at 1 cm/s; the film takes load off the asperities as the speed rises
    assert out["mu"][0] == pytest.approx(out["mu_dry"], abs=1e-3)
    assert out["mu"][0] > out["mu"][1] > out["mu"][2]
    assert out["fluid_share"][0] < out["fluid_share"][1] < out["fluid_share"][2]
    assert out["dry"]["fwall"] == pytest.approx(out["fwall"][0], rel=0.01)
    assert png.stat().st_size > 1000
    # two lines announcing the curve (before and after the dry start), one per speed
    lines = cap.err.strip().splitlines()
    assert len(lines) == 5 and "DOFs" in lines[1] and "m/s" in lines[-1]


def test_fe_stribeck_table_without_progress(capsys):
    pytest.importorskip("gmsh")
    pytest.importorskip("skfem")
    argv = [*FE, "--points", "2", "--speed-min", "0.1", "--speed-max", "1", "--no-progress"]
    assert main(argv) == 0
    cap = capsys.readouterr()
    assert cap.err == "" and "fluid share" in cap.out and "dry contact" in cap.out


@pytest.mark.parametrize(
    ("argv", "flag"),
    [
        ([*FE, "--nodes", "100"], "--nodes"),
        ([*FE, "--fwall", "400"], "--fwall"),
        ([*FE, "--from-wall-force", "bh-53"], "--from-wall-force"),
        ([*FE, "--beta", "0.7"], "--beta"),
        (["stribeck", "--disk", "bh-53"], "--disk"),
        (["stribeck", "--clamping", "0.7"], "--clamping"),
        (["stribeck", "--material", "neo-hooke"], "--material"),
        (["stribeck", "--size", "0.01"], "--size"),
        (["stribeck", "--model", "winkler", "--no-progress"], "--no-progress"),
        (["stribeck", "--model", "fe", "--oversize", "3"], "--disk"),
    ],
)
def test_flags_of_the_other_model_are_one_line_errors(capsys, argv, flag):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and flag in err[0]


def test_unknown_model_is_refused(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["stribeck", "--model", "bem"])
    assert exc.value.code == 2


def test_fe_stribeck_rounded_rim_on_a_refined_rim(capsys):
    pytest.importorskip("gmsh")
    pytest.importorskip("skfem")
    argv = ["stribeck", "--model", "fe", "--disk", "bh-53", "--oversize", "3", "--size", "0.0075"]
    argv += ["--edge-radius", "0.005", "--rim-refine", "3", "--points", "2"]
    argv += ["--speed-min", "0.01", "--speed-max", "10", "--json", "--no-progress"]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["edge_radius"] == 0.005 and out["chamfer"] == 0.0
    # the dry contact is the default mesh's, the curve the refined mesh's
    assert out["dry"]["fwall"] == pytest.approx(out["fwall"][0], rel=0.01)
    assert out["mu"][0] > out["mu"][1] and out["iterations"][0] > 0


def test_winkler_stribeck_refuses_the_fe_rim_flags(capsys):
    argv = ["stribeck", "--edge-radius", "0.005", "--rim-refine", "4"]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "--rim-refine" in err and "--edge-radius" in err
