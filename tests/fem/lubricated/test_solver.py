"""The speed continuation: it reports its iterations and names the last converged speed."""

import numpy as np
import pytest

pytest.importorskip("gmsh")
pytest.importorskip("skfem")

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.fem.lubricated.cylinder import LubricatedCylinder
from pigfem.fem.lubricated.solver import speed_continuation
from pigfem.fem.newton import NewtonOptions


@pytest.fixture(scope="module")
def stiff():
    cyl = LubricatedCylinder(0.01, 1.225e11, 0.45, 100.0, eta=0.1, refine=3)
    cyl.run([1.0])
    return cyl


def test_continuation_reports_iterations(stiff):
    path = speed_continuation(stiff.problem, stiff.contact, stiff.q, 1.0, [0.3, 0.1])
    assert path.speeds == pytest.approx((0.3, 0.1))
    assert path.total_iterations == sum(path.iterations) and path.attempts >= 2
    # Martin: the rigid film scales with the speed
    h = [stiff.contact.film(stiff.problem.expand(q, 1.0)).h_min for q in path.states]
    assert np.log10(h[0] / h[1]) == pytest.approx(np.log10(3.0), abs=0.02)


def test_failed_continuation_names_the_last_converged_speed(stiff):
    starved = NewtonOptions(max_iter=1)
    with pytest.raises(ConvergenceError) as exc:
        speed_continuation(stiff.problem, stiff.contact, stiff.q, 1.0, [1e-3], options=starved)
    assert exc.value.last_converged == pytest.approx(1.0)


def test_targets_must_be_monotone(stiff):
    with pytest.raises(InputError):
        speed_continuation(stiff.problem, stiff.contact, stiff.q, 1.0, [0.1, 10.0])
