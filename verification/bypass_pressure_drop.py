"""Bypass pressure drop of the thesis's model pig (Table 8.1, water) against ``fluids``."""

from __future__ import annotations

from pigfem.verify import Case

CASE_NAME = "bypass_pressure_drop"
#: pigfem's Churchill (in logarithms) against fluids' Churchill_1977: round-off (relative)
TOL_LIBRARY = 1e-10
#: Churchill's laminar branch is 16/Re up to terms below 1e-13 at Re <= 1000: round-off
TOL_LAMINAR = 1e-10
#: algebraic identities: round-off
TOL_IDENTITY = 1e-12
#: flow loop steps of 2.5 m^3/h (thesis Ch. 8.2); the upper end is assumed (Fig. 8.3's
#: axis is not in the text), quick: 2.5-25 m^3/h, full: a fine log-spaced sweep
FLOWS_M3H = {"quick": (2.5, 5.0, 10.0, 15.0, 20.0, 25.0), "full": None}
_FULL_POINTS = 60
LAMINAR_RE = (10.0, 100.0, 1000.0)
THESIS_FINDING = (
    "thesis Ch. 8.3: measured dP is ~35 % below Eq. 8.4 (plain bypass) and agrees with "
    "Eq. 8.5 (disk bypass); the measured points are only in Figs. 8.3-8.4"
)


def _reynolds_ladder(level):
    import numpy as np

    from pigfem.flow.pressure_drop import TABLE_8_1, WATER

    area = np.pi * TABLE_8_1.d**2 / 4.0
    flows = FLOWS_M3H[level]
    q = (
        np.asarray(flows)
        if flows is not None
        else np.union1d(np.geomspace(2.5, 25.0, _FULL_POINTS), FLOWS_M3H["quick"])
    )
    u = q / 3600.0 / area
    return q, WATER.rho * u * TABLE_8_1.d / WATER.viscosity


def _fluids_cd(re, kind, friction_on="bypass"):
    """Idelchik's Cd assembled from fluids' parts plus pigfem's hand-written ones."""
    from fluids.core import K_from_f
    from fluids.fittings import diffuser_sharp
    from fluids.friction import Churchill_1977

    from pigfem.flow.losses import contraction_idelchik, deflector_disk_loss
    from pigfem.flow.pressure_drop import TABLE_8_1 as g

    fd = Churchill_1977(float(re), g.roughness / g.d)
    friction = K_from_f(fd, g.L, g.d if friction_on == "bypass" else g.D)
    tail = (
        diffuser_sharp(g.d, g.D, method="Rennels")
        if kind == "plain"
        else deflector_disk_loss(g.d, g.dplate, g.wplate)
    )
    return contraction_idelchik(g.area_ratio) + friction + tail


