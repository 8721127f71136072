"""The roll rig and the free-flight UAV: the only module that talks to JSBSim.

Both vehicles are configurations of one door (`_Door`): the same logger capture, property
catalogue resolved to nodes, start and hot loop, and law interface. `Rig` is the wing on its roll
rig; `FreeFlight` is the UAV of ``aircraft/plasma_uav`` in 6-DOF flight, trimmed by JSBSim's FGTrim
and linearised by its FGLinearization.

It builds an FDM of the plasma wing from the aircraft XML, sets the case's angle of attack and
airspeed, and steps the model with a control law in the loop, one law evaluation per JSBSim
step. Properties are resolved once, through the catalogue in `properties`, to property nodes.
JSBSim's console output goes to a logger of ours: silent unless ``verbose``, and every ERROR or
FATAL record it receives while loading or initialising becomes a `JSBSimError`.

Frame ordering. ``FGFDMExec::Run`` integrates first (with the accelerations computed at the end
of the previous frame), then evaluates the systems and the aerodynamics. A command written from
Python before ``run()`` is therefore seen by the aerodynamics of that frame and moves the state
from the next frame on: the Python loop acts one step late, like a sampled controller with a
one-sample computation delay. The command for t = 0 is set before ``run_ic`` so that the first
step already carries it.
"""

from __future__ import annotations

import collections
import math
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import jsbsim
import numpy as np

from plasma_fcs import tally
from plasma_fcs.errors import InputError, JSBSimError
from plasma_fcs.fdm.history import Trace
from plasma_fcs.units import KGM2_PER_SLUGFT2, M_PER_FT, NM_PER_LBFFT, PA_PER_PSF
from plasma_fcs.vehicles import properties as props
from plasma_fcs.vehicles.actuator import PLASMA_SCALINGS
from plasma_fcs.vehicles.resources import jsbsim_root
from plasma_fcs.vehicles.retrofit_lines import to_original
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = ["Law", "PLASMA_SCALINGS", "sim_time_grid"]


#: A law as the door calls it: ``law(phi_rad, p_rad_s, target_rad) -> u`` (`plasma_fcs.laws`
#: builds them; the door needs only the call, and a ``reset()``/``fast_call`` when the law has
#: memory).
Law = Callable[[float, float, float], float]


class _CapturingLogger(jsbsim.FGLogger):
    """Collects JSBSim's log records; echoes them to stderr only when verbose."""

    def __init__(self, verbose: bool) -> None:
        super().__init__()
        self.verbose = verbose
        self.errors: list[str] = []
        self.warnings: list[str] = []
        #: The last records of any level (FGTrim reports what did not converge at INFO level).
        self.recent: collections.deque[str] = collections.deque(maxlen=40)
        self._level = jsbsim.LogLevel.INFO
        self._parts: list[str] = []

    def set_level(self, level) -> None:
        self._level = level
        self._parts = []

    def file_location(self, filename, line) -> None:
        self._parts.append(f"{filename}:{line}: ")

    def message(self, message) -> None:
        self._parts.append(message)

    def format(self, format) -> None:  # noqa: A002 - JSBSim's method name
        pass

    def flush(self) -> None:
        text = "".join(self._parts).strip()
        self._parts = []
        if not text:
            return
        self.recent.append(text)
        if self._level in (jsbsim.LogLevel.ERROR, jsbsim.LogLevel.FATAL):
            self.errors.append(text)
        elif self._level == jsbsim.LogLevel.WARN:
            self.warnings.append(text)
        if self.verbose:
            print(text, file=sys.stderr)


def sim_time_grid(n_rows: int, dt_s: float) -> np.ndarray:
    """JSBSim's own clock: t_0 = 0, t_k+1 = t_k + dt, summed in sequence as JSBSim does.

    ``k * dt`` differs from it in the last bits, which decides on which step a script event such
    as ``sim-time-sec ge 2.5`` fires; the Python path uses this grid to match it.
    """
    return np.concatenate(([0.0], np.cumsum(np.full(n_rows - 1, dt_s))))


def _check_scaling(plasma_scaling: str) -> None:
    if plasma_scaling not in PLASMA_SCALINGS:
        raise InputError(
            f"plasma_scaling must be one of {', '.join(PLASMA_SCALINGS)}, got {plasma_scaling!r}"
        )


