"""Processes of a study: the study lock and the solvers a killed tool left.

A process is named by its PID *and* its start time (``/proc/<pid>/stat``
field 22, clock ticks since boot), because PIDs are reused: a PID whose
start time differs from the recorded one is another process.

- :class:`StudyLock`: ``STUDYDIR/.cohesivefoam.lock`` holds the owning tool's
  PID and start time.  A second tool on the same study is refused, naming
  the PID; a lock whose owner is gone (killed tool) is taken over.
- :func:`orphans`: every command of a point runs in its own session (the
  runner starts it with ``start_new_session``); the session leader's PID and
  start time are recorded in the manifest.  After the tool was killed
  (SIGKILL: no clean-up), the processes still in that session, started no
  earlier than its leader and working in the point's case, are its orphans.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import socket
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

LOCK_FILE = ".cohesivefoam.lock"


class LockError(RuntimeError):
    """The study is in use by another live tool (the message names it)."""


@dataclass(frozen=True)
class ProcInfo:
    pid: int
    session: int
    start: int  # clock ticks since boot


def proc_info(pid: int) -> ProcInfo | None:
    """The session and start time of a live process; None when it is gone."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except (OSError, ValueError):
        return None
    # the command name (field 2) may hold spaces and parentheses
    rest = text[text.rindex(")") + 2 :].split()
    try:
        return ProcInfo(pid=pid, session=int(rest[3]), start=int(rest[19]))
    except (IndexError, ValueError):
        return None


def start_time(pid: int) -> int | None:
    info = proc_info(pid)
    return info.start if info is not None else None


def alive(pid: int, start: int | None) -> bool:
    """Whether the process ``pid`` that started at ``start`` still runs."""
    info = proc_info(pid)
    if info is None:
        return False
    status = Path(f"/proc/{pid}/status")
    with contextlib.suppress(OSError):
        for line in status.read_text().splitlines():
            if line.startswith("State:") and "Z" in line.split()[1]:
                return False  # a zombie has finished
    return start is None or info.start == start


def _cwd(pid: int) -> Path | None:
    try:
        return Path(os.readlink(f"/proc/{pid}/cwd"))
    except OSError:
        return None


def _within(path: Path, root: Path) -> bool:
    return path == root or root in path.parents


def orphans(session: int, leader_start: int, case: Path) -> list[int]:
    """Live processes of the session ``session`` working in ``case``."""
    found = []
    root = case.resolve()
    me = os.getpid()
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit() or int(entry.name) == me:
            continue
        info = proc_info(int(entry.name))
        if info is None or info.session != session or info.start < leader_start:
            continue
        cwd = _cwd(info.pid)
        if cwd is not None and _within(cwd, root) and alive(info.pid, info.start):
            found.append(info.pid)
    return sorted(found)


def end_processes(pids: list[int], grace: float = 10.0) -> list[int]:
    """SIGTERM, then SIGKILL after ``grace`` seconds; the PIDs that were
    still alive at the end (none, unless they ignore SIGKILL)."""
    starts = {pid: start_time(pid) for pid in pids}
    for pid in pids:
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.kill(pid, signal.SIGTERM)
    deadline = time.monotonic() + grace
    left = [p for p in pids if alive(p, starts[p])]
    while left and time.monotonic() < deadline:
        time.sleep(0.05)
        left = [p for p in left if alive(p, starts[p])]
    for pid in left:
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.kill(pid, signal.SIGKILL)
    time.sleep(0.05)
    return [p for p in left if alive(p, starts[p])]


class StudyLock:
    """An exclusive lock of a study directory, held by this process."""

    def __init__(self, study_dir: Path) -> None:
        self.path = study_dir / LOCK_FILE
        self.held = False

    def owner(self) -> dict[str, Any] | None:
        try:
            data = json.loads(self.path.read_text())
        except (OSError, ValueError):
            return None
        return data if isinstance(data, dict) else None

    def acquire(self) -> None:
        me = {
            "pid": os.getpid(),
            "start": start_time(os.getpid()),
            "host": socket.gethostname(),
            "since": time.strftime("%Y-%m-%dT%H:%M:%S"),
        }
        for _attempt in range(3):
            try:
                fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
            except FileExistsError:
                owner = self.owner()
                if owner is None:
                    # being written by its owner this very moment, or
                    # garbage: look again before declaring it stale
                    time.sleep(0.2)
                    owner = self.owner()
                if owner is not None and self._live(owner):
                    raise LockError(
                        f"{self.path.parent} is in use by cohesivefoam PID "
                        f"{owner.get('pid')} (since {owner.get('since')}, lock "
                        f"{self.path}): wait for it to finish or stop it"
                    ) from None
                # the owner is gone (a killed tool): take the lock over
                with contextlib.suppress(FileNotFoundError):
                    os.unlink(self.path)
                continue
            with os.fdopen(fd, "w") as f:
                json.dump(me, f)
                f.write("\n")
            self.held = True
            return
        raise LockError(f"cannot take the lock {self.path} (it keeps changing)")

    @staticmethod
    def _live(owner: dict[str, Any]) -> bool:
        pid = owner.get("pid")
        if not isinstance(pid, int):
            return False
        if owner.get("host") not in (None, socket.gethostname()):
            return True  # another machine's process: cannot check, keep out
        start = owner.get("start")
        return alive(pid, start if isinstance(start, int) else None)

    def release(self) -> None:
        if self.held:
            owner = self.owner()
            if owner is not None and owner.get("pid") == os.getpid():
                with contextlib.suppress(FileNotFoundError):
                    os.unlink(self.path)
            self.held = False

    def __enter__(self) -> StudyLock:
        self.acquire()
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()
