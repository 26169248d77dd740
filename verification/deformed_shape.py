"""Deformed mid-surface of the disk FEM against the analytical constant-curvature arc.

Thesis Ch. 3.2.3, Fig. 3.11: the Baker Hughes disk (53.25 %, t = 15 mm) with the linear
material at 1-6 % oversize. The analytical model bends the free part ``rp..rs`` into an arc
of length ``l = rs - rp``, radius ``R = l / beta``, starting tangent to the undeformed
mid-plane at the spacer edge and bending back toward -z, its end tangent at angle ``beta``
(``beta`` from :func:`pigfem.analytical.wall.solve_beta` for the pipe radius). The FEM mid-surface
is the deformed image of ``z = 0, rp <= r <= rs`` at the same pipe radius (oversize at the
outermost rim point). Reported: the Hausdorff distance between the two curves per oversize
(informational against the thesis's "in agreement"); checked: its mesh independence and that
the FEM state really touches the pipe at the oversize asked for.
"""

from __future__ import annotations

import numpy as np

from pigfem.analytical.arc import analytical_arc, arc_beta
from pigfem.studies.shape import hausdorff
from pigfem.verify import Case, compare

NAME = "deformed_shape"
E = 12.25e6  # [Pa]
NU = 0.45
MU = 0.3
OVERSIZES = (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)
#: thesis "in agreement" read off Fig. 3.11: curves within half a disk thickness of each
#: other look coincident at that plot's scale (the disk is drawn as its mid-line)
THESIS_TOL_T = 0.5
#: P2 mid-surface: the distance changes by less than 2 % of t between two meshes (the
#: spacer-edge singularity is local; the curve's shape is a global quantity)
MESH_TOL_T = 0.02
#: the sweep places the outermost rim point on the pipe to 1e-7 rs (DiskModel); 1e-6 rs
#: is round-off headroom
CONTACT_TOL = 1e-6
SIZES = {"quick": (1 / 3, 1 / 4.5), "full": (1 / 3, 1 / 4.5, 1 / 6)}  # [t]
FORMS = {"quick": ("svk",), "full": ("svk", "hencky")}
N_MID = 81


def shapes(disk, form: str, size_t: float, oversizes=OVERSIZES):
    """FEM mid-surfaces, analytical arcs and their distances at the oversizes."""
    from pigfem.fem.disk.tip import DiskModel, TipLoad
    from pigfem.studies.efit import linear_material

    model = DiskModel(disk, linear_material(form, E, NU), TipLoad(MU), size=size_t * disk.t)
    sw = model.sweep(list(oversizes), keep_states=True)
    mids = [model.midsurface(x, N_MID) for x in sw.states]
    arcs = [analytical_arc(disk, d) for d in oversizes]
    miss = [
        abs(model.outermost_radius(x) - disk.pipe_radius(d)) / disk.rs
        for x, d in zip(sw.states, oversizes, strict=True)
    ]
    steps = [np.diff(m, axis=1) for m in mids]
    return {
        "mid": mids,
        "arc": arcs,
        "length_ratio": np.array([np.linalg.norm(st, axis=0).sum() for st in steps])
        / disk.free_length,
        "end_slope": np.array([np.arctan2(-st[1, -1], st[0, -1]) for st in steps]),
        "beta": np.array([arc_beta(disk, d) for d in oversizes]),
        "distance": np.array([hausdorff(m, a) for m, a in zip(mids, arcs, strict=True)]),
        "miss": np.array(miss),
        "sweep": sw,
    }


