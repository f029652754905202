"""The main job (the top-level ./Allrun): its option checks and, slow, the
whole job on a very short window into a temporary run directory."""

from __future__ import annotations

import os
import subprocess
import time
from pathlib import Path

import pytest

from cohesivefoam.regimes import REGIMES
from cohesivefoam.summary import format_summary, summary_lines
from conftest import FOAM_ENV, PNGS, TOP, TUTORIAL, assert_picture

# ---------------------------------------------------------------------------
# The main job


def _tree(directory: Path) -> dict[str, float]:
    return {
        os.fspath(p.relative_to(directory)): p.stat().st_mtime
        for p in directory.rglob("*")
    }


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["-bogus"], "unknown option -bogus"),
        (["-endTime"], "-endTime needs a value"),
        (["-endTime", "soon"], "-endTime 'soon': must be a number"),
        (["-endTime", "0.1", "-averageStart", "0.2"], "-averageStart '0.2': must be"),
    ],
)
def test_main_job_rejects_bad_options(args: list[str], message: str) -> None:
    proc = subprocess.run(
        [str(TOP / "Allrun"), *args], capture_output=True, text=True, timeout=60
    )
    assert proc.returncode == 1
    assert message in proc.stderr
    assert "Usage: Allrun" in proc.stderr


@pytest.mark.slow
def test_main_job(tmp_path: Path) -> None:
    run_dir = tmp_path / "run"
    before = _tree(TUTORIAL)
    start = time.monotonic()
    proc = subprocess.run(
        [
            str(TOP / "Allrun"),
            "-endTime",
            "0.02",
            "-averageStart",
            "0.005",
            "-runDir",
            str(run_dir),
        ],
        env=FOAM_ENV,
        capture_output=True,
        text=True,
        timeout=1800,
        stdin=subprocess.DEVNULL,
    )
    elapsed = time.monotonic() - start
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    out = proc.stdout
    case = run_dir / "liBed2D"

    # The run reached the end time in its own copy of the tutorial
    assert (case / "0.02" / "alpha.particles").is_file()
    assert (case / "0.02" / "ps.particles").is_file()
    assert "End" in (case / "log.cohesiveTwoPhaseEulerFoam").read_text()
    assert (run_dir / "common" / "RunFunctions").is_file()
    assert _tree(TUTORIAL) == before, "the checked-in tutorial was modified"

    # ParaView
    vtk = list((case / "VTK").rglob("*.vt*"))
    assert len(vtk) >= 2, vtk  # several times
    assert (case / "liBed2D.foam").is_file()

    # Pictures
    for name in PNGS:
        assert_picture(case / "pictures" / name)

    # Progress (plain lines when not a terminal) and the summary
    assert "t = 0.02 / 0.02 s (100 %)" in out
    labels = (
        "regime",
        "F(R_tau < 1)",
        "bed eps_s",
        "emulsion eps_s",
        "mean solids speed [m/s]",
        "mean granular temperature [m2/s2]",
        "wall time",
        "pictures",
        "ParaView",
    )
    summary = {
        line.split("  ", 1)[0].strip(): line.split("  ", 1)[1].strip()
        for line in out.splitlines()
        if "  " in line and not line.startswith(" ")
    }
    for label in labels:
        assert label in summary, (label, out[-2000:])
        assert not summary[label].startswith("n/a"), (label, summary[label])
    regime = summary["regime"].split()[0]
    # any verdict of the rule: on 0.02 s of start-up the whole bed still
    # rises, which the rule calls liftedPlug
    assert regime in REGIMES, regime
    assert 0.0 <= float(summary["F(R_tau < 1)"].split()[0]) <= 1.0
    assert 0.3 < float(summary["bed eps_s"].split()[0]) < 0.65
    # The decider's averages come with their standard errors and window
    assert "averaging window" in summary, out[-2000:]
    assert "±" in summary["F(R_tau < 1)"], summary["F(R_tau < 1)"]
    wall = float(summary["wall time"].split()[0])
    assert 0 < wall < elapsed
    assert str(case / "pictures") in summary["pictures"]

    # The same summary as the command
    assert format_summary(summary_lines(case, 0.005)).splitlines()[1] in out
