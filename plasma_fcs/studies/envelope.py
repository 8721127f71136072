"""The flying-qualities envelope: MIL-F-8785C roll criteria over an airspeed x alpha grid.

At every point the study flies, through the campaign machinery (parallel, resumable, Dask):

* the **held full command** (left bank on, from wings level at rest, for ``hold_s``), graded for
  tau_R, roll performance and roll-rate oscillation exactly as ``plasma-fcs check`` grades a
  history (`plasma_fcs.grading.flying_qualities.evaluate`); the wing is symmetric, so the right bank
  mirrors it;
* the **closed loop** (the case's law, 0 -> ``target_deg``), graded for the paper's t63.

Nothing in it is random: every run flies the nominal authority, so the result is the same for any
worker count or order (the campaign's seeding rule holds trivially).

Points are sorted into regimes before they are graded:

* ``autorotation`` - the physical dynamics' roll damping is zero or positive (past stall the lift
  slope is negative and the rolling wing drives itself): the roll mode diverges, a first-order
  roll mode and its criteria do not exist. Not graded (Level NaN, label "autorotation").
* ``stall`` - alpha at or beyond the plasma-off stall angle of the model's C_z table, roll mode
  still damped (or no damping, the paper dynamics): graded, but flagged and hatched on the maps.
* ``attached`` - everything else.

The combined Level is the worst of tau_R, roll performance and roll-rate oscillation; the paper's
t63 has only a Level 3 bound (10 s), so it enters the combination only by failing it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path

import numpy as np
import pandas as pd

from plasma_fcs.budget import check_study
from plasma_fcs.errors import InputError, check_range
from plasma_fcs.execution.campaign import Execution, run_campaign
from plasma_fcs.execution.spec import RunSpec
from plasma_fcs.grading import flying_qualities as fq
from plasma_fcs.grading import milspec
from plasma_fcs.grading.scaling import REFERENCE_SPAN_M, UNSCALED, CriteriaScaling
from plasma_fcs.runs.case import Case
from plasma_fcs.studies.definitions import parameters as study_parameters
from plasma_fcs.studies.definitions import parse_range
from plasma_fcs.studies.flight import check_flight, flight_field, rig_vehicle, settle_vehicle
from plasma_fcs.vehicles import model_data
from plasma_fcs.vehicles.resources import vehicle_of
from plasma_fcs.vehicles.vehicle import Vehicle

#: The graded criteria, in the order of the maps.
CRITERIA = ("tau_R", "roll_performance", "roll_rate_oscillation", "paper_t63")
#: Criteria with Levels 1-3 that make up the combined Level (t63 has only a Level 3 bound).
SPEC_CRITERIA = ("tau_R", "roll_performance", "roll_rate_oscillation")
#: Level code for "beyond Level 3" in the numeric level columns (NaN: not evaluated / not graded).
BEYOND_LEVEL_3 = 4.0
REGIMES = ("attached", "stall", "autorotation")
#: Held-command length, s: beyond every Level 3 roll-performance time of the tables carried (6 s,
#: Class III Category C), and 30 roll-mode time constants of the damped wing (0.2 s) for the fit.
DEFAULT_HOLD_S = 6.0
HOLD_RANGE_S = (0.5, 120.0)
#: The shortest closed loop a point flies, s: its default length is 2 T* + 1 s (a lower bound
#: for the budget, which must not fly anything to know the cost).
CLOSED_LOOP_MIN_S = 1.0
#: The default grid of ``plasma-fcs envelope`` (the issue's).
DEFAULT_AIRSPEEDS = "8:30:2"
DEFAULT_ALPHAS = "2:16:1"


def stall_alpha_deg(table: str = model_data.CZ_OFF, wing: str = "ar3") -> float:
    """The stall angle of a C_z table: the alpha of its maximum between 0 and 30 deg, deg.

    Examples
    --------
    >>> stall_alpha_deg()
    17.0
    """
    alpha, cz = model_data.table(table, wing)
    keep = (alpha >= 0.0) & (alpha <= 30.0)
    return float(alpha[keep][int(np.argmax(cz[keep]))])


@dataclass(frozen=True)
class EnvelopeStudy:
    """The envelope study: an airspeed x alpha grid, one held and one closed-loop run per point.

    Parameters
    ----------
    airspeeds_m_s, alphas_deg : tuple of float
        The grid (each value validated as `Case` validates it: 5-40 m/s, 1-30 deg).
    dynamics, law, roll_axis, plasma_lag_s, plasma_scaling, wing, aircraft : as in `Case`
        (``"cmu"``: the plasma increment scales with its momentum coefficient, the moment about
        constant with airspeed; ``wing="ar10"``: the tunnel data converted to the AR-10 wing;
        ``aircraft``: any rig vehicle, a built-in or a description's).
    flight_class, category, speed_range : str
        The MIL-F-8785C rows that apply (one Category).
    target_deg : float
        The closed-loop command whose t63 is graded, deg (the paper's 10 deg).
    hold_s : float
        Held-command length, s, in [0.5, 120].
    dt_s : float
        JSBSim step, s.
    """

    airspeeds_m_s: tuple[float, ...] = parse_range(DEFAULT_AIRSPEEDS, "--airspeeds")
    alphas_deg: tuple[float, ...] = parse_range(DEFAULT_ALPHAS, "--alphas")
    dynamics: str = flight_field("dynamics")
    law: str = flight_field("law")
    flight_class: str = "I"
    category: str = "A"
    speed_range: str | None = None
    target_deg: float = flight_field("target_deg")
    hold_s: float = DEFAULT_HOLD_S
    dt_s: float = flight_field("dt_s")
    roll_axis: str = flight_field("roll_axis")
    plasma_lag_s: float | None = flight_field("plasma_lag_s")
    plasma_scaling: str = flight_field("plasma_scaling")
    wing: str | None = None
    criteria: str = "unscaled"
    reference_span_m: float = REFERENCE_SPAN_M
    aircraft: str | Vehicle | None = None
    kind: str = field(default="envelope", init=False)

    def __post_init__(self) -> None:
        rig_vehicle(settle_vehicle(self))
        object.__setattr__(self, "airspeeds_m_s", tuple(float(x) for x in self.airspeeds_m_s))
        object.__setattr__(self, "alphas_deg", tuple(float(x) for x in self.alphas_deg))
        if not self.airspeeds_m_s or not self.alphas_deg:
            raise InputError("airspeeds_m_s and alphas_deg need at least one value each")
        check_flight(self)
        milspec.check_class(self.flight_class, self.category)
        milspec.roll_performance(self.flight_class, self.category, self.speed_range)
        check_range("hold_s", self.hold_s, *HOLD_RANGE_S)
        self.scaling()
        runs, steps = self.cost()  # before a case is made at each point
        check_study(
            steps,
            runs,
            0,
            advice="fewer airspeeds_m_s or alphas_deg, shorten hold_s, or raise dt_s",
            at_least=True,
        )
        for speed in self.airspeeds_m_s:
            for alpha in self.alphas_deg:
                self.case(speed, alpha)

    def scaling(self) -> CriteriaScaling:
        """The criteria's limits: as written, or Froude-scaled to the wing's span."""
        return CriteriaScaling(
            self.criteria, vehicle_of(self.aircraft).span_m, self.reference_span_m
        )

    def cost(self) -> tuple[int, float]:
        """Runs and a lower bound on their steps: a hold of ``hold_s`` and a closed loop of at
        least `CLOSED_LOOP_MIN_S` at every point."""
        points = len(self.airspeeds_m_s) * len(self.alphas_deg)
        return 2 * points, points * (self.hold_s + CLOSED_LOOP_MIN_S) / self.dt_s

    def case(self, airspeed_m_s: float, alpha_deg: float, **changes) -> Case:
        """The closed-loop case at one point (``changes`` override its fields)."""
        fields = dict(
            alpha_deg=alpha_deg,
            target_deg=self.target_deg,
            airspeed_m_s=airspeed_m_s,
            dt_s=self.dt_s,
            law=self.law,
            dynamics=self.dynamics,
            roll_axis=self.roll_axis,
            plasma_lag_s=self.plasma_lag_s,
            plasma_scaling=self.plasma_scaling,
            wing=self.wing,
            aircraft=self.aircraft,
        )
        fields.update(changes)
        return Case(**fields)

    def points(self) -> list[tuple[float, float]]:
        """(airspeed, alpha) of every grid point, airspeed-major."""
        return [(u, a) for u in self.airspeeds_m_s for a in self.alphas_deg]

    def specs(self) -> list[RunSpec]:
        """Run 2 i holds the left bank at point i, run 2 i + 1 flies its closed loop."""
        grade = partial(
            grade_run,
            flight_class=self.flight_class,
            category=self.category,
            speed_range=self.speed_range,
            scaling=self.scaling(),
        )
        specs = []
        for i, (speed, alpha) in enumerate(self.points()):
            specs.append(
                RunSpec(
                    2 * i,
                    self.case(speed, alpha, duration_s=self.hold_s),
                    "hold",
                    i,
                    history_stride=0,
                    hold_command=1.0,
                    evaluate=grade,
                )
            )
            specs.append(
                RunSpec(
                    2 * i + 1,
                    self.case(speed, alpha),
                    "closed",
                    i,
                    history_stride=0,
                    evaluate=grade,
                )
            )
        return specs


def level_code(criterion: fq.Criterion) -> float:
    """A criterion's Level as a number: 1, 2, 3, 4 (beyond Level 3) or NaN (not evaluated)."""
    if criterion.level is not None:
        return float(criterion.level)
    return math.nan if criterion.reason.startswith("not evaluated") else BEYOND_LEVEL_3


def _criterion_columns(criterion: fq.Criterion) -> dict:
    name = criterion.criterion
    return {
        f"{name}_value": math.nan if criterion.value is None else float(criterion.value),
        f"{name}_level": level_code(criterion),
        f"{name}_label": criterion.level_label,
        f"{name}_reason": criterion.reason,
    }


def _empty_columns(name: str) -> dict:
    return {
        f"{name}_value": math.nan,
        f"{name}_level": math.nan,
        f"{name}_label": "",
        f"{name}_reason": "",
    }


def grade_run(
    rig,
    spec: RunSpec,
    columns: dict,
    *,
    flight_class: str,
    category: str,
    speed_range: str | None,
    scaling: CriteriaScaling = UNSCALED,
) -> dict:
    """The worker's grading of one envelope run (the `RunSpec.evaluate` hook).

    The held run is graded by `flying_qualities.evaluate`, the very function behind
    ``plasma-fcs check``; the closed loop by `flying_qualities.paper_t63`. Both kinds return the
    same keys (NaN / "" where a criterion belongs to the other kind).
    """
    history = pd.DataFrame(
        {k: columns[k] for k in ("time_s", "phi_deg", "p_deg_s", "u", "target_deg")}
    )
    # read the model's numbers at the initial condition, not at the end of the run just flown:
    # qbar (and with it the C_mu factor g) drifts in the last bits as the wing rolls, and a
    # reused rig would otherwise report what its previous run left behind
    rig.start(0.0)
    out: dict = {
        "airspeed_m_s": spec.case.airspeed_m_s,
        "roll_damping_Nm_s": rig.roll_damping_Nm_s(),
        "nominal_moment_Nm": rig.nominal_moment_Nm,
        "authority_rad_s2": rig.nominal_authority_rad_s2,
        "increment_scale": rig.increment_scale,
        "steady_rate_deg_s": math.nan,
        "bank_at_hold_end_deg": math.nan,
    }
    if spec.hold_command is not None:
        # what flying_qualities.evaluate does, with the tau_R fit kept for the steady rate
        milspec.check_class(flight_class, category)
        validated = fq.validate_history(history)
        tau, fit = fq.tau_r(validated, flight_class, category, scaling=scaling)
        for c in (
            tau,
            fq.roll_performance(validated, flight_class, category, speed_range, scaling),
            fq.roll_rate_oscillation(validated, category, scaling),
        ):
            out.update(_criterion_columns(c))
        out.update(_empty_columns("paper_t63"))
        phi = fq.unwrapped_phi_deg(validated)
        out["bank_at_hold_end_deg"] = float(phi[-1] - phi[0])
        if fit is not None and not fit.unbounded:
            out["steady_rate_deg_s"] = fit.gain_deg_s
    else:
        for name in SPEC_CRITERIA:
            out.update(_empty_columns(name))
        out.update(_criterion_columns(fq.paper_t63(fq.validate_history(history), scaling)))
    return out


@dataclass(frozen=True)
class EnvelopeResult:
    """A flown envelope.

    Attributes
    ----------
    study : EnvelopeStudy
    table : pandas.DataFrame
        One row per grid point: ``airspeed_m_s, alpha_deg, regime``, for each criterion
        ``<name>_value, <name>_level`` (1, 2, 3, 4 = beyond Level 3, NaN = not evaluated or not
        graded), ``<name>_label, <name>_reason``, ``combined_level``, ``combined_label``, and the
        point's model numbers (roll damping, nominal moment, steady rate, bank reached).
    stall_alpha_deg, stall_alpha_plasma_deg : float
        Stall angles of the plasma-off and plasma-on C_z tables, deg.
    """

    study: EnvelopeStudy
    table: pd.DataFrame
    stall_alpha_deg: float
    stall_alpha_plasma_deg: float

    def level_grid(self, criterion: str) -> pd.DataFrame:
        """Levels of one criterion (or ``"combined"``) as airspeed rows x alpha columns."""
        column = "combined_level" if criterion == "combined" else f"{criterion}_level"
        if column not in self.table.columns:
            raise InputError(
                f"criterion must be one of {', '.join(CRITERIA)} or combined, got {criterion!r}"
            )
        return self.table.pivot(index="airspeed_m_s", columns="alpha_deg", values=column)

    def at(self, airspeed_m_s: float, alpha_deg: float) -> pd.Series:
        """The row of one grid point."""
        rows = self.table[
            (self.table["airspeed_m_s"] == airspeed_m_s) & (self.table["alpha_deg"] == alpha_deg)
        ]
        if rows.empty:
            raise InputError(f"({airspeed_m_s:g} m/s, {alpha_deg:g} deg) is not a grid point")
        return rows.iloc[0]

    def figure(self):
        """The Level maps (one panel per criterion and the combined Level), a Figure."""
        from plasma_fcs.plot.envelope import envelope_figure

        return envelope_figure(self)


def _label(code: float) -> str:
    if math.isnan(code):
        return "-"
    return "beyond 3" if code == BEYOND_LEVEL_3 else str(int(code))


def assemble(study: EnvelopeStudy, metrics: pd.DataFrame) -> EnvelopeResult:
    """One row per point from the campaign's per-run rows (hold row + closed-loop row)."""
    metrics = metrics.sort_values("index").reset_index(drop=True)
    hold = metrics[metrics["label"].astype(str) == "hold"].set_index("run")
    closed = metrics[metrics["label"].astype(str) == "closed"].set_index("run")
    stall_off = stall_alpha_deg(model_data.CZ_OFF, study.aircraft)
    stall_on = stall_alpha_deg(model_data.CZ_ON, study.aircraft)
    rows = []
    for i, (speed, alpha) in enumerate(study.points()):
        h, c = hold.loc[i], closed.loc[i]
        row = {"airspeed_m_s": speed, "alpha_deg": alpha}
        damping = float(h["roll_damping_Nm_s"])
        if study.dynamics == "physical" and damping >= 0.0:
            regime = "autorotation"
        elif alpha >= stall_off:
            regime = "stall"
        else:
            regime = "attached"
        row["regime"] = regime
        for name in CRITERIA:
            source = c if name == "paper_t63" else h
            for part in ("value", "level", "label", "reason"):
                row[f"{name}_{part}"] = source[f"{name}_{part}"]
            if regime == "autorotation":
                row[f"{name}_level"] = math.nan
                row[f"{name}_label"] = "autorotation"
                row[f"{name}_reason"] = (
                    "not graded: the roll mode diverges (roll damping "
                    f"{damping:+.3g} N m s/rad >= 0, the stalled wing "
                    "autorotates)"
                )
        levels = [row[f"{n}_level"] for n in SPEC_CRITERIA]
        if row["paper_t63_level"] == BEYOND_LEVEL_3:
            levels.append(BEYOND_LEVEL_3)
        graded = [v for v in levels if not math.isnan(v)]
        row["combined_level"] = max(graded) if graded else math.nan
        row["combined_label"] = (
            "autorotation" if regime == "autorotation" else _label(row["combined_level"])
        )
        row.update(
            {
                "roll_damping_Nm_s": damping,
                "nominal_moment_Nm": float(h["nominal_moment_Nm"]),
                "authority_rad_s2": float(h["authority_rad_s2"]),
                "increment_scale": float(h["increment_scale"]),
                "steady_rate_deg_s": float(h["steady_rate_deg_s"]),
                "bank_at_hold_end_deg": float(h["bank_at_hold_end_deg"]),
                "closed_loop_arrival_s": float(c["arrival_time_s"]),
                "closed_loop_overshoot_pct": float(c["overshoot_pct"]),
            }
        )
        rows.append(row)
    table = pd.DataFrame(rows)
    return EnvelopeResult(study, table, stall_off, stall_on)


def run_envelope(
    study: EnvelopeStudy, out_dir: Path, execution: Execution = Execution()
) -> EnvelopeResult:
    """Fly the envelope (the missing runs, on resume) through the campaign; return its result."""
    tables = run_campaign(out_dir, study.kind, study_parameters(study), study.specs(), execution)
    return assemble(study, tables["metrics"])


def write_envelope(result: EnvelopeResult, out_dir: Path) -> dict:
    """Write ``envelope.csv``, ``envelope.png`` and ``summary.json`` (each whole or not at all);
    return the summary."""
    import json

    from plasma_fcs.outputs import OutputFiles
    from plasma_fcs.studies.results import json_records

    out_dir = Path(out_dir)
    targets = {name: out_dir / name for name in ("envelope.csv", "envelope.png", "summary.json")}
    summary = summary_of(result)
    with OutputFiles(targets) as files:
        result.table.to_csv(files.temporary("envelope.csv"), index=False)
        result.figure().savefig(files.temporary("envelope.png"), format="png", dpi=110)
        files.temporary("summary.json").write_text(
            json.dumps(
                {
                    **summary,
                    "points": json_records(
                        result.table.drop(columns=[f"{n}_reason" for n in CRITERIA])
                    ),
                },
                indent=2,
                allow_nan=False,
            )
            + "\n"
        )
        files.commit()
    return summary


def summary_of(result: EnvelopeResult) -> dict:
    """Counts of grid points per combined Level and regime, and the study's definition."""
    table = result.table
    study = result.study
    counts = {
        label: int((table["combined_label"] == label).sum())
        for label in ("1", "2", "3", "beyond 3", "-", "autorotation")
    }
    per_criterion = {
        name: {
            label: int((table[f"{name}_label"] == label).sum())
            for label in sorted(set(table[f"{name}_label"]))
        }
        for name in CRITERIA
    }
    return {
        "kind": "envelope",
        "dynamics": study.dynamics,
        "law": study.law,
        "plasma_scaling": study.plasma_scaling,
        "wing": study.wing,
        "class": study.flight_class,
        "category": study.category,
        "scaling": study.scaling().to_dict(),
        "airspeeds_m_s": list(study.airspeeds_m_s),
        "alphas_deg": list(study.alphas_deg),
        "points": len(table),
        "stall_alpha_deg": result.stall_alpha_deg,
        "stall_alpha_plasma_deg": result.stall_alpha_plasma_deg,
        "combined_levels": counts,
        "levels": per_criterion,
        "regimes": {r: int((table["regime"] == r).sum()) for r in REGIMES},
    }


def envelope(
    airspeeds_m_s=parse_range(DEFAULT_AIRSPEEDS, "airspeeds"),
    alphas_deg=parse_range(DEFAULT_ALPHAS, "alphas"),
    *,
    dynamics: str = "paper",
    law: str = "paper",
    flight_class: str = "I",
    category: str = "A",
    speed_range: str | None = None,
    hold_s: float = DEFAULT_HOLD_S,
    plasma_scaling: str = "cmu",
    wing: str | None = None,
    criteria: str = "unscaled",
    reference_span_m: float = REFERENCE_SPAN_M,
    aircraft: str | Vehicle | None = None,
    out_dir: Path | None = None,
    execution: Execution | None = None,
) -> EnvelopeResult:
    """Fly and grade the flying-qualities envelope; the Python face of ``plasma-fcs envelope``.

    Parameters
    ----------
    airspeeds_m_s, alphas_deg : sequence of float or str
        The grid, m/s and deg; a string is ``START:STOP:STEP`` (inclusive).
    dynamics, law : str
        As in `Case` (``"paper"`` or ``"physical"``; ``"paper"``, ``"damped"`` or ``"hold"``).
    flight_class, category, speed_range : str
        MIL-F-8785C Class, Category (one) and speed range (Classes III, IV).
    hold_s : float
        Held-command length, s.
    plasma_scaling : {"cmu", "constant"}
        The plasma authority against airspeed (`Case`).
    wing, aircraft : str or Vehicle, optional
        The rig flown (a built-in name, a description's `Vehicle`; ``wing`` its old spelling);
        default the paper's rig. A free-flight vehicle's envelope is
        `plasma_fcs.studies.envelope_free_flight.free_flight_envelope`.
    criteria : {"unscaled", "froude"}
        MIL-F-8785C's limits as written, or Froude-scaled to the wing's span
        (`plasma_fcs.grading.scaling`).
    reference_span_m : float
        The Froude reference span, m (default 11, a Cessna 172).
    out_dir : Path, optional
        Folder for the campaign's chunks (resumable); default a temporary folder.
    execution : Execution, optional
        Workers, scheduler, resume (default: all cores, no progress line).

    Returns
    -------
    EnvelopeResult
        ``.table`` (a DataFrame, one row per point) and ``.figure()`` (the Level maps).

    Examples
    --------
    >>> from plasma_fcs import envelope
    >>> result = envelope([15.0], [12.0], execution=Execution(workers=1, progress=False))
    >>> result.table.loc[0, ["roll_performance_label", "tau_R_label", "regime"]].tolist()
    ['3', 'beyond 3', 'attached']
    """
    import tempfile

    if isinstance(airspeeds_m_s, str):
        airspeeds_m_s = parse_range(airspeeds_m_s, "airspeeds_m_s")
    if isinstance(alphas_deg, str):
        alphas_deg = parse_range(alphas_deg, "alphas_deg")
    study = EnvelopeStudy(
        airspeeds_m_s=tuple(airspeeds_m_s),
        alphas_deg=tuple(alphas_deg),
        dynamics=dynamics,
        law=law,
        flight_class=flight_class,
        category=category,
        speed_range=speed_range,
        hold_s=hold_s,
        plasma_scaling=plasma_scaling,
        wing=wing,
        criteria=criteria,
        reference_span_m=reference_span_m,
        aircraft=aircraft,
    )
    execution = execution or Execution(progress=False)
    if out_dir is not None:
        return run_envelope(study, Path(out_dir), execution)
    with tempfile.TemporaryDirectory(prefix="plasma-fcs-envelope-") as folder:
        return run_envelope(study, Path(folder) / "envelope", execution)


__all__ = [
    "CRITERIA",
    "EnvelopeResult",
    "EnvelopeStudy",
    "envelope",
    "run_envelope",
    "stall_alpha_deg",
    "write_envelope",
]
