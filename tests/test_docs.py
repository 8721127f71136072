"""The documentation runs: every docstring example of the package (doctest), and every code block
of README.md and docs/*.md.

How a page's code blocks are treated (``test_page_code_blocks`` enforces each rule):

* Each page runs in a fresh temporary working folder (``monkeypatch.chdir``) that holds copies
  of the checkout's ``aircraft/``, ``engine/`` and ``scripts/``, so that ``jsbsim --root=.`` works
  as it does from the checkout. The page's blocks run in document order in that one folder.
* ```` ```python ```` blocks are executed in one namespace per page, as cells of one notebook.
* ```` ```sh ```` blocks are shell commands, one per line (a trailing ``\\`` continues a line,
  ``#`` starts a comment; no pipes, redirections, ``&&`` or ``;`` in a block that runs). Each
  command runs as a subprocess in the page's folder, with ``plasma-fcs`` and ``jsbsim`` resolved
  to the console scripts next to ``sys.executable`` and ``python`` to ``sys.executable``, and
  must exit 0 -- or the status that an ``<!-- exit status: N -->`` comment just before the block
  documents; a failure must then be one line on stderr, no traceback.
* ```` ```text ```` blocks are what a command prints (or what a file holds): not run.
* ``<!-- not run: REASON -->`` just before a python or sh block keeps it from running (the full
  report, a full-size study, pip, pytest itself); the reason is required. Such a block is still
  checked: python compiles; every ``plasma-fcs`` (or ``python -m plasma_fcs``) command in it,
  also after ``&&``, is accepted by the CLI's own parser (`plasma_fcs.cli.main.build_parser`);
  ``python -m MODULE`` names an importable module, ``python FILE`` a file of the checkout.
* Any other fence (a bare ```` ``` ````, ``bash``, ``console``, an indented fence) fails the test.
"""

from __future__ import annotations

import doctest
import importlib
import importlib.util
import inspect
import pkgutil
import re
import resource
import shlex
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

import plasma_fcs

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
PAGES = [README, *sorted((ROOT / "docs").glob("*.md"))]
#: The checkout's folders copied into each page's working folder (``jsbsim --root=.``).
CHECKOUT_DATA = ("aircraft", "engine", "scripts")
#: What a page's blocks may cost, CPU seconds of this process and its children: the examples are
#: meant to run in seconds; a bigger one belongs in a ``not run`` block.
PAGE_CPU_BUDGET_S = 40.0
COMMAND_TIMEOUT_S = 300
README_MAX_LINES = 200

MODULES = sorted(
    m.name
    for m in pkgutil.walk_packages(plasma_fcs.__path__, "plasma_fcs.")
    if m.name != "plasma_fcs.__main__"
)
#: Top-level names that are made, not called: results and errors (their makers have examples).
MADE_NOT_CALLED = {
    "RunResult",
    "SeriesResult",
    "StudyResult",
    "StepMetrics",
    "Criterion",
    "InputError",
    "JSBSimError",
    "PlasmaFcsError",
    "Interrupted",
}


