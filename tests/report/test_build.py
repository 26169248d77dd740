"""The verification report (pigfem.report.build): broken cases, cache, environment."""

import json

from pigfem.report.build import environment, run_cases, write_report
from pigfem.verify import Case, compare


def _broken(level):
    raise RuntimeError("broken on purpose")


def _failing(level):
    return [
        compare("failing", "x [-]", 2.0, 1.0, 0.1, resolution=0.1, runtime_s=0.01),
        compare("failing", "x [-]", 1.5, 1.0, 0.1, resolution=0.05, runtime_s=0.02),
    ]


def test_broken_and_failing_cases_show_up_and_report_completes(tmp_path):
    runs = run_cases(["wall_force_table51"], "quick", cache_dir=None, progress=False)
    runs.append(Case("broken", "t", "s", "d", "r", _broken).run("quick"))
    runs.append(Case("failing", "t", "s", "d", "r", _failing).run("quick"))
    paths = write_report(runs, tmp_path / "rep", "quick")
    page = paths["html"].read_text()
    assert "broken on purpose" in page and "FAILED" in page
    assert 'class="fail"' in page and "1 of 3 cases passed" in page
    assert "data:image/png;base64," in page  # the failing ladder's figure is embedded
    assert 'src="figures' not in page  # self-contained
    data = json.loads(paths["json"].read_text())
    assert data["passed"] is False and len(data["cases"]) == 3
    assert "broken on purpose" in paths["markdown"].read_text()


def test_cache_reuses_unchanged_case(tmp_path):
    first = run_cases(["shore_table_b1"], "quick", cache_dir=tmp_path, progress=False)
    files = list(tmp_path.glob("shore_table_b1-quick-*.json"))
    assert len(files) == 1
    second = run_cases(["shore_table_b1"], "quick", cache_dir=tmp_path, progress=False)
    assert second[0].results == first[0].results


def test_environment_lists_the_stack():
    env = environment()
    for key in ("pigfem", "python", "numpy", "scipy", "scikit-fem", "gmsh", "vtk", "cpu", "date"):
        assert key in env


def test_parallel_run_cases_keeps_the_order_and_the_values_and_fills_the_cache(tmp_path):
    names = ["wall_force_table51", "shore_table_b1", "hertz_formulas"]
    serial = run_cases(names, "quick", cache_dir=None, progress=False, workers=1)
    cache = tmp_path / "cache"
    pooled = run_cases(names, "quick", cache_dir=cache, progress=True, workers=2)
    assert [r.case for r in pooled] == names
    for a, b in zip(serial, pooled, strict=True):
        assert [(r.quantity, r.value, r.passed) for r in b.results] == [
            (r.quantity, r.value, r.passed) for r in a.results
        ]
    assert sorted(p.name.split("-")[0] for p in cache.glob("*.json")) == sorted(names)
    assert not list(cache.glob("*.tmp"))
    # all cached now: nothing runs, the order still follows the names
    again = run_cases(names[::-1], "quick", cache_dir=cache, progress=False, workers=2)
    assert [r.case for r in again] == names[::-1]
    assert [r.runtime_s for r in again] == [r.runtime_s for r in pooled[::-1]]
