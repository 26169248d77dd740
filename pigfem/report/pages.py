"""The pages of the verification report: Markdown and self-contained HTML (figures embedded
as base64 PNG), built from the case runs by :func:`pigfem.report.build.write_report`.

The texts of a case (description, source, tolerance reason, result quantities, sources and
notes) are written in reStructuredText/numpydoc inline markup; :func:`rst_inline_to_html`
and :func:`rst_inline_to_markdown` render it on the two pages.
"""

from __future__ import annotations

import base64
import html
import math
import re
from collections.abc import Collection, Sequence
from pathlib import Path

from pigfem.verify.case import CaseRun

__all__ = [
    "format_value",
    "html_page",
    "markdown_page",
    "rst_blocks_to_html",
    "rst_inline_to_html",
    "rst_inline_to_markdown",
]

# rst inline markup recognition rules (simplified): an emphasis start-string follows the
# start of text, whitespace or opening punctuation and precedes a non-space; the end-string
# follows a non-space and precedes the end, whitespace or punctuation. So ``E* I`` and
# ``u_r = a * b`` stay plain text, as docutils leaves them.
_BEFORE = r"(?:^|(?<=[\s\-:/'\"<(\[{]))"
_AFTER = r"(?=$|[\s\-.,:;!?)\]}'\"/>])"
_INLINE = re.compile(
    r"(?s:``(?P<literal>\S(?:.*?\S)??)``)"
    r"|:(?:py:)?(?P<role>[a-z]+):`(?P<target>[^`]+)`"
    rf"|{_BEFORE}\*\*(?P<strong>[^\s*](?:[^*]*?[^\s*])?)\*\*{_AFTER}"
    rf"|{_BEFORE}\*(?P<emph>[^\s*](?:[^*]*?[^\s*])?)\*{_AFTER}"
    rf"|{_BEFORE}`(?P<cite>[^`\s](?:[^`]*?[^`\s])?)`{_AFTER}",
    re.MULTILINE,
)
#: roles whose text is a Python object name (``~`` keeps its last component)
_PY_ROLES = frozenset(
    ("func", "class", "mod", "data", "meth", "attr", "obj", "exc", "const", "any")
)
#: roles shown as plain words (cross-references to text, not to code)
_TEXT_ROLES = frozenset(("ref", "doc", "term", "numref"))


def _role_text(role: str, target: str) -> str:
    """The text Sphinx shows for a role: the title of ``title <target>``, the last component
    of ``~a.b.C``, the target itself otherwise (a formula as written)."""
    if role == "math":
        return target
    m = re.fullmatch(r"(?s)(.*?)\s*<([^<>]*)>", target)
    if m and m.group(1):
        return m.group(1)
    target = target.lstrip("!")
    if role in _PY_ROLES and target.startswith("~"):
        return target[1:].rsplit(".", 1)[-1]
    return target


def _inline_tokens(text: str):
    """Split ``text`` into ``(kind, content)`` with kind plain, code, text, strong, emph."""
    pos = 0
    for m in _INLINE.finditer(text):
        if m.start() > pos:
            yield "plain", text[pos : m.start()]
        if m.group("literal") is not None:
            yield "code", m.group("literal")
        elif m.group("role") is not None:
            role = m.group("role")
            kind = "text" if role in _TEXT_ROLES else "code"
            yield kind, _role_text(role, m.group("target"))
        elif m.group("strong") is not None:
            yield "strong", m.group("strong")
        elif m.group("emph") is not None:
            yield "emph", m.group("emph")
        else:  # the default role, single backticks: numpydoc's parameter names
            yield "code", m.group("cite")
        pos = m.end()
    if pos < len(text):
        yield "plain", text[pos:]


_HTML_TAGS = {"code": "code", "strong": "b", "emph": "i"}


def rst_inline_to_html(text: str) -> str:
    """Escaped HTML of rst inline markup: literals and roles as ``<code>``, emphasis.

    Each piece is escaped on its own, so markup characters inside a literal are shown as
    written and ``<``, ``&`` and ``>`` anywhere are safe.

    Examples
    --------
    >>> rst_inline_to_html("see :class:`~pigfem.fem.disk.tip.DiskModel` at ``a < b``")
    'see <code>DiskModel</code> at <code>a &lt; b</code>'
    """
    out = []
    for kind, content in _inline_tokens(text):
        tag = _HTML_TAGS.get(kind)
        body = html.escape(content)
        out.append(f"<{tag}>{body}</{tag}>" if tag else body)
    return "".join(out)


def _md_code(content: str) -> str:
    # a backtick inside needs a longer fence, and a space if it touches the fence
    if "`" not in content:
        return f"`{content}`"
    pad = " " if content.startswith("`") or content.endswith("`") else ""
    return f"``{pad}{content}{pad}``"


def rst_inline_to_markdown(text: str) -> str:
    """Markdown of rst inline markup: literals and roles as backtick code spans.

    Examples
    --------
    >>> rst_inline_to_markdown("solved by :func:`pigfem.bem.solve` with ``nu = 0.5``")
    'solved by `pigfem.bem.solve` with `nu = 0.5`'
    """
    out = []
    for kind, content in _inline_tokens(text):
        if kind == "code":
            out.append(_md_code(content))
        elif kind == "strong":
            out.append(f"**{content}**")
        elif kind == "emph":
            out.append(f"*{content}*")
        else:
            out.append(content)
    return "".join(out)