@pytest.mark.parametrize("name", ["plasma_fcs", *MODULES])
def test_docstring_examples_run(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0


def test_every_top_level_name_has_an_example():
    missing = [
        name
        for name in plasma_fcs.__all__
        if name not in MADE_NOT_CALLED
        and not name.startswith("__")
        and ">>>" not in (inspect.getdoc(getattr(plasma_fcs, name)) or "")
    ]
    assert missing == []


# --- the pages' code blocks ------------------------------------------------------------------

RUN_KINDS = {"python", "sh"}
KINDS = RUN_KINDS | {"text"}
_FENCE = re.compile(r"^(\s*)```(.*)$")
_NOT_RUN = re.compile(r"^<!--\s*not run:\s*(.*?)\s*-->$")
_EXIT = re.compile(r"^<!--\s*exit status:\s*(\d+)\s*-->$")
_OPERATORS = {"&&", "||", "|", ";", ">", ">>", "<", "2>", "&"}


@dataclass
class Block:
    page: Path
    line: int  # 1-based line of the opening fence
    kind: str
    code: str
    not_run: str | None = None  # the reason, when marked
    exit_status: int = 0

    def where(self) -> str:
        return f"{_name(self.page)}:{self.line}"


def _name(page: Path) -> str:
    return str(page.relative_to(ROOT)) if page.is_relative_to(ROOT) else str(page)


def parse_blocks(page: Path) -> list[Block]:
    """The fenced blocks of a page, each with the directive comment just before it."""
    lines = page.read_text().splitlines()
    blocks: list[Block] = []
    i = 0
    while i < len(lines):
        match = _FENCE.match(lines[i])
        if not match:
            i += 1
            continue
        indent, kind = match.group(1), match.group(2).strip()
        where = f"{_name(page)}:{i + 1}"
        assert not indent, f"{where}: fences start at the first column"
        assert kind in KINDS, (
            f"{where}: fence {kind or '(bare)'!r}; use python, sh (run) or text (output)"
        )
        end = next((j for j in range(i + 1, len(lines)) if lines[j].startswith("```")), None)
        assert end is not None and lines[end].strip() == "```", f"{where}: unclosed block"
        block = Block(page, i + 1, kind, "\n".join(lines[i + 1 : end]) + "\n")
        before = next((lines[j].strip() for j in range(i - 1, -1, -1) if lines[j].strip()), "")
        if found := _NOT_RUN.match(before):
            assert kind in RUN_KINDS, f"{where}: 'not run' marks a python or sh block only"
            assert found.group(1), f"{where}: a 'not run' block must say why"
            block.not_run = found.group(1)
        elif found := _EXIT.match(before):
            assert kind == "sh", f"{where}: an exit status is documented for sh blocks only"
            block.exit_status = int(found.group(1))
        blocks.append(block)
        i = end + 1
    return blocks


def shell_commands(block: Block) -> list[list[str]]:
    """The block's command lines, split as a POSIX shell would (continuations joined)."""
    text = re.sub(r"\\\n", " ", block.code)
    commands = []
    for line in text.splitlines():
        argv = shlex.split(line, comments=True)
        if argv:
            commands.append(argv)
    return commands


def _split_operators(argv: list[str]) -> list[list[str]]:
    parts, current = [], []
    for token in argv:
        if token in _OPERATORS:
            parts.append(current)
            current = []
        else:
            current.append(token)
    return [p for p in [*parts, current] if p]


def _console_script(name: str) -> str:
    path = Path(sys.executable).parent / name
    assert path.is_file(), f"no {name} next to {sys.executable}"
    return str(path)


def _resolve(argv: list[str], where: str) -> list[str]:
    program = argv[0]
    if program in ("plasma-fcs", "jsbsim"):
        return [_console_script(program), *argv[1:]]
    if program in ("python", "python3"):
        return [sys.executable, *argv[1:]]
    raise AssertionError(
        f"{where}: a block that runs may call plasma-fcs, jsbsim or python "
        f"only, not {program!r} (mark it '<!-- not run: why -->')"
    )


def _check_cli_accepts(args: list[str], where: str) -> None:
    from plasma_fcs.cli.main import build_parser

    try:
        build_parser().parse_args(args)
    except SystemExit as stop:
        raise AssertionError(
            f"{where}: plasma-fcs {shlex.join(args)}: refused by the parser "
            f"(status {stop.code}; see stderr)"
        ) from None


def check_not_run(block: Block) -> None:
    """What can be checked of a block that does not run."""
    where = block.where()
    if block.kind == "python":
        compile(block.code, where, "exec")
        return
    for line in shell_commands(block):
        for argv in _split_operators(line):
            if argv[0] == "plasma-fcs":
                _check_cli_accepts(argv[1:], where)
            elif argv[0] == "jsbsim":
                _console_script("jsbsim")
            elif argv[0] in ("python", "python3") and len(argv) > 1:
                if argv[1] == "-m" and argv[2] == "plasma_fcs":
                    _check_cli_accepts(argv[3:], where)
                elif argv[1] == "-m":
                    assert argv[2] == "venv" or importlib.util.find_spec(argv[2]), (
                        f"{where}: no module {argv[2]}"
                    )
                else:
                    assert (ROOT / argv[1]).is_file(), f"{where}: no file {argv[1]} in the checkout"


def run_shell(block: Block) -> None:
    for argv in shell_commands(block):
        where = f"{block.where()}: {shlex.join(argv)}"
        assert not _OPERATORS & set(argv), (
            f"{where}: one plain command per line in a block that runs"
        )
        done = subprocess.run(
            _resolve(argv, where), capture_output=True, text=True, timeout=COMMAND_TIMEOUT_S
        )
        assert done.returncode == block.exit_status, (
            f"{where}: exit status {done.returncode}, the page says {block.exit_status}\n"
            f"{done.stderr[-3000:]}"
        )
        assert "Traceback" not in done.stderr, f"{where}: traceback\n{done.stderr[-3000:]}"
        if block.exit_status:
            errors = done.stderr.strip().splitlines()
            assert len(errors) == 1, f"{where}: a failure is one line on stderr, got {errors}"


def _cpu_s() -> float:
    own, children = (
        resource.getrusage(who) for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)
    )
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


