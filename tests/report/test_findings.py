"""The findings table's row of the lubricated FE disk, read from the results of its ladder."""

from pigfem.report.findings import findings
from pigfem.verify import compare, order_result
from pigfem.verify.case import CaseRun

NAME = "fe_ehl_convergence"


def _run(order_diffs, finest, extrapolated):
    h = [4e-4, 2e-4, 1e-4]
    results = (
        order_result(NAME, "observed order of mu at 10 m/s [-]", h, order_diffs, 2.0, 0.5),
        compare(
            NAME, "mu [-] at rim h 0.1 mm vs Richardson extrapolation", finest, extrapolated, 0.01
        ),
    )
    return CaseRun(NAME, "quick", results, 1.0)


def _row(run):
    (row,) = [f for f in findings([run]) if f.case == NAME]
    return row


def test_a_converged_ladder_reads_built_and_converged():
    row = _row(_run([1.6e-3, 4e-4, 1e-4], 0.3010, 0.3005))
    assert row.verdict == "built, mesh-converged" and row.status == "ok"
    assert "mu 0.300 at 10 m/s" in row.number and "observed orders 2.00 (mu)" in row.number


def test_a_first_order_ladder_reads_not_converged():
    row = _row(_run([4e-4, 2e-4, 1e-4], 0.3010, 0.3005))
    assert row.verdict == "built, not converged" and row.status == "bad"


def test_without_the_case_it_says_not_run():
    assert _row(CaseRun("other", "quick", (), 0.0)).verdict == "not run"
