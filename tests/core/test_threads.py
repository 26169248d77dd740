"""The BLAS thread pinning of worker processes."""

import ast
import os
from pathlib import Path

from pigfem.core.threads import THREAD_VARS, single_threaded_children, thread_budget

CONFTEST = Path(__file__).resolve().parents[2] / "conftest.py"


def test_single_threaded_children_restores_the_environment(monkeypatch):
    monkeypatch.setenv("OMP_NUM_THREADS", "7")
    monkeypatch.delenv("MKL_NUM_THREADS", raising=False)
    with single_threaded_children():
        assert all(os.environ[v] == "1" for v in THREAD_VARS)
        assert thread_budget() == 1
    assert os.environ["OMP_NUM_THREADS"] == "7"
    assert "MKL_NUM_THREADS" not in os.environ


def test_test_workers_pin_the_same_variables():
    # the root conftest cannot import THREAD_VARS (it would load numpy first): its literal
    # list must name the same variables
    tree = ast.parse(CONFTEST.read_text())
    names = {
        node.value
        for node in ast.walk(tree)
        if isinstance(node, ast.Constant) and str(node.value).endswith("_NUM_THREADS")
    }
    assert names == set(THREAD_VARS)
