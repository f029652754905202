"""Tests of the regime-map study tool (python/cohesivefoam), issue 7.

Runs use a fake solver (tests/studytool/bin/fakeCohesiveFoam, a Python
script that steps in time with sleeps and writes the function-object outputs
of docs/CONVENTIONS.md) in a fake template case (tests/studytool/fakeBed), so
that nothing here needs OpenFOAM and everything is fast.
"""

from __future__ import annotations

import contextlib
import csv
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
from foamlib import FoamFile

from cohesivefoam import (
    analysis,
    outputs,
    procs,
    regimes,
    runner,
    study,
    study_plots,
    summary,
)
from cohesivefoam.cli import main
from cohesivefoam.regimes import Evidence, Thresholds, classify

HERE = Path(__file__).resolve().parent
FAKE = HERE / "studytool"
TEMPLATE = FAKE / "fakeBed"
FAKE_BIN = FAKE / "bin"
COHESIVEFOAM = Path(sys.executable).parent / "cohesivefoam"


def fake_env(step_sleep: float = 0.0) -> dict[str, str]:
    env = dict(os.environ)
    env["PATH"] = f"{FAKE_BIN}{os.pathsep}{env['PATH']}"
    env["FAKE_STEP_SLEEP"] = str(step_sleep)
    env["WM_PROJECT_DIR"] = env.get("WM_PROJECT_DIR", "/nonexistent-no-foam-needed")
    return env


@pytest.fixture()
def fake_path(monkeypatch: pytest.MonkeyPatch) -> None:
    for key, value in fake_env().items():
        monkeypatch.setenv(key, value)


def down(x: float) -> float:
    return float(np.nextafter(x, -np.inf))


def up(x: float) -> float:
    return float(np.nextafter(x, np.inf))


# ---------------------------------------------------------------------------
# Classifier: at and around each threshold

T = Thresholds()
UNIFORM = {
    "alphaBed": 0.41,
    "alphaEmulsion": 0.41,
    "alphaSpread": 0.01,
    "meanSolidsSpeed": 1e-4,
    "bandFraction": 0.83,
    "liftVelocity": 0.0,
}
BUBBLY = {
    "alphaBed": 0.45,
    "alphaEmulsion": 0.55,
    "alphaSpread": 0.15,
    "meanSolidsSpeed": 0.05,
    "bandFraction": 0.2,
    "liftVelocity": -1e-3,
}


@pytest.mark.parametrize(
    ("F", "bed", "expected"),
    [
        (0.0, BUBBLY, "bubbling"),
        (down(T.FBubbling), BUBBLY, "bubbling"),
        (T.FBubbling, BUBBLY, "bubblingClustering"),
        (up(T.FBubbling), BUBBLY, "bubblingClustering"),
        (down(T.FBubbleless), UNIFORM, "bubblingClustering"),
        (T.FBubbleless, UNIFORM, "bubblelessExpansion"),
        (1.0, UNIFORM, "bubblelessExpansion"),
        (T.FBubbleless, BUBBLY, "bubblingClustering"),
    ],
)
def test_classifier_F_thresholds(
    F: float, bed: dict[str, float], expected: str
) -> None:
    """F exactly at each threshold meets it (the function object's rule)."""
    c = classify(Evidence(F_Rtau_lt_1=F, **bed))
    assert c.regime == expected, c.reasons


def test_classifier_thresholds_are_the_function_object_entries() -> None:
    """The same names and defaults as the fluidizationRegime template."""
    template = (
        HERE.parent / "etc/caseDicts/postProcessing/fluidizationRegime"
    ).read_text()
    entries = dict(re.findall(r"(?m)^(\w+)\s+([-+.\deE]+);", template))
    assert {k: float(entries[k]) for k in T.as_dict()} == T.as_dict()


def test_classifier_tensile_fraction_threshold() -> None:
    # a still bed channelled in exactly channelFractionMin of the samples
    base = {"F_Rtau_lt_1": 1.0, "channelFraction": T.channelFractionMin, **UNIFORM}
    tf = T.tensileFractionStationary
    at = classify(Evidence(tensileCellFraction=tf, **base))
    below = classify(Evidence(tensileCellFraction=down(tf), **base))
    assert at.regime == "stationary"
    assert below.regime == "bubblelessExpansion"
    # tension in a moving bed is not a stationary bed; F decides then
    moving = dict(base, meanSolidsSpeed=up(T.speedMax))
    assert classify(Evidence(tensileCellFraction=1.0, **moving)).regime == (
        "bubblingClustering"
    )
    still = dict(base, meanSolidsSpeed=T.speedMax)
    assert classify(Evidence(tensileCellFraction=1.0, **still)).regime == ("stationary")
    # at any F, as in the function object
    low_f = dict(still, F_Rtau_lt_1=0.1)
    assert classify(Evidence(tensileCellFraction=tf, **low_f)).regime == ("stationary")
    # not measured (bedStatistics.dat has no such column): not stationary
    unknown = classify(Evidence(**still))
    assert unknown.regime == "bubblelessExpansion"
    assert any("tensileCellFraction not measured" in r for r in unknown.reasons)


def test_classifier_stationary_needs_a_channel_or_a_fixed_bed() -> None:
    """A still tensile bed is stationary when it is channelled in at least
    channelFractionMin of the samples or has not expanded (alphaBed >=
    alphaFixedBed), both inclusive; else, expanded and uniform, it is
    bubble-less (which a bed at alphaFixedBed never is)."""
    still = {"F_Rtau_lt_1": 1.0, "tensileCellFraction": 1.0, **UNIFORM}
    cmin, fixed = T.channelFractionMin, T.alphaFixedBed

    def regime(**change: float) -> str:
        return classify(Evidence(**{**still, **change})).regime

    assert regime(channelFraction=cmin) == "stationary"
    assert regime(channelFraction=down(cmin)) == "bubblelessExpansion"
    assert regime(channelFraction=0.0) == "bubblelessExpansion"
    uniform_at = {"alphaBed": fixed, "alphaEmulsion": fixed}
    assert regime(channelFraction=0.0, **uniform_at) == "stationary"
    below = {"alphaBed": down(fixed), "alphaEmulsion": down(fixed)}
    assert regime(channelFraction=0.0, **below) == "bubblelessExpansion"
    # not tensile: a still bed at alphaFixedBed is not bubble-less either
    assert regime(tensileCellFraction=0.0, **uniform_at) == "bubblingClustering"
    # the channel not measured (no regime.dat): only a fixed bed decides
    unknown = classify(Evidence(**still))
    assert unknown.regime == "bubblelessExpansion"
    assert "channelFraction not measured" in unknown.reasons


