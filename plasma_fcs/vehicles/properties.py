"""The JSBSim properties the project uses, each named once, with its unit and meaning.

The rig resolves every entry to a property node when it loads the model; a name that the model
does not define fails there, instead of silently creating a new property on first write.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "AIRSPEED",
    "AIRSPEED_REF",
    "ALL",
    "ALPHA",
    "ALPHA_TRIM",
    "ALTITUDE",
    "AUTHORITY_SCALE",
    "AUTOPILOT",
    "BETA",
    "CALIBRATION",
    "CLP",
    "CMU_RATIO",
    "CMU_SCALING",
    "COORDINATION",
    "DYNAMICS",
    "ELEVATOR",
    "ELEVATOR_CMD",
    "IC_ALPHA",
    "IC_BETA",
    "IC_GAMMA",
    "IC_H",
    "IC_P",
    "IC_PHI",
    "IC_THETA",
    "IC_VT",
    "INCREMENT_SCALE",
    "IXX",
    "LAW_AUTHORITY",
    "LAW_ENABLED",
    "LAW_TARGET",
    "NOISE_P",
    "NOISE_PHI",
    "P",
    "P_SENSED",
    "PHI",
    "PHI_SENSED",
    "PITCH_TRIM_CMD",
    "PLASMA_CMD",
    "PLASMA_LAG",
    "PLASMA_STATE",
    "Property",
    "PSI",
    "Q",
    "QBAR",
    "QDOT",
    "R",
    "RANDOM_SEED",
    "RIG_ALPHA",
    "RIG_ALPHA_EFFECTIVE",
    "ROLL_AXIS",
    "ROLL_MOMENT",
    "RUDDER_CMD",
    "SENSOR_BITS",
    "SENSORS_ON",
    "SIM_TIME",
    "SINE_AMPLITUDE",
    "SINE_FREQ",
    "STRIP_K",
    "THETA",
    "THETA_REF",
    "THROTTLE_CMD",
    "THROTTLE_TRIM",
    "TURB_DOWN",
    "TURB_EAST",
    "TURB_NORTH",
    "TURB_P",
    "TURB_SEED",
    "TURB_SEVERITY",
    "TURB_TYPE",
    "TURB_W20",
    "TURBULENCE_ALL",
    "UAV_ALL",
    "UDOT",
    "WDOT",
    "WIND_DOWN",
    "WIND_EAST",
    "WIND_NORTH",
    "WIND_PSI",
    "WING_AREA",
    "WING_SPAN",
]


@dataclass(frozen=True)
class Property:
    """One JSBSim property: its path, the unit of its value, what it means."""

    name: str
    unit: str
    meaning: str


# State read by the laws and recorded in histories.
PHI = Property("attitude/phi-rad", "rad", "Euler bank angle")
P = Property("velocities/p-rad_sec", "rad/s", "body-axis roll rate")
ROLL_MOMENT = Property("moments/l-aero-lbsft", "lbf ft", "aerodynamic roll moment about the CG")
SIM_TIME = Property("simulation/sim-time-sec", "s", "simulation time")

# Actuator and authority (Systems/plasma_actuator.xml).
PLASMA_CMD = Property("fcs/plasma-cmd", "-", "plasma command: -1 right bank, 0 off, +1 left bank")
PLASMA_STATE = Property("fcs/plasma-state", "-", "plasma state that makes the moment")
AUTHORITY_SCALE = Property("plasma/authority-scale", "-", "constant scale of the plasma moment")
SINE_AMPLITUDE = Property(
    "plasma/sine-amplitude", "-", "relative amplitude of the sinusoidal variation"
)
SINE_FREQ = Property("plasma/sine-freq-hz", "Hz", "frequency of the sinusoidal variation")
# C_mu scaling of the plasma increment with airspeed (plasma_wing.xml, before the axes).
CMU_SCALING = Property(
    "plasma/cmu-scaling",
    "-",
    "1: plasma increment scaled with C_mu (default); 0: constant coefficient",
)
CMU_RATIO = Property("aero/plasma/cmu-ratio", "-", "C_mu / C_mu(15 m/s) = qbar_ref / qbar")
INCREMENT_SCALE = Property(
    "aero/plasma/increment-scale",
    "-",
    "g: factor on every plasma increment (min(C_mu ratio, saturation) or 1)",
)

# Rig (Systems/roll_rig.xml) and model constants.
RIG_ALPHA = Property("rig/alpha-deg", "deg", "the case's angle of attack")
RIG_ALPHA_EFFECTIVE = Property(
    "rig/alpha-effective-deg", "deg", "angle of attack the wing tables are indexed by"
)
DYNAMICS = Property("rig/dynamics", "-", "0: the paper's dynamics, 1: physical (strip theory)")
ROLL_AXIS = Property("rig/roll-axis", "-", "0: roll about the wind axis, 1: about the body axis")
PLASMA_LAG = Property("plasma/lag-s", "s", "first-order lag of the plasma state (0: none)")
CLP = Property(
    "aero/coefficient/Clp-nominal",
    "-",
    "plasma roll-moment coefficient at the case's alpha, left bank on",
)
STRIP_K = Property("aero/plasma/strip-theory-k", "-", "strip-theory factor k in C_lp = k dC_z")
CALIBRATION = Property("aero/plasma/calibration-factor", "-", "C_lp calibration over strip theory")
QBAR = Property("aero/qbar-psf", "lbf/ft^2", "dynamic pressure")
WING_AREA = Property("metrics/Sw-sqft", "ft^2", "wing reference area")
WING_SPAN = Property("metrics/bw-ft", "ft", "wing span")
IXX = Property("inertia/ixx-slugs_ft2", "slug ft^2", "roll moment of inertia")

# The XML law (Systems/bang_bang_law.xml).
LAW_ENABLED = Property("law/enabled", "-", "1: the XML law drives the actuator; 0: Python does")
LAW_TARGET = Property("law/target-deg", "deg", "target bank angle of the XML law")
LAW_AUTHORITY = Property(
    "law/authority-rad_sec2",
    "rad/s^2",
    "nominal roll acceleration M / I_x from the model's table (both laws)",
)

# Sensors (Systems/sensors.xml).
PHI_SENSED = Property("sensors/phi-rad", "rad", "sensed bank angle (noise, quantisation)")
P_SENSED = Property("sensors/p-rad_sec", "rad/s", "sensed roll rate (noise, quantisation)")
NOISE_PHI = Property("sensors/phi-noise-rad", "rad", "standard deviation of the noise on phi")
NOISE_P = Property("sensors/p-noise-rad_sec", "rad/s", "standard deviation of the noise on p")
SENSOR_BITS = Property("sensors/bits", "-", "quantisation bits of both sensors (0: none)")
SENSORS_ON = Property("sensors/enabled", "-", "1: the sensor channel runs (a run with sensors)")
RANDOM_SEED = Property("simulation/randomseed", "-", "seed of JSBSim's random generator")

# Initial conditions (the rest comes from aircraft/plasma_wing/rig_wings_level.xml).
IC_VT = Property("ic/vt-fps", "ft/s", "initial true airspeed")
IC_ALPHA = Property("ic/alpha-deg", "deg", "initial JSBSim angle of attack (body-axis roll)")
IC_THETA = Property("ic/theta-deg", "deg", "initial pitch angle (body-axis roll: = alpha)")
IC_P = Property("ic/p-rad_sec", "rad/s", "initial roll rate (roll-damping probe)")

ALL = (
    PHI,
    P,
    ROLL_MOMENT,
    SIM_TIME,
    PLASMA_CMD,
    PLASMA_STATE,
    AUTHORITY_SCALE,
    SINE_AMPLITUDE,
    SINE_FREQ,
    CMU_SCALING,
    CMU_RATIO,
    INCREMENT_SCALE,
    RIG_ALPHA,
    RIG_ALPHA_EFFECTIVE,
    DYNAMICS,
    ROLL_AXIS,
    PLASMA_LAG,
    CLP,
    STRIP_K,
    CALIBRATION,
    QBAR,
    WING_AREA,
    WING_SPAN,
    IXX,
    LAW_ENABLED,
    LAW_TARGET,
    LAW_AUTHORITY,
    IC_VT,
    IC_ALPHA,
    IC_THETA,
    IC_P,
    PHI_SENSED,
    P_SENSED,
    NOISE_PHI,
    NOISE_P,
    SENSOR_BITS,
    SENSORS_ON,
    RANDOM_SEED,
)


# --- Free flight: the plasma UAV (aircraft/plasma_uav), the rig door's second configuration ------
THETA = Property("attitude/theta-rad", "rad", "Euler pitch angle")
PSI = Property("attitude/psi-rad", "rad", "Euler heading angle")
ALPHA = Property("aero/alpha-rad", "rad", "aerodynamic angle of attack")
BETA = Property("aero/beta-rad", "rad", "aerodynamic sideslip angle")
ALTITUDE = Property("position/h-sl-meters", "m", "altitude above sea level")
AIRSPEED = Property("velocities/vt-fps", "ft/s", "true airspeed")
Q = Property("velocities/q-rad_sec", "rad/s", "body-axis pitch rate")
R = Property("velocities/r-rad_sec", "rad/s", "body-axis yaw rate")
UDOT = Property("accelerations/udot-ft_sec2", "ft/s^2", "body-axis x acceleration")
WDOT = Property("accelerations/wdot-ft_sec2", "ft/s^2", "body-axis z acceleration")
QDOT = Property("accelerations/qdot-rad_sec2", "rad/s^2", "pitch acceleration")
ELEVATOR_CMD = Property("fcs/elevator-cmd-norm", "-", "elevator command (+ trailing edge down)")
PITCH_TRIM_CMD = Property("fcs/pitch-trim-cmd-norm", "-", "pitch trim command, moved by FGTrim")
ELEVATOR = Property("fcs/elevator-pos-rad", "rad", "elevator deflection (+ trailing edge down)")
RUDDER_CMD = Property("fcs/rudder-cmd-norm", "-", "rudder command (+ trailing edge left)")
THROTTLE_CMD = Property("fcs/throttle-cmd-norm", "-", "throttle command, moved by FGTrim")
ALPHA_TRIM = Property("uav/alpha-trim-deg", "deg", "trim angle of attack: the law's nominal C_lp")
IC_H = Property("ic/h-sl-ft", "ft", "initial altitude")
IC_PHI = Property("ic/phi-deg", "deg", "initial bank angle")
IC_BETA = Property("ic/beta-deg", "deg", "initial sideslip")
IC_GAMMA = Property("ic/gamma-deg", "deg", "initial flight-path angle")

# Free flight in turbulence (issue 13): JSBSim's MIL-F-8785C turbulence (FGWinds) and the inner
# loops of aircraft/plasma_uav/Systems/uav_autopilot.xml.
TURB_TYPE = Property("atmosphere/turb-type", "-", "turbulence model (3: MIL-STD-1797A Dryden)")
TURB_W20 = Property(
    "atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps",
    "ft/s",
    "wind speed at 20 ft, sets the low-altitude intensity",
)
TURB_SEVERITY = Property(
    "atmosphere/turbulence/milspec/severity",
    "-",
    "probability-of-exceedance index, 1..7 (0 disables turbulence)",
)
TURB_SEED = Property("atmosphere/randomseed", "-", "seed of the turbulence's own generator")
TURB_NORTH = Property("atmosphere/turb-north-fps", "ft/s", "turbulence velocity, north")
TURB_EAST = Property("atmosphere/turb-east-fps", "ft/s", "turbulence velocity, east")
TURB_DOWN = Property("atmosphere/turb-down-fps", "ft/s", "turbulence velocity, down")
TURB_P = Property("atmosphere/p-turb-rad_sec", "rad/s", "turbulence roll rate, body axes")
AUTOPILOT = Property("autopilot/enabled", "-", "pitch, airspeed (and rudder) loops on")
COORDINATION = Property("autopilot/coordination", "-", "rudder turn coordinator on")
THETA_REF = Property("autopilot/theta-ref-rad", "rad", "pitch attitude held by the elevator")
AIRSPEED_REF = Property("autopilot/airspeed-ref-fps", "ft/s", "airspeed held by the throttle")
THROTTLE_TRIM = Property("autopilot/throttle-trim-norm", "-", "throttle at trim")
WIND_NORTH = Property("atmosphere/wind-north-fps", "ft/s", "mean wind, north")
WIND_EAST = Property("atmosphere/wind-east-fps", "ft/s", "mean wind, east")
WIND_DOWN = Property("atmosphere/wind-down-fps", "ft/s", "mean wind, down")
WIND_PSI = Property("atmosphere/psiw-rad", "rad", "mean wind azimuth (turns the gust axes)")
TURBULENCE_ALL = (
    WIND_NORTH,
    WIND_EAST,
    WIND_DOWN,
    WIND_PSI,
    TURB_TYPE,
    TURB_W20,
    TURB_SEVERITY,
    TURB_SEED,
    TURB_NORTH,
    TURB_EAST,
    TURB_DOWN,
    TURB_P,
    AUTOPILOT,
    COORDINATION,
    THETA_REF,
    AIRSPEED_REF,
    THROTTLE_TRIM,
)

UAV_ALL = (
    PHI,
    P,
    ROLL_MOMENT,
    SIM_TIME,
    PLASMA_CMD,
    PLASMA_STATE,
    AUTHORITY_SCALE,
    SINE_AMPLITUDE,
    SINE_FREQ,
    CMU_SCALING,
    CMU_RATIO,
    INCREMENT_SCALE,
    PLASMA_LAG,
    QBAR,
    WING_AREA,
    WING_SPAN,
    IXX,
    LAW_ENABLED,
    LAW_TARGET,
    LAW_AUTHORITY,
    CLP,
    IC_VT,
    IC_ALPHA,
    IC_THETA,
    IC_P,
    THETA,
    PSI,
    ALPHA,
    BETA,
    ALTITUDE,
    AIRSPEED,
    Q,
    R,
    UDOT,
    WDOT,
    QDOT,
    ELEVATOR_CMD,
    PITCH_TRIM_CMD,
    ELEVATOR,
    RUDDER_CMD,
    THROTTLE_CMD,
    ALPHA_TRIM,
    IC_H,
    IC_PHI,
    IC_BETA,
    IC_GAMMA,
    *TURBULENCE_ALL,
)
