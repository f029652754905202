"""Running a study (cohesivefoam.runner) on the fake solver of
tests/fixtures/studytool: the commands of a point, concurrency, failures,
interrupt and resume, Slurm, progress, the verdict's window after a resume,
the option checks and the parallel layout of a point."""

from __future__ import annotations

import io
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from fake_study import (
    COHESIVEFOAM,
    FAKE_BIN,
    TEMPLATE,
    fake_env,
    fake_runs,
    interruptible,
    one_line_error,
    read_csv,
    regime_map,
    wait_for,
)
from foamlib import FoamFile

from cohesivefoam import (
    outputs,
    runner,
    study,
    switches,
)


def run_cli(
    args: list[str], cwd: Path, step_sleep: float = 0.0, timeout: float = 120
) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(COHESIVEFOAM), *args],
        cwd=cwd,
        env=fake_env(step_sleep),
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
    )


def _partial_time(case: Path, name: str) -> None:
    """A time directory cut during its write: fields, no uniform/time."""
    (case / name).mkdir()
    (case / name / "alpha.particles").write_text("cut")


DRIFT = {"FAKE_F_DRIFT": "0.5", "FAKE_REGIME_DAT": "1"}


def _verdict(tmp_path: Path, study_dir: str) -> dict[str, object]:
    data = json.loads((tmp_path / study_dir / "regime-map.json").read_text())
    return {p["name"]: p for p in data["points"]}["NBo3840_aCoh0.01_u5"]


def test_commands(tmp_path: Path) -> None:
    case = tmp_path / "c"
    case.mkdir()
    assert runner.fresh_commands(case, "app", 1) == [(["app"], "log.app")]
    assert runner.fresh_commands(case, "app", 4)[-1] == (
        ["mpirun", "-np", "4", "app", "-parallel"],
        "log.app",
    )
    (case / "Allrun").write_text("#!/bin/sh\n")
    assert runner.fresh_commands(case, "app", 1) == [
        (["bash", "./Allrun"], "log.Allrun")
    ]
    (case / "processor0").mkdir()
    (case / "processor1").mkdir()
    (case / "log.app.resume-1").write_text("")
    assert runner.resume_commands(case, "app") == [
        (["mpirun", "-np", "2", "app", "-parallel"], "log.app.resume-2")
    ]


