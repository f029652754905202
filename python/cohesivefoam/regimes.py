"""Fluidization-regime rule for cases without ``regime.dat`` (pure: numbers in,
regime out).

The fluidizationRegime function object decides a case's regime and writes it
to ``regime.dat`` (:mod:`cohesivefoam.analysis` reads its last line).  For a
case that ran without it, :func:`classify` applies the same rule, with the
same threshold names and defaults as the function object's entries
(``etc/caseDicts/postProcessing/fluidizationRegime``), to the evidence the
other function objects wrote; the C++
(``src/functionObjects/fluidizationRegime``) is the reference.  Applied in
this order:

0. liftedPlug: ``liftVelocity >= liftVelocityMax`` (the bed rises out of
   the domain as one body) or ``massCentreHeight >= massCentreHeightMax``
   (the solids' centre of mass is as high as that of a bed that doubled its
   packed height: it stands at the outlet): no fluidization regime;
1. stationary: cohesion holds the bed (``tensileCellFraction >=
   tensileFractionStationary`` or ``F >= FBubbleless``: yield-dominated
   throughout, as a packed bed above eps_c), ``meanSolidsSpeed <=
   speedMax`` and either ``channelFraction >= channelFractionMin`` (a gas
   channel from the distributor to the freeboard) or ``alphaBed >=
   alphaFixedBed`` (the bed has not expanded);
2. bubblelessExpansion: ``F >= FBubbleless``, ``bandFraction >=
   bandFractionMin``, ``alphaSpread <= alphaSpreadMax``, ``|alphaBed -
   alphaEmulsion| <= alphaDifferenceMax``, ``meanSolidsSpeed <=
   speedMax`` and ``alphaBed < alphaFixedBed``;
3. bubblingClustering: ``F >= FBubbling``;
4. bubbling otherwise.

Every comparison is inclusive: a value exactly at a threshold meets the
criterion it bounds (F = FBubbling is bubblingClustering).  A criterion
whose evidence was not measured is not met, as in the function object,
which counts no tensile cells when the pressure fields are absent; the
reasons name what was missing.  bedStatistics.dat has no tensile-cell
fraction, no channel fraction and no lift velocity, so without regime.dat
"stationary" and "liftedPlug" cannot be decided (the reasons say so); the
band fraction is then taken from bedStatistics' alphaCDF (cell counts, not
volumes: :func:`band_fraction`).  The study's criteria: docs/reference-case.md.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import ClassVar

import numpy as np
import numpy.typing as npt

REGIMES: tuple[str, ...] = (
    "bubbling",
    "bubblingClustering",
    "bubblelessExpansion",
    "stationary",
    "liftedPlug",
)
UNKNOWN = "unknown"

#: Width of the eps_s bins of the histograms (fluidizationRegime's and
#: bedStatistics' alphaCDF)
BIN_WIDTH = 0.01

ArrayLike = npt.ArrayLike


@dataclass(frozen=True)
class Thresholds:
    """The rule's thresholds: the fluidizationRegime entries and defaults."""

    FBubbling: float = 0.8
    FBubbleless: float = 0.98
    bandWidth: float = 0.03
    bandFractionMin: float = 0.6
    alphaSpreadMax: float = 1.0
    alphaDifferenceMax: float = 0.01
    speedMax: float = 0.01
    tensileFractionStationary: float = 0.5
    liftVelocityMax: float = 0.005
    channelFractionMin: float = 0.25
    alphaFixedBed: float = 0.5
    massCentreHeightMax: float = 1.6
    alphaMin: float = 0.05

    #: valid range of each threshold, each end open or closed, as the
    #: function object enforces it (FBubbleless >= FBubbling: checked apart)
    RANGES: ClassVar[dict[str, tuple[float, bool, float, bool]]] = {
        # name: (lower, lower open?, upper, upper open?); an infinite upper
        # end means "finite"
        "FBubbling": (0.0, False, 1.0, False),
        "FBubbleless": (0.0, False, 1.0, False),
        "bandWidth": (BIN_WIDTH, False, 1.0, False),
        "bandFractionMin": (0.0, False, 1.0, False),
        "alphaSpreadMax": (0.0, False, 1.0, False),
        "alphaDifferenceMax": (0.0, False, 1.0, False),
        "speedMax": (0.0, False, math.inf, True),
        "tensileFractionStationary": (0.0, False, 1.0, False),
        "liftVelocityMax": (0.0, True, math.inf, True),
        "channelFractionMin": (0.0, False, 1.0, False),
        "alphaFixedBed": (0.0, True, 1.0, False),
        "massCentreHeightMax": (0.0, True, math.inf, True),
        "alphaMin": (0.0, False, 1.0, True),
    }

    @staticmethod
    def describe(name: str, lo: float, lo_open: bool, hi: float, hi_open: bool) -> str:
        """The valid range in the C++ wording (strictEntries::bounds)."""
        lower = f"{name} {'>' if lo_open else '>='} {lo:g}"
        if math.isinf(hi):
            return f"{lower} and finite"
        return f"{lower} and {name} {'<' if hi_open else '<='} {hi:g}"

    def __post_init__(self) -> None:
        for name, (lo, lo_open, hi, hi_open) in self.RANGES.items():
            value = getattr(self, name)
            inside = (
                math.isfinite(value)
                and (value > lo if lo_open else value >= lo)
                and (value < hi if hi_open else value <= hi)
            )
            if not inside:
                bound = self.describe(name, lo, lo_open, hi, hi_open)
                raise ThresholdError(
                    name, f"{name} = {value:g} is out of range: valid is {bound}"
                )
        bins = self.bandWidth / BIN_WIDTH
        if abs(bins - round(bins)) > 1e-6:
            raise ThresholdError(
                "bandWidth",
                f"bandWidth = {self.bandWidth:g} is not a whole number of eps_s "
                f"bins: valid is a multiple of {BIN_WIDTH:g}, "
                f"{BIN_WIDTH:g} <= bandWidth <= 1",
            )
        if self.FBubbleless < self.FBubbling:
            raise ThresholdError(
                "FBubbleless",
                f"FBubbleless = {self.FBubbleless:g} is out of range: valid is "
                f"FBubbling <= FBubbleless <= 1 (FBubbling = {self.FBubbling:g})",
            )

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


