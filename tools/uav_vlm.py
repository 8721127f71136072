"""The plasma UAV's vortex-lattice document (a thin wrapper of the package's generator).

``python tools/build_uav.py --vlm`` (the ``build`` extra: ``pip install ".[build]"``) calls
`run_vlm`, and the document it returns becomes ``airframes/plasma_uav_derivatives.json``. The
geometry and masses are read from ``airframes/plasma_uav.toml``; AVL (the source of every
derivative) and AeroSandbox (the cross-check) run in `plasma_fcs.vehicles.airframe_vlm`.
"""

from __future__ import annotations

from pathlib import Path

from plasma_fcs.vehicles.airframe import load_airframe
from plasma_fcs.vehicles.airframe_rig import wing_aero
from plasma_fcs.vehicles.airframe_uav import design_point
from plasma_fcs.vehicles.airframe_vlm import run_vlm as run_description

DESCRIPTION = Path(__file__).resolve().parents[1] / "airframes" / "plasma_uav.toml"


def run_vlm() -> dict:
    """AVL and AeroSandbox on the plasma UAV's description: its derivatives document."""
    airframe = load_airframe(DESCRIPTION)
    aero = wing_aero(airframe)
    _, design_alpha_deg = design_point(airframe, aero.alpha_deg, aero.cz_off)
    return run_description(airframe, design_alpha_deg)
