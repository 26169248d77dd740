"""The pieces of the verification report's pages and its Markdown page, built from the case
runs by :func:`pigfem.report.build.write_report` (the HTML page is
:mod:`pigfem.report.htmlpage`).

The texts of a case (description, source, tolerance reason, result quantities, sources and
notes) are written in reStructuredText/numpydoc inline markup; :func:`rst_inline_to_html`
and :func:`rst_inline_to_markdown` render it on the two pages.
"""

from __future__ import annotations

import html
import math
import os
import re
from collections.abc import Collection, Sequence
from pathlib import Path

from pigfem.verify.case import CaseRun

__all__ = [
    "format_seconds",
    "format_value",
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


def format_seconds(seconds: float | None) -> str:
    """A run time [s] as the report writes every run time: two decimals and the unit.

    Examples
    --------
    >>> format_seconds(30.444), format_seconds(0.0004)
    ('30.44 s', '0.00 s')
    """
    if seconds is None or not math.isfinite(seconds):
        return ""
    return f"{seconds:.2f} s"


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
    "time",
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
                        format_seconds(run.runtime_s),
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
                        format_seconds(r.runtime_s),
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
    "time",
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
                    format_seconds(run.runtime_s),
                ],
            )
        )
    return rows


_LEGEND = (
    "Checks decide a case's verdict. Thesis comparisons put pigfem's value beside a "
    "thesis value it does not claim to reproduce; they read 'agrees' or 'differs' and "
    "the note says why."
)


_STAB_HEAD = ["case", "model", "input", "outcome", "detail", "iterations", "time"]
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
                format_seconds(s.runtime_s),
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


def _md_link(path: Path, outdir: Path) -> str:
    return Path(os.path.relpath(path, outdir)).as_posix()


def markdown_page(runs, cases, figs, env, level, outdir: Path, extra) -> str:
    """The report as Markdown: the findings first, then the cases, then the long tables.

    Figures are linked relative to ``outdir`` when they were kept as files
    (``extra["figures_kept"]``); otherwise the page points to ``index.html``, where they
    are embedded.
    """
    from pigfem.report.findings import findings

    md = rst_inline_to_markdown
    kept = extra.get("figures_kept", True)
    n_pass = sum(r.passed for r in runs)
    lines = [
        f"# pigfem verification report ({level})",
        "",
        f"{n_pass} of {len(runs)} cases passed.",
        "",
        "## What the thesis claimed and what pigfem found",
        "",
        "| thesis claim | thesis | pigfem's verdict | pigfem's number | why | case |",
        "|---|---|---|---|---|---|",
    ]
    ran = {r.case for r in runs}
    for f in findings(runs):
        link = f"[{f.case}](#{f.case})" if f.case in ran else f.case
        row = [f.claim, f.source, f.verdict, f.number, f.why, link]
        lines.append("| " + " | ".join(c.replace("|", "/") for c in row) + " |")
    lines += [
        "",
        "## Cases at a glance",
        "",
        "| " + " | ".join(_GLANCE) + " |",
        "|" + "---|" * len(_GLANCE),
    ]
    lines += [
        "| " + " | ".join(_md_row(row, _GLANCE_RST)) + " |" for _, row in _glance_rows(runs, cases)
    ]
    lines += ["", _LEGEND, "", "## Cases", ""]
    if not kept:
        lines += ["The figures are embedded in `index.html` (`--figures-dir` keeps files).", ""]
    for run in runs:
        case = cases.get(run.case)
        verdict = "passed" if run.passed else "FAILED"
        lines += [f"### {run.case}", "", f"{verdict}, {format_seconds(run.runtime_s)}", ""]
        if case is not None:
            lines += [
                f"Reference: {md(case.source)}",
                "",
                f"Question: {md(case.title)}",
                "",
            ]
        if run.error:
            lines += [f"**Error:** `{run.error}`", ""]
        if kept:
            for p in figs.get(run.case, []):
                lines += [f"![{p.stem}]({_md_link(p, outdir)})", ""]
        notes = [f"- {md(r.quantity)}: {md(r.note)}" for r in run.results if r.note]
        if notes:
            lines += ["Notes:", "", *notes, ""]
        if case is not None:
            lines += [md(case.description), "", f"Tolerances: {md(case.tolerance_reason)}", ""]
    if extra["renders"] or extra["render_note"]:
        lines += ["## Renders", ""]
        if kept:
            lines += [f"![{p.stem}]({_md_link(p, outdir)})" for p in extra["renders"]]
        if extra["render_note"]:
            lines += ["", f"Missing renders: {extra['render_note']}"]
        lines.append("")
    lines += ["## All results", ""]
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
    lines.append("")
    if extra["bench"]:
        lines += ["## Bench (`pigfem bench`)", "", "| model | quantity | value |", "|---|---|---|"]
        lines += ["| " + " | ".join(row) + " |" for _, row in _bench_rows(extra["bench"])]
        lines.append("")
    lines += ["## Environment", "", "| item | value |", "|---|---|"]
    lines += [f"| {k} | {v} |" for k, v in env.items()]
    return "\n".join(lines) + "\n"
