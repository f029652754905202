"""Readers of the cohesiveFoam function-object outputs and of solver logs.

The formats are those of docs/CONVENTIONS.md: files under
``postProcessing/<name>/<startTime>/``, whitespace-separated columns, one
header line starting with ``#`` that names the columns.  A case that was
restarted has one ``<startTime>`` directory per run segment; time series are
merged over the segments (a later segment supersedes the rows of an earlier
one from its start time on), distributions (CDFs, profiles) are read from the
latest segment.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]

#: Conventional function-object directory of each output file.
FUNCTION_OBJECT_OF: dict[str, str] = {
    "F.dat": "shearYieldRatio",
    "RtauCDF.dat": "shearYieldRatio",
    "variance.dat": "solidsVelocityVariance",
    "Theta.dat": "granularTemperatureAverage",
    "bedStatistics.dat": "bedStatistics",
    "alphaProfile.dat": "bedStatistics",
    "alphaCDF.dat": "bedStatistics",
    "regime.dat": "fluidizationRegime",
}

_TIME_LINE = re.compile(r"^Time = (\S+)\s*$", re.MULTILINE)
_EXECUTION_TIME = re.compile(
    r"^ExecutionTime = (\S+) s\s+ClockTime = (\S+) s", re.MULTILINE
)


class OutputFormatError(ValueError):
    """A function-object output file does not have the documented format."""


@dataclass
class Table:
    """Columns of one (or several merged) output files."""

    columns: list[str]
    rows: list[list[str]]
    sources: list[Path] = field(default_factory=list)
    #: rows that were skipped as corrupt: (file, line number)
    corrupt: list[tuple[Path, int]] = field(default_factory=list)
    #: notes on how the segments of a restarted run were joined
    notes: list[str] = field(default_factory=list)
    #: rows of each source, in order (merged series)
    lengths: list[int] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.rows)

    def index(self, name: str) -> int:
        try:
            return self.columns.index(name)
        except ValueError:
            where = ", ".join(str(s) for s in self.sources)
            raise OutputFormatError(
                f"no column {name!r} in {where} (columns: {' '.join(self.columns)})"
            ) from None

    def column(self, name: str) -> FloatArray:
        i = self.index(name)
        return np.array([float(r[i]) for r in self.rows], dtype=np.float64)

    def text_column(self, name: str) -> list[str]:
        i = self.index(name)
        return [r[i] for r in self.rows]

    def last(self) -> dict[str, str]:
        if not self.rows:
            raise OutputFormatError(f"{self.sources} has no data rows")
        return dict(zip(self.columns, self.rows[-1], strict=True))

    def until(self, end: float | None) -> Table:
        """The rows with time <= end (all when None)."""
        if end is None:
            return self
        tol = 1e-9 * max(1.0, abs(end))
        rows: list[list[str]] = []
        lengths: list[int] = []
        k = 0
        for n in self.lengths or [len(self.rows)]:
            kept = [r for r in self.rows[k : k + n] if float(r[0]) <= end + tol]
            k += n
            rows += kept
            lengths.append(len(kept))
        lengths = lengths if self.lengths else []
        return Table(
            self.columns, rows, self.sources, self.corrupt, self.notes, lengths
        )

    def corrupt_summary(self) -> str | None:
        """``N corrupt rows skipped in FILE (lines ...)``, or None."""
        if not self.corrupt:
            return None
        by_file: dict[Path, list[int]] = {}
        for path, line in self.corrupt:
            by_file.setdefault(path, []).append(line)
        parts = []
        for path, lines in by_file.items():
            shown = ", ".join(str(n) for n in lines[:5])
            more = ", ..." if len(lines) > 5 else ""
            parts.append(
                f"{len(lines)} corrupt row{'s' if len(lines) > 1 else ''} skipped "
                f"in {path} (line{'s' if len(lines) > 1 else ''} {shown}{more})"
            )
        return "; ".join(parts)


#: Columns of the output files that hold words, not numbers
TEXT_COLUMNS = frozenset({"regime"})


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _valid_row(values: list[str], columns: list[str]) -> bool:
    if len(values) != len(columns):
        return False
    return all(
        col in TEXT_COLUMNS or _is_number(v)
        for v, col in zip(values, columns, strict=True)
    )


def read_table(path: Path) -> Table:
    """Read one output file.  A cut last row (the file being written, no
    newline yet) is skipped; any other row that does not match the header
    (column count, numbers) is skipped and counted in ``Table.corrupt``."""
    data = path.read_bytes()
    if b"\0" in data:
        raise OutputFormatError(f"{path}: binary data, not a text table")
    try:
        text = data.decode()
    except UnicodeDecodeError as err:
        raise OutputFormatError(f"{path}: not a text table ({err.reason})") from None
    columns: list[str] | None = None
    rows: list[list[str]] = []
    corrupt: list[tuple[Path, int]] = []
    lines = text.splitlines()
    cut = bool(text) and not text.endswith("\n")
    for number, line in enumerate(lines, start=1):
        stripped = line.strip()
        if not stripped:
            continue
        if stripped.startswith("#"):
            if not rows:
                columns = stripped.lstrip("#").split()
            continue
        if columns is None:
            raise OutputFormatError(f"{path}: data before the '#' header line")
        values = stripped.split()
        if not _valid_row(values, columns):
            if not (cut and number == len(lines)):
                corrupt.append((path, number))
            continue
        rows.append(values)
    if columns is None:
        raise OutputFormatError(f"{path}: no '#' header line naming the columns")
    return Table(columns=columns, rows=rows, sources=[path], corrupt=corrupt)


def _start_time_dirs(directory: Path) -> list[tuple[float, Path]]:
    found: list[tuple[float, Path]] = []
    if not directory.is_dir():
        return found
    for p in directory.iterdir():
        # finite only: a directory named 'nan' or 'inf' is no time
        if p.is_dir() and _is_number(p.name) and math.isfinite(float(p.name)):
            found.append((float(p.name), p))
    return sorted(found)


def output_files(case: Path, filename: str) -> list[tuple[float, Path]]:
    """Every ``postProcessing/<fo>/<startTime>/<filename>``, by start time.

    The conventional function-object directory is used when it has the file,
    otherwise any function-object directory that has it (a case may name its
    function objects differently).
    """
    post = case / "postProcessing"
    preferred = FUNCTION_OBJECT_OF.get(filename)
    candidates: list[Path] = []
    if preferred is not None:
        candidates.append(post / preferred)
    if post.is_dir():
        candidates += sorted(p for p in post.iterdir() if p.name != preferred)
    for directory in candidates:
        files = [
            (t, d / filename)
            for t, d in _start_time_dirs(directory)
            if (d / filename).is_file()
        ]
        if files:
            return files
    return []


def expected_location(case: Path, filename: str) -> str:
    fo = FUNCTION_OBJECT_OF.get(filename, "*")
    return str(case / "postProcessing" / fo / "<startTime>" / filename)


def read_series(case: Path, filename: str) -> Table | None:
    """A time series merged over the run segments; None when there is none.

    A segment started at t_k (a restart from the time directory t_k)
    supersedes the rows of the earlier segments after t_k.
    """
    files = output_files(case, filename)
    if not files:
        return None
    merged: Table | None = None
    for k, (_start, path) in enumerate(files):
        table = read_table(path)
        next_start = files[k + 1][0] if k + 1 < len(files) else math.inf
        rows = [r for r in table.rows if float(r[0]) <= next_start]
        if merged is None:
            merged = Table(columns=table.columns, rows=[], sources=[])
        elif table.columns != merged.columns:
            raise OutputFormatError(
                f"{path}: columns {table.columns} differ from {merged.sources[0]}"
            )
        merged.rows += rows
        merged.sources.append(path)
        merged.lengths.append(len(rows))
        merged.corrupt += table.corrupt
    return merged


def rebase_cumulative(table: Table, value: str, count: str) -> Table:
    """Join the segments of a running (cumulative) series, such as F.dat's
    ``F_Rtau_lt_1`` over ``nSamples``, into one series over the whole run.

    A restarted run continues the running values when the function object's
    state was restored (its first count is the last count before it plus
    one): nothing to do.  When the state was lost or stale (the count
    starts again lower), each row of that segment is rebased onto the
    earlier segments: N = N_before + (n - n_0), V = (V_before N_before +
    v n - v_0 n_0) / N, with (v_0, n_0) the restored state (nothing, or the
    earlier row with that count).  ``Table.notes`` says which segments were
    rebased.
    """
    if len(table.sources) < 2 or not table.rows:
        return table
    iv, ic = table.index(value), table.index(count)
    out: list[list[str]] = []
    notes = list(table.notes)
    k = 0
    rows = table.rows
    lengths = table.lengths or [len(rows)]
    for seg, path in enumerate(table.sources):
        start = float(path.parent.name)
        seg_rows = rows[k : k + lengths[seg]] if seg < len(lengths) else []
        k += len(seg_rows)
        if seg == 0 or not seg_rows:
            out += seg_rows
            continue
        before = [r for r in out if float(r[0]) <= start + 1e-12]
        n_before = float(before[-1][ic]) if before else 0.0
        v_before = float(before[-1][iv]) if before else 0.0
        out = before  # rows after the restart time are superseded
        n0 = float(seg_rows[0][ic]) - 1.0
        if abs(n0 - n_before) < 0.5:
            out += seg_rows
            continue
        v0 = 0.0
        if n0 > 0.5:
            match = [r for r in out if abs(float(r[ic]) - n0) < 0.5]
            if not match:
                raise OutputFormatError(
                    f"{path}: its run restarted with {n0:g} samples, which no "
                    "earlier row has: the segments cannot be joined"
                )
            v0 = float(match[-1][iv])
        notes.append(
            f"{path} restarted its statistics at t = {start:g} with {n0:g} "
            f"samples instead of {n_before:g}: rebased onto the earlier segments"
        )
        for r in seg_rows:
            n, v = float(r[ic]), float(r[iv])
            total = n_before + (n - n0)
            new = list(r)
            new[ic] = f"{total:.17g}"
            new[iv] = (
                f"{(v_before * n_before + v * n - v0 * n0) / total:.17g}"
                if total > 0
                else r[iv]
            )
            out.append(new)
    out += rows[k:]
    return Table(table.columns, out, table.sources, table.corrupt, notes, [])


def read_latest(case: Path, filename: str) -> Table | None:
    """The file of the latest run segment (distributions); None when absent."""
    files = output_files(case, filename)
    if not files:
        return None
    return read_table(files[-1][1])


def time_dirs(directory: Path) -> list[tuple[float, Path]]:
    """Numeric subdirectories (times) of a directory, by time."""
    return _start_time_dirs(directory)


def time_directories(directory: Path) -> list[float]:
    """Numeric time directories of a case (or processor) directory."""
    return [t for t, _ in _start_time_dirs(directory)]


def latest_time(case: Path) -> float | None:
    """Latest written time of a case, serial or decomposed."""
    times = time_directories(case)
    processor0 = case / "processor0"
    if processor0.is_dir():
        times += time_directories(processor0)
    return max(times) if times else None


def solver_logs(case: Path, application: str | None) -> list[Path]:
    """Logs of the solver runs (first run, then resumed ones), oldest first."""
    if application:
        logs = [case / f"log.{application}"]
        logs += sorted(
            case.glob(f"log.{application}.resume-*"),
            key=lambda p: (
                int(p.name.rsplit("-", 1)[1])
                if p.name.rsplit("-", 1)[1].isdigit()
                else 0
            ),
        )
        return [p for p in logs if p.is_file()]
    return sorted(
        (p for p in case.glob("log.*") if p.is_file()), key=lambda p: p.stat().st_mtime
    )


def _tail(path: Path, nbytes: int = 16384) -> str:
    with path.open("rb") as f:
        f.seek(0, 2)
        size = f.tell()
        f.seek(max(0, size - nbytes))
        return f.read().decode(errors="replace")


def log_simulated_time(log: Path) -> float | None:
    """The last ``Time = ...`` of a solver log (read from its tail)."""
    if not log.is_file():
        return None
    matches = _TIME_LINE.findall(_tail(log))
    for text in reversed(matches):
        if _is_number(text):
            return float(text)
    return None


def log_last_step(log: Path) -> tuple[float, float] | None:
    """The last ``Time = t`` of a log and the step that led to it."""
    if not log.is_file():
        return None
    times = [float(t) for t in _TIME_LINE.findall(_tail(log)) if _is_number(t)]
    if not times:
        return None
    return times[-1], (times[-1] - times[-2]) if len(times) > 1 else 0.0


def log_ended(log: Path) -> bool:
    """Whether a solver log ends with OpenFOAM's final ``End`` line."""
    if not log.is_file():
        return False
    lines = [ln.strip() for ln in _tail(log, 4096).splitlines() if ln.strip()]
    return bool(lines) and lines[-1] == "End"


def log_execution_time(log: Path) -> float | None:
    """The last ``ExecutionTime`` of a solver log, in seconds."""
    if not log.is_file():
        return None
    matches = _EXECUTION_TIME.findall(_tail(log, 65536))
    return float(matches[-1][0]) if matches else None


def log_fatal_error(logs: Iterable[Path]) -> tuple[Path, str] | None:
    """The log with an OpenFOAM fatal error, and the error's first lines."""
    for log in logs:
        if not log.is_file():
            continue
        lines = _tail(log, 65536).splitlines()
        for i, line in enumerate(lines):
            if "FOAM FATAL" in line:
                detail = [s.strip() for s in lines[i + 1 : i + 8] if s.strip()]
                text = " ".join(detail[:4])
                return log, f"{line.strip()} {text}".strip()
    return None
