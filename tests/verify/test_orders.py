"""Observed orders of convergence (pigfem.verify.orders)."""

import pytest

from pigfem.core.errors import InputError
from pigfem.verify.orders import observed_order, order_result


def test_observed_order_recovers_slope():
    h = [0.1, 0.05, 0.025, 0.0125]
    assert observed_order(h, [3 * x**2 for x in h]) == pytest.approx(2.0)
    with pytest.raises(InputError):
        observed_order(h[:2], [1, 2])
    assert order_result("c", "p", h, [x**3 for x in h], 2.0, 0.2).passed  # above: fine
    assert not order_result("c", "p", h, [x for x in h], 2.0, 0.2).passed
