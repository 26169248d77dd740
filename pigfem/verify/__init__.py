"""Verification machinery: cases, results, levels, convergence orders, stability probes.

The cases themselves live in the project's ``verification/`` folder, installed as the
package ``pigfem_verification``; :func:`discover` and :func:`get_case` find them.
"""

from pigfem.verify.case import (
    LEVELS,
    Case,
    CaseRun,
    Result,
    StabilityEntry,
    compare,
    probe,
    stability_summary,
    timed,
)
from pigfem.verify.discovery import CASES_PACKAGE, discover, get_case, source_digest
from pigfem.verify.orders import observed_order, order_result, richardson

__all__ = [
    "CASES_PACKAGE",
    "LEVELS",
    "Case",
    "CaseRun",
    "Result",
    "StabilityEntry",
    "compare",
    "discover",
    "get_case",
    "observed_order",
    "order_result",
    "probe",
    "richardson",
    "source_digest",
    "stability_summary",
    "timed",
]
