"""The correction factor between the analytical wall force model and the linear-material FEM.

The thesis found FEM / analytical = 1.45, constant over 1-6 % oversize for all clamping
rates and thicknesses (Ch. 3.3). pigfem runs its own disk FEM per material family (E =
12.25 MPa, nu = 0.45, mu = 0.3, the wall load as a traction ramp at the front rim corner):
Hencky, the large-strain "linear" material that does not soften in compression (the
default), Mooney-Rivlin, and St.Venant-Kirchhoff, which softens in compression; the full
level adds neo-Hooke. The analytical model is evaluated at the oversize the FEM reached,
measured at the outermost rim point where the pipe touches. The least-squares factor of
every disk is reported beside the thesis's 1.45; it is not asserted, because it depends on
choices the thesis does not state (kinematic form, load introduction, which point defines
the oversize). What is checked: every disk converges over the whole range (St.Venant-
Kirchhoff at 76 % clamping excepted: it passes its material limit there), pigfem's
tabulated derived factors agree with this run, and Fcirc moves by less than TOL_PATCH when
the corner load patch is halved (spreading the load uniformly over the rim face instead
changes Fcirc by about 9 %, reported).
"""

from __future__ import annotations

from pigfem.verify import Case

NAME = "correction_factor"
THESIS_COR = 1.45
#: thesis comparisons: agreement means within the band the thesis's figures can be read to
TOL_THESIS = 0.05
#: halving the corner load patch (0.3 t -> 0.15 t) must move Fcirc by less than this:
#: far below the 5 % band of the comparison, so the patch width is no hidden parameter
TOL_PATCH = 0.01
#: the tabulated derived factors were measured over six oversizes on the default mesh; four
#: of them, or the finer mesh of the full level, move C by less than this (the disk mesh
#: converges to 0.3 %, case disk_mesh_convergence)
TOL_DERIVED = 0.01
#: the material of pigfem's derived factor (pigfem.studies.correction.DERIVED_FACTORS)
DERIVED_MATERIAL = "hencky"
#: disks (clamping [-], thickness [m]) of the thesis's study, in its order
_ALL = (
    (0.5325, 0.015),
    (0.6228, 0.015),
    (0.76, 0.015),
    (0.5325, 0.010),
    (0.5325, 0.013),
    (0.5325, 0.020),
)
#: the thesis's two clamping rates for which it states the factor at 15 mm
_THESIS_PAIR = _ALL[:2]
LEVELS = {
    # St.Venant-Kirchhoff's 76 % sweep fails past its material limit after about 20 s of
    # step halving, and Mooney-Rivlin tracks Hencky: at quick both run the thesis's two
    # clamping rates only, Hencky every disk
    "quick": {
        "series": {
            "hencky": _ALL,
            "mooney-rivlin": _THESIS_PAIR,
            "svk": _THESIS_PAIR,
        },
        "oversizes": (1.0, 2.0, 4.0, 6.0),
        "size": None,
    },
    "full": {
        "series": {"hencky": _ALL, "neo-hooke": _ALL, "mooney-rivlin": _ALL, "svk": _ALL},
        "oversizes": (1.0, 2.0, 3.0, 4.0, 5.0, 6.0),
        "size": 0.015 / 4,
    },
}


def disk_label(clamping: float, thickness: float) -> str:
    """``"53.25 % / 15 mm"``: a disk of the study as the report names it."""
    return f"{100 * clamping:.2f} % / {1000 * thickness:g} mm"


def _patch_check(results, size):
    from pigfem.core.inputs import material_from
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.disk.tip import DiskModel, TipLoad
    from pigfem.studies.correction import E_LINEAR, MU, NU_LINEAR
    from pigfem.verify import compare

    disk = get_disk("bh-53")
    mat = material_from(DERIVED_MATERIAL, E_LINEAR, NU_LINEAR)
    out = {}
    for label, load in (
        ("corner 0.3 t", TipLoad(MU)),
        ("corner 0.15 t", TipLoad(MU, corner_fraction=0.15)),
        ("uniform rim", TipLoad(MU, patch="rim")),
    ):
        sw = DiskModel(disk, mat, load, size=size).sweep([3.0])
        out[label] = (sw.points[0].fcirc, sw.runtime_s, sw.dofs)
    ref = out["corner 0.3 t"][0]
    results.append(
        compare(
            NAME,
            "Fcirc(corner 0.15 t) / Fcirc(corner 0.3 t) at 3 % [-]",
            out["corner 0.15 t"][0] / ref,
            1.0,
            TOL_PATCH,
            runtime_s=out["corner 0.15 t"][1],
            dofs=out["corner 0.15 t"][2],
            source=f"load patch sensitivity ({DERIVED_MATERIAL}, bh-53)",
        )
    )
    results.append(
        compare(
            NAME,
            "Fcirc(uniform rim) / Fcirc(corner 0.3 t) at 3 % [-]",
            out["uniform rim"][0] / ref,
            1.0,
            TOL_PATCH,
            informational=True,
            runtime_s=out["uniform rim"][1],
            source="load introduction choice",
            note="a load spread over the whole rim face acts nearer the "
            "clamp's axis: the wall force needed is smaller",
        )
    )


