"""The compensated law: time-optimal bang-bang for the roll as JSBSim samples it."""

from __future__ import annotations

import math

from plasma_fcs.errors import InputError, check_range
from plasma_fcs.laws.bang_bang import damped_switching_function

__all__ = [
    "compensated_law",
    "CompensatedLaw",
    "LATTICE_REST_BAND_RAD",
    "NEAR_LAGS",
    "OBSERVER_GAIN",
    "QUANTUM_TOLERANCE",
    "REST_SIGMAS",
]


#: Acceptance of a candidate command, in units of the finest quantum a dt^2 of the predicted stop
#: point: a candidate whose stop point passes the target by at most half a quantum is taken
#: (the nearest point of the lattice the ternary command can reach).
QUANTUM_TOLERANCE = 0.5
#: Paper dynamics off the lattice (the true authority is not the assumed one, or varies): rest
#: while the rate is within one step's change of zero and the error within this band, rad. A
#: residual rate of up to half a quantum, a dt / 2, remains; it drifts out of +-0.005 deg in no
#: less than 0.56 s at alpha = 12 deg, so the law corrects about once a second at most.
LATTICE_REST_BAND_RAD = math.radians(0.005)
#: Damped roll: corrections whose rest point and rate are within the displacement and rate change
#: of a full command held for this many plasma lags are made by pulses and coasting
#: (see `compensated_law`).
NEAR_LAGS = 2.0
#: Observer gain under sensor noise: each sample corrects the model's prediction by 1 % of the
#: difference, a memory of about 100 steps (0.1 s at 1 ms) that cuts the noise tenfold.
OBSERVER_GAIN = 0.01
#: Width of the noise-sized rest band, in standard deviations of the observer's estimate.
REST_SIGMAS = 3.0


