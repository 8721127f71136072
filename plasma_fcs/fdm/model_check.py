"""Load the model once in a child process before the real work: a crash there is a clear error.

JSBSim throws some of its own exceptions from places the Python binding cannot catch (a
non-number in the initial-condition file ends in ``std::terminate``): the process aborts with
SIGABRT, without a Python traceback, leaving the study hanging or a temporary file behind. Loading
the model first in a forked child turns that into a `JSBSimError` carrying JSBSim's own message,
before any output is reserved or any worker is started. It costs one model load per command.
"""

from __future__ import annotations

import os
import signal
import threading
from functools import lru_cache

from plasma_fcs.errors import JSBSimError
from plasma_fcs.vehicles.builtin import choose
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = ["ensure_model_loads"]


def ensure_model_loads(aircraft: str | Vehicle | None = None) -> None:
    """Raise `JSBSimError` if loading the rig vehicle's model would crash the process.

    Only the main thread of a process checks (forking a thread of a Dask worker is unsafe), once
    per process and vehicle; where ``os.fork`` does not exist the check is skipped.

    Parameters
    ----------
    aircraft : str or Vehicle, optional
        The rig vehicle (`plasma_fcs.vehicles.builtin`); default the paper's rig.

    Examples
    --------
    >>> ensure_model_loads()   # the packaged model loads: nothing happens
    """
    if hasattr(os, "fork") and threading.current_thread() is threading.main_thread():
        _check_once(choose(aircraft))


@lru_cache(maxsize=16)
def _check_once(vehicle: Vehicle) -> None:
    read_fd, write_fd = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: load the model, say nothing, report by the exit status only
        code = 0
        try:
            os.close(read_fd)
            os.dup2(write_fd, 2)  # JSBSim's dying words go to the parent
            from plasma_fcs.fdm.rig import Rig

            Rig(
                alpha_deg=12.0,
                airspeed_m_s=vehicle.reference_airspeed_m_s,
                dt_s=0.001,
                aircraft=vehicle,
            )
        except BaseException:  # noqa: BLE001 - a Python error is reported by the parent's own load
            code = 3
        os._exit(code)
    os.close(write_fd)
    with os.fdopen(read_fd, "rb") as pipe:
        said = pipe.read(65536).decode(errors="replace")
    _, status = os.waitpid(pid, 0)
    if os.WIFSIGNALED(status):
        lines = [line.strip() for line in said.splitlines() if line.strip()]
        what = [line.split("what():", 1)[1].strip() for line in lines if "what():" in line]
        detail = what[-1] if what else (lines[-1] if lines else "no message")
        name = signal.Signals(os.WTERMSIG(status)).name
        _check_once.cache_clear()  # the next call checks again (e.g. after the file is fixed)
        raise JSBSimError(f"JSBSim crashed ({name}) while loading the model: {detail}")
