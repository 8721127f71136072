"""Any JSBSim aircraft, trimmed, linearised and flown free: the door's third configuration.

`Aircraft` loads a `plasma_fcs.vehicles.jsbsim_vehicle.JSBSimVehicle` through the door
(`plasma_fcs.fdm.door`: the same logger capture and property nodes as the rig and the UAV) and

* trims it (`Aircraft.trim`) with JSBSim's FGTrim, robustly;
* linearises it at the trim (`Aircraft.state_space`), with FGLinearization when it has an
  engine, and with a central-difference Jacobian of JSBSim's own accelerations when it has none
  (FGLinearization dereferences engine 0 and crashes the process on a glider);
* flies free responses from a perturbed trim (`Aircraft.free_response`), controls held, for the
  Prony cross-checks of the modes.

What the trim does, and why (JSBSim's issues #174, #191, #227, #360, #1316 and #1440 are users'
trim failures; FGTrim.cpp is the reference):

1. The initial condition is set from the true airspeed, altitude and flight-path angle (not from
   a pitch angle: #360 found FGTrim's success to depend on the initial theta, and the flight-path
   angle to remove that dependence), wings level, no sideslip.
2. The engines are started after ``run_ic`` (``propulsion/set-running`` -1; mixture rich and
   both magnetos for piston engines): a stopped engine makes ``udot`` untrimmable (#191).
3. FGTrim's full trim (six axes: wdot by alpha, udot by throttle, qdot by pitch trim, vdot by
   bank, pdot by aileron, rdot by rudder). FGTrim starts every control at the middle of its
   range, so what an attempt can change is the state the engines were started in: the fallbacks
   restart them at another throttle (0.8, then 0.3) and try again, then try the longitudinal trim
   (three axes) at each, which an aircraft with a lateral asymmetry it cannot balance may pass.
4. An aircraft without an engine cannot hold level flight: its glide angle at the airspeed is
   solved first (alpha, flight-path angle and pitch trim for zero udot, wdot and qdot, by scipy's
   bounded least squares on JSBSim's accelerations at ``run_ic``), and FGTrim (longitudinal) is
   then run at that angle; the trim is FGTrim's.
5. A trim is accepted only if the state re-initialised from it has residual accelerations within
   `RESIDUAL_TOLERANCES`: a state that does not hold is never shown as a trim.

A failure is one `JSBSimError` line naming the axis and the control in FGTrim's words
("udot doesn't appear to be trimmable by the Throttle"), with every attempt made.
"""

from __future__ import annotations

import math
import re
import tempfile

import jsbsim
import numpy as np

from plasma_fcs.errors import InputError, JSBSimError, check_range
from plasma_fcs.fdm.door import _Door
from plasma_fcs.fdm.trim import AircraftTrim
from plasma_fcs.units import DEG_PER_RAD, M_PER_FT, N_PER_LBF, PA_PER_PSF
from plasma_fcs.vehicles import aircraft_properties as ap
from plasma_fcs.vehicles import properties as props
from plasma_fcs.vehicles.jsbsim_vehicle import JSBSimVehicle

__all__ = [
    "Aircraft",
    "AIRSPEED_RANGE_M_S",
    "ALTITUDE_RANGE_M",
    "FLIGHT_PATH_RANGE_DEG",
    "LINEAR_STATES",
    "RESIDUAL_TOLERANCES",
]

