"""The verification report as one self-contained HTML page.

Order, for a reader who opens it cold: the findings (each thesis claim, pigfem's verdict and
number, why, a link to the case), the correction factor per material family, the cases at a
glance, then one section per case (thesis reference, question, figure, its results folded),
the renders, and the long tables (all results, the stability matrix) folded. Figures are
embedded as base64 PNG; a few lines of inline script sort and filter the tables, so the
page works without a network connection.
"""

from __future__ import annotations

import base64
import html
from collections.abc import Collection, Sequence
from pathlib import Path

from pigfem.report.findings import correction_families, correction_headline, findings
from pigfem.report.pages import (
    _GLANCE,
    _GLANCE_RST,
    _HEAD,
    _HEAD_RST,
    _LEGEND,
    _STAB_HEAD,
    _STAB_RST,
    _bench_rows,
    _glance_rows,
    _stability_rows,
    _summary_rows,
    format_seconds,
    rst_blocks_to_html,
    rst_inline_to_html,
)
from pigfem.verify.case import CaseRun

__all__ = ["html_page"]

_CSS = """
body{font-family:sans-serif;margin:1.5em 2em;max-width:1250px;color:#222;line-height:1.35}
table{border-collapse:collapse;font-size:13px;margin:.6em 0}
td,th{border:1px solid #ccc;padding:3px 6px;text-align:left;vertical-align:top}
th{background:#eee} th.s{cursor:pointer} th.s:after{content:" \\2195";color:#999}
tr.fail td{background:#fdd;color:#900;font-weight:bold}
tr.info td{background:#fff7dd;color:#664} tr.pass td.v{color:#070}
img{max-width:100%;border:1px solid #ddd;margin:4px 0}
.badge{padding:2px 8px;border-radius:4px;color:#fff;white-space:nowrap}
.ok{background:#2a2} .bad{background:#c22} .mixed{background:#c80}
table.findings td{font-size:14px} table.findings td:nth-child(3){min-width:9em}
details{margin:.4em 0 1em} summary{cursor:pointer;color:#036}
nav a{margin-right:1em} input.filter{margin:.3em 0;padding:2px 4px;width:22em}
h3{border-top:1px solid #ddd;padding-top:.8em}
"""

#: sort a table by a clicked header (numbers as numbers) and filter it by a search box
_SCRIPT = """
function num(t){var x=parseFloat(t);return isNaN(x)?null:x}
document.querySelectorAll('table.sortable').forEach(function(tb){
 tb.querySelectorAll('th').forEach(function(th,i){th.className='s';th.onclick=function(){
  var rows=Array.from(tb.querySelectorAll('tr')).slice(1),up=th.dataset.up!=='1';
  th.dataset.up=up?'1':'0';
  rows.sort(function(a,b){var x=a.cells[i].textContent,y=b.cells[i].textContent,
   p=num(x),q=num(y),c=(p!==null&&q!==null)?p-q:x.localeCompare(y);return up?c:-c});
  rows.forEach(function(r){tb.appendChild(r)})}})});
document.querySelectorAll('input.filter').forEach(function(f){f.oninput=function(){
 var s=f.value.toLowerCase(),tb=document.getElementById(f.dataset.table);
 Array.from(tb.querySelectorAll('tr')).slice(1).forEach(function(r){
  r.style.display=r.textContent.toLowerCase().indexOf(s)<0?'none':''})}});
"""


def _img(path: Path) -> str:
    data = base64.b64encode(path.read_bytes()).decode()
    return f'<img alt="{html.escape(path.stem)}" src="data:image/png;base64,{data}">'


