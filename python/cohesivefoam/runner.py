"""Running a study: concurrency, resume, progress display, Slurm.

Every command is an argument list run with asyncio's subprocess support (no
shell), in its own process group with its output in a log file of the case:

- a new point runs the case's own ``Allrun`` (``log.Allrun``), or, without
  one, its application (``decomposePar`` + ``mpirun -np N app -parallel``
  for ``--ranks N``);
- a point with results beyond its start time is continued from its latest
  time (``startFrom latestTime``) with its application
  (``log.<app>.resume-<k>``), in parallel when it is decomposed.

A point is done when the run ended with exit code 0 at its end time (the
``.cohesivefoam-done`` marker is then written); otherwise it is failed, its
logs are kept and the manifest says why.  On Ctrl-C (or SIGTERM) every
running process group is terminated, the running points are marked
``interrupted`` and the manifest is saved: rerunning the same command
continues them.

Integrity (:mod:`cohesivefoam.procs`): one tool per study (a lock with the
owner's PID and start time); the session of every command is recorded, so
that a rerun after the tool was killed ends the solvers it left (and marks
their points interrupted) instead of starting a second solver in the same
case.  A resumed point restarts from its newest *complete* time directory;
incomplete ones (a write cut by a kill or a full disk) are moved to
``CASE/incomplete-times/``, never deleted.  ``regime-map.csv`` covers every
point of the study, each over its own window (a point that ran past the
requested end time is cut there).

Cores: points run concurrently, or each on several MPI ranks (METIS), as
:func:`choose_layout` decides from the points, the cores and the mesh; the
choice is printed, ``--ranks-per-point N`` overrides it.

Why not foamlib's runners (checked against foamlib 1.7, whose cases, files
and cloning the study does use): ``AsyncFoamCase.run()`` starts a case by
its own rules (an ``Allrun``, else blockMesh, ``0.orig``, decomposePar and
the application) with a CPU semaphore per process, and
``AsyncSlurmFoamCase`` wraps the same commands in ``salloc``/``srun`` (or
runs them locally with ``fallback``).  A study needs what they do not
keep: the process group and start time of every command it starts, so
that a rerun after the tool itself was killed can end the solvers it left
(:mod:`cohesivefoam.procs`) instead of starting a second solver in the
same case; a resume from the newest *complete* time with the incomplete
ones set aside and a new log per resume (``log.<app>.resume-<k>``); the
ranks per point chosen from the mesh, not only from the CPUs; and batch
jobs submitted with ``sbatch`` that outlive the tool, with a clear error
instead of a local fallback when Slurm is absent.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
import os
import shlex
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

from cohesivefoam import outputs, procs, repository_root, study, switches
from cohesivefoam.analysis import analyse_case
from cohesivefoam.regimes import Thresholds
from cohesivefoam.study import Manifest, Point, StudyError

REPO = repository_root()


@dataclass
class SlurmOptions:
    partition: str | None = None
    time: str | None = None
    extra: list[str] = field(default_factory=list)


@dataclass
class StudySettings:
    template: Path
    study_dir: Path
    points: list[Point]
    end_time: float | None = None
    average_from: float | None = None
    parameters_file: str = study.PARAMETERS_FILE
    entry_names: tuple[str, str, str] = study.DEFAULT_ENTRIES
    thresholds: Thresholds = field(default_factory=Thresholds)

    def as_dict(self) -> dict[str, Any]:
        return {
            "template": str(self.template.resolve()),
            "end_time": self.end_time,
            "average_from": self.average_from,
            "parameters_file": self.parameters_file,
            "entry_names": list(self.entry_names),
            "N_Bo": sorted({p.nbo for p in self.points}),
            "alphaCoh1": sorted({p.alpha_coh1 for p in self.points}),
            "uByUmf": sorted({p.u_ratio for p in self.points}),
            "switches": sorted(
                {switches.label(p.settings) for p in self.points} - {""}
            ),
            "thresholds": self.thresholds.as_dict(),
        }


@dataclass
class RunOptions:
    max_parallel: int | None = None
    ranks: int | None = None  # per point; None: choose_layout decides
    cores: int | None = None  # None: the cores this process may use
    retry_failed: bool = False
    progress: str = "auto"  # auto | live | plain
    slurm: SlurmOptions | None = None
    env: dict[str, str] | None = None


@dataclass
class StudyOutcome:
    records: list[dict[str, Any]]
    counts: dict[str, int]
    interrupted: bool = False


# ---------------------------------------------------------------------------
# Points at once, or ranks per point

#: Fewest cells per MPI rank worth a rank: below it the halo exchange eats
#: the gain.  `bench/run --only scaling` (ninth session, 2 METIS ranks, 20
#: steps with start-up): the 18 445-cell 2D bed at 4 d_p, 9 222 cells per
#: rank, ran 1.55 times faster than serial (efficiency 0.77), the 92 225-cell
#: pseudo-2D bed 1.93 times (0.96).  So a point whose ranks would have at
#: least 9 000 cells gets them when its cores would otherwise idle.  Project
#: choice (10 000 before, which kept the 4 d_p 2D bed on one rank).
MIN_CELLS_PER_RANK = 9_000


@dataclass(frozen=True)
class Layout:
    concurrent: int  # points run at once
    ranks: int  # MPI ranks per point
    reason: str

    def describe(self) -> str:
        ranks = "1 rank" if self.ranks == 1 else f"{self.ranks} MPI ranks (METIS)"
        return (
            f"parallel layout: {self.concurrent} point"
            f"{'s' if self.concurrent != 1 else ''} at once, {ranks} per point "
            f"({self.reason})"
        )


def choose_layout(
    points: int,
    cores: int,
    cells: int | None = None,
    ranks_per_point: int | None = None,
    can_decompose: bool = True,
    max_parallel: int | None = None,
    min_cells_per_rank: int = MIN_CELLS_PER_RANK,
) -> Layout:
    """Run points concurrently or each point on several ranks.

    With P points (at most ``max_parallel`` at once) and C cores:

    - P >= C: one rank per point, C points at once (independent points
      scale perfectly, a decomposed one does not);
    - P < C: every point at once, each on floor(C / P) ranks, but no more
      ranks than cells / ``min_cells_per_rank`` (at least 1): a small mesh
      gains nothing from more ranks, the spare cores stay free;
    - a template that cannot run decomposed (its Allrun ignores ``-np``, or
      no Allrun and no ``system/decomposeParDict``): one rank per point;
    - ``ranks_per_point`` N (1 <= N <= C) overrides: floor(C / N) points at
      once.
    """
    if points < 1 or cores < 1:
        raise StudyError(f"need points >= 1 and cores >= 1, got {points}, {cores}")
    wanted = min(points, max_parallel) if max_parallel else points
    if ranks_per_point is not None:
        if not 1 <= ranks_per_point <= cores:
            raise StudyError(
                f"--ranks-per-point {ranks_per_point}: valid is 1 to the cores "
                f"given ({cores})"
            )
        if ranks_per_point > 1 and not can_decompose:
            raise StudyError(
                f"--ranks-per-point {ranks_per_point}: the template cannot run "
                "a point decomposed (its Allrun ignores -np, or it has no "
                "system/decomposeParDict): use --ranks-per-point 1"
            )
        n = max(1, min(wanted, cores // ranks_per_point))
        return Layout(n, ranks_per_point, f"--ranks-per-point {ranks_per_point}")
    some = f"{wanted} point{'s' if wanted > 1 else ''}"
    if wanted >= cores:
        return Layout(cores, 1, f"{some} >= {cores} cores: points run concurrently")
    if not can_decompose:
        return Layout(
            wanted,
            1,
            f"{some} < {cores} cores, but the template runs serially "
            "(its Allrun ignores -np, or no system/decomposeParDict)",
        )
    ranks = cores // wanted
    reason = f"{some} < {cores} cores"
    if cells is not None:
        cap = max(1, cells // min_cells_per_rank)
        if cap < ranks:
            ranks = cap
            reason += (
                f"; {cells} cells allow {cap} rank{'s' if cap > 1 else ''} at "
                f">= {min_cells_per_rank} cells per rank"
            )
    else:
        reason += "; mesh size unknown, not capped"
    return Layout(wanted, ranks, reason)


def can_decompose(case: Path) -> bool:
    """Whether the runner can run the case on several ranks: an Allrun that
    takes ``-np`` and runs in parallel, or no Allrun and a decomposeParDict."""
    allrun = case / "Allrun"
    if allrun.is_file():
        text = allrun.read_text(errors="replace")
        return "parseRunOptions" in text and ("nProcs" in text or "-parallel" in text)
    return (case / "system/decomposeParDict").is_file()


def estimate_cells(
    template: Path, resolution: str | None = None, geometry: str | None = None
) -> int | None:
    """The template's cell count: its mesh (constant/polyMesh/owner), else
    nx * ny * nz of its ``system/meshParameters`` resolution (the
    cohesiveFluidisedBed tutorials), or of ``resolution`` and ``geometry``
    (a point's switches; the template's mesh does not count then); None
    when it cannot tell."""
    owner = template / "constant/polyMesh/owner"
    if owner.is_file() and resolution is None and geometry is None:
        with owner.open("rb") as f:
            head = f.read(2048).decode(errors="replace")
        for word in head.split():
            if word.strip('"').startswith("nCells:"):
                with contextlib.suppress(ValueError):
                    return int(word.strip('"').split(":", 1)[1])
    meshp = template / "system/meshParameters"
    if meshp.is_file():
        try:
            return switches.mesh_size(meshp, resolution, geometry)
        except Exception:  # noqa: BLE001 - a dictionary foamlib cannot parse
            return None
    return None


def study_cells(template: Path, points: Sequence[Point]) -> int | None:
    """The largest point's cell count (estimate_cells, with each point's
    ``resolution`` and ``geometry`` switches)."""

    def switched(point: Point, name: str) -> str | None:
        return next((str(x.value) for x in point.settings if x.name == name), None)

    meshes = {(switched(p, "resolution"), switched(p, "geometry")) for p in points} or {
        (None, None)
    }
    counts = [estimate_cells(template, r, g) for r, g in meshes]
    known = [c for c in counts if c is not None]
    return max(known) if known else None


def available_cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


# ---------------------------------------------------------------------------
# Environment and commands


def foam_environment(base: dict[str, str] | None = None) -> dict[str, str]:
    """The environment for the runs: the caller's, with etc/bashrc sourced
    when no OpenFOAM environment is set up yet."""
    env = dict(os.environ if base is None else base)
    bashrc = REPO / "etc/bashrc"
    if "WM_PROJECT_DIR" in env or not bashrc.is_file():
        return env
    proc = subprocess.run(
        ["bash", "-c", 'source "$1" >/dev/null 2>&1; env -0', "bash", str(bashrc)],
        env=env,
        capture_output=True,
        check=False,
    )
    if proc.returncode != 0:
        return env
    items = proc.stdout.decode(errors="replace").split("\0")
    return dict(item.split("=", 1) for item in items if "=" in item)


Command = tuple[list[str], str]  # argv, log file name


def fresh_commands(case: Path, app: str, ranks: int) -> list[Command]:
    allrun = case / "Allrun"
    if allrun.is_file():
        argv = ["./Allrun"] if os.access(allrun, os.X_OK) else ["bash", "./Allrun"]
        if "parseRunOptions" in allrun.read_text(errors="replace"):
            # the cohesiveFluidisedBed tutorials' options: ranks of parallel
            # variants (default: every core), ignored by serial ones
            argv += ["-np", str(ranks)]
        return [(argv, "log.Allrun")]
    if ranks > 1:
        return [
            (["decomposePar", "-force"], "log.decomposePar"),
            (["mpirun", "-np", str(ranks), app, "-parallel"], f"log.{app}"),
        ]
    return [([app], f"log.{app}")]


def processor_count(case: Path) -> int:
    return sum(
        1
        for p in case.glob("processor*")
        if p.is_dir() and p.name[len("processor") :].isdigit()
    )


def resume_commands(case: Path, app: str) -> list[Command]:
    k = 1 + sum(1 for _ in case.glob(f"log.{app}.resume-*"))
    log = f"log.{app}.resume-{k}"
    nproc = processor_count(case)
    if nproc > 1:
        return [(["mpirun", "-np", str(nproc), app, "-parallel"], log)]
    return [([app], log)]


def set_subdomains(case: Path, ranks: int) -> None:
    """Make the case's decomposition match ``--ranks``."""
    dict_path = case / "system/decomposeParDict"
    if not dict_path.is_file():
        raise StudyError(f"--ranks {ranks} needs {dict_path}")
    entries: dict[str, float | str] = {"numberOfSubdomains": ranks}
    method = study.FoamFile(dict_path).get("method")
    if method in ("simple", "hierarchical", "manual"):
        entries["method"] = "metis"  # their coefficients fix the count
    study.set_entries(dict_path, entries)


