"""The processes of a study (cohesivefoam.procs): one tool per study (the
lock and the start time of its PID), and the solvers a killed tool left
running ended by the next one."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
from pathlib import Path

import pytest
from fake_study import (
    COHESIVEFOAM,
    TEMPLATE,
    fake_env,
    fake_runs,
    interruptible,
    one_line_error,
    read_csv,
    regime_map,
    wait_for,
)

from cohesivefoam import (
    outputs,
    procs,
    study,
)


def _start_slow(
    tmp_path: Path, *extra: str, hold: bool = False
) -> subprocess.Popen[str]:
    """A one-point study to t = 5 at 0.1 s per step (100 steps); with hold,
    its solver waits at t = 0.5 until it is ended (as slow as needed)."""
    return subprocess.Popen(
        [
            str(COHESIVEFOAM),
            "regime-map",
            "--nbo",
            "48",
            "--alpha-coh1",
            "0.01",
            "--template",
            str(TEMPLATE),
            "--progress",
            "plain",
            "--end-time",
            "5",
            *extra,
        ],
        cwd=tmp_path,
        env={**fake_env(0.1), **({"FAKE_HOLD_NBO": "48"} if hold else {})},
        preexec_fn=interruptible,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _pid_alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def test_a_second_tool_on_the_same_study_is_refused(tmp_path: Path) -> None:
    first = _start_slow(tmp_path, hold=True)
    case = tmp_path / "regimeMap/NBo48_aCoh0.01_u5"
    try:
        wait_for(lambda: (case / "fake-pid").is_file(), timeout=60)
        second = regime_map(tmp_path)
        one_line_error(second, f"PID {first.pid}", "in use")
        assert fake_runs(case) == ["start 0"]  # no second solver in the case
    finally:
        first.send_signal(signal.SIGINT)
        first.communicate(timeout=60)
    assert first.returncode == 130
    # the lock went with its owner: the study continues
    again = regime_map(tmp_path, "--end-time", "0.25")
    assert again.returncode == 0, again.stdout + again.stderr
    # resumed, done earlier, or (when SIGINT came before the first complete
    # time, as on a loaded machine) run again from the start: the point ends
    # done in every case
    assert "NBo48_aCoh0.01_u5: done" in again.stdout or "resumed" in again.stdout, (
        again.stdout
    )


def test_solvers_of_a_killed_tool_are_ended_and_the_state_corrected(
    tmp_path: Path,
) -> None:
    tool = _start_slow(tmp_path)
    study_dir = tmp_path / "regimeMap"
    case = study_dir / "NBo48_aCoh0.01_u5"
    try:
        wait_for(lambda: (case / "fake-pid").is_file(), timeout=60)
        wait_for(lambda: (outputs.latest_time(case) or 0) >= 0.25, timeout=60)
    finally:
        tool.kill()  # SIGKILL: no clean-up at all
        tool.communicate(timeout=60)
    orphan = int((case / "fake-pid").read_text())
    assert _pid_alive(orphan)  # left running by the killed tool
    assert study.load_manifest(study_dir)["points"][case.name]["status"] == "running"
    try:
        again = regime_map(tmp_path, "--end-time", "5", step_sleep=0.0)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.kill(orphan, signal.SIGKILL)
    assert again.returncode == 0, again.stdout + again.stderr
    ended = [ln for ln in again.stdout.splitlines() if "killed cohesivefoam" in ln]
    assert len(ended) == 1 and str(orphan) in ended[0].split("PID", 1)[1]
    assert not _pid_alive(orphan)
    runs = fake_runs(case)
    assert runs[0] == "start 0" and len(runs) == 2  # one solver at a time
    assert "resumed from t = " in again.stdout
    assert read_csv(study_dir / "regime-map.csv")[case.name]["status"] == "done"
    manifest = json.loads((study_dir / "study.json").read_text())
    assert manifest["points"][case.name]["status"] == "done"
    assert not (study_dir / procs.LOCK_FILE).exists()


def test_lock_checks_the_start_time_of_its_pid(tmp_path: Path) -> None:
    lock = tmp_path / procs.LOCK_FILE
    owner = os.getppid()  # alive: pytest's parent
    start = procs.start_time(owner)
    assert start is not None
    lock.write_text(json.dumps({"pid": owner, "start": start, "since": "x"}))
    with pytest.raises(procs.LockError, match=f"PID {owner}"):
        procs.StudyLock(tmp_path).acquire()
    # the same PID with another start time is another process: a stale lock
    lock.write_text(json.dumps({"pid": owner, "start": start + 1, "since": "x"}))
    with procs.StudyLock(tmp_path):
        assert json.loads(lock.read_text())["pid"] == os.getpid()
    assert not lock.exists()
