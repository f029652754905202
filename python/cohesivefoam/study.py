"""Study points, case cloning, dictionary entries, the manifest and resume.

A study directory holds one case per (N_Bo, alpha_coh,1, u/u_mf) point,
named e.g. ``NBo960_aCoh0.05_u5``, and ``study.json``, the manifest: the
study's settings and every point's status (pending, running, done, failed,
interrupted) with its message.  The manifest is rewritten atomically (temporary
file + rename) at every change, so an interrupted study is always resumable.
"""

from __future__ import annotations

import contextlib
import csv
import itertools
import json
import math
import os
import re
import shutil
import subprocess
import tempfile
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from foamlib import FoamCase, FoamFile

from cohesivefoam import outputs
from cohesivefoam.analysis import CaseResult

#: The template's include file with the cohesive parameters, and its entries.
PARAMETERS_FILE = "constant/cohesionParameters"
ENTRY_NBO = "N_Bo"
ENTRY_ALPHA_COH1 = "alphaCoh1"
ENTRY_U_RATIO = "UbyUmf"  # the spelling of tutorials/cohesiveFluidisedBed
DEFAULT_ENTRIES: tuple[str, str, str] = (ENTRY_NBO, ENTRY_ALPHA_COH1, ENTRY_U_RATIO)

MANIFEST = "study.json"
DONE_MARKER = ".cohesivefoam-done"
DEFAULT_TEMPLATE = (
    Path(__file__).resolve().parents[2] / "tutorials/cohesiveFluidisedBed/liBed2D"
)

STATUSES = ("pending", "running", "done", "failed", "interrupted")


class StudyError(RuntimeError):
    """A study cannot be set up or continued (the message says why)."""


class MissingEntryError(StudyError, KeyError):
    """A dictionary does not have the entry the study wants to set."""

    def __str__(self) -> str:
        return str(self.args[0])


# ---------------------------------------------------------------------------
# Values and points


def _number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise StudyError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise StudyError(f"not a finite number: {text!r}")
    return value


def parse_values(spec: str) -> list[float]:
    """Parse ``48,960,3840`` or ranges ``start:stop:count[:log]`` (inclusive).

    Items are comma separated; a range gives ``count`` values from start to
    stop, evenly spaced (``:log``: geometrically).  Duplicates are dropped,
    the order is kept.
    """
    values: list[float] = []
    for item in (s.strip() for s in spec.split(",")):
        if not item:
            continue
        parts = item.split(":")
        if len(parts) == 1:
            values.append(_number(parts[0]))
            continue
        if len(parts) not in (3, 4) or (len(parts) == 4 and parts[3] != "log"):
            raise StudyError(
                f"bad range {item!r}: use start:stop:count or start:stop:count:log"
            )
        start, stop = _number(parts[0]), _number(parts[1])
        try:
            count = int(parts[2])
        except ValueError:
            raise StudyError(f"bad count in range {item!r}") from None
        if count < 1:
            raise StudyError(f"range {item!r}: count must be >= 1")
        if len(parts) == 4:
            if start <= 0 or stop <= 0:
                raise StudyError(f"log range {item!r} needs positive bounds")
            ratio = (stop / start) ** (1 / (count - 1)) if count > 1 else 1.0
            values += [start * ratio**k for k in range(count)]
            if count > 1:
                values[-1] = stop
        else:
            step = (stop - start) / (count - 1) if count > 1 else 0.0
            values += [start + step * k for k in range(count)]
    out: list[float] = []
    for v in values:
        v = float(f"{v:.12g}")
        if v not in out:
            out.append(v)
    if not out:
        raise StudyError(f"no values in {spec!r}")
    return out


def format_value(x: float) -> str:
    return f"{x:g}"


@dataclass(frozen=True)
class Point:
    nbo: float
    alpha_coh1: float
    u_ratio: float

    @property
    def name(self) -> str:
        return (
            f"NBo{format_value(self.nbo)}_aCoh{format_value(self.alpha_coh1)}"
            f"_u{format_value(self.u_ratio)}"
        )

    def entries(
        self, names: tuple[str, str, str] = DEFAULT_ENTRIES
    ) -> dict[str, float | str]:
        """The point's dictionary entries (names: N_Bo, alpha_coh,1, u/u_mf)."""
        return dict(zip(names, (self.nbo, self.alpha_coh1, self.u_ratio), strict=True))

    def as_dict(self) -> dict[str, float]:
        return {"N_Bo": self.nbo, "alphaCoh1": self.alpha_coh1, "uByUmf": self.u_ratio}


def make_points(
    nbo: Sequence[float], alpha_coh1: Sequence[float], u_ratio: Sequence[float]
) -> list[Point]:
    for label, values in (
        ("N_Bo", nbo),
        ("alpha_coh,1", alpha_coh1),
        ("u/u_mf", u_ratio),
    ):
        if not values:
            raise StudyError(f"no {label} values")
        if any(v < 0 for v in values):
            raise StudyError(f"{label} must be >= 0, got {list(values)}")
    return [Point(*p) for p in itertools.product(nbo, alpha_coh1, u_ratio)]


