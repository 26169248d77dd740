"""What the thesis claimed and what pigfem found: the findings table of the report.

Each finding reads the results of one verification case *of this run* (its quantities and
series), so every number on the front page comes from the cases just run, never from text
typed in. A claim whose case did not run, or whose results are missing, says so.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from pigfem.verify.case import CaseRun, Result

__all__ = ["FAMILIES", "Finding", "correction_families", "correction_headline", "findings"]

#: the thesis's correction factor (Ch. 3.3, Table 4.1 caption)
THESIS_COR = 1.45
#: a value "agrees" with a thesis number within this band: about the accuracy with which
#: the thesis's figures and rounded table entries can be read
BAND = 0.05
#: the thesis's "within 3 %" for the pure moment check (Ch. 3.2.2)
BAND_MOMENT = 0.03
#: the thesis's mesh-convergence statement: Fcirc within 1 % (Ch. 3.2)
BAND_MESH = 0.01
#: the thesis's BEM beam statement: within 0.7 % of Bernoulli (Table 6.1)
BAND_BEAM = 0.007
#: the disks of the correction study the thesis states its factor for (clamping, t [m])
THESIS_DISKS = ((0.5325, 0.015), (0.6228, 0.015))
#: how the report names the materials
NAMES = {
    "hencky": "Hencky",
    "neo-hooke": "neo-Hooke",
    "mooney-rivlin": "Mooney-Rivlin",
    "svk": "St.Venant-Kirchhoff",
}
#: material families of the correction factor: label, materials, how they behave
FAMILIES = (
    (
        "large-strain linear (Hencky, neo-Hooke)",
        ("hencky", "neo-hooke"),
        "no softening: they keep stiffening in compression",
    ),
    ("Mooney-Rivlin", ("mooney-rivlin",), "the thesis's non-linear material"),
    (
        "St.Venant-Kirchhoff",
        ("svk",),
        "softens in compression: a stress maximum at a stretch of 1/sqrt(3)",
    ),
)


@dataclass(frozen=True)
class Finding:
    """One row of the findings table.

    Attributes
    ----------
    claim : what the thesis claims
    source : where (chapter, equation, table, figure)
    verdict : ``reproduced``, ``refuted``, ``depends on ...``, ``not run``
    number : pigfem's number(s) from this run
    why : one line of why
    case : the verification case whose section shows it (an anchor on the page)
    status : ``"ok"``, ``"bad"`` or ``"mixed"``, for the colour of the verdict
    """

    claim: str
    source: str
    verdict: str
    number: str
    why: str
    case: str
    status: str


def _pct(x: float) -> str:
    return f"{100 * x:.2g} %" if abs(x) < 0.1 else f"{100 * x:.1f} %"


def _rows(run: CaseRun, pattern: str) -> list[tuple[re.Match, Result]]:
    rx = re.compile(pattern)
    return [(m, r) for r in run.results if (m := rx.search(r.quantity))]


def _span(values: Sequence[float], fmt: str = ".3g") -> str:
    lo, hi = min(values), max(values)
    return f"{lo:{fmt}}" if f"{lo:{fmt}}" == f"{hi:{fmt}}" else f"{lo:{fmt}}-{hi:{fmt}}"


def correction_families(run: CaseRun | None) -> list[dict]:
    """The correction factor per material family, from the ``factors`` series of a run.

    Returns one dict per family that ran: ``family``, ``materials``, ``thesis_disks``
    (C range at 53.25 % and 62.28 % clamping, 15 mm), ``clamping_76`` and ``thin`` (C of
    the 76 % disk and the 10 mm disk, or None), ``band`` (whether the thesis disks lie
    within :data:`BAND` of 1.45) and ``behaviour``.
    """
    if run is None or run.error:
        return []
    f = run.series.get("factors") or {}
    if not f.get("C"):
        return []
    pts = list(zip(f["material"], f["clamping"], f["thickness"], f["C"], strict=True))

    def pick(mats, test):
        return [c for m, cl, t, c in pts if m in mats and test(cl, t)]

    out = []
    for label, mats, behaviour in FAMILIES:
        ran = [m for m in mats if m in f["material"]]
        if not ran:
            continue
        thesis = pick(ran, lambda cl, t: any(_same(cl, t, d) for d in THESIS_DISKS))
        c76 = pick(ran, lambda cl, t: cl > 0.7)
        thin = pick(ran, lambda cl, t: t < 0.0125)
        out.append(
            {
                "family": label,
                "materials": ran,
                "thesis_disks": (min(thesis), max(thesis)) if thesis else None,
                "clamping_76": (min(c76), max(c76)) if c76 else None,
                "thin": (min(thin), max(thin)) if thin else None,
                "band": bool(thesis) and all(abs(c / THESIS_COR - 1) <= BAND for c in thesis),
                "behaviour": behaviour,
            }
        )
    return out


def correction_headline(run: CaseRun | None) -> str:
    """One sentence: what the run shows about the thesis's 1.45, per material family."""
    fams = correction_families(run)
    if not fams:
        return "The correction study did not run."
    agree = [f for f in fams if f["band"]]
    off = [f for f in fams if not f["band"]]

    def names(fs):
        return " and ".join("/".join(NAMES.get(m, m) for m in f["materials"]) for f in fs)

    text = []
    if agree:
        lo = min(f["thesis_disks"][0] for f in agree)
        hi = max(f["thesis_disks"][1] for f in agree)
        text.append(
            f"{names(agree)} give C = {lo:.2f}-{hi:.2f} at the thesis's clamping rates of "
            "53.25 % and 62.28 % (15 mm), the thesis's 1.45"
        )
        lower = [
            f"{what} {_range(f[key])}"
            for f in agree
            for what, key in (("at 76 % clamping", "clamping_76"), ("at 10 mm", "thin"))
            if f[key] is not None
        ]
        if lower:
            text.append("less " + " and ".join(lower) + ", so C is not constant")
    else:
        text.append("no material family gives 1.45 at 53.25 % and 62.28 % clamping")
    if off:
        text.append(
            f"{names(off)} "
            + ", ".join(f"{_range(f['thesis_disks'])} ({f['behaviour']})" for f in off)
            + (" is the outlier" if agree else "")
        )
    return "; ".join(text) + "."


