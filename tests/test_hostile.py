"""Hostile inputs and hostile environments (issue 15): each test is one case of the reliability
probe, run through the installed CLI on the real engine, with real files, FIFOs, device nodes,
a real small tmpfs (when root), real killed workers and real loopback sockets.

The rule every test checks: a clear line and the right exit status (2 a user's mistake, 1 the
environment's failure), no traceback, no hang, nothing half-written, and nothing changed outside
the output the command was asked to write.
"""

from __future__ import annotations

import json
import os
import re
import signal
import stat
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

#: Rows of the default simulate history (0 -> 10 deg, dt 1 ms, 2 T* + 1 s = 4.0 s): 4001 rows and
#: a header. Only used to recognise a whole CSV.
HISTORY_HEADER = "time_s,phi_deg,p_deg_s,alpha_deg,target_deg,u,roll_moment_Nm"


def cli(*args, cwd, timeout=300, **kwargs):
    return subprocess.run(
        [sys.executable, "-m", "plasma_fcs", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=timeout,
        **kwargs,
    )


#: A study's progress line on stderr (plasma_fcs.execution.progress, off a terminal): not an error line.
PROGRESS_LINE = re.compile(r"^\w+ \d+ runs( \(\d+ \+ \d+ nominal\))?: \d+/\d+")


def one_line_error(run, status):
    """The run failed with exactly one line on stderr besides its progress lines, no traceback,
    and ``status``."""
    assert run.returncode == status, (run.returncode, run.stderr)
    assert "Traceback" not in run.stderr, run.stderr
    lines = [line for line in run.stderr.strip().splitlines() if not PROGRESS_LINE.match(line)]
    assert len(lines) == 1, run.stderr
    return lines[0]


def no_part_files(folder):
    return [p for p in Path(folder).rglob("*.part")]


def is_whole_history(text):
    lines = text.strip().splitlines()
    return lines[0] == HISTORY_HEADER and len(lines) > 1000 and text.endswith("\n")


# --- 1. --out never replaces devices, FIFOs or symlinks ------------------------------------


def test_out_to_a_device_node_writes_into_it_and_leaves_it_a_device(tmp_path):
    try:
        os.mknod(tmp_path / "mynull", 0o666 | stat.S_IFCHR, os.makedev(1, 3))
        with open(tmp_path / "mynull", "wb") as probe:  # a nodev mount refuses to open it
            probe.write(b"")
    except (PermissionError, OSError):
        pytest.skip("cannot make a usable device node here (needs root on a dev mount)")
    run = cli("simulate", "--out", "mynull", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert stat.S_ISCHR((tmp_path / "mynull").lstat().st_mode)  # before the fix: a 363 KB file
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mynull"]


def test_out_to_a_fifo_streams_the_csv_and_keeps_the_fifo(tmp_path):
    fifo = tmp_path / "f"
    os.mkfifo(fifo)
    received = []
    reader = threading.Thread(target=lambda: received.append(fifo.read_text()), daemon=True)
    reader.start()
    run = cli("simulate", "--out", "f", cwd=tmp_path)
    reader.join(timeout=60)
    assert run.returncode == 0, run.stderr
    assert stat.S_ISFIFO(fifo.lstat().st_mode)
    assert received and is_whole_history(received[0])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f"]


def test_out_through_a_symlink_replaces_the_target_and_keeps_the_link(tmp_path):
    (tmp_path / "real.csv").write_text("old\n")
    (tmp_path / "link.csv").symlink_to("real.csv")
    run = cli("simulate", "--out", "link.csv", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert (tmp_path / "link.csv").is_symlink()
    assert os.readlink(tmp_path / "link.csv") == "real.csv"
    assert is_whole_history((tmp_path / "real.csv").read_text())
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.csv", "real.csv"]


def test_out_through_a_symlink_to_proc_self_fd_1_writes_stdout(tmp_path):
    (tmp_path / "to-stdout").symlink_to("/proc/self/fd/1")
    run = cli("simulate", "--out", "to-stdout", "--json", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert (tmp_path / "to-stdout").is_symlink()
    csv_text, json_line = run.stdout.rsplit("\n", 2)[0] + "\n", run.stdout.splitlines()[-1]
    assert is_whole_history(csv_text)
    assert "arrival_time_s" in json.loads(json_line)


@pytest.mark.parametrize("length", [245, 255])
def test_long_but_valid_file_names_are_accepted(tmp_path, length):
    name = "h" * (length - 4) + ".csv"
    run = cli("simulate", "--out", name, cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert [p.name for p in tmp_path.iterdir()] == [name]


def test_a_256_character_name_is_one_line(tmp_path):
    line = one_line_error(cli("simulate", "--out", "h" * 252 + ".csv", cwd=tmp_path), 2)
    assert "--out" in line and "too long" in line
    assert list(tmp_path.iterdir()) == []


def test_out_and_plot_naming_one_file_is_refused(tmp_path):
    line = one_line_error(
        cli("simulate", "--out", "same.png", "--plot", "same.png", cwd=tmp_path), 2
    )
    assert "--out" in line and "--plot" in line and "same file" in line
    assert list(tmp_path.iterdir()) == []


# --- 2. a dying worker stops the study with a clear error; --resume finishes it -------------


def _children(pid):
    """PIDs of the child processes of ``pid`` (Linux /proc)."""
    found = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        found += [int(x) for x in (task / "children").read_text().split()]
    return found


def _wait_for_chunks(folder, count, process, limit_s=120):
    deadline = time.monotonic() + limit_s
    while time.monotonic() < deadline and process.poll() is None:
        if len(list(Path(folder).glob("chunk-*.npz"))) >= count:
            return
        time.sleep(0.01)
    raise AssertionError("the study finished or stalled before it could be interrupted")


#: Generous bound on how long the parent may take to notice a dead worker and stop, s (the
#: executor sees the death at once; this covers a loaded machine). Before the fix: forever.
LOST_WORKER_LIMIT_S = 60
STUDY = ["montecarlo", "--runs", "200", "--seed", "3", "--history-stride", "0", "--workers", "2"]


def test_a_killed_worker_stops_the_study_and_resume_finishes_it_identically(tmp_path):
    process = subprocess.Popen(
        [sys.executable, "-m", "plasma_fcs", *STUDY, "--out", "hang"],
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    _wait_for_chunks(tmp_path / "hang" / "chunks", 2, process)
    os.kill(_children(process.pid)[0], signal.SIGKILL)  # as the OOM killer would
    out, err = process.communicate(timeout=LOST_WORKER_LIMIT_S)
    line = one_line_error(subprocess.CompletedProcess([], process.returncode, out, err), 1)
    assert "worker process died" in line and "SIGKILL" in line and "--resume" in line
    assert "runs are saved in hang" in line
    saved = len(list((tmp_path / "hang" / "chunks").glob("chunk-*.npz")))
    assert saved >= 2
    resumed = cli(*STUDY, "--out", "hang", "--resume", cwd=tmp_path)
    assert resumed.returncode == 0, resumed.stderr
    fresh = cli(*STUDY, "--out", "fresh", cwd=tmp_path)
    assert fresh.returncode == 0, fresh.stderr
    assert (tmp_path / "hang" / "runs.csv").read_bytes() == (
        tmp_path / "fresh" / "runs.csv"
    ).read_bytes()


def test_killing_the_parent_ends_its_workers_without_tracebacks(tmp_path):
    process = subprocess.Popen(
        [sys.executable, "-m", "plasma_fcs", *STUDY, "--out", "orphan"],
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    _wait_for_chunks(tmp_path / "orphan" / "chunks", 1, process)
    workers = _children(process.pid)
    assert workers
    process.kill()
    out, err = process.communicate(timeout=60)
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and any(
        Path(f"/proc/{w}").exists() and "Z" not in _state(w) for w in workers
    ):
        time.sleep(0.05)
    assert not any(Path(f"/proc/{w}").exists() and "Z" not in _state(w) for w in workers)
    assert "Traceback" not in err and "BrokenPipeError" not in err


def _state(pid):
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return "Z"


BAD_MODEL_RUNNER = """
import sys
from pathlib import Path
import plasma_fcs.fdm.door as rig
rig.jsbsim_root = lambda: Path(sys.argv[1])  # a copy of the model, tampered
from plasma_fcs.cli.main import main
sys.exit(main(sys.argv[2:]))
"""


@pytest.fixture
def crashing_model(tmp_path):
    """A copy of the packaged model whose initial condition holds a non-number, which makes
    JSBSim throw from where Python cannot catch it (std::terminate, SIGABRT)."""
    import shutil

    from plasma_fcs.vehicles.resources import jsbsim_root

    root = tmp_path / "root"
    for part in ("aircraft", "engine"):
        shutil.copytree(jsbsim_root() / part, root / part)
    ic = root / "aircraft" / "plasma_wing" / "rig_wings_level.xml"
    ic.write_text(
        ic.read_text().replace('<phi unit="DEG"> 0 </phi>', '<phi unit="DEG"> zero </phi>')
    )
    runner = tmp_path / "runner.py"
    runner.write_text(BAD_MODEL_RUNNER)
    work = tmp_path / "work"
    work.mkdir()
    return lambda *args: subprocess.run(
        [sys.executable, str(runner), str(root), *args],
        cwd=work,
        capture_output=True,
        text=True,
        timeout=120,
    ), work


def test_a_model_that_crashes_jsbsim_fails_the_study_with_one_line(crashing_model):
    run, work = crashing_model
    line = one_line_error(run(*STUDY, "--out", "mc"), 2)  # before the fix: a hang
    assert "JSBSim crashed (SIGABRT)" in line and "numeric" in line
    assert list(work.iterdir()) == []


def test_a_model_that_crashes_jsbsim_fails_simulate_with_one_line(crashing_model):
    run, work = crashing_model
    line = one_line_error(run("simulate", "--out", "h.csv"), 2)  # before: exit -6 and a .part
    assert "JSBSim crashed (SIGABRT)" in line
    assert list(work.iterdir()) == []


# --- 5. the cost of a run and of a study is checked before anything is allocated -----------


def _limit_memory():
    """Cap the address space at 3 GiB: a command that tries to allocate tens of GB fails
    instead of swapping the shared machine (before the fix: MemoryError tracebacks, or hours)."""
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (3 * 2**30, 3 * 2**30))


@pytest.mark.parametrize(
    ("args", "flag"),
    [
        (["--dt", "1e-9"], "--dt"),
        (["--dt", "2e-9"], "--dt"),
        (["--dt", "1e-7"], "--dt"),
        (["--dt", "5e-324"], "--dt"),
        (["--authority-scale", "1e-12"], "--authority-scale"),
        (["--authority-scale", "1e-14"], "--authority-scale"),
        (["--authority-scale", "1e-300"], "--authority-scale"),
    ],
)
def test_a_run_too_long_to_fly_is_refused_at_once(tmp_path, args, flag):
    line = one_line_error(
        cli(
            "simulate", "--out", "h.csv", *args, cwd=tmp_path, timeout=60, preexec_fn=_limit_memory
        ),
        2,
    )
    assert flag in line and "4,000,000 steps" in line
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    "args",
    [
        ["montecarlo", "--runs", "10000000"],
        ["sweep", "--runs", "10000000"],
        ["montecarlo", "--runs", "100", "--dt", "1e-7"],
        ["montecarlo", "--runs", "300000", "--history-stride", "1"],
        ["report", "--runs", "10000000"],
    ],
)
def test_a_study_too_large_to_fly_is_refused_before_any_file(tmp_path, args):
    line = one_line_error(
        cli(*args, "--out", "out", cwd=tmp_path, timeout=60, preexec_fn=_limit_memory), 2
    )
    assert "--runs" in line or "--dt" in line
    assert list(tmp_path.iterdir()) == []  # no study.json, no chunks/


def test_dt_longer_than_duration_is_refused(tmp_path):
    line = one_line_error(cli("simulate", "--dt", "0.01", "--duration", "0.005", cwd=tmp_path), 2)
    assert "--duration" in line and "--dt" in line


# --- 3. a disk that fills or a file-size limit: no truncated CSV, exit 1 -------------------


def _file_size_limit(n_bytes):
    def limit():
        import resource

        resource.setrlimit(resource.RLIMIT_FSIZE, (n_bytes, n_bytes))

    return limit


@pytest.fixture
def small_tmpfs(tmp_path):
    """A real tmpfs of the size asked for, mounted in the test's folder (root only)."""
    mounted = []

    def mount(size, name="fs"):
        folder = tmp_path / name
        folder.mkdir()
        done = subprocess.run(
            ["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(folder)],
            capture_output=True,
        )
        if done.returncode != 0:
            pytest.skip(f"cannot mount a tmpfs here: {done.stderr.decode().strip()}")
        mounted.append(folder)
        return folder

    yield mount
    for folder in mounted:
        subprocess.run(["umount", "-l", str(folder)], capture_output=True)


def test_script_under_a_file_size_limit_fails_and_writes_nothing(tmp_path):
    (tmp_path / "fs").mkdir()
    run = cli(
        "script", "roll_10deg", "--out", "fs", cwd=tmp_path, preexec_fn=_file_size_limit(100 * 1024)
    )  # `ulimit -f 100`
    line = one_line_error(run, 1)  # before the fix: exit 0 and a CSV cut mid-line
    assert "roll_10deg.csv" in line and "File too large" in line
    assert list((tmp_path / "fs").iterdir()) == []


def test_script_on_a_full_tmpfs_fails_and_writes_nothing(small_tmpfs):
    fs = small_tmpfs("100k")
    line = one_line_error(cli("script", "roll_10deg", "--out", str(fs), cwd=fs.parent), 1)
    assert "roll_10deg.csv" in line and "No space left" in line
    assert list(fs.iterdir()) == []


def test_script_output_that_is_a_folder_is_one_line(tmp_path):
    (tmp_path / "roll_10deg.csv").mkdir()
    line = one_line_error(cli("script", "roll_10deg", "--out", ".", cwd=tmp_path), 2)
    assert "roll_10deg.csv" in line and "folder" in line


def test_a_script_that_would_never_end_is_refused(tmp_path):
    from plasma_fcs.errors import InputError
    from plasma_fcs.fdm.scripts import run_script
    from plasma_fcs.vehicles.resources import script_file

    text = script_file("roll_10deg").read_text()
    for bad in ('end="1e9" dt="0.001"', 'end="4.0" dt="-0.001"'):
        script = tmp_path / "long.xml"
        script.write_text(text.replace('end="4.0" dt="0.001"', bad))
        with pytest.raises(InputError, match="steps|dt > 0"):
            run_script(script, tmp_path)
    assert [p.name for p in tmp_path.iterdir()] == ["long.xml"]


# --- 4. report never deletes what it did not write -------------------------------------------


SMALL_REPORT = ("--runs", "2", "--gust-seeds", "1")


def test_report_refuses_a_folder_it_did_not_write_and_force_keeps_the_users_studies(tmp_path):
    # the smallest report (1 gust field a point): what is checked is the folder, not the numbers
    (tmp_path / "studies").mkdir()
    made = cli("montecarlo", "--runs", "4", "--out", "studies/mine", cwd=tmp_path)
    assert made.returncode == 0, made.stderr
    (tmp_path / "studies" / "mine" / "NOTES.txt").write_text("x\n")
    before = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*"))

    line = one_line_error(cli("report", *SMALL_REPORT, "--out", ".", cwd=tmp_path), 2)
    assert "--out" in line and "--resume" in line and "--force" in line
    assert sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*")) == before

    forced = cli(
        "report", *SMALL_REPORT, "--out", ".", "--force", "--json", cwd=tmp_path, timeout=1800
    )
    assert forced.returncode == 0, forced.stderr
    assert (tmp_path / "studies" / "mine" / "NOTES.txt").read_text() == "x\n"  # before: deleted
    assert (tmp_path / "studies" / "mine" / "runs.csv").is_file()
    assert (tmp_path / "index.html").is_file()

    again = cli("report", *SMALL_REPORT, "--out", ".", cwd=tmp_path)
    assert "earlier report" in one_line_error(again, 2)
    resumed = cli(
        "report", *SMALL_REPORT, "--out", ".", "--resume", "--json", cwd=tmp_path, timeout=1800
    )
    assert resumed.returncode == 0, resumed.stderr
    assert json.loads(resumed.stdout) == json.loads(forced.stdout)
    assert (tmp_path / "studies" / "mine" / "NOTES.txt").is_file()
    assert "Traceback" not in forced.stderr + resumed.stderr  # a figure worker's, once


# --- 7. write failures: one line naming the file and the OS's reason --------------------------


def test_simulate_under_a_file_size_limit_is_one_line_exit_1(tmp_path):
    run = cli("simulate", "--out", "h.csv", cwd=tmp_path, preexec_fn=_file_size_limit(100 * 1024))
    line = one_line_error(run, 1)  # before the fix: "File too large" chained three deep
    assert "--out" in line and "h.csv" in line and "File too large" in line
    assert list(tmp_path.iterdir()) == []


def test_simulate_on_a_full_tmpfs_is_one_line_exit_1(small_tmpfs):
    fs = small_tmpfs("100k")
    line = one_line_error(cli("simulate", "--out", "fs/h.csv", cwd=fs.parent), 1)
    assert "fs/h.csv" in line and "No space left" in line
    assert list(fs.iterdir()) == []


@pytest.mark.parametrize(
    "args",
    [
        ["simulate"],
        ["simulate", "--json"],
        ["script", "--list"],
        ["montecarlo", "--runs", "4", "--out", "mc"],
    ],
)
def test_stdout_on_dev_full_is_one_line_exit_1(tmp_path, args):
    with open("/dev/full", "w") as full:
        run = subprocess.run(
            [sys.executable, "-m", "plasma_fcs", *args],
            cwd=tmp_path,
            stdout=full,
            stderr=subprocess.PIPE,
            text=True,
            timeout=300,
        )
    run.stdout = ""
    line = one_line_error(run, 1)
    assert "standard output" in line and "No space left" in line


def test_a_256_character_study_folder_is_one_line(tmp_path):
    line = one_line_error(cli("montecarlo", "--runs", "4", "--out", "d" * 256, cwd=tmp_path), 2)
    assert "--out" in line and "too long" in line
    assert list(tmp_path.iterdir()) == []


def test_a_study_stopped_by_a_full_disk_resumes_to_the_same_result(small_tmpfs, tmp_path):
    fs = small_tmpfs("300k")
    study = ["montecarlo", "--runs", "40", "--seed", "9", "--history-stride", "1"]
    first = cli(*study, "--out", "fs/mc", cwd=tmp_path)
    line = one_line_error(first, 1)  # before the fix: an ENOSPC traceback
    assert "No space left" in line and "--resume" in line and "runs are saved" in line
    again = cli(*study, "--out", "fs/mc", "--resume", cwd=tmp_path)  # still full: same line
    assert "No space left" in one_line_error(again, 1)
    assert no_part_files(fs) == []
    remount = subprocess.run(["mount", "-o", "remount,size=50m", str(fs)], capture_output=True)
    assert remount.returncode == 0, remount.stderr
    resumed = cli(*study, "--out", "fs/mc", "--resume", cwd=tmp_path)
    assert resumed.returncode == 0, resumed.stderr
    fresh = cli(*study, "--out", "fresh", cwd=tmp_path)
    assert fresh.returncode == 0, fresh.stderr
    for name in ("runs.csv", "histories.parquet", "summary.json"):
        assert (fs / "mc" / name).read_bytes() == (tmp_path / "fresh" / name).read_bytes()


# --- 8. a corrupt chunk is named and flown again on --resume ----------------------------------

MC8 = ["montecarlo", "--runs", "30", "--seed", "4", "--history-stride", "5", "--workers", "2"]


@pytest.mark.parametrize("damage", ["truncated", "empty", "garbage"])
def test_resume_flies_a_corrupt_chunk_again_and_says_so(tmp_path, damage):
    whole = cli(*MC8, "--out", "mc", cwd=tmp_path)
    assert whole.returncode == 0, whole.stderr
    reference = {n: (tmp_path / "mc" / n).read_bytes() for n in ("runs.csv", "histories.parquet")}
    chunk = tmp_path / "mc" / "chunks" / "chunk-000005.npz"
    data = chunk.read_bytes()
    chunk.write_bytes(
        {"truncated": data[: len(data) // 2], "empty": b"", "garbage": os.urandom(len(data))}[
            damage
        ]
    )
    resumed = cli(*MC8, "--out", "mc", "--resume", cwd=tmp_path)
    assert resumed.returncode == 0, (
        resumed.stderr
    )  # before the fix: a BadZipFile/EOFError traceback
    assert "chunk-000005.npz is unreadable" in resumed.stderr and "again" in resumed.stderr
    assert "Traceback" not in resumed.stderr
    for name, content in reference.items():
        assert (tmp_path / "mc" / name).read_bytes() == content


# --- 11. smaller things ----------------------------------------------------------------------


@pytest.mark.parametrize("sig", ["SIGHUP", "SIGQUIT", "SIGUSR1", "SIGALRM"])
def test_stop_signals_leave_no_part_files(tmp_path, sig):
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "plasma_fcs",
            "simulate",
            "--out",
            "x.csv",
            "--plot",
            "p.png",
            "--duration",
            "600",
        ],
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 120
    while not no_part_files(tmp_path) and time.monotonic() < deadline:
        time.sleep(0.01)  # the temporaries are reserved: the run is under way
    time.sleep(0.3)
    process.send_signal(getattr(signal, sig))
    out, err = process.communicate(timeout=120)
    assert process.returncode == 128 + getattr(signal, sig), err
    assert "Traceback" not in err and sig in err
    assert list(tmp_path.iterdir()) == []  # before the fix: .x.csv.*.part and .p.png.*.part


def test_resume_removes_part_files_of_a_killed_final_write(tmp_path):
    run = cli("montecarlo", "--runs", "4", "--out", "mc", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    for stale in (
        tmp_path / "mc" / ".runs.csv.abcd1234.part",
        tmp_path / "mc" / ".summary.json.x.part",
    ):
        stale.write_text("half")  # what a SIGKILL during the final write leaves
    again = cli("montecarlo", "--runs", "4", "--out", "mc", "--resume", cwd=tmp_path)
    assert again.returncode == 0, again.stderr
    assert no_part_files(tmp_path) == []


def test_a_second_resume_on_the_same_folder_is_refused(tmp_path):
    args = ["montecarlo", "--runs", "300", "--seed", "2", "--history-stride", "0", "--workers", "1"]
    first = subprocess.Popen(
        [sys.executable, "-m", "plasma_fcs", *args, "--out", "mc"],
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    _wait_for_chunks(tmp_path / "mc" / "chunks", 1, first)
    second = cli(*args, "--out", "mc", "--resume", cwd=tmp_path)
    line = one_line_error(second, 2)
    assert "in use by another plasma-fcs" in line
    out, err = first.communicate(timeout=600)
    assert first.returncode == 0, err


def test_study_out_empty_string_is_refused(tmp_path):
    line = one_line_error(cli("montecarlo", "--runs", "2", "--out", "", cwd=tmp_path), 2)
    assert "--out" in line
    assert list(tmp_path.iterdir()) == []


# --- 9. check reads local, bounded histories, only the columns it needs -----------------------


@pytest.fixture(scope="module")
def history_csv(tmp_path_factory):
    folder = tmp_path_factory.mktemp("history")
    run = cli("simulate", "--out", "h.csv", cwd=folder)
    assert run.returncode == 0, run.stderr
    return folder / "h.csv"


@pytest.mark.parametrize(
    "url",
    ["s3://bucket/h.csv", "gs://bucket/h.csv", "gcs://bucket/h.csv", "http://127.0.0.1:9/h.csv"],
)
def test_check_refuses_urls(tmp_path, url):
    line = one_line_error(cli("check", "--history", url, cwd=tmp_path), 2)
    assert "--history must be a local file" in line  # before the fix: ImportError tracebacks


@pytest.mark.parametrize("suffix", [".gz", ".bz2", ".xz"])
def test_check_reads_the_supported_compressions_alike(tmp_path, history_csv, suffix):
    import bz2
    import gzip
    import lzma

    opener = {".gz": gzip.open, ".bz2": bz2.open, ".xz": lzma.open}[suffix]
    with opener(tmp_path / f"h.csv{suffix}", "wb") as handle:
        handle.write(history_csv.read_bytes())
    plain = cli("check", "--history", str(history_csv), "--json", cwd=tmp_path)
    packed = cli("check", "--history", f"h.csv{suffix}", "--json", cwd=tmp_path)
    assert plain.returncode == packed.returncode == 0, packed.stderr
    assert json.loads(packed.stdout) == json.loads(plain.stdout)


def test_check_refuses_zstd_and_a_broken_xz_with_one_line(tmp_path, history_csv):
    import lzma

    (tmp_path / "h.csv.zst").write_bytes(history_csv.read_bytes())
    line = one_line_error(cli("check", "--history", "h.csv.zst", cwd=tmp_path), 2)
    assert ".zst" in line and ".gz" in line and ".xz" in line
    (tmp_path / "bad.csv.xz").write_bytes(lzma.compress(history_csv.read_bytes())[:2000])
    line = one_line_error(cli("check", "--history", "bad.csv.xz", cwd=tmp_path), 2)
    assert "cannot read 'bad.csv.xz'" in line  # before the fix: an LZMAError traceback


def test_check_refuses_a_header_of_millions_of_columns(tmp_path):
    header = ",".join(["time_s", "phi_deg", "p_deg_s", "u"] + [f"c{i}" for i in range(2_000_000)])
    (tmp_path / "wide.csv").write_text(header + "\n")
    line = one_line_error(cli("check", "--history", "wide.csv", cwd=tmp_path, timeout=60), 2)
    assert "1000 columns" in line  # before the fix: a hang


def test_read_history_caps_rows_and_reads_only_needed_columns(tmp_path, history_csv, monkeypatch):
    from plasma_fcs.errors import InputError
    from plasma_fcs.grading import history_file

    frame = history_file.read_history(str(history_csv))
    assert list(frame.columns) == ["time_s", "phi_deg", "p_deg_s", "target_deg", "u"]
    monkeypatch.setattr(history_file, "MAX_ROWS", 100)
    with pytest.raises(InputError, match="more than 100 rows"):
        history_file.read_history(str(history_csv))


# --- 10. JSON output never crashes on a non-finite number -------------------------------------


def test_simulate_target_too_close_to_zero_is_refused(tmp_path):
    line = one_line_error(cli("simulate", "--target", "1e-310", "--json", cwd=tmp_path), 2)
    assert "--target" in line and "0.01" in line  # before: "Out of range float values" traceback


def test_check_json_on_crafted_data_gives_null_and_a_reason(tmp_path):
    t = [i * 0.01 for i in range(401)]
    rows = [f"{x * 1e307!r},{x!r},1.0,1.0" for x in t]  # time so large the fit overflows
    (tmp_path / "crafted.csv").write_text("time_s,phi_deg,p_deg_s,u\n" + "\n".join(rows) + "\n")
    run = cli("check", "--history", "crafted.csv", "--json", cwd=tmp_path)
    assert run.returncode == 0 and run.stderr == "", run.stderr
    criteria = {c["criterion"]: c for c in json.loads(run.stdout)}
    assert criteria["tau_R"]["value"] is None
    assert criteria["tau_R"]["not_finite"] == {"value": "nan"}


def test_json_out_writes_null_and_the_reason():
    from plasma_fcs.json_out import dumps

    assert json.loads(dumps({"x": float("-inf"), "y": [float("nan"), 1.0]})) == {
        "x": None,
        "y": [None, 1.0],
        "not_finite": {"x": "-inf"},
    }


# --- 6. Dask failures are one line, never a hang (loopback only) -------------------------------


def _free_port():
    import socket

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def _wait_for_port(port, limit_s=120):
    import socket

    deadline = time.monotonic() + limit_s
    while time.monotonic() < deadline:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=1).close()
            return
        except OSError:
            time.sleep(0.1)
    raise AssertionError(f"nothing listens on 127.0.0.1:{port}")


@pytest.fixture
def dask_processes():
    """Start real `dask scheduler` / `dask worker` processes on loopback; stop them after."""
    pytest.importorskip("distributed")
    started = []

    def scheduler():
        port = _free_port()
        process = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "distributed.cli.dask_scheduler",
                "--host",
                "127.0.0.1",
                "--port",
                str(port),
                "--no-dashboard",
            ],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        started.append(process)
        _wait_for_port(port)
        return f"tcp://127.0.0.1:{port}", process

    def worker(address, env=None):
        process = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "distributed.cli.dask_worker",
                address,
                "--nworkers",
                "1",
                "--nthreads",
                "1",
                "--no-dashboard",
                "--no-nanny",
                "--host",
                "127.0.0.1",
            ],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            env={**os.environ, **(env or {})},
        )
        started.append(process)
        return process

    yield scheduler, worker
    for process in reversed(started):
        process.kill()
        process.wait(timeout=60)


def _workers_of(address, count, limit_s=120):
    from distributed import Client

    with Client(address, timeout=limit_s, set_as_default=False) as client:
        client.wait_for_workers(count, timeout=limit_s)


#: A short wait for the scheduler and its first worker, s: the cases below never answer, so the
#: whole command ends in about this long instead of never.
SHORT_TIMEOUT = ["--scheduler-timeout", "3"]


@pytest.mark.parametrize(
    "address",
    [
        "",
        "bogus",
        "inproc://x",
        "http://127.0.0.1:8787",
        "tcp://127.0.0.1:8786/extra",
        "tcp://127.0.0.1: 8786",
        "tls://127.0.0.1:8786",
    ],
)
def test_a_malformed_scheduler_address_is_one_line(tmp_path, address):
    run = cli(
        "montecarlo",
        "--runs",
        "4",
        "--out",
        "mc",
        "--scheduler",
        address,
        cwd=tmp_path,
        timeout=120,
    )
    line = one_line_error(run, 2)  # before: a Client.__del__ traceback, or '' ran locally
    assert "--scheduler" in line
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("server", ["silent", "http"])
def test_a_port_that_is_not_a_scheduler_is_one_line_not_a_hang(tmp_path, server):
    import http.server
    import socket

    if server == "http":
        httpd = http.server.HTTPServer(("127.0.0.1", 0), http.server.SimpleHTTPRequestHandler)
        port = httpd.server_address[1]
        threading.Thread(target=httpd.serve_forever, daemon=True).start()
        stop = httpd.shutdown
    else:  # accepts and never speaks, as the dashboard's HTTP port does
        listener = socket.create_server(("127.0.0.1", 0))
        port = listener.getsockname()[1]
        stop = listener.close
    try:
        run = cli(
            "montecarlo",
            "--runs",
            "4",
            "--out",
            "mc",
            "--scheduler",
            f"tcp://127.0.0.1:{port}",
            *SHORT_TIMEOUT,
            cwd=tmp_path,
            timeout=120,
        )
    finally:
        stop()
    line = one_line_error(run, 2)
    assert "does not answer like a Dask scheduler" in line
    assert list(tmp_path.iterdir()) == []


def test_a_scheduler_without_workers_is_one_line(tmp_path, dask_processes):
    scheduler, _ = dask_processes
    address, _ = scheduler()
    run = cli(
        "montecarlo",
        "--runs",
        "4",
        "--out",
        "mc",
        "--scheduler",
        address,
        *SHORT_TIMEOUT,
        cwd=tmp_path,
        timeout=120,
    )
    line = one_line_error(run, 1)
    assert "has no workers after 3 s" in line and "--scheduler-timeout" in line
    assert list(tmp_path.iterdir()) == []


def test_a_worker_that_cannot_import_the_package_is_one_line(tmp_path, dask_processes):
    scheduler, worker = dask_processes
    shadow = tmp_path / "shadow" / "plasma_fcs"
    shadow.mkdir(parents=True)
    (shadow / "__init__.py").write_text("raise ImportError('plasma_fcs is not installed here')\n")
    address, _ = scheduler()
    worker(address, env={"PYTHONPATH": str(shadow.parent)})
    _workers_of(address, 1)
    (tmp_path / "work").mkdir()
    run = cli(
        "montecarlo",
        "--runs",
        "4",
        "--out",
        "mc",
        "--scheduler",
        address,
        *SHORT_TIMEOUT,
        cwd=tmp_path / "work",
        timeout=120,
    )
    line = one_line_error(run, 1)  # before: a hang
    assert "cannot import plasma_fcs" in line
    assert list((tmp_path / "work").iterdir()) == []


def test_a_scheduler_dying_mid_study_is_one_line_and_resume_finishes_it(tmp_path, dask_processes):
    scheduler, worker = dask_processes
    address, scheduler_process = scheduler()
    worker(address)
    _workers_of(address, 1)
    study = ["montecarlo", "--runs", "300", "--seed", "8", "--history-stride", "0"]
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "plasma_fcs",
            *study,
            "--out",
            "mc",
            "--scheduler",
            address,
            *SHORT_TIMEOUT,
        ],
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    _wait_for_chunks(tmp_path / "mc" / "chunks", 2, process)
    scheduler_process.kill()
    out, err = process.communicate(timeout=120)
    line = one_line_error(subprocess.CompletedProcess([], process.returncode, out, err), 1)
    assert "Dask cluster" in line and "--resume" in line  # before: a FutureCancelledError traceback
    resumed = cli(*study, "--out", "mc", "--resume", "--workers", "2", cwd=tmp_path)
    assert resumed.returncode == 0, resumed.stderr
    fresh = cli(*study, "--out", "fresh", "--workers", "2", cwd=tmp_path)
    assert fresh.returncode == 0, fresh.stderr
    assert (tmp_path / "mc" / "runs.csv").read_bytes() == (
        tmp_path / "fresh" / "runs.csv"
    ).read_bytes()


def test_a_runs_csv_folder_is_reported_before_any_run_flies(tmp_path):
    (tmp_path / "mc" / "runs.csv").mkdir(parents=True)
    line = one_line_error(cli("montecarlo", "--runs", "4", "--out", "mc", cwd=tmp_path), 2)
    assert "runs.csv" in line and "folder" in line
    assert [p.name for p in (tmp_path / "mc").iterdir()] == ["runs.csv"]  # nothing flown


@pytest.mark.parametrize(
    ("args", "needles", "absent"),
    [
        (["montecarlo", "--spread", "1.5"], ["--spread must"], None),
        (["montecarlo", "--dt", "0.2"], ["--dt"], "dt_s"),
        (["montecarlo", "--alpha", "45"], ["--alpha"], "alpha_deg"),
        (["sweep", "--alphas", "0:10:2"], ["--alphas"], "alpha_deg"),
        (["disturbance", "--freq", "200", "--dt", "0.001"], ["--freq", "--dt"], "dt_s"),
        (["simulate", "--authority-sine", "0.2:300"], ["--authority-sine", "--dt"], "dt_s"),
        (["check", "--history", "h.csv", "--speed-range", "H"], ["--speed-range"], None),
        (
            [
                "check",
                "--history",
                "h.csv",
                "--class",
                "III",
                "--category",
                "C",
                "--speed-range",
                "L",
            ],
            ["--speed-range"],
            None,
        ),
        (["report", "--speed-range", "H"], ["--speed-range"], None),
    ],
)
def test_errors_name_the_flag_not_the_field(tmp_path, args, needles, absent):
    (tmp_path / "h.csv").write_text("time_s,phi_deg,p_deg_s,u\n0,0,0,1\n1,1,1,1\n2,2,2,1\n")
    extra = ["--out", "out"] if args[0] not in ("simulate", "check") else []
    line = one_line_error(cli(*args, *extra, cwd=tmp_path), 2)
    for needle in needles:
        assert needle in line
    if absent:
        assert absent not in line
    assert sorted(p.name for p in tmp_path.iterdir()) == ["h.csv"]