# ---------------------------------------------------------------------------
# Dictionary entries


def _entry_value(value: float) -> int | float:
    return int(value) if float(value).is_integer() and abs(value) < 2**53 else value


def set_entries(
    path: Path,
    entries: dict[str, float | str],
    may_add: Sequence[str] = (),
) -> None:
    """Set existing entries of a dictionary file; a missing one is an error.

    Every key is checked before anything is written, so a typo leaves the
    file unchanged.  Only the keys in ``may_add`` (well-known controlDict
    entries with defaults, such as ``startFrom``) may be added.
    """
    if not path.is_file():
        raise StudyError(f"{path} does not exist")
    f = FoamFile(path)
    present = list(f.keys())
    missing = [k for k in entries if k not in present and k not in may_add]
    if missing:
        raise MissingEntryError(
            f"{path} has no entry {', '.join(repr(k) for k in missing)} "
            f"(its entries: {', '.join(str(k) for k in present)}); "
            "the study only changes entries the case already has"
        )
    with f:
        for key, value in entries.items():
            f[key] = _entry_value(value) if isinstance(value, float) else value


def read_entries(path: Path, keys: Sequence[str]) -> dict[str, Any]:
    f = FoamFile(path)
    return {k: f[k] for k in keys}


def application(case: Path) -> str:
    app = FoamFile(case / "system/controlDict").get("application")
    if not isinstance(app, str) or not app:
        raise StudyError(f"{case}/system/controlDict has no 'application' entry")
    return app


def end_time(case: Path) -> float:
    value = FoamFile(case / "system/controlDict").get("endTime")
    if not isinstance(value, int | float):
        raise StudyError(f"{case}/system/controlDict has no numeric 'endTime'")
    return float(value)


def start_time(case: Path) -> float:
    value = FoamFile(case / "system/controlDict").get("startTime", 0)
    return float(value) if isinstance(value, int | float) else 0.0


def check_template(
    template: Path,
    parameters_file: str = PARAMETERS_FILE,
    entry_names: tuple[str, str, str] = DEFAULT_ENTRIES,
) -> None:
    if not (template / "system/controlDict").is_file():
        raise StudyError(
            f"template {template} is not an OpenFOAM case (no system/controlDict)"
        )
    params = template / parameters_file
    if not params.is_file():
        raise StudyError(
            f"template {template} has no {parameters_file} (the include file with "
            f"{', '.join(entry_names)})"
        )
    f = FoamFile(params)
    missing = [k for k in entry_names if k not in f]
    if missing:
        raise MissingEntryError(
            f"{params} has no entry {', '.join(repr(k) for k in missing)} "
            f"(its entries: {', '.join(str(k) for k in f)})"
        )


def link_template_siblings(template: Path, study_dir: Path) -> list[Path]:
    """Link the template's sibling directories its scripts use (``../common``
    of the tutorials) into the study directory, so that the clones find them.
    """
    names: set[str] = set()
    for script in (*template.glob("Allrun*"), *template.glob("Allclean*")):
        if script.is_file():
            names.update(_SIBLING.findall(script.read_text(errors="replace")))
    linked = []
    for name in sorted(names):
        src = template.parent / name
        dst = study_dir / name
        if src.is_dir() and src.resolve() != template.resolve() and not dst.exists():
            study_dir.mkdir(parents=True, exist_ok=True)
            dst.symlink_to(src.resolve(), target_is_directory=True)
            linked.append(dst)
    return linked


_SIBLING = re.compile(r"\.\./([A-Za-z0-9_][A-Za-z0-9_.-]*)")


def clone_point(
    template: Path,
    dst: Path,
    point: Point,
    end: float | None,
    parameters_file: str = PARAMETERS_FILE,
    entry_names: tuple[str, str, str] = DEFAULT_ENTRIES,
    env: dict[str, str] | None = None,
) -> None:
    """Clone the template (without its results) and set the point's entries.

    Like foamlib's ``FoamCase.clone``, but the template's ``Allclean`` (if
    any) runs in ``env`` (the OpenFOAM environment it needs).
    """
    if dst.exists():
        shutil.rmtree(dst)
    link_template_siblings(template, dst.parent)
    allclean = template / "Allclean"
    if allclean.is_file():
        FoamCase(template).copy(dst)
        argv = (
            ["./Allclean"] if os.access(allclean, os.X_OK) else ["bash", "./Allclean"]
        )
        proc = subprocess.run(
            argv, cwd=dst, env=env, capture_output=True, text=True, check=False
        )
        if proc.returncode != 0:
            tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-10:])
            raise StudyError(f"{dst}/Allclean exited {proc.returncode}:\n{tail}")
    else:
        FoamCase(template).clone(dst)
    set_entries(dst / parameters_file, point.entries(entry_names))
    set_control(dst, start_from="startTime", end=end)


def set_control(case: Path, start_from: str, end: float | None) -> None:
    control: dict[str, float | str] = {"startFrom": start_from}
    if end is not None:
        control["endTime"] = end
    set_entries(case / "system/controlDict", control, may_add=("startFrom",))


