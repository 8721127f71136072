"""Reading a time history for ``plasma-fcs check`` (local files only, bounded, needed columns
only), and `validate_history`, the check every criterion makes of a history's columns.

What is read, and how much:

* a local file path (no ``s3://``, ``gs://``, ``http://`` or other URL);
* plain CSV, or compressed by its suffix: ``.gz``, ``.bz2`` or ``.xz`` (`COMPRESSIONS`); others
  (``.zst``, ``.zip``, ``.tar``, ...) are refused by name;
* a header line of at most `MAX_HEADER_BYTES` and `MAX_COLUMNS` columns;
* only the columns the criteria use (``time_s, phi_deg, p_deg_s, u`` and ``target_deg``);
* at most `MAX_ROWS` rows (20 million, about 0.8 GB of float columns);
* bytes that are not UTF-8 are replaced, not refused: in a column not read they do no harm, in
  a column read they are a non-numeric value, refused with its row by `validate_history`.
* lines of at most `MAX_LINE_BYTES` (the header's limit) and no NUL byte, checked block by block
  as pandas reads (`_CheckedLines`), so a file of gigabytes on one line, or a sparse file of NUL
  bytes, is refused at its first bad line, by number, after reading a block of it.
"""

from __future__ import annotations

import bz2
import csv
import gzip
import io
import lzma
import re
import zlib
from pathlib import Path

import numpy as np
import pandas as pd

from plasma_fcs.errors import InputError

__all__ = [
    "COMPRESSIONS",
    "MAX_COLUMNS",
    "MAX_HEADER_BYTES",
    "MAX_LINE_BYTES",
    "MAX_ROWS",
    "OPTIONAL_COLUMNS",
    "read_history",
    "REFUSED_SUFFIXES",
    "REQUIRED_COLUMNS",
    "validate_history",
]

COMPRESSIONS = {".gz": gzip.open, ".bz2": bz2.open, ".xz": lzma.open}
#: Suffixes pandas would decompress but the package does not (or not without extra modules).
REFUSED_SUFFIXES = (
    ".zst",
    ".zstd",
    ".zip",
    ".tar",
    ".tgz",
    ".tbz2",
    ".txz",
    ".lz4",
    ".z",
    ".lzma",
    ".br",
    ".snappy",
    ".7z",
)
#: The columns every roll criterion reads (`plasma_fcs.grading.flying_qualities`).
REQUIRED_COLUMNS = ("time_s", "phi_deg", "p_deg_s", "u")
MAX_HEADER_BYTES = 1 << 20
MAX_COLUMNS = 1000
#: Longest line, bytes: the header's limit (a data row is shorter than its header, give or take
#: the digits of its numbers; 1 MiB is thousands of times a history row).
MAX_LINE_BYTES = MAX_HEADER_BYTES
#: Bytes checked at a time (smaller than MAX_LINE_BYTES, so a line can only be too long across
#: blocks, and only the line in progress needs to be carried from one block to the next).
_BLOCK_BYTES = 1 << 16
MAX_ROWS = 20_000_000
OPTIONAL_COLUMNS = ("target_deg",)
_URL = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*://")
_READ_ERRORS = (
    OSError,
    EOFError,
    lzma.LZMAError,
    zlib.error,
    UnicodeDecodeError,
    ValueError,
    csv.Error,
)


def _opener(path: Path, name: str):
    suffix = path.suffix.lower()
    if suffix in REFUSED_SUFFIXES:
        raise InputError(
            f"{name}: {suffix} files are not read; give a plain CSV or one "
            f"compressed as {', '.join(COMPRESSIONS)}"
        )
    return COMPRESSIONS.get(suffix, open)


class _CheckedLines(io.RawIOBase):
    """A binary stream that refuses, with the line number, a NUL byte or a line longer than
    `MAX_LINE_BYTES`, as the bytes are read (pandas reads it block by block)."""

    def __init__(self, raw, what: str) -> None:
        super().__init__()
        self._raw = raw
        self._what = what
        self._line = 1  # the line in progress, counted from 1 (the header)
        self._run = 0  # its bytes so far

    def readable(self) -> bool:
        return True

    def readinto(self, buffer) -> int:
        data = self._raw.read(min(len(buffer), _BLOCK_BYTES))
        if not data:
            return 0
        self._check(data)
        buffer[: len(data)] = data
        return len(data)

    def _check(self, data: bytes) -> None:
        nul = data.find(b"\0")
        clean = data if nul < 0 else data[:nul]
        first = clean.find(b"\n")
        if first < 0:  # the line in progress goes on
            longest, self._run = self._run + len(clean), self._run + len(clean)
            newlines = 0
        else:  # blocks are shorter than the limit: only the first and last pieces can be long
            longest = self._run + first
            newlines = clean.count(b"\n")
            self._run = len(clean) - clean.rfind(b"\n") - 1
        if longest > MAX_LINE_BYTES:
            raise InputError(
                f"{self._what}: line {self._line:,} is longer than {MAX_LINE_BYTES:,} bytes, "
                "the most a line may hold"
            )
        if self._run > MAX_LINE_BYTES:
            raise InputError(
                f"{self._what}: line {self._line + newlines:,} is longer than "
                f"{MAX_LINE_BYTES:,} bytes, the most a line may hold"
            )
        self._line += newlines
        if nul >= 0:
            raise InputError(
                f"{self._what}: line {self._line:,} holds a NUL byte; a history is text"
            )