def slurm_script(commands: Sequence[Command], case: Path) -> str:
    lines = ["#!/bin/bash", "set -e", f"cd {shlex.quote(str(case))}"]
    for argv, log in commands:
        lines.append(f"{shlex.join(argv)} > {shlex.quote(log)} 2>&1")
    return "\n".join(lines) + "\n"


def sbatch_argv(
    name: str, case: Path, script: Path, ranks: int, opts: SlurmOptions
) -> list[str]:
    argv = [
        "sbatch",
        "--parsable",
        "--wait",
        f"--job-name={name}",
        f"--ntasks={ranks}",
        f"--chdir={case}",
        f"--output={case / 'log.slurm-%j'}",
    ]
    if opts.partition:
        argv.append(f"--partition={opts.partition}")
    if opts.time:
        argv.append(f"--time={opts.time}")
    return [*argv, *opts.extra, str(script)]


# ---------------------------------------------------------------------------
# Progress display


class Progress:
    """Plain progress: one line per event (for logs and pipes)."""

    def __init__(self, total: int, stream: TextIO | None = None) -> None:
        self.stream = stream if stream is not None else sys.stdout
        self.total = total
        self.counts = {s: 0 for s in study.STATUSES}
        self.running: dict[str, Path] = {}

    def summary(self) -> str:
        c = self.counts
        return (
            f"done {c['done']}/{self.total}, running {len(self.running)}, "
            f"failed {c['failed']}"
        )

    def event(self, name: str, what: str, message: str = "") -> None:
        line = f"{name}: {what}" + (f" ({message})" if message else "")
        self.write_line(f"[{self.summary()}] {line}")

    def write_line(self, line: str) -> None:
        print(line, file=self.stream, flush=True)

    def started(self, name: str, case: Path, how: str) -> None:
        self.running[name] = case
        self.event(name, how)

    def finished(self, name: str, status: str, message: str = "") -> None:
        self.running.pop(name, None)
        self.counts[status] = self.counts.get(status, 0) + 1
        self.event(name, status, message)

    async def run_display(self) -> None:
        return None

    def close(self) -> None:
        return None


