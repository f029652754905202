"""Study points, case cloning, dictionary entries, the manifest and resume.

A study directory holds one case per (N_Bo, alpha_coh,1, u/u_mf) point,
named e.g. ``NBo960_aCoh0.05_u5`` (the values to 12 significant digits, so
that distinct values get distinct names), and the manifest: ``study.json``
(the study's settings and every point's status: pending, running, done,
failed, interrupted, with its message), written atomically (temporary file +
rename) when a run starts and ends, and ``study.journal``, one JSON line per
change in between (appended: O(1) per point, however large the study).
Reading the manifest replays the journal over ``study.json``; an interrupted
study is always resumable.

Every write stays inside the study directory: the template is copied, the
parameters file is copied into each point's case (a symbolic link is
replaced by a copy of its target) and only the copy is changed.  Files are
created with the permissions the umask allows.
"""

from __future__ import annotations

import contextlib
import csv
import io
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

from cohesivefoam import outputs, repository_root, switches
from cohesivefoam.analysis import CaseResult

#: The template's include file with the cohesive parameters, and its entries.
PARAMETERS_FILE = "constant/cohesionParameters"
ENTRY_NBO = "N_Bo"
ENTRY_ALPHA_COH1 = "alphaCoh1"
ENTRY_U_RATIO = "UbyUmf"  # the spelling of tutorials/cohesiveFluidisedBed
DEFAULT_ENTRIES: tuple[str, str, str] = (ENTRY_NBO, ENTRY_ALPHA_COH1, ENTRY_U_RATIO)

MANIFEST = "study.json"
DONE_MARKER = ".cohesivefoam-done"
DEFAULT_TEMPLATE = repository_root() / "tutorials/cohesiveFluidisedBed/liBed2D"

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
        v = float(f"{v:.{VALUE_DIGITS}g}")
        if v not in out:
            out.append(v)
    if not out:
        raise StudyError(f"no values in {spec!r}")
    return out


#: Significant digits of the values (parse_values rounds to them) and names
VALUE_DIGITS = 12


def format_value(x: float) -> str:
    """A value as in point names: exact to VALUE_DIGITS digits."""
    return f"{x:.{VALUE_DIGITS}g}"


#: The particle diameter entry (constant/phaseProperties) and the u_mf entry
#: (PARAMETERS_FILE) that a diameter sweep (regime-map --dp) sets
PHASE_PROPERTIES = "constant/phaseProperties"
DIAMETER_KEYS = ("particles", "constantCoeffs", "d")
ENTRY_UMF = "umf"


@dataclass(frozen=True)
class Point:
    nbo: float
    alpha_coh1: float
    u_ratio: float
    #: particle diameter [m] and its u_mf [m/s]; None: the template's
    dp: float | None = None
    umf: float | None = None
    #: model switches at their values (cohesivefoam.switches); (): the
    #: template's readings
    settings: tuple[switches.Setting, ...] = ()

    @property
    def name(self) -> str:
        dp = "" if self.dp is None else f"_dp{format_value(self.dp)}"
        return (
            f"NBo{format_value(self.nbo)}_aCoh{format_value(self.alpha_coh1)}"
            f"_u{format_value(self.u_ratio)}{dp}"
            f"{switches.name_suffix(self.settings)}"
        )

    def entries(
        self, names: tuple[str, str, str] = DEFAULT_ENTRIES
    ) -> dict[str, float | str]:
        """The point's dictionary entries (names: N_Bo, alpha_coh,1, u/u_mf)."""
        return dict(zip(names, (self.nbo, self.alpha_coh1, self.u_ratio), strict=True))

    def as_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "N_Bo": self.nbo,
            "alphaCoh1": self.alpha_coh1,
            "uByUmf": self.u_ratio,
        }
        if self.dp is not None and self.umf is not None:
            out.update(d_p=self.dp, umf=self.umf)
        if self.settings:
            out["switches"] = switches.label(self.settings)
            out["switch_entries"] = [s.as_dict() for s in self.settings]
        return out

    @classmethod
    def from_dict(cls, values: dict[str, Any]) -> Point:
        """The inverse of as_dict (KeyError, TypeError, ValueError if bad)."""
        dp, umf = values.get("d_p"), values.get("umf")
        return cls(
            float(values["N_Bo"]),
            float(values["alphaCoh1"]),
            float(values["uByUmf"]),
            None if dp is None else float(dp),
            None if umf is None else float(umf),
            tuple(
                switches.Setting.from_dict(s) for s in values.get("switch_entries", [])
            ),
        )