def test_end_to_end_four_points_concurrency_two(tmp_path: Path) -> None:
    proc = run_cli(
        [
            "regime-map",
            "--nbo",
            "48,3840",
            "--alpha-coh1",
            "0.01,0.05",
            "--u-ratio",
            "5",
            "--template",
            str(TEMPLATE),
            "--max-parallel",
            "2",
            "--end-time",
            "0.5",
            "--average-from",
            "0.2",
        ],
        tmp_path,
        step_sleep=0.03,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    running = [int(m) for m in re.findall(r"running (\d+)", proc.stdout)]
    assert max(running) == 2, proc.stdout  # two at once, never more
    rows = read_csv(tmp_path / "regimeMap/regime-map.csv")
    assert {n: r["regime"] for n, r in rows.items()} == {
        "NBo48_aCoh0.01_u5": "bubbling",
        "NBo48_aCoh0.05_u5": "bubbling",
        "NBo3840_aCoh0.01_u5": "bubblingClustering",
        "NBo3840_aCoh0.05_u5": "bubblelessExpansion",
    }
    assert all(r["status"] == "done" for r in rows.values())
    assert all(float(r["latest_time"]) == 0.5 for r in rows.values())
    data = json.loads((tmp_path / "regimeMap/regime-map.json").read_text())
    evidence = {p["name"]: p for p in data["points"]}["NBo3840_aCoh0.05_u5"]
    assert evidence["F_Rtau_lt_1"] == pytest.approx(1 - np.exp(-3840 * 0.05 / 20))
    assert evidence["sources"]["F.dat"].endswith("shearYieldRatio/0/F.dat")
    assert any("F = " in reason for reason in evidence["reasons"])
    assert data["settings"]["average_from"] == 0.2
    for name in rows:
        case = tmp_path / "regimeMap" / name
        assert FoamFile(case / "system/controlDict")["endTime"] == 0.5
        assert fake_runs(case) == ["start 0"]
    # plots of the study
    assert run_cli(["plot", "regimeMap"], tmp_path).returncode == 0
    for ext in ("png", "svg"):
        assert (tmp_path / f"regimeMap/plots/regime-map.{ext}").stat().st_size > 1000


def test_failed_point_is_kept_and_reported(tmp_path: Path) -> None:
    args = [
        "regime-map",
        "--nbo",
        "48,20000",
        "--alpha-coh1",
        "0.01",
        "--template",
        str(TEMPLATE),
        "--max-parallel",
        "2",
        "--end-time",
        "0.3",
    ]
    proc = run_cli(args, tmp_path)
    assert proc.returncode == 1
    assert "FAILED NBo20000_aCoh0.01_u5" in proc.stderr
    rows = read_csv(tmp_path / "regimeMap/regime-map.csv")
    bad = rows["NBo20000_aCoh0.01_u5"]
    assert (bad["status"], bad["regime"]) == ("failed", "n/a")
    assert "exit code 1" in bad["message"] and "fake divergence" in bad["message"]
    log = tmp_path / "regimeMap/NBo20000_aCoh0.01_u5/log.fakeCohesiveFoam"
    assert f"log: {log}" in bad["message"]
    assert "FOAM FATAL ERROR" in log.read_text()
    assert rows["NBo48_aCoh0.01_u5"]["status"] == "done"
    manifest = json.loads((tmp_path / "regimeMap/study.json").read_text())
    assert manifest["points"]["NBo20000_aCoh0.01_u5"]["status"] == "failed"
    # rerun: the failed point stays failed (not rerun), nothing is dropped
    again = run_cli(args, tmp_path)
    assert again.returncode == 1
    assert "failed earlier" in again.stdout
    assert fake_runs(log.parent) == ["start 0"]
    assert set(read_csv(tmp_path / "regimeMap/regime-map.csv")) == set(rows)
    # on request it is retried, its earlier logs kept aside
    retry = run_cli([*args, "--retry-failed"], tmp_path)
    assert retry.returncode == 1
    assert (log.parent / "logs.attempt1/log.fakeCohesiveFoam").is_file()


def test_interrupt_and_resume(tmp_path: Path) -> None:
    """Ctrl-C in mid-sweep, then the same command: finished points are not
    recomputed, interrupted ones continue from their latest time."""
    args = [
        "regime-map",
        "--nbo",
        "48,3840",
        "--alpha-coh1",
        "0.01,0.05",
        "--template",
        str(TEMPLATE),
        "--max-parallel",
        "2",
        "--end-time",
        "1",
        "--progress",
        "plain",
    ]
    study_dir = tmp_path / "regimeMap"
    manifest_path = study_dir / "study.json"
    proc = subprocess.Popen(
        [str(COHESIVEFOAM), *args],
        cwd=tmp_path,
        # the N_Bo 3840 points wait at t = 0.5 (written): the sweep is caught
        # there however fast or loaded the machine is
        env={**fake_env(0.02), "FAKE_HOLD_NBO": "3840", "FAKE_HOLD_AT": "0.5"},
        preexec_fn=interruptible,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )

    def mid_sweep() -> bool:
        if not manifest_path.is_file():
            return False
        points = study.load_manifest(study_dir)["points"]
        done = [n for n, p in points.items() if p.get("status") == "done"]
        running = [n for n, p in points.items() if p.get("status") == "running"]
        # a point with a complete write: the directory of a time appears
        # before its files, and a SIGINT then would leave nothing to resume
        partial = [n for n in running if 0.25 <= complete_latest(study_dir / n) < 1]
        return len(done) >= 2 and bool(partial)

    def complete_latest(case: Path) -> float:
        cut_writes = {float(t) for t, _ in study.incomplete_times(case)}
        return max(
            (t for t in outputs.time_directories(case) if t not in cut_writes),
            default=0.0,
        )

    try:
        wait_for(mid_sweep, timeout=60)
    finally:
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, out + err
    assert "rerun the same command" in err
    points = json.loads(manifest_path.read_text())["points"]
    done = sorted(n for n, p in points.items() if p["status"] == "done")
    cut = sorted(n for n, p in points.items() if p["status"] == "interrupted")
    assert len(done) >= 2 and cut and len(done) + len(cut) <= 4
    before: dict[str, tuple[float, int]] = {}  # points with results
    unstarted: list[str] = []  # cut before their first write
    for name in cut:
        case = study_dir / name
        # the newest complete time (a kill may cut the write of the last one)
        latest = complete_latest(case)
        assert latest < 1
        if latest > 0:
            before[name] = (
                latest,
                (case / f"{latest:g}/alpha.particles").stat().st_mtime_ns,
            )
        else:
            unstarted.append(name)
    assert before, "no point was interrupted with results"
    done_stamp = {
        n: (study_dir / n / "1/alpha.particles").stat().st_mtime_ns for n in done
    }

    def log_sizes() -> dict[str, int]:
        logs = {n: study_dir / n / "log.fakeCohesiveFoam" for n in cut}
        return {n: p.stat().st_size if p.exists() else -1 for n, p in logs.items()}

    # no fake solver survives the interrupt
    time.sleep(0.3)
    sizes = log_sizes()
    time.sleep(0.3)
    assert sizes == log_sizes()

    again = run_cli(args, tmp_path, step_sleep=0.0)
    assert again.returncode == 0, again.stdout + again.stderr
    for name in done:  # not recomputed
        assert fake_runs(study_dir / name) == ["start 0"]
        assert (
            study_dir / name / "1/alpha.particles"
        ).stat().st_mtime_ns == done_stamp[name]
        assert f"{name}: done earlier, skipped" in again.stdout
    for name, (latest, mtime) in before.items():  # continued, nothing lost
        case = study_dir / name
        assert f"{name}: resumed from t = {latest:g}" in again.stdout
        assert fake_runs(case) == ["start 0", f"start {latest:g}"]
        assert (case / f"{latest:g}/alpha.particles").stat().st_mtime_ns == mtime
        assert outputs.time_directories(case) == [0, 0.25, 0.5, 0.75, 1]
        assert (case / "log.fakeCohesiveFoam.resume-1").is_file()
        series = outputs.read_series(case, "F.dat")
        assert series is not None
        times = series.column("time")
        assert np.allclose(times, np.arange(1, 21) * 0.05)  # no gap, no repeat
        assert FoamFile(case / "system/controlDict")["startFrom"] == "latestTime"
    for name in unstarted:  # nothing to keep: run from the start
        assert fake_runs(study_dir / name) == ["start 0"]
        assert outputs.latest_time(study_dir / name) == 1
    rows = read_csv(study_dir / "regime-map.csv")
    assert len(rows) == 4 and all(r["status"] == "done" for r in rows.values())


def test_slurm_without_sbatch_is_a_clear_error(tmp_path: Path) -> None:
    env = fake_env()
    env["PATH"] = (
        f"{FAKE_BIN}{os.pathsep}{Path(sys.executable).parent}{os.pathsep}/usr/bin:/bin"
    )
    if any((Path(d) / "sbatch").exists() for d in env["PATH"].split(os.pathsep)):
        pytest.skip("sbatch is installed here")
    proc = subprocess.run(
        [
            str(COHESIVEFOAM),
            "regime-map",
            "--nbo",
            "48",
            "--alpha-coh1",
            "0.01",
            "--template",
            str(TEMPLATE),
            "--slurm",
        ],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert proc.returncode == 2
    assert "sbatch" in proc.stderr and "--slurm" in proc.stderr
    assert not (tmp_path / "regimeMap").exists()


def test_slurm_mode_submits_a_job_per_point(tmp_path: Path) -> None:
    """With a stand-in sbatch that runs the job script where it is."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    sbatch = bin_dir / "sbatch"
    sbatch.write_text(
        "#!/bin/bash\n"
        'echo "$@" >> "$(dirname "$0")/sbatch-calls.txt"\n'
        'for a in "$@"; do script="$a"; done\n'
        "echo 4242\n"
        'bash "$script"\n'
    )
    sbatch.chmod(0o755)
    env = fake_env()
    env["PATH"] = f"{bin_dir}{os.pathsep}{env['PATH']}"
    proc = subprocess.run(
        [
            str(COHESIVEFOAM),
            "regime-map",
            "--nbo",
            "48,3840",
            "--alpha-coh1",
            "0.01",
            "--template",
            str(TEMPLATE),
            "--slurm",
            "--partition",
            "short",
            "--time",
            "0:10:00",
            "--ranks",
            "1",
            "--end-time",
            "0.25",
        ],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    calls = (bin_dir / "sbatch-calls.txt").read_text().splitlines()
    assert len(calls) == 2
    assert all(
        "--partition=short" in c and "--time=0:10:00" in c and "--wait" in c
        for c in calls
    )
    rows = read_csv(tmp_path / "regimeMap/regime-map.csv")
    assert {r["status"] for r in rows.values()} == {"done"}
    assert (tmp_path / "regimeMap/NBo48_aCoh0.01_u5/cohesivefoam-job.sh").is_file()


def test_progress_plain_and_live(tmp_path: Path) -> None:
    case = tmp_path / "p"
    case.mkdir()
    (case / "log.app").write_text("Time = 0.1\n\nTime = 0.35\n")
    plain_out = io.StringIO()
    plain = runner.Progress(3, plain_out)
    plain.started("p", case, "started")
    plain.finished("p", "done")
    assert plain_out.getvalue().splitlines() == [
        "[done 0/3, running 1, failed 0] p: started",
        "[done 1/3, running 0, failed 0] p: done",
    ]
    live_out = io.StringIO()
    live = runner.LiveProgress(3, {"p": 1.0}, live_out)
    live.started("p", case, "started")
    block = live.block()
    assert block[0].startswith("regime map: done 0/3, running 1, failed 0")
    assert block[1] == "  p: t = 0.35 / 1 (35 %)"
    live.redraw()
    assert "\x1b[" in live_out.getvalue()  # redrawn in place


def test_end_time_that_is_no_write_time_is_done_from_the_log(tmp_path: Path) -> None:
    """OpenFOAM does not write the end time when it is no write time."""
    case = tmp_path / "c"
    shutil.copytree(TEMPLATE, case)
    (case / "0.25").mkdir()
    log = case / "log.fakeCohesiveFoam"
    settings = runner.StudySettings(TEMPLATE, tmp_path, [study.Point(1, 1, 1)])
    r = runner.StudyRunner(settings, runner.RunOptions(env=fake_env()))
    log.write_text("Time = 0.3\n\nExecutionTime = 1 s  ClockTime = 1 s\n\nEnd\n")
    status, message = r.evaluate(case, 0, ["log.Allrun"])
    assert status == "failed" and "before endTime 1" in message
    log.write_text("Time = 0.9\n\nTime = 0.92\n\nExecutionTime = 1 s\n\nEnd\n")
    assert r.evaluate(case, 0, ["log.Allrun"])[0] == "failed"  # a step short
    log.write_text("Time = 0.9\n\nTime = 0.97\n\nExecutionTime = 1 s\n\nEnd\n")
    assert r.evaluate(case, 0, ["log.Allrun"])[0] == "done"  # within the step
    assert study.is_done(case, 1.0)  # the marker
    log.write_text("Time = 0.9\n\nTime = 1\n\nExecutionTime = 1 s\n\n")
    (case / study.DONE_MARKER).unlink()
    assert r.evaluate(case, 0, ["log.Allrun"])[0] == "failed"  # no End line


def test_resume_from_the_newest_complete_time(tmp_path: Path) -> None:
    proc = regime_map(tmp_path, "--end-time", "0.5")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    case = tmp_path / "regimeMap/NBo48_aCoh0.01_u5"
    _partial_time(case, "0.75")
    assert [n for n, _ in study.incomplete_times(case)] == ["0.75"]
    again = regime_map(tmp_path, "--end-time", "1")
    assert again.returncode == 0, again.stdout + again.stderr
    assert "incomplete time 0.75 (no uniform/time)" in again.stdout
    assert fake_runs(case) == ["start 0", "start 0.5"]
    # moved aside, not deleted
    assert (case / "incomplete-times/0.75/alpha.particles").read_text() == "cut"
    assert outputs.time_directories(case) == [0, 0.25, 0.5, 0.75, 1]
    # a partial *end* time does not pass for a finished run either
    (case / study.DONE_MARKER).unlink()
    (case / "1/uniform/time").unlink()
    third = regime_map(tmp_path, "--end-time", "1")
    assert third.returncode == 0, third.stdout + third.stderr
    assert fake_runs(case)[-1] == "start 0.75"
    assert (case / "incomplete-times/1/alpha.particles").is_file()


def test_retry_failed_after_a_partial_write(tmp_path: Path) -> None:
    proc = regime_map(tmp_path, "--end-time", "0.5")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    study_dir = tmp_path / "regimeMap"
    case = study_dir / "NBo48_aCoh0.01_u5"
    _partial_time(case, "0.75")
    # the point failed when the disk filled up during the write of 0.75
    manifest = json.loads((study_dir / "study.json").read_text())
    manifest["points"][case.name]["status"] = "failed"
    (study_dir / "study.json").write_text(json.dumps(manifest))
    kept = regime_map(tmp_path, "--end-time", "1")
    assert kept.returncode == 1 and "failed earlier" in kept.stdout
    retry = regime_map(tmp_path, "--end-time", "1", "--retry-failed")
    assert retry.returncode == 0, retry.stdout + retry.stderr
    assert fake_runs(case) == ["start 0", "start 0.5"]
    assert read_csv(study_dir / "regime-map.csv")[case.name]["status"] == "done"


def test_verdict_covers_the_whole_window_after_a_resume(tmp_path: Path) -> None:
    """The fake's running F drifts, so a window that lost its start shows."""
    ref = regime_map(
        tmp_path, "--end-time", "1", nbo="3840", study_dir="ref", env_extra=DRIFT
    )
    assert ref.returncode == 0, ref.stdout + ref.stderr
    whole = _verdict(tmp_path, "ref")
    assert whole["regime_source"] == "regime.dat"
    first = regime_map(
        tmp_path, "--end-time", "0.5", nbo="3840", study_dir="cut", env_extra=DRIFT
    )
    assert first.returncode == 0, first.stdout + first.stderr
    case = tmp_path / "cut/NBo3840_aCoh0.01_u5"
    # killed after the fields of 0.5 were written, before the function
    # objects' state was (OpenFOAM writes it after the fields)
    (case / "0.5/uniform/functionObjects/functionObjectProperties").unlink()
    again = regime_map(
        tmp_path, "--end-time", "1", nbo="3840", study_dir="cut", env_extra=DRIFT
    )
    assert again.returncode == 0, again.stdout + again.stderr
    assert fake_runs(case) == ["start 0", "start 0.25"]  # restarted with state
    resumed = _verdict(tmp_path, "cut")
    assert resumed["regime_source"] == "regime.dat"
    assert resumed["F_Rtau_lt_1"] == pytest.approx(whole["F_Rtau_lt_1"], rel=1e-9)


def test_lost_function_object_state_is_joined_not_trusted(tmp_path: Path) -> None:
    ref = regime_map(
        tmp_path, "--end-time", "1", nbo="3840", study_dir="ref", env_extra=DRIFT
    )
    assert ref.returncode == 0, ref.stdout + ref.stderr
    whole = _verdict(tmp_path, "ref")["F_Rtau_lt_1"]
    first = regime_map(
        tmp_path, "--end-time", "0.5", nbo="3840", study_dir="cut", env_extra=DRIFT
    )
    assert first.returncode == 0
    case = tmp_path / "cut/NBo3840_aCoh0.01_u5"
    for t in ("0.25", "0.5"):  # no state anywhere: the statistics restart
        (case / t / "uniform/functionObjects/functionObjectProperties").unlink()
    again = regime_map(
        tmp_path, "--end-time", "1", nbo="3840", study_dir="cut", env_extra=DRIFT
    )
    assert again.returncode == 0, again.stdout + again.stderr
    assert fake_runs(case) == ["start 0", "start 0.5"]
    row = _verdict(tmp_path, "cut")
    # regime.dat's last line covers 0.5 to 1 only: not the verdict
    assert row["regime_source"] == "classifier"
    assert any("restarted its statistics at t = 0.5" in w for w in row["warnings"])
    assert row["F_Rtau_lt_1"] == pytest.approx(whole, rel=1e-9)
    assert "restarted its statistics" in again.stderr


def test_regime_map_csv_lists_every_point_of_the_study(tmp_path: Path) -> None:
    proc = regime_map(tmp_path, "--end-time", "0.25", nbo="48,3840")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    subset = regime_map(tmp_path, "--end-time", "0.25", nbo="3840")
    assert subset.returncode == 0, subset.stdout + subset.stderr
    rows = read_csv(tmp_path / "regimeMap/regime-map.csv")
    assert sorted(rows) == ["NBo3840_aCoh0.01_u5", "NBo48_aCoh0.01_u5"]
    assert {r["status"] for r in rows.values()} == {"done"}
    data = json.loads((tmp_path / "regimeMap/regime-map.json").read_text())
    assert len(data["points"]) == 2


def test_shorter_end_time_reports_the_shorter_window(tmp_path: Path) -> None:
    long = regime_map(
        tmp_path, "--end-time", "1", nbo="3840", study_dir="s", env_extra=DRIFT
    )
    assert long.returncode == 0, long.stdout + long.stderr
    case = tmp_path / "s/NBo3840_aCoh0.01_u5"
    series = outputs.read_series(case, "F.dat")
    assert series is not None
    at_half = dict(
        zip(series.column("time"), series.column("F_Rtau_lt_1"), strict=True)
    )
    short = regime_map(
        tmp_path, "--end-time", "0.5", nbo="3840", study_dir="s", env_extra=DRIFT
    )
    assert short.returncode == 0, short.stdout + short.stderr
    row = _verdict(tmp_path, "s")
    assert (row["end_time"], row["latest_time"]) == (0.5, 1)
    assert row["F_Rtau_lt_1"] == pytest.approx(at_half[0.5], rel=1e-9)
    assert any("ran to t = 1" in w for w in row["warnings"])
    csv_row = read_csv(tmp_path / "s/regime-map.csv")["NBo3840_aCoh0.01_u5"]
    assert (csv_row["end_time"], csv_row["latest_time"]) == ("0.5", "1")


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["--end-time", "-1"], ["--end-time -1", "valid is"]),
        (["--end-time", "0"], ["--end-time 0", "after the template's startTime 0"]),
        (["--end-time", "nan"], ["--end-time nan", "finite"]),
        (["--end-time", "inf"], ["--end-time inf", "finite"]),
        (["--FBubbling", "nan"], ["--FBubbling", "FBubbling >= 0 and FBubbling <= 1"]),
        (["--FBubbleless", "-3"], ["--FBubbleless", "valid is FBubbleless >= 0"]),
        (["--FBubbling", "0.99"], ["--FBubbleless", "FBubbling <= FBubbleless"]),
        (["--speedMax", "-1"], ["--speedMax", "valid is speedMax >= 0 and finite"]),
        (["--average-from", "-0.1"], ["--average-from -0.1", "valid is 0 <= T"]),
        (["--end-time", "0.5", "--average-from", "0.5"], ["--average-from 0.5"]),
        (["--ranks-per-point", "3", "--cores", "2"], ["--ranks-per-point 3", "1 to"]),
        (["--ranks-per-point", "2", "--cores", "2"], ["cannot run a point decomposed"]),
    ],
)
def test_bad_study_options_are_refused_before_anything_is_written(
    tmp_path: Path, args: list[str], words: list[str]
) -> None:
    one_line_error(regime_map(tmp_path, *args), *words)
    assert not (tmp_path / "regimeMap").exists()