def current_time(case: Path) -> float | None:
    logs = [p for p in case.glob("log.*") if p.is_file()]
    for log in sorted(logs, key=lambda p: p.stat().st_mtime, reverse=True):
        t = outputs.log_simulated_time(log)
        if t is not None:
            return t
    return None


class LiveProgress(Progress):
    """A block redrawn in place on a terminal: counts and each running
    point's simulated time (from its newest log)."""

    def __init__(
        self,
        total: int,
        end_times: dict[str, float],
        stream: TextIO | None = None,
        interval: float = 0.5,
    ) -> None:
        super().__init__(total, stream)
        self.end_times = end_times
        self.interval = interval
        self.drawn = 0
        self.t0 = time.monotonic()

    def block(self) -> list[str]:
        elapsed = time.monotonic() - self.t0
        lines = [f"regime map: {self.summary()}  [{elapsed:.0f} s]"]
        for name, case in sorted(self.running.items()):
            t = current_time(case)
            end = self.end_times.get(name)
            shown = "starting" if t is None else f"t = {t:g}"
            if t is not None and end:
                shown += f" / {end:g} ({100 * t / end:.0f} %)"
            lines.append(f"  {name}: {shown}")
        return lines

    def _erase(self) -> None:
        if self.drawn:
            self.stream.write(f"\x1b[{self.drawn}F\x1b[J")
            self.drawn = 0

    def redraw(self) -> None:
        self._erase()
        lines = self.block()
        self.stream.write("\n".join(lines) + "\n")
        self.stream.flush()
        self.drawn = len(lines)

    def write_line(self, line: str) -> None:
        self._erase()
        self.stream.write(line + "\n")
        self.redraw()

    async def run_display(self) -> None:
        while True:
            self.redraw()
            await asyncio.sleep(self.interval)

    def close(self) -> None:
        self.redraw()