def make_points(
    nbo: Sequence[float],
    alpha_coh1: Sequence[float],
    u_ratio: Sequence[float],
    variants: Sequence[tuple[switches.Setting, ...]] = ((),),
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
    points = [
        Point(n, a, u, settings=v)
        for n, a, u, v in itertools.product(nbo, alpha_coh1, u_ratio, variants)
    ]
    seen: dict[str, Point] = {}
    for p in points:
        other = seen.setdefault(p.name, p)
        if other != p:
            raise StudyError(
                f"points {other.as_dict()} and {p.as_dict()} would share the "
                f"name {p.name} (values are named to {VALUE_DIGITS} significant "
                "digits): give values that differ within those digits"
            )
    return list(seen.values()) if len(seen) < len(points) else points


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
            try:
                dst.symlink_to(src.resolve(), target_is_directory=True)
            except FileExistsError:
                # points are prepared in threads: another one linked it
                # between the check and here; a link elsewhere is an error
                if not (dst.is_symlink() and dst.resolve() == src.resolve()):
                    raise
                continue
            linked.append(dst)
    return linked


_SIBLING = re.compile(r"\.\./([A-Za-z0-9_][A-Za-z0-9_.-]*)")


def parameters_path(template: Path, parameters_file: str) -> str:
    """The parameters file relative to the template; an error when it is not
    inside the template (every point gets its own copy, so a file outside
    would be shared by every point and rewritten by each)."""
    given = Path(parameters_file)
    tpl = template.resolve()
    full = given if given.is_absolute() else tpl / given
    try:
        rel = Path(os.path.normpath(full)).relative_to(tpl)
    except ValueError:
        raise StudyError(
            f"--parameters-file {parameters_file}: not inside the template {tpl} "
            "(it is copied into every point's case and changed there only: give "
            "a path relative to the template, e.g. constant/cohesionParameters)"
        ) from None
    if not rel.parts or rel.parts[0] == "..":
        raise StudyError(
            f"--parameters-file {parameters_file}: not a file of the template {tpl}"
        )
    return rel.as_posix()


def _private_copy(case: Path, rel: str) -> Path:
    """``case/rel`` as a regular file of the case: a symbolic link (a copy of
    a template that links its parameters elsewhere) is replaced by a copy of
    its target, so that changing it never writes outside the case."""
    path = case / rel
    root = case.resolve()
    parent = path.parent.resolve()
    if parent != root and root not in parent.parents:
        raise StudyError(
            f"{path}: its directory {parent} is outside the case {root} (a "
            "symbolic link in the template): the study only writes inside the "
            "study directory"
        )
    if path.is_symlink():
        data = path.read_bytes()
        path.unlink()
        path.write_bytes(data)
    return path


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
    any) runs in ``env`` (the OpenFOAM environment it needs).  The point's
    entries are read back: the case runs the parameters its name says.
    """
    rel = parameters_path(template, parameters_file)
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
    params = _private_copy(dst, rel)
    wanted = point.entries(entry_names)
    if point.dp is not None and point.umf is not None:
        wanted[ENTRY_UMF] = point.umf
        set_diameter(_private_copy(dst, PHASE_PROPERTIES), point.dp)
    set_entries(params, wanted)
    check_point_entries(params, point, entry_names, dst)
    for setting in point.settings:
        rel_file = switches.resolve_file(setting, rel)
        try:
            switches.apply(_private_copy(dst, rel_file), setting)
        except switches.SwitchError as err:
            raise StudyError(str(err)) from None
    set_control(dst, start_from="startTime", end=end)


def set_diameter(path: Path, dp: float) -> None:
    """Set the particle diameter of a phaseProperties file (an error when the
    entry is not there: the study only changes entries the case has)."""
    f = FoamFile(path)
    try:
        f[DIAMETER_KEYS]
    except KeyError:
        raise MissingEntryError(
            f"{path} has no entry {'/'.join(DIAMETER_KEYS)} (a constant"
            " particle diameter): --dp needs it"
        ) from None
    with f:
        f[DIAMETER_KEYS] = dp


def check_point_entries(
    params: Path,
    point: Point,
    entry_names: tuple[str, str, str] = DEFAULT_ENTRIES,
    case: Path | None = None,
) -> None:
    """The case's parameters are the point's (its name says what it runs);
    with ``case``, its particle diameter too."""
    back = FoamFile(params)
    wanted: dict[str, float | str] = dict(point.entries(entry_names))
    if point.dp is not None and point.umf is not None:
        wanted[ENTRY_UMF] = point.umf
        if case is not None:
            got = FoamFile(case / PHASE_PROPERTIES).get(DIAMETER_KEYS)
            if not isinstance(got, int | float) or not math.isclose(
                float(got), point.dp, rel_tol=1e-12, abs_tol=0.0
            ):
                raise StudyError(
                    f"{case / PHASE_PROPERTIES}: d is {got!r} after setting it"
                    f" to {point.dp!r} for point {point.name}"
                )
    for key, value in wanted.items():
        got = back.get(key)
        if not isinstance(got, int | float) or not math.isclose(
            float(got), float(value), rel_tol=1e-12, abs_tol=0.0
        ):
            raise StudyError(
                f"{params}: {key} is {got!r} after setting it to {value!r} for "
                f"point {point.name}"
            )


def set_control(case: Path, start_from: str, end: float | None) -> None:
    control: dict[str, float | str] = {"startFrom": start_from}
    if end is not None:
        control["endTime"] = end
    set_entries(case / "system/controlDict", control, may_add=("startFrom",))


# ---------------------------------------------------------------------------
# Manifest

JOURNAL = "study.journal"


def file_mode() -> int:
    """The mode of a new file under the current umask (0666 & ~umask)."""
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


def write_text_atomic(path: Path, text: str, durable: bool = True) -> None:
    """Write a file so that a reader (or a crash) never sees a partial one;
    created with the umask's permissions (mkstemp alone gives 0600)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        os.fchmod(fd, file_mode())
        with os.fdopen(fd, "w", newline="") as f:
            f.write(text)
            f.flush()
            if durable:
                os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def write_json_atomic(path: Path, data: Any) -> None:
    """Write JSON so that a reader (or a crash) never sees a partial file."""
    write_text_atomic(path, json.dumps(data, indent=2, sort_keys=False) + "\n")


