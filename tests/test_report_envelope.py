"""The report's envelope section: its sizing table agrees with single-point sizing, its section
reads from the numbers it flew."""

from __future__ import annotations

import pytest

from plasma_fcs.execution.campaign import Execution
from plasma_fcs.report import envelope as report_envelope
from plasma_fcs.studies.sizing import SizingProblem, size_point

#: One worker flies the module fixture (pyproject.toml's --dist loadgroup), not each.
pytestmark = pytest.mark.xdist_group("report_envelope")


@pytest.fixture(scope="module")
def part(tmp_path_factory):
    folder = tmp_path_factory.mktemp("work")
    return report_envelope.build(
        folder / "envelope", "I", "A", None, Execution(workers=2, progress=False)
    )


def test_sizing_table_rows_are_the_single_point_answers(part):
    table = part.tables["sizing"]
    assert {1, 2, 3} <= set(table[table["criterion"] == "roll_performance"]["level"])
    for _, row in table[table["criterion"] == "roll_performance"].iterrows():
        single = size_point(SizingProblem(level=int(row["level"]), dynamics=row["dynamics"]))
        assert row["status"] == single.status
        assert row["multiplier"] == single.multiplier  # same rig configuration, same flights


def test_section_numbers_come_from_the_runs(part):
    table = part.tables["sizing"]
    k1 = table[
        (table["criterion"] == "roll_performance")
        & (table["level"] == 1)
        & (table["dynamics"] == "physical")
    ]["multiplier"].iloc[0]
    text = " ".join(b[1] for b in part.section.blocks if b[0] == "p")
    assert f"x{k1:.3g} for Level 1" in text
    envelope = part.tables["envelope"]
    assert set(envelope["regime"]) == {"attached", "autorotation"}  # 4..16 deg, and 20 deg
    assert envelope[envelope["regime"] == "autorotation"]["tau_R_level"].isna().all()
    assert type(part.figures["envelope"]()).__name__ == "Figure"  # built when drawn
