"""One process at a time in a data directory: an flock, right after a reboot too.

The lock is the kernel's (``flock`` on ``<dir>/lock``), so it goes with the
process that holds it: a crashed or rebooted server leaves no lock behind, and a
PID in the file that now belongs to some other process means nothing. The PID is
written only for the message another process gets.
"""

from __future__ import annotations

import errno
import fcntl
import os
from pathlib import Path

from homekb.api import errors

LOCK_FILE = "lock"


class StoreLock:
    """Holds ``<data_dir>/lock`` exclusively until :meth:`release` (or the process ends)."""

    def __init__(self, data_dir: Path) -> None:
        self.path = data_dir / LOCK_FILE
        self._fd: int | None = None

    def acquire(self) -> None:
        """Take the lock or raise Inconsistent (FAILED_PRECONDITION) naming the holder."""
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o600)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            holder = _read_holder(fd)
            os.close(fd)
            if exc.errno in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                who = f"process {holder}" if holder else "another homekb process"
                raise errors.Inconsistent(
                    f"the data directory {self.path.parent} is in use by {who} (a server?): "
                    f"stop it, or use --server, or another --data-dir") from None
            raise
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
        self._fd = fd

    def inheritable_fd(self) -> int:
        """The lock's descriptor, kept open across exec (``homekb repl`` hands it to swipl)."""
        if self._fd is None:
            raise RuntimeError("the lock is not held")
        os.set_inheritable(self._fd, True)
        return self._fd

    def release(self) -> None:
        if self._fd is not None:
            os.close(self._fd)  # closing the descriptor drops the flock
            self._fd = None


def _read_holder(fd: int) -> str:
    try:
        return os.pread(fd, 32, 0).decode(errors="replace").strip()
    except OSError:
        return ""
