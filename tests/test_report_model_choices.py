"""The report's section on the airspeed scaling and the AR-10 reading: its prose quotes the
numbers flown in its tables, and the tables hold the closed forms."""

from __future__ import annotations

import pandas as pd
import pytest

from plasma_fcs.report.model_choices import (
    airspeed_table,
    both_tables,
    model_choices_section,
    wing_table,
)
from plasma_fcs.report.render import to_markdown

#: The issue's bounds (tests/test_airspeed.py): moment within 1 %, tau_R U within 2 %.
MOMENT_REL, TAU_REL = 0.01, 0.02


def test_section_quotes_its_own_flown_numbers_and_they_hold_the_closed_forms():
    speeds = airspeed_table((10.0, 30.0))
    wings = wing_table()
    text = to_markdown("t", [model_choices_section(speeds, wings)])
    cmu = speeds[speeds["plasma_scaling"] == "cmu"].set_index("airspeed_m_s")
    constant = speeds[speeds["plasma_scaling"] == "constant"].set_index("airspeed_m_s")
    for value in (cmu.loc[10.0, "tau_R_s"], cmu.loc[30.0, "tau_R_s"]):
        assert f"{value:.3f} s" in text
    for value in (cmu.loc[10.0, "steady_rate_deg_s"], constant.loc[30.0, "steady_rate_deg_s"]):
        assert f"{value:.2f}" in text
    assert cmu.loc[30.0, "moment_Nm"] == pytest.approx(cmu.loc[10.0, "moment_Nm"], rel=MOMENT_REL)
    assert constant.loc[30.0, "moment_Nm"] == pytest.approx(
        9 * constant.loc[10.0, "moment_Nm"], rel=MOMENT_REL
    )
    assert 30 * cmu.loc[30.0, "tau_R_s"] == pytest.approx(
        10 * cmu.loc[10.0, "tau_R_s"], rel=TAU_REL
    )
    # the faster wing rolls more slowly under C_mu scaling, faster with a constant coefficient
    assert cmu.loc[30.0, "t_30deg_s"] > cmu.loc[10.0, "t_30deg_s"]
    assert constant.loc[30.0, "t_30deg_s"] < constant.loc[10.0, "t_30deg_s"]
    ar3, ar10 = wings.set_index("wing").loc["ar3"], wings.set_index("wing").loc["ar10"]
    assert ar10["moment_Nm"] == pytest.approx(ar3["moment_Nm"], rel=1e-4)  # both calibrated to R1
    assert ar3["tau_R_s"] / ar10["tau_R_s"] == pytest.approx(
        ar10["lift_slope_per_rad"] / ar3["lift_slope_per_rad"], rel=TAU_REL
    )


def test_the_rows_spread_over_workers_are_the_rows_flown_here():
    """Issue 22: the section's rows are flown by the report's workers; each row is its own fresh
    rig's, so the tables are the serial loop's, bit for bit."""
    from plasma_fcs.execution.campaign import Execution

    execution = Execution(workers=2, progress=False)
    speeds, wings = airspeed_table((10.0, 30.0)), wing_table()
    pd.testing.assert_frame_equal(airspeed_table((10.0, 30.0), execution=execution), speeds)
    pd.testing.assert_frame_equal(wing_table(execution=execution), wings)
    # the report's form: both tables' rows in one map
    both = both_tables(execution, speeds_m_s=(10.0, 30.0))
    pd.testing.assert_frame_equal(both[0], speeds)
    pd.testing.assert_frame_equal(both[1], wings)
