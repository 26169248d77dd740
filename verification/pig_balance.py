"""Force balance of a pig: driving pressure, bypass pig speed, stuck pig, Cordell K."""

from __future__ import annotations

from pigfem.verify import Case

CASE_NAME = "pig_balance"
#: exact relations evaluated two ways: round-off (relative)
TOL_IDENTITY = 1e-12
#: bypass speed root recomputed with fluids' Churchill: root and library round-off
TOL_ROOT = 1e-10
#: the thesis's 12 in line: "12 actual inches (0.3048 m)" (thesis Ch. 4.1)
PIPE_DIAMETER_12IN = 0.3048
#: illustration pig: Baker Hughes disk at the thesis's comparison mu (Ch. 4), N disks,
#: a mid-range pig speed (1-5 m/s, Ch. 2.1.6), water
DISK_NAME, MU_BH, N_DISKS, U_MIX = "bh-53", 0.3, 4, 3.0
#: bypass sweep points over d/D in [0, 0.9]
SWEEP = {"quick": 41, "full": 301}
OVERSIZES_PCT = (1.0, 3.0, 5.6)


def _design(oversize_pct=None, bypass_diameter=0.0, **kw):
    from pigfem.core.sealing_disk import get_disk_spec
    from pigfem.flow.balance import PigDesign, oversize_for_pipe_diameter

    spec = get_disk_spec(DISK_NAME)
    if oversize_pct is None:
        oversize_pct = oversize_for_pipe_diameter(spec.disk, PIPE_DIAMETER_12IN)
    return PigDesign(
        spec.disk,
        kw.pop("n_disks", N_DISKS),
        oversize_pct,
        E=spec.E_fit,
        nu=0.45,
        bypass_diameter=bypass_diameter,
        **kw,
    )


