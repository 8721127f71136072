"""Reading a time history for ``plasma-fcs check``: local files only, bounded, needed columns only.

What is read, and how much:

* a local file path (no ``s3://``, ``gs://``, ``http://`` or other URL);
* plain CSV, or compressed by its suffix: ``.gz``, ``.bz2`` or ``.xz`` (`COMPRESSIONS`); others
  (``.zst``, ``.zip``, ``.tar``, ...) are refused by name;
* a header line of at most `MAX_HEADER_BYTES` and `MAX_COLUMNS` columns;
* only the columns the criteria use (``time_s, phi_deg, p_deg_s, u`` and ``target_deg``);
* at most `MAX_ROWS` rows (20 million, about 0.8 GB of float columns).
"""

from __future__ import annotations

import bz2
import csv
import gzip
import lzma
import re
import zlib
from pathlib import Path

import pandas as pd

from plasma_fcs.errors import InputError
from plasma_fcs.grading.flying_qualities import REQUIRED_COLUMNS

__all__ = [
    "COMPRESSIONS",
    "MAX_COLUMNS",
    "MAX_HEADER_BYTES",
    "MAX_ROWS",
    "OPTIONAL_COLUMNS",
    "read_history",
    "REFUSED_SUFFIXES",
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
MAX_HEADER_BYTES = 1 << 20
MAX_COLUMNS = 1000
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


def read_history(source: str, name: str = "source") -> pd.DataFrame:
    """Read the needed columns of a local CSV history (maybe compressed), within the bounds.

    Raises
    ------
    InputError
        A URL, a missing or unreadable file, an unsupported compression, a header beyond the
        bounds, too many rows, or data pandas cannot parse; the message names ``name``.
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
            if not head.strip():
                raise InputError(f"{name}: cannot read {text!r} as CSV (it is empty)")
            if len(head) > MAX_HEADER_BYTES:
                raise InputError(
                    f"{name}: the header of {text!r} is longer than "
                    f"{MAX_HEADER_BYTES:,} bytes; at most {MAX_COLUMNS} columns"
                )
            header = next(csv.reader([head.decode("utf-8-sig")]), [])
            if len(header) > MAX_COLUMNS:
                raise InputError(
                    f"{name}: {text!r} has {len(header):,} columns, more than the "
                    f"{MAX_COLUMNS} read"
                )
            columns = [c.strip() for c in header]
            missing = [c for c in REQUIRED_COLUMNS if c not in columns]
            if missing:
                raise InputError(
                    f"{name} lacks the column(s) {', '.join(missing)}; it needs "
                    f"{', '.join(REQUIRED_COLUMNS)}"
                )
            wanted = [c for c in (*REQUIRED_COLUMNS, *OPTIONAL_COLUMNS) if c in columns]
            handle.seek(0)
            frame = pd.read_csv(
                handle,
                usecols=lambda c: c.strip() in wanted,
                nrows=MAX_ROWS + 1,
                skipinitialspace=True,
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