class CompensatedLaw:
    """The time-optimal bang-bang law for the plant as JSBSim really samples it.

    Built by `compensated_law`; see there for the derivation. Call ``reset()`` before a run (the
    rig does), then once per step as ``law(phi_rad, p_rad_s, target_rad) -> u``.
    """

    def __init__(
        self,
        authority_rad_s2: float,
        dt_s: float,
        tau_s: float = math.inf,
        lag_s: float = 0.0,
        rest_band_rad: float = 0.0,
        rest_rate_rad_s: float = 0.0,
    ) -> None:
        check_range("dt_s", dt_s, 0.0, 0.05, low_open=True)
        if not (tau_s == math.inf or (math.isfinite(tau_s) and tau_s > 0.0)):
            raise InputError(f"tau_s must be in (0, inf], got {tau_s!r}")
        check_range("lag_s", lag_s, 0.0, 1.0)
        check_range("rest_band_rad", rest_band_rad, 0.0, math.pi)
        check_range("rest_rate_rad_s", rest_rate_rad_s, 0.0, 100.0)
        if tau_s != math.inf and lag_s >= tau_s:
            raise InputError(f"lag_s must be below tau_s ({tau_s:g} s), got {lag_s!r}")
        self.dt_s, self.tau_s, self.lag_s = float(dt_s), float(tau_s), float(lag_s)
        self.rest_band_rad, self.rest_rate_rad_s = float(rest_band_rad), float(rest_rate_rad_s)
        # the lag discretised as the actuator does: x += (u - x)(1 - exp(-dt / lag))
        self._beta = 1.0 - math.exp(-dt_s / lag_s) if lag_s > 0.0 else 1.0
        self._inv_tau = 0.0 if tau_s == math.inf else 1.0 / tau_s
        # lag-equivalent state of a first-order lag L into phi'' = -phi'/tau + a x (see
        # compensated_law): p += a dx tau L / (tau - L), phi -= a dx tau L^2 / (tau - L)
        ratio = 1.0 if tau_s == math.inf else tau_s / (tau_s - lag_s)
        self._c1, self._c2 = lag_s * ratio, lag_s * lag_s * ratio
        self._lattice = tau_s == math.inf and lag_s == 0.0
        self._gain = 0.0  # no observer: the law reads the sensed state as it is
        self._delay = 0
        self.set_authority(authority_rad_s2)
        self.reset()

    def set_authority(self, authority_rad_s2: float) -> None:
        """Change the roll acceleration a = M / I_x the law assumes, rad/s^2 (> 0)."""
        check_range(
            "authority_rad_s2", authority_rad_s2, 0.0, math.inf, low_open=True, high_open=True
        )
        self._apply_authority(float(authority_rad_s2))

    def _apply_authority(self, a: float) -> None:
        """`set_authority` without the check (the adaptive law's estimate is already bounded)."""
        dt = self.dt_s
        self.authority_rad_s2 = a
        self._inv_adt, self._inv_adt2 = 1.0 / (a * dt), 1.0 / (a * dt * dt)
        self._tol = QUANTUM_TOLERANCE * a * dt * dt
        self._lattice_band_units = max(LATTICE_REST_BAND_RAD, self._tol) * self._inv_adt2
        # a single full step from rest moves the damped roll's rest point by a dt tau: half of it
        # is the finest correction, the band inside which the law rests (damped roll only)
        self._band = max(
            self.rest_band_rad, 0.5 * a * dt * self.tau_s if self.tau_s != math.inf else 0.0
        )
        # small corrections (damped roll): rest points within the displacement of a full command
        # held for NEAR_LAGS lag times (or steps, without a lag)
        # the plain lattice law: no observer, no delay, no noise band (the hot loop's fast path)
        self._fast = (
            self._lattice and not self._gain and not self._delay and self.rest_rate_rad_s == 0.0
        )
        self._near_rate = NEAR_LAGS * a * max(self.lag_s, dt)
        self._near = self._near_rate * self.tau_s if self.tau_s != math.inf else 0.0

    def reset(self) -> None:
        """Forget the previous run: the next call is the command set before ``run_ic``."""
        #: The plain lattice law as a closure, for the rig's hot loop (None when the law needs
        #: its general path): the same arithmetic as ``__call__``, a third of its cost.
        self.fast_call = self._hot_closure()
        self._u: float | None = None
        self._p_prev = 0.0
        self._x = 0.0
        self._x_last = 0.0
        self._xs: list[float] = []
        self._resting = False
        self._phi_hat: float | None = None
        self._p_hat = self._p_hat_prev = 0.0

    def enable_observer(
        self, noise_phi_rad: float, noise_p_rad_s: float, gain: float = OBSERVER_GAIN
    ) -> None:
        """Read the sensors through an observer: the law's own model of the roll (its commands,
        the AB2 attitude, the lag) predicts each sample, and the sensed values correct it with a
        fixed ``gain``. The rest band becomes REST_SIGMAS standard deviations of the bank-angle
        noise on the error, and REST_SIGMAS of the rate estimate's, sigma sqrt(g / (2 - g)) (a
        first-order filter's), on the rate, unless wider ones were given."""
        check_range("gain", gain, 0.0, 1.0, low_open=True)
        self._gain = float(gain)
        shrink = math.sqrt(gain / (2.0 - gain))
        self.rest_band_rad = max(self.rest_band_rad, REST_SIGMAS * noise_phi_rad)
        self.rest_rate_rad_s = max(self.rest_rate_rad_s, REST_SIGMAS * noise_p_rad_s * shrink)
        self.set_authority(self.authority_rad_s2)

    def _observe(self, phi_rad: float, p_rad_s: float) -> tuple[float, float]:
        if self._u is None or self._phi_hat is None:
            self._phi_hat, self._p_hat, self._p_hat_prev = phi_rad, p_rad_s, p_rad_s
            return phi_rad, p_rad_s
        dt, g = self.dt_s, self._gain
        p_hat, x_last = self._p_hat, self._x_last
        phi_pred = self._phi_hat + dt * (1.5 * p_hat - 0.5 * self._p_hat_prev)
        p_pred = p_hat + dt * (self.authority_rad_s2 * x_last - p_hat * self._inv_tau)
        self._p_hat_prev = p_hat
        self._phi_hat = phi_pred + g * (phi_rad - phi_pred)
        self._p_hat = p_pred + g * (p_rad_s - p_pred)
        return self._phi_hat, self._p_hat

    def set_delay(self, steps: int) -> None:
        """The sensors' delay, in whole steps: the law then predicts through it with the commands
        it issued meanwhile (0: none)."""
        if isinstance(steps, bool) or not isinstance(steps, int) or not 0 <= steps <= 10_000:
            raise InputError(f"delay steps must be an integer in [0, 10000], got {steps!r}")
        self._delay = steps
        self._apply_authority(self.authority_rad_s2)

    def _x_ago(self, steps: int) -> float:
        """The plasma state (the law's model) that acted ``steps`` steps before this one."""
        history = self._xs
        return history[-1 - steps] if steps < len(history) else 0.0

    def __call__(self, phi_rad: float, p_rad_s: float, target_rad: float) -> float:
        dt = self.dt_s
        x_now = self._x
        delay = self._delay
        if delay:
            self._xs.append(x_now)
            if len(self._xs) > delay + 2:
                del self._xs[0]
        if self._gain:
            self._x_last = self._x_ago(1 + delay) if delay else self._x_last
            phi_rad, p_rad_s = self._observe(phi_rad, p_rad_s)
        self._x_last = x_now
        if self._u is None:
            # the command set before run_ic acts from t = 0: no pending command to predict
            psi1, p1 = phi_rad, p_rad_s
        elif not delay:
            # the state at t_k+1, when this command starts acting: the pending one acts first
            # (Euler on the rate), and psi = phi - p_k-1 dt / 2 is JSBSim's AB2 attitude made
            # a plain Euler sum (see compensated_law)
            psi1 = phi_rad + dt * p_rad_s - 0.5 * dt * self._p_prev
            p1 = p_rad_s + dt * (self.authority_rad_s2 * x_now - p_rad_s * self._inv_tau)
        else:
            # the sample is d steps old: the same prediction, through the d commands since
            psi1, p1 = phi_rad - 0.5 * dt * self._p_prev, p_rad_s
            a, inv_tau = self.authority_rad_s2, self._inv_tau
            for steps in range(delay, -1, -1):
                psi1 += dt * p1
                p1 += dt * (a * self._x_ago(steps) - p1 * inv_tau)
        self._p_prev = p_rad_s
        error = psi1 - target_rad
        if (
            self.rest_rate_rad_s > 0.0
            and -self.rest_band_rad <= error <= self.rest_band_rad
            and (self._resting or -self.rest_rate_rad_s <= p1 <= self.rest_rate_rad_s)
        ):
            # inside the noise-sized rest band; once resting, only the error can end the rest
            # (hysteresis: the rate estimate's own noise does not)
            u = 0.0
            self._resting = True
        else:
            self._resting = False
            if self._lattice:
                u = self._lattice_decision(error, p1)
            else:
                u = self._general_decision(error, p1, x_now)
        if self._u is None and self.lag_s > 0.0:
            self._x = 0.0  # the lagged plasma starts from off at t = 0 whatever is commanded
        else:
            self._x = x_now + (u - x_now) * self._beta
        self._u = u
        return u

    def _fast_closure(self):
        """`_lattice_units` and the prediction of `__call__`, inlined into one closure for the
        rig's hot loop (a method call per step costs about a tenth of the throughput,
        benchmarks/throughput.py). A change to the lattice decision must be made in both."""
        dt, a, half_dt = self.dt_s, self.authority_rad_s2, 0.5 * self.dt_s
        inv_adt2, inv_adt, band = self._inv_adt2, self._inv_adt, self._lattice_band_units
        tol = QUANTUM_TOLERANCE
        started, p_prev, x = False, 0.0, 0.0

        def call(phi_rad: float, p_rad_s: float, target_rad: float) -> float:
            nonlocal started, p_prev, x
            if started:
                e_units = (phi_rad + dt * p_rad_s - half_dt * p_prev - target_rad) * inv_adt2
                p_units = (p_rad_s + dt * (a * x)) * inv_adt
            else:  # the command before run_ic: no pending one
                e_units = (phi_rad - target_rad) * inv_adt2
                p_units = p_rad_s * inv_adt
                started = True
            p_prev = p_rad_s
            if -1.0 < p_units < 1.0 and -band <= e_units <= band:
                u = -1.0 if p_units > 0.5 else 1.0 if p_units < -0.5 else 0.0
            else:
                s = e_units + 0.5 * p_units * (abs(p_units) + 1.0)
                if s < 0.0 or (s == 0.0 and p_units < 0.0):
                    ua = 1.0
                elif s > 0.0 or p_units > 0.0:
                    ua = -1.0
                else:
                    ua = 0.0
                if ua == 0.0:
                    u = 0.0
                else:
                    moved = e_units + p_units
                    rate = p_units + ua
                    if (moved + 0.5 * rate * (abs(rate) + 1.0)) * ua <= tol:
                        u = ua
                    elif (moved + 0.5 * p_units * (abs(p_units) + 1.0)) * ua <= tol:
                        u = 0.0
                    else:
                        u = -ua
            x = u
            return u

        return call

    def _hot_closure(self):
        """The hot-loop form of the law as it stands, or None for its general path."""
        if self._fast:
            return self._fast_closure()
        return self._damped_closure() if self._damped_fast() else None

    def _damped_fast(self) -> bool:
        """The damped roll read as it is (no observer, no delay, no noise band): the hot loop's
        other fast path (`_damped_closure`)."""
        return (
            self.tau_s != math.inf
            and not self._gain
            and not self._delay
            and self.rest_rate_rad_s == 0.0
        )

    def _damped_closure(self):
        """``__call__`` with `_general_decision` and `_stop_point` inlined into one closure, for
        the damped roll read as it is (the physical dynamics, free flight): the same arithmetic in
        the same order, so the same commands bit for bit (tests/test_compensated.py), at about
        half the cost (benchmarks/throughput.py). A change to either must be made in both."""
        dt, a, beta, inv_tau = self.dt_s, self.authority_rad_s2, self._beta, self._inv_tau
        tau, lag, c1, c2 = self.tau_s, self.lag_s, self._c1, self._c2
        band, near, near_rate, tol = self._band, self._near, self._near_rate, self._tol
        half_dt, adt, at, att = 0.5 * dt, a * dt, a * tau, a * tau * tau
        lagged_start = lag > 0.0
        log1p = math.log1p
        started, p_prev, x = False, 0.0, 0.0

        def stop_point(error: float, p: float, x: float) -> float:
            coasting = p + a * x * c1
            brake = -1.0 if coasting > 0.0 else 1.0 if coasting < 0.0 else 0.0
            dx = x - brake
            p_eq = p + a * dx * c1
            e_eq = error - a * dx * c2 + half_dt * p_eq
            sign = 1.0 if p_eq > 0 else -1.0 if p_eq < 0 else 0.0
            return e_eq + tau * p_eq - att * sign * log1p(abs(p_eq) / at)

        def decide(error: float, p: float, x_now: float) -> float:
            x0 = x_now - x_now * beta
            p_coast = p + a * x0 * lag
            coast = error + tau * p_coast
            if -band <= coast <= band and -adt <= p_coast <= adt:
                return 0.0
            if -near <= coast <= near and -near_rate <= p_coast <= near_rate:
                u = 1.0 if coast < 0.0 else -1.0
                x1 = x_now + (u - x_now) * beta
                p2 = p + dt * (a * x1 - p * inv_tau)
                after = error + dt * p + tau * (p2 + a * (x1 - x1 * beta) * lag)
                return u if after * u <= band else 0.0
            s = stop_point(error, p, x_now)
            if s < 0.0 or (s == 0.0 and p < 0.0):
                ua = 1.0
            elif s > 0.0 or p > 0.0:
                ua = -1.0
            else:
                return 0.0
            moved = error + dt * p
            x1 = x_now + (ua - x_now) * beta
            if stop_point(moved, p + dt * (a * x1 - p * inv_tau), x1) * ua <= tol:
                return ua
            x1 = x_now + (0.0 - x_now) * beta
            coast_stop = stop_point(moved, p + dt * (a * x1 - p * inv_tau), x1)
            x1 = x_now + (-ua - x_now) * beta
            brake_stop = stop_point(moved, p + dt * (a * x1 - p * inv_tau), x1)
            return 0.0 if abs(coast_stop) < abs(brake_stop) else -ua

        def call(phi_rad: float, p_rad_s: float, target_rad: float) -> float:
            nonlocal started, p_prev, x
            x_now = x
            if started:
                psi1 = phi_rad + dt * p_rad_s - half_dt * p_prev
                p1 = p_rad_s + dt * (a * x_now - p_rad_s * inv_tau)
            else:  # the command before run_ic: no pending one
                psi1, p1 = phi_rad, p_rad_s
            p_prev = p_rad_s
            u = decide(psi1 - target_rad, p1, x_now)
            if not started and lagged_start:
                x = 0.0  # the lagged plasma starts from off at t = 0 whatever is commanded
            else:
                x = x_now + (u - x_now) * beta
            started = True
            return u

        return call

    def _lattice_decision(self, error: float, p: float) -> float:
        return self._lattice_units(error * self._inv_adt2, p * self._inv_adt)

    def _lattice_units(self, e_units: float, p_units: float) -> float:
        # units: position a dt^2, rate a dt; braking straight from rate P (Euler) stops
        # P (|P| + 1) / 2 further on
        band = self._lattice_band_units
        if -1.0 < p_units < 1.0 and -band <= e_units <= band:
            # off the lattice (a true authority other than the assumed one): no step can null a
            # fractional rate; one step brings it within half a quantum, then the law rests
            # while the error is within the band instead of chattering
            if p_units > 0.5:
                return -1.0
            if p_units < -0.5:
                return 1.0
            return 0.0
        s = e_units + 0.5 * p_units * (abs(p_units) + 1.0)
        if s < 0.0 or (s == 0.0 and p_units < 0.0):
            ua = 1.0
        elif s > 0.0 or p_units > 0.0:
            ua = -1.0
        else:
            return 0.0
        moved = e_units + p_units
        for u in (ua, 0.0, -ua):
            rate = p_units + u
            if (moved + 0.5 * rate * (abs(rate) + 1.0)) * ua <= QUANTUM_TOLERANCE:
                return u
        return -ua

    def _stop_point(self, error: float, p: float, x: float) -> float:
        """Where braking from (error, p) with the plasma at x stops, rad from the target."""
        a = self.authority_rad_s2
        coasting = p + a * x * self._c1
        brake = -1.0 if coasting > 0.0 else 1.0 if coasting < 0.0 else 0.0
        dx = x - brake
        p_eq = p + a * dx * self._c1
        e_eq = error - a * dx * self._c2 + 0.5 * self.dt_s * p_eq
        if self.tau_s == math.inf:
            return e_eq + p_eq * abs(p_eq) / (2.0 * a)
        return damped_switching_function(e_eq, p_eq, a, self.tau_s)

    def _general_decision(self, error: float, p: float, x_now: float) -> float:
        a, dt, beta, inv_tau = self.authority_rad_s2, self.dt_s, self._beta, self._inv_tau
        if self.tau_s != math.inf:
            # rest: coasting (u = 0 from now on) stops within the finest correction
            # (exact for the linear model: coasting from x stops tau (p + a x L) further on)
            tau, lag = self.tau_s, self.lag_s
            x0 = x_now - x_now * beta
            p_coast = p + a * x0 * lag
            coast = error + tau * p_coast
            if -self._band <= coast <= self._band and -a * dt <= p_coast <= a * dt:
                return 0.0
            if (
                -self._near <= coast <= self._near
                and -self._near_rate <= p_coast <= self._near_rate
            ):
                # a small correction: full steps while coasting afterwards still stops short of
                # the target by more than the band, then coast (the damping brings it to rest);
                # no braking arc, whose lag tail the brake model above cannot end near rest
                u = 1.0 if coast < 0.0 else -1.0
                x1 = x_now + (u - x_now) * beta
                p2 = p + dt * (a * x1 - p * inv_tau)
                after = error + dt * p + tau * (p2 + a * (x1 - x1 * beta) * lag)
                return u if after * u <= self._band else 0.0
        s = self._stop_point(error, p, x_now)
        if s < 0.0 or (s == 0.0 and p < 0.0):
            ua = 1.0
        elif s > 0.0 or p > 0.0:
            ua = -1.0
        else:
            return 0.0
        moved = error + dt * p
        stops = []
        for u in (ua, 0.0, -ua):
            x1 = x_now + (u - x_now) * beta
            stops.append(self._stop_point(moved, p + dt * (a * x1 - p * inv_tau), x1))
        if stops[0] * ua <= self._tol:
            return ua
        # Not the lattice rule here: on the damped roll a coast does not move the stop point past
        # the target (it decays towards coasting's own), so "coast while it does not overshoot"
        # would coast for ever. The switching step takes whichever of coast and brake lands
        # nearer the switching curve.
        return 0.0 if abs(stops[1]) < abs(stops[2]) else -ua