def compute(level: str):
    import numpy as np
    from fluids.fittings import diffuser_sharp, entrance_sharp
    from fluids.friction import Churchill_1977

    from pigfem.flow.losses import (
        churchill_darcy,
        churchill_fanning,
        contraction_idelchik,
        deflector_disk_loss,
        expansion_borda_carnot,
    )
    from pigfem.flow.pressure_drop import TABLE_8_1, WATER, bypass_pressure_drop
    from pigfem.verify import compare, timed

    g = TABLE_8_1
    eps = g.roughness / g.d
    q, re = _reynolds_ladder(level)
    results = []

    # Churchill: Fanning x 4 against fluids' Darcy, over the loop's range and far beyond
    re_wide = np.concatenate([re, np.geomspace(1e-3, 1e9, 49)])
    mine, dt = timed(churchill_darcy, re_wide, eps)
    ref = np.array([Churchill_1977(float(r), eps) for r in re_wide])
    results.append(
        compare(
            CASE_NAME,
            "Churchill Darcy = 4 x Fanning vs fluids, max rel. diff., Re 1e-3..1e9",
            float(np.max(np.abs(mine / ref - 1.0))),
            0.0,
            TOL_LIBRARY,
            kind="abs",
            runtime_s=dt,
            source="fluids.friction.Churchill_1977 (Darcy)",
            note="thesis Eq. 8.1's leading factor 2 makes it the Fanning factor",
        )
    )
    for r in LAMINAR_RE:
        results.append(
            compare(
                CASE_NAME,
                f"Churchill Fanning at Re={r:g} vs laminar 16/Re",
                churchill_fanning(r, eps),
                16.0 / r,
                TOL_LAMINAR,
                source="Hagen-Poiseuille",
                note="factor 2 gives 16/Re (Fanning); Darcy would be 64/Re",
            )
        )

    # fittings: expansion from fluids, contraction's entrance limit against fluids
    results.append(
        compare(
            CASE_NAME,
            "Borda-Carnot (1 - A1/A0)^2 vs fluids diffuser_sharp",
            expansion_borda_carnot(g.area_ratio),
            diffuser_sharp(g.d, g.D, method="Rennels"),
            TOL_IDENTITY,
            source="fluids.fittings.diffuser_sharp (Rennels)",
        )
    )
    results.append(
        compare(
            CASE_NAME,
            "Idelchik contraction at A1/A0 -> 0 vs fluids entrance_sharp (Idelchik)",
            contraction_idelchik(0.0),
            entrance_sharp(method="Idelchik"),
            TOL_IDENTITY,
            source="fluids.fittings.entrance_sharp (Idelchik)",
            note="0.5(1 - A1/A0)^0.75 is not in fluids: its limit is",
        )
    )
    b = 0.5 * (g.dplate - g.d)
    results.append(
        compare(
            CASE_NAME,
            "disk term of Eq. 8.5 vs 0.55 + 4(b/d - 0.1) + 0.155(d/w)^2",
            deflector_disk_loss(g.d, g.dplate, g.wplate),
            0.55 + 4.0 * (b / g.d - 0.1) + 0.155 * (g.d / g.wplate) ** 2,
            TOL_IDENTITY,
            source="Idelchik disk-valve form, b = (dplate - d)/2",
            note=f"Table 8.1 lies at b/d = {b / g.d:.3f}, w/d = {g.wplate / g.d:.3f}",
        )
    )

    # Cd and dP of both pigs over the loop's range
    series = {}
    for kind in ("plain", "disk"):
        drop, dt = timed(bypass_pressure_drop, g, WATER, re=re, kind=kind)
        cd_all = np.array([_fluids_cd(ri, kind) for ri in re])
        dp_all = 0.5 * WATER.rho * cd_all * drop.velocity**2
        # one Result per flow step of the quick ladder; the full sweep adds its worst case
        shown = np.isin(q, FLOWS_M3H["quick"])
        for qi, ri, cd, dp, cd_ref, dp_ref in zip(
            q[shown],
            re[shown],
            drop.cd[shown],
            drop.dp[shown],
            cd_all[shown],
            dp_all[shown],
            strict=True,
        ):
            results.append(
                compare(
                    CASE_NAME,
                    f"Cd {kind} bypass at Re={ri:.4g} ({qi:.3g} m3/h) [-]",
                    cd,
                    cd_ref,
                    TOL_LIBRARY,
                    resolution=float(qi),
                    runtime_s=dt / re.size,
                    source="fluids Churchill_1977 + K_from_f + diffuser_sharp",
                    note=THESIS_FINDING if kind == "plain" else "disk bypass: agrees (thesis)",
                )
            )
            results.append(
                compare(
                    CASE_NAME,
                    f"dP {kind} bypass at Re={ri:.4g} [Pa]",
                    dp,
                    dp_ref,
                    TOL_LIBRARY,
                    resolution=float(qi),
                    source="Eq. 8.6 with the fluids-assembled Cd",
                )
            )
        if not shown.all():
            worst = float(
                np.max(np.abs(np.concatenate([drop.cd / cd_all, drop.dp / dp_all]) - 1.0))
            )
            results.append(
                compare(
                    CASE_NAME,
                    f"Cd and dP {kind} bypass, {re.size} flows: max rel. diff. vs fluids",
                    worst,
                    0.0,
                    TOL_LIBRARY,
                    kind="abs",
                    runtime_s=dt,
                    source="fluids Churchill_1977 + K_from_f + diffuser_sharp",
                )
            )
        series[f"{kind}_bypass"] = {"re": re, "flow_m3h": q, "cd": drop.cd, "dp": drop.dp}
    printed = bypass_pressure_drop(g, WATER, re=re, kind="plain", friction_on="pipe")
    series["plain_bypass_eq84_as_printed"] = {"re": re, "cd": printed.cd, "dp": printed.dp}
    results.append(
        compare(
            CASE_NAME,
            "Cd plain, Eq. 8.4 as printed (L/D), at the top Re, vs fluids",
            printed.cd[-1],
            _fluids_cd(re[-1], "plain", "pipe"),
            TOL_LIBRARY,
            source="fluids, friction on the pipe diameter",
            note=f"L/D gives {100 * (printed.cd[-1] / series['plain_bypass']['cd'][-1] - 1):.1f}"
            " % vs L/d (pigfem default: the bore's friction on the bore's diameter)",
        )
    )
    return {"results": results, "series": series, "stability": _stability()}