@pytest.mark.parametrize(
    ("points", "cores", "cells", "override", "decomposable", "expected"),
    [
        (30, 2, 18445, None, True, (2, 1)),  # P >= C: concurrent points
        (2, 2, 18445, None, True, (2, 1)),
        (1, 2, 18445, None, True, (1, 2)),  # 18 445 cells: 9 222 per rank
        (1, 2, 17999, None, True, (1, 1)),  # below 9 000 per rank: one rank
        (1, 8, 30000, None, True, (1, 3)),  # 30 000 cells: three ranks
        (1, 8, 92225, None, True, (1, 8)),  # pseudo-2D 4 d_p: 10 ranks' worth
        (2, 8, 92225, None, True, (2, 4)),
        (3, 8, 92225, None, True, (3, 2)),  # floor(8 / 3)
        (1, 16, 92225, None, True, (1, 10)),  # capped at 9 000 cells per rank
        (1, 8, None, None, True, (1, 8)),  # size unknown: not capped
        (1, 2, 92225, None, False, (1, 1)),  # serial template
        (4, 8, 4536, 2, True, (4, 2)),  # override wins over the cap
        (10, 8, 92225, 4, True, (2, 4)),
        (10, 8, 92225, 1, False, (8, 1)),
    ],
)
def test_choose_layout(
    points: int,
    cores: int,
    cells: int | None,
    override: int | None,
    decomposable: bool,
    expected: tuple[int, int],
) -> None:
    layout = runner.choose_layout(points, cores, cells, override, decomposable)
    assert (layout.concurrent, layout.ranks) == expected, layout.reason


