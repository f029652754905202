"""Fluidization-regime classifier (pure: numbers in, regime out).

Criteria of the reference study (docs: /work/shared/spec/reference-case.md),
with F the fraction of bed cells (over sampled times) with R_tau < 1:

- bubbling: F < ``f_clustering`` (0.8); 0.5 <= F < 0.8 is the transition zone
  (mainly bubbling, small tensile pressure at bubble caps);
- bubblingClustering: ``f_clustering`` <= F < ``f_yield`` ("F >= 0.8, but not
  about 1"), or F about 1 with a non-uniform bed that still moves;
- bubblelessExpansion: F >= ``f_yield`` ("about 1") and a uniform bed at
  rest: bed and emulsion eps_s equal within ``uniform_alpha_tol``, (when
  known) the standard deviation of the bed cells' eps_s at most
  ``max_alpha_spread``, and (when known) mean solids speed <= ``still_speed``;
- stationary: F >= ``f_yield`` and tensile pressure dominating
  (``tensileToCompressive >= tensile_dominance``) in a bed at rest (mean
  solids speed <= ``still_speed`` when known), or F >= ``f_yield`` with a
  non-uniform bed at rest (gas channelling through one big agglomerate).

Every threshold is a field of :class:`Thresholds`; comparisons are inclusive
at the threshold (F = 0.8 is bubblingClustering, as the study's "F >= 0.8").
The defaults are those of the fluidizationRegime function object
(FBubbleless 0.98, alphaSpreadMax 0.03, alphaDifferenceMax 0.01, speedMax
0.01), which decides when the case has its regime.dat; it counts F = 0.8
exactly as bubbling and decides "stationary" from the fraction of tensile
cells, which bedStatistics.dat does not have: here the bed-averaged
``tensileToCompressive`` ratio stands in for it.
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
)
UNKNOWN = "unknown"

ArrayLike = npt.ArrayLike


@dataclass(frozen=True)
class Thresholds:
    """The classifier's thresholds (the study's numbers as defaults)."""

    f_transition: float = 0.5
    f_clustering: float = 0.8
    f_yield: float = 0.98
    uniform_alpha_tol: float = 0.01
    max_alpha_spread: float = 0.03
    still_speed: float = 0.01
    tensile_dominance: float = 1.0
    bed_alpha_min: float = 0.05

    #: valid range of each threshold, inclusive (fractions in [0, 1],
    #: speed and ratio non-negative and finite)
    RANGES: ClassVar[dict[str, tuple[float, float]]] = {
        "f_transition": (0.0, 1.0),
        "f_clustering": (0.0, 1.0),
        "f_yield": (0.0, 1.0),
        "uniform_alpha_tol": (0.0, 1.0),
        "max_alpha_spread": (0.0, 1.0),
        "still_speed": (0.0, math.inf),
        "tensile_dominance": (0.0, math.inf),
        "bed_alpha_min": (0.0, 1.0),
    }

    def __post_init__(self) -> None:
        for name, (lo, hi) in self.RANGES.items():
            value = getattr(self, name)
            if not (math.isfinite(value) and lo <= value <= hi):
                bound = f"[{lo:g}, {hi:g}]" if math.isfinite(hi) else f">= {lo:g}"
                raise ThresholdError(
                    name, f"{name} = {value:g} is out of range: valid is {bound}"
                )
        if not self.f_transition <= self.f_clustering <= self.f_yield:
            raise ThresholdError(
                "f_clustering",
                f"f_transition = {self.f_transition:g}, f_clustering = "
                f"{self.f_clustering:g}, f_yield = {self.f_yield:g}: valid is "
                "f_transition <= f_clustering <= f_yield",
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
    """What the classifier decides from (None: not measured)."""

    F_Rtau_lt_1: float | None
    alphaBed: float | None = None
    alphaEmulsion: float | None = None
    alphaSpread: float | None = None
    meanSolidsSpeed: float | None = None
    tensileToCompressive: float | None = None


@dataclass
class Classification:
    regime: str
    reasons: list[str] = field(default_factory=list)


def _uniform(e: Evidence, t: Thresholds) -> tuple[bool | None, str]:
    checks: list[bool] = []
    parts: list[str] = []
    if e.alphaBed is not None and e.alphaEmulsion is not None:
        diff = abs(e.alphaBed - e.alphaEmulsion)
        checks.append(diff <= t.uniform_alpha_tol)
        parts.append(
            f"|alphaBed - alphaEmulsion| = {diff:.4g} "
            f"{'<=' if checks[-1] else '>'} {t.uniform_alpha_tol:g}"
        )
    if e.alphaSpread is not None:
        checks.append(e.alphaSpread <= t.max_alpha_spread)
        parts.append(
            f"alphaSpread = {e.alphaSpread:.4g} "
            f"{'<=' if checks[-1] else '>'} {t.max_alpha_spread:g}"
        )
    if not checks:
        return None, "bed uniformity not measured"
    return all(checks), "; ".join(parts)


def _at_rest(e: Evidence, t: Thresholds) -> bool | None:
    if e.meanSolidsSpeed is None:
        return None
    return abs(e.meanSolidsSpeed) <= t.still_speed


def classify(
    evidence: Evidence, thresholds: Thresholds | None = None
) -> Classification:
    """Classify one point; the reasons say which criteria decided."""
    t = thresholds if thresholds is not None else Thresholds()
    e = evidence
    F = e.F_Rtau_lt_1
    if F is None or not np.isfinite(F):
        return Classification(UNKNOWN, ["F(R_tau < 1) not available"])
    if F < t.f_clustering:
        reasons = [f"F = {F:.4g} < {t.f_clustering:g}"]
        if F >= t.f_transition:
            reasons.append(
                f"transition zone ({t.f_transition:g} <= F < {t.f_clustering:g}): "
                "mainly bubbling"
            )
        return Classification("bubbling", reasons)
    if F < t.f_yield:
        return Classification(
            "bubblingClustering",
            [f"{t.f_clustering:g} <= F = {F:.4g} < {t.f_yield:g}"],
        )
    reasons = [f"F = {F:.4g} >= {t.f_yield:g} (yield-dominant)"]
    at_rest = _at_rest(e, t)
    speed = (
        "mean solids speed not measured"
        if at_rest is None
        else f"mean solids speed {e.meanSolidsSpeed:.4g} "
        f"{'<=' if at_rest else '>'} {t.still_speed:g}"
    )
    if (
        e.tensileToCompressive is not None
        and e.tensileToCompressive >= t.tensile_dominance
        and at_rest is not False
    ):
        reasons += [
            f"tensileToCompressive = {e.tensileToCompressive:.4g} >= "
            f"{t.tensile_dominance:g} (tension dominates)",
            speed,
        ]
        return Classification("stationary", reasons)
    uniform, why = _uniform(e, t)
    reasons.append(why)
    reasons.append(speed)
    if (uniform is None or uniform) and at_rest is not False:
        if uniform is None:
            reasons.append("taken as bubble-less from F alone")
        return Classification("bubblelessExpansion", reasons)
    if at_rest and not uniform:
        reasons.append("non-uniform bed at rest: channelling")
        return Classification("stationary", reasons)
    return Classification("bubblingClustering", reasons)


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
    bed_alpha_min: float = 0.05,
) -> float | None:
    """Standard deviation of the bed cells' eps_s, from an alphaCDF histogram.

    Bed cells are those of the bins whose lower edge is at least
    ``bed_alpha_min`` (the rest is the freeboard); bin centres stand for the
    cells (the bins start at 0 and are contiguous).  This is the measure the
    fluidizationRegime function object writes as ``alphaSpread``.  In the
    study's bubble-less case about 80 % of the bed cells lie within eps_s
    0.40 to 0.42: a spread of about 0.01.
    """
    u = np.asarray(upper, dtype=np.float64)
    n = np.asarray(counts, dtype=np.float64)
    if u.size == 0:
        return None
    lower = np.concatenate(([0.0], u[:-1]))
    keep = lower >= bed_alpha_min - 1e-12
    w = n[keep]
    if not keep.any() or w.sum() <= 0:
        return None
    centres = 0.5 * (lower[keep] + u[keep])
    mean = float((w * centres).sum() / w.sum())
    return float(np.sqrt((w * (centres - mean) ** 2).sum() / w.sum()))
