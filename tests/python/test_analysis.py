"""The analysis of one case (cohesivefoam.analysis): the verdict from
synthetic outputs whose distributions are known, regime.dat's last line,
drifting windows, binary and corrupt output files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fake_study import (
    rtau_samples,
    synthetic_case,
    write_table,
)

from cohesivefoam import (
    analysis,
    summary,
)
from cohesivefoam.cli import main
from cohesivefoam.regimes import Thresholds

T = Thresholds()


@pytest.mark.parametrize(
    ("fraction", "expected"),
    [
        (0.3, "bubbling"),
        (0.79, "bubbling"),
        (0.81, "bubblingClustering"),
        (0.97, "bubblingClustering"),
        (1.0, "bubblelessExpansion"),
    ],
)
def test_classifier_on_synthetic_distributions(
    tmp_path: Path, fraction: float, expected: str
) -> None:
    rng = np.random.default_rng(3)
    # a uniform bed: 80 % of the bed cells at eps_s 0.40 to 0.42 (the study's case)
    alpha = np.concatenate(
        [rng.uniform(0.401, 0.419, 800), rng.uniform(0.38, 0.44, 200), np.zeros(300)]
    )
    case = synthetic_case(tmp_path, rtau_samples(fraction), alpha, (0.41, 0.41, 0, 0.2))
    r = analysis.analyse_case(case)
    assert r.F_Rtau_lt_1 == pytest.approx(fraction, abs=1e-9)
    assert r.alphaSpread is not None and r.alphaSpread <= T.alphaSpreadMax
    assert r.regime == expected
    assert r.regime_source == "classifier"
    assert "regime.dat" in r.missing


def test_regime_dat_last_line_is_the_verdict(tmp_path: Path) -> None:
    header = (
        "time regime F_Rtau_lt_1 alphaSpread alphaBed alphaEmulsion "
        "meanSolidsSpeed tensileCellFraction"
    )
    write_table(
        tmp_path / "postProcessing/fluidizationRegime/0/regime.dat",
        header,
        [
            "0.5 bubbling 0.4 0.3 0.45 0.55 0.05 0.01",
            "1 bubblingClustering 0.85 0.3 0.45 0.55 0.04 0.1",
        ],
    )
    r = analysis.analyse_case(tmp_path)
    assert (r.regime, r.regime_source) == ("bubblingClustering", "regime.dat")
    assert r.F_Rtau_lt_1 == pytest.approx(0.85)
    assert r.tensileCellFraction == pytest.approx(0.1)


def test_a_drifting_window_is_reported(tmp_path: Path) -> None:
    """regime.dat's and Theta.dat's _drift columns (batchMeans::drift, the
    window's halves apart in standard errors): |z| > 3 is a warning naming
    the average, in the analysis and in the summary; |z| <= 3 and NaN (too
    few batches) are not."""
    header = (
        "time regime F_Rtau_lt_1 alphaSpread alphaBed alphaEmulsion "
        "meanSolidsSpeed tensileCellFraction F_stdErr alphaBed_stdErr "
        "alphaEmulsion_stdErr meanSolidsSpeed_stdErr tensileCellFraction_stdErr "
        "nBatches batchSize windowStart F_drift alphaBed_drift "
        "alphaEmulsion_drift meanSolidsSpeed_drift tensileCellFraction_drift"
    )
    write_table(
        tmp_path / "postProcessing/fluidizationRegime/0/regime.dat",
        header,
        [
            "1.2 bubblingClustering 1 0.13 0.46 0.51 0.018 1 0 0.005 0.0007 "
            "0.0002 0 22 32 0.5 0 -1.2 2.9 -9.4 nan"
        ],
    )
    write_table(
        tmp_path / "postProcessing/granularTemperatureAverage/0/Theta.dat",
        "time Theta_instant Theta_mean Theta_stdErr nBatches batchSize "
        "windowStart Theta_drift",
        ["1.2 7e-06 6.1e-06 7.8e-08 22 32 0.5 3.5"],
    )
    r = analysis.analyse_case(tmp_path)
    assert r.drifts["meanSolidsSpeed"] == pytest.approx(-9.4)
    assert "tensileCellFraction" not in r.drifts  # NaN: not known
    drifting = [w.split()[0] for w in r.warnings if "drifts over" in w]
    assert sorted(drifting) == ["Theta_mean", "meanSolidsSpeed"]
    assert "by -9.4 standard errors" in " ".join(r.warnings)
    text = summary.format_summary(summary.summary_lines(tmp_path))
    assert text.count("drifts over the averaging window") == 2


def test_binary_regime_dat_and_corrupt_rows_are_reported(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    case = synthetic_case(
        tmp_path, rtau_samples(0.9), np.full(100, 0.5), (0.45, 0.55, 0.02, 0.1)
    )
    regime = case / "postProcessing/fluidizationRegime/0/regime.dat"
    regime.parent.mkdir(parents=True)
    regime.write_bytes(b"\x00\xff\xfe binary \x00\x01")
    write_table(
        case / "postProcessing/shearYieldRatio/0/F.dat",
        "time F_Rtau_lt_1 nSamples",
        ["0.1 0.9 10", "0.2 0.9", "0.3 0.9 x", "0.4 0.9 10", "0.5 0."],
    )
    f_dat = case / "postProcessing/shearYieldRatio/0/F.dat"
    f_dat.write_text(f_dat.read_text().rstrip("\n"))  # the last row being written
    assert main(["summary", str(case)]) == 0
    out = capsys.readouterr().out
    assert "regime.dat" in out and "binary data" in out
    assert f"2 corrupt rows skipped in {f_dat} (lines 3, 4)" in out
    r = analysis.analyse_case(case)
    assert r.F_Rtau_lt_1 == pytest.approx(0.9)
