"""``--plasma FILE.toml``: the plasma banks to retrofit onto a JSBSim aircraft, read and refused.

The file holds one ``[plasma]`` table with the keys of an airframe description's (the same
`plasma_fcs.vehicles.actuator.PlasmaActuator`, the same unit suffixes and the same refusals of
one line, ``FILE:LINE: [table] key: ...``, with the nearest valid key), except that a retrofit
needs a body force: the calibration keys of a description (a roll target the body force is
implied from) are refused, since a JSBSim aircraft's roll is what the retrofit is to find out.

Example (``airframes/plasma_banks_c172.toml``)::

    [plasma]
    source = "..."
    x_over_c = 0.05            # chordwise station of the electrodes, fraction of the chord
    body_force_N_per_m = 1.14  # wall-jet thrust per metre of span, N/m
    power_W_per_m = 900.0      # electrical power per metre of span, W/m
    electrodes_in_series = 19
    lag_s = 0.05               # optional: first-order lag of the plasma state, s

    [[plasma.banks]]           # one semi-span's bank, mirrored on the other side
    inner_m = 2.5              # inboard span station from the plane of symmetry, m
    outer_m = 5.4              # outboard station, m
    side = "both"              # optional: "left" or "right" for a bank on that side only

A bank's ``side`` (default ``"both"``: mirrored) makes the banks asymmetric: each side's banks
must not overlap (a left bank may sit where a right one does), and each side needs at least one
(the law fires both). Each side's moment sums its own strips (`plasma_fcs.vehicles.retrofit_model`).

Banks beyond the aircraft's semi-span are refused where the aircraft is known
(`plasma_fcs.vehicles.retrofit.retrofit`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from plasma_fcs.errors import InputError
from plasma_fcs.vehicles.actuator import ACTUATOR_KEYS, BANK_KEYS, SIDES, PlasmaActuator
from plasma_fcs.vehicles.airframe_toml import TomlSource, check_table, read_toml

__all__ = ["load_plasma", "PLASMA_BANK_KEYS", "PLASMA_KEYS", "PlasmaFile"]

#: The keys of a retrofit's ``[plasma]`` table: a description's, without the calibration.
PLASMA_KEYS = tuple(k for k in ACTUATOR_KEYS if not k.startswith("calibration_"))
#: The keys of a retrofit's ``[[plasma.banks]]``: a description's, and the side it is on.
PLASMA_BANK_KEYS = (*BANK_KEYS, "side")


@dataclass(frozen=True)
class PlasmaFile:
    """A plasma description read from its file.

    Attributes
    ----------
    path : Path
        The file.
    actuator : PlasmaActuator
        The banks and their ratings (a body force always given).
    text : str
        The file's text (part of the retrofit's cache key).
    source : TomlSource
        The parsed file, for refusals that name a line (`refuse_outside`).
    """

    path: Path
    actuator: PlasmaActuator
    text: str
    source: TomlSource

    def check_within(self, semi_span_m: float, aircraft: str) -> None:
        """Refuse a bank beyond the semi-span ``semi_span_m``, m, of the aircraft ``aircraft``,
        naming the bank's line."""
        for k, bank in enumerate(self.actuator.banks):
            if bank.outer_m > semi_span_m + 1e-12:
                raise self.source.refuse(
                    "plasma.banks",
                    "outer_m",
                    f"the bank [{bank.inner_m:g}, {bank.outer_m:g}] m reaches beyond "
                    f"{aircraft}'s semi-span of {semi_span_m:.4g} m (its <metrics> wingspan / 2)",
                    _file_index(self, k),
                )


def _file_index(plasma: PlasmaFile, k: int) -> int:
    """The index in the file of the k-th bank of the (sorted) actuator."""
    raw = plasma.source.data["plasma"]["banks"]
    bank = plasma.actuator.banks[k]
    for i, entry in enumerate(raw):
        if (
            float(entry["inner_m"]) == bank.inner_m
            and float(entry["outer_m"]) == bank.outer_m
            and entry.get("side", "both") == bank.side
        ):
            return i
    return k


def load_plasma(path: str | Path) -> PlasmaFile:
    """Read a ``--plasma`` file.

    Raises
    ------
    InputError
        One line ``FILE:LINE: [table] key: ...`` for an unknown key (with the nearest valid one),
        a key without its unit suffix, a missing body force, a calibration key, a value out of
        range or overlapping banks.

    Examples
    --------
    >>> from plasma_fcs.vehicles.root import jsbsim_root
    >>> banks = load_plasma(jsbsim_root() / "airframes" / "plasma_banks_c172.toml")
    >>> banks.actuator.banks[0].inner_m, banks.actuator.body_force_N_per_m
    (2.5, 1.14)
    """
    try:
        source = read_toml(path)
    except InputError as error:  # its words are a description's: this file is a plasma one
        words = str(error).replace("an airframe description", "a plasma description")
        raise InputError(words.replace("airframe description", "plasma description")) from None
    data = source.data
    check_table(source, "", data, ("plasma",), ("plasma",))
    table = data["plasma"]
    if not isinstance(table, Mapping):  # ``plasma = 3``: the calibration test below iterates it
        raise source.refuse("plasma", None, "must be a table ([plasma] with its keys)")
    calibration = [k for k in table if str(k).startswith("calibration_")]
    if calibration:
        raise source.refuse(
            "plasma",
            calibration[0],
            "a retrofit takes a body force (body_force_N_per_m), not a calibration target: "
            "the aircraft's roll is what it finds out",
        )
    check_table(source, "plasma", table, PLASMA_KEYS, ("banks", "body_force_N_per_m"))
    banks = table["banks"]
    if not isinstance(banks, list) or not banks:
        raise source.refuse("plasma", "banks", "must be a non-empty list of [[plasma.banks]]")
    for k, bank in enumerate(banks):
        check_table(source, "plasma.banks", bank, PLASMA_BANK_KEYS, BANK_KEYS, index=k)
        if "side" in bank and bank["side"] not in SIDES:
            raise source.refuse(
                "plasma.banks",
                "side",
                f"must be one of {', '.join(SIDES)} (both: mirrored), got {bank['side']!r}",
                k,
            )
    try:
        actuator = PlasmaActuator.from_table(table, "plasma", PLASMA_BANK_KEYS)
    except InputError as error:
        raise InputError(_placed(source, str(error))) from None
    for side in ("left", "right"):
        if not actuator.side_banks(side):
            raise source.refuse(
                "plasma",
                "banks",
                f"no bank on the {side}: the law fires both sides (give a bank with side = "
                f'"{side}" or "both")',
            )
    return PlasmaFile(path=Path(path), actuator=actuator, text=source.text, source=source)


def _placed(source: TomlSource, message: str) -> str:
    """A `PlasmaActuator` refusal (``"plasma: KEY ..."`` or ``"plasma banks[k]: KEY ..."``) as
    ``FILE:LINE: [table] KEY ...``, the line the key is on (the table's if it is on none)."""
    where, _, what = message.partition(": ")
    table, index = "plasma", 0
    if "banks[" in where:
        table, index = "plasma.banks", int(where.split("banks[", 1)[1].split("]", 1)[0])
    key = next((k for k in (*PLASMA_KEYS, *PLASMA_BANK_KEYS) if what.startswith(k)), None)
    line = (source.line_of(table, key, index) if key else None) or source.line_of(
        table, None, index
    )
    place = f"{source.path}:{line}" if line else str(source.path)
    label = f"[{table}]" + (f"[{index}]" if table == "plasma.banks" else "")
    return f"{place}: {label} {what}"
