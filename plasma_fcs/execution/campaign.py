"""Many runs, in parallel, reproducible, safe to interrupt.

A campaign is a list of `RunSpec`s cut into chunks. Each finished chunk is written at once, whole
(a temporary file and a rename), to ``OUT/chunks/``; a study killed at any moment keeps every
finished chunk, and the same command with ``--resume`` flies only the missing ones. ``OUT/study.json``
records what the study is, so a resume into a folder that holds a different study is refused.

The chunk size depends on the number of runs only, never on the worker count, and each run's
random numbers come from (seed, run index): results are the same for 1 or N workers, local
processes or a Dask cluster, in any completion order.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import multiprocessing
import os
import shutil
import signal
import sys
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from plasma_fcs.errors import EnvironmentFailure, InputError, PlasmaFcsError, check_range
from plasma_fcs.execution import cluster
from plasma_fcs.execution.progress import Progress, study_label
from plasma_fcs.execution.runner import execute_chunk, take_tally
from plasma_fcs.execution.spec import RunSpec
from plasma_fcs.fdm.model_check import ensure_model_loads
from plasma_fcs.outputs import describe_path, os_error, replace_atomically

__all__ = [
    "chunk_size_for",
    "CHUNKS",
    "CHUNKS_PER_STUDY",
    "die_with_parent",
    "end_workers",
    "Execution",
    "folder_lock",
    "FORMAT_VERSION",
    "Interrupted",
    "local_pool",
    "MANIFEST",
    "MAX_CHUNK_RUNS",
    "MAX_WORKERS",
    "POLL_S",
    "PR_SET_PDEATHSIG",
    "prepare_out_dir",
    "run_campaign",
    "WORKER_EXIT_S",
    "worker_signals",
    "WorkerLost",
]

MANIFEST = "study.json"
CHUNKS = "chunks"
FORMAT_VERSION = 1
#: Chunks per study, about: enough for load balancing and fine-grained resume, few enough that
#: the per-chunk cost (inter-process transfer, one file) stays small against the runs.
CHUNKS_PER_STUDY = 50
MAX_CHUNK_RUNS = 500
#: Worker processes a campaign may ask for: each is a process with its own JSBSim and model, and
#: a study has about `CHUNKS_PER_STUDY` chunks to share out, so more only costs memory.
MAX_WORKERS = 256


@dataclass(frozen=True)
class Execution:
    """How to run a campaign.

    Parameters
    ----------
    workers : int or None
        Local worker processes; None: all cores. 1 runs in this process.
    scheduler : str or None
        Address of an existing Dask distributed scheduler (``tcp://host:port``); overrides
        ``workers``.
    resume : bool
        Continue the study already in the output folder.
    force : bool
        Replace the study already in the output folder (its finished runs are deleted).
    progress : bool or None
        Show progress on stderr (a bar on a terminal, a line every 10 % or 10 s elsewhere);
        None: show it. The CLI turns it off under ``--json``.
    scheduler_timeout_s : float
        How long to wait for the scheduler, its first worker and that worker's test run, s, in
        (0, 3600] (`plasma_fcs.execution.cluster`).

    Examples
    --------
    >>> Execution(workers=2, progress=False).workers
    2
    >>> Execution(resume=True, force=True)
    Traceback (most recent call last):
    ...
    plasma_fcs.errors.InputError: resume=True and force=True exclude each other: ...
    """

    workers: int | None = None
    scheduler: str | None = None
    resume: bool = False
    progress: bool | None = None
    force: bool = False
    scheduler_timeout_s: float = cluster.SCHEDULER_TIMEOUT_S

    def __post_init__(self) -> None:
        if self.workers is not None and (
            isinstance(self.workers, bool)
            or not isinstance(self.workers, int)
            or not 1 <= self.workers <= MAX_WORKERS
        ):
            raise InputError(
                f"workers must be an integer in [1, {MAX_WORKERS}] or None, got "
                f"{self.workers!r} (each worker is a process with its own JSBSim, and a study "
                f"has about {CHUNKS_PER_STUDY} chunks to share out)"
            )
        if self.resume and self.force:
            raise InputError(
                "resume=True and force=True exclude each other: continue the study "
                "in the folder, or replace it"
            )
        check_range(
            "scheduler_timeout_s",
            self.scheduler_timeout_s,
            *cluster.SCHEDULER_TIMEOUT_RANGE_S,
            low_open=True,
        )
        if self.scheduler is not None:
            cluster.parse_address(self.scheduler)  # a malformed address fails at once


class Interrupted(PlasmaFcsError):
    """The campaign was interrupted; the finished chunks are on disk."""

    def __init__(self, out_dir: Path | None, done: int, total: int) -> None:
        if out_dir is None:
            text = f"interrupted after {done} of {total} runs (kept in memory only: none saved)"
        else:
            text = (
                f"interrupted: {done} of {total} runs are saved in {out_dir}; "
                "run it again with resume=True to finish"
            )
        super().__init__(text)
        self.out_dir, self.done, self.total = out_dir, done, total


def chunk_size_for(n_runs: int) -> int:
    """Runs per chunk: a function of the number of runs only (so resume and determinism hold)."""
    return max(1, min(MAX_CHUNK_RUNS, math.ceil(n_runs / CHUNKS_PER_STUDY)))


def prepare_out_dir(out_dir: Path, name: str = "out_dir") -> Path:
    """Create the output folder if needed (its parent must exist); return it."""
    if str(out_dir) == "":
        raise InputError(f"{name} must name a folder, got ''")
    out_dir = Path(out_dir)
    try:
        if out_dir.exists() and not out_dir.is_dir():
            raise InputError(f"{name} must be a folder, got the file {str(out_dir)!r}")
        if not out_dir.exists():
            if not out_dir.parent.is_dir():
                raise InputError(f"{name}: folder {str(out_dir.parent)!r} does not exist")
            out_dir.mkdir()
    except OSError as exc:  # a name too long, a full disk, no permission
        raise os_error(describe_path(name, out_dir), exc) from None
    if not os.access(out_dir, os.W_OK):
        raise InputError(f"{name}: cannot write to {str(out_dir)!r}")
    return out_dir


def run_campaign(
    out_dir: Path | None,
    kind: str,
    parameters: dict,
    specs: Sequence[RunSpec],
    execution: Execution,
) -> dict[str, pd.DataFrame]:
    """Fly every spec (or the missing ones, on resume) and return the assembled tables.

    Parameters
    ----------
    out_dir : Path or None
        The study's output folder (created if needed); None keeps the runs in memory only (no
        resume after an interruption).
    kind : str
        Study name (``"montecarlo"``, ...), recorded in the manifest.
    parameters : dict
        JSON-able description of the study, recorded in the manifest and compared on resume.
    specs : sequence of RunSpec
        The runs, ``specs[i].index == i``.
    execution : Execution

    Returns
    -------
    dict of pandas.DataFrame
        ``"metrics"`` (one row per run), and ``"history"`` / ``"tracking"`` when the runs keep
        them, in spec order.

    Raises
    ------
    Interrupted
        On Ctrl-C or SIGTERM; the finished chunks stay on disk.
    InputError
        If the folder holds another study, or a resume does not match it.
    """
    ensure_model_loads()  # a model that crashes JSBSim fails here, not in every worker
    client = None
    if execution.scheduler is not None:  # before any file
        client = cluster.connect(execution.scheduler, execution.scheduler_timeout_s)
    try:
        return _run(out_dir, kind, parameters, specs, execution, client)
    finally:
        if client is not None:
            cluster.close(client)


def _run(out_dir, kind, parameters, specs, execution, client) -> dict[str, pd.DataFrame]:
    chunk_size = chunk_size_for(len(specs))
    chunks = [list(specs[i : i + chunk_size]) for i in range(0, len(specs), chunk_size)]
    if out_dir is None:
        if execution.resume:
            raise InputError("resume=True needs out_dir: the folder of the study to continue")
        return _fly(None, kind, specs, chunks, execution, client)
    out_dir = prepare_out_dir(out_dir, "out_dir")
    manifest = {
        "kind": kind,
        "parameters": parameters,
        "runs": len(specs),
        "chunk_size": chunk_size,
        "format_version": FORMAT_VERSION,
    }
    manifest = json.loads(json.dumps(manifest))  # the form it takes on disk
    with folder_lock(out_dir):  # one flight per study folder at a time, before any file changes
        _check_manifest(out_dir, manifest, execution.resume, execution.force)
        return _fly(out_dir, kind, specs, chunks, execution, client)


def _fly(out_dir, kind, specs, chunks, execution, client) -> dict[str, pd.DataFrame]:
    if out_dir is None:  # in memory: nothing to resume, nothing kept after an interruption
        memory: dict[int, dict] = {}
        pending = list(range(len(chunks)))

        def store(i: int, tables: dict) -> None:
            memory[i] = tables

        def saved() -> int:
            return sum(len(chunks[i]) for i in memory)

        def assemble() -> dict[str, pd.DataFrame]:
            return _assemble([memory[i] for i in range(len(chunks))])
    else:
        chunk_dir = out_dir / CHUNKS
        chunk_dir.mkdir(exist_ok=True)
        for stale in [*chunk_dir.glob("*.part"), *out_dir.glob(".*.part")]:
            stale.unlink()  # left by a kill in the middle of a write (a chunk or a final output)
        paths = [chunk_dir / f"chunk-{i:06d}.npz" for i in range(len(chunks))]
        resumed: dict[int, dict] = {}  # the chunks read by the check, not read again
        for i, path in enumerate(paths):
            if not path.exists():
                continue
            problem, tables = _checked_chunk(path, len(chunks[i]))
            if problem is None:
                resumed[i] = tables
            else:
                print(
                    f"plasma-fcs: {CHUNKS}/{path.name} is unreadable ({problem}); flying its "
                    f"{len(chunks[i])} runs again",
                    file=sys.stderr,
                )
                path.unlink()
        pending = [i for i, path in enumerate(paths) if not path.exists()]

        def store(i: int, tables: dict) -> None:
            _write_chunk(paths[i], tables)

        def saved() -> int:
            return sum(len(chunks[i]) for i, path in enumerate(paths) if path.exists())

        def assemble() -> dict[str, pd.DataFrame]:
            return _assemble([resumed.pop(i, None) or _read_chunk(p) for i, p in enumerate(paths)])

    done_runs = len(specs) - sum(len(chunks[i]) for i in pending)
    nominal = sum(1 for spec in specs if spec.label == "nominal")
    progress = Progress(
        len(specs),
        done_runs,
        enabled=execution.progress,
        # a search (`plasma_fcs.runs.gust_searches`) flies several runs as one job
        label=study_label(
            kind, len(specs), nominal, sum(1 for spec in specs if getattr(spec, "is_search", False))
        ),
    )

    def finished(i: int, tables: dict) -> None:
        take_tally(tables)
        store(i, tables)
        progress.advance(len(chunks[i]))

    previous = signal.getsignal(signal.SIGTERM)
    signal.signal(signal.SIGTERM, _raise_interrupt)
    try:
        if client is not None:
            cluster.run_on_cluster(
                client, pending, chunks, finished, execute_chunk, execution.scheduler_timeout_s
            )
        else:
            _run_local(execution.workers or os.cpu_count() or 1, pending, chunks, finished)
    except KeyboardInterrupt:
        progress.close()
        raise Interrupted(out_dir, saved(), len(specs)) from None
    except EnvironmentFailure as exc:
        progress.close()
        where = "kept nowhere (no out_dir)" if out_dir is None else f"saved in {out_dir}"
        raise type(exc)(
            f"{exc}; {saved()} of {len(specs)} runs are {where}; once the cause is "
            "fixed, run the study again with resume=True to finish"
        ) from None
    finally:
        signal.signal(signal.SIGTERM, previous)
    progress.close()
    return assemble()


@contextlib.contextmanager
def folder_lock(folder: Path, name: str = "out_dir", what: str = "this study"):
    """Hold an exclusive lock on ``folder`` itself, or refuse: two processes must not write the
    same study (or report) at once.

    The lock sits on the folder, not on a file in it, so that ``force=True`` (which replaces the
    manifest and the chunks) can neither remove it nor get past it: it is taken before anything
    in the folder is read, deleted or written, and it leaves no file behind.

    Raises
    ------
    InputError
        If another process holds the lock.
    """
    try:
        import fcntl
    except ImportError:  # not POSIX: no lock
        yield
        return
    try:
        handle = os.open(folder, os.O_RDONLY)
    except OSError as exc:
        raise os_error(describe_path(name, folder), exc) from None
    try:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise InputError(
                f"{name} {str(folder)!r} is in use by another plasma-fcs run of {what}; wait "
                "for it to end (or stop it) and run again"
            ) from None
        yield
    finally:
        os.close(handle)


def _checked_chunk(path: Path, n_runs: int) -> tuple[str | None, dict | None]:
    """Why a saved chunk cannot be used (truncated, empty, garbage, wrong size), or None; and
    the chunk's tables when it can (a resume reads each chunk once)."""
    try:
        tables = _read_chunk(path)
        metrics = tables["metrics"]
        lengths = {len(v) for v in metrics.values()}
        # a run may keep several rows, all of its index (the free-flight envelope: one per
        # criterion graded); the runs are counted by their indices, else one row each
        runs = len(set(metrics["index"].tolist())) if "index" in metrics else min(lengths)
    except KeyError:
        return "no metrics table", None
    except Exception as exc:  # noqa: BLE001 - BadZipFile, EOFError, ValueError, OSError, ...
        return f"{type(exc).__name__}: {' '.join(str(exc).split()) or 'no detail'}", None
    if len(lengths) != 1 or runs != n_runs:
        return f"{sorted(lengths)} metrics rows of {runs} runs instead of {n_runs}", None
    return None, tables


