"""The plasma wing on its roll rig: the door's first configuration (`Rig`)."""

from __future__ import annotations

from pathlib import Path

from plasma_fcs.errors import InputError
from plasma_fcs.fdm.door import _check_scaling, _Door
from plasma_fcs.units import NM_PER_LBFFT, mps_to_fps
from plasma_fcs.vehicles import properties as props
from plasma_fcs.vehicles.builtin import choose
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = ["DAMPING_PROBE_RAD_S", "Rig"]

#: Roll rate of the damping probe, rad/s: p y / U stays within 0.006 deg at the tips, inside
#: one segment of the 1-deg tables on each side.
DAMPING_PROBE_RAD_S = 1e-3


class Rig(_Door):
    """The plasma wing on its roll rig, in one JSBSim FDM.

    Parameters
    ----------
    alpha_deg : float
        Angle of attack the wing tables are indexed by, deg.
    airspeed_m_s : float
        Freestream speed, m/s.
    dt_s : float
        JSBSim integration step, s.
    dynamics : {"paper", "physical"}
        The paper's (no roll damping) or strip theory with roll damping.
    roll_axis : {"wind", "body"}
        Roll about the freestream (alpha constant) or about the body x-axis (alpha into beta).
    plasma_lag_s : float
        First-order lag of the plasma state, s (0: instantaneous).
    plasma_scaling : {"cmu", "constant"}
        The plasma increment scaled with its momentum coefficient C_mu ~ 1/qbar (the moment then
        stays about constant with airspeed) or held at its 15 m/s coefficient (moment ~ qbar).
    aircraft : str or Vehicle, optional
        The rig vehicle (`plasma_fcs.vehicles.builtin`): default plasma_wing, the tunnel model's
        AR-3 coefficients as measured (the paper's reading); plasma_wing_ar10 converts them to
        the AR-10 simulation wing by Helmbold's slope.
    wing : {"ar3", "ar10"}, optional
        The old spelling of ``aircraft``: ar3 is plasma_wing, ar10 plasma_wing_ar10.
    root : Path, optional
        JSBSim root folder holding ``aircraft/``; default: the vehicle's (the packaged one).
    verbose : bool
        Echo JSBSim's own console output to stderr.

    Raises
    ------
    InputError
        If the vehicle is not a rig vehicle, or ``aircraft`` and ``wing`` disagree.
    JSBSimError
        If the model does not load or JSBSim logs an error.
    """

    def __init__(
        self,
        *,
        alpha_deg: float,
        airspeed_m_s: float,
        dt_s: float,
        dynamics: str = "paper",
        roll_axis: str = "wind",
        plasma_lag_s: float = 0.0,
        plasma_scaling: str = "cmu",
        aircraft: str | Vehicle | None = None,
        wing: str | None = None,
        root: Path | None = None,
        verbose: bool = False,
    ) -> None:
        if dynamics not in ("paper", "physical") or roll_axis not in ("wind", "body"):
            raise InputError(
                f"dynamics must be paper or physical and roll_axis wind or body, got "
                f"{dynamics!r} and {roll_axis!r}"
            )
        self.vehicle = choose(aircraft, wing=wing)
        self.vehicle.check_kind("rig", "aircraft")
        _check_scaling(plasma_scaling)
        self._damping: float | None = None
        self._open(
            vehicle=self.vehicle,
            catalogue=props.ALL,
            dt_s=dt_s,
            root=root,
            verbose=verbose,
        )
        self._set(props.RIG_ALPHA, alpha_deg)
        self._set(props.IC_VT, mps_to_fps(airspeed_m_s))
        self._set(props.DYNAMICS, {"paper": 0.0, "physical": 1.0}[dynamics])
        self._set(props.ROLL_AXIS, {"wind": 0.0, "body": 1.0}[roll_axis])
        if roll_axis == "body":  # pitched up by alpha in a level freestream, rolling about body x
            self._set(props.IC_ALPHA, alpha_deg)
            self._set(props.IC_THETA, alpha_deg)
        self._set(props.PLASMA_LAG, plasma_lag_s)
        self._set(props.CMU_SCALING, 1.0 if plasma_scaling == "cmu" else 0.0)
        self._set(props.LAW_ENABLED, 0.0)  # the Python law drives
        self.set_authority()
        self.start(0.0)

    # --- the rig's own ------------------------------------------------------------------
    def roll_damping_Nm_s(self) -> float:
        """Small-p roll damping L_p = dL/dp of the model, N m s/rad, plasma off.

        Measured, not assumed: the rig is started with a small roll rate and the aerodynamic
        roll moment JSBSim computes at that state is divided by it (0 for the paper dynamics).
        Measured once per rig: it depends only on the rig's configuration.
        """
        if self._damping is None:
            self._set(props.IC_P, DAMPING_PROBE_RAD_S)
            try:
                self.start(0.0)
                moment = self._get(props.ROLL_MOMENT) * NM_PER_LBFFT
            finally:
                self._set(props.IC_P, 0.0)
                self.start(0.0)
            self._damping = moment / DAMPING_PROBE_RAD_S
        return self._damping

    def roll_time_constant_s(self) -> float:
        """Roll-mode time constant I_x / (-L_p), s: infinite without roll damping, negative when
        the roll mode diverges (a stalled wing autorotates: its lift slope is negative)."""
        damping = self.roll_damping_Nm_s()
        return self.ixx_kg_m2 / -damping if damping != 0 else float("inf")

    def linearised_roll_time_constant_s(self) -> float:
        """Roll-mode time constant from JSBSim's own linearisation at wings level, s.

        -1 / A[P, P] of FGLinearization's state-space model (inf when A[P, P] = 0, the paper
        dynamics). The model carries a null engine because the linearisation needs engine 0.
        """
        system, names = self.state_space()
        index = names.index("P")
        rate = float(system[index, index])
        return -1.0 / rate if rate != 0.0 else float("inf")

    def effective_alpha_deg(self) -> float:
        """The angle of attack the wing tables see now, deg (changes in body-axis roll)."""
        return self._get(props.RIG_ALPHA_EFFECTIVE)
