"""Reading an airframe description's TOML: keys with units, where each key is, refusals in one line.

`read_toml` parses a description file with the standard library's ``tomllib`` and remembers the
text, so that a refusal can name the line a key is on (`TomlSource.where`). `check_table` refuses
an unknown key with the nearest valid one, a key written without its unit suffix with the suffix
it needs, and a missing key. `number` reads one quantity and checks its range. Every refusal is
an `InputError` of one line: ``"<file>:<line>: [<table>] <key>: <what is wrong>"``.

The unit suffixes (`UNIT_SUFFIXES`) are the package's: every quantity's key says its unit, so that
a geometrically scaled copy of a description is written by scaling each number by its unit
(`SCALING_EXPONENTS`, used by `plasma_fcs.vehicles.airframe.scaled_table`).
"""

from __future__ import annotations

import difflib
import math
import os
import re
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from plasma_fcs.errors import InputError

__all__ = [
    "check_table",
    "number",
    "read_toml",
    "SCALING_EXPONENTS",
    "TomlSource",
    "UNIT_SUFFIXES",
]

#: The unit suffixes a quantity's key ends with, and the unit each means.
UNIT_SUFFIXES = {
    "_m": "metres",
    "_m2": "square metres",
    "_kg": "kilograms",
    "_kg_m2": "kg m^2",
    "_deg": "degrees",
    "_s": "seconds",
    "_m_s": "metres per second",
    "_N": "newtons",
    "_N_per_m": "newtons per metre",
    "_W_per_m": "watts per metre",
}
#: How a quantity of each unit scales in a geometrically scaled copy, as the power of the length
#: ratio N, at constant airspeed and constant density of material: lengths N, areas N^2, masses
#: N^3, inertias N^5, angles 1, times N (convective time c / U), speeds 1, forces N^3 (a weight),
#: body force per metre N (the same C_mu = F' / (qbar c) at the same airspeed), power per metre N
#: (ASSUMPTION: power follows the body force).
SCALING_EXPONENTS = {
    "_m": 1,
    "_m2": 2,
    "_kg": 3,
    "_kg_m2": 5,
    "_deg": 0,
    "_s": 1,
    "_m_s": 0,
    "_N": 3,
    "_N_per_m": 1,
    "_W_per_m": 1,
}
#: Table headers of a TOML text: ``[a.b]`` and ``[[a.b]]``.
_HEADER = re.compile(r"^\s*(\[\[?)\s*([A-Za-z0-9_.\- \"]+?)\s*\]\]?\s*(#.*)?$")


def _suffix(key: str) -> str | None:
    """The unit suffix ``key`` ends with (the longest that matches), or None."""
    matches = [s for s in UNIT_SUFFIXES if key.endswith(s)]
    return max(matches, key=len) if matches else None


@dataclass(frozen=True)
class TomlSource:
    """A parsed description and where its keys are.

    Parameters
    ----------
    path : Path
        The file.
    data : dict
        Its tables, as ``tomllib`` parsed them.
    text : str
        Its text (for line numbers).
    """

    path: Path
    data: dict
    text: str

    def line_of(self, table: str, key: str | None = None, index: int = 0) -> int | None:
        """The 1-based line of ``key`` in ``table`` (dotted, ``""`` for the top), or of the
        table's header when ``key`` is None; ``index`` counts ``[[table]]`` entries. None when
        it cannot be found (e.g. an inline table)."""
        targets = {table, f"{table}#{index}"}
        counts: dict[str, int] = {}
        current = ""
        for number_, line in enumerate(self.text.splitlines(), start=1):
            header = _HEADER.match(line)
            if header:
                name = header.group(2).replace('"', "").replace(" ", "")
                if header.group(1) == "[[":
                    counts[name] = counts.get(name, -1) + 1
                    current = f"{name}#{counts[name]}"
                else:
                    current = name
                if key is None and current in targets:
                    return number_
                continue
            if key is not None and current in targets:
                if re.match(rf"^\s*\"?{re.escape(key)}\"?\s*=", line):
                    return number_
        return None

    def where(self, table: str, key: str | None = None, index: int = 0) -> str:
        """``"<file>:<line>: [<table>] <key>"`` for messages (the line left out if unknown)."""
        line = self.line_of(table, key, index)
        place = f"{self.path}:{line}" if line else f"{self.path}"
        label = f"[{table}]" if table else ""
        if index and table:
            label = f"[{table}][{index}]"
        named = " ".join(part for part in (label, key or "") if part)
        # the top level has no table to name: "FILE:", never "FILE::" before the message
        return f"{place}: {named}" if named else place

    def refuse(self, table: str, key: str | None, message: str, index: int = 0) -> InputError:
        """The `InputError` of one line naming the file, the line, the table and the key."""
        return InputError(f"{self.where(table, key, index)}: {message}")


