"""Reaching a Dask scheduler, and turning every Dask failure into one line.

Before a study is described to a cluster:

1. the address must be ``tcp://HOST:PORT`` (or ``HOST:PORT``); ``tls://`` needs a security
   configuration that plasma-fcs does not take, and anything else (``inproc://``, ``http://``, a
   path after the port, spaces, an empty string) is refused at once;
2. a TCP connection must open, and the server must speak first within the timeout, as a Dask
   scheduler does (its handshake): a dashboard, an HTTP server or any silent port is refused
   instead of waited on forever;
3. the client connects, and a first worker must join, both within the timeout;
4. one worker must import plasma_fcs and load the model.

`ClusterFailure` (exit status 1) is what a cluster that fails mid-study becomes: the scheduler
dying, a worker killed too often (KilledWorker), a lost connection. The finished chunks stay on
disk and ``--resume`` continues.
"""

from __future__ import annotations

import re
import socket
import time

from plasma_fcs.errors import EnvironmentFailure, InputError, PlasmaFcsError

__all__ = [
    "close",
    "ClusterFailure",
    "connect",
    "parse_address",
    "POLL_S",
    "run_on_cluster",
    "SCHEDULER_TIMEOUT_RANGE_S",
    "SCHEDULER_TIMEOUT_S",
    "WATCH_S",
]

#: Default time to reach a scheduler, to see its first worker and to hear from that worker, s.
SCHEDULER_TIMEOUT_S = 10.0
SCHEDULER_TIMEOUT_RANGE_S = (0.0, 3600.0)
#: How often the study loop looks for finished chunks, and asks the cluster about its workers, s.
POLL_S = 0.05
WATCH_S = 1.0
_ADDRESS = re.compile(
    r"^(?:tcp://)?(?P<host>\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9_.-]+):(?P<port>\d{1,5})$"
)
_FORM = "tcp://HOST:PORT, e.g. tcp://127.0.0.1:8786"
#: What the probe of a worker runs there: the package's import and one model load.
_PROBE = (
    "from plasma_fcs.runs.simulate import nominal_authority_rad_s2\nnominal_authority_rad_s2(12.0)"
)


class ClusterFailure(EnvironmentFailure):
    """The Dask cluster failed during a study (scheduler lost, worker killed, connection lost)."""


def parse_address(address: str) -> tuple[str, str, int]:
    """``(tcp://HOST:PORT, HOST, PORT)`` of a scheduler address, or `InputError`.

    Examples
    --------
    >>> parse_address("127.0.0.1:8786")
    ('tcp://127.0.0.1:8786', '127.0.0.1', 8786)
    """
    text = str(address)
    if text.startswith("tls://"):
        raise InputError(
            f"scheduler: tls:// needs a TLS security configuration, which "
            f"plasma-fcs does not take; give {_FORM}"
        )
    match = _ADDRESS.match(text)
    if not match or not 1 <= int(match["port"]) <= 65535:
        raise InputError(f"scheduler must be {_FORM}, got {text!r}")
    host = match["host"].strip("[]")
    return f"tcp://{match['host']}:{int(match['port'])}", host, int(match["port"])


def _probe_socket(host: str, port: int, timeout_s: float, address: str) -> None:
    """A connection opens and the server speaks first (Dask's handshake), within the timeout."""
    deadline = time.monotonic() + timeout_s
    try:
        with socket.create_connection((host, port), timeout=timeout_s) as sock:
            sock.settimeout(max(0.01, deadline - time.monotonic()))
            try:
                first = sock.recv(1)
            except TimeoutError:
                raise InputError(
                    f"scheduler: {address!r} accepts connections but does not "
                    f"answer like a Dask scheduler within {timeout_s:g} s (a "
                    "dashboard or HTTP port?); give the scheduler's own port"
                ) from None
            if not first:
                raise InputError(
                    f"scheduler: {address!r} closed the connection at once; it is "
                    "not a Dask scheduler"
                )
    except OSError as exc:
        reason = exc.strerror or str(exc) or type(exc).__name__
        raise InputError(f"scheduler: cannot reach {address!r} ({reason})") from None