def _table(
    head: Sequence[str],
    rows: Sequence[tuple[bool | str, list[str]]],
    rst: Collection[int] = (),
    raw: Collection[int] = (),
    css: str = "",
    table_id: str = "",
) -> str:
    """HTML table; cells of ``rst`` are rst text, of ``raw`` HTML, the others verbatim."""
    attrs = (f' class="{css}"' if css else "") + (f' id="{table_id}"' if table_id else "")
    out = [f"<table{attrs}><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in head) + "</tr>"]
    for ok, row in rows:
        cls = ok if isinstance(ok, str) else ("pass" if ok else "fail")
        cells = (
            c if i in raw else (rst_inline_to_html(c) if i in rst else html.escape(c))
            for i, c in enumerate(row)
        )
        out.append(f'<tr class="{cls}">' + "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def _folded(title: str, body: str, table_id: str = "", open_: bool = False) -> str:
    search = (
        f'<input class="filter" data-table="{table_id}" placeholder="filter rows">'
        if table_id
        else ""
    )
    return f"<details{' open' if open_ else ''}><summary>{title}</summary>{search}{body}</details>"


def _link(case: str) -> str:
    return f'<a href="#{html.escape(case)}">{html.escape(case)}</a>'


def _findings_table(runs: Sequence[CaseRun]) -> str:
    rows = []
    ran = {r.case for r in runs}
    for f in findings(runs):
        verdict = f'<span class="badge {f.status}">{html.escape(f.verdict)}</span>'
        case = _link(f.case) if f.case in ran else html.escape(f.case)
        rows.append(("pass", [f.claim, f.source, verdict, f.number, f.why, case]))
    head = [
        "thesis claim",
        "thesis",
        "pigfem's verdict",
        "pigfem's number (this run)",
        "why",
        "case",
    ]
    return _table(head, rows, raw=(2, 5), css="findings", table_id="findings-table")


def _families_table(runs: Sequence[CaseRun]) -> str:
    run = next((r for r in runs if r.case == "correction_factor"), None)
    fams = correction_families(run)
    if not fams:
        return ""

    def rng(pair):
        return (
            "not run"
            if pair is None
            else (
                f"{pair[0]:.2f}"
                if f"{pair[0]:.2f}" == f"{pair[1]:.2f}"
                else f"{pair[0]:.2f}-{pair[1]:.2f}"
            )
        )

    rows = [
        (
            "pass" if f["band"] else "info",
            [
                f["family"],
                ", ".join(f["materials"]),
                rng(f["thesis_disks"]),
                rng(f["clamping_76"]),
                rng(f["thin"]),
                "yes" if f["band"] else "no",
                f["behaviour"],
            ],
        )
        for f in fams
    ]
    head = [
        "material family",
        "materials run",
        "C at 53.25 % and 62.28 % (15 mm)",
        "C at 76 %",
        "C at 10 mm",
        "within 5 % of 1.45",
        "in compression",
    ]
    lead = correction_headline(run)
    return (
        '<h3 id="correction-families">The correction factor per material family</h3>'
        f"<p>{html.escape(lead)} Least-squares C = Fcirc FEM / Fcirc analytical over the "
        "oversizes of this run, from the case "
        f"{_link('correction_factor')}.</p>" + _table(head, rows)
    )


def _case_section(run: CaseRun, case, figs: Sequence[Path]) -> list[str]:
    verdict = "passed" if run.passed else "FAILED"
    color = "ok" if run.passed else "bad"
    out = [
        f'<h3 id="{html.escape(run.case)}">{html.escape(run.case)} '
        f'<span class="badge {color}">{verdict}</span> '
        f"<small>{format_seconds(run.runtime_s)}</small></h3>"
    ]
    if case is not None:
        out += [
            f"<p><b>Reference:</b> {rst_inline_to_html(case.source)}</p>",
            f"<p><b>Question:</b> {rst_inline_to_html(case.title)}</p>",
        ]
    if run.error:
        out.append(f'<p style="color:#c00"><b>Error:</b> {html.escape(run.error)}</p>')
    out += [_img(p) for p in figs if p.exists()]
    notes = [r for r in run.results if r.note]
    if notes:
        out.append(
            "<ul>"
            + "".join(
                f"<li>{rst_inline_to_html(r.quantity)}: {rst_inline_to_html(r.note)}</li>"
                for r in notes
            )
            + "</ul>"
        )
    if case is not None:
        out.append(
            _folded(
                "what is checked, and why these tolerances",
                rst_blocks_to_html(case.description)
                + f"<p><b>Tolerances:</b> {rst_inline_to_html(case.tolerance_reason)}</p>",
            )
        )
    rows = _summary_rows([run])
    if rows:
        tid = f"results-{run.case}"
        out.append(
            _folded(
                f"results ({len(rows)} rows)",
                _table(_HEAD, rows, _HEAD_RST, css="sortable", table_id=tid),
                tid,
            )
        )
    stab = _stability_rows([run])
    if stab:
        tid = f"stability-{run.case}"
        out.append(
            _folded(
                f"stability entries ({len(stab)})",
                _table(_STAB_HEAD, stab, _STAB_RST, css="sortable", table_id=tid),
                tid,
            )
        )
    return out


def html_page(runs, cases, figs, env, level, extra) -> str:
    """The report as one self-contained HTML page (see the module notes for its order)."""
    n_pass = sum(r.passed for r in runs)
    badge = "ok" if n_pass == len(runs) else "bad"
    glance = []
    for ok, row in _glance_rows(runs, cases):
        glance.append((ok, [_link(row[0]), *row[1:]]))
    nav = " ".join(
        f'<a href="#{a}">{t}</a>'
        for a, t in (
            ("findings", "findings"),
            ("summary", "cases at a glance"),
            ("cases", "cases"),
            ("renders", "renders"),
            ("all-results", "all results"),
            ("stability", "stability matrix"),
            ("environment", "environment"),
        )
    )
    parts = [
        "<!doctype html><html lang='en'><head><meta charset='utf-8'>",
        f"<title>pigfem verification ({html.escape(level)})</title>",
        f"<style>{_CSS}</style></head><body>",
        f"<h1>pigfem verification report ({html.escape(level)})</h1>",
        f'<p><span class="badge {badge}">{n_pass} of {len(runs)} cases passed</span> '
        f"{html.escape(env.get('date', ''))}, pigfem {html.escape(env.get('pigfem', ''))}</p>",
        f"<nav>{nav}</nav>",
        '<h2 id="findings">What the thesis claimed and what pigfem found</h2>',
        _findings_table(runs),
        _families_table(runs),
        '<h2 id="summary">Cases at a glance</h2>',
        _table(_GLANCE, glance, _GLANCE_RST, raw=(0,), css="sortable", table_id="glance"),
        f"<p>{html.escape(_LEGEND)}</p>",
        '<h2 id="cases">Cases</h2>',
    ]
    for run in runs:
        parts += _case_section(run, cases.get(run.case), figs.get(run.case, []))
    parts.append('<h2 id="renders">Renders</h2>')
    parts += [_img(p) for p in extra["renders"] if p.exists()]
    if extra["render_note"]:
        parts.append(f"<p>Missing renders: {html.escape(extra['render_note'])}</p>")
    rows = _summary_rows(runs)
    parts += [
        '<h2 id="all-results">All results</h2>',
        _folded(
            f"all {len(rows)} results",
            _table(_HEAD, rows, _HEAD_RST, css="sortable", table_id="all-results-table"),
            "all-results-table",
        ),
    ]
    stab = _stability_rows(runs)
    parts.append('<h2 id="stability">Stability matrix</h2>')
    parts.append(
        _folded(
            f"{len(stab)} entries, {sum(ok for ok, _ in stab)} ok",
            _table(_STAB_HEAD, stab, _STAB_RST, css="sortable", table_id="stability-table"),
            "stability-table",
        )
        if stab
        else "<p>No stability entries in this run.</p>"
    )
    if extra["bench"]:
        parts += [
            '<h2 id="bench">Bench (pigfem bench)</h2>',
            _table(["model", "quantity", "value"], _bench_rows(extra["bench"])),
        ]
    parts += [
        '<h2 id="environment">Environment</h2>',
        _table(["item", "value"], [(True, [k, v]) for k, v in env.items()]),
        f"<script>{_SCRIPT}</script>",
        "</body></html>",
    ]
    return "\n".join(parts)
