"""The documentation runs: every docstring example of the package (doctest), and the README's
"From Python" code blocks, executed as a notebook user would type them."""

from __future__ import annotations

import doctest
import importlib
import inspect
import pkgutil
import re
from pathlib import Path

import pytest

import plasma_fcs

README = Path(__file__).resolve().parent.parent / "README.md"
MODULES = sorted(
    m.name
    for m in pkgutil.iter_modules(plasma_fcs.__path__, "plasma_fcs.")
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


def _from_python_blocks() -> list[str]:
    text = README.read_text()
    section = text.split("## From Python", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```python\n(.*?)```", section, flags=re.S)


def test_readme_from_python_blocks_run(tmp_path, monkeypatch):
    import matplotlib

    backend = matplotlib.get_backend()
    blocks = _from_python_blocks()
    assert len(blocks) >= 3
    namespace: dict = {}
    for block in blocks:  # one session, as in a notebook
        exec(compile(block, str(README), "exec"), namespace)
    assert matplotlib.get_backend() == backend  # plotting never switched the user's backend


def test_importing_the_plotting_modules_keeps_the_users_backend():
    import subprocess
    import sys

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
