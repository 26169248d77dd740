"""Contact stability: penalty over decades, pure penalty vs augmented Lagrangian, a disk at 10 %.

Each stability entry must converge with sane output or stop with a named pigfem error:

- the Hertz cylinder (linear, coarse mesh) at 0.5 m indentation with the penalty from
  0.1 to 1e5 E*/h, augmented (Uzawa) and pure penalty;
- the bh-53 disk (Hencky) in a rigid pipe to 10 % oversize at mu = 0 and mu = 0.9. At
  mu = 0 nothing breaks the z-symmetry: in large steps Newton stays on the flat, hoop-
  compressed branch past its buckling point (rotation 0, Fcirc ~10x the bent disk's), a
  converged but unstable equilibrium; small steps find the bent branch (pipe_contact).

Besides the matrix, a penalty study at 0.02 m indentation: the pure-penalty half-width, peak
pressure and force approach the augmented-Lagrangian answer as the penalty grows (the
penetration falls like 1 / eps), so the penalty's effect vanishes; the augmented answer does
not depend on the penalty (to the Uzawa tolerance).
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare, probe

NAME = "contact_stability"
#: pure penalty at 1e4 E*/h penetrates p / eps ~ 1e-4 h: the force moves by about that
#: fraction of the local strain (~1e-6); a and p0 by less than one part in 1e3 (edge nodes)
PENALTY_LIMIT_TOL = 1e-3
#: the augmented answer is penalty-independent to its multiplier tolerance (1e-6) and the
#: edge fit, which moves with the last active node
AUGMENTED_TOL = 1e-3
DELTA_STUDY = 0.02  # [m]
DELTA_STIFF = 0.5  # [m]
FACTORS = {"quick": (0.1, 10.0, 1e3, 1e5), "full": (0.1, 1.0, 10.0, 100.0, 1e3, 1e4, 1e5)}
STUDY = {"quick": (1.0, 100.0, 1e4), "full": (1.0, 10.0, 100.0, 1e3, 1e4)}
DISK_OVERSIZES = {"quick": (2.0, 5.0, 10.0), "full": (1.0, 2.0, 4.0, 6.0, 8.0, 10.0)}


def _hertz(factor, delta, augmented, size=0.25, refine=2, width=None):
    from pigfem.fem.hertz import HertzFEM

    m0 = HertzFEM("linear", size=size, refine=refine, contact_width=width, max_indentation=delta)
    eps = factor * m0.contact.E_star / m0.contact.h
    m = HertzFEM(
        "linear",
        size=size,
        refine=refine,
        contact_width=width,
        max_indentation=delta,
        penalty=eps,
        augmented=augmented,
    )
    return m.run([delta])[0].row()


def _disk(mu, oversizes, size_t):
    from pigfem.core.materials import Hencky
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.disk.pipe import PipeContact, PipeContactModel

    d = get_disk("bh-53")
    sw = PipeContactModel(d, Hencky(12.25e6, 0.45), PipeContact(mu), size=size_t * d.t).sweep(
        oversizes
    )
    return sw


def _sane_hertz(r):
    return r["force"] > 0 and 0 < r["half_width"] < r["radius"] and r["peak_pressure"] > 0


def _describe_hertz(r):
    return (
        f"F {r['force']:.5g} N/m, a {r['half_width']:.4g} m, p0 {r['peak_pressure']:.4g} "
        f"Pa, penetration {r['penetration']:.2g} m"
    )


def compute(level):
    results, stability = [], []
    for factor in FACTORS[level]:
        for aug in (True, False):
            stability.append(
                probe(
                    "contact",
                    f"Hertz 0.5 m, penalty {factor:g} E*/h, "
                    f"{'augmented' if aug else 'pure penalty'}",
                    lambda f=factor, a=aug: _hertz(f, DELTA_STIFF, a),
                    sane=_sane_hertz,
                    describe=_describe_hertz,
                )
            )
    for mu in (0.0, 0.9):
        stability.append(
            probe(
                "contact",
                f"bh-53 Hencky in a pipe to 10 % oversize, mu {mu:g}",
                lambda mu=mu: _disk(mu, DISK_OVERSIZES[level], 0.5),
                sane=lambda sw: bool(np.all(sw.column("fcirc") > 0)),
                describe=lambda sw: (
                    f"Fcirc {sw.points[-1].fcirc:.4g} N/rad at "
                    f"{sw.points[-1].oversize_pct:g} %, rim rotation "
                    f"{sw.points[-1].rim_rotation:.3f} rad"
                ),
                iterations=lambda sw: int(sum(p.newton_iterations for p in sw.points)),
            )
        )
    # penalty study: pure penalty tends to the augmented answer
    study = dict(size=0.1, refine=2, width=0.25)
    ref = _hertz(100.0, DELTA_STUDY, True, **study)
    series = {}
    for q in ("force", "half_width", "peak_pressure"):
        errs = []
        for factor in STUDY[level]:
            r = _hertz(factor, DELTA_STUDY, False, **study)
            errs.append(abs(r[q] / ref[q] - 1.0))
        series[f"penalty_{q}"] = {"x": list(STUDY[level]), "y": errs}
        results.append(
            compare(
                NAME,
                f"pure penalty {STUDY[level][-1]:g} E*/h: {q} vs augmented Lagrangian",
                errs[-1],
                0.0,
                PENALTY_LIMIT_TOL,
                kind="abs",
                note="errors over the penalty decades " + ", ".join(f"{e:.2g}" for e in errs),
            )
        )
    force_errs = series["penalty_force"]["y"]
    results.append(
        compare(
            NAME,
            "pure-penalty force error falls with each penalty decade (count of rises)",
            float(np.sum(np.diff(force_errs) > 0)),
            0.0,
            0.0,
            kind="abs",
        )
    )
    other = _hertz(1e4, DELTA_STUDY, True, **study)
    for q in ("force", "half_width", "peak_pressure"):
        results.append(
            compare(
                NAME, f"augmented, penalty 1e4 vs 100 E*/h: {q}", other[q], ref[q], AUGMENTED_TOL
            )
        )
    return {"results": results, "series": series, "stability": stability}


CASE = Case(
    name=NAME,
    title="Contact stability: penalty decades, pure penalty limit, disk at 10 % oversize",
    source="Wriggers, Computational Contact Mechanics (2006) Sec. 6.3; pigfem",
    description=__doc__.strip(),
    tolerance_reason=(
        "pure penalty at 1e4 E*/h penetrates 1e-4 h: 1e-3 on a, p0, F; augmented answers "
        "agree to the Uzawa multiplier tolerance"
    ),
    compute=compute,
    ladders={
        "quick": "4 penalty decades, disk to 10 % in 3 steps (mesh t/2)",
        "full": "7 penalty decades, disk to 10 % in 6 steps",
    },
)
