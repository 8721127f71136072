"""``--out dir/`` (a trailing slash) names a folder: refused, not written as a file named ``dir``
(issue 23, item 15)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from plasma_fcs.errors import InputError
from plasma_fcs.outputs import OutputFiles


@pytest.mark.parametrize("out", ["dir/", "dir/.", "sub/dir/"])
def test_simulate_out_with_a_trailing_slash_is_refused(tmp_path, out):
    (tmp_path / "sub").mkdir()
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "simulate", "--out", out],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 2, (run.returncode, run.stderr)
    assert "Traceback" not in run.stderr
    (line,) = run.stderr.strip().splitlines()
    assert "--out" in line and "folder" in line, line
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["sub"], "nothing is written"


def test_output_files_refuse_a_folder_name(tmp_path):
    with pytest.raises(InputError, match="names a folder"):
        OutputFiles({"--out": str(tmp_path / "new") + "/"})
    assert list(tmp_path.iterdir()) == []
