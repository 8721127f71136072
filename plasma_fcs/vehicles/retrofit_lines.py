"""JSBSim's ``FILE:LINE`` in a retrofitted copy, mapped back to the user's own file and line.

A retrofit (`plasma_fcs.vehicles.retrofit`) flies a copy of the aircraft in a cache folder, with
a header comment, system includes and the plasma roll function inserted and the ``<output>``
elements left out. JSBSim's load errors name the copy's file and line, which the user has never
seen and whose lines are shifted. The retrofit writes `SOURCES_FILE` into its root (each copied
file's original path); `to_original` rewrites every ``<copy>:<line>`` of a message into
``<original>:<line> (retrofitted copy <copy>:<line>)``, naming both, the line found by matching
the two files' lines (`difflib`, no heuristic junk): a line the retrofit inserted or edited is
said to be so.
"""

from __future__ import annotations

import difflib
import json
import re
from pathlib import Path

__all__ = ["original_line", "SOURCES_FILE", "to_original", "write_sources"]

#: The file in a retrofit's root that names each copied file's original, as JSON
#: ``{"<path under the root>": "<absolute original path>"}``.
SOURCES_FILE = "retrofit-sources.json"

#: A ``FILE.xml:LINE`` as JSBSim writes it (an absolute or relative path without spaces).
_PLACE = re.compile(r"(?P<path>[^\s:;'\"()]+\.xml):(?P<line>\d+)")


def write_sources(sources: dict[str, str]) -> bytes:
    """The content of `SOURCES_FILE` for ``sources`` (path under the root -> original path)."""
    return (json.dumps(dict(sorted(sources.items())), indent=1) + "\n").encode()


def original_line(original: str, copy: str, copy_line: int) -> tuple[int | None, str]:
    """The line of ``original`` (text) that line ``copy_line`` (1-based) of ``copy`` came from.

    Returns
    -------
    (int or None, str)
        The original's line (1-based), and "" when the line is the original's unchanged,
        "edited" when the retrofit changed it (the nearest original line), or "inserted" (None)
        when the retrofit wrote it.

    Examples
    --------
    >>> original_line("a\\nb\\nc\\n", "a\\n<!-- x -->\\n<!-- y -->\\nb\\nc\\n", 4)
    (2, '')
    >>> original_line("a\\nb\\n", "a\\n<!-- x -->\\nb\\n", 2)
    (None, 'inserted')
    """
    old, new = original.splitlines(), copy.splitlines()
    j = copy_line - 1
    matcher = difflib.SequenceMatcher(None, old, new, autojunk=False)
    for tag, i1, i2, j1, j2 in matcher.get_opcodes():
        if not j1 <= j < j2:
            continue
        if tag == "equal":
            return i1 + (j - j1) + 1, ""
        if tag == "replace":
            return i1 + min(j - j1, i2 - i1 - 1) + 1, "edited"
        return None, "inserted"
    return None, "inserted"  # past the end: the copy's own closing lines


def to_original(message: str, root: str | Path | None) -> str:
    """``message`` with each ``FILE.xml:LINE`` inside the retrofit root ``root`` mapped back.

    A message from another root, or a root without `SOURCES_FILE`, is returned as it is; so is
    a place whose original can no longer be read.
    """
    if root is None:
        return message
    root = Path(root)
    try:
        sources = json.loads((root / SOURCES_FILE).read_text())
    except (OSError, ValueError):
        return message
    resolved_root = root.resolve()

    def mapped(match: re.Match) -> str:
        path, line = Path(match["path"]), int(match["line"])
        try:
            rel = path.resolve().relative_to(resolved_root).as_posix()
            original = sources[rel]
            copy_text = path.read_text(errors="replace")
            original_text = Path(original).read_text(errors="replace")
        except (ValueError, KeyError, OSError):
            return match.group(0)
        at, how = original_line(original_text, copy_text, line)
        here = f"retrofitted copy {match.group(0)}"
        if at is None:
            return f"{match.group(0)} (a line the retrofit inserted; the original is {original})"
        if how == "edited":
            return f"{original}:{at} (edited by the retrofit: {here})"
        return f"{original}:{at} ({here})"

    return _PLACE.sub(mapped, message)
