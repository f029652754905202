"""The regime classifier (cohesivefoam.regimes): each threshold of the
fluidizationRegime function object's rule met exactly at its value, the
evidence it needs, and the statistics it is given (band fraction, alpha
spread, the fraction from a series)."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from cohesivefoam import (
    regimes,
)
from cohesivefoam.regimes import Evidence, Thresholds, classify
from conftest import TOP


def down(x: float) -> float:
    return float(np.nextafter(x, -np.inf))


def up(x: float) -> float:
    return float(np.nextafter(x, np.inf))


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
    template = (TOP / "etc/caseDicts/postProcessing/fluidizationRegime").read_text()
    entries = dict(re.findall(r"(?m)^(\w+)\s+([-+.\deE]+);", template))
    assert {k: float(entries[k]) for k in T.as_dict()} == T.as_dict()


def test_classifier_tensile_fraction_threshold() -> None:
    # a still bed channelled in exactly channelFractionMin of the samples,
    # F just under FBubbleless (else the yield alone holds it: below)
    base = {
        "F_Rtau_lt_1": down(T.FBubbleless),
        "channelFraction": T.channelFractionMin,
        **UNIFORM,
    }
    tf = T.tensileFractionStationary
    at = classify(Evidence(tensileCellFraction=tf, **base))
    below = classify(Evidence(tensileCellFraction=down(tf), **base))
    assert at.regime == "stationary"
    assert below.regime == "bubblingClustering"
    # not tensile, but yield-dominated (F at FBubbleless): held, stationary
    yielded = dict(base, F_Rtau_lt_1=T.FBubbleless)
    held = classify(Evidence(tensileCellFraction=0.0, **yielded))
    assert held.regime == "stationary", held.reasons
    assert f"F = {T.FBubbleless:.4g} >= {T.FBubbleless:g}" in held.reasons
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
    assert unknown.regime == "bubblingClustering"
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
    # not tensile but yield-dominated (F = 1): held by cohesion all the same
    assert regime(tensileCellFraction=0.0, **uniform_at) == "stationary"
    # neither: a still bed at alphaFixedBed is not bubble-less either
    neither = {"tensileCellFraction": 0.0, "F_Rtau_lt_1": down(T.FBubbleless)}
    assert regime(**neither, **uniform_at) == "bubblingClustering"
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
    Thresholds(liftVelocityMax=1e-300)  # the open end: anything above it
    with pytest.raises(regimes.ThresholdError, match="and finite"):
        Thresholds(liftVelocityMax=math.inf)
    with pytest.raises(regimes.ThresholdError, match="whole number of eps_s bins"):
        Thresholds(bandWidth=0.025)


def test_classifier_a_bed_standing_at_the_outlet_is_a_lifted_plug() -> None:
    """A bed whose solids' centre of mass stands at massCentreHeightMax
    solids heights or higher is a liftedPlug (inclusive), at rest or not;
    just under it, or not measured, the rest of the rule decides."""
    high = T.massCentreHeightMax
    for bed in (UNIFORM, BUBBLY):
        at = classify(Evidence(F_Rtau_lt_1=1.0, **dict(bed, massCentreHeight=high)))
        assert at.regime == "liftedPlug", at.reasons
        assert any("massCentreHeight" in r for r in at.reasons)
        below = dict(bed, massCentreHeight=down(high))
        assert classify(Evidence(F_Rtau_lt_1=1.0, **below)).regime != "liftedPlug"
    none = classify(Evidence(F_Rtau_lt_1=1.0, **UNIFORM))
    assert none.regime == "bubblelessExpansion"
    assert any("massCentreHeight not measured" in r for r in none.reasons)
    with pytest.raises(regimes.ThresholdError, match="massCentreHeightMax > 0"):
        Thresholds(massCentreHeightMax=0.0)


@pytest.mark.parametrize(
    ("name", "bad", "good", "valid"),
    [
        # open at 0, closed at 1, as the function object's (0, 1]
        ("alphaFixedBed", 0.0, 1.0, "alphaFixedBed > 0 and alphaFixedBed <= 1"),
        # closed at 0, open at 1: [0, 1)
        ("alphaMin", 1.0, 0.0, "alphaMin >= 0 and alphaMin < 1"),
        ("tensileFractionStationary", 1.5, 1.0, "<= 1"),
    ],
)
def test_threshold_ends_open_or_closed(
    name: str, bad: float, good: float, valid: str
) -> None:
    """Each end of a threshold's range is checked as the function object
    checks it, and the error says the range in the C++ wording."""
    Thresholds(**{name: good})
    with pytest.raises(regimes.ThresholdError, match=re.escape(valid)) as err:
        Thresholds(**{name: bad})
    assert err.value.name == name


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
