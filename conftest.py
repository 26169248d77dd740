"""pytest set-up shared by the tests and the docstring examples of pigfem/."""

import os

# the test workers (pytest -n) share the cores: one BLAS thread each, set before numpy
# loads BLAS (which reads these variables once); the names are those of
# pigfem.core.threads.THREAD_VARS, which cannot be imported here without importing numpy
if os.environ.get("PYTEST_XDIST_WORKER"):
    for _var in (
        "OMP_NUM_THREADS",
        "OPENBLAS_NUM_THREADS",
        "MKL_NUM_THREADS",
        "NUMEXPR_NUM_THREADS",
    ):
        os.environ.setdefault(_var, "1")