#: True airspeed of a trim, m/s: above 1 m/s (JSBSim's aerodynamics divide by it), at most
#: 1000 m/s (about Mach 3 at sea level; the Vehicle record's bound).
AIRSPEED_RANGE_M_S = (1.0, 1000.0)
#: Altitude above sea level, m: JSBSim's standard atmosphere holds to 86 km; 30 km is above
#: every aircraft MIL-F-8785C's Classes describe (the U-2 cruises near 21 km).
ALTITUDE_RANGE_M = (0.0, 30000.0)
#: Flight-path angle of a powered trim, deg.
FLIGHT_PATH_RANGE_DEG = (-30.0, 30.0)
#: Largest residuals a trim's re-initialised state may keep: udot, wdot (m/s^2) and qdot
#: (rad/s^2). Ten times FGTrim's own tolerances (1e-3 ft/s^2 = 3e-4 m/s^2, 1e-4 rad/s^2),
#: because re-initialising moves the state by round-off and a filter's first pass.
RESIDUAL_TOLERANCES = (3e-3, 3e-3, 1e-3)
#: FGLinearization's state names, in its order, that the modes use.
LINEAR_STATES = ("Vt", "Alpha", "Theta", "Q", "Beta", "Phi", "P", "R")
#: FGTrim's axes in its words: the acceleration, the control that nulls it.
_AXES = {
    "wdot": "Angle of Attack",
    "udot": "Throttle",
    "qdot": "Pitch Trim",
    "vdot": "Roll Angle",
    "pdot": "Ailerons",
    "rdot": "Rudder",
}
#: The throttle each attempt starts the engines at, and the FGTrim modes tried at each.
_ATTEMPTS = (
    (0.5, "full"),
    (0.8, "full"),
    (0.3, "full"),
    (0.5, "longitudinal"),
    (0.8, "longitudinal"),
)
_MODES = {"full": jsbsim.TrimMode.FULL, "longitudinal": jsbsim.TrimMode.LONGITUDINAL}
#: Central-difference steps of the Jacobian: Vt in ft/s, angles in rad, rates in rad/s (small
#: against the modes' amplitudes, large against JSBSim's round-off, 1e-12 of the values).
_STEPS = {
    "Vt": 0.1,
    "Alpha": 1e-4,
    "Theta": 1e-4,
    "Q": 1e-4,
    "Beta": 1e-4,
    "Phi": 1e-4,
    "P": 1e-4,
    "R": 1e-4,
}
_G_FT_S2 = 32.174
#: FGFDMExec::ResetToInitialConditions' mode flag: re-initialise the models, do not run_ic.
_DONT_EXECUTE_RUN_IC = 2
#: At most this many properties the model reads but nothing defines are created at 0 (a model
#: missing more is not flyable outside its simulator).
MAX_ASSUMED_PROPERTIES = 10
_MISSING_PROPERTY = re.compile(r"The property (\S+) does not exist")
#: How JSBSim says an output file of the model stays closed (harmless: outputs are disabled).
_OUTPUT_NOISE = "Output to this file is disabled"


