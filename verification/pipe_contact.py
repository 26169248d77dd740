"""The sealing disk pressed into a rigid pipe wall against the thesis's tip-load model.

pigfem's :class:`~pigfem.fem.disk.pipe.PipeContactModel` closes a rigid pipe on the disk (its
radius stepped from rs to the target, so the oversize is exact) with full-slip Coulomb
friction backward (-z, the pig travels +z); Fcirc is the integrated contact pressure per
radian. It is compared with the tip-load :class:`~pigfem.fem.disk.tip.DiskModel` (the thesis's
frictional rim load, spread over the front corner) at mu = 0, 0.25, 0.3, 0.9 for bh-53 (the
53.25 % disk), and runs 0-7 % for the three clamping rates (bh-53, bh-62, bh-76) with Hencky
(SVK loses material stability at the 76 % disk's spacer edge between 2 and 3 %).

Findings. With friction the disk bends back at once; the sharp front corner touches the
wall (a corner contact, about one element long: the pressure is a concentrated line load),
so the tip-load model's corner ramp is a good stand-in and Fcirc agrees within a few
percent; the rim rotates less in contact (the wall also holds the corner radially).
Without friction (mu = 0) nothing is eccentric: the pipe compresses the flat rim face
uniformly, the disk stays flat (hoop compression, Fcirc far above the tip load's) until it
buckles near 3-4 % and jumps to a bent state. The tip load at mu = 0 bends the disk the
other way (its corner ramp sits at the front corner) so the outermost point is then the
unloaded back corner: the two mu = 0 curves are different problems, reported, not checked.
The corner contact is about one element long on these meshes (0 or 1 element): a sharp
corner is singular, and refining the rim mesh further (refine 4, corner h 0.3 mm) makes
the sweep fail between 2 and 3 %; the contact length for the lubrication model is
therefore a mesh-size bound here, not a converged value.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare

NAME = "pipe_contact"
SOURCE = "thesis Ch. 3.2 (tip-load disk FEM, Fig. 3.7); pigfem DiskModel"
E, NU = 12.25e6, 0.45
#: contact vs tip load with friction: the same bending of the free length; the load
#: patch (contact corner vs a prescribed ramp over 30 % of the rim) moves Fcirc by a few %
TIPLOAD_TOL = 0.05
#: below 1 % the contact disk at high clamping first compresses radially while the rim load
#: bends it at once (the thesis saw the 76 % disk compress first): compared, not checked
TIPLOAD_FROM_PCT = 1.0
#: clamp reactions vs the integrated friction mu Fn: equilibrium of the Newton state
BALANCE_TOL = 1e-6
#: a corner contact: the contact zone spans at most this many boundary elements
CORNER_ELEMENTS = 2.0
OVERSIZES = {"quick": (1.0, 4.0, 7.0), "full": (0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0)}
MUS = {"quick": (0.3,), "full": (0.0, 0.25, 0.3, 0.9)}
CLAMPING = {"quick": ("bh-76",), "full": ("bh-53", "bh-62", "bh-76")}
SIZE_T = {"quick": 1 / 2, "full": 1 / 3}


def _material(name="hencky"):
    from pigfem.core.materials import Hencky, default_mooney_rivlin

    return Hencky(E, NU) if name == "hencky" else default_mooney_rivlin(E, NU)


def _contact_run(disk, mu, oversizes, size, material="hencky"):
    from pigfem.fem.disk.pipe import PipeContact, PipeContactModel

    m = PipeContactModel(disk, _material(material), PipeContact(mu), size=size)
    sw = m.sweep(oversizes, keep_states=True, partial=True)
    lengths = []
    for p, x in zip(sw.points, sw.states, strict=True):
        lengths.append(m.contact_state(x, p.pipe_radius).length)
    return m, sw, lengths


def compute(level):
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.disk.tip import DiskModel, TipLoad

    results, series = [], {}
    ov = OVERSIZES[level]
    bh53 = get_disk("bh-53")
    size = SIZE_T[level] * bh53.t
    for mu in MUS[level]:
        m, sw, lengths = _contact_run(bh53, mu, ov, size)
        tip = DiskModel(bh53, _material(), TipLoad(mu), size=size).sweep(ov, partial=True)
        key = f"bh-53_mu{mu:g}"
        series[f"contact_{key}"] = {
            "x": sw.column("oversize_pct").tolist(),
            "y": sw.column("fcirc").tolist(),
            "rotation": sw.column("rim_rotation").tolist(),
            "contact_length": lengths,
        }
        series[f"tipload_{key}"] = {
            "x": tip.column("oversize_pct").tolist(),
            "y": tip.column("fcirc").tolist(),
            "rotation": tip.column("rim_rotation").tolist(),
        }
        if sw.failure:
            results.append(
                compare(
                    NAME,
                    f"bh-53 mu {mu:g}: contact sweep reached [%]",
                    sw.points[-1].oversize_pct if sw.points else 0.0,
                    ov[-1],
                    1e-9,
                    kind="abs",
                    note=sw.failure,
                )
            )
        for p, q in zip(sw.points, tip.points, strict=False):
            note = (
                "mu = 0: contact compresses the flat rim (symmetric branch, then buckling); "
                "the tip ramp bends the disk forward: different problems"
                if mu == 0
                else f"rim rotation {p.rim_rotation:.3f} (contact) vs {q.rim_rotation:.3f} rad "
                "(tip load): the wall also holds the corner"
            )
            results.append(
                compare(
                    NAME,
                    f"bh-53 mu {mu:g}: Fcirc at {p.oversize_pct:g} % contact vs tip load [N/rad]",
                    p.fcirc,
                    q.fcirc,
                    TIPLOAD_TOL,
                    dofs=m.dofs,
                    runtime_s=sw.runtime_s / len(sw.points),
                    source=SOURCE,
                    note=note,
                    informational=mu == 0 or p.oversize_pct < TIPLOAD_FROM_PCT,
                )
            )
        for p, length in zip(sw.points, lengths, strict=True):
            results.append(
                compare(
                    NAME,
                    f"bh-53 mu {mu:g}: contact length at {p.oversize_pct:g} % [m]",
                    length,
                    CORNER_ELEMENTS * m.contact.h,
                    CORNER_ELEMENTS * m.contact.h,
                    kind="abs",
                    informational=True,
                    note="corner contact when within two elements (h = "
                    f"{m.contact.h:.3g} m); input of the lubrication model",
                )
            )
        if mu == 0.3 and sw.points:
            x = sw.states[-1]
            p = sw.points[-1]
            st = m.contact_state(x, p.pipe_radius)
            act = np.flatnonzero(st.pressure > 0)
            lo, hi = max(act[0] - 3, 0), min(act[-1] + 4, st.position.size)
            series["pressure_bh-53_mu0.3"] = {
                "x": st.position[lo:hi].tolist(),
                "y": st.pressure[lo:hi].tolist(),
                "oversize_pct": p.oversize_pct,
            }
            fz = m.problem.reaction(_Sol(x), boundary="clamp_front", component="z")
            fz += m.problem.reaction(_Sol(x), boundary="clamp_back", component="z")
            results.append(
                compare(
                    NAME,
                    "clamp axial reaction vs mu Fcirc [N/rad]",
                    fz,
                    mu * p.fcirc,
                    BALANCE_TOL,
                    source="equilibrium",
                )
            )
    for name in CLAMPING[level]:
        d = get_disk(name)
        size_d = SIZE_T[level] * d.t
        for mat in ("hencky",) if level == "quick" else ("hencky", "mooney-rivlin"):
            m, sw, lengths = _contact_run(d, 0.3, ov, size_d, mat)
            key = f"{name}_{mat}"
            series[f"clamping_{key}"] = {
                "x": sw.column("oversize_pct").tolist(),
                "y": sw.column("fcirc").tolist(),
                "contact_length": lengths,
            }
            reached = sw.points[-1].oversize_pct if sw.points else 0.0
            results.append(
                compare(
                    NAME,
                    f"{name} {mat} mu 0.3: contact sweep reached [%]",
                    reached,
                    ov[-1],
                    1e-9,
                    kind="abs",
                    dofs=m.dofs,
                    runtime_s=sw.runtime_s,
                    note=sw.failure or "",
                )
            )
            if mat != "hencky" or name == "bh-53":
                continue  # bh-53 Hencky is compared above at every mu
            tip = DiskModel(d, _material(mat), TipLoad(0.3), size=size_d).sweep(ov, partial=True)
            series[f"clamping_tipload_{key}"] = {
                "x": tip.column("oversize_pct").tolist(),
                "y": tip.column("fcirc").tolist(),
            }
            for p, q in zip(sw.points, tip.points, strict=False):
                results.append(
                    compare(
                        NAME,
                        f"{name} {mat} mu 0.3: Fcirc at {p.oversize_pct:g} % contact vs tip "
                        "load [N/rad]",
                        p.fcirc,
                        q.fcirc,
                        TIPLOAD_TOL,
                        dofs=m.dofs,
                        source=SOURCE,
                        note=f"rim rotation {p.rim_rotation:.3f} (contact) vs "
                        f"{q.rim_rotation:.3f} rad (tip load)",
                        informational=p.oversize_pct < TIPLOAD_FROM_PCT,
                    )
                )
    return {"results": results, "series": series}


class _Sol:
    """A state for SolidProblem.reaction (load factor irrelevant: no proportional loads)."""

    def __init__(self, x):
        self.x, self.load_factor = x, 1.0


def figures(run, outdir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = run.series
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    for k, c in s.items():
        if k.startswith("contact_"):
            ax[0].plot(c["x"], c["y"], "o-", label=k[8:] + " contact")
        elif k.startswith("tipload_"):
            ax[0].plot(c["x"], c["y"], "--", label=k[8:] + " tip load")
        elif k.startswith("clamping_tipload_"):
            ax[1].plot(c["x"], c["y"], "--", label=k[17:] + " tip load")
        elif k.startswith("clamping_"):
            ax[1].plot(c["x"], c["y"], "o-", label=k[9:])
    ax[0].set(xlabel="oversize [%]", ylabel="Fcirc [N/rad]", title="bh-53: contact vs tip load")
    ax[1].set(xlabel="oversize [%]", ylabel="Fcirc [N/rad]", title="clamping rates, mu 0.3")
    for a in ax[:2]:
        a.legend(fontsize=6)
    c = s.get("pressure_bh-53_mu0.3")
    if c:
        ax[2].plot(np.asarray(c["x"]) * 1e3, np.asarray(c["y"]) / 1e6, "o-")
        ax[2].set(
            xlabel="z along the wall [mm]",
            ylabel="p [MPa]",
            title=f"rim pressure at {c['oversize_pct']:g} % (bh-53, mu 0.3)",
        )
    fig.tight_layout()
    path = outdir / "pipe_contact.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


CASE = Case(
    name=NAME,
    title="Disk in a rigid pipe (contact, Coulomb slip) vs the tip-load disk FEM",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "5 %: the same bending of the free length under a different load patch (contact "
        "corner vs prescribed ramp); balance: Newton tolerance; sweeps must reach 7 %"
    ),
    compute=compute,
    ladders={
        "quick": "bh-53 mu 0.3 at 1/4/7 %, bh-76 to 7 %, mesh t/2",
        "full": "bh-53 mu 0/0.25/0.3/0.9, 3 clamping rates x Hencky/MR, 0.5-7 %, t/3",
    },
    figures=figures,
)
