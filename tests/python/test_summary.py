"""The summary of one case (cohesivefoam.summary, ``cohesivefoam
summary``): its values and the files it misses."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fake_study import (
    rtau_samples,
    synthetic_case,
)

from cohesivefoam import (
    summary,
)
from cohesivefoam.cli import main


def test_summary_reports_values_and_missing_files(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    case = synthetic_case(
        tmp_path, rtau_samples(0.9), np.full(100, 0.5), (0.45, 0.55, 0.02, 0.1)
    )
    (case / "system/controlDict").write_text(
        "application fakeCohesiveFoam;\nendTime 1;\n"
    )
    (case / "log.fakeCohesiveFoam").write_text(
        "Time = 0.5\nExecutionTime = 10 s  ClockTime = 11 s\n"
    )
    (case / "log.fakeCohesiveFoam.resume-1").write_text(
        "Time = 1\nExecutionTime = 2.5 s  ClockTime = 3 s\n"
    )
    assert main(["summary", str(case)]) == 0
    out = capsys.readouterr().out
    lines = {
        ln.split("  ", 1)[0].strip(): ln.split("  ", 1)[1].strip()
        for ln in out.splitlines()
    }
    assert lines["regime"].startswith("bubblingClustering (classified")
    assert lines["F(R_tau < 1)"] == "0.9000"
    assert lines["bed eps_s"] == "0.4500"
    assert lines["emulsion eps_s"] == "0.5500"
    assert lines["mean solids speed [m/s]"] == "0.02"
    assert lines["mean granular temperature [m2/s2]"].startswith("n/a (missing ")
    assert (
        "granularTemperatureAverage/<startTime>/Theta.dat"
        in lines["mean granular temperature [m2/s2]"]
    )
    assert lines["wall time"] == "12.5 s over 2 runs"
    assert str(case / "postProcessing/bedStatistics/0/bedStatistics.dat") in out
    # nothing at all: every quantity n/a, naming its file
    empty = tmp_path / "empty"
    (empty / "system").mkdir(parents=True)
    (empty / "system/controlDict").write_text("application fakeCohesiveFoam;\n")
    text = summary.format_summary(summary.summary_lines(empty))
    assert text.count("n/a (missing") >= 6
    assert "log.fakeCohesiveFoam" in text
