"""Hertz cylinder by FEM: a plane-strain cylinder on a rigid flat against Hertz and Winkler.

The thesis's check (App. D.2): R = 2 m, E = 12.25 MPa, nu = 0.45, two equal half cylinders
pressed together. By symmetry the plane between them is a frictionless rigid flat, so pigfem
solves one cylinder (a quarter model) on a rigid flat with augmented-Lagrangian contact:
the pair carries the same force per metre F with the same half-width a and peak pressure
p0, and the pair's approach is twice the indentation of one cylinder (the thesis's pair
indentations 0.02-0.5 m are 0.01-0.25 m here; pigfem sweeps 0.01-0.5 m of one cylinder).
The indentation is the downward displacement of the cut face through the centre (free to
widen), the force its reaction. Checks: a and p0 against Hertz at the smallest indentation
(0.02 m) on the finest mesh of a ladder, the observed order of a and p0 on that ladder
(errors against the finest rung), the balance of contact force and support reaction. The
sweep shows where Hertz stops holding: the small-strain material leaves Hertz as a / R
grows (the half-space idealisation), SVK and Mooney-Rivlin already at small indentations,
by about the strain p0 / E*, since geometric and material nonlinearity act at first order.
The Winkler force-indentation line (K2 = 1.013 E*, Fig. D.3) is compared with the FEM's.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare, order_result, probe, timed

NAME = "hertz_cylinder"
SOURCE = "thesis App. D.2 (Fig. D.2-D.3); Hertz / Johnson (1985) Sec. 4.3"
#: Hertz's half-space result applied to a finite cylinder at a / R = 0.075 (the model
#: error of the idealisation), plus the remaining discretization error of the finest rung
HERTZ_TOL = 0.02
#: contact edge regularity (p ~ sqrt at the edge) limits P2 to about order 1.5
EXPECTED_ORDER = 1.5
#: observed orders scatter on unstructured, non-nested gmsh ladders
ORDER_TOL = 0.5
#: contact force (sum of nodal contact forces) against the support reaction: equilibrium
#: of the converged Newton state (rtol 1e-9 of the force scale)
BALANCE_TOL = 1e-6
#: error cap of a rung against the finest one: the coarsest rung (h = 0.1 m) has about
#: 1.5 elements across the 0.15 m half-width
RUNG_CAP = 0.2
#: where Hertz "holds": the same deviation as HERTZ_TOL, half-space idealisation included
VALID_TOL = 0.02
LADDER = {"quick": (0.4, 0.2, 0.1, 0.05), "full": (0.4, 0.2, 0.1, 0.05, 0.025)}
LADDER_REFINE = 2
LADDER_WIDTH = 0.25  # [m]: refined arc around the 0.02 m contact (a = 0.15 m)
LADDER_DELTA = 0.02  # [m]
SWEEP = {
    "quick": ((0.02, 0.05, 0.1, 0.2, 0.3, 0.5), ("linear",), 0.2, 3),
    "full": (
        (0.01, 0.02, 0.03, 0.05, 0.075, 0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5),
        ("linear", "svk", "mooney-rivlin"),
        0.1,
        2,
    ),
}


def _ladder(level):
    from pigfem.fem.hertz import HertzFEM

    rows = []
    for size in LADDER[level]:

        def solve(size=size):
            m = HertzFEM(
                "linear",
                size=size,
                refine=LADDER_REFINE,
                contact_width=LADDER_WIDTH,
                max_indentation=LADDER_DELTA,
            )
            return m, m.run([LADDER_DELTA])[0]

        (m, pt), _ = timed(solve)
        # solve time only: the gmsh mesh is cached, its first build is not the method's cost
        rows.append((size / 2**LADDER_REFINE, m.dofs, sum(m.timings), pt, m))
    return rows


def compute(level):
    from pigfem.analytical.hertz import effective_modulus, winkler_line_contact, winkler_stiffness
    from pigfem.fem.hertz import HertzFEM

    results, series = [], {}
    rows = _ladder(level)
    h_ref, dofs_ref, t_ref, ref, m_ref = rows[-1]
    note_h = (
        "finite cylinder vs Hertz's half-space at a/R = 0.075; the pair of the thesis gives "
        "the same a and p0 at the same force"
    )
    for q, attr, hattr in (
        ("a [m]", "half_width", "half_width_hertz"),
        ("p0 [Pa]", "peak_pressure", "peak_pressure_hertz"),
    ):
        results.append(
            compare(
                NAME,
                f"{q} at 0.02 m vs Hertz, finest mesh",
                getattr(ref, attr),
                getattr(ref, hattr),
                HERTZ_TOL,
                resolution=h_ref,
                dofs=dofs_ref,
                runtime_s=t_ref,
                source=SOURCE,
                note=note_h,
            )
        )
        errs = []
        for h, dofs, dt, pt, _ in rows[:-1]:
            r = compare(
                NAME,
                f"{q} at 0.02 m, rung h = {h:.4g} m vs finest rung",
                getattr(pt, attr),
                getattr(ref, attr),
                RUNG_CAP,
                resolution=h,
                dofs=dofs,
                runtime_s=dt,
                source="finest rung of the ladder",
            )
            results.append(r)
            errs.append(r.error)
        hs = [row[0] for row in rows[:-1]]
        results.append(
            order_result(
                NAME,
                f"observed order of {q}",
                hs,
                errs,
                EXPECTED_ORDER,
                ORDER_TOL,
                source="least squares over the ladder",
            )
        )
        series[f"ladder_{attr}"] = {"x": hs, "y": errs, "runtime_s": [row[2] for row in rows[:-1]]}
    reaction = -2.0 * m_ref.problem.reaction(m_ref.solution, boundary="flat", component="y")
    results.append(
        compare(
            NAME,
            "contact force vs support reaction [N/m]",
            ref.force,
            reaction,
            BALANCE_TOL,
            source="equilibrium",
        )
    )

    deltas, materials, size, refine = SWEEP[level]
    Es = float(effective_modulus(12.25e6, 0.45))
    for mat in materials:
        m = HertzFEM(mat, size=size, refine=refine, max_indentation=max(deltas))
        pts = m.run(deltas)
        da = [p.half_width / p.half_width_hertz - 1 for p in pts]
        dp = [p.peak_pressure / p.peak_pressure_hertz - 1 for p in pts]
        series[f"sweep_{mat}"] = {
            "x": list(deltas),
            "y": [p.force for p in pts],
            "a_dev": da,
            "p0_dev": dp,
            "a_over_R": [p.half_width / p.radius for p in pts],
        }
        bad = [
            p.indentation
            for p, x, y in zip(pts, da, dp, strict=True)
            if max(abs(x), abs(y)) > VALID_TOL
        ]
        limit = bad[0] if bad else deltas[-1]
        what = (
            "first indentation [m] leaving Hertz by > 2 %"
            if bad
            else ("largest indentation [m], none leaving Hertz by > 2 %")
        )
        for p in pts:
            for q, v, ref_v in (
                ("a [m]", p.half_width, p.half_width_hertz),
                ("p0 [Pa]", p.peak_pressure, p.peak_pressure_hertz),
            ):
                results.append(
                    compare(
                        NAME,
                        f"{mat}: {q} at {p.indentation:g} m vs Hertz",
                        v,
                        ref_v,
                        VALID_TOL,
                        resolution=size / 2**refine,
                        dofs=m.dofs,
                        source=SOURCE,
                        informational=True,
                        note=f"a/R = {p.half_width / p.radius:.3f}; Hertz assumes a << R and "
                        "small strain",
                    )
                )
        results.append(
            compare(
                NAME,
                f"{mat}: {what}",
                limit,
                limit,
                0.0,
                kind="abs",
                informational=True,
                source=SOURCE,
                note="linear: the half-space idealisation fails as a/R grows; SVK, Mooney-Rivlin: "
                "large-deformation terms of order p0/E* (a few % at 0.02 m)",
            )
        )
        if mat == "linear":
            K2 = float(winkler_stiffness(Es, "thesis"))
            w = winkler_line_contact(np.asarray(deltas), 2.0, K2)
            series["winkler_force"] = {"x": list(deltas), "y": np.asarray(w.force).tolist()}
            d0 = [p.half_width**2 / (2 * p.radius) for p in pts]
            wk = winkler_line_contact(np.asarray(d0), 2.0, K2)
            series["fem_force_local"] = {"x": d0, "y": [p.force for p in pts]}
            p = pts[0]
            results.append(
                compare(
                    NAME,
                    f"Winkler F at {p.indentation:g} m (cut-face indentation) vs FEM [N/m]",
                    float(np.asarray(w.force)[0]),
                    p.force,
                    0.2,
                    informational=True,
                    source=SOURCE,
                    note="Winkler's delta is the local approach a^2/(2R); the cut face also moves "
                    "by the bulk compression of the cylinder (Johnson's log term)",
                )
            )
            results.append(
                compare(
                    NAME,
                    f"Winkler F at the FEM's local approach a^2/(2R), {p.indentation:g} m [N/m]",
                    float(np.asarray(wk.force)[0]),
                    p.force,
                    0.2,
                    informational=True,
                    source=SOURCE,
                    note="K2 = 1.013 E* matches neither a (1.178) nor p0 (0.848): F is low by "
                    "about 14 % at the FEM half-width",
                )
            )
            x, pr = m.profile()
            series["profile_linear"] = {
                "x": x.tolist(),
                "y": pr.tolist(),
                "indentation": deltas[-1],
            }
    stability = [
        probe(
            "hertz_fem",
            "linear, indentation 0.5 m, coarse mesh",
            lambda: HertzFEM("linear", size=0.25, refine=2).run([0.1, 0.5])[-1].row(),
            sane=lambda r: r["force"] > 0 and r["half_width"] > 0,
            describe=lambda r: (
                f"F {r['force']:.4g} N/m, a {r['half_width']:.4g} m, "
                f"p0 {r['peak_pressure']:.4g} Pa"
            ),
        ),
    ]
    return {"results": results, "series": series, "stability": stability}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    s = run.series
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    for k in ("half_width", "peak_pressure"):
        if f"ladder_{k}" in s:
            c = s[f"ladder_{k}"]
            ax[0].loglog(c["runtime_s"], c["y"], "o-", label=k)
    ax[0].set(xlabel="run time [s]", ylabel="error vs finest rung [-]", title="mesh ladder")
    # a run-time span under one decade: minor tick labels of a log axis overprint each other
    ax[0].xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax[0].legend(fontsize=7)
    for mat in ("linear", "svk", "mooney-rivlin"):
        c = s.get(f"sweep_{mat}")
        if c:
            ax[1].plot(c["x"], np.asarray(c["a_dev"]) * 100, "o-", label=f"{mat}: a")
            ax[1].plot(c["x"], np.asarray(c["p0_dev"]) * 100, "s--", label=f"{mat}: p0")
            ax[2].plot(c["x"], np.asarray(c["y"]) / 1e6, "o-", label=f"FEM {mat}")
    ax[1].axhspan(-2, 2, color="0.9")
    ax[1].set(xlabel="indentation [m]", ylabel="FEM / Hertz - 1 [%]", title="leaving Hertz")
    ax[1].legend(fontsize=6)
    for k, lab in (
        ("winkler_force", "Winkler K2 = 1.013 E*"),
        ("fem_force_local", "FEM vs its a^2/(2R)"),
    ):
        if k in s:
            ax[2].plot(s[k]["x"], np.asarray(s[k]["y"]) / 1e6, "--", label=lab)
    ax[2].set(xlabel="indentation [m]", ylabel="F [MN/m]", title="force-indentation (Fig. D.3)")
    ax[2].legend(fontsize=6)
    fig.tight_layout()
    path = outdir / "hertz_cylinder.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Hertz line contact by FEM: cylinder R = 2 m on a rigid flat (thesis App. D.2)",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "2 % at 0.02 m: Hertz's half-space idealisation at a/R = 0.075 plus the "
        "finest rung's discretization); order 1.5 +- 0.5: square-root contact edge on "
        "unstructured ladders; balance: Newton tolerance"
    ),
    compute=compute,
    ladders={
        "quick": "sizes 0.4-0.05 m (refine 2), linear sweep of 6 indentations",
        "full": "sizes 0.4-0.025 m, 12 indentations, linear/SVK/Mooney-Rivlin",
    },
    figures=figures,
)
