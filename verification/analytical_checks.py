"""Independent checks of the analytical wall force model and its stiff/extreme inputs."""

from __future__ import annotations

from pigfem.verify import Case

CASE_NAME = "analytical_checks"
#: vectorized safeguarded Newton vs scipy brentq: both stop at round-off [rad]
TOL_ROOT = 1e-12
#: 24-point Gauss-Legendre vs adaptive quad on a smooth integrand: round-off (relative)
TOL_QUAD = 1e-10
#: the moving-pig solve is exact (the balance is linear in Fwall): round-off (relative)
TOL_MOVING = 1e-12
#: conversions are algebraic identities: round-off (relative)
TOL_IDENTITY = 1e-14
OVERSIZES_PCT = (0.5, 1.0, 3.0, 6.0, 10.0, 30.0)
CLAMPINGS = (0.5325, 0.6228, 0.76)
E_REF, NU_REF, MU_REF = 12.25e6, 0.45, 0.3


def _residual(b, r, disk):
    from pigfem.analytical.wall import beta_residual

    return beta_residual(b, r, disk)[0]


def _root_checks(results):
    import numpy as np
    from scipy.optimize import brentq

    from pigfem.analytical.wall import beta_residual, solve_beta
    from pigfem.core.sealing_disk import get_disk
    from pigfem.verify import compare, timed

    for clamping in CLAMPINGS:
        disk = get_disk("bh-53", clamping=clamping)
        r = disk.pipe_radius(np.array(OVERSIZES_PCT))
        beta, dt = timed(solve_beta, r, disk)
        # the oracle brackets the same first root independently on a fine scan
        grid = np.linspace(1e-6, np.pi, 4001)
        worst = 0.0
        for ri, bi in zip(r, beta, strict=True):
            f = beta_residual(grid, ri, disk)[0]
            k = int(np.argmax(f > 0))
            ref = brentq(_residual, grid[k - 1], grid[k], args=(ri, disk), xtol=1e-15, rtol=1e-15)
            worst = max(worst, abs(bi - ref))
        results.append(
            compare(
                CASE_NAME,
                f"beta root vs brentq, clamping {clamping} [rad]",
                worst,
                0.0,
                TOL_ROOT,
                kind="abs",
                runtime_s=dt,
                source="scipy.optimize.brentq",
            )
        )


def _quad_check(results):
    import numpy as np
    from scipy.integrate import quad

    from pigfem.analytical.wall import hoop_integral
    from pigfem.verify import compare, timed

    beta, k = 2.5, 0.8
    val, dt = timed(hoop_integral, beta, k)
    ref = quad(
        lambda a: (a - np.sin(a)) * (1 - np.cos(a)) / (a + k), 0, beta, epsabs=0, epsrel=1e-13
    )[0]
    results.append(
        compare(
            CASE_NAME,
            "hoop integral I(2.5) vs quad [-]",
            float(val),
            ref,
            TOL_QUAD,
            runtime_s=dt,
            source="scipy.integrate.quad",
        )
    )


def _moving_check(results):
    import numpy as np

    from pigfem.analytical.wall import wall_force
    from pigfem.core.sealing_disk import get_disk
    from pigfem.verify import compare, timed

    disk = get_disk("bh-53")
    d = np.array([1.0, 3.0, 6.0])
    mov, dt = timed(wall_force, disk, d, E=E_REF, nu=NU_REF, mu=MU_REF, moving=True)
    # Eq. 3.17: the pressure that drives the pig is the one its friction needs
    dp_needed = 2.0 * mov.ffriction / mov.pipe_radius
    static = wall_force(disk, d, E=E_REF, nu=NU_REF, mu=MU_REF, dp=dp_needed)
    err = float(np.max(np.abs(static.fwall / mov.fwall - 1.0)))
    results.append(
        compare(
            CASE_NAME,
            "moving pig: Fwall(dp = 2 mu Fwall / r) fixed point",
            err,
            0.0,
            TOL_MOVING,
            kind="abs",
            runtime_s=dt,
            source="thesis Eq. 3.17-3.18",
        )
    )
    # force balance of a pig in motion: dp pi r^2 = Ffriction 2 pi r
    lhs = mov.dp * np.pi * mov.pipe_radius**2
    rhs = mov.ffriction * 2.0 * np.pi * mov.pipe_radius
    results.append(
        compare(
            CASE_NAME,
            "moving pig: dp pi r^2 / (2 pi r Ffriction)",
            float(np.max(np.abs(lhs / rhs - 1.0))),
            0.0,
            TOL_IDENTITY,
            kind="abs",
            source="thesis Eq. 3.17",
        )
    )
    from pigfem.core.sealing_disk import mu_from_forces

    mu_back = mu_from_forces(mov.faxial, mov.fcirc)
    results.append(
        compare(
            CASE_NAME,
            "mu = Faxial / (2 pi Fcirc)",
            float(np.max(mu_back)),
            MU_REF,
            TOL_IDENTITY,
            source="thesis Eq. 4.1-4.2 (force conversions)",
        )
    )