def rst_blocks_to_html(text: str) -> str:
    """HTML of an rst text of several blocks (a case description that is a docstring).

    Blocks are separated by blank lines: a block of ``- `` items becomes a list, an indented
    block (a displayed formula) keeps its lines, any other block is a paragraph.
    """
    parts = []
    for block in re.split(r"\n\s*\n", text.strip("\n")):
        lines = block.splitlines()
        if not block.strip():
            continue
        if lines[0].lstrip().startswith("- "):
            items = re.split(r"(?m)^\s*- ", block)
            lis = "".join(f"<li>{rst_inline_to_html(i.strip())}</li>" for i in items if i.strip())
            parts.append(f"<ul>{lis}</ul>")
        elif all(ln.startswith((" ", "\t")) for ln in lines if ln.strip()):
            parts.append(f"<pre>{html.escape(_dedent(lines))}</pre>")
        else:
            parts.append(f"<p>{rst_inline_to_html(block.strip())}</p>")
    return "\n".join(parts)


def _dedent(lines: list[str]) -> str:
    n = min(len(ln) - len(ln.lstrip()) for ln in lines if ln.strip())
    return "\n".join(ln[n:] for ln in lines)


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


#: columns of the results table written by the cases (quantity, source): rst markup
_HEAD_RST = (1, 4)

_GLANCE = [
    "case",
    "what is checked",
    "checks passed",
    "thesis comparisons",
    "stability",
    "verdict",
    "time [s]",
]


#: the case title column of the glance table
_GLANCE_RST = (1,)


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


_STAB_HEAD = ["case", "model", "input", "outcome", "detail", "iterations", "time [s]"]
#: model and inputs are written by the cases; a detail may be an exception message, verbatim
_STAB_RST = (1, 2)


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


def _md_row(row: Sequence[str], rst: Collection[int] = ()) -> list[str]:
    return [
        (rst_inline_to_markdown(c) if i in rst else c).replace("|", "/") for i, c in enumerate(row)
    ]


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
        "| " + " | ".join(_md_row(row, _GLANCE_RST)) + " |" for _, row in _glance_rows(runs, cases)
    ]
    lines += ["", _LEGEND, "", "## All results", ""]
    lines.append("| " + " | ".join(_HEAD) + " |")
    lines.append("|" + "---|" * len(_HEAD))
    for ok, row in _summary_rows(runs):
        cells = _md_row(row, _HEAD_RST)
        if ok is False:
            cells = [f"**{c}**" if c else c for c in cells]
        lines.append("| " + " | ".join(cells) + " |")
    stab = _stability_rows(runs)
    if stab:
        lines += [
            "",
            "## Stability matrix",
            "",
            "| " + " | ".join(_STAB_HEAD) + " |",
            "|" + "---|" * len(_STAB_HEAD),
        ]
        lines += ["| " + " | ".join(_md_row(row, _STAB_RST)) + " |" for _, row in stab]
    lines += ["", "## Cases", ""]
    for run in runs:
        case = cases.get(run.case)
        verdict = "passed" if run.passed else "FAILED"
        lines += [f"### {run.case} ({verdict}, {run.runtime_s:.2f} s)", ""]
        if case is not None:
            md = rst_inline_to_markdown
            lines += [
                f"*{md(case.title)}*",
                "",
                md(case.description),
                "",
                f"Source: {md(case.source)}. Tolerances: {md(case.tolerance_reason)}",
                "",
            ]
        if run.error:
            lines += [f"**Error:** `{run.error}`", ""]
        for p in figs.get(run.case, []):
            lines += [f"![{p.stem}]({p.relative_to(outdir).as_posix()})", ""]
        notes = [
            f"- {rst_inline_to_markdown(r.quantity)}: {rst_inline_to_markdown(r.note)}"
            for r in run.results
            if r.note
        ]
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


def _table(
    head: Sequence[str], rows: Sequence[tuple[bool, list[str]]], rst: Collection[int] = ()
) -> str:
    """HTML table; the cells of the columns ``rst`` are rst text, the others verbatim."""
    out = ["<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in head) + "</tr>"]
    for ok, row in rows:
        cls = ok if isinstance(ok, str) else ("pass" if ok else "fail")
        cells = (rst_inline_to_html(c) if i in rst else html.escape(c) for i, c in enumerate(row))
        out.append(f'<tr class="{cls}">' + "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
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
        _table(_GLANCE, _glance_rows(runs, cases), _GLANCE_RST),
        f"<p>{html.escape(_LEGEND)}</p>",
        "<h2>All results</h2>",
        _table(_HEAD, _summary_rows(runs), _HEAD_RST),
    ]
    stab = _stability_rows(runs)
    if stab:
        parts += [
            "<h2>Stability matrix</h2>",
            _table(_STAB_HEAD, stab, _STAB_RST),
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
                f"<p><i>{rst_inline_to_html(case.title)}</i></p>",
                rst_blocks_to_html(case.description),
                f"<p><b>Source:</b> {rst_inline_to_html(case.source)}. <b>Tolerances:</b> "
                f"{rst_inline_to_html(case.tolerance_reason)}</p>",
            ]
        if run.error:
            parts.append(f'<p style="color:#c00"><b>Error:</b> {html.escape(run.error)}</p>')
        parts += [_img(p) for p in figs.get(run.case, []) if p.exists()]
        notes = [r for r in run.results if r.note]
        if notes:
            parts.append(
                "<ul>"
                + "".join(
                    f"<li>{rst_inline_to_html(r.quantity)}: {rst_inline_to_html(r.note)}</li>"
                    for r in notes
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
