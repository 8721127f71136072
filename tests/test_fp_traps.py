"""The model survives floating-point traps, the way JSBSim's own script tests run.

In a subprocess, FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW are enabled with glibc's
``feenableexcept`` (through ctypes, from libm); then the model is loaded and reset (JSBSim's full
reset, whose first control pass runs with qbar = 0), every packaged script is run to its end,
and the rig is flown in both dynamics, at low and high airspeed, with both plasma scalings and
both wings. Any
NaN, division by zero or overflow inside JSBSim kills the process with SIGFPE: it must exit 0.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import platform
import subprocess
import sys

import pytest

#: glibc's <fenv.h> values of FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW, per architecture.
TRAP_MASKS = {"x86_64": 0x01 | 0x04 | 0x08, "aarch64": 0x01 | 0x02 | 0x04}

CHILD = """
import ctypes, ctypes.util, math, sys, tempfile
from pathlib import Path
import numpy as np
from plasma_fcs.laws.bang_bang import paper_law
from plasma_fcs.vehicles.resources import script_file, script_names
from plasma_fcs.fdm.rig import Rig
from plasma_fcs.fdm.scripts import run_script

libm = ctypes.CDLL(ctypes.util.find_library("m"))
if libm.feenableexcept({mask}) == -1:
    sys.exit(3)
targets = np.full(1501, math.radians(10.0))
for name in script_names():
    with tempfile.TemporaryDirectory() as folder:
        run_script(script_file(name), Path(folder))
for dynamics in ("paper", "physical"):
    for airspeed, scaling, wing in ((15.0, "cmu", "ar3"), (5.0, "cmu", "ar3"),
                                    (40.0, "constant", "ar3"), (15.0, "cmu", "ar10")):
        rig = Rig(alpha_deg=12.0, airspeed_m_s=airspeed, dt_s=0.001, dynamics=dynamics,
                  plasma_scaling=scaling, wing=wing)
        rig.reset()
        rig.fly(paper_law(rig.nominal_authority_rad_s2), targets)
        rig.reset()
        rig.hold(-1.0, 500)
        rig.roll_damping_Nm_s()
print("survived")
"""


def trap_mask() -> int:
    mask = TRAP_MASKS.get(platform.machine())
    name = ctypes.util.find_library("m")
    if mask is None or name is None or not hasattr(ctypes.CDLL(name), "feenableexcept"):
        pytest.skip("needs glibc's feenableexcept on x86_64 or aarch64")
    return mask


def test_load_reset_scripts_and_both_dynamics_survive_floating_point_traps(tmp_path):
    run = subprocess.run(
        [sys.executable, "-c", CHILD.format(mask=trap_mask())],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert run.returncode == 0, f"exit {run.returncode} (-8: SIGFPE): {run.stderr[-2000:]}"
    assert run.stdout.strip() == "survived"


def test_the_traps_are_really_on(tmp_path):
    """Without this the test above could pass with traps that never fire."""
    child = (
        CHILD.split("targets =")[0]
        + "print(np.float64(0.0) * 0.0 + libm.sqrt(ctypes.c_double(-1.0)))"
    )
    child = child.replace(
        'libm = ctypes.CDLL(ctypes.util.find_library("m"))',
        'libm = ctypes.CDLL(ctypes.util.find_library("m"))\nlibm.sqrt.restype = ctypes.c_double',
    )
    run = subprocess.run(
        [sys.executable, "-c", child.format(mask=trap_mask())],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == -8  # SIGFPE