# ---------------------------------------------------------------------------
# The study


class StudyRunner:
    def __init__(self, settings: StudySettings, options: RunOptions) -> None:
        # absolute paths: job scripts and messages must not depend on the cwd
        settings.template = settings.template.resolve()
        settings.study_dir = settings.study_dir.absolute()
        self.s = settings
        self.o = options
        self.env = options.env if options.env is not None else foam_environment()
        # read again under the lock (run): another tool may have changed it
        self.manifest = Manifest(settings.study_dir, settings.as_dict())
        self.end_times: dict[str, float] = {}
        self.layout = Layout(1, options.ranks or 1, "not chosen yet")
        self.lock = procs.StudyLock(settings.study_dir)

    @property
    def ranks(self) -> int:
        return self.layout.ranks

    # -- checks before anything is written ----------------------------------
    def validate(self) -> None:
        s = self.s
        study.check_template(s.template, s.parameters_file, s.entry_names)
        s.parameters_file = study.parameters_path(s.template, s.parameters_file)
        study.check_study_dir(s.study_dir, s.template)
        start = study.start_time(s.template)
        end = s.end_time if s.end_time is not None else study.end_time(s.template)
        what = (
            "--end-time"
            if s.end_time is not None
            else (f"endTime of {s.template}/system/controlDict")
        )
        if not math.isfinite(end) or end <= start:
            raise StudyError(
                f"{what} {end:g}: valid is a finite time after the template's "
                f"startTime {start:g}"
            )
        sampled = study.averaging_start(s.template)
        if sampled is not None and end <= sampled:
            raise StudyError(
                f"{what} {end:g}: valid is after the template's averaging start "
                f"{sampled:g} (timeStart of its statistics, "
                f"{s.template}/system/cohesiveStatistics): the verdict needs samples"
            )
        if s.average_from is not None and not (
            math.isfinite(s.average_from) and 0 <= s.average_from < end
        ):
            raise StudyError(
                f"--average-from {s.average_from:g}: valid is 0 <= T < the end "
                f"time {end:g}"
            )
        if self.o.slurm is not None and shutil.which("sbatch") is None:
            raise StudyError(
                "--slurm: no 'sbatch' on PATH (is this a Slurm login node?); "
                "run without --slurm to run the points on this machine"
            )
        cores = self.o.cores if self.o.cores is not None else available_cores()
        if cores < 1:
            raise StudyError(f"--cores {cores}: valid is >= 1")
        if self.o.slurm is not None:
            r = self.o.ranks or 1
            self.layout = Layout(
                len(s.points), r, f"--slurm: every point submitted, {r} rank(s) each"
            )
        else:
            self.layout = choose_layout(
                len(s.points),
                cores,
                study_cells(s.template, s.points),
                self.o.ranks,
                can_decompose(s.template),
                self.o.max_parallel,
            )
        self.env["COHESIVEFOAM_RANKS"] = str(self.layout.ranks)

    # -- planning -----------------------------------------------------------
    def required_end(self, case: Path) -> float:
        return self.s.end_time if self.s.end_time is not None else study.end_time(case)

    def plan(self, point: Point, progress: Progress | None = None) -> str:
        """fresh | resume | done | failed (kept)"""
        case = self.s.study_dir / point.name
        entry = self.manifest.points.get(point.name, {})
        if not (case / "system/controlDict").is_file():
            return "fresh"
        end = self.required_end(case)
        self.end_times[point.name] = end
        marked = study.marked_end(case)
        if marked is None or not study.reached(marked, end):
            # a cut write must not pass for the end time, nor be restarted
            for message in study.set_aside_incomplete_times(case):
                if progress is not None:
                    progress.event(point.name, message)
        if study.is_done(case, end):
            return "done"
        if entry.get("status") == "failed" and not self.o.retry_failed:
            return "failed"
        return "resume" if study.solver_started(case) else "fresh"

    def end_orphans(self, progress: Progress) -> None:
        """End the solvers a killed tool left running; fix their status."""
        for name, entry in self.manifest.points.items():
            session, started = entry.get("session"), entry.get("session_start")
            if entry.get("status") != "running" and session is None:
                continue
            case = self.s.study_dir / name
            left: list[int] = []
            if isinstance(session, int) and isinstance(started, int):
                left = procs.orphans(session, started, case)
            if left:
                progress.event(
                    name,
                    "ending the processes a killed cohesivefoam left running: PID "
                    + ", ".join(str(p) for p in left),
                )
                self._cancel_slurm_job(case)
                alive = procs.end_processes(left)
                if alive:
                    raise StudyError(
                        f"{case}: processes {', '.join(map(str, alive))} of an "
                        "earlier cohesivefoam still run and do not stop: end them "
                        "(kill -9) before rerunning"
                    )
            if entry.get("status") == "running":
                latest = outputs.latest_time(case)
                self.manifest.update(
                    name,
                    status="interrupted",
                    message=f"the earlier cohesivefoam was killed at t = {latest}; "
                    "rerun to continue",
                    session=None,
                )
            else:
                self.manifest.update(name, session=None)

    @staticmethod
    def _cancel_slurm_job(case: Path) -> None:
        """The job of an orphaned ``sbatch --wait``: ending sbatch does not
        end its job, which would run beside the rerun's."""
        log = case / "log.sbatch"
        if not log.is_file() or shutil.which("scancel") is None:
            return
        job = log.read_text(errors="replace").strip().split(";")[0]
        if job.isdigit():
            subprocess.run(["scancel", job], check=False)

    # -- running ------------------------------------------------------------
    async def _exec(self, argv: list[str], case: Path, log: str, point: str) -> int:
        with (case / log).open("wb") as out:
            try:
                proc = await asyncio.create_subprocess_exec(
                    *argv,
                    cwd=case,
                    stdin=asyncio.subprocess.DEVNULL,
                    stdout=out,
                    stderr=asyncio.subprocess.STDOUT,
                    env=self.env,
                    start_new_session=True,
                )
            except FileNotFoundError:
                out.write(f"cohesivefoam: command not found: {argv[0]}\n".encode())
                return 127
            # the session, so that a rerun after a SIGKILL finds what it left
            self.manifest.update(
                point, session=proc.pid, session_start=procs.start_time(proc.pid)
            )
            try:
                rc = await proc.wait()
            except asyncio.CancelledError:
                await self._terminate(proc, case, log)
                raise
            self.manifest.update(point, session=None)
            return rc

    async def _terminate(
        self, proc: asyncio.subprocess.Process, case: Path, log: str
    ) -> None:
        if self.o.slurm is not None:
            self._cancel_slurm_job(case)
        for sig, wait in ((signal.SIGTERM, 10.0), (signal.SIGKILL, 5.0)):
            with contextlib.suppress(ProcessLookupError):
                os.killpg(proc.pid, sig)
            try:
                await asyncio.wait_for(proc.wait(), wait)
                return
            except TimeoutError:
                continue

    def _prepare(self, point: Point, action: str) -> tuple[Path, list[Command]]:
        case = self.s.study_dir / point.name
        if action == "fresh":
            previous = [p for p in case.glob("log.*")] if case.is_dir() else []
            kept = {p.name: p.read_bytes() for p in previous}
            aside = case / study.INCOMPLETE_DIR
            keep_aside = self.s.study_dir / f".{point.name}.{study.INCOMPLETE_DIR}"
            if aside.is_dir():
                os.rename(aside, keep_aside)  # moved aside is never deleted
            study.clone_point(
                self.s.template,
                case,
                point,
                self.s.end_time,
                self.s.parameters_file,
                self.s.entry_names,
                self.env,
            )
            if keep_aside.is_dir():
                os.rename(keep_aside, aside)
            if kept:
                done_attempts = self.manifest.points.get(point.name, {}).get(
                    "attempts", 0
                )
                attempt = case / f"logs.attempt{done_attempts}"
                attempt.mkdir(exist_ok=True)
                for name, data in kept.items():
                    (attempt / name).write_bytes(data)
            if self.ranks > 1 and not (case / "Allrun").is_file():
                set_subdomains(case, self.ranks)
            app = study.application(case)
            commands = fresh_commands(case, app, self.ranks)
        else:
            study.check_point_entries(
                case / self.s.parameters_file, point, self.s.entry_names
            )
            study.set_control(case, start_from="latestTime", end=self.s.end_time)
            app = study.application(case)
            commands = resume_commands(case, app)
        self.end_times[point.name] = self.required_end(case)
        return case, commands

    async def run_point(
        self, point: Point, action: str, sem: asyncio.Semaphore, progress: Progress
    ) -> None:
        name = point.name
        async with sem:
            try:
                case, commands = await asyncio.to_thread(self._prepare, point, action)
            except (StudyError, OSError, ValueError) as err:
                self.manifest.update(name, status="failed", message=f"setup: {err}")
                progress.finished(name, "failed", f"setup: {err}")
                return
            attempts = int(self.manifest.points.get(name, {}).get("attempts", 0)) + 1
            how = (
                "started"
                if action == "fresh"
                else f"resumed from t = {outputs.latest_time(case):g}"
            )
            self.manifest.update(
                name,
                status="running",
                message=how,
                attempts=attempts,
                point=point.as_dict(),
                end_time=self.end_times[name],
            )
            progress.started(name, case, how)
            rc = 0
            try:
                if self.o.slurm is not None:
                    script = case / "cohesivefoam-job.sh"
                    script.write_text(slurm_script(commands, case))
                    script.chmod(0o755)
                    argv = sbatch_argv(name, case, script, self.ranks, self.o.slurm)
                    rc = await self._exec(argv, case, "log.sbatch", name)
                else:
                    for argv, log in commands:
                        rc = await self._exec(argv, case, log, name)
                        if rc != 0:
                            break
            except asyncio.CancelledError:
                self.manifest.update(
                    name,
                    status="interrupted",
                    message=f"interrupted at t = {outputs.latest_time(case)}; "
                    "rerun to continue",
                    session=None,
                )
                progress.finished(name, "interrupted")
                raise
            status, message = self.evaluate(case, rc, [log for _, log in commands])
            self.manifest.update(name, status=status, message=message)
            progress.finished(name, status, "" if status == "done" else message)

    def evaluate(self, case: Path, rc: int, logs: list[str]) -> tuple[str, str]:
        end = self.required_end(case)
        latest = outputs.latest_time(case)
        log_paths = [case / log for log in logs]
        solver: list[Path] = []
        try:
            solver = outputs.solver_logs(case, study.application(case))
        except StudyError:
            pass
        log_paths += solver
        if rc == 0 and solver and not study.reached(latest, end):
            # the end time is not always a write time: trust the solver's
            # log when it reached the end time and ended normally
            # (OpenFOAM stops within half a time step of the end time)
            last = outputs.log_last_step(solver[-1])
            if outputs.log_ended(solver[-1]) and last and last[0] + last[1] >= end:
                latest = end
        fatal = outputs.log_fatal_error(reversed(log_paths))
        where = f"log: {fatal[0] if fatal else case / logs[-1]}" if logs else ""
        shown = "n/a" if latest is None else f"{latest:g}"
        if rc == 0 and study.reached(latest, end):
            study.write_done_marker(case, end)
            return "done", f"reached t = {shown}"
        if rc != 0:
            what = f"exit code {rc} at t = {shown}"
        else:
            what = f"stopped at t = {shown} before endTime {end:g}"
        return "failed", "; ".join(
            x for x in (what, fatal[1] if fatal else "", where) if x
        )

    async def run_all(self, work: list[tuple[Point, str]], progress: Progress) -> None:
        sem = asyncio.Semaphore(max(1, self.layout.concurrent))
        loop = asyncio.get_running_loop()
        main = asyncio.current_task()
        if main is not None:
            with contextlib.suppress(NotImplementedError, RuntimeError):
                loop.add_signal_handler(signal.SIGTERM, main.cancel)
        display = asyncio.create_task(progress.run_display())
        try:
            await asyncio.gather(
                *(self.run_point(p, action, sem, progress) for p, action in work)
            )
        finally:
            display.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await display
            with contextlib.suppress(NotImplementedError, RuntimeError):
                loop.remove_signal_handler(signal.SIGTERM)

    def make_progress(self, total: int) -> Progress:
        mode = self.o.progress
        if mode == "auto":
            mode = "live" if sys.stdout.isatty() else "plain"
        if mode == "live":
            return LiveProgress(total, self.end_times)
        return Progress(total)

    def run(self) -> StudyOutcome:
        self.validate()
        try:
            self.s.study_dir.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise StudyError(f"cannot create the study directory: {err}") from None
        try:
            self.lock.acquire()
        except procs.LockError as err:
            raise StudyError(str(err)) from None
        except OSError as err:
            raise StudyError(f"cannot lock the study directory: {err}") from None
        try:
            return self._run_locked()
        finally:
            self.manifest.close()
            self.lock.release()

    def _run_locked(self) -> StudyOutcome:
        self.manifest = Manifest.load_or_create(self.s.study_dir, self.s.as_dict())
        progress = self.make_progress(len(self.s.points))
        progress.write_line(self.layout.describe())
        self.end_orphans(progress)
        work: list[tuple[Point, str]] = []
        for point in self.s.points:
            action = self.plan(point, progress)
            entry = self.manifest.points.get(point.name, {})
            if action in ("done", "failed"):
                if action == "done" and entry.get("status") != "done":
                    entry.update(status="done", point=point.as_dict())
                progress.counts[action] += 1
                progress.event(
                    point.name,
                    f"{action} earlier, skipped",
                    entry.get("message", "") if action == "failed" else "",
                )
            else:
                self.manifest.points.setdefault(point.name, {}).update(
                    status=entry.get("status", "pending")
                    if entry.get("status") in ("interrupted", "failed")
                    else "pending",
                    point=point.as_dict(),
                )
                work.append((point, action))
        self.manifest.save()  # once: O(1) per point from here on (journal)
        interrupted = False
        try:
            asyncio.run(self.run_all(work, progress))
        except (KeyboardInterrupt, asyncio.CancelledError):
            interrupted = True
        finally:
            progress.close()
            # anything still marked running was cut off: make it resumable
            names = {p.name for p, _ in work}
            for name, entry in self.manifest.points.items():
                if entry.get("status") == "running" and name in names:
                    entry["status"] = "interrupted"
            self.manifest.save()
        if interrupted:
            return StudyOutcome(
                records=[], counts=dict(progress.counts), interrupted=True
            )
        records = self.report()
        counts: dict[str, int] = {}
        for rec in records:
            counts[rec["status"]] = counts.get(rec["status"], 0) + 1
        return StudyOutcome(records=records, counts=counts)

    def study_points(self) -> list[tuple[Point, float | None]]:
        """Every point of the study (this command's first, then the earlier
        ones from the manifest) with the end time of its window."""
        out: list[tuple[Point, float | None]] = []
        seen = set()
        for point in self.s.points:
            seen.add(point.name)
            out.append((point, self.end_times.get(point.name)))
        for name, entry in self.manifest.points.items():
            values = entry.get("point")
            if name in seen or not isinstance(values, dict):
                continue
            try:
                point = Point.from_dict(values)
            except (KeyError, TypeError, ValueError):
                continue
            end = entry.get("end_time")
            out.append((point, float(end) if isinstance(end, int | float) else None))
        return out

    def report(self) -> list[dict[str, Any]]:
        records = []
        for point, end in self.study_points():
            case = self.s.study_dir / point.name
            entry = self.manifest.points.get(point.name, {})
            status = entry.get("status", "pending")
            result = (
                analyse_case(case, self.s.average_from, self.s.thresholds, end)
                if case.is_dir()
                else None
            )
            if result is not None and end is not None and result.latest_time:
                if result.latest_time > end + 1e-9 * max(1.0, end):
                    result.warnings.insert(
                        0,
                        f"ran to t = {result.latest_time:g}: reported over the "
                        f"window ending at {end:g}",
                    )
            records.append(
                study.point_record(
                    point, status, entry.get("message", ""), case, result
                )
            )
        study.write_reports(self.s.study_dir, records, self.s.as_dict())
        return records


def run_study(settings: StudySettings, options: RunOptions) -> StudyOutcome:
    return StudyRunner(settings, options).run()