def _read_manifest(study_dir: Path) -> dict[str, Any] | None:
    """study.json with the journal replayed over it; None without one."""
    path = study_dir / MANIFEST
    if not path.is_file():
        return None
    try:
        data = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as err:
        raise StudyError(f"{path} is not valid JSON: {err}") from None
    if not isinstance(data, dict):
        raise StudyError(f"{path} is not a study manifest (not a JSON object)")
    points: dict[str, dict[str, Any]] = data.setdefault("points", {})
    journal = study_dir / JOURNAL
    if journal.is_file():
        for line in journal.read_bytes().splitlines():
            try:
                change = json.loads(line)
                name, fields = change["name"], change["fields"]
            except (ValueError, KeyError, TypeError):
                continue  # a line cut by a crash: the disk state tells the rest
            points.setdefault(str(name), {}).update(fields)
    return data


class Manifest:
    """The study state: ``STUDYDIR/study.json`` plus ``study.journal``."""

    def __init__(self, study_dir: Path, settings: dict[str, Any]) -> None:
        self.path = study_dir / MANIFEST
        self.journal = study_dir / JOURNAL
        self.settings = settings
        self.points: dict[str, dict[str, Any]] = {}
        self._journal_fd: int | None = None

    @classmethod
    def load_or_create(cls, study_dir: Path, settings: dict[str, Any]) -> Manifest:
        m = cls(study_dir, settings)
        old = _read_manifest(study_dir)
        if old is not None:
            old_template = old.get("settings", {}).get("template")
            if old_template and old_template != settings.get("template"):
                raise StudyError(
                    f"{study_dir} was set up from template {old_template}, not "
                    f"{settings.get('template')}: use another --study-dir"
                )
            m.points = old.get("points", {})
        return m

    def update(self, name: str, **fields: Any) -> None:
        """Change a point's entry: one line appended to the journal."""
        fields["updated"] = time.strftime("%Y-%m-%dT%H:%M:%S")
        self.points.setdefault(name, {}).update(fields)
        if not self.path.is_file():
            self.save()
            return
        if self._journal_fd is None:
            self._journal_fd = os.open(
                self.journal, os.O_WRONLY | os.O_APPEND | os.O_CREAT, file_mode()
            )
        line = json.dumps({"name": name, "fields": fields}) + "\n"
        os.write(self._journal_fd, line.encode())

    def save(self) -> None:
        """Write study.json in full and empty the journal (compaction)."""
        write_json_atomic(
            self.path, {"version": 2, "settings": self.settings, "points": self.points}
        )
        self.close()
        with contextlib.suppress(FileNotFoundError):
            os.unlink(self.journal)

    def close(self) -> None:
        if self._journal_fd is not None:
            os.close(self._journal_fd)
            self._journal_fd = None


