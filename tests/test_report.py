"""plasma-fcs report, the main job, run as a user runs it: defaults, installed package."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
import tempfile
from html.parser import HTMLParser

import matplotlib.image as mpimg
import pandas as pd
import pytest

from plasma_fcs.report import render

VOID = {"meta", "img", "br", "hr", "link", "input", "wbr"}


#: One worker flies the module fixture (pyproject.toml's --dist loadgroup), not each.
pytestmark = pytest.mark.xdist_group("report")


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    folder = tmp_path_factory.mktemp("report")
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "report", "--json"],
        cwd=folder,
        capture_output=True,
        text=True,
        timeout=1800,
    )
    assert run.returncode == 0, run.stderr
    return folder / "report", json.loads(run.stdout)


class _Page(HTMLParser):
    def __init__(self):
        super().__init__()
        self.stack, self.images, self.errors, self.text = [], [], [], []
        self.tables, self.links, self.ids = [], [], []  # tables: [[cells of each row]]

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "img":
            self.images.append(attrs["src"])
        if tag == "table":
            self.tables.append([])
        if tag == "tr":
            self.tables[-1].append(0)
        if tag in ("td", "th"):
            self.tables[-1][-1] += 1
        if tag == "a" and attrs.get("href", "").startswith("#"):
            self.links.append(attrs["href"][1:])
        if "id" in attrs:
            self.ids.append(attrs["id"])
        if tag not in VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag):
        if not self.stack or self.stack.pop() != tag:
            self.errors.append(tag)

    def handle_data(self, data):
        self.text.append(data)


def test_report_writes_html_markdown_figures_and_tables(report):
    folder, summary = report
    for name in (
        "index.html",
        "report.md",
        "claims.csv",
        "milspec.csv",
        "metrics.csv",
        "sweep.csv",
        "disturbance.csv",
        "tracking.csv",
        "envelope.csv",
        "sizing.csv",
        "scenarios.csv",
    ):
        assert (folder / name).stat().st_size > 0, name
    page = _Page()
    page.feed((folder / "index.html").read_text())
    assert page.errors == [] and page.stack == []
    # nine, the envelope's Level maps (issue 14), scenarios (issue 9), the free-flight section's
    # trim envelope and roll (issue 12), and the gust distributions and history (issue 13)
    assert len(page.images) == 9 + 1 + 1 + 2 + 2
    markdown = (folder / "report.md").read_text()
    for src in page.images:
        assert (folder / src).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f"]({src})" in markdown  # the same content in both
    text = " ".join(page.text)
    for needle in (
        "R1",
        "R5",
        "tau_R",
        "paper_t63",
        "roll_performance",
        "Assumptions",
        "calibration factor",
        "ΔC_l,plasma",
        "Faster than T*",
        "Laws that reach the sampled limit",
        "Free flight in turbulence",
    ):
        assert needle in text and needle in markdown


def test_report_reads_as_a_report(report):
    folder, _ = report
    page = _Page()
    page.feed((folder / "index.html").read_text())
    text = " ".join(page.text)
    markdown = (folder / "report.md").read_text()
    # a table of contents whose every entry leads to a section
    assert len(page.links) >= 12 and set(page.links) <= set(page.ids)
    assert text.index("Can plasma alone roll this wing") < text.index("R4's phase-line change")
    # every table fits the page: few columns, few rows (longer ones live in their CSV)
    for rows in page.tables:
        assert max(rows) <= render.MAX_TABLE_COLUMNS and len(rows) - 1 <= render.MAX_TABLE_ROWS
    # the plasma coefficient is never called C_lp (the roll-damping derivative's name) except
    # where the page says it was renamed
    assert text.count("C_lp") == markdown.count("C_lp") == 2
    assert "/tracking delay/" not in markdown and "\\|tracking delay\\|" in markdown
    # the series table names its run, the margin to a Level limit under 1 % is flagged
    assert "nominal" in (folder / "tracking.csv").read_text().split("\n")[1]
    assert "[!]" in text


def test_report_numbers(report):
    _, summary = report
    claims = {row["claim"]: row for row in summary["claims"]}
    assert list(claims) == ["R1", "R2", "R3", "R4", "R5"]
    assert claims["R1"]["holds"] == "yes" and claims["R3"]["holds"] == "yes"
    assert claims["R5"]["holds"] == "yes"
    table = summary["milspec"]
    assert len(table) == 24  # four criteria, Categories A, B, C, two dynamics
    tau = {
        row["dynamics"]: row
        for row in table
        if row["criterion"] == "tau_R" and row["category"] == "A"
    }
    assert tau["paper"]["level"] == "beyond 3" and tau["paper"]["value"] is None
    assert "unbounded" in tau["paper"]["reason"]
    # the honest model has a roll mode (Level 1) but rolls far too slowly (beyond Level 3)
    assert tau["physical"]["level"] == "1" and 0.15 < tau["physical"]["value"] < 0.3
    performance = {
        row["dynamics"]: row
        for row in table
        if row["criterion"] == "roll_performance" and row["category"] == "A"
    }
    assert performance["paper"]["level"] == "3" and performance["physical"]["level"] == "beyond 3"


def test_report_says_what_it_cost(report):
    folder, _ = report
    cost = pd.read_csv(folder / "cost.csv")
    stages, total = cost[cost["stage"] != "total"], cost[cost["stage"] == "total"].iloc[0]
    # every step and flight is counted once, in its stage (workers' included)
    assert (
        stages["steps"].sum() == total["steps"]
        and stages["runs_flown"].sum() == total["runs_flown"]
    )
    assert (cost["cpu_s"] >= 0).all() and total["wall_s"] >= stages["wall_s"].sum() - 1e-6
    by = stages.set_index("stage")
    # the sweep: 19 points of 1 nominal + 100 random runs, each ending at 70 % of its target,
    # well before the 2 T* + 1 s a whole run lasts (T* >= 1.5 s: the nominal 10 deg roll's)
    assert by.loc["sweep", "runs_flown"] == 19 * 101
    assert by.loc["sweep", "steps"] < 19 * 101 * (2 * 1.5 + 1.0) / 0.001 / 2
    # the gusts (issue 22): 2 fields x (the holds of 2 targets, with and without plasma, climbing
    # the 3 levels up to the law's first failure, + 1 series), and each field's limit by
    # bisecting the 10 W20s of the grid (at most 4 runs); the runs flown are gust_runs.csv's,
    # each a 10 s lead-in and a 60 s window at 1 ms
    runs = pd.read_csv(folder / "gust_runs.csv")
    limit_runs = int((runs["label"] == "limit").sum())
    assert 2 <= limit_runs <= 2 * 4
    holds = runs[runs["label"].str.startswith("hold")]
    for _, rows in holds[holds["control"] != "none"].groupby(["target_deg", "seed"]):
        held = rows.sort_values("w20_kt")["holds"].to_numpy()
        assert held[:-1].all() and (len(rows) == 3 or not held[-1])  # climbed to a failure
    assert len(holds) == 2 * len(holds[holds["control"] != "none"])  # each with its plasma off
    flown = len(holds) + limit_runs + 2
    assert flown == len(runs) and 2 * 2 * 2 <= len(holds) <= 2 * 2 * 2 * 3
    assert by.loc["free_flight_gusts", "runs_flown"] == flown
    assert by.loc["free_flight_gusts", "steps"] == flown * 70_000
    assert "What this report cost" in (folder / "report.md").read_text()


def test_report_renders_in_headless_chromium(report):
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        pytest.skip("Chromium is not installed (Debian package chromium)")
    folder, _ = report
    shot = folder / "shot.png"
    with tempfile.TemporaryDirectory() as profile:
        subprocess.run(
            [
                chromium,
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                f"--user-data-dir={profile}",
                "--window-size=1280,4000",
                f"--screenshot={shot}",
                (folder / "index.html").as_uri(),
            ],
            capture_output=True,
            timeout=120,
            check=True,
        )
    pixels = mpimg.imread(shot)[..., :3]
    assert pixels.std() > 0.05  # text, tables and figures, not a blank page
    dark = (pixels.mean(axis=2) < 0.5).mean()
    assert 0.005 < dark < 0.6


def test_report_rejects_bad_options(tmp_path):
    for args, needle in (
        (["--class", "V"], "--class"),
        (["--category", "Z"], "--category"),
        (["--runs", "0"], "--runs"),
        (["--class", "IV"], "--speed-range"),
    ):
        run = subprocess.run(
            [sys.executable, "-m", "plasma_fcs", "report", "--out", "r", *args],
            cwd=tmp_path,
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert run.returncode == 2 and needle in run.stderr
        assert len(run.stderr.strip().splitlines()) == 1
        assert list(tmp_path.iterdir()) == []


def test_report_page_says_what_was_written(report):
    """Issue 23, items 8 and 10, on the whole report: titles without markup, the summary's
    section numbers from the page, every CSV written listed in Files, the criteria printed in the
    page's words."""
    from plasma_fcs.cli.main import report_lines

    folder, summary = report
    markdown = (folder / "report.md").read_text()
    assert "(h2)" not in markdown and "(h2)" not in (folder / "index.html").read_text()
    titles = re.findall(r"^## (\d+)\. (.+)$", markdown, flags=re.M)
    number = {title: int(n) for n, title in titles}
    first = number["Beyond the paper: physical dynamics"]
    last = next(n for t, n in number.items() if t.startswith("Free flight in turbulence"))
    assert f"sections {first}-{last} go beyond the paper" in markdown
    files = markdown[markdown.index(f"## {number['Files']}. Files") :]
    written = sorted(p.name for p in folder.glob("*.csv"))
    assert written and [name for name in written if f"* {name}" not in files] == []
    for line in report_lines(summary, str(folder))[:-1]:
        if " Cat " in line:
            words = line.split(maxsplit=6)[6]
            assert words.split(" [!]")[0] in markdown, line


