"""The benchmark suite (bench/run) runs and writes a well-formed table.

Only the suite itself is checked: every section is present and every
measured number is finite and positive.  The speed targets are printed by
bench/run, never asserted here.
"""

from __future__ import annotations

import csv
import math
import subprocess
from pathlib import Path

import pytest

from conftest import TOP

SECTIONS = (
    "step",
    "instructions",
    "scaling",
    "lambertW",
    "memory",
    "regime",
    "throughput",
)


@pytest.mark.slow
@pytest.mark.parallel
def test_bench_quick(tmp_path: Path) -> None:
    output = tmp_path / "bench.csv"
    proc = subprocess.run(
        [
            str(TOP / "bench" / "run"),
            "--quick",
            "--repeats",
            "1",
            "--output",
            str(output),
            "--workdir",
            str(tmp_path / "work"),
        ],
        capture_output=True,
        text=True,
        timeout=1800,
        check=False,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert str(output) in proc.stdout
    with open(output, newline="") as f:
        rows = list(csv.DictReader(f))
    assert rows, "empty CSV"
    assert set(SECTIONS) <= {r["section"] for r in rows}
    for row in rows:
        if row["section"] == "meta":
            continue
        label = f"{row['section']} / {row['case']} / {row['metric']}"
        for column in ("median", "min", "max"):
            value = float(row[column])
            assert math.isfinite(value) and value > 0, f"{label}: {column} = {value}"
        assert row["repeats"] == "1", f"{label}: {row['repeats']} repeats"
        if row["baseline"]:
            ratio = float(row["ratio"])
            assert math.isfinite(ratio) and ratio > 0, f"{label}: ratio = {ratio}"
    # The metrics the issue asks for, by section
    metrics = {(r["section"], r["metric"]) for r in rows}
    for wanted in (
        ("step", "cell-steps/s (solver wall)"),
        ("instructions", "instructions per cell-step"),
        ("scaling", "parallel efficiency"),
        ("lambertW", "W evaluations/s (CPU)"),
        ("lambertW", "max relative error of W"),
        ("memory", "peak RSS per cell"),
        ("regime", "mean time step"),
        ("regime", "wall per simulated second"),
        ("throughput", "bed-seconds per core-hour"),
        ("throughput", "projected 30-point map on 2 cores"),
    ):
        assert wanted in metrics, f"missing {wanted}"
    cases = {r["case"] for r in rows if r["section"] == "step"}
    assert len(cases) == 4, cases
    # throughput: three variants, the ratio of the stock baseline to itself 1
    throughput = {
        r["case"]: r
        for r in rows
        if (r["section"], r["metric"]) == ("throughput", "bed-seconds per core-hour")
    }
    assert len(throughput) == 3, throughput.keys()
    assert float(throughput["stock, previous settings"]["ratio"]) == 1.0
