"""The report's output folder: whose files are whose, so that a rerun deletes only its own.

The report records in ``OUT/.plasma-fcs-report.json`` the study folders it creates under
``OUT/studies/``. Into a folder that is not empty it writes only with ``--resume`` (reuse the
finished runs) or ``--force`` (fly again: the study folders it recorded are removed, its own files
replaced); nothing it did not record is ever removed, so a user's own studies and notes in the
same folder survive every rerun.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from plasma_fcs.errors import InputError
from plasma_fcs.execution.campaign import prepare_out_dir
from plasma_fcs.outputs import replace_atomically

__all__ = ["claim_report_folder", "RECORD", "STUDIES"]

RECORD = ".plasma-fcs-report.json"
STUDIES = "studies"


def _recorded(out_dir: Path) -> list[str] | None:
    """The study folders the report recorded in ``out_dir``, or None if it holds no record."""
    try:
        record = json.loads((out_dir / RECORD).read_text())
        studies = record["studies"]
    except (OSError, ValueError, KeyError, TypeError):
        return None
    return [s for s in studies if isinstance(s, str) and "/" not in s and s not in ("", ".", "..")]


def claim_report_folder(
    out_dir: Path, kinds: list[str], *, resume: bool, force: bool
) -> tuple[Path, Path]:
    """Make ``out_dir`` ready for the report; return it and its studies folder.

    Parameters
    ----------
    out_dir : Path
        The report's folder (created if missing; its parent must exist).
    kinds : list of str
        The report's studies; each flies in ``out_dir/studies/<kind>``.
    resume : bool
        Keep the finished runs of an earlier report in the folder.
    force : bool
        Write into a folder that is not empty; remove the study folders the report recorded.

    Raises
    ------
    InputError
        If the folder is not empty and neither ``resume`` nor ``force`` is given.
    """
    out_dir = prepare_out_dir(out_dir)
    ours = _recorded(out_dir)
    if any(out_dir.iterdir()) and not (resume or force):
        held = "an earlier report" if ours is not None else "files the report did not write"
        raise InputError(
            f"out_dir {str(out_dir)!r} is not empty (it holds {held}); pass "
            "resume=True to continue the report in it, force=True to write the "
            "report into it anyway, or choose an empty folder"
        )
    work = out_dir / STUDIES
    if force and not resume:
        for kind in ours or []:  # only what an earlier report recorded as its own
            if (work / kind).is_dir() and not (work / kind).is_symlink():
                shutil.rmtree(work / kind)
    created = [kind for kind in kinds if not (work / kind).exists()]
    record = (
        sorted(set(ours or []) | set(created))
        if (ours is not None or not resume)
        else sorted(created)
    )
    replace_atomically(
        out_dir / RECORD, json.dumps({"studies": record}, indent=2) + "\n", name="out_dir"
    )
    work.mkdir(exist_ok=True)
    return out_dir, work