def compute(level: str):
    from pigfem.core.sealing_disk import get_disk

    disk = get_disk("bh-53")
    results, series = [], {}
    for form in FORMS[level]:
        runs = [shapes(disk, form, h) for h in SIZES[level]]
        base, finest = runs[0], runs[-1]
        sw = base["sweep"]
        for i, d in enumerate(OVERSIZES):
            results.append(
                compare(
                    NAME,
                    f"max distance FEM mid-surface to arc, {form}, {d:g} % [m]",
                    base["distance"][i],
                    0.0,
                    THESIS_TOL_T * disk.t,
                    kind="abs",
                    resolution=SIZES[level][0] * disk.t,
                    dofs=sw.dofs,
                    runtime_s=sw.runtime_s / len(OVERSIZES),
                    informational=True,
                    source="thesis Fig. 3.11 ('in agreement')",
                    note=f"{base['distance'][i] / disk.t:.2f} t; FEM end slope "
                    f"{base['end_slope'][i]:.3f} vs beta {base['beta'][i]:.3f} rad, length "
                    f"{base['length_ratio'][i]:.3f} l: the FEM curvature is not constant, it "
                    "peaks at the spacer edge and falls toward the rim",
                )
            )
            if form == "svk":
                series[f"fem_{d:g}"] = {
                    "x": base["mid"][i][0].tolist(),
                    "y": base["mid"][i][1].tolist(),
                }
                series[f"arc_{d:g}"] = {
                    "x": base["arc"][i][0].tolist(),
                    "y": base["arc"][i][1].tolist(),
                }
        results.append(
            compare(
                NAME,
                f"max change of the distance, size t/3 to finest, {form} [m]",
                float(np.max(np.abs(finest["distance"] - base["distance"]))),
                0.0,
                MESH_TOL_T * disk.t,
                kind="abs",
                resolution=SIZES[level][-1] * disk.t,
                dofs=finest["sweep"].dofs,
                runtime_s=finest["sweep"].runtime_s,
                source="pigfem: mesh independence of the shape",
            )
        )
        results.append(
            compare(
                NAME,
                f"outermost point off the pipe, {form} [rs]",
                float(base["miss"].max()),
                0.0,
                CONTACT_TOL,
                kind="abs",
                runtime_s=sw.runtime_s,
                source="pigfem: oversize at the outermost point",
            )
        )
        series[f"end_slope_{form}"] = {"x": list(OVERSIZES), "y": base["end_slope"].tolist()}
        series[f"length_ratio_{form}"] = {
            "x": list(OVERSIZES),
            "y": base["length_ratio"].tolist(),
        }
        series[f"max_distance_{form}"] = {"x": list(OVERSIZES), "y": base["distance"].tolist()}
    return {"results": results, "series": series}


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = run.series
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4.5), gridspec_kw={"width_ratios": [2, 1]})
    for j, d in enumerate(OVERSIZES):
        fem, arc = s.get(f"fem_{d:g}"), s.get(f"arc_{d:g}")
        if not fem:
            continue
        ax.plot(fem["x"], fem["y"], "-", color=f"C{j}", label=f"FEM {d:g} %")
        ax.plot(arc["x"], arc["y"], "--", color=f"C{j}", label=f"arc {d:g} %")
    ax.set_aspect("equal")
    ax.set_xlabel("r [m]")
    ax.set_ylabel("z [m]")
    ax.set_title("deformed mid-surface: FEM (SVK) vs analytical arc")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6, ncol=2)
    for key, c in s.items():
        if key.startswith("max_distance_"):
            ax2.plot(c["x"], 1e3 * np.asarray(c["y"]), "o-", label=key[len("max_distance_") :])
    ax2.set_xlabel("oversize [%]")
    ax2.set_ylabel("max distance [mm]")
    ax2.grid(alpha=0.3)
    ax2.legend()
    fig.tight_layout()
    path = outdir / "deformed_shape.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Deformed mid-surface: disk FEM vs the analytical constant-curvature arc",
    source="thesis Ch. 3.2.3, Fig. 3.11",
    description=(
        "Baker Hughes disk, 53.25 %, t 15 mm, linear material E 12.25 MPa, nu 0.45 (SVK; the "
        "full level adds Hencky), mu 0.3, 1-6 % oversize at the outermost rim point. The FEM "
        "mid-surface against the arc of length rs - rp and angle beta of the analytical "
        "model at the same pipe radius: Hausdorff distance per oversize."
    ),
    tolerance_reason=(
        "Thesis 'agreement' read from Fig. 3.11 as within t/2 (informational); the distance "
        "must be mesh independent to 2 % of t (P2, a global shape quantity); the outermost "
        "point sits on the pipe to the sweep's 1e-7 rs."
    ),
    compute=compute,
    ladders={k: [h for h in v] for k, v in SIZES.items()},
    figures=figures,
)
