"""The command line (cohesivefoam.cli): options refused with one line,
outputs that cannot be written, and (slow) the tally of 53 bad inputs,
faults and interruptions (tests/fixtures/studytool/tally.py)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from fake_study import (
    COHESIVEFOAM,
    STUDYTOOL,
    TEMPLATE,
    one_line_error,
    plot_study,
    regime_map,
)

from cohesivefoam import (
    study_plots,
)
from cohesivefoam.cli import main


def test_unwritable_outputs_are_one_line_errors(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    # a study directory where nothing can be created (sysfs refuses even root)
    one_line_error(regime_map(tmp_path, study_dir="/sys/cohesivefoam-test"), "/sys")
    # a --out under a file: refused before the case is read
    (tmp_path / "file").write_text("")
    proc = subprocess.run(
        [
            str(COHESIVEFOAM),
            "pictures",
            str(TEMPLATE),
            "--out",
            str(tmp_path / "file/x"),
        ],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    one_line_error(proc, "--out", f"{tmp_path / 'file'} is not a directory")
    # a full disk while the plots are saved
    study_dir = plot_study(tmp_path)

    def full(*_args: object, **_kwargs: object) -> None:
        raise OSError(28, "No space left on device", str(study_dir / "plots"))

    monkeypatch.setattr(study_plots.Figure, "savefig", full)
    assert main(["plot", str(study_dir)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"cohesivefoam: error: No space left on device: {study_dir}/plots"]


@pytest.mark.parametrize("bad", ["0", "-2", "x", "1.5"])
def test_ranks_per_point_must_be_a_positive_integer(tmp_path: Path, bad: str) -> None:
    proc = regime_map(tmp_path, "--ranks-per-point", bad)
    assert proc.returncode == 2 and "--ranks-per-point" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert not (tmp_path / "regimeMap").exists()


@pytest.mark.slow
def test_tally_of_bad_inputs_has_no_crash_and_nothing_silent() -> None:
    """tests/fixtures/studytool/tally.py: 53 bad inputs, faults and interruptions."""
    proc = subprocess.run(
        [sys.executable, str(STUDYTOOL / "tally.py"), "-v"],
        capture_output=True,
        text=True,
        timeout=900,
        check=False,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    last = proc.stdout.strip().splitlines()[-1]
    assert last.endswith("crash 0, silent 0"), proc.stdout