def connect(address: str, timeout_s: float = SCHEDULER_TIMEOUT_S):
    """A connected `distributed.Client` with at least one worker that can fly a run.

    Raises
    ------
    InputError
        A malformed address, or one where no Dask scheduler answers.
    EnvironmentFailure
        No worker joins within the timeout, or the workers cannot import plasma_fcs or load
        the model.
    """
    try:
        from distributed import Client
    except ImportError:
        raise InputError(
            "scheduler needs dask.distributed: pip install 'plasma-fcs[cluster]'"
        ) from None
    url, host, port = parse_address(address)
    _probe_socket(host, port, timeout_s, address)
    _quiet_logs()
    try:
        client = Client(url, timeout=timeout_s, set_as_default=False)
    except Exception as exc:  # noqa: BLE001 - OSError, TimeoutError, CommClosedError, ...
        _restore_logs()
        raise InputError(f"scheduler: cannot connect to {address!r} ({_reason(exc)})") from None
    try:
        try:
            client.wait_for_workers(1, timeout=timeout_s)
        except Exception:  # noqa: BLE001 - TimeoutError, and whatever a dying scheduler gives
            raise EnvironmentFailure(
                f"scheduler: {address!r} has no workers after "
                f"{timeout_s:g} s; start one (dask worker {url}) or raise "
                "scheduler_timeout_s"
            ) from None
        try:
            client.submit(exec, _PROBE, {}, pure=False).result(timeout=timeout_s)
        except PlasmaFcsError as exc:
            raise type(exc)(
                f"scheduler: a worker of {address!r} cannot load the model: {exc}"
            ) from None
        except ImportError as exc:
            raise EnvironmentFailure(
                f"scheduler: a worker of {address!r} cannot import "
                f"plasma_fcs ({_reason(exc)}); install plasma-fcs where "
                "the workers run"
            ) from None
        except Exception as exc:  # noqa: BLE001
            raise EnvironmentFailure(
                f"scheduler: a worker of {address!r} did not fly a test "
                f"run within {timeout_s:g} s ({_reason(exc)})"
            ) from None
    except BaseException:
        close(client)
        raise
    return client


def close(client) -> None:
    """Close a client without letting a dead scheduler turn the close into a traceback."""
    try:
        client.close(timeout=2)
    except Exception:  # noqa: BLE001 - the scheduler may be gone: nothing to tell it
        pass
    finally:
        _restore_logs()


#: Dask's loggers that report a lost scheduler or worker themselves, with tracebacks; while a
#: study runs, the failure is ours to report, in one line.
_DASK_LOGGERS = (
    "distributed",
    "distributed.client",
    "distributed.core",
    "distributed.comm",
    "distributed.utils",
    "distributed.batched",
)
_SAVED_LEVELS: dict[str, int] = {}


def _quiet_logs() -> None:
    import logging

    for name in _DASK_LOGGERS:
        logger = logging.getLogger(name)
        _SAVED_LEVELS.setdefault(name, logger.level)
        logger.setLevel(logging.CRITICAL + 1)


def _restore_logs() -> None:
    import logging

    for name, level in _SAVED_LEVELS.items():
        logging.getLogger(name).setLevel(level)
    _SAVED_LEVELS.clear()


def _reason(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def run_on_cluster(
    client, pending, chunks, finished, execute, timeout_s: float = SCHEDULER_TIMEOUT_S
) -> None:
    """Fly the pending chunks on the cluster; any Dask failure becomes a `ClusterFailure`.

    The cluster is asked about its workers every `WATCH_S` while nothing completes: a scheduler
    that died fails at once, and a cluster left without workers for ``timeout_s`` fails too
    (instead of waiting for a worker that may never come).
    """
    import uuid

    from distributed import as_completed

    token = uuid.uuid4().hex[:8]
    futures = {}
    try:
        for i in pending:
            futures[
                client.submit(execute, chunks[i], pure=False, key=f"plasma-fcs-{token}-chunk-{i}")
            ] = i
        completed = as_completed(list(futures), loop=client.loop)
        alone_since, last_watch = None, time.monotonic()
        while not completed.is_empty():
            batch = completed.next_batch(block=False)
            for future in batch:
                finished(futures[future], future.result())
            if batch:
                alone_since = None
                continue
            time.sleep(POLL_S)
            if time.monotonic() - last_watch < WATCH_S:
                continue
            last_watch = time.monotonic()
            if client.nthreads():
                alone_since = None
            elif alone_since is None:
                alone_since = last_watch
            elif last_watch - alone_since > timeout_s:
                raise ClusterFailure(f"the Dask cluster has had no workers for {timeout_s:g} s")
    except (PlasmaFcsError, KeyboardInterrupt):
        _cancel(client, futures)
        raise
    except Exception as exc:  # noqa: BLE001 - KilledWorker, CancelledError, CommClosedError, ...
        _cancel(client, futures)
        raise ClusterFailure(f"the Dask cluster failed ({_reason(exc)})") from None
    except BaseException:
        _cancel(client, futures)
        raise


def _cancel(client, futures) -> None:
    try:
        client.cancel(list(futures))
    except Exception:  # noqa: BLE001 - a dead scheduler cannot be told
        pass
