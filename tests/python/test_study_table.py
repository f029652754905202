"""cohesivefoam table (cohesivefoam.study_table): a study's deciding figures
with their standard errors, from regime-map.json."""

from __future__ import annotations

import csv
import io
import subprocess
from pathlib import Path

import pytest
from fake_study import COHESIVEFOAM, one_line_error

from cohesivefoam import analysis, study, switches
from cohesivefoam.study_table import with_error


def test_value_with_its_error() -> None:
    assert with_error(0.36770115, 0.00536) == "0.3677 ± 0.0054"
    assert with_error(0.0081310, 0.0015454) == "0.0081 ± 0.0015"
    assert with_error(1.0, 0.0) == "1 ± 0"
    assert with_error(1.5226e-3, 1.0647e-5) == "0.001523 ± 1.1e-05"
    assert with_error(1.3e-5, 2.1e-7) == "1.300e-05 ± 2.1e-07"
    assert with_error(0.5372, None) == "0.537"
    assert with_error(None, 0.1) == "n/a"
    assert with_error(float("nan"), 0.1) == "n/a"


def _study(tmp_path: Path) -> Path:
    study_dir = tmp_path / "study"
    records = []
    for term, f, drift in (("source", 1.0, 1.2), ("sink", 0.9995, 4.5)):
        (variant,) = switches.combinations([f"dissipationTerm={term}"])
        for nbo in (3840.0, 48.0):
            point = study.Point(nbo, 0.01, 5.0, settings=variant)
            result = analysis.CaseResult(
                regime="bubblingClustering" if nbo > 48 else "bubbling",
                F_Rtau_lt_1=f if nbo > 48 else 0.54,
                alphaBed=0.3677,
                alphaEmulsion=0.3939,
                meanSolidsSpeed=0.00813,
                Theta_mean=1.52e-3,
                tensileCellFraction=0.0,
                latest_time=3.0,
                standard_errors={
                    "F_Rtau_lt_1": 0.0,
                    "alphaBed": 0.0054,
                    "alphaEmulsion": 0.0013,
                    "meanSolidsSpeed": 0.0015,
                    "Theta_mean": 1.1e-5,
                },
                drifts={"alphaBed": drift},
                window={"start": 1.0},
            )
            records.append(
                study.point_record(point, "done", "", study_dir / point.name, result)
            )
    study.write_reports(study_dir, records, {})
    return study_dir


def test_table_of_a_study(tmp_path: Path) -> None:
    study_dir = _study(tmp_path)
    proc = subprocess.run(
        [str(COHESIVEFOAM), "table", str(study_dir)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[0].startswith("| N_Bo | alpha_coh,1 | u/u_mf | switches | regime |")
    assert len(lines) == 2 + 4
    # every row has the heading's number of cells (no stray '|' in a cell)
    assert {line.count("|") for line in lines} == {lines[0].count("|")}
    # ordered by switches, then N_Bo
    assert [line.split(" | ")[3] for line in lines[2:]] == [
        "dissipationTerm=sink",
        "dissipationTerm=sink",
        "dissipationTerm=source",
        "dissipationTerm=source",
    ]
    assert lines[2].startswith("| 48 | 0.01 | 5 | dissipationTerm=sink | bubbling |")
    row = lines[3]
    assert "| 0.9995 ± 0 |" in row and "| 0.3677 ± 0.0054 |" in row
    assert "| 1 to 3 |" in row and "| 4.5 (not stationary) |" in row
    assert "| 1.2 |" in lines[5]

    csv_out = subprocess.run(
        [str(COHESIVEFOAM), "table", str(study_dir), "--format", "csv"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert csv_out.returncode == 0, csv_out.stderr
    table = list(csv.reader(io.StringIO(csv_out.stdout)))
    assert table[0][:5] == ["N_Bo", "alpha_coh,1", "u/u_mf", "switches", "regime"]
    assert len(table) == 5


@pytest.mark.parametrize("content", [None, "{not json", '{"points": 3}'])
def test_table_without_a_study_is_a_clear_error(
    tmp_path: Path, content: str | None
) -> None:
    study_dir = tmp_path / "nostudy"
    study_dir.mkdir()
    if content is not None:
        (study_dir / "regime-map.json").write_text(content)
    proc = subprocess.run(
        [str(COHESIVEFOAM), "table", str(study_dir)],
        capture_output=True,
        text=True,
        check=False,
    )
    one_line_error(proc, "regime-map.json")


def test_table_of_a_diameter_sweep(tmp_path: Path) -> None:
    """regime-map --dp: each row names its diameter (two points at the same
    N_Bo and alpha_coh,1 would otherwise read alike), smaller first."""
    study_dir = tmp_path / "study"
    records = []
    for dp, umf in ((148e-6, 1.73e-2), (100e-6, 7.9e-3)):
        point = study.Point(48.0, 0.05, 5.0, dp=dp, umf=umf)
        result = analysis.CaseResult(regime="bubbling", F_Rtau_lt_1=0.5)
        records.append(
            study.point_record(point, "done", "", study_dir / point.name, result)
        )
    study.write_reports(study_dir, records, {})
    proc = subprocess.run(
        [str(COHESIVEFOAM), "table", str(study_dir)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[0].startswith("| N_Bo | alpha_coh,1 | u/u_mf | d_p [um] | regime |")
    assert [line.split(" | ")[3] for line in lines[2:]] == ["100", "148"]
