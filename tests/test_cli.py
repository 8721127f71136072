"""The CLI end to end, through the installed package, from an unrelated folder."""

from __future__ import annotations

import json
import subprocess
import sys

import pandas as pd
import pytest

METRIC_KEYS = {
    "t63_s",
    "arrival_time_s",
    "overshoot_pct",
    "settling_time_s",
    "switches",
    "plasma_on_s",
    "plasma_energy_J",
    "final_error_deg",
}


def cli(*args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "plasma_fcs", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_simulate_json_reproduces_r1_and_prints_nothing_else(tmp_path):
    run = cli("simulate", "--json", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert run.stderr == ""
    lines = run.stdout.strip().splitlines()
    assert len(lines) == 1  # no JSBSim banner, only the JSON object
    metrics = json.loads(lines[0])
    assert set(metrics) == METRIC_KEYS
    assert metrics["arrival_time_s"] == pytest.approx(1.5, abs=0.1)
    assert metrics["overshoot_pct"] <= 2.0
    assert list(tmp_path.iterdir()) == []


def test_simulate_writes_csv_and_plot(tmp_path):
    run = cli(
        "simulate",
        "--alpha",
        "20",
        "--target",
        "-30",
        "--out",
        "h.csv",
        "--plot",
        "h.png",
        cwd=tmp_path,
    )
    assert run.returncode == 0, run.stderr
    assert "arrival_time_s" in run.stdout
    history = pd.read_csv(tmp_path / "h.csv")
    assert list(history.columns) == [
        "time_s",
        "phi_deg",
        "p_deg_s",
        "alpha_deg",
        "target_deg",
        "u",
        "roll_moment_Nm",
    ]
    assert history["phi_deg"].iloc[-1] == pytest.approx(-30.0, abs=0.1)
    assert (tmp_path / "h.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["h.csv", "h.png"]


@pytest.mark.parametrize(
    ("args", "names"),
    [
        (["--alpha", "nan"], ["--alpha", "[1, 30]"]),
        (["--alpha", "0.5"], ["--alpha", "[1, 30]"]),
        (["--alpha", "45"], ["--alpha", "[1, 30]"]),
        (["--alpha", "twelve"], ["--alpha"]),
        (["--target", "120"], ["--target", "[-90, 90]"]),
        (["--target", "0"], ["--target"]),
        (["--target", "inf"], ["--target"]),
        (["--dt", "0"], ["--dt", "(0, 0.05]"]),
        (["--dt", "-0.001"], ["--dt", "(0, 0.05]"]),
        (["--dt", "0.1"], ["--dt", "(0, 0.05]"]),
        (["--duration", "0"], ["--duration", "(0, 3600]"]),
        (["--duration", "-1"], ["--duration"]),
        (["--out", "missing/dir/h.csv"], ["--out", "does not exist"]),
        (["--out", "."], ["--out"]),
        (["--plot", "figure.jpg"], ["--plot", ".png"]),
        (["--authority-sine", "0.2:300"], ["sine frequency", "100 Hz"]),
        (["--authority-sine", "0.2"], ["--authority-sine"]),
        (["--authority-scale", "0"], ["--authority-scale"]),
        (["--plasma-lag", "-0.1"], ["--plasma-lag", "[0, 1]"]),
        (["--hold-band", "0"], ["--hold-band"]),
        (["--dynamics", "real"], ["--dynamics"]),
        (["--no-such-flag"], ["unrecognized"]),
    ],
)
def test_bad_input_is_one_line_exit_2_and_leaves_nothing(tmp_path, args, names):
    out = [] if "--out" in args else ["--out", "h.csv"]  # a requested file must not appear
    run = cli("simulate", *out, *args, cwd=tmp_path)
    assert run.returncode == 2
    assert run.stdout == ""
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in run.stderr
    for name in names:
        assert name in lines[0]
    assert list(tmp_path.iterdir()) == []


def test_unwritable_out_fails_before_running(tmp_path):
    # /proc takes no new files, even for root (CI runs as root, so chmod would not do)
    run = cli("simulate", "--out", "/proc/plasma-fcs-h.csv", cwd=tmp_path)
    assert run.returncode == 2
    assert run.stderr.startswith("plasma-fcs simulate: error: --out: cannot write")
    assert list(tmp_path.iterdir()) == []


def test_no_subcommand_is_a_usage_error(tmp_path):
    run = cli(cwd=tmp_path)
    assert run.returncode == 2 and len(run.stderr.strip().splitlines()) == 1


def test_help_lists_simulate(tmp_path):
    run = cli("--help", cwd=tmp_path)
    assert run.returncode == 0 and "simulate" in run.stdout


def test_a_closed_pipe_is_not_a_traceback(tmp_path):
    process = subprocess.Popen(
        [sys.executable, "-m", "plasma_fcs", "simulate"],
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    process.stdout.close()  # the reader is gone before the first line (imports take ~0.5 s)
    stderr = process.stderr.read().decode()
    assert process.wait(timeout=300) == 0 and "Traceback" not in stderr


def _all_parsers():
    import argparse

    from plasma_fcs.cli.main import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return parser, sub.choices


def test_every_flag_has_help_and_shows_its_default():
    parser, commands = _all_parsers()
    for name, command in commands.items():
        formatter = command._get_formatter()
        for action in command._actions:
            if not action.option_strings or action.dest == "help":
                continue
            assert action.help, f"{name} {action.option_strings[0]} has no help"
            shown = formatter._get_help_string(action)
            if action.default not in (None, False):
                assert "default" in shown, f"{name} {action.option_strings[0]}: {shown}"


def test_history_format_only_where_histories_are_written():
    _, commands = _all_parsers()
    with_flag = {
        name
        for name, command in commands.items()
        if any("--history-format" in a.option_strings for a in command._actions)
    }
    assert with_flag == {"montecarlo", "disturbance", "series"}


def test_version():
    import plasma_fcs

    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "--version"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert run.returncode == 0 and run.stdout.strip() == f"plasma-fcs {plasma_fcs.__version__}"


# --- one command's parser at a time ------------------------------------------------------------


def _registered(builder) -> list[str]:
    import argparse

    sub = argparse.ArgumentParser().add_subparsers(dest="command")
    builder(sub)
    return list(sub.choices)


def test_the_builders_table_names_what_each_builder_registers():
    from plasma_fcs.cli.main import _BUILDERS, build_parser

    for names, builder in _BUILDERS:
        assert _registered(builder) == list(names), builder.__name__
    sub = next(a for a in build_parser()._actions if a.dest == "command")
    assert list(sub.choices) == [name for names, _ in _BUILDERS for name in names]


@pytest.mark.parametrize("command", ["simulate", "montecarlo", "sweep", "compare", "report"])
def test_a_command_parser_loads_neither_pandas_nor_jsbsim(command, tmp_path):
    # a refusal of a flag is parsed before any flight: it must not pay the engine's start
    code = (
        "import sys\n"
        "from plasma_fcs.cli.main import build_parser\n"
        f"build_parser({command!r})\n"
        "print(sorted(m for m in ('pandas', 'jsbsim', 'scipy', 'matplotlib') if m in sys.modules))"
    )
    run = subprocess.run(
        [sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=120
    )
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "[]"


def test_one_command_parsed_alone_parses_as_among_all():
    from plasma_fcs.cli.main import build_parser

    argv = ["sweep", "--runs", "3", "--targets", "10:20:10", "--out", "o"]
    assert vars(build_parser("sweep").parse_args(argv)) == vars(build_parser().parse_args(argv))