def compute(level: str):
    import math

    import numpy as np
    from fluids.core import K_from_f
    from fluids.fittings import diffuser_sharp
    from fluids.friction import Churchill_1977

    from pigfem.analytical.wall import wall_force
    from pigfem.flow.losses import contraction_idelchik
    from pigfem.flow.pressure_drop import WATER
    from pigfem.studies.pig import pig_balance
    from pigfem.verify import compare, timed

    results = []
    # in motion and at rest: dP pi D^2/4 = N Ffriction pi D, against the disk model's own
    # dp (moving) and pull force Faxial (unloaded)
    for ov in OVERSIZES_PCT:
        des = _design(ov)
        bal, dt = timed(pig_balance, des, mu=MU_BH)
        D, n = des.pipe_diameter, des.n_disks
        lhs = bal.dp_drive * math.pi * D**2 / 4.0
        results.append(
            compare(
                CASE_NAME,
                f"in motion, {ov:g} %: dP pi D^2/4 vs N Ffriction pi D [N]",
                lhs,
                n * bal.ffriction_per_disk * math.pi * D,
                TOL_IDENTITY,
                runtime_s=dt,
                source="thesis Eq. 2.8 with Eq. 3.17-3.18 per disk",
            )
        )
        rest = wall_force(des.disk, ov, E=des.E, nu=des.nu, mu=MU_BH)
        results.append(
            compare(
                CASE_NAME,
                f"at rest (unloaded disks), {ov:g} %: dP pi D^2/4 vs N Faxial [N]",
                bal.dp_drive_unloaded * math.pi * D**2 / 4.0,
                n * rest.faxial,
                TOL_IDENTITY,
                source="thesis Eq. 2.8; Faxial = 2 pi r mu Fwall (pull test)",
            )
        )
        results.append(
            compare(
                CASE_NAME,
                f"Cordell K = dP D vs 4 N Ffriction, {ov:g} % [N/m]",
                bal.cordell_K,
                4.0 * n * bal.ffriction_per_disk,
                TOL_IDENTITY,
                source="thesis Eq. 2.8 (constant friction per metre of circumference)",
            )
        )

    # closed bypass: the pig runs at the fluid's speed
    closed = pig_balance(_design(), mu=MU_BH, mixture_velocity=U_MIX)
    results.append(
        compare(
            CASE_NAME,
            "closed bypass: pig velocity vs umix [m/s]",
            closed.pig_velocity,
            U_MIX,
            TOL_IDENTITY,
            source="thesis Eq. 2.7 with no bypass flow",
        )
    )

    # moving bypass pig: the root closes Eq. 2.7 with fluids' Churchill
    D = _design().pipe_diameter
    d_mid = 0.3 * D
    mid = pig_balance(_design(bypass_diameter=d_mid), mu=MU_BH, mixture_velocity=U_MIX)
    g = _design(bypass_diameter=d_mid).bypass
    u = mid.bypass.bypass_velocity
    fd = Churchill_1977(WATER.rho * u * g.d / WATER.viscosity, g.roughness / g.d)
    cd = (
        contraction_idelchik(g.area_ratio)
        + K_from_f(fd, g.L, g.d)
        + diffuser_sharp(g.d, g.D, method="Rennels")
    )
    results.append(
        compare(
            CASE_NAME,
            "bypass pig d = 0.3 D: 1/2 rho Cd u^2 (fluids) vs dP drive [Pa]",
            0.5 * WATER.rho * cd * u**2,
            mid.dp_drive,
            TOL_ROOT,
            source="fluids Churchill_1977 + K_from_f + diffuser_sharp",
            note=f"upig = {mid.pig_velocity:.4g} m/s of umix = {U_MIX:g} m/s",
        )
    )
    results.append(
        compare(
            CASE_NAME,
            "bypass pig d = 0.3 D: continuity (umix - upig) A0 = u A1 [m^3/s]",
            (U_MIX - mid.pig_velocity) * math.pi * D**2 / 4,
            u * math.pi * g.d**2 / 4,
            TOL_IDENTITY,
            source="mass conservation through the pig",
        )
    )

    # sweep of the bypass diameter: speed falls monotonically, then the pig sticks
    ratios = np.linspace(0.0, 0.9, SWEEP[level])
    rows, dt = timed(
        lambda: [
            pig_balance(_design(bypass_diameter=r * D), mu=MU_BH, mixture_velocity=U_MIX)
            for r in ratios
        ]
    )
    speed = np.array([b.pig_velocity for b in rows])
    stuck = np.array([b.stuck for b in rows])
    results.append(
        compare(
            CASE_NAME,
            "pig speed non-increasing in bypass diameter: largest rise [m/s]",
            float(max(np.max(np.diff(speed)), 0.0)),
            0.0,
            TOL_IDENTITY * U_MIX,
            kind="abs",
            runtime_s=dt,
            resolution=float(ratios[1] - ratios[0]),
            source="monotone bypass loss (Eq. 2.7)",
        )
    )
    big = rows[-1]
    results.append(
        compare(
            CASE_NAME,
            "bypass d = 0.9 D: stuck pig velocity [m/s]",
            big.pig_velocity,
            0.0,
            0.0,
            kind="abs",
            source="thesis Ch. 1.3: too large a bypass sticks the pig",
            note=f"stuck={big.stuck}; whole flow through the bypass gives {big.dp_pig:.4g} Pa "
            f"< {big.dp_drive:.4g} Pa needed",
        )
    )
    d_stuck = big.stuck_bypass_diameter
    below = pig_balance(
        _design(bypass_diameter=d_stuck * (1 - 1e-6)), mu=MU_BH, mixture_velocity=U_MIX
    )
    above = pig_balance(
        _design(bypass_diameter=min(d_stuck * (1 + 1e-6), D)), mu=MU_BH, mixture_velocity=U_MIX
    )
    results.append(
        compare(
            CASE_NAME,
            "stuck limit d*: moving just below, stuck just above (0 = both) [-]",
            float(below.stuck) + float(not above.stuck),
            0.0,
            0.0,
            kind="abs",
            source="Eq. 2.7 at upig = 0 solved for d",
            note=f"d* = {d_stuck:.5g} m = {d_stuck / D:.4f} D; upig just below "
            f"{below.pig_velocity:.3g} m/s",
        )
    )
    series = {
        "bypass_sweep": {
            "bypass_diameter": ratios * D,
            "d_over_D": ratios,
            "dp_pig": np.array([b.dp_pig for b in rows]),
            "dp_drive": np.array([b.dp_drive for b in rows]),
            "pig_velocity": speed,
            "stuck": stuck.astype(float),
        },
        "setup": {
            "pipe_diameter": [D],
            "mixture_velocity": [U_MIX],
            "mu": [MU_BH],
            "n_disks": [N_DISKS],
            "oversize_pct": [_design().oversize_pct],
            "stuck_bypass_diameter": [d_stuck],
        },
    }
    return {"results": results, "series": series, "stability": _stability()}