def _same(cl: float, t: float, disk: tuple[float, float]) -> bool:
    return math.isclose(cl, disk[0], abs_tol=1e-6) and math.isclose(t, disk[1], abs_tol=1e-6)


def _range(pair) -> str:
    if pair is None:
        return "not run"
    return (
        f"{pair[0]:.2f}"
        if f"{pair[0]:.2f}" == f"{pair[1]:.2f}"
        else f"{pair[0]:.2f}-{pair[1]:.2f}"
    )


def _correction(run: CaseRun) -> Finding | None:
    fams = correction_families(run)
    if not fams:
        return None
    parts = []
    for fam in fams:
        p = f"{'/'.join(fam['materials'])} {_range(fam['thesis_disks'])}"
        extra = [
            f"{k} {_range(fam[key])}"
            for k, key in (("76 %", "clamping_76"), ("10 mm", "thin"))
            if fam[key] is not None
        ]
        parts.append(p + (f" ({', '.join(extra)})" if extra else ""))
    agree = [f for f in fams if f["band"]]
    lower = any(
        f[k] is not None and f[k][0] < THESIS_COR * (1 - BAND)
        for f in agree
        for k in ("clamping_76", "thin")
    )
    if not agree:
        verdict = "refuted"
    elif lower or len(agree) < len(fams):
        verdict = "depends on material and disk (1.45 at 53.25 % and 62.28 %)"
    else:
        verdict = "reproduced"
    return Finding(
        claim="FEM / analytical wall force = 1.45, constant over clamping and thickness",
        source="Ch. 3.3, Fig. 3.9-3.10",
        verdict=verdict,
        number="C at 53.25 % and 62.28 % (15 mm): " + "; ".join(parts),
        why="1.45 holds at the thesis's clamping rates for materials that do not soften in "
        "compression; the factor falls at 76 % and for thin disks, and "
        "St.Venant-Kirchhoff (softening) gives less everywhere",
        case=run.case,
        status="mixed" if verdict.startswith("depends") else ("ok" if agree else "bad"),
    )


