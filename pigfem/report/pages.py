"""The pages of the verification report: Markdown and self-contained HTML (figures embedded
as base64 PNG), built from the case runs by :func:`pigfem.report.build.write_report`."""

from __future__ import annotations

import base64
import html
import math
from collections.abc import Sequence
from pathlib import Path

from pigfem.verify.case import CaseRun

__all__ = ["format_value", "html_page", "markdown_page"]


def format_value(v) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        if not math.isfinite(v):
            return str(v)
        return f"{v:.4g}"
    return str(v)


_HEAD = [
    "case",
    "quantity",
    "pigfem",
    "reference",
    "source",
    "error",
    "tolerance",
    "pass",
    "time [s]",
]


def _summary_rows(runs: Sequence[CaseRun]) -> list[tuple[bool, list[str]]]:
    rows = []
    for run in runs:
        if run.error:
            rows.append(
                (
                    False,
                    [
                        run.case,
                        "ERROR",
                        run.error,
                        "",
                        "",
                        "",
                        "",
                        "FAIL",
                        format_value(run.runtime_s),
                    ],
                )
            )
        for r in run.results:
            rows.append(
                (
                    "info" if r.informational else r.passed,
                    [
                        r.case,
                        r.quantity,
                        format_value(r.value),
                        format_value(r.reference),
                        r.source,
                        format_value(r.error),
                        format_value(r.tolerance),
                        r.verdict,
                        format_value(r.runtime_s),
                    ],
                )
            )
    return rows


_GLANCE = [
    "case",
    "what is checked",
    "checks passed",
    "thesis comparisons",
    "stability",
    "verdict",
    "time [s]",
]


def _glance_rows(runs: Sequence[CaseRun], cases) -> list[tuple[bool, list[str]]]:
    rows = []
    for run in runs:
        case = cases.get(run.case)
        checks = [r for r in run.results if not r.informational]
        comps = [r for r in run.results if r.informational]
        agree = sum(r.passed for r in comps)
        comp = f"{agree} agree, {len(comps) - agree} differ" if comps else ""
        stab = (
            f"{sum(s.ok for s in run.stability)}/{len(run.stability)} ok" if run.stability else ""
        )
        verdict = "pass" if run.passed else ("ERROR" if run.error else "FAIL")
        rows.append(
            (
                run.passed,
                [
                    run.case,
                    case.title if case else "",
                    f"{sum(r.passed for r in checks)}/{len(checks)}",
                    comp,
                    stab,
                    verdict,
                    format_value(run.runtime_s),
                ],
            )
        )
    return rows


_LEGEND = (
    "Checks decide a case's verdict. Thesis comparisons put pigfem's value beside a "
    "thesis value it does not claim to reproduce; they read 'agrees' or 'differs' and "
    "the note says why."
)


def _stability_rows(runs: Sequence[CaseRun]) -> list[tuple[bool, list[str]]]:
    return [
        (
            s.ok,
            [
                run.case,
                s.model,
                s.inputs,
                s.outcome,
                s.detail,
                format_value(s.iterations),
                format_value(s.runtime_s),
            ],
        )
        for run in runs
        for s in run.stability
    ]


def _bench_rows(bench: dict | None) -> list[tuple[bool, list[str]]]:
    rows = []
    for name, d in (bench or {}).items():
        for k, v in d.items():
            if isinstance(v, (list, tuple)):
                v = ", ".join(format_value(x) for x in v)
            rows.append((True, [name, k, format_value(v)]))
    return rows


def markdown_page(runs, cases, figs, env, level, outdir: Path, extra) -> str:
    """The report as Markdown (figures linked relative to ``outdir``)."""
    n_pass = sum(r.passed for r in runs)
    lines = [
        f"# pigfem verification report ({level})",
        "",
        f"{n_pass} of {len(runs)} cases passed.",
        "",
        "## Cases at a glance",
        "",
        "| " + " | ".join(_GLANCE) + " |",
        "|" + "---|" * len(_GLANCE),
    ]
    lines += [
        "| " + " | ".join(c.replace("|", "/") for c in row) + " |"
        for _, row in _glance_rows(runs, cases)
    ]
    lines += ["", _LEGEND, "", "## All results", ""]
    lines.append("| " + " | ".join(_HEAD) + " |")
    lines.append("|" + "---|" * len(_HEAD))
    for ok, row in _summary_rows(runs):
        cells = [c.replace("|", "/") for c in row]
        if ok is False:
            cells = [f"**{c}**" if c else c for c in cells]
        lines.append("| " + " | ".join(cells) + " |")
    stab = _stability_rows(runs)
    if stab:
        lines += [
            "",
            "## Stability matrix",
            "",
            "| case | model | input | outcome | detail | iterations | time [s] |",
            "|---|---|---|---|---|---|---|",
        ]
        lines += ["| " + " | ".join(c.replace("|", "/") for c in row) + " |" for _, row in stab]
    lines += ["", "## Cases", ""]
    for run in runs:
        case = cases.get(run.case)
        verdict = "passed" if run.passed else "FAILED"
        lines += [f"### {run.case} ({verdict}, {run.runtime_s:.2f} s)", ""]
        if case is not None:
            lines += [
                f"*{case.title}*",
                "",
                case.description,
                "",
                f"Source: {case.source}. Tolerances: {case.tolerance_reason}",
                "",
            ]
        if run.error:
            lines += [f"**Error:** `{run.error}`", ""]
        for p in figs.get(run.case, []):
            lines += [f"![{p.stem}]({p.relative_to(outdir).as_posix()})", ""]
        notes = [f"- {r.quantity}: {r.note}" for r in run.results if r.note]
        if notes:
            lines += ["Notes:", "", *notes, ""]
    if extra["renders"] or extra["render_note"]:
        lines += ["## Renders", ""]
        lines += [f"![{p.stem}]({p.relative_to(outdir).as_posix()})" for p in extra["renders"]]
        if extra["render_note"]:
            lines += ["", f"Missing renders: {extra['render_note']}"]
        lines.append("")
    if extra["bench"]:
        lines += ["## Bench (`pigfem bench`)", "", "| model | quantity | value |", "|---|---|---|"]
        lines += ["| " + " | ".join(row) + " |" for _, row in _bench_rows(extra["bench"])]
        lines.append("")
    lines += ["## Environment", "", "| item | value |", "|---|---|"]
    lines += [f"| {k} | {v} |" for k, v in env.items()]
    return "\n".join(lines) + "\n"