def test_choose_layout_limits() -> None:
    for bad in (0, 3):
        with pytest.raises(study.StudyError, match="valid is 1 to the cores"):
            runner.choose_layout(2, 2, None, bad)
    with pytest.raises(study.StudyError, match="cannot run a point decomposed"):
        runner.choose_layout(1, 2, None, 2, can_decompose=False)
    # --max-parallel caps the points at once; the cores go to their ranks
    layout = runner.choose_layout(10, 8, 92225, None, True, max_parallel=2)
    assert (layout.concurrent, layout.ranks) == (2, 4)
    assert runner.estimate_cells(study.DEFAULT_TEMPLATE) == 42 * 108
    pseudo = study.DEFAULT_TEMPLATE.parent / "liBedPseudo2D"
    assert runner.estimate_cells(pseudo) == 42 * 108 * 3
    # a resolution switch: the points' own meshes, the largest deciding
    assert runner.estimate_cells(study.DEFAULT_TEMPLATE, "fine") == 85 * 217
    assert runner.estimate_cells(pseudo, "fine") == 85 * 217 * 5
    points = [
        study.Point(48, 0.05, 5, settings=tuple(switches.parse_switch(spec)))
        for spec in ("resolution=fine", "resolution=preview")
    ]
    assert runner.study_cells(study.DEFAULT_TEMPLATE, points) == 85 * 217
    plain = [study.Point(48, 0.05, 5)]
    assert runner.study_cells(study.DEFAULT_TEMPLATE, plain) == 42 * 108
    # a geometry switch: liBed2D made pseudo-2D counts as liBedPseudo2D
    for resolution in ("coarse", "fine"):
        assert runner.estimate_cells(
            study.DEFAULT_TEMPLATE, resolution, "pseudo2D"
        ) == runner.estimate_cells(pseudo, resolution)
    deep = [
        study.Point(48, 0.05, 5, settings=(*switches.parse_switch(r), g))
        for r in ("resolution=fine", "resolution=coarse")
        for g in switches.parse_switch("geometry=2D,pseudo2D")
    ]
    assert runner.study_cells(study.DEFAULT_TEMPLATE, deep) == 85 * 217 * 5
    assert runner.can_decompose(pseudo)
    # liBed2D's Allrun takes -np (runSolver: decomposePar, mpirun,
    # reconstructPar); an Allrun without it cannot be decomposed
    assert runner.can_decompose(study.DEFAULT_TEMPLATE)


