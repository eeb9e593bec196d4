"""``homekb say ... | head``: a reader that goes away ends the command quietly (issue 14).

The real command writes into a pipe whose reading end is already closed, as ``head``
leaves it after its lines: no traceback, no "Exception ignored", the shell's status for
SIGPIPE."""

from __future__ import annotations

import os
import subprocess
import sys

from conftest import HOMEKB


def test_say_into_a_closed_pipe_ends_without_a_traceback(tmp_path):
    exe = [str(HOMEKB)] if HOMEKB.exists() else [sys.executable, "-m", "homekb.cli"]
    env = dict(os.environ, HOMEKB_DATA=str(tmp_path / "data"))
    proc = subprocess.Popen([*exe, "say", "Go to the kitchen", "Bring me the milk", "Find the keys"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    proc.stdout.close()  # the reader is gone before the first line
    _, err = proc.communicate(timeout=120)
    text = err.decode()
    assert "Traceback" not in text and "BrokenPipe" not in text and "Exception ignored" not in text, text
    assert proc.returncode == 141
