"""Output files that appear whole or not at all.

`OutputFiles` reserves a temporary file beside each requested output before any work starts (so
an unwritable path fails at once, before a long run), and renames each into place only when the
caller commits. On an error or an interrupt the temporaries are removed: no reader ever sees a
half-written file, and a failed command leaves nothing behind.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from types import TracebackType

from .errors import InputError


def _file_mode() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


_FILE_MODE = _file_mode()


def replace_atomically(path: Path, data: bytes | str) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder and a rename."""
    path = Path(path)
    with OutputFiles({"file": path}) as files:
        mode = "wb" if isinstance(data, bytes) else "w"
        with open(files.temporary("file"), mode) as handle:
            handle.write(data)
        files.commit()


class OutputFiles:
    """Temporary files for a set of named outputs, renamed into place on `commit`.

    Parameters
    ----------
    targets : dict
        Output name (e.g. ``"--out"``, used in error messages) -> final path; None entries are
        ignored.

    Raises
    ------
    InputError
        If a target's folder does not exist or cannot be written.
    """

    def __init__(self, targets: dict[str, Path | None]) -> None:
        self._final: dict[str, Path] = {}
        self._temp: dict[str, Path] = {}
        try:
            for name, target in targets.items():
                if target is None:
                    continue
                final = Path(target)
                if final.is_dir():
                    raise InputError(f"{name} must be a file path, got the folder {str(final)!r}")
                folder = final.parent if str(final.parent) else Path(".")
                if not folder.is_dir():
                    raise InputError(f"{name}: folder {str(folder)!r} does not exist")
                try:
                    handle, temp = tempfile.mkstemp(prefix=f".{final.name}.", suffix=".part",
                                                    dir=folder)
                except OSError as exc:
                    raise InputError(f"{name}: cannot write to {str(final)!r} ({exc.strerror})"
                                     ) from None
                os.close(handle)
                os.chmod(temp, _FILE_MODE)  # mkstemp makes 0600; outputs get the usual mode
                self._final[name] = final
                self._temp[name] = Path(temp)
        except BaseException:
            self.discard()
            raise

    def temporary(self, name: str) -> Path:
        """The temporary path to write output ``name`` to."""
        return self._temp[name]

    def commit(self) -> None:
        """Rename every temporary into place."""
        for name, temp in list(self._temp.items()):
            os.replace(temp, self._final[name])
            del self._temp[name]

    def discard(self) -> None:
        """Remove the temporaries that were not committed."""
        for temp in self._temp.values():
            try:
                temp.unlink()
            except FileNotFoundError:
                pass
        self._temp.clear()

    def __enter__(self) -> OutputFiles:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.discard()
