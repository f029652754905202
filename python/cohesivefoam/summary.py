"""``cohesivefoam summary CASE``: one case's outcome in a few lines."""

from __future__ import annotations

from pathlib import Path

from cohesivefoam import outputs, study
from cohesivefoam.analysis import CaseResult, analyse_case
from cohesivefoam.regimes import Thresholds

#: (label, CaseResult attribute, the file(s) it comes from, format)
_QUANTITIES: tuple[tuple[str, str, tuple[str, ...], str], ...] = (
    ("F(R_tau < 1)", "F_Rtau_lt_1", ("F.dat", "RtauCDF.dat"), "{:.4f}"),
    ("bed eps_s", "alphaBed", ("bedStatistics.dat",), "{:.4f}"),
    ("emulsion eps_s", "alphaEmulsion", ("bedStatistics.dat",), "{:.4f}"),
    ("mean solids speed [m/s]", "meanSolidsSpeed", ("bedStatistics.dat",), "{:.4g}"),
    ("mean granular temperature [m2/s2]", "Theta_mean", ("Theta.dat",), "{:.4g}"),
)


def _missing(result: CaseResult, files: tuple[str, ...]) -> str:
    where = [result.missing[f] for f in files if f in result.missing]
    errors = [e for e in result.errors if e.split(":", 1)[0] in files]
    why = "; ".join(errors) if errors else "missing " + " and ".join(where or files)
    return f"n/a ({why})"


def wall_time(case: Path) -> tuple[str, list[Path]]:
    try:
        app: str | None = study.application(case)
    except (study.StudyError, OSError, ValueError):
        app = None
    logs = outputs.solver_logs(case, app) if app else []
    times = [t for t in (outputs.log_execution_time(p) for p in logs) if t is not None]
    if not times:
        expected = case / f"log.{app}" if app else case / "log.<application>"
        if logs:
            return (
                f"n/a (no ExecutionTime line in {', '.join(str(p) for p in logs)})",
                logs,
            )
        return f"n/a (missing {expected})", logs
    text = f"{sum(times):.1f} s"
    if len(times) > 1:
        text += f" over {len(times)} runs"
    return text, logs


def summary_lines(
    case: Path, average_from: float | None = None, thresholds: Thresholds | None = None
) -> list[tuple[str, str]]:
    r = analyse_case(case, average_from, thresholds)
    lines: list[tuple[str, str]] = [("case", str(case))]
    if r.regime_source == "regime.dat":
        lines.append(("regime", f"{r.regime} (from {r.sources['regime.dat']})"))
    elif r.regime == "unknown":
        lines.append(("regime", "n/a (" + "; ".join(r.reasons) + ")"))
    else:
        why = r.reasons + [e for e in r.errors if e.startswith("regime.dat:")]
        lines.append(("regime", f"{r.regime} (classified: {'; '.join(why)})"))
    if r.window:
        w = r.window
        lines.append(
            (
                "averaging window",
                f"{w['start']:g} to {w['end']:g} s; standard errors from"
                f" {w['nBatches']:.0f} batch means of {w['batchSize']:.0f}"
                " samples (regime.dat)",
            )
        )
    for label, attr, files, fmt in _QUANTITIES:
        value = getattr(r, attr)
        if value is None:
            lines.append((label, _missing(r, files)))
            continue
        text = fmt.format(value)
        if attr in r.standard_errors:
            text += f" ± {r.standard_errors[attr]:.2g}"
        elif r.window:
            text += " ± n/a (fewer than 2 batches)"
        lines.append((label, text))
    for warning in r.warnings:
        lines.append(("warning", warning))
    wall, logs = wall_time(case)
    lines.append(("wall time", wall))
    lines.append(
        (
            "latest time",
            "n/a (no time directory)"
            if r.latest_time is None
            else f"{r.latest_time:g}",
        )
    )
    for filename, path in sorted(r.sources.items()):
        lines.append((f"output {filename}", path))
    for log in logs:
        lines.append(("log", str(log)))
    foam_files = sorted(case.glob("*.foam"))
    if foam_files or (case / "VTK").is_dir():
        where = [str(p) for p in foam_files]
        if (case / "VTK").is_dir():
            where.append(str(case / "VTK"))
        lines.append(("ParaView", " and ".join(where)))
    pictures = sorted((case / "pictures").glob("*.png"))
    if pictures:
        names = ", ".join(p.name for p in pictures)
        lines.append(("pictures", f"{case / 'pictures'}: {names}"))
    return lines


def format_summary(lines: list[tuple[str, str]]) -> str:
    width = max(len(label) for label, _ in lines)
    return "\n".join(f"{label:<{width}}  {value}" for label, value in lines)
