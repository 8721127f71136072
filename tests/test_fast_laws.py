"""The laws' hot-loop forms (issue 22) fly exactly as their general forms: the same commands and
the same trajectory, bit for bit, on the real JSBSim engine (the rig, and the UAV in gusts), and
the adaptive law the same estimates."""

from __future__ import annotations

import math

import numpy as np
import pytest

from plasma_fcs.laws.adaptive import AdaptiveLaw
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.gusts import GustCase, fly_gust, gust_law, vehicle_for
from plasma_fcs.runs.simulate import law_for, rig_for
from plasma_fcs.runs.turbulence import parse_turbulence


class General:
    """The law through its general ``__call__`` (no ``fast_call``: the door calls it as is)."""

    def __init__(self, law):
        self.law = law

    def reset(self):
        self.law.reset()

    def __call__(self, phi, p, target):
        return type(self.law).__call__(self.law, phi, p, target)

    @property
    def estimates(self):
        return getattr(self.law, "estimates", None)


def _targets(n_rows: int, reverse: bool) -> np.ndarray:
    targets = np.full(n_rows, math.radians(30.0))
    if reverse:
        targets[n_rows // 2 :] = math.radians(-20.0)
    return targets


def _same(a, b) -> None:
    for name in ("phi_rad", "p_rad_s", "u", "roll_moment_Nm"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    if a.authority_estimate_rad_s2 is not None:
        assert np.array_equal(a.authority_estimate_rad_s2, b.authority_estimate_rad_s2)


@pytest.mark.parametrize(
    ("make", "dynamics", "lag_s", "scale"),
    [
        ("compensated", "physical", None, 1.0),  # damped roll with the plasma lag
        ("compensated", "physical", 0.0, 1.0),  # damped roll, no lag
        ("compensated", "physical", None, 0.8),  # the true moment below the assumed one
        ("compensated", "paper", 0.0, 0.8),  # the lattice law off its lattice
        ("adaptive", "paper", 0.0, 0.8),  # the RLS finding a moment 20 % low
        ("adaptive", "paper", 0.0, 1.2),  # and 20 % high (its estimate clipped at first)
    ],
)
@pytest.mark.parametrize("reverse", [False, True])
def test_fast_forms_fly_as_the_general_ones_on_the_rig(make, dynamics, lag_s, scale, reverse):
    case = Case(law=make, dynamics=dynamics, plasma_lag_s=lag_s)
    rig = rig_for(case)
    law = law_for(case, rig)
    law.reset()
    assert law.fast_call is not None  # the hot-loop form is the one flown
    rig.set_authority(scale)
    targets = _targets(4001, reverse)
    _same(rig.fly(law, targets), rig.fly(General(law), targets))


def test_the_compensated_law_flies_the_same_in_gusts():
    case = GustCase(parse_turbulence("light"), seed=2, window_s=5.0, lead_in_s=1.0)
    fast = fly_gust(case)
    vehicle = vehicle_for(case)
    from plasma_fcs.runs import gusts

    law = gusts.gust_law(case, vehicle)
    law.reset()
    assert law.fast_call is not None
    original = gusts.gust_law
    try:
        gusts.gust_law = lambda case, vehicle: General(original(case, vehicle))
        general = fly_gust(case, vehicle)
    finally:
        gusts.gust_law = original
    for name, values in fast.columns.items():
        assert np.array_equal(values, general.columns[name], equal_nan=True), name


def _same_adaptive(fast, general) -> None:
    _same(fast, general)
    estimates = fast.authority_estimate_rad_s2
    assert np.array_equal(estimates, general.authority_estimate_rad_s2)
    # the case identifies something: the estimate moved off the nominal value
    assert np.ptp(estimates) > 1e-3 * estimates[0]


@pytest.mark.parametrize("alpha_deg", [6.0, 12.0])
@pytest.mark.parametrize(
    ("lag_s", "scale"),
    [
        (None, 0.8),  # the rig's plasma lag, the true moment 20 % below the assumed one
        (None, 1.2),  # and 20 % above (the estimate clipped at first)
        (0.0, 0.8),  # no lag
    ],
)
@pytest.mark.parametrize("reverse", [False, True])
def test_the_adaptive_law_flies_the_same_on_the_damped_roll(alpha_deg, lag_s, scale, reverse):
    """The damped closure (RLS on the authority and the damping, with `_set_damping` moving tau,
    c1, c2 and the bands) against `AdaptiveLaw.__call__`, on the rig's physical dynamics."""
    case = Case(law="adaptive", dynamics="physical", alpha_deg=alpha_deg, plasma_lag_s=lag_s)
    rig = rig_for(case)
    law = law_for(case, rig)
    law.reset()
    assert law.fast_call is not None  # the hot-loop form is the one flown
    rig.set_authority(scale)
    targets = _targets(3001, reverse)
    fast = rig.fly(law, targets)
    general = rig.fly(General(law), targets)
    assert law.tau_s != law.nominal_tau_s  # the general path moved the damping estimate
    _same_adaptive(fast, general)


@pytest.mark.parametrize("level", ["none", "light"])
def test_the_adaptive_law_flies_the_same_in_free_flight(level):
    """The damped closure on the UAV in free flight (its roll mode read by the gust runs' law),
    still air and light turbulence, the true moment 20 % below the law's model."""
    case = GustCase(parse_turbulence(level), seed=2, control="adaptive")
    targets = _targets(2501, reverse=True)
    traces = []
    for wrap in (lambda law: law, General):
        vehicle = vehicle_for(case)  # fresh for each (see vehicle_for)
        law = gust_law(case, vehicle)
        law.reset()
        assert isinstance(law, AdaptiveLaw) and law.fast_call is not None
        vehicle.set_turbulence(case.turbulence.w20_fps, case.turbulence.severity, case.seed)
        vehicle.set_autopilot(True, case.coordination)
        vehicle.set_authority(0.8)
        traces.append(vehicle.fly(wrap(law), targets))
    fast, general = traces
    _same_adaptive(fast, general)
    for name, values in fast.extra.items():
        assert np.array_equal(values, general.extra[name], equal_nan=True), name


def test_the_adaptive_law_forgets_its_damping_estimate_on_reset():
    """A run moves the damping estimate (tau and what depends on it); reset() starts the next
    run from the nominal model, as a fresh law does."""
    case = Case(law="adaptive", dynamics="physical")
    rig = rig_for(case)
    law = law_for(case, rig)
    rig.set_authority(0.8)
    rig.fly(General(law), _targets(2001, reverse=False))
    assert law.tau_s != law.nominal_tau_s
    law.reset()
    fresh = law_for(case, rig)
    names = ("tau_s", "_inv_tau", "_c1", "_c2", "authority_rad_s2", "_band", "_near", "_tol")
    assert [getattr(law, n) for n in names] == [getattr(fresh, n) for n in names]


def _replay(make, inputs) -> list:
    """Feed the same samples to the closure and to the general path of two fresh laws, and
    compare, call by call, the commands, the estimates and every number the closure keeps
    (`state()`) with the general law's attribute of that name: a change of one operation shows
    here even where it moves no command. Returns the general law's states, one per call."""
    fast, general = make(), make()
    fast.reset()
    general.reset()
    call = fast.fast_call
    assert call is not None
    states = []
    for phi, p, target in inputs:
        assert call(phi, p, target) == AdaptiveLaw.__call__(general, phi, p, target)
        state = call.state()
        a, tau = general.authority_rad_s2, general.tau_s
        # the products as `_general_decision` and `damped_switching_function` form them
        products = {"adt": a * general.dt_s, "at": a * tau, "att": a * tau * tau}
        for name, value in state.items():
            other = products[name] if name in products else getattr(general, name)
            assert value == other or (value != value and other != other), name  # NaN is NaN
        states.append(state)
    assert fast.estimates == general.estimates
    return states


def test_the_adaptive_damped_closure_keeps_the_general_paths_numbers_on_the_rig():
    """The samples of a real engine run (the rig's physical dynamics, the plasma lag, the true
    moment 20 % below the assumed one), replayed to both forms."""
    case = Case(law="adaptive", dynamics="physical")
    rig = rig_for(case)
    rig.set_authority(0.8)
    trace = rig.fly(General(law_for(case, rig)), _targets(3001, reverse=True))
    inputs = [(0.0, 0.0, trace.target_rad[0])]  # the command set before run_ic
    inputs += zip(trace.phi_rad.tolist(), trace.p_rad_s.tolist(), trace.target_rad.tolist())
    states = _replay(lambda: law_for(case, rig), inputs)
    assert len({state["tau_s"] for state in states}) > 100  # the damping estimate moved


def test_the_adaptive_damped_closure_keeps_the_general_paths_numbers_off_the_engine():
    """Samples no roll produces (random rates, and one NaN rate), replayed to a law whose lag is
    near its tau: they reach the branches a run seldom does, the degenerate sample (the NaN's
    two), both clips, and an estimate of tau at or below the lag, which `_set_damping` refuses."""
    rng = np.random.default_rng(5)
    n = 3000
    p = np.cumsum(rng.normal(0.0, 0.02, n))
    phi = np.cumsum(p) * 0.001
    p[1500] = math.nan
    inputs = [(phi_k, p_k, 0.2) for phi_k, p_k in zip(phi.tolist(), p.tolist())]  # floats
    tau, lag = 0.1, 0.07
    states = _replay(lambda: AdaptiveLaw(0.3, 0.001, tau, lag), inputs)
    d = np.array([state["_theta"][1] for state in states])
    a = np.array([state["_theta"][0] for state in states])
    assert d.max() == 2.0 / tau and d.min() == 0.5 / tau  # both damping clips
    assert a.max() == 1.5 * 0.3 and a.min() == 0.5 * 0.3  # both authority clips
    refused = [s for s in states if 1.0 / s["_theta"][1] <= lag]
    assert refused and all(s["tau_s"] > lag for s in refused)  # tau kept above the lag
    # the degenerate samples: an update due, the estimate and covariance left as they were
    kept = [
        k
        for k in range(3, n)
        if states[k]["_theta"] == states[k - 1]["_theta"]
        and states[k]["_paa"] == states[k - 1]["_paa"]
    ]
    assert {1500, 1501} <= set(kept)
