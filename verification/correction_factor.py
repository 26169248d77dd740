"""The correction factor between the analytical wall force model and the linear-material FEM.

The thesis found FEM / analytical = 1.45, constant over 1-6 % oversize for all clamping
rates and thicknesses (Ch. 3.3). pigfem runs its own disk FEM (St.Venant-Kirchhoff and
Hencky, the two usual "linear material with large displacements" forms; E = 12.25 MPa,
nu = 0.45, mu = 0.3, the wall load as a traction ramp at the front rim corner) and the
analytical model at the oversize the FEM reached, measured at the outermost rim point where
the pipe touches. The factor and its spread are reported beside the thesis's 1.45; they are
not asserted, because the factor depends on choices the thesis does not state (kinematic
form, load introduction, which point defines the oversize). What is checked: the 53.25 % and
62.28 % disks converge over the whole range, and Fcirc moves by less than TOL_PATCH when the
corner load patch is halved (the load sits where the pipe touches; spreading it uniformly over
the rim face instead changes Fcirc by about 9 %, reported).
"""

from __future__ import annotations

from pigfem.verify import Case

NAME = "correction_factor"
THESIS_COR = 1.45
#: thesis comparisons: agreement means within the band the thesis's figures can be read to
TOL_THESIS = 0.05
#: halving the corner load patch (0.3 t -> 0.15 t) must move Fcirc by less than this:
#: measured 0.2 % on converged meshes, far below the 5 % band of the comparison
TOL_PATCH = 0.01
LEVELS = {
    "quick": {"materials": ("svk",), "oversizes": (1.0, 2.0, 4.0, 6.0), "size": None},
    "full": {
        "materials": ("svk", "hencky"),
        "oversizes": (1.0, 2.0, 3.0, 4.0, 5.0, 6.0),
        "size": 0.015 / 4,
    },
}


def _patch_check(results, size):
    from pigfem.core.materials import StVenantKirchhoff
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.disk.tip import DiskModel, TipLoad
    from pigfem.studies.correction import E_LINEAR, MU, NU_LINEAR
    from pigfem.verify import compare

    disk = get_disk("bh-53")
    mat = StVenantKirchhoff(E_LINEAR, NU_LINEAR)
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
            source="load patch sensitivity (SVK, bh-53)",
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
    from pigfem.studies.correction import correction_study
    from pigfem.verify import compare

    cfg = LEVELS[level]
    results, series = [], {}
    for material in cfg["materials"]:
        study = correction_study(material, oversizes_pct=cfg["oversizes"], size=cfg["size"])
        sp = study.spread
        results.append(
            compare(
                NAME,
                f"correction factor C, {material} [-]",
                study.correction_factor,
                THESIS_COR,
                TOL_THESIS,
                informational=True,
                runtime_s=study.runtime_s,
                source="thesis Ch. 3.3",
                note=(
                    f"pointwise FEM/analytical {sp['min']:.3f}-{sp['max']:.3f}, CV "
                    f"{sp['cv']:.3f}; thesis kinematics and load point unstated"
                ),
            )
        )
        results.append(
            compare(
                NAME,
                f"max |ratio / C - 1|, {material} [-]",
                sp["max_deviation"],
                0.0,
                TOL_THESIS,
                kind="abs",
                informational=True,
                source="thesis: C is constant",
                note="constant" if study.constant else "not constant within the 5 % band",
            )
        )
        for c in study.cases:
            label = f"{material} clamping {100 * c.clamping:.2f} % t {1000 * c.thickness:g} mm"
            series[label] = {
                "oversize_pct": list(c.oversize_pct),
                "fcirc_fem": list(c.fcirc_fem),
                "fcirc_analytical": list(c.fcirc_analytical),
                "fcirc_corrected": [study.correction_factor * f for f in c.fcirc_analytical],
                "failure": c.failure,
            }
            if c.clamping < 0.7:
                results.append(
                    compare(
                        NAME,
                        f"converged points, {label} [-]",
                        len(c.fcirc_fem),
                        len(cfg["oversizes"]),
                        0.0,
                        kind="abs",
                        runtime_s=c.runtime_s,
                        dofs=c.dofs,
                        source="FEM robustness",
                    )
                )
            else:
                results.append(
                    compare(
                        NAME,
                        f"converged points, {label} [-]",
                        len(c.fcirc_fem),
                        len(cfg["oversizes"]),
                        0.0,
                        kind="abs",
                        runtime_s=c.runtime_s,
                        dofs=c.dofs,
                        informational=True,
                        source="FEM robustness",
                        note=c.failure or "reached the whole range",
                    )
                )
    _patch_check(results, cfg["size"])
    return {"results": results, "series": series}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    paths = []
    materials = sorted({k.split()[0] for k in run.series if k != "traceback"})
    for material in materials:
        keys = [k for k in run.series if k.startswith(material + " ")]
        fig, axes = plt.subplots(2, 3, figsize=(11, 6.5), sharex=True)
        for ax, k in zip(axes.ravel(), keys, strict=False):
            s = run.series[k]
            ax.plot(s["oversize_pct"], s["fcirc_fem"], "ko-", label="FEM")
            ax.plot(s["oversize_pct"], s["fcirc_analytical"], "b--", label="analytical")
            ax.plot(s["oversize_pct"], s["fcirc_corrected"], "r-", label="analytical x C")
            ax.set_title(k.split(" ", 1)[1], fontsize=9)
            ax.grid(alpha=0.3)
        for ax in axes[-1]:
            ax.set_xlabel("oversize [%]")
        for ax in axes[:, 0]:
            ax.set_ylabel("Fcirc [N/rad]")
        axes[0, 0].legend(fontsize=8)
        fig.suptitle(f"FEM ({material}) vs analytical wall force model (cf. thesis Fig. 3.9)")
        fig.tight_layout()
        path = outdir / f"correction_factor_{material}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    return paths


CASE = Case(
    name=NAME,
    title="Correction factor FEM / analytical (thesis: 1.45, constant)",
    source="thesis Ch. 3.3, Fig. 3.9-3.10",
    description=__doc__.split("\n\n", 1)[1].replace("\n", " "),
    tolerance_reason=(
        "Thesis comparisons are reported within a 5 % band (figure-reading accuracy), not "
        "asserted. Checks: every point of the 53.25 % and 62.28 % disks converges; halving "
        "the corner load patch moves Fcirc by less than 1 % (measured 0.2 %)."
    ),
    compute=compute,
    ladders={k: v["oversizes"] for k, v in LEVELS.items()},
    figures=figures,
)
