"""Issue 23, "Wrong or misleading output": what the Python API, `simulate`, `gusts`, `trim` and
`check` tell their reader, on the real engine; each test failed before its fix."""

from __future__ import annotations

import pytest

from plasma_fcs import evaluate, simulate
from plasma_fcs.errors import InputError
from plasma_fcs.runs.case import Case


def test_evaluate_takes_a_run_result_for_its_history():
    result = simulate(Case())
    assert evaluate(result, "I", "A") == evaluate(result.history, "I", "A")


def test_evaluate_refuses_what_is_no_history_naming_the_argument():
    with pytest.raises(
        InputError, match=r"^history must be a pandas DataFrame or a run result, got int$"
    ):
        evaluate(3, "I", "A")


def test_evaluate_refuses_category_all_in_keyword_wording():
    history = simulate(Case()).history
    with pytest.raises(InputError) as caught:
        evaluate(history, "I", "all")
    assert str(caught.value).startswith("category must be one of A, B, C")
    assert "--" not in str(caught.value)
