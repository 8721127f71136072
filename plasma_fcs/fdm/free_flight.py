"""The plasma UAV in 6-DOF free flight: the door's second configuration (`FreeFlight`),
trimmed by JSBSim's FGTrim and linearised by its FGLinearization."""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from pathlib import Path

import jsbsim
import numpy as np

from plasma_fcs.errors import InputError, JSBSimError
from plasma_fcs.fdm.aircraft_flight import open_aircraft, restart_aircraft, trim_aircraft
from plasma_fcs.fdm.door import _check_scaling, _Door
from plasma_fcs.fdm.history import Trace
from plasma_fcs.fdm.trim import TrimPoint
from plasma_fcs.grading.modes import classify
from plasma_fcs.units import DEG_PER_RAD, M_PER_FT, mps_to_fps
from plasma_fcs.vehicles import properties as props
from plasma_fcs.vehicles.builtin import choose, plasma_uav
from plasma_fcs.vehicles.jsbsim_vehicle import JSBSimVehicle
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = ["FreeFlight"]

#: FGFDMExec::ResetToInitialConditions' mode flag: re-initialise the models, do not run_ic.
_DONT_EXECUTE_RUN_IC = 2

#: The UAV's properties the door sets (construction, set_authority) that a system declares.
_DOOR_SETTINGS = (
    props.PLASMA_LAG,
    props.CMU_SCALING,
    props.LAW_ENABLED,
    props.AUTHORITY_SCALE,
    props.SINE_AMPLITUDE,
    props.SINE_FREQ,
)

#: FGTrim's longitudinal axes: the acceleration each control nulls.
_TRIM_AXES = {"udot": "throttle", "wdot": "angle of attack", "qdot": "pitch trim (elevator)"}
#: What to change when an axis does not trim: too slow, the wing cannot carry the weight (wdot);
#: too fast, the engine cannot balance the drag (udot); the elevator's range is the speed's too.
_TRIM_HINTS = {
    "wdot": "the wing cannot carry the weight at this speed: try a higher airspeed_m_s",
    "udot": "the thrust cannot balance the drag at this speed: try a lower airspeed_m_s",
    "qdot": "the elevator cannot balance the pitching moment here: try another airspeed_m_s",
}