def _raise_interrupt(signum, frame):
    raise KeyboardInterrupt


def _check_manifest(out_dir: Path, manifest: dict, resume: bool, force: bool = False) -> None:
    path = out_dir / MANIFEST
    if path.exists() and force:
        # replace this study only: its manifest and its chunks, nothing else in the folder
        shutil.rmtree(out_dir / CHUNKS, ignore_errors=True)
        path.unlink()
    if path.exists():
        try:
            existing = json.loads(path.read_text())
        except (OSError, ValueError):
            existing = None
        if not resume:
            raise InputError(
                f"out_dir {str(out_dir)!r} already holds a study; pass resume=True "
                "to continue it, force=True to replace it, or choose another folder"
            )
        if existing != manifest:
            raise InputError(
                f"resume=True: {str(out_dir)!r} holds a different study "
                f"({(existing or {}).get('kind', 'unreadable')}, other parameters); "
                "pass force=True to replace it, or choose another folder"
            )
        return
    if (out_dir / CHUNKS).exists() and not force:
        raise InputError(
            f"out_dir {str(out_dir)!r} holds study chunks but no {MANIFEST}; choose another folder"
        )
    if force:
        shutil.rmtree(out_dir / CHUNKS, ignore_errors=True)
    replace_atomically(path, json.dumps(manifest, indent=2) + "\n")


