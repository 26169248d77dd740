"""Speed of the solid core: one Newton iteration of a disk-sized Mooney-Rivlin problem.

The problem is a sealing-disk-like annulus (r from 25 to 125 mm, thickness 15 mm) in
axisymmetry, Mooney-Rivlin with ``nu = 0.45``, P2 on an order-1 triangle mesh with about
10,000 displacement DOFs, clamped on the bore and pushed radially inwards at the rim through
a rigid coupling. Reported: the time of the assembly (internal forces, tangent, constraint
reduction) and of the sparse LU solve within one iteration, their ratio, the Newton
residual history of the second half of the load path (quadratic convergence), and the
peak Python memory.
"""

from __future__ import annotations

import time
import tracemalloc

import numpy as np

__all__ = ["bench", "disk_iteration", "disk_like_problem"]

#: timing repetitions (the minimum is reported)
REPEAT = 3
#: element size [m] of the disk mesh of :func:`disk_iteration`: about 10k DOFs (refine 2)
DISK_SIZE = 0.0014


def disk_like_problem(nr: int = 100, nz: int = 12):
    """The benchmark problem on ``nr x nz`` cells (two triangles each).

    Parameters
    ----------
    nr, nz : int
        Cells in r and z; the defaults give 10,050 displacement DOFs.

    Returns
    -------
    SolidProblem
    """
    from skfem import MeshTri

    from pigfem.core.materials import MooneyRivlin
    from pigfem.fem.solid import Couple, Fix, SolidProblem

    mesh = MeshTri.init_tensor(np.linspace(0.025, 0.125, nr + 1), np.linspace(0, 0.015, nz + 1))
    mesh = mesh.with_defaults()
    conds = [
        Fix("r", boundary="left"),
        Fix("z", boundary="left"),
        Couple("rim", "right", "r"),
        Fix("r", -0.004, coupling="rim", ramp=True),
    ]
    mat = MooneyRivlin.from_small_strain(12.25e6, 0.45, 0.25)
    return SolidProblem(mesh, mat, kinematics="axisymmetric", conditions=conds)


def disk_iteration(size: float = DISK_SIZE, repeat: int = REPEAT) -> dict:
    """One bordered Newton iteration of the bh-53 disk at 3 % oversize, part by part.

    The state is converged on the rim-centre drive (neo-Hooke, ``nu = 0.45``, the thesis's
    corner tip load with ``mu = 0.3``); timed are the assembly with tangent, the residual
    alone and the bordered solve (one factorization, two back-substitutions), the latter
    by the symmetric LDL^T of :mod:`pigfem.fem.linsolve` and, as the baseline in the same
    run, by SuperLU on the same matrix.

    Parameters
    ----------
    size : float
        Element size [m] (``refine=2``).
    repeat : int
        Timed repetitions (the minimum is reported).

    Returns
    -------
    dict
        ``dofs``, ``assembly_tangent_s``, ``residual_s``, ``solve_ldl_s``, ``solve_lu_s``,
        ``lu_over_ldl``, ``iteration_s`` (tangent assembly + LDL^T solve), ``ldl_lu_diff``
        (relative difference of the two corrections [-]).
    """
    from pigfem.core.materials import NeoHooke
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.disk.tip import DiskModel, TipLoad
    from pigfem.fem.linsolve import factorize

    model = DiskModel(
        get_disk("bh-53"),
        NeoHooke.from_E_nu(12.25e6, 0.45),
        TipLoad(0.3, patch="corner", corner_fraction=0.3),
        size=size,
    )
    sol = model.sweep([3.0], measure="load_point", keep_states=True)
    x, lam = sol.states[-1], sol.points[-1].fcirc / model._fr_unit
    pb = model.problem
    T = pb.T

    def assemble(tangent):
        R, K, _ = pb.full_residual(x, lam, tangent)
        r = T.T @ R
        return r, (pb.reduce_matrix(K) if tangent else None)

    def best(fn):
        times = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            out = fn()
            times.append(time.perf_counter() - t0)
        return min(times), out

    t_tan, (r, K) = best(lambda: assemble(True))
    t_res, _ = best(lambda: assemble(False))
    b = np.ones(K.shape[0])
    k = int(pb._red_index[model.control_dof])

    def solve(symmetric):
        f = factorize(K, symmetric)
        a, v = f.solve(r), f.solve(b)
        return a - v * (a[k] / v[k]), f.method

    t_ldl, (d_ldl, method) = best(lambda: solve(None))
    t_lu, (d_lu, _) = best(lambda: solve(False))
    return {
        "dofs": int(K.shape[0]),
        "assembly_tangent_s": t_tan,
        "residual_s": t_res,
        "solve_method": method,
        "solve_ldl_s": t_ldl,
        "solve_lu_s": t_lu,
        "lu_over_ldl": t_lu / t_ldl,
        "iteration_s": t_tan + t_ldl,
        "ldl_lu_diff": float(np.linalg.norm(d_ldl - d_lu) / np.linalg.norm(d_lu)),
    }


def bench() -> dict:
    """Time one Newton iteration (assembly vs solve) and a full solve; peak memory.

    Returns
    -------
    dict
        ``dofs``, ``assembly_s``, ``solve_s``, ``iteration_s``, ``assembly_fraction``
        (assembly / iteration), ``newton_residuals`` (dimensionless norms, second half of
        the load path), ``fcirc_n_per_rad`` (rim reaction [N/rad]), ``peak_memory_mib``
        (tracemalloc peak of that second half; the timings are taken before tracing).
    """
    from pigfem.fem.newton import NewtonOptions, sparse_solve

    prob = disk_like_problem()
    half = prob.solve(0.5)
    # one iteration (assembly + solve) at a deformed, converged state
    q = prob.reduce(half.x)
    fun = prob.system(0.5)
    assembly = solve = np.inf
    for _ in range(REPEAT):  # best of REPEAT: the machine is shared
        t0 = time.perf_counter()
        r, J, _ = fun(q)
        t1 = time.perf_counter()
        dq = sparse_solve(J, r)
        t2 = time.perf_counter()
        assembly, solve = min(assembly, t1 - t0), min(solve, t2 - t1)
    tracemalloc.start()
    log = []
    opts = NewtonOptions(callback=lambda info: log.append(info["rnorm"]))
    sol = prob.solve(1.0, start=half, options=opts)
    fcirc = prob.reaction(sol, coupling="rim", component="r")
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return {
        "dofs": int(prob.forms.nu),
        "assembly_s": assembly,
        "solve_s": solve,
        "iteration_s": assembly + solve,
        "assembly_fraction": assembly / (assembly + solve),
        "correction_norm": float(np.linalg.norm(dq)),
        "newton_residuals": [float(v) for v in log],
        "newton_iterations": sol.iterations,
        "fcirc_n_per_rad": fcirc,
        "peak_memory_mib": peak / 2**20,
    }
