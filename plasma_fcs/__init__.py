"""plasma-fcs: on/off plasma-actuator roll control of a NACA 0015 wing, flown on JSBSim.

The package reproduces Wei, Niu, Chen & Huang, "Airfoil Roll Control by Bang-Bang Optimal Control
Method with Plasma Actuators" (arXiv 1204.2491) on a JSBSim roll rig and checks it against
MIL-F-8785C. Data flows one way: case -> rig (the only JSBSim code) <- law -> history -> metrics;
studies fly many cases (parallel, seeded, resumable) into result objects of DataFrames; figures
come back as `matplotlib.figure.Figure` objects (`plasma_fcs.plot.runs`, `plasma_fcs.plot.studies`);
``plasma_fcs.report.build.build_report`` writes the whole report.

Examples
--------
>>> from plasma_fcs import Case, simulate
>>> result = simulate(Case(alpha_deg=12.0, target_deg=10.0))
>>> result.history.columns[:3].tolist()
['time_s', 'phi_deg', 'p_deg_s']
>>> from plasma_fcs import MonteCarloStudy, run_study, Execution
>>> mc = run_study(MonteCarloStudy(runs=2), execution=Execution(workers=1, progress=False))
>>> mc.metrics["label"].tolist()
['nominal', 'mc', 'mc']

The flying-qualities envelope and actuator sizing return DataFrames (``.table``) and Figures
(``.figure()``):

>>> from plasma_fcs import envelope, size                       # doctest: +SKIP
>>> envelope("10:20:5", "4:12:4", dynamics="physical").table    # doctest: +SKIP
>>> size(level=1, criterion="roll_performance").table           # doctest: +SKIP

The vehicle is a value (`Vehicle`; the built-in four by name, `vehicle`), and the free-flight
ones trim and linearise:

>>> from plasma_fcs import vehicle, trim, modes, grade_modes
>>> vehicle("plasma_uav_tailless").tail
False
>>> round(trim("plasma_uav").alpha_deg, 1)
5.5
>>> grade_modes(modes("plasma_uav"), "I", "B")[0].criterion
'tau_R'
"""

import importlib

from plasma_fcs.version import VERSION as __version__

#: The package's face, imported on first use (PEP 562): ``import plasma_fcs`` and the CLI's
#: start pay for pandas, scipy and JSBSim only when a name that needs them is asked for.
_EXPORTS = {
    "InputError": "plasma_fcs.errors",
    "JSBSimError": "plasma_fcs.errors",
    "PlasmaFcsError": "plasma_fcs.errors",
    "Execution": "plasma_fcs.execution.campaign",
    "Interrupted": "plasma_fcs.execution.campaign",
    "Criterion": "plasma_fcs.grading.flying_qualities",
    "evaluate": "plasma_fcs.grading.flying_qualities",
    "StepMetrics": "plasma_fcs.grading.metrics",
    "step_metrics": "plasma_fcs.grading.metrics",
    "Modes": "plasma_fcs.grading.modes",
    "Oscillation": "plasma_fcs.grading.modes",
    "Authority": "plasma_fcs.runs.authority",
    "AuthorityModel": "plasma_fcs.runs.authority",
    "Case": "plasma_fcs.runs.case",
    "grade_modes": "plasma_fcs.runs.free_flight",
    "modes": "plasma_fcs.runs.free_flight",
    "trim": "plasma_fcs.runs.free_flight",
    "CommandSeries": "plasma_fcs.runs.series",
    "RunResult": "plasma_fcs.runs.simulate",
    "SeriesResult": "plasma_fcs.runs.simulate",
    "simulate": "plasma_fcs.runs.simulate",
    "simulate_hold": "plasma_fcs.runs.simulate",
    "simulate_series": "plasma_fcs.runs.simulate",
    "DisturbanceStudy": "plasma_fcs.studies.definitions",
    "LawComparisonStudy": "plasma_fcs.studies.definitions",
    "MonteCarloStudy": "plasma_fcs.studies.definitions",
    "SeriesStudy": "plasma_fcs.studies.definitions",
    "SweepStudy": "plasma_fcs.studies.definitions",
    "envelope": "plasma_fcs.studies.envelope",
    "StudyResult": "plasma_fcs.studies.results",
    "run_study": "plasma_fcs.studies.results",
    "write_outputs": "plasma_fcs.studies.results",
    "size": "plasma_fcs.studies.sizing_map",
    "vehicle": "plasma_fcs.vehicles.builtin",
    "Vehicle": "plasma_fcs.vehicles.vehicle",
}


def __getattr__(name: str):
    try:
        module = _EXPORTS[name]
    except KeyError:
        raise AttributeError(f"module 'plasma_fcs' has no attribute {name!r}") from None
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value  # asked once
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_EXPORTS})


__all__ = [*sorted(_EXPORTS), "__version__"]  # the public names are the lazy ones