def load_manifest(study_dir: Path) -> dict[str, Any]:
    data = _read_manifest(study_dir)
    if data is None:
        raise StudyError(f"{study_dir} is not a study directory (no {MANIFEST})")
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


def marked_end(case: Path) -> float | None:
    """The end time of the done marker (None: no valid marker)."""
    marker = case / DONE_MARKER
    if not marker.is_file():
        return None
    try:
        value = float(json.loads(marker.read_text()).get("end_time", math.nan))
    except (json.JSONDecodeError, TypeError, ValueError, AttributeError, OSError):
        return None
    return value if math.isfinite(value) else None


def is_done(case: Path, end: float) -> bool:
    """Finished: the marker for this end time, or the case reached it."""
    marked = marked_end(case)
    if marked is not None and marked >= end - 1e-9 * max(1.0, abs(end)):
        return True
    return reached(outputs.latest_time(case), end)


def solver_started(case: Path) -> bool:
    """Whether the case has results beyond its start time (resumable)."""
    latest = outputs.latest_time(case)
    return latest is not None and latest > start_time(case)


#: Where incomplete time directories are moved (OpenFOAM ignores the name)
INCOMPLETE_DIR = "incomplete-times"


def _time_files(directory: Path) -> dict[str, int]:
    """The files of a time directory (relative paths) and their sizes."""
    return {
        p.relative_to(directory).as_posix(): p.stat().st_size
        for p in directory.rglob("*")
        if p.is_file()
    }


def _incomplete_reason(
    files: dict[str, int], previous: dict[str, int] | None
) -> str | None:
    if "uniform/time" not in files:
        return "no uniform/time"
    empty = sorted(f for f, size in files.items() if size == 0)
    if empty:
        return f"empty {', '.join(empty[:3])}"
    if previous is not None:
        missing = sorted(set(previous) - set(files))
        if missing:
            more = f" and {len(missing) - 3} more" if len(missing) > 3 else ""
            return (
                f"{len(missing)} files fewer than the previous time "
                f"(missing {', '.join(missing[:3])}{more})"
            )
    return None