def read_history(source: str, name: str = "source") -> pd.DataFrame:
    """Read the needed columns of a local CSV history (maybe compressed), within the bounds.

    Raises
    ------
    InputError
        A URL, a missing or unreadable file, an unsupported compression, a header beyond the
        bounds, too many rows, or data pandas cannot parse; the message names ``name`` and the
        file. (`validate_history` then checks the values, naming the column and row at fault.)
    """
    text = str(source)
    if _URL.match(text):
        raise InputError(f"{name} must be a local file, got the URL {text!r}")
    path = Path(text)
    if not path.is_file():
        raise InputError(
            f"{name}: no such file {text!r}"
            if not path.exists()
            else f"{name}: {text!r} is not a regular file"
        )
    opener = _opener(path, name)
    try:
        with opener(path, "rb") as handle:
            head = handle.readline(MAX_HEADER_BYTES + 1)
            if b"\0" in head:
                raise InputError(f"{name} {text!r}: line 1 holds a NUL byte; a history is text")
            if not head.strip():
                raise InputError(f"{name}: cannot read {text!r} as CSV (it is empty)")
            if len(head) > MAX_HEADER_BYTES:
                raise InputError(
                    f"{name}: the header of {text!r} is longer than "
                    f"{MAX_HEADER_BYTES:,} bytes; at most {MAX_COLUMNS} columns"
                )
            header = next(csv.reader([head.decode("utf-8-sig", errors="replace")]), [])
            if len(header) > MAX_COLUMNS:
                raise InputError(
                    f"{name}: {text!r} has {len(header):,} columns, more than the "
                    f"{MAX_COLUMNS} read"
                )
            columns = [c.strip() for c in header]
            missing = [c for c in REQUIRED_COLUMNS if c not in columns]
            if missing:
                raise InputError(
                    f"{name} {text!r} lacks the column(s) {', '.join(missing)}; it needs "
                    f"{', '.join(REQUIRED_COLUMNS)}"
                )
            wanted = [c for c in (*REQUIRED_COLUMNS, *OPTIONAL_COLUMNS) if c in columns]
            handle.seek(0)
            frame = pd.read_csv(
                io.BufferedReader(_CheckedLines(handle, f"{name} {text!r}")),
                usecols=lambda c: c.strip() in wanted,
                nrows=MAX_ROWS + 1,
                skipinitialspace=True,
                encoding_errors="replace",
            )
    except InputError:
        raise
    except _READ_ERRORS as exc:
        reason = " ".join(str(exc).split()) or type(exc).__name__
        raise InputError(f"{name}: cannot read {text!r} as CSV ({reason})") from None
    frame.columns = [c.strip() for c in frame.columns]
    if len(frame) > MAX_ROWS:
        raise InputError(
            f"{name}: {text!r} has more than {MAX_ROWS:,} rows, the most that is "
            "read; give a shorter or resampled history"
        )
    return frame


def _numeric_column(values: pd.Series, column: str, source: str) -> np.ndarray:
    """One column as finite floats, or an error naming it and its first bad row (from 1)."""
    numbers = pd.to_numeric(values, errors="coerce").to_numpy(dtype=float, na_value=np.nan)
    bad = np.flatnonzero(~np.isfinite(numbers))
    if bad.size:
        row, value = int(bad[0]), values.iloc[int(bad[0])]
        blank = pd.isna(value) or isinstance(value, (int, float, np.number))
        what = "an empty, NaN or infinite value" if blank else f"a non-numeric value {value!r}"
        raise InputError(f"{source}: {column} has {what} in row {row + 1}")
    return numbers


def validate_history(frame: pd.DataFrame, source: str = "history") -> pd.DataFrame:
    """Check that a history has usable columns; return it with float columns.

    Raises
    ------
    InputError
        Missing columns, non-numeric or non-finite values (naming the column and the first
        bad row, counted from 1 after the header), fewer than 3 rows, or a time column
        that does not increase; not a DataFrame, nor a run result with one as ``history``.
    """
    if not isinstance(frame, pd.DataFrame):  # a run result stands for its history
        frame = getattr(frame, "history", frame)
    if not isinstance(frame, pd.DataFrame):
        raise InputError(
            f"{source} must be a pandas DataFrame or a run result, got {type(frame).__name__}"
        )
    missing = [c for c in REQUIRED_COLUMNS if c not in frame.columns]
    if missing:
        raise InputError(
            f"{source} lacks the column(s) {', '.join(missing)}; it needs "
            f"{', '.join(REQUIRED_COLUMNS)}"
        )
    columns = list(REQUIRED_COLUMNS) + (["target_deg"] if "target_deg" in frame.columns else [])
    data = pd.DataFrame({c: _numeric_column(frame[c], c, source) for c in columns})
    if len(data) < 3:
        raise InputError(f"{source} needs at least 3 rows, has {len(data)}")
    time = data["time_s"].to_numpy()
    if not (np.diff(time) > 0).all():
        k = int(np.flatnonzero(np.diff(time) <= 0)[0]) + 1
        raise InputError(
            f"{source}: time_s must increase strictly; row {k + 1} ({time[k]:g}) does not "
            f"follow row {k} ({time[k - 1]:g})"
        )
    return data.reset_index(drop=True)