def compute(level: str):
    from pigfem.studies.correction import correction_study, derived_factor
    from pigfem.verify import compare

    cfg = LEVELS[level]
    results = []
    series = {}
    factors = {k: [] for k in ("material", "clamping", "thickness", "C", "min", "max")}
    for material, disks in cfg["series"].items():
        study = correction_study(
            material, cases=disks, oversizes_pct=cfg["oversizes"], size=cfg["size"]
        )
        sp = study.spread
        results.append(
            compare(
                NAME,
                f"correction factor C over all disks, {material} [-]",
                study.correction_factor,
                THESIS_COR,
                TOL_THESIS,
                informational=True,
                runtime_s=study.runtime_s,
                source="thesis Ch. 3.3",
                note=(
                    f"pointwise FEM/analytical {sp['min']:.3f}-{sp['max']:.3f} over "
                    f"{len(disks)} disks; "
                    + ("constant" if study.constant else "not constant within the 5 % band")
                ),
            )
        )
        for c, pc in zip(study.cases, sp["per_case"], strict=True):
            label = disk_label(c.clamping, c.thickness)
            series[f"{material} {label}"] = {
                "oversize_pct": list(c.oversize_pct),
                "fcirc_fem": list(c.fcirc_fem),
                "fcirc_analytical": list(c.fcirc_analytical),
                "failure": c.failure,
            }
            if pc["least_squares"] is not None:
                for k, v in (
                    ("material", material),
                    ("clamping", c.clamping),
                    ("thickness", c.thickness),
                    ("C", pc["least_squares"]),
                    ("min", pc["min"]),
                    ("max", pc["max"]),
                ):
                    factors[k].append(v)
                results.append(
                    compare(
                        NAME,
                        f"C, {material}, {label} [-]",
                        pc["least_squares"],
                        THESIS_COR,
                        TOL_THESIS,
                        informational=True,
                        runtime_s=c.runtime_s,
                        dofs=c.dofs,
                        source="thesis Ch. 3.3, Fig. 3.9-3.10",
                        note=f"pointwise {pc['min']:.3f}-{pc['max']:.3f}",
                    )
                )
            if material == DERIVED_MATERIAL and pc["least_squares"] is not None:
                results.append(
                    compare(
                        NAME,
                        f"C vs pigfem's tabulated derived factor, {label} [-]",
                        pc["least_squares"],
                        derived_factor(c.clamping, c.thickness),
                        TOL_DERIVED,
                        source="pigfem.studies.correction.DERIVED_FACTORS",
                    )
                )
            # St.Venant-Kirchhoff passes its material limit in the 76 % disk: reported only
            limit = material == "svk" and c.clamping > 0.7
            results.append(
                compare(
                    NAME,
                    f"converged points, {material}, {label} [-]",
                    len(c.fcirc_fem),
                    len(cfg["oversizes"]),
                    0.0,
                    kind="abs",
                    runtime_s=c.runtime_s,
                    dofs=c.dofs,
                    informational=limit,
                    source="FEM robustness",
                    note=(c.failure or "reached the whole range") if limit else "",
                )
            )
    series["factors"] = factors
    _patch_check(results, cfg["size"])
    return {"results": results, "series": series}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    f = run.series.get("factors")
    if not f or not f["C"]:
        return []
    disks = list(dict.fromkeys(zip(f["clamping"], f["thickness"], strict=True)))
    materials = list(dict.fromkeys(f["material"]))
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.6), gridspec_kw={"width_ratios": [3, 2]})
    ax.axhspan(THESIS_COR * (1 - TOL_THESIS), THESIS_COR * (1 + TOL_THESIS), color="0.9")
    ax.axhline(THESIS_COR, color="k", lw=1, label="thesis 1.45 (band: 5 %)")
    for j, m in enumerate(materials):
        idx = [i for i, mm in enumerate(f["material"]) if mm == m]
        x = np.array([disks.index((f["clamping"][i], f["thickness"][i])) for i in idx])
        x = x + 0.12 * (j - (len(materials) - 1) / 2)
        c = np.array([f["C"][i] for i in idx])
        lo = c - np.array([f["min"][i] for i in idx])
        hi = np.array([f["max"][i] for i in idx]) - c
        ax.errorbar(x, c, yerr=[lo, hi], fmt="os^Dv"[j % 5], color=f"C{j}", capsize=3, label=m)
    ax.set_xticks(range(len(disks)), [disk_label(*d).replace(" / ", "\n") for d in disks])
    ax.set(
        ylabel="C = Fcirc FEM / analytical [-]", title="least-squares C per disk (bars: pointwise)"
    )
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=8, loc="lower left")
    m0 = materials[0]
    for j, d in enumerate(disks):
        s = run.series.get(f"{m0} {disk_label(*d)}")
        if not s or not s["fcirc_fem"]:
            continue
        ratio = np.asarray(s["fcirc_fem"]) / np.asarray(s["fcirc_analytical"])
        bx.plot(s["oversize_pct"], ratio, "o-", color=f"C{j}", label=disk_label(*d))
    bx.axhline(THESIS_COR, color="k", lw=1)
    bx.set(
        xlabel="oversize [%]",
        ylabel="pointwise FEM / analytical [-]",
        title=f"{m0}: ratio vs oversize",
    )
    bx.grid(alpha=0.3)
    if bx.get_legend_handles_labels()[0]:
        bx.legend(fontsize=7)
    fig.suptitle("Correction factor FEM / analytical wall force model (cf. thesis Fig. 3.9-3.10)")
    fig.tight_layout()
    path = outdir / f"{NAME}.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Correction factor FEM / analytical per material family (thesis: 1.45, constant)",
    source="thesis Ch. 3.3, Fig. 3.9-3.10",
    description=__doc__.split("\n\n", 1)[1].replace("\n", " "),
    tolerance_reason=(
        "Thesis comparisons are reported within a 5 % band (figure-reading accuracy), not "
        "asserted. Checks: every disk converges over the whole range (St.Venant-Kirchhoff at "
        "76 % clamping excepted); the Hencky factors agree with pigfem's tabulated derived "
        "factors within 1 % (four or six oversizes, two meshes); halving the corner load "
        "patch moves Fcirc by less than 1 %."
    ),
    compute=compute,
    ladders={k: v["oversizes"] for k, v in LEVELS.items()},
    figures=figures,
)
