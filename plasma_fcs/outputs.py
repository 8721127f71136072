"""Output files that appear whole or not at all, and never replace what they should not.

`OutputFiles` reserves a temporary file for each requested output before any work starts (so an
unwritable path fails at once, before a long run), and puts each into place only when the caller
commits. On an error or an interrupt the temporaries are removed: no reader ever sees a
half-written file, and a failed command leaves nothing behind.

Putting into place depends on what the target is:

* a regular file, or nothing yet: the temporary sits beside it, is synced to disk, and is renamed
  over it (a reader sees the old file or the new one, and a system crash cannot leave a file that
  is named but empty);
* a symbolic link: the same, beside the file the link resolves to, so the link stays a link and
  its target gets the new content;
* a character device or a FIFO (``/dev/null``, ``/dev/stdout``, ``mkfifo``): the temporary lives
  in the system's temporary folder and its content is copied into the target on commit, which is
  opened for writing only, never created, truncated, renamed over or removed;
* a folder, a socket or a block device: refused.

A write that fails (a full disk, a file-size limit) becomes one line that names the output and the
OS's reason: `EnvironmentFailure` when the machine is at fault, `InputError` when the path is.
"""

from __future__ import annotations

import errno
import os
import stat
import tempfile
from pathlib import Path
from types import TracebackType

from plasma_fcs.errors import EnvironmentFailure, InputError, PlasmaFcsError

__all__ = [
    "describe_path",
    "fsync_file",
    "fsync_folder",
    "os_error",
    "OutputFiles",
    "replace_atomically",
    "USER_ERRNOS",
]

#: Longest part of the final name kept in the temporary's name: the temporary adds a dot, eight
#: random characters and ``.part`` (14 more), and must itself fit in NAME_MAX = 255.
_TEMP_STEM_CHARS = 200
#: OS errors that a different path would avoid: the user's to fix (exit status 2). Every other
#: OS error (a full disk, a file-size limit, an I/O error) is the environment's (exit status 1).
USER_ERRNOS = frozenset(
    {
        errno.EACCES,
        errno.EPERM,
        errno.ENOENT,
        errno.ENOTDIR,
        errno.EISDIR,
        errno.ENAMETOOLONG,
        errno.EROFS,
        errno.ELOOP,
        errno.EEXIST,
        errno.ENXIO,
        errno.EINVAL,
    }
)
_COPY_BYTES = 1 << 20
#: Errors of a write that names no file: charged to the output written last.
_WRITE_ERRNOS = frozenset({errno.ENOSPC, errno.EFBIG, errno.EDQUOT, errno.EIO})


def _file_mode() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


_FILE_MODE = _file_mode()


def os_error(what: str, exc: OSError) -> PlasmaFcsError:
    """The one-line error for an OS failure on ``what`` (e.g. ``"--out: 'h.csv'"``).

    `InputError` if the path is at fault (permissions, missing folder, name too long),
    `EnvironmentFailure` otherwise (a full disk, a file-size limit, an I/O error).
    """
    reason = exc.strerror or str(exc) or type(exc).__name__
    kind = InputError if exc.errno in USER_ERRNOS else EnvironmentFailure
    name, _, path = what.rpartition(": ")
    return kind(
        f"{name}: cannot write {path} ({reason})" if name else f"cannot write {path} ({reason})"
    )


def describe_path(name: str, path: Path) -> str:
    """``--out: 'h.csv'`` style: the output's name, then its path (shortened if very long)."""
    text = str(path)
    if len(text) > 80:  # a 256-character name would swamp the line
        text = text[:38] + "..." + text[-38:]
    return f"{name}: {text!r}" if name != str(path) else repr(text)


