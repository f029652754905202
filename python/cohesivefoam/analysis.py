"""One case's evidence: the function-object outputs reduced to numbers.

The regime is the last line of ``fluidizationRegime/<t>/regime.dat`` when the
case has it; otherwise the same rule (:func:`cohesivefoam.regimes.classify`)
decides from ``shearYieldRatio`` (F.dat, else RtauCDF.dat at R_tau = 1) and
``bedStatistics`` (bedStatistics.dat averaged over the window, alphaCDF.dat).

Restarts: the rows of regime.dat and F.dat are running values over the
whole window when the solver restored the function objects' state (it reads
it from ``<time>/uniform/functionObjects``).  When a restarted segment's
F.dat count starts again lower, the state was lost: F.dat is rebased onto
the earlier segments (:func:`outputs.rebase_cumulative`) and regime.dat,
whose last line then covers only the restarted part, is not the verdict:
the classifier decides from the joined series, and the reasons say so.

``until``: the window ends there (a case that ran further is cut; the
distributions, written at the end of the run, are then not used).
Corrupt rows are skipped and reported in ``warnings`` (count and file).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from cohesivefoam import outputs, regimes
from cohesivefoam.outputs import OutputFormatError


@dataclass
class CaseResult:
    """Everything known about one case's outcome (JSON-serialisable)."""

    regime: str = regimes.UNKNOWN
    regime_source: str = "none"
    reasons: list[str] = field(default_factory=list)
    F_Rtau_lt_1: float | None = None
    alphaBed: float | None = None
    alphaEmulsion: float | None = None
    alphaSpread: float | None = None
    meanSolidsSpeed: float | None = None
    tensileToCompressive: float | None = None
    tensileCellFraction: float | None = None
    #: largest fraction of the bed in one eps_s band (regimes.band_fraction)
    bandFraction: float | None = None
    #: upward velocity of the solids' centre of mass [m/s] (regime.dat)
    liftVelocity: float | None = None
    #: share of the samples with a gas channel through the bed (regime.dat)
    channelFraction: float | None = None
    #: solids' centre-of-mass height over their solids height (regime.dat)
    massCentreHeight: float | None = None
    Theta_mean: float | None = None
    variance_axial: float | None = None
    variance_lateral: float | None = None
    latest_time: float | None = None
    end_time: float | None = None
    #: batch-means standard errors of the time averages, by attribute name
    #: (from regime.dat's and Theta.dat's ``<name>_stdErr`` columns)
    standard_errors: dict[str, float] = field(default_factory=dict)
    #: stationarity of each time average: its window's second half minus
    #: its first in standard errors (``<name>_drift`` columns)
    drifts: dict[str, float] = field(default_factory=dict)
    #: the sampling window of regime.dat: first and last sample time, the
    #: number of closed batches and their size in samples
    window: dict[str, float] = field(default_factory=dict)
    sources: dict[str, str] = field(default_factory=dict)
    missing: dict[str, str] = field(default_factory=dict)
    errors: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


#: |drift| above which a time average is reported as not stationary: the
#: halves' difference of a stationary series is about standard normal (t
#: with 7 to 15 degrees of freedom), so |z| > 3 happens by chance in about
#: 1 % of windows
DRIFT_LIMIT = 3.0


def drift_warnings(drifts: dict[str, float]) -> list[str]:
    """One warning per time average whose window is not stationary."""
    return [
        f"{name} drifts over the averaging window: its second half differs "
        f"from the first by {z:+.1f} standard errors (|z| > {DRIFT_LIMIT:g}); "
        "the state is still changing, the standard error understates the "
        "uncertainty: run longer or start the averaging later"
        for name, z in drifts.items()
        if abs(z) > DRIFT_LIMIT
    ]


def _finite(x: float | None) -> float | None:
    return x if x is not None and math.isfinite(x) else None


def _window_start(table: outputs.Table, average_from: float | None) -> float | None:
    """The window start, or None (all rows) when no row is in the window."""
    if average_from is None:
        return None
    times = table.column(table.columns[0])
    return average_from if (times >= average_from).any() else None


def _cumulative(table: outputs.Table, count: str) -> bool:
    """Whether a series' counts rise strictly within each segment."""
    k = 0
    i = table.index(count)
    for n in table.lengths or [len(table.rows)]:
        counts = [float(r[i]) for r in table.rows[k : k + n]]
        k += n
        if any(b <= a for a, b in zip(counts, counts[1:], strict=False)):
            return False
    return True


