"""The function objects' output readers (cohesivefoam.outputs): series
merged over restarts, the times of a log, cumulative columns joined across
a restart that lost the statistics' state."""

from __future__ import annotations

from pathlib import Path

import pytest
from fake_study import (
    write_table,
)

from cohesivefoam import (
    outputs,
)


def test_series_merged_over_restarts_and_truncated_row_skipped(tmp_path: Path) -> None:
    d = tmp_path / "postProcessing/shearYieldRatio"
    write_table(
        d / "0/F.dat",
        "time F_Rtau_lt_1 nSamples",
        ["0.1 0.5 10", "0.2 0.5 10", "0.3 0.9 10"],
    )
    # restarted from 0.2: its rows supersede the first segment's from 0.2 on
    write_table(
        d / "0.2/F.dat",
        "time F_Rtau_lt_1 nSamples",
        ["0.3 0.7 10", "0.4 0.7 10", "0.5 0."],
    )
    table = outputs.read_series(tmp_path, "F.dat")
    assert table is not None
    assert list(table.column("time")) == [0.1, 0.2, 0.3, 0.4]
    assert list(table.column("F_Rtau_lt_1")) == [0.5, 0.5, 0.7, 0.7]
    assert [p.parent.name for p in table.sources] == ["0", "0.2"]


def test_log_times(tmp_path: Path) -> None:
    log = tmp_path / "log.x"
    log.write_text(
        "Time = 0.1\nExecutionTime = 1.5 s  ClockTime = 2 s\n\n"
        "Time = 0.2\nExecutionTime = 3.25 s  ClockTime = 4 s\n\nTime = 0.3\n"
    )
    assert outputs.log_simulated_time(log) == pytest.approx(0.3)
    assert outputs.log_execution_time(log) == pytest.approx(3.25)
    assert outputs.log_simulated_time(tmp_path / "log.none") is None


def test_rebase_cumulative_joins_segments_with_lost_state(tmp_path: Path) -> None:
    d = tmp_path / "postProcessing/shearYieldRatio"
    # samples 0.2 (x2), 0.4 (x2) | restart at 0.2 lost the state: 0.6, 0.6
    write_table(
        d / "0/F.dat",
        "time F_Rtau_lt_1 nSamples",
        ["0.1 0.2 1", "0.2 0.2 2", "0.3 0.2667 3"],
    )
    write_table(
        d / "0.2/F.dat", "time F_Rtau_lt_1 nSamples", ["0.3 0.6 1", "0.4 0.6 2"]
    )
    table = outputs.read_series(tmp_path, "F.dat")
    assert table is not None
    joined = outputs.rebase_cumulative(table, "F_Rtau_lt_1", "nSamples")
    assert list(joined.column("nSamples")) == [1, 2, 3, 4]
    assert joined.column("F_Rtau_lt_1")[-1] == pytest.approx((0.4 + 1.2) / 4)
    assert joined.notes and "restarted its statistics at t = 0.2" in joined.notes[0]
    # restored state: nothing to join
    write_table(
        d / "0.2/F.dat", "time F_Rtau_lt_1 nSamples", ["0.3 0.3 3", "0.4 0.4 4"]
    )
    table = outputs.read_series(tmp_path, "F.dat")
    assert table is not None
    same = outputs.rebase_cumulative(table, "F_Rtau_lt_1", "nSamples")
    assert same.rows == table.rows and not same.notes
