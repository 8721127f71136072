"""Stock JSBSim scripts run as the stock runner would, outputs whole or not at all."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import jsbsim

from plasma_fcs.errors import InputError, JSBSimError
from plasma_fcs.fdm.door import _CapturingLogger
from plasma_fcs.vehicles.resources import jsbsim_root

__all__ = ["run_script"]


def run_script(
    script: Path, output_dir: Path, *, root: Path | None = None, verbose: bool = False
) -> list[Path]:
    """Run a JSBSim ``<runscript>`` as the stock runner would, at the script's own dt.

    The script's ``<output>`` files are written into a temporary folder inside ``output_dir``
    and moved into ``output_dir`` only when the run has finished, so no reader sees a half-written
    file and an error leaves nothing behind.

    Parameters
    ----------
    script : Path
        The script file.
    output_dir : Path
        Existing folder for the script's output files.
    root : Path, optional
        JSBSim root (default: the packaged one).
    verbose : bool
        Echo JSBSim's console output to stderr.

    Returns
    -------
    list of Path
        The output files written.

    Raises
    ------
    JSBSimError
        If JSBSim fails to load or run the script, or logs an error.
    """
    from plasma_fcs.fdm.script_check import check_output, script_plan
    from plasma_fcs.outputs import OutputFiles

    plan = script_plan(script)  # a script that would never end is refused before it starts
    logger = _CapturingLogger(verbose)
    jsbsim.set_logger(logger)
    if not verbose:
        jsbsim.FGJSBBase().debug_lvl = 0
    output_dir = Path(output_dir).resolve()
    rates = dict(plan.outputs)
    # the outputs are reserved first: a folder or socket in the way fails before the run
    key = {name: f"--out ({name})" for name in rates}  # how errors call each output
    with OutputFiles({key[name]: output_dir / name for name in rates}) as reserved:
        try:
            staging_dir = tempfile.TemporaryDirectory(prefix=".plasma-fcs-", dir=output_dir)
        except OSError as exc:
            raise InputError(
                f"output_dir: cannot write to {str(output_dir)!r} ({exc.strerror})"
            ) from None
        with staging_dir as staging:
            fdm = jsbsim.FGFDMExec(str(root if root is not None else jsbsim_root()))
            fdm.set_output_path(staging)
            try:
                if not fdm.load_script(str(Path(script).resolve())):
                    raise JSBSimError(
                        f"JSBSim could not load the script {str(script)!r}: "
                        + "; ".join(logger.errors)
                    )
                if not fdm.run_ic():
                    raise JSBSimError(
                        "JSBSim failed to initialise the script: " + "; ".join(logger.errors)
                    )
                while fdm.run():
                    pass
                end_time = fdm.get_sim_time()
            except jsbsim.BaseError as exc:
                raise JSBSimError(f"JSBSim failed on the script {str(script)!r}: {exc}") from None
            if logger.errors:
                raise JSBSimError(
                    f"JSBSim reported an error in {str(script)!r}: " + "; ".join(logger.errors)
                )
            del fdm  # closes the output files
            produced = sorted(Path(staging).iterdir())
            for path in produced:  # JSBSim ignores write errors: check before anything moves
                check_output(path, end_time, rates.get(path.name, 0.0), plan.dt_s)
            written = []
            for path in produced:
                if path.name not in rates:  # an output the plan did not name
                    continue
                shutil.move(path, reserved.temporary(key[path.name]))
                written.append(output_dir / path.name)
            reserved.commit()
    return written
