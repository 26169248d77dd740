"""The CLI on bad inputs (the table of ``fuzz_inputs.py``), and crash tests: damaged caches
are rebuilt, a foreign file is never modified, two sweeps on one store add no row twice."""

import importlib.util
import json
import math
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

from pigfem.core.errors import CacheWarning

_spec = importlib.util.spec_from_file_location(
    "fuzz_inputs", Path(__file__).with_name("fuzz_inputs.py")
)
fuzz = importlib.util.module_from_spec(_spec)
sys.modules["fuzz_inputs"] = fuzz  # its dataclass looks its module up there
_spec.loader.exec_module(fuzz)


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    return fuzz.run_table(tmp=tmp_path_factory.mktemp("fuzz"))


def _bad(outcomes, kinds):
    return [f"{o.kind}: {' '.join(o.argv)} -> {o.why}" for o in outcomes if o.kind in kinds]


def test_table_covers_every_subcommand():
    from pigfem.cli import build_parser

    sub = next(a for a in build_parser()._actions if a.dest == "command")
    tried = {a[0] for a in fuzz.generated() + fuzz.CASES if a}
    assert set(sub.choices) <= tried, set(sub.choices) - tried


def test_every_bad_input_is_one_line_and_exit_2(outcomes):
    assert _bad(outcomes, ("traceback", "hang", "nonsense")) == []
    t = fuzz.tally(outcomes)
    assert t["tried"] > 600 and t["clean"] + t["ok"] == t["tried"]


def test_every_json_result_is_finite_and_of_its_sign(outcomes):
    ok = [o for o in outcomes if o.kind == "ok"]
    assert len(ok) == len(fuzz.JSON_CASES)
    for o in ok:
        assert fuzz.bad_json(o.stdout) == "", o.argv


def test_bad_json_finds_nan_and_negative_forces():
    assert fuzz.bad_json('{"results": [{"fwall": -1.0}]}') != ""
    assert fuzz.bad_json('{"dp": NaN}') != ""
    assert fuzz.bad_json('{"rows": [{"fcirc": 3.0, "rim_dz": -1.0}]}') == ""


def test_negative_e_notation_is_a_number():
    argv = ["wall-force", "--disk", "bh-53", "--oversize", "2", "--mu", "0.9"]
    code, out, _, esc = fuzz.run([*argv, "--dp", "-1e4", "--json"])
    assert (code, esc) == (0, "") and json.loads(out)["results"][0]["dp"] == -1e4


# ---------------------------------------------------------------- damaged caches
def _mesh(cache):
    from pigfem.mesh import geometry as pm

    return pm.rectangle_mesh(1.0, 0.25, 0.125, cache_dir=cache)


