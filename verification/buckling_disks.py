"""The thesis's sealing disks: buckling oversize and wave number, and their mesh convergence.

pigfem checks the harmonic stability (``n = 0..N``) of the converged states of the disk FEM
along the oversize sweep, with the disk clamped and seated on the pig body, and reports the
oversize at which a ``K_n`` first loses positive definiteness, the wave number ``n`` and
the membrane hoop and radial stresses there. Two loads: the thesis's tip load (a dead
frictional rim load, the rim free) and the rigid pipe with Coulomb friction (the wall holds
the contact nodes radially, bilateral on the active set of each state). Checked: the
critical wave number of the tip-loaded Baker Hughes 53 % disk does not change with the mesh
and its critical oversize moves by less than half the thesis's oversize resolution.
Reported (series): bh-53, bh-62, bh-76 with Hencky under both loads (full level; also
Mooney-Rivlin in the pipe, and the frictionless pipe).

Findings (mesh t/2, Hencky; Mooney-Rivlin within 1-3 %). Under the dead tip load the free
rim wrinkles early, in more waves the more the disk is clamped (bh-53 n = 3 at 0.355 %,
bh-62 n = 4 at 0.82 %, bh-76 n = 5 at 2.41 %): a dead rim load does not follow the rim and
nothing holds it. In the pipe with friction (mu = 0.3) the wall holds the rim and none of the
three disks buckles up to 8 %. Without friction the flat, uniformly compressed disk wrinkles
(bh-53 n = 3 at 1.82 %, bh-62 n = 3 at 2.55 %, bh-76 n = 4 at 4.71 %), before the
axisymmetric jump the pipe-contact case sees. The ratio of the membrane hoop to radial stress
at the critical state is 3.0, 2.3 and 1.5 under the tip load and 1.35, 1.19 and 1.00 in the
frictionless pipe: no single critical ratio covers both loads.

The pipe check leaves the friction tangent out (exact at mu = 0). Reported beside it
(informational): the smallest eigenvalue of ``n = 3`` for bh-53 in the pipe at mu = 0.3 and
2 % oversize with the friction tangent (full slip: the axial friction force follows the
normal force, :mod:`pigfem.fem.buckling.friction`) over the one without. It is not small
(about 2.3 on the mesh t/2): the friction raises it, so the symmetric check is a lower bound
there.
"""

from __future__ import annotations

import time

from pigfem.verify import Case, compare

NAME = "buckling_disks"
SOURCE = "pigfem harmonic stability of the thesis disk FEM (thesis Ch. 3.2, Ch. 9 outlook)"
E, NU = 12.25e6, 0.45
#: half the thesis's oversize resolution (0.1 %): the critical oversize of two meshes
OVERSIZE_TOL_PCT = 0.05
SIZES_T = {"quick": (1 / 2, 1 / 3), "full": (1 / 2, 1 / 3, 1 / 4)}
HARMONICS = {"quick": (0, 2, 3, 4, 5), "full": tuple(range(21))}
#: the tip-load ladder: largest oversize and step [%]
TIP_SWEEP = {"quick": (0.5, 0.25), "full": (1.0, 0.25)}
DISKS = {"quick": (), "full": ("bh-53", "bh-62", "bh-76")}
MAX_PCT = 8.0
#: the friction-tangent line: pipe state (oversize [%], mu, harmonic, mesh size / t)
FRICTION_STATE = (2.0, 0.3, 3, 1 / 2)


def _material(name):
    from pigfem.core.materials import Hencky, default_mooney_rivlin

    return Hencky(E, NU) if name == "hencky" else default_mooney_rivlin(E, NU)


def _run(disk, load, mu, size_t, harmonics, max_pct, step, material="hencky"):
    from pigfem.fem.buckling import disk_buckling
    from pigfem.fem.disk import DiskModel, PipeContact, PipeContactModel, TipLoad

    if load == "tip":
        model = DiskModel(disk, _material(material), TipLoad(mu), size=size_t * disk.t)
    else:
        model = PipeContactModel(disk, _material(material), PipeContact(mu), size=size_t * disk.t)
    return disk_buckling(model, max_pct, step_pct=step, harmonics=harmonics, refinements=2)