def incomplete_times(case: Path) -> list[tuple[str, str]]:
    """The time directories after the newest complete one, newest first,
    with the reason each is incomplete (a write cut by a kill or a full
    disk).  A written time is complete when it has ``uniform/time`` and
    every file of the previous written time, none of them empty; in a
    decomposed case, when that holds in every processor directory.  The
    start time (the initial conditions) is never judged.
    """
    roots = sorted(
        (p for p in case.glob("processor*") if p.is_dir() and p.name[9:].isdigit()),
        key=lambda p: int(p.name[9:]),
    ) or [case]
    start = start_time(case)
    names: dict[float, str] = {}
    for root in roots:
        for t, d in outputs.time_dirs(root):
            if t > start + 1e-12 * max(1.0, abs(start)):
                names.setdefault(t, d.name)
    times = sorted(names)
    previous: list[dict[str, int] | None] = [None] * len(roots)
    reasons: dict[float, str] = {}
    for t in times:
        why = None
        current: list[dict[str, int]] = []
        for k, root in enumerate(roots):
            files = _time_files(root / names[t]) if (root / names[t]).is_dir() else {}
            current.append(files)
            r = _incomplete_reason(files, previous[k])
            if r is not None and why is None:
                why = r if root == case else f"{root.name}: {r}"
        if why is None:
            previous = list(current)
            reasons.clear()  # a complete time: the earlier ones are history
        else:
            reasons[t] = why
    return [(names[t], reasons[t]) for t in sorted(reasons, reverse=True)]


def set_aside_incomplete_times(case: Path) -> list[str]:
    """Move the incomplete time directories after the newest complete one to
    ``CASE/incomplete-times/`` (never deleted); a message for each."""
    moved = []
    for name, why in incomplete_times(case):
        roots = [p for p in case.glob("processor*") if p.is_dir()] or [case]
        for root in roots:
            src = root / name
            if not src.exists():
                continue
            where = case / INCOMPLETE_DIR
            if root != case:
                where = where / root.name
            where.mkdir(parents=True, exist_ok=True)
            dst = where / name
            k = 1
            while dst.exists():
                dst = where / f"{name}.{k}"
                k += 1
            os.rename(src, dst)
        moved.append(f"incomplete time {name} ({why}) moved to {case / INCOMPLETE_DIR}")
    return moved


def _dereference(value: object, top: dict[str, object]) -> object:
    """A ``$name``, ``$../sub/name`` or ``$sub/name`` macro of a function
    object's entry, looked up from the top of its file (the tutorials keep
    ``averageStart`` in ``cohesiveStatisticsOptions``); anything else as is."""
    if not (isinstance(value, str) and value.startswith("$")):
        return value
    path = value[1:]
    while path.startswith("../"):
        path = path[3:]
    found: object = top
    for key in path.split("/"):
        if not hasattr(found, "get"):
            return None
        found = found.get(key)  # type: ignore[union-attr]
    return found


def averaging_start(case: Path) -> float | None:
    """When the verdict's statistics start sampling: the ``timeStart`` of the
    case's cohesive statistics function objects (``averageStart`` of
    ``system/cohesiveStatistics`` as the tutorials set it); None when the
    case does not say."""
    verdict_objects = {"fluidizationRegime", "shearYieldRatio", "bedStatistics"}
    starts: list[float] = []
    sources = [case / "system/cohesiveStatistics", case / "system/controlDict"]
    for path in sources:
        if not path.is_file():
            continue
        try:
            # plain dicts all the way down (blocks are sub-dictionaries)
            top = FoamFile(path).as_dict()
        except Exception:  # noqa: BLE001 - a dictionary foamlib cannot parse
            continue
        default = top.get("averageStart")
        functions = top.get("functions")
        blocks = dict(top)
        if path.name == "controlDict":
            blocks = dict(functions) if isinstance(functions, dict) else {}
        for name, block in blocks.items():
            if not isinstance(block, dict):
                continue
            kind = block.get("type", name)
            if kind not in verdict_objects and name not in verdict_objects:
                continue
            value = _dereference(block.get("timeStart"), top)
            if isinstance(value, int | float):
                starts.append(float(value))
        if isinstance(default, int | float) and not starts:
            starts.append(float(default))
    return max(starts) if starts else None


