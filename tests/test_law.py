"""The paper's law, Eq. (criterion), case by case - no JSBSim needed."""

from __future__ import annotations

import pytest

from plasma_fcs.errors import InputError
from plasma_fcs.laws.bang_bang import paper_law, paper_switching_function

# a = 0.5 makes 1/(2a) = 1, so the s = 0 cases below are exact in floating point.
A = 0.5


@pytest.mark.parametrize(
    ("phi", "p", "target", "expected", "why"),
    [
        (0.0, 0.0, 1.0, 1.0, "s < 0: below the on-off line"),
        (0.2, 0.3, 1.0, 1.0, "s < 0 while rolling towards the target"),
        (2.0, 0.0, 1.0, -1.0, "s > 0: beyond the target"),
        (0.5, 0.9, 1.0, -1.0, "s > 0: too fast, brake"),
        (-2.0, 0.0, -1.0, 1.0, "s < 0: beyond a negative target"),
        (0.0, -0.5, -1.0, -1.0, "s > 0: rolling towards a negative target, keep accelerating"),
        (0.75, 0.5, 1.0, -1.0, "s = 0 with p > 0: on the decelerating arc"),
        (1.25, -0.5, 1.0, 1.0, "s = 0 with p < 0: on the other arc"),
        (1.0, 0.0, 1.0, 0.0, "s = 0 with p = 0: at the target at rest, both banks off"),
    ],
)
def test_every_sign_case(phi, p, target, expected, why):
    assert paper_law(A)(phi, p, target) == expected, why


def test_switching_function_is_the_papers_on_off_line():
    assert paper_switching_function(0.75 - 1.0, 0.5, A) == 0.0
    assert paper_switching_function(-1.0, 0.0, A) == -1.0
    # the law's sign follows the switching function away from s = 0
    law = paper_law(0.31)
    for phi, p in [(0.1, 0.2), (0.0, -0.3), (-0.2, 0.05), (0.3, -0.01)]:
        s = paper_switching_function(phi - 0.17, p, 0.31)
        assert law(phi, p, 0.17) == (-1.0 if s > 0 else 1.0)


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf")])
def test_law_rejects_a_non_positive_authority(bad):
    with pytest.raises(InputError, match="authority_rad_s2"):
        paper_law(bad)
