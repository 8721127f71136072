"""Rerun the UAV's vortex-lattice codes, then write the built-ins (a thin wrapper).

``python tools/build_uav.py --vlm`` (needs the ``build`` extra: ``pip install ".[build]"``) runs
AVL (the source of every derivative) and AeroSandbox (the cross-check) on the UAV's description
``airframes/plasma_uav.toml`` (``uav_vlm.py``, `plasma_fcs.vehicles.airframe_vlm`) and writes ``airframes/plasma_uav_derivatives.json``. Without
``--vlm`` it writes the built-in aircraft from ``airframes/*.toml`` as
``tools/build_aircraft.py`` does.
"""

from __future__ import annotations

import argparse
import json

from build_aircraft import ROOT
from build_aircraft import main as build_all

DERIVATIVES_JSON = ROOT / "airframes" / "plasma_uav_derivatives.json"


def main(argv: list[str] | None = None) -> None:
    """Rerun the vortex-lattice codes with ``--vlm``, then write the built-ins."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--vlm", action="store_true", help="rerun AVL and AeroSandbox first")
    args = parser.parse_args(argv)
    if args.vlm:
        from uav_vlm import run_vlm

        DERIVATIVES_JSON.write_text(json.dumps(run_vlm(), indent=2) + "\n")
        print(f"wrote {DERIVATIVES_JSON.relative_to(ROOT)}")
    build_all()


if __name__ == "__main__":
    main()