def test_resume_flies_nothing_again_and_keeps_the_figures(report):
    # last in this file: it rewrites the fixture's pages (with the same content but the cost)
    folder, summary = report
    figures = {p.name: p.stat().st_mtime_ns for p in (folder / "figures").glob("*.png")}
    page = (folder / "report.md").read_text()
    # what a killed report's background drawers leave (`plasma_fcs.report.drawing`): removed
    stale = folder / "figures" / ".early-killed"
    stale.mkdir()
    (stale / ".model.part").write_bytes(b"half a png")
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "report", "--resume", "--json"],
        cwd=folder.parent,
        capture_output=True,
        text=True,
        timeout=1800,
    )
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout)["claims"] == summary["claims"]
    cost = pd.read_csv(folder / "cost.csv").set_index("stage")
    # every study, the plant minimum times (laws), the model-choices tables, the envelope, the
    # gusts, the nominal rolls, the single rolls of the text and the free-flight section are
    # read back (issue 22): nothing flies again
    for stage in (
        "nominal and held commands",
        "other sections and figures",
        "free_flight",
        "montecarlo",
        "sweep",
        "disturbance",
        "series",
        "laws",
        "scenarios",
        "model_choices",
        "envelope",
        "free_flight_gusts",
    ):
        assert cost.loc[stage, "runs_flown"] == 0, stage
    assert cost.loc["total", "runs_flown"] == 0
    assert {p.name: p.stat().st_mtime_ns for p in (folder / "figures").glob("*.png")} == figures
    assert not stale.exists()
    # and the page read back is the page flown, but for what it cost (its last section)
    again = (folder / "report.md").read_text()
    heading = "What this report cost"
    assert again[: again.rindex(heading)] == page[: page.rindex(heading)]


def test_resume_says_where_it_wrote_once_and_in_the_pages_words(report):
    # issue 23, item 10: the result line once (stdout, not stderr too), and each criterion as
    # the page words it; after the resume test above, so it flies nothing
    folder, _ = report
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "report", "--resume"],
        cwd=folder.parent,
        capture_output=True,
        text=True,
        timeout=1800,
    )
    assert run.returncode == 0, run.stderr
    assert run.stdout.count("index.html") == 1 and "index.html" not in run.stderr
    assert "paper_t63" in run.stdout and "within the 10 s bound" in run.stdout
    assert " 1 -" not in run.stdout and "n/a Level" not in run.stdout
