"""Beyond the paper: every law on the same cases (issue 9) - nominal, the Monte Carlo +-20 %, the
1 Hz and 30 Hz +-20 % sinusoids, the physical dynamics with their plasma lag, and sensor noise -
as one table and one figure. `plasma-fcs compare --scenarios` flies it; the report shows it.

Columns (worst run of each scenario, energy as the mean): overshoot, % of the command; arrival
over the true minimum time (the double integrator's T* = 2 sqrt(dphi / a) with the run's true
constant authority, the damped roll's `minimum_time_damped_s` on the physical dynamics); switches
per second and max |error| from 0.5 s after arrival to the end of the run; plasma energy, J.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

from plasma_fcs.errors import InputError
from plasma_fcs.execution.spec import RunSpec
from plasma_fcs.laws.bang_bang import LAW_NAMES
from plasma_fcs.runs.authority import Authority, AuthorityModel
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.sensors import Sensors
from plasma_fcs.studies.definitions import _check_count, run_sensors
from plasma_fcs.studies.flight import check_flight, flight, flight_field

if TYPE_CHECKING:
    import pandas as pd

__all__ = [
    "MAX_RUNS",
    "NOISE",
    "noise_sensors",
    "result_table",
    "scenario_table",
    "ScenarioComparisonStudy",
    "SCENARIOS",
    "TABLE_COLUMNS",
    "true_minimum_time_s",
]

#: Monte Carlo runs per law at most.
MAX_RUNS = 100_000
#: The scenarios, in table order.
SCENARIOS = ("nominal", "MC +-20 %", "1 Hz +-20 %", "30 Hz +-20 %", "physical, lag", "sensor noise")
#: The issue's sensor noise: 0.05 deg on phi, 0.2 deg/s on p.
NOISE = Sensors(noise_phi_deg=0.05, noise_p_deg_s=0.2)
TABLE_COLUMNS = (
    "scenario",
    "law",
    "runs",
    "overshoot_pct",
    "arrival_over_minimum",
    "switch_rate_after_arrival_hz",
    "error_after_arrival_deg",
    "plasma_energy_J",
)


def noise_sensors(seed: int, law: str) -> Sensors:
    """The sensors of ``law``'s sensor-noise run in a study seeded with ``seed``: `NOISE`, its
    noise seed drawn (`plasma_fcs.studies.definitions.run_sensors`) from (seed, MAX_RUNS + the
    law's place in `LAW_NAMES`).

    So the draw is the same at every number of Monte Carlo runs (a smaller study's sensor-noise
    runs are the full one's), the same with any subset of the laws, and one per law. The index
    lies past every Monte Carlo run's (run i < MAX_RUNS draws its authority from (seed, i)):
    numpy's `SeedSequence` mixes missing entropy words in as zeros, so (seed, i, 0), the noise
    of index i, is the very seed sequence of Monte Carlo run i's authority draw (seed, i).

    Examples
    --------
    >>> def noise_seeds(runs):
    ...     specs = ScenarioComparisonStudy(runs=runs).specs()
    ...     return [spec.case.sensors.seed for spec in specs if spec.label == "sensor noise"]
    >>> noise_seeds(3) == noise_seeds(100), len(set(noise_seeds(3)))  # one draw per law
    (True, 5)
    """
    return run_sensors(NOISE, seed, MAX_RUNS + LAW_NAMES.index(law))


@dataclass(frozen=True)
class ScenarioComparisonStudy:
    """Each law on each scenario (module docstring).

    Parameters
    ----------
    laws : tuple of str
        Laws (`plasma_fcs.laws.bang_bang.LAW_NAMES`, all five by default).
    runs : int
        Monte Carlo runs per law, in [1, 1e5] (the issue: 100).
    seed : int
        Seed of the Monte Carlo draws (run i from (seed, i)) and of the sensor noise (each law's
        its own, the same at every ``runs``: `noise_sensors`), >= 0.
    alpha_deg, target_deg, dt_s : float
        The case (the paper's nominal one by default).
    airspeed_m_s, plasma_scaling, wing : float, str, str
        The freestream and the wing, as in `Case` (every study has these).
    """

    laws: tuple[str, ...] = LAW_NAMES
    runs: int = 100
    seed: int = 0
    alpha_deg: float = flight_field("alpha_deg")
    target_deg: float = flight_field("target_deg")
    dt_s: float = flight_field("dt_s")
    airspeed_m_s: float = flight_field("airspeed_m_s")
    plasma_scaling: str = flight_field("plasma_scaling")
    wing: str = flight_field("wing")
    kind: str = field(default="scenarios", init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "laws", tuple(self.laws))
        if not self.laws or any(law not in LAW_NAMES for law in self.laws):
            raise InputError(
                f"laws must name laws among {', '.join(LAW_NAMES)}, "
                f"got {', '.join(self.laws) or 'none'}"
            )
        _check_count("runs", self.runs, 1, MAX_RUNS)
        _check_count("seed", self.seed, 0, 2**63 - 1)
        check_flight(self)

    def specs(self) -> list[RunSpec]:
        model = AuthorityModel(spread=0.2)
        specs: list[RunSpec] = []

        def add(case: Case, scenario: str, run: int = 0) -> None:
            specs.append(RunSpec(len(specs), case, scenario, run, history_stride=0))

        for law in self.laws:
            base = Case(**flight(self, law=law))
            add(base, SCENARIOS[0])
            for run in range(self.runs):
                add(replace(base, authority=model.draw(self.seed, run)), SCENARIOS[1], run)
            for scenario, freq in ((SCENARIOS[2], 1.0), (SCENARIOS[3], 30.0)):
                add(replace(base, authority=Authority(1.0, 0.2, freq)), scenario)
            add(replace(base, dynamics="physical"), SCENARIOS[4])
            add(replace(base, sensors=noise_sensors(self.seed, law)), SCENARIOS[5])
        return specs


def true_minimum_time_s(row: pd.Series, authority_rad_s2: float, tau_s: float) -> float:
    """The run's true minimum time: T* with its constant authority, or the damped roll's."""
    # here, not at the top: the study is defined (by the CLI too) without the metrics' pandas
    from plasma_fcs.grading.metrics import minimum_time_damped_s, minimum_time_s

    change = math.radians(float(row["target_deg"]))
    if row["dynamics"] == "physical":
        return minimum_time_damped_s(change, authority_rad_s2, tau_s) if tau_s > 0 else math.nan
    return minimum_time_s(change, authority_rad_s2 * float(row["authority_scale"]))


def scenario_table(metrics: pd.DataFrame, authority_rad_s2: float, tau_s: float) -> pd.DataFrame:
    """One row per (scenario, law): the worst run's figures and the mean energy.

    Parameters
    ----------
    metrics : pandas.DataFrame
        The study's per-run metrics (``runs.csv``).
    authority_rad_s2 : float
        The nominal authority at the study's alpha, rad/s^2.
    tau_s : float
        The physical model's roll-mode time constant there, s.
    """
    import pandas as pd

    frame = metrics.copy()
    frame["arrival_over_minimum"] = [
        row["arrival_time_s"] / true_minimum_time_s(row, authority_rad_s2, tau_s)
        for _, row in frame.iterrows()
    ]
    rows = []
    for (scenario, law), group in frame.groupby(["label", "law"], sort=False):
        rows.append(
            {
                "scenario": scenario,
                "law": law,
                "runs": len(group),
                "overshoot_pct": group["overshoot_pct"].max(),
                "arrival_over_minimum": group["arrival_over_minimum"].max(),
                "switch_rate_after_arrival_hz": group["switch_rate_after_arrival_hz"].max(),
                "error_after_arrival_deg": group["error_after_arrival_deg"].max(),
                "plasma_energy_J": group["plasma_energy_J"].mean(),
            }
        )
    table = pd.DataFrame(rows, columns=list(TABLE_COLUMNS))
    order = {name: i for i, name in enumerate(SCENARIOS)}
    laws = {name: i for i, name in enumerate(LAW_NAMES)}
    return table.sort_values(
        by=["scenario", "law"], key=lambda c: c.map(order if c.name == "scenario" else laws)
    ).reset_index(drop=True)


def result_table(result) -> pd.DataFrame:
    """The comparison table of a flown `ScenarioComparisonStudy` (its `StudyResult`)."""
    from plasma_fcs.runs.simulate import nominal_authority_rad_s2, physical_roll_time_constant_s

    study = result.study
    alpha = study.alpha_deg
    return scenario_table(
        result.metrics,
        nominal_authority_rad_s2(alpha, study.airspeed_m_s, study.plasma_scaling, study.wing),
        physical_roll_time_constant_s(alpha, study.airspeed_m_s, study.wing),
    )