def _linear_vs_mooney(run: CaseRun) -> Finding | None:
    rows = _rows(run, r"max \|Fcirc (\w+) / MR - 1\|, ([\w-]+), 0-([\d.]+) %")
    if not rows:
        return None
    by_form: dict[str, float] = {}
    for m, r in rows:
        by_form[m.group(1)] = max(by_form.get(m.group(1), 0.0), r.value)
    ok = [f for f, v in by_form.items() if v <= BAND]
    fits = _rows(run, r"^E-fit (\w+) at 3 %, 53.25 % \[Pa\]")
    fit = "; ".join(f"E-fit {m.group(1)} {r.value / 1e6:.2f} MPa" for m, r in fits)
    number = ", ".join(f"{f} up to {_pct(v)} from MR" for f, v in by_form.items())
    verdict = (
        "reproduced" if len(ok) == len(by_form) else ("depends on the form" if ok else "refuted")
    )
    if not ok and "svk" in by_form:
        verdict = "refuted for St.Venant-Kirchhoff"
    return Finding(
        claim="the linear material tracks the Mooney-Rivlin disk",
        source="Ch. 3.2.1, Fig. 3.7-3.8",
        verdict=verdict,
        number=number + (f" ({fit}; thesis 12.25 MPa)" if fit else ""),
        why="St.Venant-Kirchhoff softens in compression at the spacer edge; Hencky follows "
        "Mooney-Rivlin (the MR constants are pigfem's assumption)",
        case=run.case,
        status="ok" if verdict == "reproduced" else ("mixed" if ok else "bad"),
    )


def _pure_moment(run: CaseRun) -> Finding | None:
    rows = _rows(run, r"analytical / FEM moment, (\w+), beta ([\d.]+) rad")
    if not rows:
        return None
    ratios = [r.value / r.reference for _, r in rows]
    betas = [float(m.group(2)) for m, _ in rows]
    within = all(abs(q - 1) <= BAND_MOMENT for q in ratios)
    return Finding(
        claim="analytical moment balance within 3 % of the FEM (rim moment only)",
        source="Ch. 3.2.2",
        verdict="reproduced" if within else "refuted",
        number=f"analytical / FEM {_span(ratios, '.2f')} at beta {_span(betas, '.2f')} rad",
        why="the model's bending term E t^3 rp / (12 R) lacks 1/(1 - nu^2) and the hoop "
        "curvature; the FEM agrees with Kirchhoff's annular plate",
        case=run.case,
        status="ok" if within else "bad",
    )


def _finest(rows: list[tuple[re.Match, Result]]) -> tuple[re.Match, Result] | None:
    if not rows:
        return None
    return max(rows, key=lambda mr: float(mr[0].group(1)))


def _bem_beam(run: CaseRun) -> Finding | None:
    thesis = _finest(_rows(run, r"thesis BCs vs Bernoulli, (\d+) nodes"))
    if thesis is None:
        return None
    exact = _finest(_rows(run, r"exact boundary data, (\d+) nodes"))
    order = _rows(run, r"observed order of the exact-data")
    within = thesis[1].error <= BAND_BEAM
    extra = ""
    if exact is not None:
        extra = f"; exact boundary data: {_pct(exact[1].error)} at {exact[0].group(1)} nodes"
        if order:
            extra += f", order {order[0][1].value:.2f}"
    return Finding(
        claim="BEM cantilever within 0.7 % of Bernoulli",
        source="Ch. 6, Eq. 6.32, Table 6.1",
        verdict="reproduced" if within else "refuted (the BEM itself is verified)",
        number=f"{_pct(thesis[1].error)} from Bernoulli at {thesis[0].group(1)} nodes{extra}",
        why="Bernoulli omits shear (6 % at L/h = 5) and one supporting node is a point load: "
        "the thesis's 0.7 % is not discretization error",
        case=run.case,
        status="ok" if within else "mixed",
    )


