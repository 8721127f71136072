"""Build ``aircraft/plasma_wing/plasma_wing.xml`` from the facts the paper states.

The paper's C_z and C_lp figures are lost; only a handful of numbers survive in
its text. This script rebuilds smooth tables that hold every one of them and
writes them, with their provenance, into the JSBSim aircraft file. Run it from
the repository root after changing any assumption in ``rig_wing.py``::

    python tools/build_aircraft.py

It writes both readings of the tunnel data: ``aircraft/plasma_wing/`` (AR 3, the
paper-faithful one) and ``aircraft/plasma_wing_ar10/`` (converted to the AR-10
simulation wing). It needs numpy only and is not part of the installed package:
the generated XML is what ships. Every number it derives is printed into the XML
comments.

The script owns the derivation of one reading (`main`) and where the files go.
The stated facts, the assumptions and the fit live in ``rig_wing.py``; the rig's
templates in ``rig_xml.py``; what the rig's files share with the UAV's in
``aircraft_xml.py``. They are its siblings in ``tools/``, which Python puts on
``sys.path`` when it runs this script.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from rig_wing import (
    ALPHA_FACT_DEG,
    AREA_M2,
    IXX,
    QBAR_PA,
    R1_TARGET_DEG,
    R1_TIME_S,
    SPAN_M,
    STALL_OFF_DEG,
    STALL_SHIFT_DEG,
    STRIP_K,
    breakpoints,
    cz,
    fit,
    helmbold,
    post_stall_amplitude,
    section_data,
    sigmoid,
)
from rig_xml import physical_system, wing_xml

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "aircraft" / "plasma_wing" / "plasma_wing.xml"
PHYSICAL = ROOT / "aircraft" / "plasma_wing" / "Systems" / "physical_roll.xml"
#: The AR-10 reading (``main("ar10")``; running the script writes both).
OUT_AR10 = ROOT / "aircraft" / "plasma_wing_ar10" / "plasma_wing_ar10.xml"
PHYSICAL_AR10 = ROOT / "aircraft" / "plasma_wing_ar10" / "Systems" / "physical_roll.xml"


def main(wing: str = "ar3") -> None:
    """Write the aircraft of one reading of the tunnel data and print the numbers it derived.

    Parameters
    ----------
    wing : str
        ``ar3`` (default, the paper-faithful tunnel coefficients) or ``ar10`` (converted to the
        simulation wing by Helmbold's slope).
    """
    data = section_data()
    amp = post_stall_amplitude(data)
    centre_off, centre_on, slope, gain = fit(amp)
    alpha = breakpoints()
    # AR-10: the attached slope times F = a_Helmbold(10) / a_tunnel, the plasma's relative slope
    # gain and both separation sigmoids kept, so the increment is F times the tunnel's too
    factor = helmbold(10.0) / slope if wing == "ar10" else 1.0
    cz_off = cz(alpha, factor * slope, centre_off, amp)
    cz_on = cz(alpha, factor * slope * (1 + gain), centre_on, amp)
    dcz = cz_on - cz_off

    # Drag: section cd (|alpha|, Re 1e6) plus induced drag of the AR-3 tunnel model where the flow
    # is attached. Drag does not enter the roll rig (translation is frozen); it is carried so the
    # model is a complete wing.
    cd_section = np.interp(np.abs(alpha), data[:, 0], data[:, 2])
    aspect = 10.0 if wing == "ar10" else 0.9 / 0.3
    cd = cd_section + sigmoid(alpha, centre_off) * cz_off**2 / (math.pi * 0.9 * aspect)

    i12 = int(np.where(alpha == ALPHA_FACT_DEG)[0][0])
    dcz12 = float(dcz[i12])
    clp_strip12 = STRIP_K * dcz12
    dphi = math.radians(R1_TARGET_DEG)
    moment_r1 = 4 * dphi * IXX / R1_TIME_S**2
    clp_r1 = moment_r1 / (QBAR_PA * AREA_M2 * SPAN_M)
    calibration = clp_r1 / clp_strip12
    clp = calibration * STRIP_K * dcz

    i20 = int(np.where(alpha == 20.0)[0][0])
    facts = dict(
        amp=amp,
        centre_off=centre_off,
        centre_on=centre_on,
        slope=slope,
        gain=gain,
        stall_on=STALL_OFF_DEG + STALL_SHIFT_DEG,
        dcz12=dcz12,
        clp_strip12=clp_strip12,
        moment_strip12=clp_strip12 * QBAR_PA * AREA_M2 * SPAN_M,
        moment_r1=moment_r1,
        clp_r1=clp_r1,
        calibration=calibration,
        gain_pct=100 * gain,
        a_ar3=helmbold(3.0),
        a_ar10=helmbold(10.0),
        dcz_peak_deg=float(alpha[np.argmax(dcz)]),
        clp20=float(clp[i20]),
        moment20=float(clp[i20]) * QBAR_PA * AREA_M2 * SPAN_M,
    )
    positive = (alpha >= 0) & (alpha <= 30)
    facts.update(
        factor=factor,
        slope_wing=factor * slope,
        stall_off_wing=float(alpha[positive][np.argmax(cz_off[positive])]),
        stall_on_wing=float(alpha[positive][np.argmax(cz_on[positive])]),
        czmax_wing=float(cz_off[positive].max()),
        cz12_off=float(cz_off[i12]),
        cz12_on=float(cz_on[i12]),
    )
    out, physical = (OUT_AR10, PHYSICAL_AR10) if wing == "ar10" else (OUT, PHYSICAL)
    out.parent.mkdir(parents=True, exist_ok=True)
    physical.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(wing_xml(out.stem, wing, alpha, cz_off, cz_on, cd, clp, aspect, facts))
    physical.write_text(physical_system(alpha, cz_off, dcz, calibration))
    lines = [f"wrote {out.relative_to(ROOT)} and {physical.relative_to(ROOT)}"]
    lines += [f"  {key:15s} {value:.6g}" for key, value in facts.items()]
    print("\n".join(lines))


if __name__ == "__main__":
    main("ar3")
    main("ar10")
