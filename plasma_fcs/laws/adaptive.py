"""The adaptive law: the compensated law with an online estimate of the plasma authority (and of
the roll damping on the physical dynamics), by recursive least squares on the measured roll
acceleration against the applied command.

Identification. Over the step [t_k-1, t_k] the rate changes by exactly dt times the acceleration
JSBSim computed at the end of frame k - 1 (Euler on the rate; see `plasma_fcs.laws.compensated.compensated_law`):

    (p_k - p_k-1) / dt = a x_k-1 - d p_k-1,

with x_k-1 the plasma state of that frame (the law's own model of it, from the commands it issued
and the known lag) and d = 1 / tau the roll damping (0 on the paper dynamics). This is linear in
theta = (a, d): recursive least squares with a forgetting factor estimates it sample by sample.
The first steps of the first arc identify a (x = +-1 there); the forgetting factor lets the
estimate follow a slow variation of the authority (the paper's sinusoidal disturbance) with a
memory of dt / (1 - lambda). The estimate starts from the nominal model's values and is clipped to
a stated range, so that one bad sample cannot flip the law; samples with the plasma off carry no
information on a and leave it unchanged (their regressor is zero).
"""

from __future__ import annotations

import math

from plasma_fcs.errors import check_range
from plasma_fcs.laws.compensated import (
    LATTICE_REST_BAND_RAD,
    NEAR_LAGS,
    QUANTUM_TOLERANCE,
    CompensatedLaw,
)

__all__ = [
    "adaptive_law",
    "AdaptiveLaw",
    "AUTHORITY_BOUNDS",
    "DAMPING_BOUNDS",
    "FORGETTING",
    "INITIAL_COVARIANCE",
    "MAX_COVARIANCE",
]

#: Forgetting factor lambda: a memory of dt / (1 - lambda) = 200 steps (0.2 s at 1 ms). The
#: trade-off: a short memory follows the paper's 1 Hz disturbance but chases its 30 Hz one, a
#: long one averages the 30 Hz one out but lags the 1 Hz one. Measured overshoot at 1 Hz / 30 Hz
#: (+-20 %, alpha 12 deg, 10 deg): lambda 0.95: 0.07 / 2.5 %; 0.99: 0.05 / 0.56 %; 0.995:
#: 0.19 / 0.29 %; 0.999: 3.4 / 0.15 %. 0.995 keeps both under 0.5 %.
FORGETTING = 0.995
#: The estimates stay within these factors of the nominal values (the paper's uncertainty is
#: +-20 %; +-50 % leaves room for it and bounds what a bad sample can do).
AUTHORITY_BOUNDS = (0.5, 1.5)
DAMPING_BOUNDS = (0.5, 2.0)
#: Initial covariance, relative to the square of the nominal value: loose, so that the first
#: samples of the first arc identify the authority (the measured acceleration is exact on the
#: rig: a gain near 1 / x takes it in a few samples; the clip bounds what one sample can do).
INITIAL_COVARIANCE = 100.0
#: Cap on the covariance (relative), so that long stretches without excitation (plasma off,
#: the forgetting factor inflating it) do not make the next sample's gain unbounded.
MAX_COVARIANCE = 100.0