def _hertz(run: CaseRun) -> Finding | None:
    rows = _rows(run, r"^(a|p0) \[\w+\] at 0.02 m vs Hertz, finest mesh")
    if not rows:
        return None
    orders = _rows(run, r"^observed order of (a|p0)")
    ok = all(r.passed for _, r in rows)
    num = ", ".join(f"{m.group(1)} {_pct(r.error)}" for m, r in rows)
    if orders:
        num += "; orders " + ", ".join(f"{r.value:.2f}" for _, r in orders)
    return Finding(
        claim="the FEM cylinder contact reproduces Hertz",
        source="App. D.2, Fig. D.3",
        verdict="reproduced" if ok else "refuted",
        number=f"{num} (0.02 m indentation)",
        why="a small-strain check; the FEM leaves Hertz once a/R is no longer small",
        case=run.case,
        status="ok" if ok else "bad",
    )


def _ehl_film(run: CaseRun) -> Finding | None:
    rows = _rows(run, r"^peak film on the chamfer / sigma at ([\d.]+) m/s")
    if not rows:
        return None
    scheme = _rows(run, r"chamfer peak film / sigma vs thesis scheme")
    same = max((r.error for _, r in scheme), default=math.nan)
    ok = all(r.passed for _, r in rows)
    return Finding(
        claim="peak film height 0.24-1.8 sigma at 0.31-10 m/s",
        source="Ch. 5, Table 5.1",
        verdict="reproduced" if ok else "refuted",
        number=", ".join(f"{r.value:.2f}" for _, r in rows)
        + f" sigma (thesis {', '.join(f'{r.reference:.2g}' for _, r in rows)})",
        why="the thesis's own discretization solved by pigfem gives pigfem's numbers"
        + (f" (within {_pct(same)})" if math.isfinite(same) else ""),
        case=run.case,
        status="ok" if ok else "bad",
    )


def _ehl_force(run: CaseRun) -> Finding | None:
    rows = _rows(run, r"^conservation of force Fwall/int Pt at ([\d.]+) m/s")
    if not rows:
        return None
    ok = [r.passed for _, r in rows]
    return Finding(
        claim="conservation of force Fwall / int Pt 0.88-0.53 at 0.31-10 m/s",
        source="Ch. 5, Table 5.1",
        verdict="reproduced"
        if all(ok)
        else ("reproduced at low speed only" if any(ok) else "refuted"),
        number=", ".join(f"{r.value:.3f}" for _, r in rows)
        + f" (thesis {', '.join(f'{r.reference:.3g}' for _, r in rows)})",
        why="the stated equations admit a narrow range of this ratio (case ehl_limits); the "
        "outer thesis values lie outside it",
        case=run.case,
        status="ok" if all(ok) else ("mixed" if any(ok) else "bad"),
    )


def _bem_lubrication(run: CaseRun) -> Finding | None:
    best = _finest(_rows(run, r"mean land film height / sigma vs thesis Fig. 7.4, (\d+) nodes"))
    if best is None:
        return None
    m, r = best
    return Finding(
        claim="BEM lubricated land at 5.2 sigma film height",
        source="Ch. 7, Table 7.1, Fig. 7.4",
        verdict="reproduced" if r.passed else "refuted",
        number=f"{r.value:.2f} sigma mean land film at {m.group(1)} nodes",
        why="the interference needs far more wall force than a face at 5.2 sigma carries "
        "through the fluid: the land is mostly in asperity contact",
        case=run.case,
        status="ok" if r.passed else "bad",
    )


def _bypass(run: CaseRun) -> Finding | None:
    rows = _rows(run, r"^Cd (plain|disk) bypass at Re=")
    if not rows:
        return None
    ok = all(r.passed for r in run.results if not r.informational)
    cds: dict[str, list[float]] = {}
    for m, r in rows:
        cds.setdefault(m.group(1), []).append(r.value)
    worst = max((r.error for _, r in rows), default=0.0)
    return Finding(
        claim="bypass discharge coefficient from Churchill and Idelchik",
        source="Ch. 8, Eqs. 8.1-8.6, Table 8.1",
        verdict="reproduced" if ok else "refuted",
        number="; ".join(f"Cd {k} {_span(v, '.3g')}" for k, v in cds.items())
        + f" (max. rel. diff. vs fluids {worst:.1g})",
        why="pigfem's loss chain matches the independent fluids library term by term",
        case=run.case,
        status="ok" if ok else "bad",
    )