def test_the_cli_prints_its_layout_and_runs_decomposed(tmp_path: Path) -> None:
    proc = regime_map(tmp_path, "--end-time", "0.25", "--cores", "2", nbo="48,3840")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert (
        "parallel layout: 2 points at once, 1 rank per point "
        "(2 points >= 2 cores: points run concurrently)" in proc.stdout
    )
    # a template the runner decomposes itself (no Allrun, a decomposeParDict)
    template = tmp_path / "par"
    shutil.copytree(TEMPLATE, template)
    (template / "Allrun").unlink()
    (template / "system/decomposeParDict").write_text(
        "numberOfSubdomains 1;\nmethod metis;\n"
    )
    proc = regime_map(
        tmp_path,
        "--end-time",
        "0.25",
        "--cores",
        "2",
        template=template,
        study_dir="par-study",
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "1 point at once, 2 MPI ranks (METIS) per point" in proc.stdout
    case = tmp_path / "par-study/NBo48_aCoh0.01_u5"
    assert (case / "fake-mpirun.txt").read_text().startswith("-np 2 ")
    assert "numberOfSubdomains 2" in (case / "fake-decomposePar.txt").read_text()
    # and the override
    proc = regime_map(
        tmp_path,
        "--end-time",
        "0.25",
        "--cores",
        "2",
        "--ranks-per-point",
        "1",
        template=template,
        study_dir="par-study2",
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "1 rank per point (--ranks-per-point 1)" in proc.stdout