#: The largest description read, bytes (1 MB): a description is a page of keys.
MAX_DESCRIPTION_BYTES = 1_000_000


def read_toml(path: str | Path) -> TomlSource:
    """Read a description file.

    Raises
    ------
    InputError
        If the file cannot be read or is not TOML (its line named, as ``tomllib`` gives it).
    """
    path = Path(path)
    try:
        with path.open("rb") as file:
            # bounded: a device or a pipe (--plasma /dev/zero) never ends, and reading it whole
            # would exhaust the memory before the size could be refused
            raw = file.read(MAX_DESCRIPTION_BYTES + 1)
            size = os.fstat(file.fileno()).st_size  # 0 for a device or a pipe
    except OSError as error:
        raise InputError(
            f"{path}: cannot read the airframe description ({error.strerror})"
        ) from None
    if len(raw) > MAX_DESCRIPTION_BYTES:
        # a regular file's size is known; a device's or a pipe's only as far as it was read
        limit = MAX_DESCRIPTION_BYTES
        got = f"{size} bytes" if size > limit else f"more than {limit} bytes (not a regular file)"
        raise InputError(f"{path}: an airframe description is at most 1 MB, got {got}")
    try:
        text = raw.decode("utf-8")
        data = tomllib.loads(text)
    except UnicodeDecodeError:
        raise InputError(f"{path}: not UTF-8 text") from None
    except tomllib.TOMLDecodeError as error:
        raise InputError(f"{path}: not valid TOML: {error}") from None
    return TomlSource(path=path, data=data, text=text)


def check_table(
    source: TomlSource,
    table_name: str,
    table: Mapping,
    allowed: tuple[str, ...],
    required: tuple[str, ...] = (),
    index: int = 0,
) -> None:
    """Refuse an unknown, unit-less or missing key of one table.

    Parameters
    ----------
    source : TomlSource
        The file (for the line numbers).
    table_name : str
        The table's dotted name (``""`` for the top level).
    table : Mapping
        The table.
    allowed, required : tuple of str
        Its valid keys (sub-tables included) and the ones it must hold.
    index : int
        The entry of an array of tables.

    Raises
    ------
    InputError
        ``unknown key 'spam' (did you mean 'span_m'?)``; ``missing unit suffix: write 'span_m'
        (metres)``; ``missing key 'chord_m'``.
    """
    if not isinstance(table, Mapping):
        raise source.refuse(table_name, None, "must be a table", index)
    for key in table:
        if key in allowed:
            continue
        with_unit = [a for a in allowed if _suffix(a) and a[: -len(_suffix(a))] == key]
        if with_unit:
            unit = UNIT_SUFFIXES[_suffix(with_unit[0])]
            message = f"missing unit suffix: write {with_unit[0]!r} ({unit})"
        else:
            near = difflib.get_close_matches(str(key), allowed, n=1, cutoff=0.5)
            hint = f"did you mean {near[0]!r}?" if near else f"valid keys: {', '.join(allowed)}"
            message = f"unknown key {key!r} ({hint})"
        raise source.refuse(table_name, key, message, index)
    for key in required:
        if key not in table:
            raise source.refuse(table_name, None, f"missing key {key!r}", index)


def number(
    source: TomlSource,
    table_name: str,
    table: Mapping,
    key: str,
    low: float,
    high: float,
    *,
    default: float | None = None,
    low_open: bool = False,
    index: int = 0,
) -> float:
    """One quantity of a table, checked against [low, high] (or (low, high] with ``low_open``).

    Raises
    ------
    InputError
        If it is missing (and has no default), not a number, NaN, or out of range.
    """
    if key not in table:
        if default is None:
            raise source.refuse(table_name, None, f"missing key {key!r}", index)
        return float(default)
    value = table[key]
    interval = f"{'(' if low_open else '['}{low:g}, {high:g}]"
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise source.refuse(
            table_name, key, f"must be a number in {interval}, got {value!r}", index
        )
    value = float(value)
    ok = math.isfinite(value) and (value > low if low_open else value >= low) and value <= high
    if not ok:
        raise source.refuse(table_name, key, f"must be in {interval}, got {value:g}", index)
    return value