class ThresholdError(ValueError):
    """A threshold outside its valid range (``name`` is the field)."""

    def __init__(self, name: str, message: str) -> None:
        super().__init__(message)
        self.name = name


@dataclass(frozen=True)
class Evidence:
    """What the rule decides from (None: not measured)."""

    F_Rtau_lt_1: float | None
    alphaBed: float | None = None
    alphaEmulsion: float | None = None
    alphaSpread: float | None = None
    meanSolidsSpeed: float | None = None
    tensileCellFraction: float | None = None
    bandFraction: float | None = None
    liftVelocity: float | None = None
    channelFraction: float | None = None
    massCentreHeight: float | None = None


@dataclass
class Classification:
    regime: str
    reasons: list[str] = field(default_factory=list)


def _at_most(name: str, value: float | None, limit: float) -> tuple[bool, str]:
    """``value <= limit`` (False when not measured) and the reason."""
    if value is None or not math.isfinite(value):
        return False, f"{name} not measured"
    ok = value <= limit
    return ok, f"{name} = {value:.4g} {'<=' if ok else '>'} {limit:g}"


def _at_least(
    name: str, value: float | None, limit: float, missing: str = ""
) -> tuple[bool, str]:
    """``value >= limit`` (False when not measured) and the reason."""
    if value is None or not math.isfinite(value):
        return False, f"{name} not measured{missing}"
    ok = value >= limit
    return ok, f"{name} = {value:.4g} {'>=' if ok else '<'} {limit:g}"