class AdaptiveLaw(CompensatedLaw):
    """`CompensatedLaw` whose authority (and damping) follow a recursive least-squares estimate.

    Built by `adaptive_law`. ``estimates`` holds the authority estimate each call used, rad/s^2.
    """

    def __init__(
        self,
        authority_rad_s2: float,
        dt_s: float,
        tau_s: float = math.inf,
        lag_s: float = 0.0,
        forgetting: float = FORGETTING,
        rest_band_rad: float = 0.0,
        rest_rate_rad_s: float = 0.0,
        noisy: bool = False,
    ) -> None:
        check_range("forgetting", forgetting, 0.0, 1.0, low_open=True)
        self.noisy = bool(noisy)
        self.nominal_authority_rad_s2 = float(authority_rad_s2)
        self.nominal_tau_s = float(tau_s)
        self.forgetting = float(forgetting)
        super().__init__(authority_rad_s2, dt_s, tau_s, lag_s, rest_band_rad, rest_rate_rad_s)

    def reset(self) -> None:
        a0 = self.nominal_authority_rad_s2
        d0 = 0.0 if self.nominal_tau_s == math.inf else 1.0 / self.nominal_tau_s
        self._theta = [a0, d0]
        # covariance [[paa, pad], [pad, pdd]] in absolute units
        self._paa = INITIAL_COVARIANCE * a0 * a0
        self._pdd = INITIAL_COVARIANCE * d0 * d0
        self._pad = 0.0
        self._x_prev = 0.0
        self._p_last: float | None = None
        self.estimates: list[float] = []
        if self.nominal_tau_s != math.inf and self.tau_s != self.nominal_tau_s:
            # the last run's damping estimate (`_set_damping`) is forgotten too, as the
            # authority's below: a reused law would otherwise start its next run from it
            self._set_damping(self.nominal_tau_s)
        if self.authority_rad_s2 != a0:
            self.set_authority(a0)
        # last, with the estimate's state above in place: CompensatedLaw.reset builds the
        # hot-loop form (`_hot_closure`)
        super().reset()

    def _hot_closure(self):
        """The estimate changes the law every step: the hot-loop forms exist for the lattice
        (the paper's dynamics read as they are) and the damped roll read as it is (the physical
        dynamics, free flight), this class's both; the general path does the rest (noise,
        sensors, delay, the undamped roll with a lag)."""
        if self.noisy:
            return None
        if self._fast:
            return self._lattice_closure()
        return self._damped_closure() if self._damped_fast() else None

    def _lattice_closure(self):
        """``__call__`` for the lattice law (no damping, no lag, sensors read as they are), with
        `_update`'s undamped branch, `_apply_authority` and the lattice decision inlined into one
        closure: the same arithmetic in the same order, so the same commands and estimates bit
        for bit (tests/test_fast_laws.py), at a fraction of the cost (benchmarks/throughput.py).
        A change to any of them must be made here too."""
        dt, lam, a0 = self.dt_s, self.forgetting, self.nominal_authority_rad_s2
        half_dt, inv_tau, beta = 0.5 * dt, self._inv_tau, self._beta
        paa_cap = MAX_COVARIANCE * a0 * a0
        low, high = AUTHORITY_BOUNDS[0] * a0, AUTHORITY_BOUNDS[1] * a0
        rest_band, tolerance = LATTICE_REST_BAND_RAD, QUANTUM_TOLERANCE
        append = self.estimates.append
        a, paa = self.authority_rad_s2, self._paa
        inv_adt, inv_adt2 = self._inv_adt, self._inv_adt2
        band = self._lattice_band_units
        started, p_last, p_prev, x, x_prev = False, None, 0.0, 0.0, 0.0

        def call(phi_rad: float, p_rad_s: float, target_rad: float) -> float:
            nonlocal a, paa, inv_adt, inv_adt2, band, started, p_last, p_prev, x, x_prev
            if started:
                if p_last is not None and x_prev == 0.0:
                    # _update with the plasma off over the last step: k = 0 leaves a as it is
                    # (a + 0 (y - 0) is a), only the covariance grows by 1 / lambda
                    paa = paa / lam
                    paa = paa if paa <= paa_cap else paa_cap
                elif p_last is not None:
                    # _update, undamped: one RLS step on the acceleration of the last step
                    y = (p_rad_s - p_last) / dt
                    px = paa * x_prev
                    k = px / (lam + x_prev * px)
                    a = a + k * (y - a * x_prev)
                    paa = (paa - k * px) / lam
                    # min() and max() as comparisons (the same values, without a call each)
                    paa = paa if paa <= paa_cap else paa_cap
                    a = a if a >= low else low
                    a = a if a <= high else high
                    # _apply_authority
                    adt = a * dt
                    inv_adt, inv_adt2 = 1.0 / adt, 1.0 / (adt * dt)
                    tol = tolerance * a * dt * dt
                    band = (rest_band if rest_band >= tol else tol) * inv_adt2
                p_last = p_rad_s
            x_now = x
            if started:
                psi1 = phi_rad + dt * p_rad_s - half_dt * p_prev
                p1 = p_rad_s + dt * (a * x_now - p_rad_s * inv_tau)
            else:
                psi1, p1 = phi_rad, p_rad_s
            p_prev = p_rad_s
            e_units = (psi1 - target_rad) * inv_adt2
            p_units = p1 * inv_adt
            # _lattice_units, inlined as in CompensatedLaw._fast_closure (a call per step costs
            # about 5 % of the rig's throughput, benchmarks/throughput.py)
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
                    if (moved + 0.5 * rate * (abs(rate) + 1.0)) * ua <= tolerance:
                        u = ua
                    elif (moved + 0.5 * p_units * (abs(p_units) + 1.0)) * ua <= tolerance:
                        u = 0.0
                    else:  # -ua is taken whether or not it passes (as `_lattice_units` ends)
                        u = -ua
            x = x_now + (u - x_now) * beta
            started = True
            x_prev = x_now
            append(a)  # the estimate this call used (the last one is what the law assumes now)
            return u

        return call

    def _damped_closure(self):
        """``__call__`` for the damped roll read as it is (the physical dynamics, free flight: no
        observer, no delay, no noise band), with `_update`'s damped branch, `_set_damping`,
        `_apply_authority` and `CompensatedLaw._general_decision`'s damped form (as
        `CompensatedLaw._damped_closure` inlines it) in one closure: the same arithmetic in the
        same order, so the same commands and estimates bit for bit (tests/test_fast_laws.py:
        on the engine, and every number below against the general law's, call by call).
        Of what `_apply_authority` recomputes it keeps what the damped decision reads (the
        lattice's units are unused off the lattice); what the rest test reads (tau, 1 / tau,
        the band, a dt) is recomputed at each sample, as there, the rest (c1, c2, tol, near,
        near_rate, a tau, a tau^2) by the same expressions from the same a and tau at the first
        decision after the sample that reads it (`derive`): the rig rests most of a run, and
        that saves a tenth of the law's cost there (1.04 against 1.16 us a call, replaying a
        rig run's samples without the engine, 2026-12-25).
        Like `_lattice_closure` it keeps the estimate to itself: the law's attributes stay the
        nominal ones through the run, and ``estimates`` is the record (``call.state()`` shows
        the rest, for the tests). A change to any of those methods must be made here too."""
        dt, lam, lag, beta = self.dt_s, self.forgetting, self.lag_s, self._beta
        a0, d0 = self.nominal_authority_rad_s2, 1.0 / self.nominal_tau_s
        # the bounds as `_update` forms them (the same products, so the same numbers)
        paa_cap, pdd_cap = MAX_COVARIANCE * a0 * a0, MAX_COVARIANCE * d0 * d0
        a_low, a_high = AUTHORITY_BOUNDS[0] * a0, AUTHORITY_BOUNDS[1] * a0
        d_low, d_high = DAMPING_BOUNDS[0] * d0, DAMPING_BOUNDS[1] * d0
        rest_band, tolerance, near_lags = self.rest_band_rad, QUANTUM_TOLERANCE, NEAR_LAGS
        near_time = max(lag, dt)  # as in _apply_authority
        half_dt, lagged_start = 0.5 * dt, lag > 0.0
        isfinite, log1p = math.isfinite, math.log1p
        append = self.estimates.append
        a, d = self._theta
        paa, pad, pdd = self._paa, self._pad, self._pdd
        tau, inv_tau, c1, c2 = self.tau_s, self._inv_tau, self._c1, self._c2
        band, near, near_rate, tol = self._band, self._near, self._near_rate, self._tol
        adt, at, att = a * dt, a * tau, a * tau * tau
        stale = False  # False: c1, c2, tol, near, near_rate, at and att are a's and tau's
        started, p_last, p_prev, x, x_prev = False, None, 0.0, 0.0, 0.0

        def derive() -> None:
            # the rest of what `_set_damping` and `_apply_authority` recompute (the rest test
            # reads none of it), from the a and tau of the last sample by the same expressions,
            # so the same numbers, when a decision first needs them (not at every sample: the
            # rig rests most of a run); c1 and c2 depend on tau alone, as `_set_damping` forms them
            nonlocal c1, c2, tol, near, near_rate, at, att, stale
            ratio = tau / (tau - lag)
            c1, c2 = lag * ratio, lag * lag * ratio
            tol = tolerance * a * dt * dt
            near_rate = near_lags * a * near_time
            near = near_rate * tau
            at, att = a * tau, a * tau * tau
            stale = False

        def stop_point(error: float, p: float, x: float) -> float:
            # _stop_point with damped_switching_function (reads the current a, tau, c1, c2)
            coasting = p + a * x * c1
            brake = -1.0 if coasting > 0.0 else 1.0 if coasting < 0.0 else 0.0
            dx = x - brake
            p_eq = p + a * dx * c1
            e_eq = error - a * dx * c2 + half_dt * p_eq
            sign = 1.0 if p_eq > 0 else -1.0 if p_eq < 0 else 0.0
            return e_eq + tau * p_eq - att * sign * log1p(abs(p_eq) / at)

        def call(phi_rad: float, p_rad_s: float, target_rad: float) -> float:
            nonlocal a, d, paa, pad, pdd, tau, inv_tau, band, adt, stale
            nonlocal started, p_last, p_prev, x, x_prev
            if started:
                if p_last is not None:
                    # _update, damped: one RLS step on (a, d) with the regressor (x, -p)
                    y = (p_rad_s - p_last) / dt
                    q = -p_last
                    px, pq = paa * x_prev + pad * q, pad * x_prev + pdd * q
                    denominator = lam + x_prev * px + q * pq
                    ka, kd = px / denominator, pq / denominator
                    residual = y - (a * x_prev + d * q)
                    a1, d1 = a + ka * residual, d + kd * residual
                    paa1 = (paa - ka * px) / lam
                    pad1 = (pad - ka * pq) / lam
                    pdd1 = (pdd - kd * pq) / lam
                    # max(paa1 / cap, pdd1 / cap, 1.0) as the builtin compares (later wins on >)
                    scale = paa1 / paa_cap
                    other = pdd1 / pdd_cap
                    if other > scale:
                        scale = other
                    if not scale <= 1.0:  # else max() gives 1.0, and x / 1.0 is x (NaN too)
                        paa1, pad1, pdd1 = paa1 / scale, pad1 / scale, pdd1 / scale
                    if isfinite(a1) and isfinite(d1) and paa1 * pdd1 - pad1 * pad1 > 0.0:
                        # (a degenerate sample keeps the previous estimate and covariance)
                        pad, pdd = pad1, pdd1
                        # min(max(v, low), high) and min(paa, cap) as the builtins compare
                        d = d_low if d_low > d1 else d1
                        d = d_high if d_high < d else d
                        paa = paa_cap if paa_cap < paa1 else paa1
                        a = a_low if a_low > a1 else a1
                        a = a_high if a_high < a else a
                        if d > 0.0:
                            tau1 = 1.0 / d
                            if not tau1 <= lag:  # _set_damping (its c1, c2: `derive`)
                                tau = tau1
                                inv_tau = 1.0 / tau
                        # _apply_authority, once: with _set_damping's tau when it took one
                        # (its second call overwrites everything the first set), else the old;
                        # here what the rest test reads, the rest when a decision needs it
                        rest = 0.5 * a * dt * tau
                        band = rest if rest > rest_band else rest_band
                        adt = a * dt
                        stale = True
                p_last = p_rad_s
            x_now = x
            if started:
                psi1 = phi_rad + dt * p_rad_s - half_dt * p_prev
                p1 = p_rad_s + dt * (a * x_now - p_rad_s * inv_tau)
            else:  # the command before run_ic: no pending one
                psi1, p1 = phi_rad, p_rad_s
            p_prev = p_rad_s
            error = psi1 - target_rad
            # _general_decision, damped, as in CompensatedLaw._damped_closure's decide
            x0 = x_now - x_now * beta
            p_coast = p1 + a * x0 * lag
            coast = error + tau * p_coast
            if -band <= coast <= band and -adt <= p_coast <= adt:
                u = 0.0
            else:
                if stale:  # the first decision since the sample that needs more
                    derive()
                if -near <= coast <= near and -near_rate <= p_coast <= near_rate:
                    u = 1.0 if coast < 0.0 else -1.0
                    x1 = x_now + (u - x_now) * beta
                    p2 = p1 + dt * (a * x1 - p1 * inv_tau)
                    after = error + dt * p1 + tau * (p2 + a * (x1 - x1 * beta) * lag)
                    u = u if after * u <= band else 0.0
                else:
                    s = stop_point(error, p1, x_now)
                    if s < 0.0 or (s == 0.0 and p1 < 0.0):
                        ua = 1.0
                    elif s > 0.0 or p1 > 0.0:
                        ua = -1.0
                    else:
                        ua = 0.0
                    if ua == 0.0:
                        u = 0.0
                    else:
                        moved = error + dt * p1
                        x1 = x_now + (ua - x_now) * beta
                        if stop_point(moved, p1 + dt * (a * x1 - p1 * inv_tau), x1) * ua <= tol:
                            u = ua
                        else:
                            x1 = x_now + (0.0 - x_now) * beta
                            coast_stop = stop_point(moved, p1 + dt * (a * x1 - p1 * inv_tau), x1)
                            x1 = x_now + (-ua - x_now) * beta
                            brake_stop = stop_point(moved, p1 + dt * (a * x1 - p1 * inv_tau), x1)
                            u = 0.0 if abs(coast_stop) < abs(brake_stop) else -ua
            if not started and lagged_start:
                x = 0.0  # the lagged plasma starts from off at t = 0 whatever is commanded
            else:
                x = x_now + (u - x_now) * beta
            started = True
            x_prev = x_now
            append(a)  # the estimate this call used
            return u

        def state() -> dict:
            """The closure's estimate and what it derived from it, under the names of the law's
            attributes the general path keeps them in, and the products the general path forms
            where it uses them (a dt, a tau, a tau^2): tests/test_fast_laws.py compares them
            call by call; the hot loop never calls this."""
            if stale:
                derive()
            return {
                "adt": adt,
                "at": at,
                "att": att,
                "authority_rad_s2": a,
                "_theta": [a, d],
                "_paa": paa,
                "_pad": pad,
                "_pdd": pdd,
                "tau_s": tau,
                "_inv_tau": inv_tau,
                "_c1": c1,
                "_c2": c2,
                "_band": band,
                "_near": near,
                "_near_rate": near_rate,
                "_tol": tol,
                "_p_last": p_last,
                "_p_prev": p_prev,
                "_x": x,
                "_x_prev": x_prev,
            }

        call.state = state
        return call

    def _update(self, p_rad_s: float) -> None:
        """One RLS step on the acceleration measured over the last step."""
        y = (p_rad_s - self._p_last) / self.dt_s
        # the regressor of that step: with a sensor delay of d steps, the state d steps earlier
        x = self._x_ago(self._delay) if self._delay else self._x_prev
        q = -self._p_last
        a, d = self._theta
        lam = self.forgetting
        damped = self.nominal_tau_s != math.inf
        if damped:
            paa, pad, pdd = self._paa, self._pad, self._pdd
            # gain k = P phi / (lam + phi' P phi), phi = (x, q)
            px, pq = paa * x + pad * q, pad * x + pdd * q
            denominator = lam + x * px + q * pq
            ka, kd = px / denominator, pq / denominator
            residual = y - (a * x + d * q)
            a, d = a + ka * residual, d + kd * residual
            paa, pad, pdd = (paa - ka * px) / lam, (pad - ka * pq) / lam, (pdd - kd * pq) / lam
            d0, a0 = 1.0 / self.nominal_tau_s, self.nominal_authority_rad_s2
            # cap the covariance by scaling it as a whole (it stays positive definite)
            scale = max(paa / (MAX_COVARIANCE * a0 * a0), pdd / (MAX_COVARIANCE * d0 * d0), 1.0)
            paa, pad, pdd = paa / scale, pad / scale, pdd / scale
            if not (math.isfinite(a) and math.isfinite(d) and paa * pdd - pad * pad > 0.0):
                return  # a degenerate sample: keep the previous estimate
            self._pad, self._pdd = pad, pdd
            d = min(max(d, DAMPING_BOUNDS[0] * d0), DAMPING_BOUNDS[1] * d0)
        else:
            paa = self._paa
            px = paa * x
            k = px / (lam + x * px)
            a = a + k * (y - a * x)
            paa = (paa - k * px) / lam
        a0 = self.nominal_authority_rad_s2
        self._paa = min(paa, MAX_COVARIANCE * a0 * a0)
        a = min(max(a, AUTHORITY_BOUNDS[0] * a0), AUTHORITY_BOUNDS[1] * a0)
        self._theta = [a, d]
        self._apply_authority(a)  # bounded above: no need to check it again
        if damped and d > 0.0:
            self._set_damping(1.0 / d)

    def _set_damping(self, tau_s: float) -> None:
        if tau_s <= self.lag_s:
            return
        self.tau_s = tau_s
        self._inv_tau = 1.0 / tau_s
        ratio = tau_s / (tau_s - self.lag_s)
        self._c1, self._c2 = self.lag_s * ratio, self.lag_s * self.lag_s * ratio
        self._apply_authority(self.authority_rad_s2)  # the bands depend on tau

    def __call__(self, phi_rad: float, p_rad_s: float, target_rad: float) -> float:
        if self._u is not None and not self.noisy:
            if self._p_last is not None:
                self._update(p_rad_s)
            self._p_last = p_rad_s
        x_now = self._x
        u = super().__call__(phi_rad, p_rad_s, target_rad)
        self._x_prev = x_now
        self.estimates.append(self.authority_rad_s2)
        return u