def test_classifier_bubbleless_bed_is_at_rest() -> None:
    at = dict(UNIFORM, meanSolidsSpeed=T.speedMax)
    above = dict(UNIFORM, meanSolidsSpeed=up(T.speedMax))
    assert classify(Evidence(F_Rtau_lt_1=1.0, **at)).regime == "bubblelessExpansion"
    assert classify(Evidence(F_Rtau_lt_1=1.0, **above)).regime == "bubblingClustering"


def test_classifier_uniformity_thresholds() -> None:
    tol = 2.0**-7  # exactly representable, so "at" is exact
    th = Thresholds(alphaDifferenceMax=tol)
    e = {
        "F_Rtau_lt_1": 1.0,
        "alphaBed": 0.375,
        "alphaEmulsion": 0.375 + tol,
        "alphaSpread": 0.01,
        "bandFraction": 0.9,
    }
    assert classify(Evidence(meanSolidsSpeed=0.0, **e), th).regime == (
        "bubblelessExpansion"
    )
    tighter = Thresholds(alphaDifferenceMax=down(tol))
    # non-uniform with F about 1: bubblingClustering, moving or at rest
    for speed in (0.05, 0.0):
        assert classify(Evidence(meanSolidsSpeed=speed, **e), tighter).regime == (
            "bubblingClustering"
        )
    # the band fraction is the other uniformity criterion, inclusive
    band = {
        "F_Rtau_lt_1": 1.0,
        "alphaBed": 0.41,
        "alphaEmulsion": 0.41,
        "meanSolidsSpeed": 0.0,
    }
    fmin = T.bandFractionMin
    assert classify(Evidence(bandFraction=fmin, alphaSpread=0.02, **band)).regime == (
        "bubblelessExpansion"
    )
    below = Evidence(bandFraction=down(fmin), alphaSpread=0.02, **band)
    assert classify(below).regime == "bubblingClustering"
    # the pooled spread: off by default (1), a criterion when set
    spread = dict(band, bandFraction=1.0)
    tight = Thresholds(alphaSpreadMax=0.03)
    assert classify(Evidence(alphaSpread=0.5, **spread)).regime == (
        "bubblelessExpansion"
    )
    assert classify(Evidence(alphaSpread=0.03, **spread), tight).regime == (
        "bubblelessExpansion"
    )
    assert classify(Evidence(alphaSpread=up(0.03), **spread), tight).regime == (
        "bubblingClustering"
    )


def test_classifier_lifted_plug_comes_first() -> None:
    """A bed whose centre of mass rises at liftVelocityMax or faster is a
    liftedPlug whatever the rest (inclusive); a measured slower rise, or a
    fall, is not; without the measurement it is not tested."""
    lift = T.liftVelocityMax
    for bed in (UNIFORM, BUBBLY):
        at = classify(Evidence(F_Rtau_lt_1=1.0, **dict(bed, liftVelocity=lift)))
        assert at.regime == "liftedPlug", at.reasons
        below = dict(bed, liftVelocity=down(lift))
        assert classify(Evidence(F_Rtau_lt_1=1.0, **below)).regime != "liftedPlug"
    tensile = dict(UNIFORM, liftVelocity=lift, tensileCellFraction=1.0)
    assert classify(Evidence(F_Rtau_lt_1=1.0, **tensile)).regime == "liftedPlug"
    none = classify(Evidence(F_Rtau_lt_1=1.0, **dict(UNIFORM, liftVelocity=None)))
    assert none.regime == "bubblelessExpansion"
    assert any("liftedPlug not tested" in r for r in none.reasons)
    with pytest.raises(regimes.ThresholdError, match="liftVelocityMax > 0"):
        Thresholds(liftVelocityMax=0.0)
    with pytest.raises(regimes.ThresholdError, match="whole number of eps_s bins"):
        Thresholds(bandWidth=0.025)


def test_band_fraction_of_a_histogram() -> None:
    """The largest share of the bed cells in one band of whole 0.01 bins."""
    upper = np.round(np.arange(1, 101) * 0.01, 2)
    counts = np.zeros(100)
    counts[0] = 1000  # eps_s <= 0.01: freeboard, not bed
    counts[40:42] = 40  # (0.40, 0.42]: 80 cells
    counts[39] = counts[42] = 5
    counts[60] = 10  # a dense cluster
    assert regimes.band_fraction(upper, counts) == pytest.approx(85 / 100)
    assert regimes.band_fraction(upper, counts, 0.01) == pytest.approx(40 / 100)
    assert regimes.band_fraction(upper, counts, 0.04) == pytest.approx(90 / 100)
    assert regimes.band_fraction(upper, np.zeros(100)) is None


def test_classifier_unmeasured_uniformity_is_not_bubbleless() -> None:
    """A criterion without its evidence is not met; the reasons say which."""
    c = classify(Evidence(F_Rtau_lt_1=1.0))
    assert c.regime == "bubblingClustering"
    assert any("bandFraction not measured" in r for r in c.reasons)
    assert any("meanSolidsSpeed not measured" in r for r in c.reasons)