class Aircraft(_Door):
    """A JSBSim aircraft loaded through the door, ready to trim.

    Parameters
    ----------
    vehicle : JSBSimVehicle
        The aircraft (`plasma_fcs.vehicles.jsbsim_vehicle.resolve`).
    dt_s : float
        Integration step of the free responses, s.
    verbose : bool
        Echo JSBSim's console output to stderr.

    Raises
    ------
    JSBSimError
        If JSBSim cannot load the model (its own error, one line).

    Examples
    --------
    >>> from plasma_fcs.vehicles.jsbsim_vehicle import resolve
    >>> c172 = Aircraft(resolve("c172x"))
    >>> point = c172.trim(50.0, 1000.0)
    >>> point.mode, round(point.airspeed_m_s, 3), abs(point.wdot_m_s2) < 3e-3
    ('full', 50.0, True)
    """

    def __init__(self, vehicle: JSBSimVehicle, *, dt_s: float = 0.005, verbose: bool = False):
        if not isinstance(vehicle, JSBSimVehicle):
            raise InputError(f"aircraft must be a JSBSim aircraft, got {vehicle!r}")
        self.vehicle = vehicle
        self.powered = vehicle.engines > 0
        catalogue = ap.AIRCRAFT_ALL + (ap.ENGINE_ALL if self.powered else ())
        # the aircraft's own <output> elements (c172x's JSBout172B.csv) open their files at every
        # run_ic, disabled or not, in the output path (the root by default: maybe a read-only
        # install, and never ours to write into): a folder of this object's own takes them
        self._scratch = tempfile.TemporaryDirectory(prefix="plasma-fcs-jsbsim-")
        self._open(
            vehicle=vehicle,
            catalogue=catalogue,
            dt_s=dt_s,
            root=None,
            verbose=verbose,
            initial_condition=False,
            output_path=self._scratch.name,
        )
        self._fdm.disable_output()  # loading re-enables the model's own
        manager = self._fdm.get_property_manager()
        self._piston = [
            self._nodes.setdefault(prop, node)
            for prop in (ap.PISTON_ALL if self.powered else ())
            if (node := manager.get_node(prop.name)) is not None
        ]
        self.trim_point: AircraftTrim | None = None
        #: Properties the model reads that nothing defined, created at 0 (see `_run_ic`).
        self.assumed_properties: list[str] = []

    # --- the initial condition --------------------------------------------------------------
    def _set_ic(self, airspeed_fps, altitude_ft, alpha, beta, theta, phi, p=0.0, q=0.0, r=0.0):
        """A body-axis initial condition (angles rad, rates rad/s): orientation first, then the
        body velocities, so that neither re-derives the other (FGInitialCondition)."""
        self._set(props.IC_H, altitude_ft)
        self._set(ap.IC_PSI, 0.0)
        self._set(ap.IC_THETA_RAD, theta)
        self._set(ap.IC_PHI_RAD, phi)
        self._set(ap.IC_U, airspeed_fps * math.cos(alpha) * math.cos(beta))
        self._set(ap.IC_V, airspeed_fps * math.sin(beta))
        self._set(ap.IC_W, airspeed_fps * math.sin(alpha) * math.cos(beta))
        self._set(props.IC_P, p)
        self._set(ap.IC_Q, q)
        self._set(ap.IC_R, r)

    def _run_ic(self) -> None:
        jsbsim.set_logger(self._logger)
        self._fdm.set_sim_time(0.0)
        for _ in range(MAX_ASSUMED_PROPERTIES + 1):
            try:
                ok = self._fdm.run_ic()
                break
            except jsbsim.BaseError as exc:
                missing = _MISSING_PROPERTY.search(str(exc))
                if missing is None or len(self.assumed_properties) >= MAX_ASSUMED_PROPERTIES:
                    raise JSBSimError(f"JSBSim failed to initialise: {exc}") from None
                # A property the model reads but nothing defines: FlightGear's side of the
                # aircraft (/sim/model/pushback/position-norm, /controls/...), absent when
                # JSBSim flies alone. ASSUMPTION: held at 0, as FlightGear's defaults are
                # (no pushback, switches off); the trim names every one it assumed.
                name = missing.group(1)
                self._fdm[name] = 0.0
                self.assumed_properties.append(name)
        # the model's own output files, re-opened by every run_ic (see __init__): JSBSim logs
        # a second opening of a disabled output as an error and carries on without it
        self._logger.errors[:] = [
            e
            for e in self._logger.errors
            if _OUTPUT_NOISE not in e
            and not any(f"The property {n} does not exist" in e for n in self.assumed_properties)
        ]
        if not ok:
            raise JSBSimError(self._failure("JSBSim failed to initialise"))
        self._raise_logged_errors("initialising")

    def _start_engines(self, throttle: float) -> None:
        if not self.powered:
            return
        self._set(props.THROTTLE_CMD, throttle)
        if ap.MAGNETOS in self._nodes:
            self._set(ap.MAGNETOS, 3.0)  # both
        # The engines' steady state (InitRunning) reads the propulsion inputs the FCS last wrote
        # (JSBSim #1440): let the FCS and systems run first, the state frozen, so that a model's
        # own mixture schedule (c172x's automatic mixture control) is in place; a mixture only
        # where the model leaves it at cut-off (forcing it rich against such a schedule makes
        # the engine run down from the trimmed rpm as soon as the aircraft flies).
        self._settle_controls()
        if ap.MIXTURE_CMD in self._nodes and self._get(ap.MIXTURE_CMD) <= 0.0:
            self._set(ap.MIXTURE_CMD, 1.0)
            self._settle_controls()
        self._set(ap.SET_RUNNING, -1.0)

    def _settle_controls(self, frames: int = 3) -> None:
        """Run the FCS and systems a few frames with the integration suspended (dt = 0)."""
        self._fdm.suspend_integration()
        try:
            for _ in range(frames):
                self._fdm.run()
        finally:
            self._fdm.resume_integration()
        self._fdm.set_sim_time(0.0)

    # --- the trim ---------------------------------------------------------------------------
    def trim(
        self, airspeed_m_s: float, altitude_m: float, flight_path_deg: float = 0.0
    ) -> AircraftTrim:
        """Trim at a true airspeed, altitude and flight-path angle (see the module docstring).

        Parameters
        ----------
        airspeed_m_s : float
            True airspeed, m/s, in `AIRSPEED_RANGE_M_S`.
        altitude_m : float
            Altitude above sea level, m, in `ALTITUDE_RANGE_M`.
        flight_path_deg : float
            Flight-path angle, deg, in `FLIGHT_PATH_RANGE_DEG`; an aircraft without an engine
            takes none (its glide angle is the trim's answer).

        Returns
        -------
        AircraftTrim

        Raises
        ------
        InputError
            For a value out of range, or a flight-path angle given to a glider.
        JSBSimError
            If no attempt trims: one line naming the axis and control in FGTrim's words.
        """
        airspeed = check_range("airspeed_m_s", airspeed_m_s, *AIRSPEED_RANGE_M_S)
        altitude = check_range("altitude_m", altitude_m, *ALTITUDE_RANGE_M)
        gamma_deg = check_range("flight_path_deg", flight_path_deg, *FLIGHT_PATH_RANGE_DEG)
        if not self.powered and gamma_deg != 0.0:
            self.vehicle.refuse(
                "flight_path_deg",
                "has no engine: its flight path at an airspeed is its glide angle, which the "
                "trim finds",
            )
        where = f"{self.vehicle.name} at {airspeed:g} m/s, {altitude:g} m"
        if gamma_deg:  # a climb or a descent that does not trim says which
            where += f", flight path {gamma_deg:g} deg"
        failures: list[str] = []
        attempts: list[str] = []
        if not self.powered:
            gamma_deg = self._glide_angle_deg(airspeed, altitude, where)
            plan = (((0.0, "longitudinal"),), "glide")
        else:
            plan = (_ATTEMPTS, None)
        for throttle, mode in plan[0]:
            label = f"{mode} trim" + (
                f", engines started at throttle {throttle:g}"
                if self.powered
                else f" at the glide angle {gamma_deg:.3f} deg"
            )
            attempts.append(label)
            self._initial(airspeed, altitude, gamma_deg)
            self._start_engines(throttle)
            self._logger.recent.clear()
            self._logger.errors.clear()
            trimmer = jsbsim.FGTrim(self._fdm, _MODES[mode])
            try:
                ok = trimmer.do_trim()
            except jsbsim.BaseError as exc:
                ok = False
                self._logger.recent.append(str(exc))
            # FGTrim logs "Sorry, udot doesn't appear to be trimmable" as an ERROR: the axis
            # that failed is its words, not an error of the model
            said = [
                " ".join(text.replace("Sorry, ", "").split())
                for text in self._logger.recent
                if "trimmable" in text
            ]
            self._logger.errors.clear()
            if ok:
                point = self._accept(
                    plan[1] or mode, attempts, airspeed, altitude, gamma_deg, throttle, mode
                )
                if point is not None:
                    self.trim_point = point
                    return point
                said = ["the trimmed state does not hold when re-initialised"]
            failures.append(self._named(said, mode))
        if len(set(failures)) == 1:  # the same axis every time: say it once
            said = f"{failures[0]} (tried: {'; '.join(attempts)})"
        else:
            said = "; ".join(f"{a}: {f}" for a, f in zip(attempts, failures))
        raise JSBSimError(f"trim of {where} did not converge (FGTrim): {said}")

    @staticmethod
    def _named(said: list[str], mode: str) -> str:
        if not said:
            return f"no convergence in FGTrim's iterations ({mode} trim)"
        out = []
        for text in dict.fromkeys(said):
            axis = next((a for a in _AXES if text.startswith(a)), None)
            out.append(f"{text} by the {_AXES[axis]}" if axis else text)
        return "; ".join(out)

    def _initial(self, airspeed_m_s: float, altitude_m: float, gamma_deg: float) -> None:
        """The trim's initial condition: flight path, airspeed and altitude, wings level."""
        self._set(props.IC_H, altitude_m / M_PER_FT)
        self._set(ap.IC_PSI, 0.0)
        self._set(props.IC_PHI, 0.0)
        self._set(props.IC_BETA, 0.0)
        self._set(props.IC_P, 0.0)
        self._set(ap.IC_Q, 0.0)
        self._set(ap.IC_R, 0.0)
        # the airspeed first: JSBSim sets ic/gamma-deg as a climb rate of the airspeed already
        # set (FGInitialCondition::SetClimbRateFpsIC), and the airspeed set after a zero one
        # (a fresh model's) points the velocity along the body axis: the angle given was lost
        self._set(props.IC_VT, airspeed_m_s / M_PER_FT)
        self._set(props.IC_GAMMA, gamma_deg)
        for prop in (props.PITCH_TRIM_CMD, props.ELEVATOR_CMD, ap.AILERON_CMD, props.RUDDER_CMD):
            self._set(prop, 0.0)
        self._run_ic()

    def _glide_angle_deg(self, airspeed_m_s: float, altitude_m: float, where: str) -> float:
        """The glide angle at this airspeed (`plasma_fcs.fdm.glide.glide_angle_deg`)."""
        from plasma_fcs.fdm.glide import glide_angle_deg

        return glide_angle_deg(self, airspeed_m_s, altitude_m, where)

    def _accept(
        self, mode, attempts, airspeed_m_s, altitude_m, gamma_deg, throttle, fgtrim_mode
    ) -> AircraftTrim | None:
        """The trim as a result, if the state re-initialised from it holds."""
        get = self._get
        state = dict(
            vt=get(props.AIRSPEED),
            alpha=get(props.ALPHA),
            beta=get(props.BETA),
            theta=get(props.THETA),
            phi=get(props.PHI),
        )
        gamma = get(ap.FLIGHT_PATH)
        controls = {
            "pitch_trim": get(props.PITCH_TRIM_CMD),
            "aileron": get(ap.AILERON_CMD),
            "rudder": get(props.RUDDER_CMD),
            "throttle": get(props.THROTTLE_CMD) if self.powered else 0.0,
        }
        self._trim_state = (state, controls, altitude_m)
        self._attempt = (airspeed_m_s, altitude_m, gamma_deg, throttle, fgtrim_mode)
        self._engines_at_trim = True  # FGTrim left them there
        self.start()
        udot, wdot, qdot = get(props.UDOT) * M_PER_FT, get(props.WDOT) * M_PER_FT, get(props.QDOT)
        if any(abs(x) > tol for x, tol in zip((udot, wdot, qdot), RESIDUAL_TOLERANCES)):
            return None
        return AircraftTrim(
            airspeed_m_s=get(props.AIRSPEED) * M_PER_FT,
            alpha_deg=get(props.ALPHA) * DEG_PER_RAD,
            theta_deg=get(props.THETA) * DEG_PER_RAD,
            elevator_deg=get(props.ELEVATOR) * DEG_PER_RAD,
            pitch_trim=controls["pitch_trim"],
            throttle=controls["throttle"],
            udot_m_s2=udot,
            wdot_m_s2=wdot,
            qdot_rad_s2=qdot,
            altitude_m=get(props.ALTITUDE),
            flight_path_deg=gamma * DEG_PER_RAD,
            phi_deg=get(props.PHI) * DEG_PER_RAD,
            beta_deg=get(props.BETA) * DEG_PER_RAD,
            aileron=controls["aileron"],
            rudder=controls["rudder"],
            aileron_deg=get(ap.AILERON) * DEG_PER_RAD,
            rudder_deg=get(ap.RUDDER) * DEG_PER_RAD,
            weight_N=get(ap.WEIGHT) * N_PER_LBF,
            qbar_Pa=get(props.QBAR) * PA_PER_PSF,
            mode=mode,
            attempts=tuple(attempts),
            assumed_zero=tuple(self.assumed_properties),
        )

    # --- flying from the trim ---------------------------------------------------------------
    def _require_trim(self):
        if getattr(self, "_trim_state", None) is None:
            raise JSBSimError("the aircraft has not been trimmed: call trim() first")
        return self._trim_state

    def start(self, command: float = 0.0, perturbation: dict | None = None) -> None:
        """Re-initialise at the trim, controls at their trim values, engines running, with an
        optional perturbation of the state (keys of `LINEAR_STATES`, FGLinearization's units:
        Vt ft/s, angles rad, rates rad/s). ``command`` is the plasma command of the other
        vehicles: a JSBSim aircraft carries no plasma, so only 0 is taken."""
        if command:
            self.vehicle.check_supports("plasma", "plasma command")
        state, controls, altitude_m = self._require_trim()
        d = dict.fromkeys(LINEAR_STATES, 0.0)
        d.update(perturbation or {})
        # the trimmed state with the perturbation, set now and again after a re-trim
        perturbed = (
            state["vt"] + d["Vt"],
            altitude_m / M_PER_FT,
            state["alpha"] + d["Alpha"],
            state["beta"] + d["Beta"],
            state["theta"] + d["Theta"],
            state["phi"] + d["Phi"],
            d["P"],
            d["Q"],
            d["R"],
        )
        self._set_ic(*perturbed)
        self._set(props.PITCH_TRIM_CMD, controls["pitch_trim"])
        self._set(props.ELEVATOR_CMD, 0.0)
        self._set(ap.AILERON_CMD, controls["aileron"])
        self._set(props.RUDDER_CMD, controls["rudder"])
        if self.powered:
            self._set(props.THROTTLE_CMD, controls["throttle"])
        if not self.powered and (perturbation or not self._engines_at_trim):
            # the FCS's memories (filters, integrators) from the run before: as a fresh load
            jsbsim.set_logger(self._logger)
            self._fdm.reset_to_initial_conditions(_DONT_EXECUTE_RUN_IC)
            self._set(props.PITCH_TRIM_CMD, controls["pitch_trim"])
        self._run_ic()
        if self.powered and (perturbation or not self._engines_at_trim):
            # The engines keep their state (a propeller's rpm, a turbine's spools) through
            # run_ic, and InitRunning's steady state is not FGTrim's (the c172x's propeller:
            # 2737 rpm against the trim's 2218, so that the re-initialised trim accelerates at
            # 0.7 m/s^2). The successful trim attempt is redone exactly (same initial condition,
            # same engine start, same mode: FGTrim is deterministic, so it lands on the same
            # trim, engines included), then the perturbation is applied: every run starts from
            # the same engine state.
            self._retrim()
            if perturbation:
                self._set_ic(*perturbed)
                self._run_ic()
        self._engines_at_trim = not perturbation

    #: Whether the engines and the FCS are where the trim left them (nothing flown since).
    _engines_at_trim = False

    def _retrim(self) -> None:
        airspeed, altitude, gamma_deg, throttle, mode = self._attempt
        # the models' memories first (the FCS's filters and integrators, the engines' states,
        # as a fresh load has them): FGTrim's answer depends on them (the T-38's pitch channel
        # after a kicked run: a trim 0.3 deg of alpha away)
        jsbsim.set_logger(self._logger)
        self._fdm.reset_to_initial_conditions(_DONT_EXECUTE_RUN_IC)
        self._initial(airspeed, altitude, gamma_deg)
        self._start_engines(throttle)
        try:
            ok = jsbsim.FGTrim(self._fdm, _MODES[mode]).do_trim()
        except jsbsim.BaseError:
            ok = False
        self._logger.errors.clear()
        if not ok:
            raise JSBSimError(f"the trim of {self.vehicle.name} did not repeat (FGTrim)")

    def _derivatives(self, x: dict) -> np.ndarray:
        """JSBSim's state derivatives at ``x`` (trim plus a perturbation), in FGLinearization's
        states and units, from its body-axis accelerations at run_ic and the Euler kinematics."""
        self.start(0.0, {k: x[k] for k in LINEAR_STATES})
        g = self._get
        u, v, w = g(ap.U), g(ap.V), g(ap.W)
        udot, vdot, wdot = g(props.UDOT), g(ap.VDOT), g(props.WDOT)
        p, q, r = g(props.P), g(props.Q), g(props.R)
        theta, phi = g(props.THETA), g(props.PHI)
        vt = math.sqrt(u * u + v * v + w * w)
        vt_dot = (u * udot + v * vdot + w * wdot) / vt
        alpha_dot = (u * wdot - w * udot) / (u * u + w * w)
        beta_dot = (vdot * vt - v * vt_dot) / (vt * math.sqrt(u * u + w * w))
        theta_dot = q * math.cos(phi) - r * math.sin(phi)
        phi_dot = p + math.tan(theta) * (q * math.sin(phi) + r * math.cos(phi))
        return np.array(
            [vt_dot, alpha_dot, theta_dot, g(props.QDOT), beta_dot, phi_dot, g(ap.PDOT), g(ap.RDOT)]
        )

    def jacobian(self) -> tuple[np.ndarray, list[str]]:
        """Central differences of `_derivatives` about the trim: A over `LINEAR_STATES`."""
        n = len(LINEAR_STATES)
        system = np.empty((n, n))
        zero = dict.fromkeys(LINEAR_STATES, 0.0)
        for j, name in enumerate(LINEAR_STATES):
            step = _STEPS[name]
            plus = self._derivatives(dict(zero, **{name: step}))
            minus = self._derivatives(dict(zero, **{name: -step}))
            system[:, j] = (plus - minus) / (2 * step)
        self.start()
        return system, list(LINEAR_STATES)

    def state_space(self) -> tuple[np.ndarray, list[str]]:
        """The linearisation at the trim: FGLinearization with an engine (its states include
        the engines'), the central-difference `jacobian` without one."""
        self._require_trim()
        if not self.powered:
            return self.jacobian()
        self._engines_at_trim = False  # the trim repeated before: the state FGLinearization takes
        try:
            return super().state_space()
        finally:
            # FGLinearization perturbs the engines' states and leaves them so
            self._engines_at_trim = False
            self.start()

    def n_alpha_g_per_rad(self, system: np.ndarray, names: list[str]) -> float:
        """Normal load factor per angle of attack, g/rad, from the linearisation:
        n/alpha = -V Z_alpha/V / g = -V_t A[alpha, alpha] / g (the short period's steady
        flight-path response; the Vt and theta couplings neglected, as the figures of
        MIL-F-8785C 3.2.2.1.1 take it)."""
        i = names.index("Alpha")
        return -self._require_trim()[0]["vt"] * float(system[i, i]) / _G_FT_S2

    def free_response(self, perturbation: dict, duration_s: float) -> dict[str, np.ndarray]:
        """Fly from the perturbed trim, controls held, for ``duration_s``: the deviations from
        the trim of `LINEAR_STATES` (FGLinearization's units) and the time, s."""
        state, _, _ = self._require_trim()
        n = int(round(duration_s / self.dt_s))
        self.start(0.0, perturbation)
        nodes = {
            "Vt": props.AIRSPEED,
            "Alpha": props.ALPHA,
            "Theta": props.THETA,
            "Q": props.Q,
            "Beta": props.BETA,
            "Phi": props.PHI,
            "P": props.P,
            "R": props.R,
        }
        base = {
            "Vt": state["vt"],
            "Alpha": state["alpha"],
            "Theta": state["theta"],
            "Beta": state["beta"],
            "Phi": state["phi"],
        }
        out = {k: np.empty(n + 1) for k in nodes}
        getters = [
            (out[k], self._nodes[p].get_double_value, base.get(k, 0.0)) for k, p in nodes.items()
        ]
        run = self._fdm.run
        for k in range(n + 1):
            for array, get, b in getters:
                array[k] = get() - b
            if k < n:
                run()
        # flown: the engines and the FCS's memories have left the trim's (the next start redoes it)
        self._engines_at_trim = False
        self._raise_logged_errors("running")
        out["time_s"] = np.arange(n + 1) * self.dt_s
        return out