def analyse_case(
    case: Path,
    average_from: float | None = None,
    thresholds: regimes.Thresholds | None = None,
    until: float | None = None,
) -> CaseResult:
    """Read a case's outputs and classify it (never raises on missing data)."""
    t = thresholds if thresholds is not None else regimes.Thresholds()
    r = CaseResult(latest_time=outputs.latest_time(case), end_time=until)
    ran_past = (
        until is not None
        and r.latest_time is not None
        and r.latest_time > until + 1e-9 * max(1.0, abs(until))
    )

    def note(table: outputs.Table) -> None:
        corrupt = table.corrupt_summary()
        for text in ([corrupt] if corrupt else []) + table.notes:
            if text not in r.warnings:
                r.warnings.append(text)

    def load(filename: str, series: bool = True) -> outputs.Table | None:
        try:
            table = (
                outputs.read_series(case, filename)
                if series
                else outputs.read_latest(case, filename)
            )
        except (OSError, OutputFormatError, ValueError) as err:
            r.errors.append(f"{filename}: {err}")
            return None
        if table is not None:
            note(table)
            if series:
                table = table.until(until)
            elif ran_past:
                r.errors.append(
                    f"{filename}: {table.sources[-1]} is of the run to t = "
                    f"{r.latest_time:g}, not of the window ending at {until:g}"
                )
                return None
        if table is None or len(table) == 0:
            r.missing[filename] = outputs.expected_location(case, filename)
            return None
        r.sources[filename] = str(table.sources[-1])
        return table

    def guarded(filename: str, fn: Any) -> None:
        try:
            fn()
        except (OutputFormatError, ValueError, IndexError) as err:
            r.errors.append(f"{filename}: {err}")

    restarted_stats: list[str] = []
    f_table = load("F.dat")
    if f_table is not None:
        try:
            if "nSamples" in f_table.columns and _cumulative(f_table, "nSamples"):
                joined = outputs.rebase_cumulative(f_table, "F_Rtau_lt_1", "nSamples")
                restarted_stats = joined.notes[len(f_table.notes) :]
                note(joined)
                f_table = joined
        except (OutputFormatError, ValueError, IndexError) as err:
            r.errors.append(f"F.dat: {err}")
            f_table = None

    # F(R_tau < 1)
    if f_table is not None:

        def _f() -> None:
            r.F_Rtau_lt_1 = _finite(
                regimes.fraction_from_series(
                    f_table.column(f_table.columns[0]),
                    f_table.column("F_Rtau_lt_1"),
                    f_table.column("nSamples"),
                    average_from,
                )
            )

        guarded("F.dat", _f)
    if r.F_Rtau_lt_1 is None:
        cdf = load("RtauCDF.dat", series=False)
        if cdf is not None:

            def _fcdf() -> None:
                r.F_Rtau_lt_1 = _finite(
                    regimes.cdf_at(cdf.column("Rtau_upper"), cdf.column("CDF"), 1.0)
                )

            guarded("RtauCDF.dat", _fcdf)

    # bed statistics, averaged over the window
    bed = load("bedStatistics.dat")
    if bed is not None:

        def _bed() -> None:
            times = bed.column(bed.columns[0])
            start = _window_start(bed, average_from)
            for name in (
                "alphaBed",
                "alphaEmulsion",
                "meanSolidsSpeed",
                "tensileToCompressive",
            ):
                if name in bed.columns:
                    value = regimes.window_mean(times, bed.column(name), start)
                    setattr(r, name, _finite(value))

        guarded("bedStatistics.dat", _bed)
    alpha_cdf = load("alphaCDF.dat", series=False)
    if alpha_cdf is not None:

        def _spread() -> None:
            r.alphaSpread = _finite(
                regimes.alpha_spread(
                    alpha_cdf.column("alpha_upper"),
                    alpha_cdf.column("count"),
                    t.alphaMin,
                )
            )
            r.bandFraction = _finite(
                regimes.band_fraction(
                    alpha_cdf.column("alpha_upper"),
                    alpha_cdf.column("count"),
                    t.bandWidth,
                    t.alphaMin,
                )
            )

        guarded("alphaCDF.dat", _spread)

    theta = load("Theta.dat")
    if theta is not None:

        def _theta() -> None:
            last = theta.last()
            r.Theta_mean = _finite(float(last["Theta_mean"]))
            se = _finite(float(last.get("Theta_stdErr", "nan")))
            if se is not None:
                r.standard_errors["Theta_mean"] = se
            drift = _finite(float(last.get("Theta_drift", "nan")))
            if drift is not None:
                r.drifts["Theta_mean"] = drift

        guarded("Theta.dat", _theta)
    variance = load("variance.dat")
    if variance is not None:

        def _var() -> None:
            last = variance.last()
            r.variance_axial = _finite(float(last["axial"]))
            r.variance_lateral = _finite(float(last["lateral"]))

        guarded("variance.dat", _var)

    # the regime: the function object's verdict first
    try:
        regime_table = outputs.read_series(case, "regime.dat")
    except (OSError, OutputFormatError, ValueError) as err:
        r.errors.append(f"regime.dat: {err}")
        regime_table = None
    if regime_table is not None:
        note(regime_table)
        regime_table = regime_table.until(until)
    if regime_table is not None and len(regime_table) > 0 and restarted_stats:
        r.reasons.append(
            f"regime.dat not used: {regime_table.sources[-1]} covers only its "
            "restarted part (the function objects' state was not restored)"
        )
    elif regime_table is not None and len(regime_table) > 0:
        last = regime_table.last()
        r.sources["regime.dat"] = str(regime_table.sources[-1])
        r.regime = last.get("regime", regimes.UNKNOWN)
        r.regime_source = "regime.dat"
        r.reasons = [
            f"last line of {regime_table.sources[-1]} (time {last.get('time')})"
        ]
        for name in (
            "alphaSpread",
            "tensileCellFraction",
            "bandFraction",
            "liftVelocity",
            "channelFraction",
            "massCentreHeight",
        ):
            if name in last:
                setattr(r, name, _finite(float(last[name])))
        for name in ("liftVelocity", "channelFraction", "massCentreHeight"):
            se = _finite(float(last.get(f"{name}_stdErr", "nan")))
            if se is not None:
                r.standard_errors[name] = se
            drift = _finite(float(last.get(f"{name}_drift", "nan")))
            if drift is not None:
                r.drifts[name] = drift
        # The decider's time averages carry their standard errors: they
        # replace the other objects' figures (the same definitions)
        if "F_stdErr" in last:
            for name, column in (
                ("F_Rtau_lt_1", "F_Rtau_lt_1"),
                ("alphaBed", "alphaBed"),
                ("alphaEmulsion", "alphaEmulsion"),
                ("meanSolidsSpeed", "meanSolidsSpeed"),
                ("tensileCellFraction", "tensileCellFraction"),
            ):
                setattr(r, name, _finite(float(last[column])))
                se = _finite(float(last[column.split("_Rtau")[0] + "_stdErr"]))
                if se is not None:
                    r.standard_errors[name] = se
                drift = _finite(
                    float(last.get(column.split("_Rtau")[0] + "_drift", "nan"))
                )
                if drift is not None:
                    r.drifts[name] = drift
            r.window = {
                "start": float(last["windowStart"]),
                "end": float(last["time"]),
                "nBatches": float(last["nBatches"]),
                "batchSize": float(last["batchSize"]),
            }
        if r.F_Rtau_lt_1 is None and "F_Rtau_lt_1" in last:
            r.F_Rtau_lt_1 = _finite(float(last["F_Rtau_lt_1"]))
        r.warnings.extend(drift_warnings(r.drifts))
        return r
    r.missing.setdefault("regime.dat", outputs.expected_location(case, "regime.dat"))
    verdict = regimes.classify(
        regimes.Evidence(
            F_Rtau_lt_1=r.F_Rtau_lt_1,
            alphaBed=r.alphaBed,
            alphaEmulsion=r.alphaEmulsion,
            alphaSpread=r.alphaSpread,
            meanSolidsSpeed=r.meanSolidsSpeed,
            tensileCellFraction=r.tensileCellFraction,
            bandFraction=r.bandFraction,
            liftVelocity=r.liftVelocity,
            channelFraction=r.channelFraction,
            massCentreHeight=r.massCentreHeight,
        ),
        t,
    )
    r.regime = verdict.regime
    r.regime_source = "classifier"
    r.reasons = r.reasons + verdict.reasons
    r.warnings.extend(drift_warnings(r.drifts))
    return r