def _write_chunk(path: Path, tables: dict[str, dict[str, np.ndarray]]) -> None:
    buffer = io.BytesIO()
    np.savez(
        buffer,
        **{
            f"{table}.{name}": values
            for table, columns in tables.items()
            for name, values in columns.items()
        },
    )
    replace_atomically(path, buffer.getvalue())


def _read_chunk(path: Path) -> dict[str, dict[str, np.ndarray]]:
    tables: dict[str, dict[str, np.ndarray]] = {}
    with np.load(path, allow_pickle=False) as data:
        for key in data.files:
            table, name = key.split(".", 1)
            tables.setdefault(table, {})[name] = data[key]
    return tables


def _assemble(parts_in_order: list[dict[str, dict[str, np.ndarray]]]) -> dict[str, pd.DataFrame]:
    parts: dict[str, dict[str, list[np.ndarray]]] = {}
    for chunk in parts_in_order:
        for table, columns in chunk.items():
            for name, values in columns.items():
                parts.setdefault(table, {}).setdefault(name, []).append(values)
    return {
        table: pd.DataFrame({name: np.concatenate(chunks) for name, chunks in columns.items()})
        for table, columns in parts.items()
    }


def worker_signals() -> None:
    """A forked worker's signals: Ctrl-C and the other stop signals go to the whole process
    group, and the parent alone handles them (it ends the workers with SIGTERM, which must end a
    worker quietly, not raise the parent's inherited `Stopped` there and print a traceback)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    for name in ("SIGHUP", "SIGQUIT", "SIGUSR1", "SIGUSR2", "SIGALRM"):
        if hasattr(signal, name):
            signal.signal(getattr(signal, name), signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def _worker_init() -> None:
    worker_signals()
    die_with_parent()
    from plasma_fcs.execution import runner

    runner._thread_rig.cache_clear()  # a forked worker builds its own rigs


def local_pool(workers: int) -> ProcessPoolExecutor:
    """``workers`` local worker processes, forked where the platform forks, each with the
    campaign's signals and rigs of its own (`_worker_init`).

    ProcessPoolExecutor, not multiprocessing.Pool: a Pool never notices a dead worker and waits
    forever; the executor breaks (BrokenProcessPool) and we stop with a clear error."""
    methods = multiprocessing.get_all_start_methods()
    context = multiprocessing.get_context("fork" if "fork" in methods else "spawn")
    return ProcessPoolExecutor(workers, mp_context=context, initializer=_worker_init)


def die_with_parent() -> None:
    """Linux: end this worker when the parent dies (a SIGKILL to the parent must not leave
    workers that print BrokenPipeError tracebacks or fly runs nobody will save)."""
    parent = os.getppid()
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:  # the parent died before prctl took effect
        os._exit(1)


#: prctl(2) option: the signal a process gets when its parent dies.
PR_SET_PDEATHSIG = 1
#: How often the parent looks at which chunks are in flight, s: the worker-loss message names
#: the runs that were in flight at the last look.
POLL_S = 0.2
#: How long a terminated worker may take to exit before it is killed, s.
WORKER_EXIT_S = 5.0


class WorkerLost(EnvironmentFailure):
    """A local worker process died (the OOM killer, a segfault, a JSBSim abort)."""


def _run_local(
    workers: int,
    pending: list[int],
    chunks: list[list[RunSpec]],
    finished: Callable[[int, dict], None],
) -> None:
    if workers == 1 or len(pending) <= 1:
        for i in pending:
            finished(i, execute_chunk(chunks[i]))
        return
    executor = local_pool(min(workers, len(pending)))
    futures = {}
    in_flight: set = set()
    try:
        for i in pending:
            futures[executor.submit(execute_chunk, chunks[i])] = i
        processes = list(getattr(executor, "_processes", {}).values())
        waiting = set(futures)
        while waiting:
            done, waiting = wait(waiting, timeout=POLL_S, return_when=FIRST_COMPLETED)
            for future in sorted(done, key=futures.get):
                error = future.exception()
                if isinstance(error, BrokenProcessPool):
                    flying = sorted(in_flight, key=futures.get) or [future]
                    raise WorkerLost(_lost_message(processes, [chunks[futures[f]] for f in flying]))
                if error is not None:
                    raise error
                in_flight.discard(future)
                finished(futures[future], future.result())
            in_flight |= {f for f in waiting if f.running()}
    except BaseException:
        end_workers(executor)  # an interrupted chunk is flown again on --resume
        raise
    executor.shutdown(wait=True)


def end_workers(executor: ProcessPoolExecutor) -> None:
    """End a process pool stopped early (an error, an interrupt, a lost worker) ourselves:
    terminate its workers, then kill any that has not exited within `WORKER_EXIT_S`.

    The futures are left to the executor, which fails them as broken and lets its thread end
    (cancelling them here first makes that thread raise InvalidStateError and hang exit).
    """
    processes = list(getattr(executor, "_processes", {}).values())
    for process in processes:
        if process.is_alive():
            process.terminate()
    executor.shutdown(wait=False)
    for process in processes:
        process.join(WORKER_EXIT_S)
        if process.is_alive():
            process.kill()


#: How long to wait for a dead worker's exit status, s: the pool sees the death when its pipe
#: closes, which the kernel does before the process's exit status can be collected.
LOST_EXIT_WAIT_S = 2.0


def _lost_message(processes, flying: list[list[RunSpec]]) -> str:
    def dead() -> list[int]:
        return [p.exitcode for p in processes if p.exitcode not in (None, 0, -signal.SIGTERM)]

    deadline = time.monotonic() + LOST_EXIT_WAIT_S
    while not dead() and time.monotonic() < deadline:
        time.sleep(0.01)
    codes = dead()
    how = ""
    if codes and codes[0] < 0:
        try:
            how = f" (killed by {signal.Signals(-codes[0]).name})"
        except ValueError:
            how = f" (signal {-codes[0]})"
    elif codes:
        how = f" (exit status {codes[0]})"
    runs = (
        ", ".join(f"{c[0].index}-{c[-1].index}" if len(c) > 1 else f"{c[0].index}" for c in flying)
        or "unknown"
    )
    return (
        f"a worker process died{how}, e.g. out of memory or a crash in JSBSim, while "
        f"flying the runs {runs}"
    )