def test_classifier_thresholds_are_parameters_and_missing_F_is_unknown() -> None:
    e = Evidence(F_Rtau_lt_1=0.7)
    assert classify(e).regime == "bubbling"
    assert classify(e, Thresholds(FBubbling=0.6)).regime == "bubblingClustering"
    assert classify(Evidence(F_Rtau_lt_1=None)).regime == regimes.UNKNOWN
    assert classify(Evidence(F_Rtau_lt_1=float("nan"))).regime == regimes.UNKNOWN
    with pytest.raises(regimes.ThresholdError, match="FBubbling <= FBubbleless"):
        Thresholds(FBubbling=0.99)


def test_version_is_the_package_metadata() -> None:
    """One place: python/pyproject.toml, read back from the metadata."""
    import tomllib

    import cohesivefoam

    project = tomllib.loads((HERE.parent / "python/pyproject.toml").read_text())
    assert cohesivefoam.__version__ == project["project"]["version"]
    init = (HERE.parent / "python/cohesivefoam/__init__.py").read_text()
    assert project["project"]["version"] not in init


def test_repository_root_from_cohesivefoam_dir(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from cohesivefoam import repository_root

    (tmp_path / "etc").mkdir()
    (tmp_path / "etc/bashrc").write_text("# a checkout\n")
    monkeypatch.setenv("COHESIVEFOAM_DIR", str(tmp_path))
    assert repository_root() == tmp_path
    # not a checkout, or unset: the checkout the package lies in
    monkeypatch.setenv("COHESIVEFOAM_DIR", str(tmp_path / "nothing"))
    assert repository_root() == HERE.parent
    monkeypatch.delenv("COHESIVEFOAM_DIR")
    assert repository_root() == HERE.parent


def test_cohesivefoam_is_on_path_after_bashrc() -> None:
    proc = subprocess.run(
        [
            "bash",
            "-c",
            'source "$1/etc/bashrc" && command -v cohesivefoam'
            " && cohesivefoam --version",
            "bash",
            str(HERE.parent),
        ],
        env={k: v for k, v in os.environ.items() if k != "COHESIVEFOAM_DIR"},
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    where, version = proc.stdout.split()
    assert Path(where) == HERE.parent / "bin/cohesivefoam"
    import cohesivefoam

    assert version == cohesivefoam.__version__


def _rtau_samples(fraction_below_1: float, n: int = 10000) -> np.ndarray:
    rng = np.random.default_rng(7)
    k = round(fraction_below_1 * n)
    below = rng.uniform(0.01, 0.999, size=k)
    above = rng.uniform(1.001, 50.0, size=n - k)
    return np.concatenate([below, above])


def _write(path: Path, header: str, rows: list[str]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("# " + header + "\n" + "".join(r + "\n" for r in rows))


def _synthetic_case(
    root: Path, rtau: np.ndarray, alpha: np.ndarray, bed: tuple[float, ...]
) -> Path:
    """A case whose outputs are histograms of the given samples."""
    case = root / "case"
    (case / "system").mkdir(parents=True)
    (case / "system/controlDict").write_text("application x;\nendTime 1;\n")
    edges = np.array([0.001, 0.01, 0.1, 0.5, 1.0, 2.0, 10.0, 100.0])
    counts, _ = np.histogram(rtau, bins=np.concatenate([[0.0], edges]))
    cdf = np.cumsum(counts) / counts.sum()
    _write(
        case / "postProcessing/shearYieldRatio/0/RtauCDF.dat",
        "Rtau_upper count CDF",
        [f"{u:g} {c} {f:.9g}" for u, c, f in zip(edges, counts, cdf, strict=True)],
    )
    a_edges = np.round(np.arange(1, 33) * 0.02, 2)
    a_counts, _ = np.histogram(alpha, bins=np.concatenate([[0.0], a_edges]))
    a_cdf = np.cumsum(a_counts) / a_counts.sum()
    _write(
        case / "postProcessing/bedStatistics/0/alphaCDF.dat",
        "alpha_upper count CDF",
        [
            f"{u:.2f} {c} {f:.9g}"
            for u, c, f in zip(a_edges, a_counts, a_cdf, strict=True)
        ],
    )
    _write(
        case / "postProcessing/bedStatistics/0/bedStatistics.dat",
        "time alphaBed alphaEmulsion meanSolidsSpeed tensileToCompressive",
        [
            f"0.5 {' '.join(f'{v:g}' for v in bed)}",
            f"1 {' '.join(f'{v:g}' for v in bed)}",
        ],
    )
    return case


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
    case = _synthetic_case(
        tmp_path, _rtau_samples(fraction), alpha, (0.41, 0.41, 0, 0.2)
    )
    r = analysis.analyse_case(case)
    assert r.F_Rtau_lt_1 == pytest.approx(fraction, abs=1e-9)
    assert r.alphaSpread is not None and r.alphaSpread <= T.alphaSpreadMax
    assert r.regime == expected
    assert r.regime_source == "classifier"
    assert "regime.dat" in r.missing


def test_alpha_spread_separates_uniform_and_bubbling_beds() -> None:
    upper = np.round(np.arange(1, 33) * 0.02, 2)
    narrow = np.zeros(32)
    narrow[20] = 80  # 0.40 - 0.42
    narrow[19] = narrow[21] = 10
    narrow[0] = 500  # freeboard, excluded
    wide = np.zeros(32)
    wide[5:30] = 4
    s_narrow = regimes.alpha_spread(upper, narrow)
    s_wide = regimes.alpha_spread(upper, wide)
    assert s_narrow is not None and s_wide is not None
    # 80 % in the 0.41 bin, 10 % in each neighbour: sqrt(0.2) 0.02
    assert s_narrow == pytest.approx(np.sqrt(0.2) * 0.02)
    # uniform over 0.10 to 0.60: about 0.5 / sqrt(12)
    assert s_wide == pytest.approx(0.5 / np.sqrt(12), rel=0.01)
    assert s_narrow <= 0.03 < s_wide


def test_fraction_from_series_instantaneous_and_cumulative() -> None:
    t = [0.1, 0.2, 0.3, 0.4]
    # instantaneous rows, constant sample count: plain mean over the window
    assert regimes.fraction_from_series(t, [0.2, 0.4, 0.6, 0.8], [50] * 4) == (
        pytest.approx(0.5)
    )
    assert regimes.fraction_from_series(
        t, [0.2, 0.4, 0.6, 0.8], [50] * 4, average_from=0.3
    ) == pytest.approx(0.7)
    # running fraction with rising counts: the window is differenced out
    n = [100, 200, 300, 400]
    below = [10, 30, 120, 210]  # cumulative cells with R_tau < 1
    f = [b / k for b, k in zip(below, n, strict=True)]
    assert regimes.fraction_from_series(t, f, n) == pytest.approx(210 / 400)
    assert regimes.fraction_from_series(t, f, n, average_from=0.3) == pytest.approx(
        (210 - 30) / (400 - 200)
    )
    assert regimes.fraction_from_series(t, f, n, average_from=5.0) is None


# ---------------------------------------------------------------------------
# Output readers


def test_series_merged_over_restarts_and_truncated_row_skipped(tmp_path: Path) -> None:
    d = tmp_path / "postProcessing/shearYieldRatio"
    _write(
        d / "0/F.dat",
        "time F_Rtau_lt_1 nSamples",
        ["0.1 0.5 10", "0.2 0.5 10", "0.3 0.9 10"],
    )
    # restarted from 0.2: its rows supersede the first segment's from 0.2 on
    _write(
        d / "0.2/F.dat",
        "time F_Rtau_lt_1 nSamples",
        ["0.3 0.7 10", "0.4 0.7 10", "0.5 0."],
    )
    table = outputs.read_series(tmp_path, "F.dat")
    assert table is not None
    assert list(table.column("time")) == [0.1, 0.2, 0.3, 0.4]
    assert list(table.column("F_Rtau_lt_1")) == [0.5, 0.5, 0.7, 0.7]
    assert [p.parent.name for p in table.sources] == ["0", "0.2"]


def test_regime_dat_last_line_is_the_verdict(tmp_path: Path) -> None:
    header = (
        "time regime F_Rtau_lt_1 alphaSpread alphaBed alphaEmulsion "
        "meanSolidsSpeed tensileCellFraction"
    )
    _write(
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
    _write(
        tmp_path / "postProcessing/fluidizationRegime/0/regime.dat",
        header,
        [
            "1.2 bubblingClustering 1 0.13 0.46 0.51 0.018 1 0 0.005 0.0007 "
            "0.0002 0 22 32 0.5 0 -1.2 2.9 -9.4 nan"
        ],
    )
    _write(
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


def test_the_regime_map_csv_carries_the_uncertainty(tmp_path: Path) -> None:
    """regime-map.csv, the table users compare, has each deciding average's
    standard error, the window's largest |drift| and its start."""
    result = analysis.CaseResult(regime="bubbling", F_Rtau_lt_1=0.5)
    result.standard_errors = {"F_Rtau_lt_1": 0.031, "Theta_mean": 2e-6}
    result.drifts = {"F_Rtau_lt_1": 0.4, "meanSolidsSpeed": -9.4}
    result.window = {"start": 0.5, "end": 1.2, "nBatches": 22, "batchSize": 32}
    point = study.Point(nbo=48.0, alpha_coh1=0.01, u_ratio=5.0)
    record = study.point_record(point, "done", "", tmp_path / "p", result)
    study.write_reports(tmp_path, [record], {})
    rows = read_csv(tmp_path / "regime-map.csv")
    row = rows[point.name]
    assert row["F_Rtau_lt_1_stdErr"] == "0.031"
    assert row["Theta_mean_stdErr"] == "2e-06"
    assert row["alphaBed_stdErr"] == ""  # not measured: empty, not 0
    assert row["max_abs_drift"] == "9.4"
    assert row["window_start"] == "0.5"


def test_log_times(tmp_path: Path) -> None:
    log = tmp_path / "log.x"
    log.write_text(
        "Time = 0.1\nExecutionTime = 1.5 s  ClockTime = 2 s\n\n"
        "Time = 0.2\nExecutionTime = 3.25 s  ClockTime = 4 s\n\nTime = 0.3\n"
    )
    assert outputs.log_simulated_time(log) == pytest.approx(0.3)
    assert outputs.log_execution_time(log) == pytest.approx(3.25)
    assert outputs.log_simulated_time(tmp_path / "log.none") is None


# ---------------------------------------------------------------------------
# Values, points, entries


def test_parse_values_lists_and_ranges() -> None:
    assert study.parse_values("48,960,3840") == [48.0, 960.0, 3840.0]
    assert study.parse_values("0:1:3") == [0.0, 0.5, 1.0]
    assert study.parse_values("0.01:10:4:log") == [0.01, 0.1, 1.0, 10.0]
    assert study.parse_values("0, 0.01:0.1:2:log, 0.1") == [0.0, 0.01, 0.1]
    for bad in ("", "a", "1:2", "0:1:3:lin", "0:1:0", "0:1:3:log", "inf"):
        with pytest.raises(study.StudyError):
            study.parse_values(bad)


def test_point_names_are_readable() -> None:
    assert study.Point(960, 0.05, 5).name == "NBo960_aCoh0.05_u5"
    assert study.Point(4.8, 0.003, 2).name == "NBo4.8_aCoh0.003_u2"
    assert study.Point(0, 0, 5).name == "NBo0_aCoh0_u5"
    points = study.make_points([48, 960], [0.01, 0.05], [5])
    assert len({p.name for p in points}) == 4
    with pytest.raises(study.StudyError):
        study.make_points([-1], [0.01], [5])


def test_set_entries_changes_the_dictionary(tmp_path: Path) -> None:
    path = tmp_path / "cohesionParameters"
    path.write_text((TEMPLATE / "constant/cohesionParameters").read_text())
    study.set_entries(path, {"N_Bo": 3840.0, "alphaCoh1": 0.01, "UbyUmf": 2.0})
    back = FoamFile(path)
    assert (back["N_Bo"], back["alphaCoh1"], back["UbyUmf"]) == (3840, 0.01, 2)
    assert "cohesive parameters" in path.read_text()  # comments kept


def test_a_typo_in_a_parameter_name_is_an_error(tmp_path: Path) -> None:
    path = tmp_path / "cohesionParameters"
    path.write_text((TEMPLATE / "constant/cohesionParameters").read_text())
    before = path.read_text()
    with pytest.raises(study.MissingEntryError, match="'N_BO'.*N_Bo"):
        study.set_entries(path, {"alphaCoh1": 0.1, "N_BO": 48.0})
    assert path.read_text() == before  # nothing written, nothing added
    assert "N_BO" not in FoamFile(path)


def test_clone_point_sets_the_entries_and_end_time(tmp_path: Path) -> None:
    point = study.Point(48, 0.3, 2)
    dst = tmp_path / point.name
    study.clone_point(TEMPLATE, dst, point, end=0.5)
    params = FoamFile(dst / study.PARAMETERS_FILE)
    assert (params["N_Bo"], params["alphaCoh1"], params["UbyUmf"]) == (48, 0.3, 2)
    control = FoamFile(dst / "system/controlDict")
    assert (control["endTime"], control["startFrom"]) == (0.5, "startTime")
    # the template itself is untouched
    assert FoamFile(TEMPLATE / study.PARAMETERS_FILE)["N_Bo"] == 960


def test_template_without_parameters_is_a_clear_error(tmp_path: Path) -> None:
    bad = tmp_path / "bad"
    (bad / "system").mkdir(parents=True)
    (bad / "system/controlDict").write_text("application x;\nendTime 1;\n")
    with pytest.raises(study.StudyError, match="cohesionParameters"):
        study.check_template(bad)
    (bad / "constant").mkdir()
    (bad / "constant/cohesionParameters").write_text("N_Bo 1;\nalphaCoh1 0.1;\n")
    with pytest.raises(study.MissingEntryError, match="UbyUmf"):
        study.check_template(bad)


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


# ---------------------------------------------------------------------------
# Running studies on the fake solver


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


def read_csv(path: Path) -> dict[str, dict[str, str]]:
    with path.open() as f:
        return {row["name"]: row for row in csv.DictReader(f)}


def fake_runs(case: Path) -> list[str]:
    return (case / "fake-runs.txt").read_text().split("\n")[:-1]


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


def _wait_for(predicate: object, timeout: float) -> None:
    assert callable(predicate)
    t0 = time.monotonic()
    while not predicate():
        if time.monotonic() - t0 > timeout:
            raise AssertionError("timed out waiting")
        time.sleep(0.02)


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
        env=fake_env(0.15),  # slow enough to be caught mid-sweep on an idle machine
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
        partial = [
            n for n in running if 0.25 <= (outputs.latest_time(study_dir / n) or 0) < 1
        ]
        return len(done) >= 2 and bool(partial)

    try:
        _wait_for(mid_sweep, timeout=60)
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
        cut_writes = {float(t) for t, _ in study.incomplete_times(case)}
        latest = max(t for t in outputs.time_directories(case) if t not in cut_writes)
        assert latest is not None and latest < 1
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


# ---------------------------------------------------------------------------
# Progress display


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


# ---------------------------------------------------------------------------
# Plots


def _plot_study(tmp_path: Path) -> Path:
    """A study directory with records (zero values included) and CDFs."""
    study_dir = tmp_path / "study"
    records = []
    regime_of = {
        (0, 0): "bubbling",
        (48, 0.01): "bubbling",
        (960, 0.05): "bubblingClustering",
        (3840, 0.01): "bubblelessExpansion",
    }
    for u in (2.0, 5.0):
        for (nbo, a), regime in regime_of.items():
            point = study.Point(nbo, a, u)
            case = study_dir / point.name
            rng = np.random.default_rng(int(nbo))
            _synthetic_case(
                case,
                _rtau_samples(0.5),
                rng.uniform(0.3, 0.6, 500),
                (0.45, 0.55, 0.05, 0.1),
            )
            rec = study.point_record(
                point,
                "done",
                "",
                case / "case",
                analysis.CaseResult(
                    regime=regime,
                    Theta_mean=1e-3 * (1 + nbo / 1000),
                    variance_axial=2e-3,
                    variance_lateral=1e-3,
                ),
            )
            records.append(rec)
    records[-1]["status"] = "failed"
    study.write_reports(study_dir, records, {})
    return study_dir


def test_plots(tmp_path: Path) -> None:
    study_dir = _plot_study(tmp_path)
    figures = study_plots.make_plots(study_dir)
    for name in ("regime-map", "cdfs", "granular-temperature", "velocity-variance"):
        for ext in ("png", "svg"):
            assert (study_dir / "plots" / f"{name}.{ext}").stat().st_size > 1000
    fig = figures["regime-map"]
    panels = [ax for ax in fig.axes if ax.get_title()]
    assert [ax.get_title() for ax in panels] == [
        r"$u/u_\mathrm{mf}$ = 2",
        r"$u/u_\mathrm{mf}$ = 5",
    ]
    for ax in panels:
        assert (ax.get_xscale(), ax.get_yscale()) == ("log", "log")
        assert "N_\\mathrm{Bo}" in ax.get_xlabel()
        assert "alpha_\\mathrm{coh,1}" in ax.get_ylabel()
        xlabels = [t.get_text() for t in ax.get_xticklabels()]
        ylabels = [t.get_text() for t in ax.get_yticklabels()]
        assert xlabels == ["0", "48", "960", "3840"]
        assert ylabels == ["0", "0.01", "0.05"]
        # zero sits one decade below the smallest positive value, past a break
        assert ax.get_xticks()[0] == pytest.approx(1.0)
        assert ax.get_yticks()[0] == pytest.approx(1e-3)
        assert any(t.get_text() == "//" for t in ax.texts)
    legend = panels[-1].get_legend()
    assert legend is not None
    assert [t.get_text() for t in legend.get_texts()] == [
        "bubbling",
        "bubbling-clustering",
        "bubble-less expansion",
        "stationary",
        "lifted plug (no regime)",
        "failed",
    ]
    # one marker per point
    assert sum(len(ax.collections) for ax in panels) == 8

    ax_r, ax_a = figures["cdfs"].axes
    assert ax_r.get_xscale() == "log" and "R_\\tau" in ax_r.get_xlabel()
    assert (
        len([ln for ln in ax_r.get_lines() if not ln.get_label().startswith("_")]) == 8
    )
    assert "varepsilon_s" in ax_a.get_xlabel()
    ax_n, _ax_alpha = figures["granular-temperature"].axes
    assert ax_n.get_xscale() == "log" and "Theta" in ax_n.get_ylabel()
    assert ax_n.get_legend() is not None
    # the failed point's value is not charted
    drawn = np.concatenate(
        [
            ln.get_ydata()
            for ln in ax_n.get_lines()
            if not ln.get_label().startswith("_")
        ]
    )
    assert len(drawn) == 7
    var_lines = figures["velocity-variance"].axes[0].get_lines()
    labels = [ln.get_label() for ln in var_lines]
    assert any(lbl.startswith("axial") for lbl in labels)
    assert any(lbl.startswith("lateral") for lbl in labels)


def test_plot_without_study_is_a_clear_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["plot", str(tmp_path)]) == 2
    assert "regime-map.json" in capsys.readouterr().err


# ---------------------------------------------------------------------------
# Summary


def test_summary_reports_values_and_missing_files(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    case = _synthetic_case(
        tmp_path, _rtau_samples(0.9), np.full(100, 0.5), (0.45, 0.55, 0.02, 0.1)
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


# ---------------------------------------------------------------------------
# Templates


def test_clone_links_the_tutorial_siblings_and_runs_allclean(tmp_path: Path) -> None:
    tutorials = tmp_path / "tutorials"
    template = tutorials / "bed"
    shutil.copytree(TEMPLATE, template)
    (tutorials / "common").mkdir()
    (tutorials / "common/RunFunctions").write_text("shared=1\n")
    (template / "Allclean").write_text(
        '#!/bin/bash\ncd "${0%/*}" || exit 1\n. ../common/RunFunctions\n'
        'rm -rf stale; echo "$CLEAN_MARK $shared" > cleaned\n'
    )
    (template / "Allclean").chmod(0o755)
    (template / "stale").mkdir()
    dst = tmp_path / "study" / "NBo48_aCoh0.01_u5"
    env = dict(os.environ, CLEAN_MARK="env-passed")
    study.clone_point(template, dst, study.Point(48, 0.01, 5), 0.5, env=env)
    assert (tmp_path / "study/common").resolve() == (tutorials / "common").resolve()
    assert (dst / "cleaned").read_text() == "env-passed 1\n"
    assert not (dst / "stale").exists() and (template / "stale").exists()
    # a failing Allclean is an error with its output
    (template / "Allclean").write_text("#!/bin/bash\necho broken >&2\nexit 3\n")
    with pytest.raises(study.StudyError, match=r"exited 3:\nbroken"):
        study.clone_point(template, dst, study.Point(48, 0.01, 5), 0.5, env=env)


@pytest.mark.skipif(
    not (study.DEFAULT_TEMPLATE / study.PARAMETERS_FILE).is_file(),
    reason="the liBed2D tutorial has no constant/cohesionParameters yet",
)
def test_default_template_has_the_parameters(tmp_path: Path) -> None:
    study.check_template(study.DEFAULT_TEMPLATE)
    copy = tmp_path / "cohesionParameters"
    shutil.copy(study.DEFAULT_TEMPLATE / study.PARAMETERS_FILE, copy)
    study.set_entries(copy, study.Point(3840, 0.3, 2).entries())
    back = FoamFile(copy)
    assert (back["N_Bo"], back["alphaCoh1"], back["UbyUmf"]) == (3840, 0.3, 2)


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


# ---------------------------------------------------------------------------
# Study-tool integrity (issue 14, item 4; resume of item 3)


def regime_map(
    tmp_path: Path,
    *extra: str,
    nbo: str = "48",
    template: Path = TEMPLATE,
    study_dir: str = "regimeMap",
    env_extra: dict[str, str] | None = None,
    step_sleep: float = 0.0,
) -> subprocess.CompletedProcess[str]:
    env = fake_env(step_sleep)
    env.update(env_extra or {})
    return subprocess.run(
        [
            str(COHESIVEFOAM),
            "regime-map",
            "--nbo",
            nbo,
            "--alpha-coh1",
            "0.01",
            "--template",
            str(template),
            "--study-dir",
            study_dir,
            "--progress",
            "plain",
            *extra,
        ],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


def one_line_error(proc: subprocess.CompletedProcess[str], *words: str) -> None:
    """Exit status 2, one line on stderr naming the words, no traceback."""
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stderr, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("cohesivefoam: error:"), lines
    for word in words:
        assert word in lines[0], lines[0]


def test_parameters_file_outside_the_template_is_never_written(
    tmp_path: Path,
) -> None:
    outside = tmp_path / "mine/cohesionParameters"
    outside.parent.mkdir()
    shutil.copy(TEMPLATE / study.PARAMETERS_FILE, outside)
    before = outside.read_bytes()
    # an absolute --parameters-file outside the template: refused up front
    proc = regime_map(tmp_path, "--parameters-file", str(outside), nbo="48,3840")
    one_line_error(proc, "--parameters-file", str(outside), "not inside the template")
    assert outside.read_bytes() == before
    assert not (tmp_path / "regimeMap").exists()
    # a template whose parameters file links outside: each point gets a copy
    template = tmp_path / "linked"
    shutil.copytree(TEMPLATE, template)
    (template / study.PARAMETERS_FILE).unlink()
    (template / study.PARAMETERS_FILE).symlink_to(outside)
    proc = regime_map(tmp_path, "--end-time", "0.25", nbo="48,3840", template=template)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert outside.read_bytes() == before  # never written back
    for nbo in (48, 3840):
        case = tmp_path / f"regimeMap/NBo{nbo}_aCoh0.01_u5"
        params = case / study.PARAMETERS_FILE
        assert not params.is_symlink()
        assert FoamFile(params)["N_Bo"] == nbo
        # the label matches what ran
        assert f"N_Bo {nbo} " in (case / "log.fakeCohesiveFoam").read_text()


def test_point_names_are_exact_and_collisions_refused(tmp_path: Path) -> None:
    points = study.make_points([960, 960.0001], [0.05], [5])
    assert [p.name for p in points] == [
        "NBo960_aCoh0.05_u5",
        "NBo960.0001_aCoh0.05_u5",
    ]
    with pytest.raises(study.StudyError, match="would share the name"):
        study.make_points([0.1 + 0.2, 0.3], [0.05], [5])
    proc = regime_map(tmp_path, "--end-time", "0.25", nbo="960,960.0001")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    rows = read_csv(tmp_path / "regimeMap/regime-map.csv")
    assert sorted(rows) == ["NBo960.0001_aCoh0.01_u5", "NBo960_aCoh0.01_u5"]
    assert {r["N_Bo"] for r in rows.values()} == {"960", "960.0001"}
    case = tmp_path / "regimeMap/NBo960.0001_aCoh0.01_u5"
    assert FoamFile(case / study.PARAMETERS_FILE)["N_Bo"] == 960.0001


def _start_slow(tmp_path: Path, *extra: str) -> subprocess.Popen[str]:
    """A one-point study to t = 5 at 0.1 s per step (100 steps)."""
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
        env=fake_env(0.1),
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
    first = _start_slow(tmp_path)
    case = tmp_path / "regimeMap/NBo48_aCoh0.01_u5"
    try:
        _wait_for(lambda: (case / "fake-pid").is_file(), timeout=60)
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
        _wait_for(lambda: (case / "fake-pid").is_file(), timeout=60)
        _wait_for(lambda: (outputs.latest_time(case) or 0) >= 0.25, timeout=60)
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


def test_incomplete_times_of_a_decomposed_case(tmp_path: Path) -> None:
    case = tmp_path / "c"
    shutil.copytree(TEMPLATE, case)
    for k in (0, 1):
        for t in ("0.25", "0.5"):
            d = case / f"processor{k}/{t}"
            (d / "uniform").mkdir(parents=True)
            (d / "alpha.particles").write_text("x")
            (d / "U").write_text("x")
            (d / "uniform/time").write_text("x")
    (case / "processor1/0.5/U").unlink()  # cut on one rank
    assert study.incomplete_times(case) == [
        ("0.5", "processor1: 1 files fewer than the previous time (missing U)")
    ]
    moved = study.set_aside_incomplete_times(case)
    assert len(moved) == 1 and "incomplete time 0.5" in moved[0]
    for k in (0, 1):
        assert outputs.time_directories(case / f"processor{k}") == [0.25]
        assert (case / f"incomplete-times/processor{k}/0.5/alpha.particles").is_file()
    assert study.incomplete_times(case) == []


def _partial_time(case: Path, name: str) -> None:
    """A time directory cut during its write: fields, no uniform/time."""
    (case / name).mkdir()
    (case / name / "alpha.particles").write_text("cut")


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


DRIFT = {"FAKE_F_DRIFT": "0.5", "FAKE_REGIME_DAT": "1"}


def _verdict(tmp_path: Path, study_dir: str) -> dict[str, object]:
    data = json.loads((tmp_path / study_dir / "regime-map.json").read_text())
    return {p["name"]: p for p in data["points"]}["NBo3840_aCoh0.01_u5"]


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
        (["--FBubbling", "nan"], ["--FBubbling", "valid is [0, 1]"]),
        (["--FBubbleless", "-3"], ["--FBubbleless", "valid is [0, 1]"]),
        (["--FBubbling", "0.99"], ["--FBubbleless", "FBubbling <= FBubbleless"]),
        (["--speedMax", "-1"], ["--speedMax", "valid is >= 0"]),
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


def test_end_time_before_the_averaging_start_is_refused(tmp_path: Path) -> None:
    template = tmp_path / "tpl"
    shutil.copytree(TEMPLATE, template)
    (template / "system/cohesiveStatistics").write_text(
        "averageStart 0.5;\nfluidizationRegime\n{\n    timeStart $averageStart;\n}\n"
    )
    assert study.averaging_start(template) == 0.5
    assert study.averaging_start(study.DEFAULT_TEMPLATE) == 0.2
    proc = regime_map(tmp_path, "--end-time", "0.5", template=template)
    one_line_error(proc, "--end-time 0.5", "averaging start 0.5")
    assert not (tmp_path / "regimeMap").exists()


def test_study_dir_inside_the_template_or_with_spaces_is_refused(
    tmp_path: Path,
) -> None:
    template = tmp_path / "tpl"
    shutil.copytree(TEMPLATE, template)
    proc = regime_map(tmp_path, template=template, study_dir="tpl/study")
    one_line_error(proc, "inside the template")
    assert not (template / "study").exists()
    proc = regime_map(tmp_path, template=template, study_dir="my study")
    one_line_error(proc, "my study", "' '")
    assert not (tmp_path / "my study").exists()


def test_manifest_writes_are_o1_per_point(tmp_path: Path) -> None:
    m = study.Manifest(tmp_path, {"template": "t"})
    m.save()
    inode = (tmp_path / study.MANIFEST).stat().st_ino
    sizes = []
    for k in range(2000):
        m.update(f"p{k}", status="pending", message="")
        sizes.append((tmp_path / study.JOURNAL).stat().st_size)
    m.close()
    # study.json is not rewritten; each change adds one short journal line
    assert (tmp_path / study.MANIFEST).stat().st_ino == inode
    steps = np.diff(sizes)
    assert steps.max() < 120 and steps.max() - steps.min() <= 4
    back = study.load_manifest(tmp_path)["points"]
    assert len(back) == 2000 and back["p1999"]["status"] == "pending"
    # a line cut by a crash is skipped, the rest kept
    with (tmp_path / study.JOURNAL).open("a") as f:
        f.write('{"name": "p0", "fields": {"status": "do')
    assert study.load_manifest(tmp_path)["points"]["p0"]["status"] == "pending"
    m.save()  # compaction: everything in study.json, no journal
    assert not (tmp_path / study.JOURNAL).exists()
    assert len(json.loads((tmp_path / study.MANIFEST).read_text())["points"]) == 2000


def test_result_files_respect_the_umask(tmp_path: Path) -> None:
    env_umask = os.umask(0o022)
    try:
        proc = regime_map(tmp_path, "--end-time", "0.25")
    finally:
        os.umask(env_umask)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    study_dir = tmp_path / "regimeMap"
    for path in (
        study_dir / "regime-map.csv",
        study_dir / "regime-map.json",
        study_dir / "study.json",
        study_dir / "NBo48_aCoh0.01_u5" / study.DONE_MARKER,
    ):
        assert path.stat().st_mode & 0o777 == 0o644, path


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
    study_dir = _plot_study(tmp_path)

    def full(*_args: object, **_kwargs: object) -> None:
        raise OSError(28, "No space left on device", str(study_dir / "plots"))

    monkeypatch.setattr(study_plots.Figure, "savefig", full)
    assert main(["plot", str(study_dir)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"cohesivefoam: error: No space left on device: {study_dir}/plots"]


def test_binary_regime_dat_and_corrupt_rows_are_reported(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    case = _synthetic_case(
        tmp_path, _rtau_samples(0.9), np.full(100, 0.5), (0.45, 0.55, 0.02, 0.1)
    )
    regime = case / "postProcessing/fluidizationRegime/0/regime.dat"
    regime.parent.mkdir(parents=True)
    regime.write_bytes(b"\x00\xff\xfe binary \x00\x01")
    _write(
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


def test_rebase_cumulative_joins_segments_with_lost_state(tmp_path: Path) -> None:
    d = tmp_path / "postProcessing/shearYieldRatio"
    # samples 0.2 (x2), 0.4 (x2) | restart at 0.2 lost the state: 0.6, 0.6
    _write(
        d / "0/F.dat",
        "time F_Rtau_lt_1 nSamples",
        ["0.1 0.2 1", "0.2 0.2 2", "0.3 0.2667 3"],
    )
    _write(d / "0.2/F.dat", "time F_Rtau_lt_1 nSamples", ["0.3 0.6 1", "0.4 0.6 2"])
    table = outputs.read_series(tmp_path, "F.dat")
    assert table is not None
    joined = outputs.rebase_cumulative(table, "F_Rtau_lt_1", "nSamples")
    assert list(joined.column("nSamples")) == [1, 2, 3, 4]
    assert joined.column("F_Rtau_lt_1")[-1] == pytest.approx((0.4 + 1.2) / 4)
    assert joined.notes and "restarted its statistics at t = 0.2" in joined.notes[0]
    # restored state: nothing to join
    _write(d / "0.2/F.dat", "time F_Rtau_lt_1 nSamples", ["0.3 0.3 3", "0.4 0.4 4"])
    table = outputs.read_series(tmp_path, "F.dat")
    assert table is not None
    same = outputs.rebase_cumulative(table, "F_Rtau_lt_1", "nSamples")
    assert same.rows == table.rows and not same.notes


# ---------------------------------------------------------------------------
# Parallel within a point (issue 12, item 4)


@pytest.mark.parametrize(
    ("points", "cores", "cells", "override", "decomposable", "expected"),
    [
        (30, 2, 18445, None, True, (2, 1)),  # P >= C: concurrent points
        (2, 2, 18445, None, True, (2, 1)),
        (1, 2, 18445, None, True, (1, 1)),  # 18 445 cells: 9 222 per rank is too few
        (1, 2, 20000, None, True, (1, 2)),  # one point: both cores
        (1, 8, 30000, None, True, (1, 3)),  # 30 000 cells: three ranks
        (1, 8, 92225, None, True, (1, 8)),  # pseudo-2D 4 d_p: 9 ranks' worth
        (2, 8, 92225, None, True, (2, 4)),
        (3, 8, 92225, None, True, (3, 2)),  # floor(8 / 3)
        (1, 16, 92225, None, True, (1, 9)),  # capped at 10k cells per rank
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


@pytest.mark.parametrize("bad", ["0", "-2", "x", "1.5"])
def test_ranks_per_point_must_be_a_positive_integer(tmp_path: Path, bad: str) -> None:
    proc = regime_map(tmp_path, "--ranks-per-point", bad)
    assert proc.returncode == 2 and "--ranks-per-point" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert not (tmp_path / "regimeMap").exists()


@pytest.mark.slow
def test_tally_of_bad_inputs_has_no_crash_and_nothing_silent() -> None:
    """tests/studytool/tally.py: 53 bad inputs, faults and interruptions."""
    proc = subprocess.run(
        [sys.executable, str(FAKE / "tally.py"), "-v"],
        capture_output=True,
        text=True,
        timeout=900,
        check=False,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    last = proc.stdout.strip().splitlines()[-1]
    assert last.endswith("crash 0, silent 0"), proc.stdout
