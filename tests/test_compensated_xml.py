"""The compensated law as a JSBSim system (Systems/compensated_law.xml) against the Python law,
over its stock-runner script, and its behaviour at a zero authority."""

from __future__ import annotations

import math

import jsbsim
import numpy as np
import pandas as pd
import pytest

from plasma_fcs.fdm.rig import Rig
from plasma_fcs.fdm.scripts import run_script
from plasma_fcs.grading.metrics import after_arrival, step_metrics
from plasma_fcs.laws.compensated import compensated_law
from plasma_fcs.vehicles.resources import jsbsim_root, script_file

#: The issue's bound on the XML and Python paths' difference over the script.
EQUIVALENCE_RAD = 1e-9
SCRIPT = "roll_10deg_compensated"


def test_xml_compensated_law_equals_the_python_law(tmp_path):
    (csv,) = run_script(script_file(SCRIPT), tmp_path)
    xml = pd.read_csv(csv)
    rig = Rig(alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.001)
    python = rig.fly(
        compensated_law(rig.nominal_authority_rad_s2, 0.001), np.full(4001, math.radians(10.0))
    )
    rows = min(len(xml), len(python.phi_rad))
    difference = np.abs(np.radians(xml["phi_deg"].to_numpy()[:rows]) - python.phi_rad[:rows])
    assert difference.max() < EQUIVALENCE_RAD
    # the script records the actuator state, one row after the Python law's command
    np.testing.assert_array_equal(xml["u"].to_numpy()[1:rows], python.u[: rows - 1])
    metrics = step_metrics(xml)
    assert metrics.overshoot_pct < 0.05
    rate, error = after_arrival(
        xml["time_s"].to_numpy(),
        xml["phi_deg"].to_numpy(),
        10.0,
        xml["u"].to_numpy(),
        metrics.arrival_time_s,
    )
    assert rate == 0.0 and error < 0.001


def test_zero_authority_divides_by_nothing():
    """No airspeed, so qbar = 0 and the nominal authority is 0: the law stays finite, for the
    reset pass and the frames after it."""
    jsbsim.FGJSBBase().debug_lvl = 0
    fdm = jsbsim.FGFDMExec(str(jsbsim_root()))
    fdm.disable_output()
    assert fdm.load_script(str(script_file(SCRIPT)))
    fdm["ic/vt-fps"] = 0.0
    assert fdm.run_ic()
    assert fdm["law/authority-rad_sec2"] == 0.0
    assert fdm["compensated/authority-rad_sec2"] == pytest.approx(1e-9)
    names = [
        "compensated/" + n
        for n in (
            "period-s",
            "psi-rad",
            "p-rad_sec",
            "e-units",
            "p-units",
            "stop-units",
            "accelerate",
            "moved-units",
            "test-accelerate",
            "test-coast",
            "test-brake",
            "command",
        )
    ]
    for _ in range(3):
        values = {name: fdm[name] for name in names}
        assert all(math.isfinite(v) for v in values.values()), values
        fdm.run()


@pytest.mark.parametrize("scale", [0.85, 1.15])
def test_xml_and_python_agree_off_the_lattice_too(scale):
    """A true authority other than the assumed one: the state leaves the lattice and the
    off-lattice rest band acts, in both paths alike."""
    jsbsim.FGJSBBase().debug_lvl = 0
    fdm = jsbsim.FGFDMExec(str(jsbsim_root()))
    fdm.disable_output()
    assert fdm.load_script(str(script_file(SCRIPT)))
    fdm["plasma/authority-scale"] = scale
    assert fdm.run_ic()
    phi = [fdm["attitude/phi-rad"]]
    for _ in range(4000):
        fdm.run()
        phi.append(fdm["attitude/phi-rad"])
    rig = Rig(alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.001)
    rig.set_authority(scale)
    python = rig.fly(
        compensated_law(rig.nominal_authority_rad_s2, 0.001), np.full(4001, math.radians(10.0))
    )
    assert np.max(np.abs(np.array(phi) - python.phi_rad)) < EQUIVALENCE_RAD
    assert np.count_nonzero(np.diff(python.u)) > 6  # it did correct off the lattice