def _stability():
    import numpy as np

    from pigfem.analytical.wall import wall_force
    from pigfem.core.sealing_disk import get_disk
    from pigfem.verify import probe

    def sane(w):
        return bool(np.all(np.asarray(w.fwall) > 0) and np.all(np.asarray(w.beta) < np.pi))

    def describe(w):
        return f"beta={np.max(w.beta):.4f} rad, fwall={np.max(w.fwall):.4g} N/m" + (
            ", beta > pi/2 (flagged)" if np.any(w.beta_beyond_half_pi) else ""
        )

    def wf(name="bh-53", oversize=3.0, mu=MU_REF, nu=NU_REF, **kw):
        geo = {k: v for k, v in kw.items() if k in ("t", "chamfer", "clamping")}
        extra = {k: v for k, v in kw.items() if k not in geo}
        return lambda: wall_force(get_disk(name, **geo), oversize, E=E_REF, nu=nu, mu=mu, **extra)

    entries = [
        ("76 % clamping, 6 % oversize (beta > pi/2)", wf("bh-76", 6.0)),
        ("oversize 0.01 %", wf(oversize=0.01)),
        ("oversize 30 %", wf(oversize=30.0)),
        ("mu = 0", wf(mu=0.0)),
        ("mu = 0.9", wf(mu=0.9)),
        ("t = 5 mm", wf(t=0.005)),
        ("t = 30 mm", wf(t=0.030)),
        ("nu = 0.4999", wf(nu=0.4999)),
        ("chamfer 14.9 mm (just below t)", wf(chamfer=0.0149)),
        ("oversize 1e-9 %", wf(oversize=1e-9)),
        ("pipe inside the spacer (oversize 100 %)", wf(oversize=100.0)),
        (
            "mu = 0, chamfer 7 mm, oversize 0.1 % (vanishing lever arm)",
            wf(oversize=0.1, mu=0.0, chamfer=0.007),
        ),
        ("moving pig, mu = 0.9, 30 % oversize", wf(oversize=30.0, mu=0.9, moving=True)),
        ("10,000 oversizes 0.01-30 % at once", wf(oversize=np.linspace(0.01, 30.0, 10_000))),
    ]
    return [probe("analytical", label, fn, sane=sane, describe=describe) for label, fn in entries]


def compute(level: str):
    results: list = []
    _root_checks(results)
    _quad_check(results)
    _moving_check(results)
    return {"results": results, "stability": _stability()}


CASE = Case(
    name=CASE_NAME,
    title="Analytical model: root, quadrature and moving-pig checks; stability matrix",
    source="independent scipy oracles (brentq, quad); thesis Eq. 3.17-3.18",
    description=(
        "The beta root of every oversize and clamping rate is recomputed by scipy's brentq on "
        "an independent bracket scan, the hoop integral of Eq. 3.14 by adaptive quadrature, "
        "and the moving-pig wall force is checked as a fixed point of Eq. 3.17. The "
        "stability matrix drives the model to its extremes (beta beyond pi/2, vanishing and "
        "huge oversize, mu 0 and 0.9, thin and thick disks): each entry converges with a "
        "positive wall force or stops with a named error."
    ),
    tolerance_reason="All checks compare exact relations: round-off tolerances.",
    compute=compute,
)