def fsync_file(path: Path) -> None:
    """Flush a closed file's data to disk (before it is renamed into place)."""
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def fsync_folder(folder: Path) -> None:
    """Flush a folder's entries to disk (after a rename into it); best effort."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def replace_atomically(path: Path, data: bytes | str, name: str | None = None) -> None:
    """Write ``data`` to ``path`` whole or not at all (a synced temporary file and a rename).

    ``name`` is how errors call the file (default: its path).
    """
    path = Path(path)
    label = name if name is not None else str(path)
    with OutputFiles({label: path}) as files:
        mode = "wb" if isinstance(data, bytes) else "w"
        with open(files.temporary(label), mode) as handle:
            handle.write(data)
        files.commit()


class OutputFiles:
    """Temporary files for a set of named outputs, put into place on `commit`.

    Parameters
    ----------
    targets : dict
        Output name (e.g. ``"--out"``, used in error messages) -> final path; None entries are
        ignored.

    Raises
    ------
    InputError
        If a target is a folder, a socket or a block device, its folder does not exist or cannot
        be written, its name is too long, or two targets name the same file.
    EnvironmentFailure
        If a temporary cannot be made for a reason of the machine's (e.g. no space left), or, on
        leaving the ``with`` block, if writing an output failed so.

    Examples
    --------
    >>> with OutputFiles({"--out": "h.csv"}) as files:            # doctest: +SKIP
    ...     files.temporary("--out").write_text("time_s\\n0\\n")
    ...     files.commit()
    """

    def __init__(self, targets: dict[str, Path | str | None]) -> None:
        self._final: dict[str, Path] = {}  # where the content goes (a link's target, resolved)
        self._shown: dict[str, Path] = {}  # the path as the user gave it
        self._stream: set[str] = set()  # names whose target is a device or a FIFO
        self._temp: dict[str, Path] = {}
        seen: dict[str, str] = {}
        try:
            for name, target in targets.items():
                if target is None:
                    continue
                if str(target) == "":
                    raise InputError(f"{name} must name a file, got ''")
                text = os.fspath(target)
                if text.endswith(("/", os.sep)) or os.path.basename(text) in (".", ".."):
                    # pathlib drops a trailing '/' ('dir/' -> 'dir'): refuse before it does
                    raise InputError(
                        f"{name} must be a file path, got {text!r}, which names a folder"
                    )
                shown = Path(target)
                final, streaming = self._classify(name, shown)
                key = os.path.realpath(final)
                if key in seen and not (streaming and stat.S_ISCHR(os.stat(final).st_mode)):
                    raise InputError(
                        f"{seen[key]} and {name} name the same file "
                        f"{str(shown)!r}; give each its own"
                    )
                seen[key] = name
                self._shown[name], self._final[name] = shown, final
                folder = None if streaming else final.parent
                try:
                    handle, temp = tempfile.mkstemp(
                        prefix=f".{final.name[:_TEMP_STEM_CHARS]}.", suffix=".part", dir=folder
                    )
                except OSError as exc:
                    raise os_error(describe_path(name, shown), exc) from None
                os.close(handle)
                os.chmod(temp, _FILE_MODE)  # mkstemp makes 0600; outputs get the usual mode
                if streaming:
                    self._stream.add(name)
                self._temp[name] = Path(temp)
        except BaseException:
            self.discard()
            raise

    @staticmethod
    def _classify(name: str, shown: Path) -> tuple[Path, bool]:
        """Where the content of ``shown`` goes, and whether it is streamed (device, FIFO)."""
        what = describe_path(name, shown)
        try:
            info = os.stat(shown)  # follows links
        except FileNotFoundError:
            info = None
        except OSError as exc:
            if exc.errno == errno.ENAMETOOLONG:
                raise InputError(
                    f"{name}: the name {describe_path(str(shown), shown)} is too long "
                    f"for the file system ({exc.strerror})"
                ) from None
            raise os_error(what, exc) from None
        if info is not None and stat.S_ISDIR(info.st_mode):
            raise InputError(f"{name} must be a file path, got the folder {str(shown)!r}")
        if info is not None and (stat.S_ISCHR(info.st_mode) or stat.S_ISFIFO(info.st_mode)):
            return shown, True
        if info is not None and not stat.S_ISREG(info.st_mode):
            raise InputError(
                f"{name}: {str(shown)!r} is neither a file nor a device or FIFO that can be written"
            )
        # a regular file, or nothing yet: the rename goes to the real file a link points to
        final = Path(os.path.realpath(shown)) if os.path.islink(shown) else shown
        folder = final.parent if str(final.parent) else Path(".")
        try:
            folder_ok = folder.is_dir()
        except OSError as exc:
            raise os_error(what, exc) from None
        if not folder_ok:
            raise InputError(f"{name}: folder {str(folder)!r} does not exist")
        if len(os.fsencode(final.name)) > 255:
            raise InputError(
                f"{name}: the name {describe_path(str(shown), shown)} is too long "
                "for the file system (more than 255 bytes)"
            )
        return final, False

    def temporary(self, name: str) -> Path:
        """The temporary path to write output ``name`` to."""
        return self._temp[name]

    def commit(self) -> None:
        """Put every temporary into place (synced rename, or a copy into a device or FIFO)."""
        for name, temp in list(self._temp.items()):
            final = self._final[name]
            try:
                if name in self._stream:
                    self._copy_into(temp, final)
                    temp.unlink()
                else:
                    fsync_file(temp)
                    os.replace(temp, final)
                    fsync_folder(final.parent if str(final.parent) else Path("."))
            except OSError as exc:
                raise os_error(describe_path(name, self._shown[name]), exc) from None
            del self._temp[name]

    @staticmethod
    def _copy_into(temp: Path, final: Path) -> None:
        # O_WRONLY alone: never create, truncate or replace a device or a FIFO
        fd = os.open(final, os.O_WRONLY)
        try:
            with open(temp, "rb") as source:
                while block := source.read(_COPY_BYTES):
                    view = memoryview(block)
                    while view:
                        view = view[os.write(fd, view) :]
        finally:
            os.close(fd)

    def discard(self) -> None:
        """Remove the temporaries that were not committed."""
        for temp in self._temp.values():
            try:
                temp.unlink()
            except FileNotFoundError:
                pass
        self._temp.clear()

    def _failed_output(self, exc: OSError) -> str | None:
        """The output an OS error arose on: the one it names, else (a write error that names no
        file, e.g. ENOSPC inside a writer) the last one written to; None if not a write's."""
        for name, temp in self._temp.items():
            if str(temp) in (str(exc.filename), str(exc.filename2)):
                return name
        if exc.filename is not None or exc.errno not in _WRITE_ERRNOS:
            return None  # some other file's trouble: reported as it is
        newest, when = None, -1
        for name, temp in self._temp.items():
            try:
                mtime = temp.stat().st_mtime_ns
            except OSError:
                continue
            if mtime > when:
                newest, when = name, mtime
        return newest

    def __enter__(self) -> OutputFiles:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        try:
            if isinstance(exc, OSError) and self._temp:
                name = self._failed_output(exc)
                if name is not None:
                    raise os_error(describe_path(name, self._shown[name]), exc) from None
        finally:
            self.discard()