def _mesh(run: CaseRun) -> Finding | None:
    rows = _rows(run, r"^Fcirc at 3 % vs finest mesh")
    if not rows:
        return None
    worst = max(r.error for _, r in rows)
    order = _rows(run, r"^observed order of Fcirc")
    within = worst <= BAND_MESH
    return Finding(
        claim="disk mesh convergence: Fcirc changes by less than 1 %",
        source="Ch. 3.2",
        verdict="reproduced" if within else "refuted",
        number=f"{_pct(worst)} coarsest to finest"
        + (f", observed order {order[0][1].value:.2f}" if order else ""),
        why="first order is expected: the spacer edge and the load end are r^(1/2) singularities",
        case=run.case,
        status="ok" if within else "bad",
    )


def _fe_ehl(run: CaseRun) -> Finding | None:
    orders = _rows(run, r"^observed order of (\S+) at ([\d.]+) m/s")
    errors = _rows(run, r"^(\S+) \[.*\] at rim h ([\d.]+) mm vs Richardson")
    if not orders or not errors:
        return None
    ok = all(r.passed for _, r in orders + errors)
    mu = [r for m, r in errors if m.group(1) == "mu"]
    speed = orders[0][0].group(2)
    number = "observed orders " + " / ".join(f"{r.value:.2f}" for _, r in orders)
    number += " (" + " / ".join(m.group(1) for m, _ in orders) + ")"
    if mu:
        number = f"mu {mu[0].reference:.3f} at {speed} m/s (extrapolated); {number}"
    number += f"; finest rung within {_pct(max(r.error for _, r in errors))}"
    return Finding(
        claim="lubrication coupled to the large-deformation FE disk (future work)",
        source="Ch. 7, 9.2.2",
        verdict="built, mesh-converged" if ok else "built, not converged",
        number=number,
        why="bh-53 at 3 % with a 5 mm rounded rim: second order in the rim element size; "
        "a chamfered rim does not converge (fe_ehl_chamfer)",
        case=run.case,
        status="ok" if ok else "bad",
    )


#: (case, claim, source, reader) in the order of the findings table
_CLAIMS: tuple[tuple[str, str, str, Callable[[CaseRun], Finding | None]], ...] = (
    ("correction_factor", "correction factor 1.45, constant", "Ch. 3.3", _correction),
    ("linear_vs_mooney", "linear tracks Mooney-Rivlin", "Ch. 3.2.1", _linear_vs_mooney),
    ("pure_moment", "pure moment within 3 %", "Ch. 3.2.2", _pure_moment),
    ("disk_mesh_convergence", "mesh convergence < 1 %", "Ch. 3.2", _mesh),
    ("bem_beam", "BEM beam within 0.7 % of Bernoulli", "Table 6.1", _bem_beam),
    ("hertz_cylinder", "Hertz contact", "App. D.2", _hertz),
    ("ehl_table51", "Table 5.1 film height", "Table 5.1", _ehl_film),
    ("ehl_table51", "Table 5.1 conservation of force", "Table 5.1", _ehl_force),
    ("bem_lubrication", "BEM lubrication 5.2 sigma", "Ch. 7", _bem_lubrication),
    ("fe_ehl_convergence", "lubricated FE disk", "Ch. 7, 9.2.2", _fe_ehl),
    ("bypass_pressure_drop", "bypass Cd", "Ch. 8", _bypass),
)


def findings(runs: Sequence[CaseRun]) -> list[Finding]:
    """The findings table of a report, one row per thesis claim, from this run's cases.

    Parameters
    ----------
    runs : sequence of CaseRun
        The runs of the report.

    Returns
    -------
    list of Finding
        In the order of the thesis's chapters; a claim whose case did not run (or failed
        to produce its results) says so in its verdict.

    Examples
    --------
    >>> from pigfem.report.findings import findings
    >>> rows = findings([])
    >>> len(rows) >= 10, rows[0].verdict
    (True, 'not run')
    """
    by_case = {r.case: r for r in runs}
    out = []
    for case, claim, source, reader in _CLAIMS:
        run = by_case.get(case)
        found = None
        if run is not None and run.error is None:
            found = reader(run)
        if found is None:
            why = "the case raised an error" if run is not None and run.error else ""
            found = Finding(
                claim, source, "not run", "", why or "not in this report", case, "mixed"
            )
        out.append(found)
    return out