@pytest.mark.parametrize("damage", ["truncate", "empty", "flip", "garbage"])
def test_damaged_mesh_cache_is_rebuilt_with_one_warning(tmp_path, damage):
    pytest.importorskip("gmsh")
    first = _mesh(tmp_path)
    (path,) = tmp_path.glob("rectangle-*.npz")
    data = path.read_bytes()
    if damage == "truncate":
        path.write_bytes(data[: len(data) // 2])
    elif damage == "empty":
        path.write_bytes(b"")
    elif damage == "flip":
        mid = len(data) // 2
        path.write_bytes(data[:mid] + bytes([data[mid] ^ 0xFF]) + data[mid + 1 :])
    else:
        path.write_bytes(b"PK\x03\x04" + b"\x00" * 64)
    with pytest.warns(CacheWarning, match="damaged"):
        again = _mesh(tmp_path)
    assert not again.info.cache_hit and np.array_equal(again.mesh.t, first.mesh.t)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert _mesh(tmp_path).info.cache_hit  # the rebuilt entry is sound


def _case_run(tmp_path, value):
    from pigfem.report.build import read_cached_run, write_cached_run
    from pigfem.verify import compare
    from pigfem.verify.case import CaseRun

    run = CaseRun("demo", "quick", (compare("demo", "x [-]", value, 4.0, 0.01),), 0.1)
    path = tmp_path / "demo-quick-0.json"
    write_cached_run(path, run)
    return path, read_cached_run


@pytest.mark.parametrize("tamper", ["double", "nan", "truncate", "empty", "type"])
def test_tampered_report_cache_is_not_a_pass(tmp_path, tamper):
    path, read = _case_run(tmp_path, 4.0)
    assert read(path, "demo", "quick").passed
    entry = json.loads(path.read_text())
    if tamper == "double":
        entry["run"]["results"][0]["value"] *= 2.0
        path.write_text(json.dumps(entry))
    elif tamper == "nan":
        entry["run"]["results"][0]["value"] = math.nan  # json writes NaN, reads it back
        path.write_text(json.dumps(entry))
    elif tamper == "truncate":
        path.write_text(path.read_text()[:40])
    elif tamper == "empty":
        path.write_text("")
    else:
        entry["run"]["results"] = 5
        path.write_text(json.dumps(entry))
    with pytest.warns(CacheWarning, match="damaged"):
        assert read(path, "demo", "quick") is None


def test_report_reruns_a_tampered_case(tmp_path):
    from pigfem.report.build import run_cases

    cache = tmp_path / "cache"
    (first,) = run_cases(["shore_table_b1"], cache_dir=cache, progress=False, workers=1)
    (path,) = cache.glob("shore_table_b1-quick-*.json")
    entry = json.loads(path.read_text())
    entry["run"]["results"][0]["value"] *= 2.0
    path.write_text(json.dumps(entry))
    with pytest.warns(CacheWarning, match="digest"):
        (again,) = run_cases(["shore_table_b1"], cache_dir=cache, progress=False, workers=1)
    assert again.passed and again.results[0].value == first.results[0].value
    assert json.loads(path.read_text())["run"]["results"][0]["value"] == first.results[0].value


def test_damaged_scene_cache_is_rebuilt(tmp_path, monkeypatch):
    from pigfem.report import scenes

    calls = []

    def data(n=3):
        calls.append(n)
        return {"x": np.arange(float(n))}

    demo = scenes.Scene("demo-fuzz", "demo", data, lambda d, out: out)
    monkeypatch.setitem(scenes.SCENES, "demo-fuzz", demo)
    a = scenes.scene_data("demo-fuzz", tmp_path)
    (path,) = tmp_path.glob("demo-fuzz-*.npz")
    path.write_bytes(path.read_bytes()[:30])
    with pytest.warns(CacheWarning, match="damaged"):
        b = scenes.scene_data("demo-fuzz", tmp_path)
    assert np.array_equal(a["x"], b["x"]) and len(calls) == 2
    assert (
        np.array_equal(scenes.scene_data("demo-fuzz", tmp_path)["x"], a["x"]) and len(calls) == 2
    )


def test_case_module_that_does_not_import_is_one_red_row(tmp_path, monkeypatch):
    pkg = tmp_path / "fuzzcases"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "broken.py").write_text("import no_such_module_anywhere\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    from pigfem.verify.discovery import discover, get_case

    cases = discover("fuzzcases")
    run = cases["broken"].run("quick")
    assert not run.passed and "ModuleNotFoundError" in run.error
    assert not get_case("broken", "fuzzcases").run("quick").passed


# ---------------------------------------------------------------- foreign files, locks
_SPEC = {
    "model": "analytical",
    "fixed": {"disk": "bh-53", "E": 12.25e6, "mu": 0.3},
    "grid": {"oversize_pct": [1.0, 2.0, 3.0]},
}


def _sweep(out):
    from concurrent.futures import ThreadPoolExecutor

    from pigfem.sweep.run import run_sweep

    with ThreadPoolExecutor(1) as ex:
        return run_sweep(_SPEC, executor=ex, out=out, progress=False)


@pytest.mark.parametrize(
    "content",
    [b"name,value\n1,2\n3,4", b"key,oversize", b"", b"\x89PNG\r\n\x1a\n\xff\xfe\x00", b"a;b\n"],
    ids=["no-final-newline", "partial-header", "empty", "binary", "other-sep"],
)
def test_foreign_csv_is_never_modified(tmp_path, content):
    from pigfem.core.errors import InputError

    out = tmp_path / "my_results.csv"
    out.write_bytes(content)
    if content == b"":
        _sweep(out)  # an empty file holds nothing to lose: it becomes the sweep file
        return
    with pytest.raises(InputError, match="leaves it as it is"):
        _sweep(out)
    assert out.read_bytes() == content


def test_foreign_parquet_without_journal_is_never_modified(tmp_path):
    from pigfem.core.errors import InputError

    out = tmp_path / "data.parquet"
    out.write_bytes(b"PAR1 three foreign rows PAR1")
    with pytest.raises(InputError, match="without the sweep journal"):
        _sweep(out)
    assert out.read_bytes() == b"PAR1 three foreign rows PAR1"
    assert not (tmp_path / "data.parquet.journal.csv").exists()


def test_a_locked_store_is_refused(tmp_path):
    import fcntl

    from pigfem.core.errors import InputError

    out = tmp_path / "s.csv"
    _sweep(out)
    before = out.read_bytes()
    with out.open("a") as fh:
        fcntl.flock(fh.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        with pytest.raises(InputError, match="another sweep"):
            _sweep(out)
    assert out.read_bytes() == before
    assert _sweep(out).skipped == 3  # the lock is gone with its holder


_CONCURRENT = """
import sys
from concurrent.futures import ThreadPoolExecutor
from pigfem.core.errors import InputError
from pigfem.sweep.run import run_sweep
spec = {"model": "analytical", "fixed": {"disk": "bh-53", "E": 12.25e6, "mu": 0.3},
        "grid": {"oversize_pct": {"start": 1.0, "stop": 6.0, "num": 400}}}
try:
    with ThreadPoolExecutor(1) as ex:
        run_sweep(spec, executor=ex, out=sys.argv[1], progress=False, in_flight=1)
except InputError as exc:
    print(exc, file=sys.stderr)
    sys.exit(2)
"""


def test_two_concurrent_sweeps_add_no_row_twice(tmp_path):
    out = tmp_path / "s.csv"
    procs = [
        subprocess.Popen([sys.executable, "-c", _CONCURRENT, str(out)], stderr=subprocess.PIPE)
        for _ in range(2)
    ]
    codes = [p.wait(timeout=300) for p in procs]
    errs = [p.stderr.read().decode() for p in procs]
    assert sorted(codes) in ([0, 0], [0, 2]), errs
    assert all("another sweep" in e for c, e in zip(codes, errs, strict=True) if c == 2)
    lines = out.read_text().splitlines()
    keys = [ln.split(",", 1)[0] for ln in lines[1:]]
    assert len(keys) == len(set(keys)) == 400
