"""Linear against non-linear disk material: Fcirc vs oversize, and the thesis's E-fit.

Thesis Ch. 3.2.1, Fig. 3.7 (clamping 53.25 / 62.28 / 76 %, oversize to 7 % and to 30 %) and
Fig. 3.8 (thickness 13 / 15 / 20 mm at 53.25 %): the "linear" material (E = 12.25 MPa,
nu = 0.45) in both large-deformation forms (St.Venant-Kirchhoff and Hencky; the thesis does
not say which its ADINA model used) against pigfem's assumed Mooney-Rivlin material (the
thesis's constants are unpublished; see :func:`pigfem.core.materials.default_mooney_rivlin`).

Checks (pigfem's own expectations): Fcirc increases with oversize; at small oversize (rim
centre displacement, where the strains are small) every form approaches the Mooney-Rivlin
disk: SVK and Hencky within three times the largest strain, shrinking with the oversize,
and the small-strain
linear model with a difference of first order in the oversize (geometric non-linearity).
Reported beside the thesis (informational): the largest relative difference linear vs
Mooney-Rivlin per case over 0-7 % and 0-30 %, where a sweep stopped, and the E-fit.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare, order_result

NAME = "linear_vs_mooney"
E = 12.25e6  # [Pa] the thesis's linear material
NU = 0.45
MU = 0.3  # thesis FEM friction coefficient
#: thesis "good agreement" on Fig. 3.7/3.8 read as within 10 %: the plotted linear and
#: non-linear curves are one line width apart at that scale
THESIS_TRACK_TOL = 0.10
#: SVK vs Hencky/Mooney-Rivlin nominal stresses differ by about 3 E e^2 at uniaxial strain e,
#: so the relative Fcirc difference is below 3 x the largest principal strain in the disk
SMALL_STRAIN_FACTOR = 3.0
#: the small-strain model deviates at first order in the oversize; least squares over three
#: rungs at a ratio 2 gives the order to +-0.1
LINEAR_ORDER_TOL = 0.1
#: the E-fit beside the thesis's 12.25 MPa: pigfem's Mooney-Rivlin is an assumption whose
#: small-strain E is 12.25 MPa, so only its large-strain curve moves the fit; 5 % is reported
EFIT_TOL = 0.05
#: E-fit by one solve per material equals the fit read off the sweep to Newton tolerance
EFIT_CONSISTENCY_TOL = 1e-5

#: reached oversizes match the targets to the sweep's 1e-7 rs pipe-radius tolerance [%]
OVERSIZE_SLACK = 1e-3
SMALL_OVERSIZES = (0.05, 0.1, 0.2)  # [%] at the rim centre (load point)
OVERSIZES = {
    "quick": (1.0, 3.0, 5.0, 7.0),
    "full": (0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 10.0, 15.0, 20.0, 25.0, 30.0),
}
#: (disk name, thickness [m] or None)
CASES = {
    "quick": (("bh-53", None),),
    "full": (("bh-53", None), ("bh-62", None), ("bh-76", None), ("bh-53", 0.013), ("bh-53", 0.02)),
}
FORMS = {"quick": ("svk",), "full": ("svk", "hencky")}
EFIT_OVERSIZE = 3.0


def _label(name, t):
    return name if t is None else f"{name}-t{round(t * 1000)}mm"


def _disk(name, t):
    from pigfem.core.sealing_disk import get_disk

    return get_disk(name) if t is None else get_disk(name, t=t)


def _materials(forms):
    from pigfem.core.materials import default_mooney_rivlin
    from pigfem.studies.efit import linear_material

    mats = {f: linear_material(f, E, NU) for f in forms}
    mats["mr"] = default_mooney_rivlin(E, NU)
    return mats


def small_strain(disk, forms=("svk", "hencky"), oversizes=SMALL_OVERSIZES):
    """Fcirc [N/rad] and rim rotation [rad] at small load-point oversizes, per material."""
    from pigfem.core.materials import LinearElastic
    from pigfem.fem.disk.tip import DiskModel, TipLoad

    mats = _materials(forms)
    mats["linear"] = LinearElastic(E, NU)
    out = {}
    for key, mat in mats.items():
        model = DiskModel(disk, mat, TipLoad(MU))
        sw = model.sweep(list(oversizes), measure="load_point", keep_states=True)
        out[key] = {
            "fcirc": sw.column("fcirc"),
            "strain": np.array([max_log_strain(model, x) for x in sw.states]),
            "runtime_s": sw.runtime_s,
            "dofs": sw.dofs,
        }
    return out


def max_log_strain(model, x) -> float:
    """Largest principal logarithmic strain magnitude at the quadrature points [-]."""
    F = model.problem.forms.deformation_gradient(x)
    C = np.einsum("kiEq,kjEq->Eqij", F, F)
    return float(np.max(np.abs(0.5 * np.log(np.linalg.eigvalsh(C)))))


def curves(disk, oversizes, forms):
    """Outermost-point sweeps per material (partial: a failing material keeps its points)."""
    from pigfem.fem.disk.tip import DiskModel, TipLoad

    out = {}
    for key, mat in _materials(forms).items():
        out[key] = DiskModel(disk, mat, TipLoad(MU)).sweep(list(oversizes), partial=True)
    return out


def _max_rel_diff(lin, mr, upto):
    """Largest |Fcirc_lin / Fcirc_MR - 1| over common oversizes <= upto (nan if none)."""
    x_l, x_m = lin.column("oversize_pct"), mr.column("oversize_pct")
    n = min(x_l.size, x_m.size)
    keep = np.arange(n)[x_l[:n] <= upto + OVERSIZE_SLACK]
    if keep.size == 0:
        return float("nan"), 0.0
    r = np.abs(lin.column("fcirc")[keep] / mr.column("fcirc")[keep] - 1.0)
    return float(r.max()), float(x_l[keep].max())


def _small_results(disk, forms):
    from pigfem.verify import timed

    data, dt = timed(small_strain, disk, forms)
    res = []
    mr = data["mr"]["fcirc"]
    src = "pigfem: common small-strain limit"
    eps = data["mr"]["strain"]
    for f in forms:
        diff = np.abs(data[f]["fcirc"] / mr - 1.0)
        res.append(
            compare(
                NAME,
                f"steps where |Fcirc {f} / MR - 1| does not grow with oversize [-]",
                int(np.sum(np.diff(diff) <= 0)),
                0.0,
                0.0,
                kind="abs",
                runtime_s=data[f]["runtime_s"],
                source=src,
                note="the difference vanishes as the oversize goes to zero",
            )
        )
        for i, d in enumerate(SMALL_OVERSIZES):
            res.append(
                compare(
                    NAME,
                    f"|Fcirc {f} / Fcirc MR - 1| at {d:g} % (load point) [-]",
                    diff[i],
                    0.0,
                    SMALL_STRAIN_FACTOR * eps[i],
                    kind="abs",
                    dofs=data[f]["dofs"],
                    runtime_s=data[f]["runtime_s"],
                    source=src,
                    note=f"bound 3 x largest log strain ({eps[i]:.2e}, at the spacer edge)",
                )
            )
    lin = np.abs(data["linear"]["fcirc"] / mr - 1.0)
    res.append(
        order_result(
            NAME,
            "order in oversize of |Fcirc linear / Fcirc MR - 1| [-]",
            list(SMALL_OVERSIZES),
            lin.tolist(),
            1.0,
            LINEAR_ORDER_TOL,
            runtime_s=data["linear"]["runtime_s"],
            source="pigfem: geometric non-linearity is first order",
            note="small-strain kinematics miss the rotation terms, O(delta)",
        )
    )
    series = {
        f"small_{k}": {"x": list(SMALL_OVERSIZES), "y": v["fcirc"].tolist()}
        for k, v in data.items()
    }
    return res, series, dt


def compute(level: str):
    from pigfem.studies.efit import fit_linear_E

    forms = FORMS[level]
    oversizes = OVERSIZES[level]
    results, series = [], {}
    base = _disk("bh-53", None)
    small, small_series, _ = _small_results(base, forms)
    results += small
    series.update(small_series)
    sweeps = {}
    for name, t in CASES[level]:
        label = _label(name, t)
        sw = curves(_disk(name, t), oversizes, forms)
        sweeps[label] = sw
        for key, s in sw.items():
            series[f"fcirc_{key}_{label}"] = {
                "x": s.column("oversize_pct").tolist(),
                "y": s.column("fcirc").tolist(),
                "failure": s.failure,
            }
            fc = s.column("fcirc")
            if fc.size >= 2:
                results.append(
                    compare(
                        NAME,
                        f"non-increasing Fcirc steps, {key} {label} [-]",
                        int(np.sum(np.diff(fc) <= 0)),
                        0.0,
                        0.0,
                        kind="abs",
                        dofs=s.dofs,
                        runtime_s=s.runtime_s,
                        source="pigfem: displacement control, stiffer with more oversize",
                    )
                )
            if s.failure is not None:
                reached = float(s.column("oversize_pct").max()) if s.points else 0.0
                results.append(
                    compare(
                        NAME,
                        f"oversize reached, {key} {label} [%]",
                        reached,
                        oversizes[-1],
                        0.0,
                        kind="abs",
                        runtime_s=s.runtime_s,
                        informational=True,
                        source="thesis Fig. 3.7 (ADINA reached 30 %)",
                        note=s.failure[:240],
                    )
                )
        for f in forms:
            for upto in (7.0, 30.0):
                if upto > oversizes[-1]:
                    continue
                diff, reached = _max_rel_diff(sw[f], sw["mr"], upto)
                if not np.isfinite(diff):
                    continue
                results.append(
                    compare(
                        NAME,
                        f"max |Fcirc {f} / MR - 1|, {label}, 0-{upto:g} % [-]",
                        diff,
                        0.0,
                        THESIS_TRACK_TOL,
                        kind="abs",
                        dofs=sw[f].dofs,
                        runtime_s=sw[f].runtime_s + sw["mr"].runtime_s,
                        informational=True,
                        source="thesis Fig. 3.7/3.8 ('linear tracks non-linear')",
                        note=f"common points up to {reached:g} %; MR constants assumed "
                        "(C01/C10 = 0.25, small-strain E 12.25 MPa)",
                    )
                )
    # E-fit at 3 % and 53.25 %: read off the bh-53 sweeps (Fcirc is proportional to E)
    base_sw = sweeps["bh-53"]
    i = list(oversizes).index(EFIT_OVERSIZE)
    fits = {}
    for f in forms:
        e_fit = E * base_sw["mr"].points[i].fcirc / base_sw[f].points[i].fcirc
        fits[f] = e_fit
        results.append(
            compare(
                NAME,
                f"E-fit {f} at 3 %, 53.25 % [Pa]",
                e_fit,
                E,
                EFIT_TOL,
                runtime_s=base_sw[f].runtime_s,
                informational=True,
                source="thesis Ch. 3.2.1 (12.25 MPa)",
                note="pigfem's Mooney-Rivlin constants are an assumption, not the thesis's",
            )
        )
    if level == "full":
        # the one-solve-per-material fit of pigfem.studies.efit reproduces the sweep's value
        fit = fit_linear_E(base, _materials(())["mr"], EFIT_OVERSIZE, forms[0], nu=NU, mu=MU)
        results.append(
            compare(
                NAME,
                f"fit_linear_E({forms[0]}) vs sweep E-fit [Pa]",
                fit.E,
                fits[forms[0]],
                EFIT_CONSISTENCY_TOL,
                dofs=fit.dofs,
                runtime_s=fit.runtime_s,
                source="pigfem: same solves (path independence, Newton tolerance)",
            )
        )
        # the thesis measured its oversize at the load point, dr / (rs - dr)
        for f in forms:
            lp = fit_linear_E(
                base, _materials(())["mr"], EFIT_OVERSIZE, f, nu=NU, mu=MU, measure="load_point"
            )
            fits[f"{f}_load_point"] = lp.E
            results.append(
                compare(
                    NAME,
                    f"E-fit {f} at 3 % (load-point oversize), 53.25 % [Pa]",
                    lp.E,
                    E,
                    EFIT_TOL,
                    dofs=lp.dofs,
                    runtime_s=lp.runtime_s,
                    informational=True,
                    source="thesis Ch. 3.2.1 (12.25 MPa, oversize dr / (rs - dr))",
                    note="pigfem's Mooney-Rivlin constants are an assumption, not the thesis's",
                )
            )
    series["efit"] = {"x": list(fits), "y": list(fits.values())}
    return {"results": results, "series": series}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = run.series
    clamps = [k for k in ("bh-53", "bh-62", "bh-76") if f"fcirc_mr_{k}" in s]
    thick = [k for k in ("bh-53-t13mm", "bh-53", "bh-53-t20mm") if f"fcirc_mr_{k}" in s]
    styles = {"mr": "-", "svk": "--", "hencky": ":"}
    names = {"mr": "Mooney-Rivlin", "svk": "SVK", "hencky": "Hencky"}
    panels = [("(a) clamping, 0-7 %", clamps, 7.0), ("(b) clamping, 0-30 %", clamps, 30.0)]
    panels.append(("(c) thickness, 53.25 %", thick, 7.0))
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    for ax, (title, labels, xmax) in zip(axes, panels, strict=True):
        for j, label in enumerate(labels):
            for key, ls in styles.items():
                c = s.get(f"fcirc_{key}_{label}")
                if not c:
                    continue
                x, y = np.asarray(c["x"]), np.asarray(c["y"])
                keep = x <= xmax + OVERSIZE_SLACK
                ax.plot(
                    x[keep], y[keep], ls, color=f"C{j}", marker=".", label=f"{names[key]} {label}"
                )
        ax.set_xlabel("oversize (outermost rim point) [%]")
        ax.set_ylabel("Fcirc [N/rad]")
        ax.set_title(title)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    path = outdir / "linear_vs_mooney.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Linear (SVK, Hencky) vs Mooney-Rivlin disk: Fcirc vs oversize and the E-fit",
    source="thesis Ch. 3.2.1, Fig. 3.7 a/b, Fig. 3.8",
    description=(
        "Fcirc against oversize at the outermost rim point for the linear material "
        "(E 12.25 MPa, nu 0.45) in its St.Venant-Kirchhoff and Hencky forms and for "
        "pigfem's assumed Mooney-Rivlin material (same small-strain moduli, C01/C10 0.25), "
        "for clamping 53.25/62.28/76 % to 7 % and 30 % and thickness 13/15/20 mm (full "
        "level; quick: 53.25 %, SVK, to 7 %). Checks: monotonic Fcirc; the small-oversize "
        "limit (load-point oversize 0.05-0.2 %) where all forms meet; the fitted linear E "
        "that matches Mooney-Rivlin at 3 % and 53.25 %."
    ),
    tolerance_reason=(
        "SVK vs hyperelastic nominal stresses differ by 3 E e^2 at strain e, so the small "
        "oversize bound is 3 x the nominal bending strain; the linear model's difference is "
        "first order in oversize (order fitted to +-0.1); the thesis comparisons (10 %, 5 % "
        "on E) are informational because pigfem's Mooney-Rivlin constants are assumed."
    ),
    compute=compute,
    ladders={"quick": list(OVERSIZES["quick"]), "full": list(OVERSIZES["full"])},
    figures=figures,
)
