"""The report page read as a user reads it: parsed HTML (the standard library's parser), its
links, images, tables and text; a headless Chromium screenshot where Chromium is installed."""

import base64
import io
import json
import shutil
from html.parser import HTMLParser

import pytest

from pigfem.report.build import run_cases, write_report
from pigfem.report.findings import findings
from pigfem.verify import Case, compare
from pigfem.verify.case import CaseRun

#: cheap cases (well under a second each) whose findings rows exist
CHEAP = ["wall_force_table51", "shore_table_b1", "bypass_pressure_drop"]


def _correction_run(c_thesis=1.45, c76=1.25, svk=1.32):
    """A correction_factor run with a hand-made factors series (no FEM)."""
    disks = [(0.5325, 0.015), (0.6228, 0.015), (0.76, 0.015), (0.5325, 0.01)]
    f = {k: [] for k in ("material", "clamping", "thickness", "C", "min", "max")}
    for m, cs in (
        ("hencky", [c_thesis, c_thesis + 0.01, c76, 1.32]),
        ("svk", [svk, svk + 0.03, 1.15, 1.2]),
    ):
        for (cl, t), c in zip(disks, cs, strict=True):
            for k, v in zip(f, (m, cl, t, c, c - 0.02, c + 0.02), strict=True):
                f[k].append(v)
    res = compare("correction_factor", "converged points, hencky [-]", 4, 4, 0.0, kind="abs")
    return CaseRun("correction_factor", "quick", (res,), 0.1, {"factors": f})


class _Page(HTMLParser):
    """Ids, local links, images, table classes in order, and the visible text."""

    def __init__(self):
        super().__init__()
        self.ids, self.hrefs, self.images, self.tables, self.text = set(), [], [], [], []
        self._skip = 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "a" and a.get("href"):
            self.hrefs.append(a["href"])
        if tag == "img":
            self.images.append(a.get("src", ""))
        if tag == "table":
            self.tables.append(a.get("class", ""))
        if tag in ("script", "style"):
            self._skip += 1

    def handle_endtag(self, tag):
        if tag in ("script", "style"):
            self._skip -= 1

    def handle_data(self, data):
        if not self._skip:
            self.text.append(data)


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    runs = run_cases(CHEAP, "quick", cache_dir=None, progress=False, workers=1)
    runs.append(_correction_run())
    paths = write_report(runs, out / "rep", "quick")
    page = _Page()
    page.feed(paths["html"].read_text())
    return paths, page, runs


def test_every_local_link_resolves_and_every_image_decodes(report):
    from PIL import Image

    _, page, _ = report
    local = [h[1:] for h in page.hrefs if h.startswith("#")]
    assert local, "the page links its sections"
    assert not [h for h in local if h not in page.ids]
    assert not [h for h in page.hrefs if not h.startswith("#")]  # no network, no files
    assert page.images
    for src in page.images:
        assert src.startswith("data:image/png;base64,")
        img = Image.open(io.BytesIO(base64.b64decode(src.split(",", 1)[1])))
        img.verify()
        assert img.size[0] > 100 and img.size[1] > 100


def test_findings_table_comes_first_and_long_tables_are_folded(report):
    paths, page, _ = report
    assert page.tables[0] == "findings"
    html = paths["html"].read_text()
    first_figure = html.index("<img")
    assert html.index('id="findings-table"') < html.index('id="glance"') < first_figure
    # the long tables sit in <details>, with a filter box and sortable headers
    for tid in ("all-results-table", "stability-table"):
        if f'id="{tid}"' in html:
            before = html[: html.index(f'id="{tid}"')]
            assert before.rfind("<details") > before.rfind("</details>")
            assert f'data-table="{tid}"' in html
    # the script is inline: nothing is fetched from a network
    assert "<script>" in html and "<script src" not in html and "<link" not in html


def test_no_raw_markup_in_the_text(report):
    _, page, _ = report
    text = "".join(page.text)
    assert "``" not in text
    for role in (":class:", ":func:", ":mod:", ":math:", ":data:", ":meth:"):
        assert role not in text


def test_findings_numbers_come_from_the_run():
    a = {f.case: f for f in findings([_correction_run(1.45)])}["correction_factor"]
    b = {f.case: f for f in findings([_correction_run(1.31, svk=1.1)])}["correction_factor"]
    assert "1.45" in a.number and "depends" in a.verdict
    assert "1.31" in b.number and b.verdict == "refuted"
    # a claim whose case did not run says so
    rows = findings([_correction_run()])
    assert {f.verdict for f in rows if f.case == "bem_beam"} == {"not run"}


def test_figures_are_stored_only_when_asked(tmp_path):
    runs = [
        Case(
            "ladder",
            "t",
            "s",
            "d",
            "r",
            lambda level: [
                compare("ladder", "x [-]", 1.1, 1.0, 0.5, resolution=0.1, runtime_s=0.01),
                compare("ladder", "x [-]", 1.05, 1.0, 0.5, resolution=0.05, runtime_s=0.02),
            ],
        ).run("quick")
    ]
    plain = write_report(runs, tmp_path / "a", "quick")
    assert sorted(p.name for p in (tmp_path / "a").iterdir()) == [
        "index.html",
        "report.md",
        "results.json",
    ]
    assert "![" not in plain["markdown"].read_text()
    kept = write_report(runs, tmp_path / "b", "quick", figures_dir=tmp_path / "b" / "figures")
    pngs = list((tmp_path / "b" / "figures").glob("*.png"))
    assert len(pngs) == 1 and f"figures/{pngs[0].name}" in kept["markdown"].read_text()
    assert json.loads(kept["json"].read_text())["passed"] is True


def test_run_times_have_one_format(report):
    _, page, runs = report
    text = "".join(page.text)
    # every run time of a case is printed as "<seconds with two decimals> s"
    for run in runs:
        assert f"{run.runtime_s:.2f} s" in text


@pytest.mark.skipif(
    not any(shutil.which(b) for b in ("chromium", "chromium-browser")),
    reason="Debian's chromium is not installed (apt-get install chromium)",
)
def test_chromium_shows_the_findings_in_the_first_screen(report, tmp_path):
    import numpy as np
    from PIL import Image

    from pigfem.report.screenshots import WINDOW, screenshot_page

    paths, _, _ = report
    png = screenshot_page(paths["html"], tmp_path / "top.png")
    img = np.asarray(Image.open(png).convert("L"), dtype=float) / 255.0
    assert img.shape == (WINDOW[1], WINDOW[0])
    assert img.std() > 0.05  # not blank
    # the findings table's borders: grey horizontal rules in the first screen
    rows = np.mean((img > 0.7) & (img < 0.85), axis=1)
    assert np.count_nonzero(rows > 0.3) >= 3