class _Door:
    """One JSBSim FDM of one of the project's aircraft: the part both vehicles share.

    Loads the model and its initial condition, resolves the property catalogue to nodes (a name
    the model lacks fails here), routes JSBSim's console output to the capturing logger, and
    steps the closed loop (`fly`). `Rig` (the roll rig) and `FreeFlight` (the UAV) are its two
    configurations.
    """

    #: Properties recorded in `fly` beside phi, p, the roll moment and the command, with the
    #: history column and the factor that converts each to it (none on the rig).
    _recorded: tuple = ()
    #: Whether the law reads the sensors (`Rig.set_sensors`; the UAV has none).
    _sensing = False

    def _open(
        self,
        *,
        vehicle: Vehicle,
        catalogue: Sequence[props.Property],
        dt_s: float,
        root: Path | None,
        verbose: bool,
        initial_condition: bool = True,
        output_path: str | None = None,
    ) -> None:
        self._logger = _CapturingLogger(verbose)
        jsbsim.set_logger(self._logger)
        if not verbose:
            jsbsim.FGJSBBase().debug_lvl = 0  # no banner, no loading chatter
        if root is None:
            root = vehicle.root if vehicle.root is not None else jsbsim_root()
        self.root = Path(root)
        aircraft, ic_file = vehicle.model, vehicle.ic_file
        self.dt_s = dt_s
        self._fdm = jsbsim.FGFDMExec(str(self.root))
        if output_path is not None:  # before loading: the <output> files are named at load
            self._fdm.set_output_path(output_path)
        self._fdm.disable_output()
        try:
            folder = getattr(vehicle, "aircraft_dir", None)  # a JSBSim aircraft outside a root
            if folder is not None and not vehicle.in_root:
                loaded = self._fdm.load_model_with_paths(
                    aircraft,
                    str(Path(folder).parent),
                    str(self.root / "engine"),
                    str(self.root / "systems"),
                    True,
                )
            else:
                loaded = self._fdm.load_model(aircraft)
        except jsbsim.BaseError as exc:
            said = to_original(str(exc), self.root)
            raise JSBSimError(f"JSBSim could not load {aircraft!r}: {said}") from None
        if not loaded:
            raise JSBSimError(self._failure(f"JSBSim could not load {aircraft!r} from {self.root}"))
        self._raise_logged_errors("loading the model")
        self._resolve(catalogue)
        if initial_condition:
            try:
                self._fdm.load_ic(ic_file, True)
            except (jsbsim.BaseError, FileNotFoundError) as exc:
                raise JSBSimError(
                    f"JSBSim could not load the initial condition {ic_file!r}: {exc}"
                ) from None
            self._raise_logged_errors("loading the initial condition")
        self._fdm.set_dt(dt_s)

    def _resolve(self, catalogue: Sequence[props.Property]) -> None:
        """Resolve the catalogue to property nodes: a name the model lacks fails here."""
        manager = self._fdm.get_property_manager()
        self._nodes = {}
        for prop in catalogue:
            node = manager.get_node(prop.name)
            if node is None:
                raise JSBSimError(f"the model defines no property {prop.name!r} ({prop.meaning})")
            self._nodes[prop] = node

    # --- properties -----------------------------------------------------------------------
    def _get(self, prop: props.Property) -> float:
        return self._nodes[prop].get_double_value()

    def _set(self, prop: props.Property, value: float) -> None:
        self._nodes[prop].set_double_value(float(value))

    def _failure(self, headline: str) -> str:
        # a retrofitted copy's FILE:LINE named as the user's own file and line too
        details = to_original("; ".join(self._logger.errors), getattr(self, "root", None))
        return f"{headline}: {details}" if details else headline

    def _raise_logged_errors(self, stage: str) -> None:
        if self._logger.errors:
            message = self._failure(f"JSBSim reported an error while {stage}")
            self._logger.errors.clear()
            raise JSBSimError(message)

    @property
    def warnings(self) -> list[str]:
        """JSBSim WARN records received so far."""
        return list(self._logger.warnings)

    # --- model constants ------------------------------------------------------------------
    @property
    def ixx_kg_m2(self) -> float:
        """Roll moment of inertia of the model, kg m^2."""
        return self._get(props.IXX) * KGM2_PER_SLUGFT2

    @property
    def nominal_moment_Nm(self) -> float:
        """Plasma roll moment with the left bank on at nominal authority, N m (C_lp q S b g,
        g the C_mu scaling of the increment)."""
        return (
            self._get(props.CLP)
            * self._get(props.QBAR)
            * self._get(props.WING_AREA)
            * self._get(props.WING_SPAN)
            * self._get(props.INCREMENT_SCALE)
            * NM_PER_LBFFT
        )

    @property
    def increment_scale(self) -> float:
        """g, the factor on the plasma increment at this airspeed (1 at 15 m/s; 1 everywhere
        with constant scaling)."""
        return self._get(props.INCREMENT_SCALE)

    @property
    def cmu_ratio(self) -> float:
        """C_mu / C_mu(15 m/s) = qbar(15 m/s) / qbar at this airspeed."""
        return self._get(props.CMU_RATIO)

    @property
    def nominal_authority_rad_s2(self) -> float:
        """Roll acceleration of the nominal plasma moment, M / I_x, rad/s^2.

        Read from the model (law/authority-rad_sec2), the very number the XML law uses, so that
        the Python and XML laws switch at the same steps and agree to 1e-12 rad in phi.
        """
        return self._get(props.LAW_AUTHORITY)

    @property
    def qbar_Pa(self) -> float:
        """Dynamic pressure, Pa."""
        return self._get(props.QBAR) * PA_PER_PSF

    @property
    def wing_area_m2(self) -> float:
        """Wing reference area, m^2."""
        return self._get(props.WING_AREA) * M_PER_FT**2

    @property
    def span_m(self) -> float:
        """Wing span, m."""
        return self._get(props.WING_SPAN) * M_PER_FT

    @property
    def area_m2(self) -> float:
        """Wing reference area, m^2."""
        return self._get(props.WING_AREA) * M_PER_FT**2

    # --- running --------------------------------------------------------------------------
    def set_authority(
        self, scale: float = 1.0, sine_amplitude: float = 0.0, sine_freq_hz: float = 0.0
    ) -> None:
        """Set the true plasma authority: scale * (1 + amplitude sin(2 pi f t))."""
        self._set(props.AUTHORITY_SCALE, scale)
        self._set(props.SINE_AMPLITUDE, sine_amplitude)
        self._set(props.SINE_FREQ, sine_freq_hz)

    def set_sensors(
        self,
        noise_phi_rad: float = 0.0,
        noise_p_rad_s: float = 0.0,
        bits: int = 0,
        delay_steps: int = 0,
        seed: int = 0,
    ) -> None:
        """What the laws read (Systems/sensors.xml): Gaussian noise of these standard deviations,
        ``bits`` of quantisation (0: none), a delay of whole steps; JSBSim's generator is
        re-seeded with ``seed`` at every start. All zero: the true state, as before."""
        self._set(props.NOISE_PHI, noise_phi_rad)
        self._set(props.NOISE_P, noise_p_rad_s)
        self._set(props.SENSOR_BITS, bits)
        self._sensor_delay = int(delay_steps)
        self._sensor_seed = int(seed)
        self._sensing = bool(noise_phi_rad or noise_p_rad_s or bits or delay_steps)
        self._set(props.SENSORS_ON, 1.0 if self._sensing else 0.0)

    def start(self, command: float) -> None:
        """Reset to wings level at rest (t = 0) with ``command`` already applied."""
        jsbsim.set_logger(self._logger)  # the logger is per thread: reclaim it for this rig
        self._set(props.PLASMA_CMD, command)
        try:
            # run_ic does not rewind the clock after a run: without this a reused rig would start
            # its sinusoidal authority, plasma lag and XML-law sampling at the old time.
            self._fdm.set_sim_time(0.0)
            if self._sensing:  # same seed, same noise, whichever process flies the run
                self._set(props.RANDOM_SEED, self._sensor_seed)
            ok = self._fdm.run_ic()
        except jsbsim.BaseError as exc:
            raise JSBSimError(f"JSBSim failed to initialise: {exc}") from None
        if not ok:
            raise JSBSimError(self._failure("JSBSim failed to initialise"))
        self._raise_logged_errors("initialising")

    def reset(self) -> None:
        """JSBSim's full reset, then wings level at rest with the banks off.

        ``FGFDMExec::ResetToInitialConditions`` re-initialises every model, as a fresh load does:
        its first control pass runs with qbar = 0 (the model's systems must survive that pass
        with floating-point traps on, see tests/test_fp_traps.py).
        """
        jsbsim.set_logger(self._logger)
        try:
            self._fdm.reset_to_initial_conditions(0)
        except jsbsim.BaseError as exc:
            raise JSBSimError(f"JSBSim failed to reset: {exc}") from None
        self._raise_logged_errors("resetting")
        self.start(0.0)

    def hold(self, command: float, n_steps: int, initial_rate_rad_s: float = 0.0) -> Trace:
        """Fly ``n_steps`` with a constant command from wings level (open loop), at rest or
        rolling at ``initial_rate_rad_s`` (rad/s) at t = 0."""
        self._set(props.IC_P, initial_rate_rad_s)
        try:
            return self.fly(lambda phi, p, target: command, np.zeros(n_steps + 1))
        finally:
            self._set(props.IC_P, 0.0)

    def continue_hold(self, command: float, n_steps: int) -> Trace:
        """Go on ``n_steps`` more with a constant command from where the rig is (no restart).

        Returns only the new rows, at JSBSim's clock; the roll moment is not recorded (NaN)."""
        set_command = self._nodes[props.PLASMA_CMD].set_double_value
        time, phi, p = [], [], []
        for _ in range(n_steps):
            set_command(command)
            self._fdm.run()
            time.append(self._get(props.SIM_TIME))
            phi.append(self._get(props.PHI))
            p.append(self._get(props.P))
        tally.add(n_steps)
        self._raise_logged_errors("running")
        return Trace(
            time_s=np.array(time),
            phi_rad=np.array(phi),
            p_rad_s=np.array(p),
            target_rad=np.zeros(n_steps),
            u=np.full(n_steps, float(command)),
            roll_moment_Nm=np.full(n_steps, np.nan),
        )

    def fly(
        self, law: Law, targets_rad: Sequence[float], until_beyond_rad: float | None = None
    ) -> Trace:
        """Fly the law from rest, one law evaluation per JSBSim step.

        Parameters
        ----------
        law : callable
            ``law(phi_rad, p_rad_s, target_rad) -> u``, the plasma command in [-1, 1]. A law
            with a ``reset()`` method (it remembers its commands) is reset first.
        targets_rad : array_like of float
            The commanded bank angle at each step, rad; its length is the number of rows of the
            trace, ``n_steps + 1`` (at least 2).
        until_beyond_rad : float or None
            End the run early, at the first row whose bank angle is at or beyond this one (on
            its side of 0, rad): the rows up to there are exactly those of the whole run (a
            study that needs nothing after a crossing, the sweep's t63, stops there). None: fly
            every row. A run with sensors flies every row.

        Returns
        -------
        Trace
            The run's arrays, SI units.
        """
        targets = np.ascontiguousarray(targets_rad, dtype=float)
        n_rows = len(targets)
        if targets.ndim != 1 or n_rows < 2:
            raise ValueError("targets_rad must be a 1-D sequence of at least 2 values")
        if self._sensing:
            return self._fly_sensed(law, targets)
        reset = getattr(law, "reset", None)
        memory = law  # the law's own record (the adaptive law's estimates)
        if (
            reset is not None
        ):  # a law with memory (plasma_fcs.laws.compensated.CompensatedLaw) starts afresh
            reset()
            law = getattr(law, "fast_call", None) or law  # its hot-loop form, when it has one
        self.start(law(0.0, 0.0, float(targets[0])))
        get_phi = self._nodes[props.PHI].get_double_value
        get_p = self._nodes[props.P].get_double_value
        get_moment = self._nodes[props.ROLL_MOMENT].get_double_value
        set_command = self._nodes[props.PLASMA_CMD].set_double_value
        run = self._fdm.run
        phi, p, moment, command = (np.empty(n_rows) for _ in range(4))
        # The hot loop: bound methods, and memoryviews that write straight into the result
        # arrays (half the cost of list appends plus conversion; benchmarks/throughput.py).
        phi_out, p_out, moment_out, command_out = map(memoryview, (phi, p, moment, command))
        target_in = memoryview(targets)
        # the vehicle's further recorded properties (none on the rig: an empty inner loop)
        extra = np.empty((len(self._recorded), n_rows))
        recorders = tuple(
            (self._nodes[prop].get_double_value, memoryview(extra[i]))
            for i, (prop, _, _) in enumerate(self._recorded)
        )
        last = n_rows - 1
        # the early end: beyond `until_beyond_rad` on its side (never, by default)
        high, low = math.inf, -math.inf
        if until_beyond_rad is not None:
            if until_beyond_rad > 0.0:
                high = float(until_beyond_rad)
            else:
                low = float(until_beyond_rad)
        for k in range(last):
            ph = get_phi()
            pp = get_p()
            u = law(ph, pp, target_in[k])
            set_command(u)
            phi_out[k] = ph
            p_out[k] = pp
            moment_out[k] = get_moment()
            command_out[k] = u
            for get, out in recorders:
                out[k] = get()
            if ph >= high or ph <= low:
                # ended here: row k is the last, as it is in the whole run (its command included)
                last = k
                phi, p, moment, command, targets = (
                    a[: k + 1] for a in (phi, p, moment, command, targets)
                )
                extra = extra[:, : k + 1]
                n_rows = k + 1
                break
            run()
        else:
            # the final row: the state reached, and the command the law would issue there
            phi[last], p[last], moment[last] = get_phi(), get_p(), get_moment()
            command[last] = law(phi[last], p[last], targets[last])
            for get, out in recorders:
                out[last] = get()
        tally.add(last, runs=1)
        self._raise_logged_errors("running")  # start() made this rig's logger current
        estimates = getattr(memory, "estimates", None)  # the adaptive law's, one per call
        if estimates is not None:
            estimates = np.array(estimates[-n_rows:], dtype=float)  # not the call before run_ic
        return Trace(
            time_s=sim_time_grid(n_rows, self.dt_s),
            phi_rad=phi,
            p_rad_s=p,
            target_rad=targets,
            u=command,
            roll_moment_Nm=moment * NM_PER_LBFFT,
            extra={
                column: extra[i] * factor for i, (_, column, factor) in enumerate(self._recorded)
            },
            authority_estimate_rad_s2=estimates,
        )

    def state_space(self) -> tuple[np.ndarray, list[str]]:
        """JSBSim's linearisation (FGLinearization) at the start state: A and the state names.

        The states are FGLinearization's own (Vt, Alpha, Theta, Q, Beta, Phi, P, Psi, R, ...), in
        its units (ft/s, rad, rad/s). The model carries a null engine because the linearisation
        needs engine 0."""
        self.start(0.0)
        try:
            linear = jsbsim.FGLinearization(self._fdm)
            system = np.array(linear.system_matrix, dtype=float)
            names = list(linear.x_names)
        except jsbsim.BaseError as exc:
            raise JSBSimError(f"JSBSim's linearisation failed: {exc}") from None
        finally:
            # FGLinearization leaves the integration suspended (dt = 0): every later run would
            # stand still
            self._fdm.resume_integration()
            self._fdm.set_dt(self.dt_s)
            self.start(0.0)
        return system, names

    def _fly_sensed(self, law: Law, targets: np.ndarray) -> Trace:
        """`fly` with the law reading the sensors (noise, quantisation, delay) instead of the
        true state; the trace keeps both."""
        n_rows = len(targets)
        reset = getattr(law, "reset", None)
        if reset is not None:
            reset()
        # the command before run_ic sees the sensors' reading of the initial state, which needs
        # run_ic: start at rest, read them, then restart with the law's first command
        self.start(0.0)
        delay = self._sensor_delay
        sensed = [(self._get(props.PHI_SENSED), self._get(props.P_SENSED))]
        self.start(law(sensed[0][0], sensed[0][1], float(targets[0])))
        phi, p, moment, command, phi_s, p_s = (np.empty(n_rows) for _ in range(6))
        nodes = self._nodes
        get_phi, get_p = nodes[props.PHI].get_double_value, nodes[props.P].get_double_value
        get_phi_s = nodes[props.PHI_SENSED].get_double_value
        get_p_s = nodes[props.P_SENSED].get_double_value
        get_moment = nodes[props.ROLL_MOMENT].get_double_value
        set_command = nodes[props.PLASMA_CMD].set_double_value
        run = self._fdm.run
        readings: list[tuple[float, float]] = []
        for k in range(n_rows):
            readings.append((get_phi_s(), get_p_s()))
            # a delay of d steps: the reading of d steps ago (the first one before that)
            ph_s, pp_s = readings[max(0, k - delay)]
            u = law(ph_s, pp_s, targets[k])
            phi[k], p[k], moment[k], command[k] = get_phi(), get_p(), get_moment(), u
            phi_s[k], p_s[k] = ph_s, pp_s
            if k < n_rows - 1:
                set_command(u)
                run()
        tally.add(n_rows - 1, runs=1)
        self._raise_logged_errors("running")
        estimates = getattr(law, "estimates", None)
        if estimates is not None:
            estimates = np.array(estimates[-n_rows:], dtype=float)
        return Trace(
            time_s=sim_time_grid(n_rows, self.dt_s),
            phi_rad=phi,
            p_rad_s=p,
            target_rad=targets,
            u=command,
            roll_moment_Nm=moment * NM_PER_LBFFT,
            authority_estimate_rad_s2=estimates,
            phi_sensed_rad=phi_s,
            p_sensed_rad_s=p_s,
        )

    def step_bare(self, n_steps: int) -> None:
        """Step the model ``n_steps`` times with nothing in the loop (for benchmarks)."""
        run = self._fdm.run
        for _ in range(n_steps):
            run()
