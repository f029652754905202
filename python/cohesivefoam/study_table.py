"""``cohesivefoam table STUDYDIR``: the deciding figures of a study, one row
per point, each time average with its batch-means standard error.

Read from ``STUDYDIR/regime-map.json`` (written by ``cohesivefoam
regime-map``); printed as a Markdown table (for notes and docs, the form of
``docs/model-identification.md``) or as CSV.  Rows are ordered by model
switches, then N_Bo, alpha_coh,1 and u/u_mf.  A time average is written
``value ± standard error``; a ``largest drift`` (the largest |drift| of the
point's averages, in standard errors) above 3 marks a window that is not
stationary (see ``cohesivefoam.analysis.DRIFT_LIMIT``).
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from cohesivefoam.analysis import DRIFT_LIMIT
from cohesivefoam.study import format_value, read_report

#: (heading, record key, standard-error key or None)
COLUMNS: tuple[tuple[str, str, str | None], ...] = (
    ("regime", "regime", None),
    ("F(R_tau < 1)", "F_Rtau_lt_1", "F_Rtau_lt_1_stdErr"),
    ("eps_s bed", "alphaBed", "alphaBed_stdErr"),
    ("eps_s emulsion", "alphaEmulsion", "alphaEmulsion_stdErr"),
    ("eps_s spread", "alphaSpread", None),
    ("solids speed [m/s]", "meanSolidsSpeed", "meanSolidsSpeed_stdErr"),
    ("Theta [m2/s2]", "Theta_mean", "Theta_mean_stdErr"),
    ("tensile cells", "tensileCellFraction", None),
    ("band fraction", "bandFraction", None),
    ("lift [m/s]", "liftVelocity", "liftVelocity_stdErr"),
    ("channelled", "channelFraction", "channelFraction_stdErr"),
    ("centre height", "massCentreHeight", "massCentreHeight_stdErr"),
)


def _number(value: Any) -> float | None:
    if isinstance(value, bool) or not isinstance(value, int | float):
        return None
    return float(value) if math.isfinite(value) else None


def with_error(value: Any, error: Any = None) -> str:
    """``value ± error`` to the error's precision (3 significant digits
    without one); "n/a" when the value is missing."""
    v = _number(value)
    if v is None:
        return "n/a"
    e = _number(error)
    if e is None:
        return f"{v:.3g}"
    if e == 0:
        return f"{v:.4g} ± 0"
    # the value to the position of the error's second significant digit
    digits = max(0, 1 - math.floor(math.log10(e)))
    if abs(v) >= 1e-3 or v == 0:
        return f"{v:.{digits}f} ± {e:.2g}"
    return f"{v:.3e} ± {e:.2g}"


def _key(point: dict[str, Any]) -> tuple[str, float, float, float, float]:
    return (
        str(point.get("switches") or ""),
        float(point.get("d_p") or math.nan),
        float(point.get("N_Bo", math.nan)),
        float(point.get("alphaCoh1", math.nan)),
        float(point.get("uByUmf", math.nan)),
    )


def rows(points: Sequence[dict[str, Any]]) -> tuple[list[str], list[list[str]]]:
    """The table's heading and rows (strings)."""
    switches = any(p.get("switches") for p in points)
    # a diameter sweep (regime-map --dp): the diameter of each point
    diameters = any(p.get("d_p") is not None for p in points)
    heading = ["N_Bo", "alpha_coh,1", "u/u_mf"]
    heading += ["d_p [um]"] if diameters else []
    heading += ["switches"] if switches else []
    heading += [h for h, _, _ in COLUMNS]
    heading += ["window [s]", "largest drift [SE]", "status"]
    out: list[list[str]] = []
    for p in sorted(points, key=_key):
        row = [format_value(float(p[k])) for k in ("N_Bo", "alphaCoh1", "uByUmf")]
        if diameters:
            dp = _number(p.get("d_p"))
            row.append("template's" if dp is None else f"{dp * 1e6:g}")
        row += [str(p.get("switches") or "")] if switches else []
        for _, key, err in COLUMNS:
            if key == "regime":
                row.append(str(p.get("regime", "n/a")))
            else:
                row.append(with_error(p.get(key), p.get(err) if err else None))
        start, end = _number(p.get("window_start")), _number(p.get("latest_time"))
        row.append("n/a" if start is None or end is None else f"{start:g} to {end:g}")
        drift = _number(p.get("max_abs_drift"))
        row.append(
            "n/a"
            if drift is None
            else f"{drift:.1f}" + (" (not stationary)" if drift > DRIFT_LIMIT else "")
        )
        row.append(str(p.get("status", "n/a")))
        out.append(row)
    return heading, out


def markdown(heading: list[str], body: list[list[str]]) -> str:
    lines = ["| " + " | ".join(heading) + " |", "|" + " --- |" * len(heading)]
    lines += ["| " + " | ".join(r) + " |" for r in body]
    return "\n".join(lines) + "\n"


def as_csv(heading: list[str], body: list[list[str]]) -> str:
    out = io.StringIO(newline="")
    writer = csv.writer(out)
    writer.writerow(heading)
    writer.writerows(body)
    return out.getvalue()


def table(study_dir: Path, fmt: str = "markdown") -> str:
    heading, body = rows(read_report(study_dir))
    return markdown(heading, body) if fmt == "markdown" else as_csv(heading, body)