def compensated_law(
    authority_rad_s2: float,
    dt_s: float,
    tau_s: float = math.inf,
    lag_s: float = 0.0,
    rest_band_rad: float = 0.0,
    rest_rate_rad_s: float = 0.0,
) -> CompensatedLaw:
    """The time-optimal bang-bang law for the roll as JSBSim samples it (beyond the paper).

    Derivation. In the rig's Python loop the law reads the state x_k = (phi_k, p_k) after frame k
    and writes u_k; frame k + 1 then integrates with the acceleration computed at the end of
    frame k, i.e. with the command u_k-1 (``plasma_fcs.fdm.door``, frame ordering). With the rig's
    integrators (rectangular Euler on the rate, 2nd-order Adams-Bashforth on the attitude) and
    c_k = a x_k - p_k / tau the roll acceleration of frame k (x_k the plasma state):

        p_k+1   = p_k + dt c_k,
        phi_k+1 = phi_k + dt (3 p_k - p_k-1) / 2.

    (Measured: with a random ternary command sequence the second line holds to 1e-18 rad; the
    exact double integrator would give phi_k + dt (p_k + p_k+1) / 2 instead, which differs by
    dt^2 (c_k - c_k-1) / 2 whenever the command changes, so the AB2 pair is exact only while the
    acceleration is constant.) The change of variable psi_k = phi_k - dt p_k-1 / 2 turns the
    attitude update into a plain Euler sum, psi_k+1 = psi_k + dt p_k, and psi = phi at rest.
    The command u_k first acts on the rate over [t_k+1, t_k+2]: the law predicts
    (psi_k+1, p_k+1) with the pending command, then chooses u_k.

    Paper dynamics (no damping, no lag). In units of a dt (rate, P) and a dt^2 (position, E =
    (psi - phi_T) / (a dt^2)) braking straight from rate P steps P, P - 1, ..., 1 and stops
    S(E, P) = E + P (|P| + 1) / 2 from the target: the sampled switching curve is S = 0. (Its
    continuous limit is the paper's e + p |p| / (2a); the extra P / 2 is the Euler sum.) One step
    of u from (E, P) leads to (E + P, P + u), so S changes by 0 (braking), P (coasting) or
    2P + 1 (accelerating). With u_a = -sgn S the accelerating command, the law takes the first of
    u_a, 0, -u_a whose next stop point passes the target by at most half a quantum,
    S(E + P, P + u) u_a <= 1/2. Accelerating until one more step would overshoot, then coasting
    while coasting brings the stop point nearer, then braking, lands the rest point on the lattice
    point nearest the target (|error| <= a dt^2 / 2) in the least number of steps to within the one
    or two coast steps this needs; at rest there (|E| < 1/2, P = 0) every move would overshoot, so
    the law rests (u = 0) with no further switch. When the true authority differs from the
    assumed one the state leaves the lattice and a fractional rate remains that no step can null:
    the law then brings |P| below 1/2 with one step and rests while the error is within
    `LATTICE_REST_BAND_RAD`.

    Damped roll and plasma lag (physical dynamics). The same choice, with the stop point of the
    damped roll, `damped_switching_function` (plus the Euler half-step dt p / 2), evaluated at
    the lag-equivalent state: a plasma state x relaxing towards the braking command u_b through the
    first-order lag L acts, once the lag has settled, like an instantaneous switch from
    (phi - a (x - u_b) tau L^2 / (tau - L), p + a (x - u_b) tau L / (tau - L)) (superposition on
    phi'' = -phi' / tau + a x; tau -> inf gives (phi - a dx L^2, p + a dx L)). The law keeps its
    own model of the plasma state from the commands it issued. It rests (u = 0) when coasting
    from the predicted state would stop within a dt tau / 2 of the target (half the displacement
    of a single full step, the finest correction the damped roll allows) with a rate within
    a dt (one step's change) of zero. On the damped roll a coast does not carry the stop point past
    the target, so the switching step there takes whichever of coast and brake lands nearer
    the curve.

    Sensor delay. A sample d steps old is propagated through the d commands issued since with
    the same model (``set_delay``), then predicted as above.

    Sensor noise. With ``rest_rate_rad_s`` > 0 the law also rests whenever the predicted error is
    within ``rest_band_rad`` and the predicted rate within ``rest_rate_rad_s``: a band sized from
    the noise (see `plasma_fcs.runs.sensors`), so that noise alone does not make it switch.

    Parameters
    ----------
    authority_rad_s2 : float
        Nominal plasma roll acceleration a = M / I_x, rad/s^2 (> 0).
    dt_s : float
        The law's period, the JSBSim step, s, in (0, 0.05].
    tau_s : float
        Roll-mode time constant I_x / (-L_p), s, in (0, inf] (inf: the paper dynamics).
    lag_s : float
        The plasma's first-order lag, s, in [0, 1] and below ``tau_s``.
    rest_band_rad, rest_rate_rad_s : float
        Noise-sized rest band on the error, rad, in [0, pi], and on the rate, rad/s (0: none).

    Returns
    -------
    CompensatedLaw
        ``law(phi_rad, p_rad_s, target_rad) -> u``, with ``reset()``.

    Examples
    --------
    >>> law = compensated_law(0.31, 0.001)
    >>> law.reset(); law(0.0, 0.0, 0.1745)
    1.0
    >>> law.reset(); law(0.1745, 0.0, 0.1745)   # at rest at the target
    0.0
    """
    return CompensatedLaw(authority_rad_s2, dt_s, tau_s, lag_s, rest_band_rad, rest_rate_rad_s)