def classify(
    evidence: Evidence, thresholds: Thresholds | None = None
) -> Classification:
    """The regime by the function object's rule; the reasons say why."""
    t = thresholds if thresholds is not None else Thresholds()
    e = evidence
    F = e.F_Rtau_lt_1
    if F is None or not np.isfinite(F):
        return Classification(UNKNOWN, ["F(R_tau < 1) not available"])
    lift = e.liftVelocity
    if lift is None or not math.isfinite(lift):
        why_lift = "liftVelocity not measured: liftedPlug not tested"
    elif lift >= t.liftVelocityMax:
        return Classification(
            "liftedPlug", [f"liftVelocity = {lift:.4g} >= {t.liftVelocityMax:g}"]
        )
    else:
        why_lift = f"liftVelocity = {lift:.4g} < {t.liftVelocityMax:g}"
    up, why_up = _at_least(
        "massCentreHeight", e.massCentreHeight, t.massCentreHeightMax
    )
    if up:
        return Classification("liftedPlug", [why_up])
    why_lift = f"{why_lift}; {why_up}"
    speed = None if e.meanSolidsSpeed is None else abs(e.meanSolidsSpeed)
    at_rest, why_rest = _at_most("meanSolidsSpeed", speed, t.speedMax)

    tension, why_tension = _at_least(
        "tensileCellFraction",
        e.tensileCellFraction,
        t.tensileFractionStationary,
    )
    channelled, why_channel = _at_least(
        "channelFraction", e.channelFraction, t.channelFractionMin
    )
    fixed, why_fixed = _at_least("alphaBed", e.alphaBed, t.alphaFixedBed)
    bed = e.alphaBed
    # held by cohesion: tension-dominated, or yield-dominated throughout (a
    # packed bed above eps_c, whose force-chain pressure is positive)
    yielded = F >= t.FBubbleless
    held = tension or yielded
    why_held = (
        why_tension if tension or not yielded else f"F = {F:.4g} >= {t.FBubbleless:g}"
    )
    if held and at_rest and (channelled or fixed):
        return Classification(
            "stationary",
            [why_lift, why_held, why_rest, why_channel if channelled else why_fixed],
        )

    reasons = [why_lift, why_held]
    if held and at_rest:
        # still and held, but neither channelled nor a fixed bed
        reasons.append(why_channel)
    if F >= t.FBubbleless:
        diff = (
            None
            if e.alphaBed is None or e.alphaEmulsion is None
            else abs(e.alphaBed - e.alphaEmulsion)
        )
        band = e.bandFraction
        if band is None or not math.isfinite(band):
            band_check = (False, "bandFraction not measured")
        else:
            narrow = band >= t.bandFractionMin
            band_check = (
                narrow,
                f"bandFraction = {band:.4g} {'>=' if narrow else '<'} "
                f"{t.bandFractionMin:g}",
            )
        checks = [
            band_check,
            _at_most("alphaSpread", e.alphaSpread, t.alphaSpreadMax),
            _at_most("|alphaBed - alphaEmulsion|", diff, t.alphaDifferenceMax),
            (at_rest, why_rest),
            (bed is not None and math.isfinite(bed) and not fixed, why_fixed),
        ]
        reasons.append(f"F = {F:.4g} >= {t.FBubbleless:g}")
        reasons += [why for _, why in checks]
        if all(ok for ok, _ in checks):
            return Classification("bubblelessExpansion", reasons)
    if F >= t.FBubbling:
        reasons.append(f"F = {F:.4g} >= {t.FBubbling:g}")
        return Classification("bubblingClustering", reasons)
    reasons.append(f"F = {F:.4g} < {t.FBubbling:g}")
    return Classification("bubbling", reasons)


# ---------------------------------------------------------------------------
# Reductions of the function-object data to the evidence


def window_mean(
    times: ArrayLike, values: ArrayLike, average_from: float | None = None
) -> float | None:
    """Mean of the samples with time >= average_from (all when None)."""
    t = np.asarray(times, dtype=np.float64)
    v = np.asarray(values, dtype=np.float64)
    mask = np.ones_like(t, dtype=bool) if average_from is None else t >= average_from
    if not mask.any():
        return None
    return float(v[mask].mean())