def _row(res):
    return {
        "buckling_oversize_pct": res.buckling_oversize_pct,
        "n": res.n,
        "max_oversize_pct": res.max_oversize_pct,
        "hoop_stress": res.hoop_stress,
        "radial_stress": res.radial_stress,
        "dofs": res.dofs,
        "runtime_s": res.runtime_s,
    }


def _friction_effect(disk):
    """Smallest eigenvalue with over without the friction tangent at a pipe state."""
    from pigfem.fem.buckling import (
        StabilityCheck,
        friction_row_map,
        mounted_disk,
        smallest_with_friction,
    )
    from pigfem.fem.buckling.disk import _wall
    from pigfem.fem.disk import PipeContact, PipeContactModel

    pct, mu, n, size_t = FRICTION_STATE
    model = PipeContactModel(disk, _material("hencky"), PipeContact(mu), size=size_t * disk.t)
    x = model.sweep([pct / 2, pct], keep_states=True).states[-1]
    check = StabilityCheck(model.problem, mounted_disk())
    held, extra = _wall(model, check, x)
    (e,) = check.check(x, [n], held=held, extra=extra)
    rows = friction_row_map(check.forms, model.contact, held)
    lam = smallest_with_friction(check, x, n, held, extra, rows)
    return lam.real / e.smallest, int(check.forms.ndofs)


def compute(level):
    from pigfem.core import get_disk

    results, series = [], {}
    bh53 = get_disk("bh-53")
    runs = []
    for s in SIZES_T[level]:
        t0 = time.perf_counter()
        res = _run(bh53, "tip", 0.3, s, HARMONICS[level], *TIP_SWEEP[level])
        runs.append((s, res, time.perf_counter() - t0))
        series[f"tip_bh-53_size_t{s:.3g}"] = _row(res)
    (s0, r0, _), (s1, r1, dt) = runs[-2], runs[-1]
    results.append(
        compare(
            NAME,
            f"critical n, tip-loaded bh-53, mesh t*{s1:.3g} vs t*{s0:.3g} [-]",
            r1.n,
            r0.n,
            0.0,
            kind="abs",
            dofs=r1.dofs,
            runtime_s=dt,
            source="mesh independence",
        )
    )
    results.append(
        compare(
            NAME,
            f"critical oversize, tip-loaded bh-53, mesh t*{s1:.3g} vs t*{s0:.3g} [%]",
            r1.buckling_oversize_pct,
            r0.buckling_oversize_pct,
            OVERSIZE_TOL_PCT,
            kind="abs",
            resolution=s1 * bh53.t,
            dofs=r1.dofs,
            runtime_s=dt,
            source="mesh convergence",
        )
    )
    t0 = time.perf_counter()
    ratio, dofs = _friction_effect(bh53)
    pct, mu, n, size_t = FRICTION_STATE
    results.append(
        compare(
            NAME,
            f"smallest eigenvalue n={n}, bh-53 in the pipe mu={mu:g} at {pct:g} %: with the "
            "friction tangent / without [-]",
            ratio,
            1.0,
            0.0,
            resolution=size_t * bh53.t,
            dofs=dofs,
            runtime_s=time.perf_counter() - t0,
            source="full-slip friction tangent (the check's neglect)",
            informational=True,
            note="not small: the friction raises the eigenvalue, the check is a lower bound",
        )
    )
    for name in DISKS[level]:
        disk = get_disk(name)
        for load, mu, material in (
            ("tip", 0.3, "hencky"),
            ("contact", 0.3, "hencky"),
            ("contact", 0.3, "mooney-rivlin"),
            ("contact", 0.0, "hencky"),
        ):
            res = _run(disk, load, mu, 1 / 2, HARMONICS[level], MAX_PCT, 1.0, material)
            series[f"{load}_{name}_mu{mu:g}_{material}"] = _row(res)
    return {"results": results, "series": series}


CASE = Case(
    name=NAME,
    title="Thesis disks: buckling oversize and wave number (tip load, rigid pipe)",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "critical n exact; the critical oversize of two meshes within 0.05 % oversize, half "
        "the thesis's oversize resolution"
    ),
    compute=compute,
    ladders={
        "quick": "bh-53 tip load, meshes t/2, t/3, n = 0, 2..5, to 0.5 %",
        "full": "meshes t/2..t/4; bh-53/62/76 x tip/pipe mu 0.3 (Hencky, MR)/pipe mu 0, to 8 %",
    },
)