def _stability():
    from pigfem.studies.pig import pig_balance
    from pigfem.verify import probe

    D = _design().pipe_diameter

    def run(mu=MU_BH, oversize_pct=None, bypass_ratio=0.3):
        return lambda: pig_balance(
            _design(oversize_pct, bypass_ratio * D), mu=mu, mixture_velocity=U_MIX
        )

    def sane(b):
        ok = b.dp_drive >= 0 and 0.0 <= b.pig_velocity <= U_MIX and b.dp_pig >= 0
        return bool(ok and (b.dp_pig <= b.dp_drive * (1 + 1e-12)))

    def describe(b):
        return (
            f"mu={b.mu:g}, fwall={b.fwall:.4g} N/m, dP={b.dp_drive:.4g} Pa, "
            f"upig={b.pig_velocity:.4g} m/s" + (" (stuck)" if b.stuck else "")
        )

    entries = [
        ("bypass area -> 0 (d = 1e-6 D)", run(bypass_ratio=1e-6)),
        ("bypass area -> pipe area (d = (1 - 1e-9) D)", run(bypass_ratio=1.0 - 1e-9)),
        ("bypass area = pipe area (d = D)", run(bypass_ratio=1.0)),
        ("mu = 0", run(mu=0.0)),
        ("mu = 0.9", run(mu=0.9)),
        ("oversize 0.01 %", run(oversize_pct=0.01)),
        ("oversize 10 %", run(oversize_pct=10.0)),
        ("mu = 0.9, oversize 10 %, d = 0.5 D", run(mu=0.9, oversize_pct=10.0, bypass_ratio=0.5)),
    ]
    return [probe("pig", label, fn, sane=sane, describe=describe) for label, fn in entries]


def figures(run, outdir):
    """Driving pressure and pig speed against bypass diameter, stuck region shaded."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    s = run.series["bypass_sweep"]
    setup = run.series["setup"]
    d = np.asarray(s["bypass_diameter"]) * 1e3
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(6.4, 5.6), sharex=True)
    ax1.plot(d, np.asarray(s["dp_pig"]) / 1e3, label="pressure over the pig")
    ax1.plot(d, np.asarray(s["dp_drive"]) / 1e3, "k--", lw=1, label="needed to move (Eq. 2.8)")
    ax2.plot(d, s["pig_velocity"], label="pig speed")
    ax2.axhline(setup["mixture_velocity"][0], color="k", ls=":", lw=1, label="fluid speed")
    d_stuck = setup["stuck_bypass_diameter"][0]
    if d_stuck is not None:
        for ax in (ax1, ax2):
            ax.axvspan(
                d_stuck * 1e3,
                d[-1],
                color="tab:red",
                alpha=0.15,
                label=f"stuck pig (d > {d_stuck * 1e3:.1f} mm)",
            )
    ax1.set(ylabel="dP [kPa]")
    ax2.set(xlabel="bypass diameter d [mm]", ylabel="pig speed [m/s]")
    ax1.legend(fontsize=8)
    ax2.legend(fontsize=8)
    fig.suptitle(
        f"Baker Hughes disk (53 %), {setup['n_disks'][0]} disks, D = "
        f"{setup['pipe_diameter'][0]:.4f} m ({setup['oversize_pct'][0]:.2f} % oversize), "
        f"mu = {setup['mu'][0]:g}, water at {setup['mixture_velocity'][0]:g} m/s",
        fontsize=9,
    )
    fig.tight_layout()
    path = outdir / f"{CASE_NAME}_bypass_sweep.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=CASE_NAME,
    title="Pig force balance: driving pressure, bypass pig speed, stuck pig, Cordell K",
    source="thesis Eqs. 2.7-2.8, 3.17-3.18, Ch. 8; fluids (Churchill_1977, fittings)",
    description=(
        "A pig of N Baker Hughes sealing disks (53.25 % clamping, E_fit = 1.45 x 12.25 MPa, "
        "mu = 0.3) in the thesis's 12 in line (0.3048 m): the driving pressure closes "
        "dP pi D^2/4 = N Ffriction pi D in motion (each disk pressure-loaded, Eq. 3.17-3.18) "
        "and at rest (unloaded disks, the pull-test friction), Cordell's K = dP D equals "
        "4 N Ffriction, a closed bypass runs the pig at the fluid's speed, the bypass pig's "
        "speed root closes Eq. 2.7 with fluids' Churchill and continuity, the speed falls "
        "monotonically with the bypass diameter until the pig sticks. The stability matrix "
        "takes the bypass area to 0 and to the pipe area, mu to 0 and 0.9 and the oversize "
        "to 0.01 % and 10 %."
    ),
    tolerance_reason=(
        "Every check is an exact relation or a root closed to round-off: round-off "
        "tolerances (1e-12; 1e-10 where fluids' separately evaluated Churchill enters)."
    ),
    compute=compute,
    ladders={
        "quick": f"{SWEEP['quick']} bypass diameters",
        "full": f"{SWEEP['full']} bypass diameters",
    },
    figures=figures,
)