def _stability():
    import numpy as np

    from pigfem.flow.pressure_drop import TABLE_8_1, WATER, BypassGeometry, bypass_pressure_drop
    from pigfem.verify import probe

    g = TABLE_8_1

    def drop(re, **geo):
        kw = {k: getattr(g, k) for k in ("D", "d", "L", "roughness", "dplate", "wplate")}
        kw.update(geo)
        return lambda: bypass_pressure_drop(BypassGeometry(**kw), WATER, re=re, kind="disk")

    def sane(out):
        return bool(np.all(out.cd > 0) and np.all(out.dp >= 0))

    def describe(out):
        return f"Cd {np.min(out.cd):.4g}..{np.max(out.cd):.4g}"

    entries = [
        ("Re = 1e-6 (creeping)", drop(1e-6)),
        ("Re = 1e12", drop(1e12)),
        ("Re 1e-3..1e9, 10,000 points", drop(np.geomspace(1e-3, 1e9, 10_000))),
        ("roughness 5 % of d", drop(1e5, roughness=0.05 * g.d)),
        ("bypass d -> 0 (1e-9 D)", drop(1e5, d=1e-9 * g.D)),
        ("bypass d = D (a tube)", drop(1e5, d=g.D)),
        ("closed bypass d = 0", drop(1e5, d=0.0)),
        ("Re = 0", drop(0.0)),
    ]
    return [probe("flow", label, fn, sane=sane, describe=describe) for label, fn in entries]


def figures(run, outdir):
    """Cd and dP against Re for both bypass pigs (Table 8.1, water)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    s = run.series
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.6))
    for key, label, style in (
        ("plain_bypass", "plain, Eq. 8.4 (L/d)", "-"),
        ("plain_bypass_eq84_as_printed", "plain, Eq. 8.4 as printed (L/D)", ":"),
        ("disk_bypass", "disk, Eq. 8.5", "--"),
    ):
        if key in s:
            ax1.semilogx(s[key]["re"], s[key]["cd"], style, label=label)
            ax2.loglog(s[key]["re"], s[key]["dp"], style, label=label)
    for ax in (ax1, ax2):
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax1.set(xlabel="Re on the bypass [-]", ylabel="Cd [-]")
    ax2.set(xlabel="Re on the bypass [-]", ylabel="dP [Pa]")
    ax1.legend(fontsize=8)
    fig.suptitle("Bypass pig of thesis Table 8.1, water", fontsize=10)
    fig.tight_layout()
    path = outdir / f"{CASE_NAME}.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=CASE_NAME,
    title="Bypass pressure drop (Churchill, Idelchik) of the Table 8.1 pig against fluids",
    source="thesis Ch. 8, Eqs. 8.1-8.6, Table 8.1; fluids 1.x (Churchill_1977, fittings)",
    description=(
        "Churchill's friction factor (Fanning form of Eq. 8.1; fluids returns the Darcy "
        "factor, four times larger) and Idelchik's loss coefficients of the plain (Eq. 8.4) "
        "and disk (Eq. 8.5) bypass pig of Table 8.1 in water, over the flow loop's range "
        "(2.5 m^3/h steps), are cross-checked against the fluids package's Churchill, "
        "Borda-Carnot expansion and K_from_f; the Idelchik contraction (not in fluids) is "
        "checked at its entrance limit, the disk term against the disk-valve form. Context: "
        + THESIS_FINDING
        + ". Eq. 8.4 is printed with L/D; pigfem uses the bore's L/d "
        "(4-7 % higher Cd over the loop's range) and reports the printed form beside it."
    ),
    tolerance_reason=(
        "Same formulas evaluated two ways (logarithms against direct powers): round-off "
        "tolerances, 1e-10 relative: above double-precision round-off amplified by the 12th "
        "and 16th powers in Churchill's formula, far below the effect of any differing term."
    ),
    compute=compute,
    ladders={"quick": "6 flows 2.5-25 m^3/h", "full": f"{_FULL_POINTS} flows 2.5-25 m^3/h"},
    figures=figures,
)