_CSS = """
body{font-family:sans-serif;margin:2em;max-width:1200px;color:#222}
table{border-collapse:collapse;font-size:13px;margin:1em 0}
td,th{border:1px solid #ccc;padding:3px 6px;text-align:left;vertical-align:top}
th{background:#eee} tr.fail td{background:#fdd;color:#900;font-weight:bold}
tr.info td{background:#fff7dd;color:#664}
tr.pass td.v{color:#070} img{max-width:100%;border:1px solid #ddd;margin:4px}
.badge{padding:2px 8px;border-radius:4px;color:#fff}
.ok{background:#2a2} .bad{background:#c22}
"""


def _img(path: Path) -> str:
    data = base64.b64encode(path.read_bytes()).decode()
    return f'<img alt="{html.escape(path.stem)}" src="data:image/png;base64,{data}">'


def _table(head: Sequence[str], rows: Sequence[tuple[bool, list[str]]]) -> str:
    out = ["<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in head) + "</tr>"]
    for ok, row in rows:
        cls = ok if isinstance(ok, str) else ("pass" if ok else "fail")
        out.append(
            f'<tr class="{cls}">' + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>"
        )
    out.append("</table>")
    return "\n".join(out)


def html_page(runs, cases, figs, env, level, extra) -> str:
    """The report as one self-contained HTML page."""
    n_pass = sum(r.passed for r in runs)
    badge = "ok" if n_pass == len(runs) else "bad"
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'>",
        f"<title>pigfem verification ({level})</title><style>{_CSS}</style></head><body>",
        f"<h1>pigfem verification report ({html.escape(level)})</h1>",
        f'<p><span class="badge {badge}">{n_pass} of {len(runs)} cases passed</span></p>',
        "<h2>Cases at a glance</h2>",
        _table(_GLANCE, _glance_rows(runs, cases)),
        f"<p>{html.escape(_LEGEND)}</p>",
        "<h2>All results</h2>",
        _table(_HEAD, _summary_rows(runs)),
    ]
    stab = _stability_rows(runs)
    if stab:
        parts += [
            "<h2>Stability matrix</h2>",
            _table(
                ["case", "model", "input", "outcome", "detail", "iterations", "time [s]"], stab
            ),
        ]
    parts.append("<h2>Cases</h2>")
    for run in runs:
        case = cases.get(run.case)
        verdict = "passed" if run.passed else "FAILED"
        color = "ok" if run.passed else "bad"
        parts.append(
            f'<h3 id="{html.escape(run.case)}">{html.escape(run.case)} '
            f'<span class="badge {color}">{verdict}</span> '
            f"<small>{run.runtime_s:.2f} s</small></h3>"
        )
        if case is not None:
            parts += [
                f"<p><i>{html.escape(case.title)}</i></p>",
                f"<p>{html.escape(case.description)}</p>",
                f"<p><b>Source:</b> {html.escape(case.source)}. <b>Tolerances:</b> "
                f"{html.escape(case.tolerance_reason)}</p>",
            ]
        if run.error:
            parts.append(f'<p style="color:#c00"><b>Error:</b> {html.escape(run.error)}</p>')
        parts += [_img(p) for p in figs.get(run.case, []) if p.exists()]
        notes = [r for r in run.results if r.note]
        if notes:
            parts.append(
                "<ul>"
                + "".join(
                    f"<li>{html.escape(r.quantity)}: {html.escape(r.note)}</li>" for r in notes
                )
                + "</ul>"
            )
    if extra["renders"] or extra["render_note"]:
        parts.append("<h2>Renders</h2>")
        parts += [_img(p) for p in extra["renders"] if p.exists()]
        if extra["render_note"]:
            parts.append(f"<p>Missing renders: {html.escape(extra['render_note'])}</p>")
    if extra["bench"]:
        parts += [
            "<h2>Bench (pigfem bench)</h2>",
            _table(["model", "quantity", "value"], _bench_rows(extra["bench"])),
        ]
    parts += [
        "<h2>Environment</h2>",
        _table(["item", "value"], [(True, [k, v]) for k, v in env.items()]),
        "</body></html>",
    ]
    return "\n".join(parts)
