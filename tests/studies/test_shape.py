"""Distances between deflected shapes (pigfem.studies.shape)."""

import numpy as np
import pytest

from pigfem.studies.shape import hausdorff


def test_hausdorff():
    x = np.linspace(0, 1, 11)
    c1 = np.vstack([x, 0 * x])
    assert hausdorff(c1, c1) == 0.0
    assert hausdorff(c1, c1 + np.array([[0.0], [0.3]])) == pytest.approx(0.3)
    # a shorter curve: the distance is the uncovered end
    assert hausdorff(c1, c1[:, :6]) == pytest.approx(0.5)
