"""What a study command prints when it ends: a short account of the study's summary."""

from __future__ import annotations

__all__ = ["describe"]


def _num(value, spec: str = ".3f", width: int = 0) -> str:
    """A number for a summary line; '-' for a missing one (NaN and infinities are None in JSON)."""
    text = "-" if value is None else format(value, spec)
    return f"{text:>{width}s}" if width else text


def describe(summary: dict) -> str:
    """A short human-readable account of a study summary (and, flown free, from which trim)."""
    text = _describe(summary)
    free = summary.get("free_flight")
    if free:
        text += (
            f"\n  flown free: {free['aircraft']} from its level trim at "
            f"{free['airspeed_m_s']:g} m/s, alpha {free['trim_alpha_deg']:.2f} deg (an alpha "
            "column above is the case's field, which free flight does not fly)"
        )
    return text


def _describe(summary: dict) -> str:
    kind = summary["kind"]
    if kind == "montecarlo":
        lines = [
            f"Monte Carlo: {summary['runs']} runs, spread {summary['spread']:g}, "
            f"seed {summary['seed']}, {summary['dynamics']} dynamics"
        ]
        lines.append(
            f"  {'metric':16s} {'nominal':>9s} {'mean':>9s} {'std':>9s} {'min':>9s} "
            f"{'p95':>9s} {'max':>9s}"
        )
        for name, stats in summary["summary"].items():
            nominal = summary["nominal"][name]
            cells = [nominal] + [stats.get(k) for k in ("mean", "std", "min", "p95", "max")]
            lines.append(f"  {name:16s} " + " ".join(_num(v, ".4g", 9) for v in cells))
        return "\n".join(lines)
    if kind == "sweep":
        lines = [
            f"t63 (paper's roll-mode time constant), {summary['runs_per_point']} runs per "
            f"point; MIL-F-8785C Level 3 bound {summary['level3_t63_s']:g} s",
            f"  {'alpha':>6s} {'target':>7s} {'mean':>8s} {'min':>8s} {'max':>8s}  < 10 s",
        ]
        for p in summary["points"]:
            lines.append(
                f"  {p['alpha_deg']:6g} {p['target_deg']:7g} {_num(p['t63_mean_s'], '.3f', 8)} "
                f"{_num(p['t63_min_s'], '.3f', 8)} {_num(p['t63_max_s'], '.3f', 8)}  "
                f"{'yes' if p['below_level3'] else 'NO'}"
            )
        return "\n".join(lines)
    if kind == "scenarios":
        lines = [
            f"every law on the same cases (worst run; {summary['runs']} Monte Carlo runs)",
            f"  {'scenario':14s} {'law':>11s} {'overshoot %':>11s} {'arr/T_min':>9s} "
            f"{'sw/s after':>10s} {'err deg':>8s} {'energy J':>9s}",
        ]
        for r in summary["rows"]:
            lines.append(
                f"  {r['scenario']:14s} {r['law']:>11s} "
                f"{_num(r['overshoot_pct'], '.4f', 11)} "
                f"{_num(r['arrival_over_minimum'], '.4f', 9)} "
                f"{_num(r['switch_rate_after_arrival_hz'], '.2f', 10)} "
                f"{_num(r['error_after_arrival_deg'], '.4f', 8)} "
                f"{_num(r['plasma_energy_J'], '.1f', 9)}"
            )
        return "\n".join(lines)
    if kind == "laws":
        lines = [
            "laws on the physical dynamics: arrival / minimum time (T_min of the plant, found "
            "numerically on JSBSim; '-' where the plant cannot stop)",
            f"  {'alpha':>6s} {'target':>7s} {'law':>7s} {'lag s':>6s} {'T_min s':>8s} "
            f"{'arr/T_min':>9s} {'sw/s after':>10s} {'err deg':>8s}",
        ]
        for r in summary["runs"]:
            cells = [
                r["minimum_time_s"],
                r["arrival_over_minimum"],
                r["switch_rate_after_arrival_hz"],
                r["error_after_arrival_deg"],
            ]
            shown = [_num(v) for v in cells]
            lines.append(
                f"  {r['alpha_deg']:6g} {r['target_deg']:7g} {r['law']:>7s} "
                f"{r['plasma_lag_s']:6.3f} {shown[0]:>8s} {shown[1]:>9s} {shown[2]:>10s} "
                f"{shown[3]:>8s}"
            )
        return "\n".join(lines)
    if kind == "disturbance":
        lines = [
            f"+-{100 * summary['amplitude']:g} % sinusoidal plasma moment against nominal",
            f"  {'f [Hz]':>7s} {'max dphi %':>11s} {'phase %':>8s} {'d arrival s':>12s}",
        ]
        for f in summary["frequencies"]:
            lines.append(
                f"  {f['freq_hz']:7g} {_num(f['max_dphi_pct'], '.3f', 11)} "
                f"{_num(f['max_dphase_pct'], '.3f', 8)} "
                f"{_num(f['arrival_change_s'], '.4f', 12)}"
            )
        return "\n".join(lines)
    lines = [
        f"tracking delay (excess over the time-optimal response), bound "
        f"{summary['delay_bound_s']:g} s: max |delay| = {_num(summary['max_abs_delay_s'])} s"
    ]
    for c in summary["commands"]:
        delay = "superseded" if c["delay_s"] is None else f"{c['delay_s']:+.3f} s"
        lines.append(
            f"  {c['label']:18s} t = {c['command_time_s']:6g} s -> "
            f"{c['target_deg']:6g} deg: {delay}"
        )
    return "\n".join(lines)