# ---------------------------------------------------------------------------
# Manifest


def write_json_atomic(path: Path, data: Any) -> None:
    """Write JSON so that a reader (or a crash) never sees a partial file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "w") as f:
            json.dump(data, f, indent=2, sort_keys=False)
            f.write("\n")
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


class Manifest:
    """The study state, ``STUDYDIR/study.json``."""

    def __init__(self, study_dir: Path, settings: dict[str, Any]) -> None:
        self.path = study_dir / MANIFEST
        self.settings = settings
        self.points: dict[str, dict[str, Any]] = {}

    @classmethod
    def load_or_create(cls, study_dir: Path, settings: dict[str, Any]) -> Manifest:
        m = cls(study_dir, settings)
        if m.path.is_file():
            try:
                old = json.loads(m.path.read_text())
            except json.JSONDecodeError as err:
                raise StudyError(f"{m.path} is not valid JSON: {err}") from None
            old_template = old.get("settings", {}).get("template")
            if old_template and old_template != settings.get("template"):
                raise StudyError(
                    f"{study_dir} was set up from template {old_template}, not "
                    f"{settings.get('template')}: use another --study-dir"
                )
            m.points = old.get("points", {})
        return m

    def update(self, name: str, **fields: Any) -> None:
        entry = self.points.setdefault(name, {})
        entry.update(fields)
        entry["updated"] = time.strftime("%Y-%m-%dT%H:%M:%S")
        self.save()

    def save(self) -> None:
        write_json_atomic(
            self.path, {"version": 1, "settings": self.settings, "points": self.points}
        )


def load_manifest(study_dir: Path) -> dict[str, Any]:
    path = study_dir / MANIFEST
    if not path.is_file():
        raise StudyError(f"{study_dir} is not a study directory (no {MANIFEST})")
    data: dict[str, Any] = json.loads(path.read_text())
    return data


# ---------------------------------------------------------------------------
# Point state on disk


def reached(latest: float | None, end: float) -> bool:
    return latest is not None and latest >= end - 1e-9 * max(1.0, abs(end))


def write_done_marker(case: Path, end: float) -> None:
    write_json_atomic(
        case / DONE_MARKER,
        {
            "end_time": end,
            "latest_time": outputs.latest_time(case),
            "finished": time.strftime("%Y-%m-%dT%H:%M:%S"),
        },
    )


def is_done(case: Path, end: float) -> bool:
    """Finished: the marker for this end time, or the case reached it."""
    marker = case / DONE_MARKER
    if marker.is_file():
        try:
            marked = float(json.loads(marker.read_text()).get("end_time", math.nan))
        except (json.JSONDecodeError, TypeError, ValueError):
            marked = math.nan
        if marked >= end - 1e-9 * max(1.0, abs(end)):
            return True
    return reached(outputs.latest_time(case), end)


def solver_started(case: Path) -> bool:
    """Whether the case has results beyond its start time (resumable)."""
    latest = outputs.latest_time(case)
    return latest is not None and latest > start_time(case)


# ---------------------------------------------------------------------------
# Reports

CSV_COLUMNS = (
    "name",
    "N_Bo",
    "alphaCoh1",
    "uByUmf",
    "status",
    "regime",
    "regime_source",
    "F_Rtau_lt_1",
    "alphaBed",
    "alphaEmulsion",
    "alphaSpread",
    "meanSolidsSpeed",
    "tensileToCompressive",
    "Theta_mean",
    "variance_axial",
    "variance_lateral",
    "latest_time",
    "message",
)


def point_record(
    point: Point, status: str, message: str, case: Path, result: CaseResult | None
) -> dict[str, Any]:
    record: dict[str, Any] = {"name": point.name, **point.as_dict()}
    record.update(status=status, message=message, case=str(case))
    if result is not None:
        record.update(result.as_dict())
        if status != "done":
            # evidence of an unfinished run is kept, but is not a verdict
            record["partial_regime"] = record["regime"]
            record["regime"] = "n/a"
    return record


def _csv_value(value: Any) -> Any:
    if value is None:
        return ""
    if isinstance(value, float):
        return f"{value:.6g}"
    return value


def write_reports(
    study_dir: Path, records: list[dict[str, Any]], settings: dict[str, Any]
) -> None:
    write_json_atomic(
        study_dir / "regime-map.json", {"settings": settings, "points": records}
    )
    fd, tmp = tempfile.mkstemp(prefix=".regime-map.csv.", dir=study_dir)
    try:
        with os.fdopen(fd, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=CSV_COLUMNS, extrasaction="ignore")
            writer.writeheader()
            for rec in records:
                writer.writerow({k: _csv_value(rec.get(k)) for k in CSV_COLUMNS})
        os.replace(tmp, study_dir / "regime-map.csv")
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def iter_point_dirs(study_dir: Path) -> Iterator[Path]:
    data = load_manifest(study_dir)
    for name in data.get("points", {}):
        yield study_dir / name
