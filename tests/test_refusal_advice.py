"""A refusal's advice names only flags the command has (issue 23, item 5): every study-like
command (each with ``--out`` and ``--resume``) refuses a filled folder with advice, and every flag
that advice names is one of that command's own."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest

from plasma_fcs.cli.main import build_parser

#: The arguments each study-like command needs besides --out, and the least it can fly.
NEEDS = {"size": ["--airspeeds", "10:20:10"]}


def _commands():
    (sub,) = build_parser()._subparsers._group_actions
    return {name: parser for name, parser in sub.choices.items()}


def _option_strings(parser):
    return {s for action in parser._actions for s in action.option_strings}


STUDY_LIKE = sorted(
    name for name, parser in _commands().items() if {"--out", "--resume"} <= _option_strings(parser)
)


def test_the_study_like_commands_are_found():
    assert {"montecarlo", "envelope", "gusts", "size", "report"} <= set(STUDY_LIKE)


@pytest.mark.parametrize("command", STUDY_LIKE)
def test_a_filled_folder_is_refused_with_advice_the_command_takes(tmp_path, command):
    parser = _commands()[command]
    flags = _option_strings(parser)
    assert "--force" in flags, f"{command} has --resume but no --force"
    folder = tmp_path / "filled"
    folder.mkdir()
    (folder / "study.json").write_text('{"kind": "another"}\n')
    needs = NEEDS.get(command, [])
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", command, "--out", str(folder), *needs],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 2, (run.returncode, run.stderr)
    assert "Traceback" not in run.stderr
    (line,) = run.stderr.strip().splitlines()
    advised = set(re.findall(r"(?<![\w-])--[a-z][\w-]*", line))
    assert "--force" in advised, line
    assert advised <= flags, (sorted(advised - flags), line)
    assert sorted(p.name for p in folder.iterdir()) == ["study.json"], "nothing is touched"
