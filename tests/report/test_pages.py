"""rst/numpydoc inline markup of the case texts, rendered on the HTML and Markdown pages."""

import pytest

from pigfem.report.pages import rst_blocks_to_html, rst_inline_to_html, rst_inline_to_markdown

CASES = [
    # (rst, html, markdown)
    (
        "film ``h`` and ``Pa(h)``",
        "film <code>h</code> and <code>Pa(h)</code>",
        "film `h` and `Pa(h)`",
    ),
    (
        "the :class:`~pigfem.fem.disk.tip.DiskModel` sweep",
        "the <code>DiskModel</code> sweep",
        "the `DiskModel` sweep",
    ),
    (
        "by :func:`pigfem.lubrication.footprint.dry_film_height`",
        "by <code>pigfem.lubrication.footprint.dry_film_height</code>",
        "by `pigfem.lubrication.footprint.dry_film_height`",
    ),
    (
        ":mod:`pigfem.bem` (:data:`FILM_TOL`)",
        "<code>pigfem.bem</code> (<code>FILM_TOL</code>)",
        "`pigfem.bem` (`FILM_TOL`)",
    ),
    (":meth:`~pigfem.a.B.sweep`", "<code>sweep</code>", "`sweep`"),
    (
        "rim rotation :math:`\\beta` and :math:`e = c \\sin\\beta`",
        "rim rotation <code>\\beta</code> and <code>e = c \\sin\\beta</code>",
        "rim rotation `\\beta` and `e = c \\sin\\beta`",
    ),
    (
        "Timoshenko & Goodier: 1396 Pa < 5.2e4 Pa, a > 0",
        "Timoshenko &amp; Goodier: 1396 Pa &lt; 5.2e4 Pa, a &gt; 0",
        "Timoshenko & Goodier: 1396 Pa < 5.2e4 Pa, a > 0",
    ),
    ("``a <= r <= b & c``", "<code>a &lt;= r &lt;= b &amp; c</code>", "`a <= r <= b & c`"),
    (
        "an *emphasis* and **strong**",
        "an <i>emphasis</i> and <b>strong</b>",
        "an *emphasis* and **strong**",
    ),
    ("a role :ref:`the notes <notes>`", "a role the notes", "a role the notes"),
]

PLAIN = [
    "Fcirc at 3 % vs finest mesh [N/rad]",
    "P L^3 / (3 E* I), K2/E* mean, d*: moving",
    "u_r = (1 + nu) / E * p a^2 / (b^2 - a^2)",
    "the thesis's 0.7 % is not discretization error",
]


@pytest.mark.parametrize(("rst", "html", "md"), CASES)
def test_markup_is_rendered(rst, html, md):
    assert rst_inline_to_html(rst) == html
    assert rst_inline_to_markdown(rst) == md


@pytest.mark.parametrize("text", PLAIN)
def test_text_without_markup_is_unchanged(text):
    assert rst_inline_to_markdown(text) == text
    assert rst_inline_to_html(text) == text.replace("'", "&#x27;")


def test_no_rst_survives():
    out = rst_inline_to_html(":class:`~a.B`, ``x``, :math:`y`")
    assert "``" not in out and ":class:" not in out and ":math:" not in out
    assert out == "<code>B</code>, <code>x</code>, <code>y</code>"


def test_backtick_inside_a_literal_gets_a_longer_markdown_fence():
    assert rst_inline_to_markdown("``a`b``") == "``a`b``"


def test_blocks_become_paragraphs_lists_and_formulas():
    text = "First ``x``.\n\n- one\n- two &\n  more\n\n    u = a * b\n\nLast."
    assert rst_blocks_to_html(text) == (
        "<p>First <code>x</code>.</p>\n"
        "<ul><li>one</li><li>two &amp;\n  more</li></ul>\n"
        "<pre>u = a * b</pre>\n"
        "<p>Last.</p>"
    )