@pytest.mark.parametrize("page", PAGES, ids=[str(p.relative_to(ROOT)) for p in PAGES])
def test_page_code_blocks(page, tmp_path, monkeypatch):
    import matplotlib

    backend = matplotlib.get_backend()
    for name in CHECKOUT_DATA:
        shutil.copytree(ROOT / name, tmp_path / name)
    monkeypatch.chdir(tmp_path)
    namespace: dict = {"__name__": f"docs:{page.stem}"}
    start = _cpu_s()
    for block in parse_blocks(page):
        if block.kind == "text":
            continue
        if block.not_run:
            check_not_run(block)
        elif block.kind == "python":
            exec(compile(block.code, block.where(), "exec"), namespace)
        else:
            run_shell(block)
    spent = _cpu_s() - start
    assert spent < PAGE_CPU_BUDGET_S, (
        f"{page.name}: its examples took {spent:.0f} CPU-s; make "
        "them smaller or mark the big ones 'not run'"
    )
    assert matplotlib.get_backend() == backend  # plotting never switched the user's backend


def test_the_readme_is_short_and_keeps_what_ci_runs():
    text = README.read_text()
    assert len(text.splitlines()) <= README_MAX_LINES
    codes = [b.code.strip() for b in parse_blocks(README)]
    # .ci/run installs and tests exactly as the README says
    assert 'python3 -m venv .venv && . .venv/bin/activate && pip install ".[test]"' in codes
    assert "pytest" in codes


def _anchors(page: Path) -> set[str]:
    """GitHub's heading anchors: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"^```.*?^```", "", page.read_text(), flags=re.S | re.M)
    return {
        re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")
        for heading in re.findall(r"^#+ (.*)$", text, flags=re.M)
    }


def test_links_resolve_and_every_doc_is_reachable():
    linked: set[Path] = set()
    for page in PAGES:
        text = re.sub(r"^```.*?^```", "", page.read_text(), flags=re.S | re.M)
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if re.match(r"[a-z]+:", target):
                continue
            file, _, anchor = target.partition("#")
            path = (page.parent / file).resolve() if file else page.resolve()
            assert path.exists(), f"{_name(page)}: broken link {target}"
            if anchor:
                assert anchor in _anchors(path), f"{_name(page)}: no heading for {target}"
            linked.add(path)
    readme_links = {
        (ROOT / t.split("#", 1)[0]).resolve()
        for t in re.findall(r"\]\(([^)\s]+)\)", README.read_text())
    }
    for doc in PAGES[1:]:
        assert doc.resolve() in readme_links, f"README's map of docs/ misses {doc.name}"
    for png in (ROOT / "docs").glob("*.png"):
        assert png.resolve() in linked, f"no page shows {png.name}"


def test_the_block_rules_are_enforced(tmp_path):
    page = tmp_path / "page.md"
    bad = {
        "```\nplasma-fcs --version\n```\n": "bare",
        "```bash\nplasma-fcs --version\n```\n": "'bash'",
        "<!-- not run:  -->\n```sh\nplasma-fcs report\n```\n": "must say why",
        "  ```sh\nplasma-fcs report\n  ```\n": "first column",
        "<!-- exit status: 2 -->\n```python\npass\n```\n": "sh blocks only",
    }
    for text, message in bad.items():
        page.write_text(text)
        with pytest.raises(AssertionError, match=message):
            parse_blocks(page)
    page.write_text("<!-- not run: too long -->\n```sh\nplasma-fcs report --no-such-flag\n```\n")
    with pytest.raises(AssertionError, match="refused by the parser"):
        check_not_run(parse_blocks(page)[0])
    page.write_text("```sh\nplasma-fcs --version && pytest\n```\n")
    with pytest.raises(AssertionError, match="one plain command per line"):
        run_shell(parse_blocks(page)[0])
    page.write_text("<!-- exit status: 2 -->\n```sh\nplasma-fcs simulate --target 0\n```\n")
    (block,) = parse_blocks(page)
    assert block.exit_status == 2 and shell_commands(block) == [
        ["plasma-fcs", "simulate", "--target", "0"]
    ]


def test_importing_the_plotting_modules_keeps_the_users_backend():
    code = (
        "import matplotlib; matplotlib.use('svg'); "
        "import plasma_fcs.plot.runs, plasma_fcs.plot.studies, plasma_fcs.report.build, "
        "plasma_fcs.plot.model; import sys; "
        "sys.exit(matplotlib.get_backend().lower() != 'svg' "
        "or 'matplotlib.pyplot' in sys.modules)"
    )
    assert subprocess.run([sys.executable, "-c", code], timeout=120).returncode == 0


def test_plotting_functions_return_figures():
    from matplotlib.figure import Figure

    from plasma_fcs import Case, Execution, MonteCarloStudy, run_study, simulate
    from plasma_fcs.plot.model import plot_model
    from plasma_fcs.plot.runs import plot_nominal
    from plasma_fcs.plot.studies import plot_montecarlo

    mc = run_study(MonteCarloStudy(runs=2), execution=Execution(workers=1, progress=False))
    for fig in (plot_nominal(simulate(Case())), plot_model(), plot_montecarlo(mc)):
        assert isinstance(fig, Figure) and all(
            ax.get_title() for ax in fig.axes if ax.get_label() != "<colorbar>"
        )