def adaptive_law(
    authority_rad_s2: float,
    dt_s: float,
    tau_s: float = math.inf,
    lag_s: float = 0.0,
    forgetting: float = FORGETTING,
    rest_band_rad: float = 0.0,
    rest_rate_rad_s: float = 0.0,
    noisy: bool = False,
) -> AdaptiveLaw:
    """The compensated law with a recursive least-squares estimate of the authority and damping.

    Parameters
    ----------
    authority_rad_s2 : float
        Nominal plasma roll acceleration a = M / I_x, rad/s^2 (> 0): the starting estimate.
    dt_s, tau_s, lag_s, rest_band_rad, rest_rate_rad_s : float
        As in `plasma_fcs.laws.compensated.compensated_law` (tau_s: the starting estimate of the damping).
    forgetting : float
        RLS forgetting factor lambda, in (0, 1].
    noisy : bool
        The law reads noisy or quantised sensors: identification is off and the law keeps the
        nominal values (a delay alone is no obstacle: the law pairs each sample with the command
        that acted then) (a rate noise of 0.2 deg/s differenced over 1 ms is a 5 rad/s^2 noise on
        the measured acceleration, 16 times the authority; see the module docstring).

    Returns
    -------
    AdaptiveLaw
        ``law(phi_rad, p_rad_s, target_rad) -> u``, with ``reset()`` and ``estimates``.

    Examples
    --------
    >>> law = adaptive_law(0.31, 0.001)
    >>> law.reset(); law(0.0, 0.0, 0.1745)
    1.0
    """
    return AdaptiveLaw(
        authority_rad_s2, dt_s, tau_s, lag_s, forgetting, rest_band_rad, rest_rate_rad_s, noisy
    )