def fraction_from_series(
    times: ArrayLike,
    fractions: ArrayLike,
    samples: ArrayLike,
    average_from: float | None = None,
) -> float | None:
    """F over the averaging window from an F.dat series.

    Each row is either an instantaneous fraction over ``samples`` cells, or
    a running (cumulative) fraction over ``samples`` samples since the
    function object started, recognised by ``samples`` rising strictly from
    row to row.  Instantaneous rows are averaged weighted by their samples;
    running rows are differenced: F_w = (F_b n_b - F_a n_a) / (n_b - n_a)
    between the last row before the window and the last row.
    """
    t = np.asarray(times, dtype=np.float64)
    f = np.asarray(fractions, dtype=np.float64)
    n = np.asarray(samples, dtype=np.float64)
    if t.size == 0:
        return None
    start = -np.inf if average_from is None else average_from
    cumulative = t.size > 1 and bool(np.all(np.diff(n) > 0))
    if cumulative:
        inside = t >= start
        if not inside.any():
            return None
        before = np.flatnonzero(~inside & (t < start))
        fa, na = (f[before[-1]], n[before[-1]]) if before.size else (0.0, 0.0)
        dn = n[-1] - na
        if dn <= 0:
            return None
        return float((f[-1] * n[-1] - fa * na) / dn)
    mask = t >= start
    if not mask.any() or n[mask].sum() <= 0:
        return None
    return float((f[mask] * n[mask]).sum() / n[mask].sum())


def cdf_at(upper: ArrayLike, cdf: ArrayLike, x: float) -> float | None:
    """The CDF at x, interpolated linearly between bin upper edges."""
    u = np.asarray(upper, dtype=np.float64)
    c = np.asarray(cdf, dtype=np.float64)
    if u.size == 0:
        return None
    if x <= u[0]:
        return float(c[0]) if x == u[0] else None
    return float(np.interp(x, u, c))


def alpha_spread(
    upper: ArrayLike,
    counts: ArrayLike,
    alpha_min: float = 0.05,
) -> float | None:
    """Standard deviation of the bed cells' eps_s, from an alphaCDF histogram.

    Bed cells are those of the bins whose lower edge is at least
    ``alpha_min`` (``Thresholds.alphaMin``; the rest is the freeboard); bin
    centres stand for the cells (the bins start at 0 and are contiguous).
    This is the measure the fluidizationRegime function object writes as
    ``alphaSpread``.  In the
    study's bubble-less case about 80 % of the bed cells lie within eps_s
    0.40 to 0.42: a spread of about 0.01.
    """
    u = np.asarray(upper, dtype=np.float64)
    n = np.asarray(counts, dtype=np.float64)
    if u.size == 0:
        return None
    lower = np.concatenate(([0.0], u[:-1]))
    keep = lower >= alpha_min - 1e-12
    w = n[keep]
    if not keep.any() or w.sum() <= 0:
        return None
    centres = 0.5 * (lower[keep] + u[keep])
    mean = float((w * centres).sum() / w.sum())
    return float(np.sqrt((w * (centres - mean) ** 2).sum() / w.sum()))


def band_fraction(
    upper: ArrayLike,
    counts: ArrayLike,
    band_width: float = 0.03,
    alpha_min: float = 0.05,
) -> float | None:
    """The largest fraction of the bed cells in one eps_s band of
    ``band_width`` (whole bins), from an alphaCDF histogram of bins of
    :data:`BIN_WIDTH` from 0 (bed: bins whose lower edge is at least
    ``alpha_min``).  fluidizationRegime's bandFraction weighs the cells by
    volume; on a uniform mesh the two are the same."""
    u = np.asarray(upper, dtype=np.float64)
    n = np.asarray(counts, dtype=np.float64)
    if u.size == 0:
        return None
    lower = np.concatenate(([0.0], u[:-1]))
    w = np.where(lower >= alpha_min - 1e-12, n, 0.0)
    total = w.sum()
    if total <= 0:
        return None
    width = int(round(band_width / BIN_WIDTH))
    if width >= w.size:
        return 1.0
    sums = np.convolve(w, np.ones(width), mode="valid")
    return float(sums.max() / total)