def check_study_dir(study_dir: Path, template: Path) -> None:
    """A study directory the tools can run in, and not inside the template."""
    sd = study_dir.resolve()
    tpl = template.resolve()
    if sd == tpl or tpl in sd.parents:
        raise StudyError(
            f"--study-dir {study_dir} is inside the template {tpl}: the template "
            "is copied into the study directory, which would copy itself; "
            "choose a directory outside the template"
        )
    bad = [c for c in str(sd) if c.isspace() or c in "\"'$`\\;#"]
    if bad:
        shown = " ".join(repr(c) for c in sorted(set(bad)))
        raise StudyError(
            f"--study-dir {sd}: the path has {shown}"
            ", which OpenFOAM's dictionaries and run scripts cannot take (blockMesh "
            "and RunFunctions fail): choose a path without spaces or quotes"
        )
    if sd.exists() and not sd.is_dir():
        raise StudyError(f"--study-dir {sd} exists and is not a directory")


# ---------------------------------------------------------------------------
# Reports

CSV_COLUMNS = (
    "name",
    "N_Bo",
    "alphaCoh1",
    "uByUmf",
    "switches",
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
    # the uncertainty of the averages that decide (regime.dat, Theta.dat):
    # batch-means standard errors, the window's largest |drift| (its halves
    # apart in standard errors; > 3: not stationary) and its start
    "F_Rtau_lt_1_stdErr",
    "alphaBed_stdErr",
    "alphaEmulsion_stdErr",
    "meanSolidsSpeed_stdErr",
    "Theta_mean_stdErr",
    "max_abs_drift",
    "window_start",
    "end_time",
    "latest_time",
    "message",
    "warnings",
    # added later (after the columns above, so that their positions stay):
    # the rest of the deciding evidence of regime.dat
    "tensileCellFraction",
    "bandFraction",
    "liftVelocity",
    "channelFraction",
    "massCentreHeight",
)


def point_record(
    point: Point, status: str, message: str, case: Path, result: CaseResult | None
) -> dict[str, Any]:
    record: dict[str, Any] = {"name": point.name, **point.as_dict()}
    record.update(status=status, message=message, case=str(case))
    if result is not None:
        record.update(result.as_dict())
        for name, error in result.standard_errors.items():
            record[f"{name}_stdErr"] = error
        if result.drifts:
            record["max_abs_drift"] = max(abs(z) for z in result.drifts.values())
        record["window_start"] = result.window.get("start")
        if status != "done":
            # evidence of an unfinished run is kept, but is not a verdict
            record["partial_regime"] = record["regime"]
            record["regime"] = "n/a"
    return record


#: Columns written exactly (as in the point names), not to 6 digits
EXACT_COLUMNS = frozenset({"N_Bo", "alphaCoh1", "uByUmf", "end_time", "latest_time"})


def _csv_value(value: Any, exact: bool = False) -> Any:
    if value is None:
        return ""
    if isinstance(value, float) and exact:
        return format_value(value)
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list):
        return "; ".join(str(v) for v in value)
    return value


def write_reports(
    study_dir: Path, records: list[dict[str, Any]], settings: dict[str, Any]
) -> None:
    write_json_atomic(
        study_dir / "regime-map.json", {"settings": settings, "points": records}
    )
    out = io.StringIO(newline="")
    writer = csv.DictWriter(out, fieldnames=CSV_COLUMNS, extrasaction="ignore")
    writer.writeheader()
    for rec in records:
        writer.writerow(
            {k: _csv_value(rec.get(k), k in EXACT_COLUMNS) for k in CSV_COLUMNS}
        )
    write_text_atomic(study_dir / "regime-map.csv", out.getvalue())


def read_report(study_dir: Path) -> list[dict[str, Any]]:
    """The point records of ``STUDYDIR/regime-map.json`` (write_reports);
    StudyError naming the file when it is missing or not a report."""
    path = study_dir / "regime-map.json"
    if not path.is_file():
        raise StudyError(
            f"{path} does not exist: run "
            f"'cohesivefoam regime-map --study-dir {study_dir}' first"
        )
    try:
        data = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as err:
        raise StudyError(f"{path} is not valid JSON: {err}") from None
    points = data.get("points") if isinstance(data, dict) else None
    if not isinstance(points, list):
        raise StudyError(f"{path} has no list of points")
    return [p for p in points if isinstance(p, dict)]


def iter_point_dirs(study_dir: Path) -> Iterator[Path]:
    data = load_manifest(study_dir)
    for name in data.get("points", {}):
        yield study_dir / name
