"""A JSBSim aircraft with plasma retrofitted, flown by the free-flight door (`FreeFlight`).

The plasma UAV trims with FGTrim's longitudinal trim and restarts every run by ``run_ic`` from
that trim. A real aircraft needs more (`plasma_fcs.fdm.aircraft` says why): its engines started,
a full trim (the c172x's propeller torque needs 1.7 deg of aileron; a longitudinal trim leaves it
rolling at 6 deg/s with the plasma off), and, at every start, its engines put back in their
trimmed state (run_ic keeps a propeller's rpm from the run before). So the door of a
`plasma_fcs.vehicles.jsbsim_vehicle.JSBSimVehicle` opens the model through an
`plasma_fcs.fdm.aircraft.Aircraft` (the robust trim with its fallbacks, and its re-trim) and
shares that FDM: `open_aircraft` at construction, `restart_aircraft` at every start. The UAV's
properties (the plasma, the laws, the autopilot holds) are resolved on the same FDM, so the rest
of the door (the law loop, turbulence, the autopilot) is the UAV's.

Repeatability: every start re-trims from the same initial condition and then sets the state and
controls of the first trim exactly, so runs repeat to round-off, not bit for bit: a piston
engine's propeller rpm (read-only in JSBSim) survives re-initialisation, and its steady state is
iterated from there (the c172x's bank after 2 s moves by about 1e-15 rad from one start to the
next).
"""

from __future__ import annotations

import math

from plasma_fcs.errors import JSBSimError
from plasma_fcs.fdm.aircraft import Aircraft
from plasma_fcs.fdm.trim import AircraftTrim
from plasma_fcs.units import M_PER_FT
from plasma_fcs.vehicles import aircraft_properties as ap
from plasma_fcs.vehicles import properties as props

__all__ = ["open_aircraft", "restart_aircraft", "trim_aircraft"]


def open_aircraft(door, vehicle, catalogue, dt_s: float, verbose: bool) -> Aircraft:
    """Open ``vehicle`` through an `Aircraft` and give its FDM to ``door`` (a `FreeFlight`):
    the FDM, its logger and its nodes, with ``catalogue``'s properties resolved on it too.

    Raises
    ------
    JSBSimError
        If the model does not load, or lacks a property of ``catalogue`` (an aircraft without
        plasma retrofitted: `plasma_fcs.vehicles.retrofit`).
    """
    craft = Aircraft(vehicle, dt_s=dt_s, verbose=verbose)
    door._logger = craft._logger
    door._fdm = craft._fdm
    door.root = craft.root
    door.dt_s = dt_s
    manager = craft._fdm.get_property_manager()
    for prop in catalogue:
        if prop in craft._nodes:
            continue
        node = manager.get_node(prop.name)
        if node is None:
            raise JSBSimError(
                f"the model {vehicle.name!r} defines no property {prop.name!r} ({prop.meaning}): "
                "a JSBSim aircraft flies free with a plasma law only with plasma retrofitted"
            )
        craft._nodes[prop] = node
    door._nodes = craft._nodes
    return craft


def _keeping(door, settings, action):
    """Run ``action`` and put the door's ``settings`` back (a re-trim re-initialises every
    model, which resets the properties a system declares to their XML values)."""
    saved = [(prop, door._get(prop)) for prop in settings]
    try:
        return action()
    finally:
        for prop, value in saved:
            door._set(prop, value)


def trim_aircraft(door, craft: Aircraft, settings) -> AircraftTrim:
    """The aircraft's trim at the door's airspeed and altitude, plasma off (`Aircraft.trim`)."""
    door._set(props.PLASMA_CMD, 0.0)
    return _keeping(door, settings, lambda: craft.trim(door.airspeed_m_s, door.altitude_m))


def restart_aircraft(door, craft: Aircraft, settings, initial_phi_deg: float) -> None:
    """Put the aircraft back at its trim before a run, engines included (the trim redone
    exactly, `Aircraft.start`), then bank it by ``initial_phi_deg`` (deg) from the trim's bank:
    the door's run_ic follows, which keeps the engines' trimmed state."""

    state, controls, altitude_m = craft._require_trim()

    def again():
        door._set(props.PLASMA_CMD, 0.0)
        # FGTrim starts from the initial condition's angle of attack, which the trim's own
        # initial condition does not set: the same one every time, so that every re-trim is the
        # same iteration and lands on the same numbers (engines included), bit for bit
        door._set(props.IC_ALPHA, math.degrees(state["alpha"]))
        craft._engines_at_trim = False  # a run has moved them since: redo the trim
        craft.start(0.0)

    _keeping(door, settings, again)
    # the state and controls of the trim as first found, not the re-trim's (which lands on it
    # to round-off): every run starts from the same numbers
    craft._set_ic(
        state["vt"],
        altitude_m / M_PER_FT,
        state["alpha"],
        state["beta"],
        state["theta"],
        state["phi"] + math.radians(initial_phi_deg),
    )
    door._set(props.PITCH_TRIM_CMD, controls["pitch_trim"])
    door._set(props.ELEVATOR_CMD, 0.0)
    door._set(ap.AILERON_CMD, controls["aileron"])
    door._set(props.RUDDER_CMD, controls["rudder"])
    if craft.powered:
        door._set(props.THROTTLE_CMD, controls["throttle"])