class FreeFlight(_Door):
    """The plasma UAV in 6-DOF free flight, trimmed in level flight: the door's second configuration.

    At construction JSBSim's own trim (FGTrim, longitudinal: alpha, pitch trim and throttle for
    zero u-dot, w-dot and q-dot) finds level flight at the airspeed; every run then starts from
    that state (`start`), with the elevator and throttle held at their trim values and the plasma
    command of the law. The law interface and the hot loop are the rig's (`fly`); a history also
    records theta, psi, beta, alpha, altitude and airspeed.

    Parameters
    ----------
    airspeed_m_s : float, optional
        Trim airspeed, m/s; default the vehicle's reference airspeed.
    dt_s : float
        JSBSim integration step, s.
    aircraft : str or Vehicle, optional
        The free-flight vehicle (`plasma_fcs.vehicles.builtin`); default plasma_uav. A JSBSim
        aircraft with plasma retrofitted (`plasma_fcs.vehicles.retrofit`) is trimmed as a real
        aircraft (engines started, full FGTrim, the trim redone at every start:
        `plasma_fcs.fdm.aircraft_flight`), from its own root (``root`` does not apply).
    tail : bool, optional
        The old spelling of ``aircraft``: True is plasma_uav, False plasma_uav_tailless (the
        tail's lateral-directional contribution removed).
    plasma_lag_s : float
        First-order lag of the plasma state, s.
    plasma_scaling : {"cmu", "constant"}
        The rig's C_mu scaling of the plasma increment against airspeed, or none.
    altitude_m : float
        Trim altitude, m.
    root : Path, optional
        JSBSim root folder; default the packaged one.
    verbose : bool
        Echo JSBSim's console output to stderr.

    Raises
    ------
    InputError
        If the vehicle does not fly free, or ``aircraft`` and ``tail`` disagree.
    JSBSimError
        If the model does not load, or the trim does not converge (the message names the
        accelerations that did not and the controls that could not null them).

    Examples
    --------
    >>> uav = FreeFlight()                                        # doctest: +SKIP
    >>> round(uav.trim.alpha_deg, 1)                              # doctest: +SKIP
    5.5
    """

    _recorded = (
        (props.THETA, "theta_deg", DEG_PER_RAD),
        (props.PSI, "psi_deg", DEG_PER_RAD),
        (props.BETA, "beta_deg", DEG_PER_RAD),
        (props.ALPHA, "alpha_deg", DEG_PER_RAD),
        (props.ALTITUDE, "altitude_m", 1.0),
        (props.AIRSPEED, "airspeed_m_s", M_PER_FT),
    )
    #: Recorded beside `_recorded` while turbulence is on (`set_turbulence`): the gust velocity
    #: north, east and down (u, v, w, as `record_gusts` names them) and the body roll gust, so
    #: that a history shows the gusts it flew through. Off, the history and the loop stay bare.
    _gust_recorded = (
        (props.TURB_NORTH, "u_gust_m_s", M_PER_FT),
        (props.TURB_EAST, "v_gust_m_s", M_PER_FT),
        (props.TURB_DOWN, "w_gust_m_s", M_PER_FT),
        (props.TURB_P, "p_gust_rad_s", 1.0),
    )

    def __init__(
        self,
        *,
        airspeed_m_s: float | None = None,
        dt_s: float = 0.005,
        aircraft: str | Vehicle | None = None,
        tail: bool | None = None,
        plasma_lag_s: float = 0.0,
        plasma_scaling: str = "cmu",
        altitude_m: float = 100.0,
        root: Path | None = None,
        verbose: bool = False,
    ) -> None:
        self.vehicle = choose(aircraft, tail=tail, default=plasma_uav)
        self.vehicle.check_kind("free_flight", "aircraft")
        _check_scaling(plasma_scaling)
        if airspeed_m_s is None:
            airspeed_m_s = self.vehicle.reference_airspeed_m_s
        self.airspeed_m_s = float(airspeed_m_s)
        self.altitude_m = float(altitude_m)
        #: A JSBSim aircraft with plasma retrofitted trims and restarts as a real aircraft
        #: (`plasma_fcs.fdm.aircraft_flight`); None for the project's own UAVs.
        self._aircraft = None
        if isinstance(self.vehicle, JSBSimVehicle):
            self._aircraft = open_aircraft(self, self.vehicle, props.UAV_ALL, dt_s, verbose)
        else:
            self._open(
                vehicle=self.vehicle,
                catalogue=props.UAV_ALL,
                dt_s=dt_s,
                root=root,
                verbose=verbose,
            )
        self._set(props.IC_VT, mps_to_fps(airspeed_m_s))
        self._set(props.IC_H, altitude_m / M_PER_FT)
        self._set(props.PLASMA_LAG, plasma_lag_s)
        self._set(props.CMU_SCALING, 1.0 if plasma_scaling == "cmu" else 0.0)
        self._set(props.LAW_ENABLED, 0.0)  # the Python law drives
        self.set_authority()
        self.trim = self._trim()
        self.start(0.0)

    def _trim(self) -> TrimPoint:
        if self._aircraft is not None:
            return trim_aircraft(self, self._aircraft, _DOOR_SETTINGS)
        jsbsim.set_logger(self._logger)
        self._set(props.PLASMA_CMD, 0.0)
        self._fdm.set_sim_time(0.0)
        if not self._fdm.run_ic():
            raise JSBSimError(self._failure("JSBSim failed to initialise"))
        self._logger.recent.clear()
        try:
            self._fdm["simulation/do_simple_trim"] = 0  # FGTrim, longitudinal
        except jsbsim.TrimFailureError:
            failed = [
                " ".join(line.split())
                for text in self._logger.recent
                for line in text.splitlines()
                if "Failed" in line or "trimmable" in line
            ]
            detail = "; ".join(dict.fromkeys(failed)) or "FGTrim gave no detail"
            controls = [
                f"{state} by the {control}"
                for state, control in _TRIM_AXES.items()
                if state in detail
            ]
            what = ", ".join(controls) if controls else "the longitudinal accelerations"
            hints = [hint for state, hint in _TRIM_HINTS.items() if state in detail]
            hint = "; ".join(hints) or "try another airspeed_m_s"
            raise JSBSimError(
                f"trim at {self.airspeed_m_s:g} m/s did not converge: could not "
                f"null {what} (FGTrim: {detail}); {hint}"
            ) from None
        point = TrimPoint(
            airspeed_m_s=self._get(props.AIRSPEED) * M_PER_FT,
            alpha_deg=self._get(props.ALPHA) * DEG_PER_RAD,
            theta_deg=self._get(props.THETA) * DEG_PER_RAD,
            elevator_deg=self._get(props.ELEVATOR) * DEG_PER_RAD,
            pitch_trim=self._get(props.PITCH_TRIM_CMD),
            throttle=self._get(props.THROTTLE_CMD),
            udot_m_s2=self._get(props.UDOT) * M_PER_FT,
            wdot_m_s2=self._get(props.WDOT) * M_PER_FT,
            qdot_rad_s2=self._get(props.QDOT),
        )
        return point

    #: Turbulence (wind speed at 20 ft in ft/s, severity index, seed) and the inner loops
    #: (autopilot on, coordinator on) of the gust study; both off: issue 12's free flight.
    _turbulence = (0.0, 0, 0)
    _autopilot = (False, True)

    def set_turbulence(self, w20_fps: float = 0.0, severity: int = 0, seed: int = 0) -> None:
        """JSBSim's MIL-F-8785C turbulence for every later run (`plasma_fcs.runs.turbulence` says
        what the numbers mean): FGWinds' turb-type 3 with this wind speed at 20 ft, ft/s, this
        probability-of-exceedance index (0: no turbulence) and its own generator seeded with
        ``seed`` at every start (atmosphere/randomseed), so that a seed is a gust field."""
        self._turbulence = (float(w20_fps), int(severity), int(seed))
        base = type(self)._recorded
        self._recorded = base + self._gust_recorded if int(severity) else base

    _initial_phi_deg = 0.0

    def set_initial_bank(self, phi_deg: float) -> None:
        """Start every later run banked at ``phi_deg`` (deg), from the trim's alpha, theta and
        airspeed, wings released (a bank hold's start); 0: the trim itself."""
        self._initial_phi_deg = float(phi_deg)

    def set_autopilot(self, enabled: bool, coordination: bool = True) -> None:
        """The JSBSim inner loops of Systems/uav_autopilot.xml for every later run: pitch
        attitude by the elevator and airspeed by the throttle, held at the trim's, and the rudder
        turn coordinator when ``coordination``. Off: elevator and throttle held at trim.

        A vehicle that flies none of them (`Vehicle.flies_uav_inner_loops`: a JSBSim aircraft
        with plasma retrofitted, whose copy carries the UAV's gains) refuses ``enabled``: on
        the c172x the loops departed it, and its linearisation with them on did not return."""
        if enabled and not self.vehicle.flies_uav_inner_loops:
            raise InputError(
                f"{self.vehicle.name} flies none of the UAV's inner loops (their gains are not "
                "this aircraft's): enabled must be False"
            )
        self._autopilot = (bool(enabled), bool(coordination))

    def start(self, command: float) -> None:
        """Reset to the trimmed level flight (t = 0) with the plasma ``command`` applied."""
        trim = self.trim
        w20_fps, severity, seed = self._turbulence
        enabled, coordination = self._autopilot
        if self._aircraft is not None:
            # the trim redone, engines included (it re-initialises the models, as below)
            restart_aircraft(self, self._aircraft, _DOOR_SETTINGS, self._initial_phi_deg)
        elif severity or enabled:
            # run_ic alone keeps the models' memories (FGWinds' gust filters, the loops'
            # integrators) from the run before: the same seed would not give the same gusts.
            # Re-initialise the models first (no run_ic: that is the door's, below).
            jsbsim.set_logger(self._logger)
            # re-initialising also resets every property a system declares to its XML value
            # (the plasma lag, the C_mu switch, the authority's scale and sinusoid): keep ours
            settings = [(prop, self._get(prop)) for prop in _DOOR_SETTINGS]
            self._fdm.reset_to_initial_conditions(_DONT_EXECUTE_RUN_IC)
            for prop, value in settings:
                self._set(prop, value)
        self._set(props.TURB_TYPE, 3.0)
        self._set(props.TURB_W20, w20_fps)
        self._set(props.TURB_SEVERITY, severity)
        if severity:
            # JSBSim's generator is libstdc++'s default_random_engine (minstd_rand0), which
            # takes seed 0 as 1: shifted by one, seeds 0 and 1 are two gust fields
            self._set(props.TURB_SEED, seed + 1)
        self._set(props.AUTOPILOT, 1.0 if enabled else 0.0)
        self._set(props.COORDINATION, 1.0 if coordination else 0.0)
        self._set(props.THETA_REF, math.radians(trim.theta_deg))
        self._set(props.AIRSPEED_REF, mps_to_fps(trim.airspeed_m_s))
        self._set(props.THROTTLE_TRIM, trim.throttle)
        if self._aircraft is not None:  # its initial condition and controls are the trim's
            super().start(command)
            self._zero_mean_wind(severity or enabled)
            return
        self._set(props.IC_VT, mps_to_fps(trim.airspeed_m_s))
        self._set(props.IC_ALPHA, trim.alpha_deg)
        self._set(props.IC_THETA, trim.theta_deg)
        self._set(props.IC_BETA, 0.0)
        self._set(props.IC_PHI, self._initial_phi_deg)  # p: hold's initial rate, else 0
        self._set(props.IC_H, self.altitude_m / M_PER_FT)
        self._set(props.PITCH_TRIM_CMD, trim.pitch_trim)
        self._set(props.THROTTLE_CMD, trim.throttle)
        self._set(props.ELEVATOR_CMD, 0.0)
        self._set(props.RUDDER_CMD, 0.0)
        super().start(command)
        self._zero_mean_wind(severity or enabled)

    def _zero_mean_wind(self, needed) -> None:
        if needed:
            # still air under the gusts: the initial condition derives its wind from its
            # velocities (+-1e-14 ft/s, either sign), and FGWinds turns the gust axes by that
            # wind's azimuth (a tiny negative north wind flips u and v): zero the mean wind and
            # its azimuth, so that the same seed gives the same gusts
            for prop in (props.WIND_NORTH, props.WIND_EAST, props.WIND_DOWN, props.WIND_PSI):
                self._set(prop, 0.0)

    def record_gusts(self, n_steps: int) -> dict[str, np.ndarray]:
        """JSBSim's turbulence over ``n_steps`` with the UAV frozen at its trim state (every
        integrator set to none: the height, airspeed and attitude the model sees stay the trim's),
        for the gust statistics. Returns u (north), v (east), w (down), m/s, and the body roll
        gust p, rad/s, one row per step after run_ic."""
        names = (
            "simulation/integrator/rate/rotational",
            "simulation/integrator/rate/translational",
            "simulation/integrator/position/rotational",
            "simulation/integrator/position/translational",
        )
        saved = [self._fdm[name] for name in names]
        columns = {
            "u_m_s": (props.TURB_NORTH, M_PER_FT),
            "v_m_s": (props.TURB_EAST, M_PER_FT),
            "w_m_s": (props.TURB_DOWN, M_PER_FT),
            "p_rad_s": (props.TURB_P, 1.0),
        }
        out = {name: np.empty(n_steps) for name in columns}
        getters = [
            (out[name], self._nodes[prop].get_double_value, factor)
            for name, (prop, factor) in columns.items()
        ]
        try:
            self.start(0.0)  # first: re-initialising the models restores the integrators
            for name in names:
                self._fdm[name] = 0  # none
            run = self._fdm.run
            for k in range(n_steps):
                run()
                for array, get, factor in getters:
                    array[k] = get() * factor
        finally:
            for name, value in zip(names, saved):
                self._fdm[name] = value
        self._raise_logged_errors("recording gusts")
        return out

    def set_sensors(
        self,
        noise_phi_rad: float = 0.0,
        noise_p_rad_s: float = 0.0,
        bits: int = 0,
        delay_steps: int = 0,
        seed: int = 0,
    ) -> None:
        """The free-flight laws read the true state: any sensor setting is refused, in the
        vehicle's words (the UAVs' models carry no sensor system; the rig's Systems/sensors.xml
        reads the rig's properties)."""
        if noise_phi_rad or noise_p_rad_s or bits or delay_steps:
            self.vehicle.check_supports("sensors")
            # the free-flight catalogue carries no sensor properties, whatever the vehicle has
            self.vehicle.refuse("sensors", "flies free, where the laws read the true state")

    def residuals(self) -> tuple[float, float, float]:
        """u-dot, w-dot (m/s^2) and q-dot (rad/s^2) of the state `start` puts the UAV in."""
        self.start(0.0)
        return (
            self._get(props.UDOT) * M_PER_FT,
            self._get(props.WDOT) * M_PER_FT,
            self._get(props.QDOT),
        )

    def state_space(self) -> tuple[np.ndarray, list[str]]:
        """JSBSim's linearisation at the trim (`_Door.state_space`); a JSBSim aircraft's is
        `plasma_fcs.fdm.aircraft.Aircraft.state_space`'s (its engines' states handled, a
        glider's by central differences: FGLinearization needs an engine)."""
        if self._aircraft is None:
            return super().state_space()
        # its re-trim re-initialises every model, which puts the properties a system declares
        # back to their XML values: without this, a simulate --authority-scale, --plasma-lag or
        # --plasma-scaling on a retrofitted aircraft was silently flown at the defaults
        saved = [(prop, self._get(prop)) for prop in _DOOR_SETTINGS]
        try:
            return self._aircraft.state_space()
        finally:
            for prop, value in saved:
                self._set(prop, value)
            self.start(0.0)

    def roll_time_constant_s(self) -> float:
        """Roll-subsidence time constant of JSBSim's linearisation at trim, s (the damped law's
        tau; the rig's counterpart is I_x / -L_p)."""
        system, names = self.state_space()
        return classify(system, names).roll_tau_s

    def fly_open_loop(self, plasma: Sequence[float], rudder: Sequence[float]) -> Trace:
        """Fly from trim with the plasma command and the rudder command (normalised, + trailing
        edge left) given at every step; elevator and throttle held at trim. Not the hot loop: for
        the mode fits only."""
        plasma = np.asarray(plasma, float)
        rudder = np.asarray(rudder, float)
        if plasma.shape != rudder.shape or plasma.ndim != 1 or len(plasma) < 2:
            raise ValueError("plasma and rudder must be 1-D sequences of one equal length >= 2")
        set_rudder = self._nodes[props.RUDDER_CMD].set_double_value
        # fly() asks the law once before run_ic (for row 0) and then once per row
        calls = itertools.count(-1)

        def schedule(phi: float, p: float, target: float) -> float:
            k = max(next(calls), 0)
            set_rudder(rudder[k])
            return plasma[k]

        trace = self.fly(schedule, np.zeros(len(plasma)))
        extra = dict(trace.extra, rudder=rudder.copy())
        return Trace(
            time_s=trace.time_s,
            phi_rad=trace.phi_rad,
            p_rad_s=trace.p_rad_s,
            target_rad=trace.target_rad,
            u=trace.u,
            roll_moment_Nm=trace.roll_moment_Nm,
            extra=extra,
        )
