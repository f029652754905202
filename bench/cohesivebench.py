"""cohesiveFoam benchmark suite (run through bench/run; see bench/README.md).

Measures, side by side in one run, with ratios against a baseline measured
in the same run (median of --repeats repeats and their spread):

1. step: cost per time step on the 2D reference bed (fixed time step),
   stock twoPhaseEulerFoam + kineticTheory against cohesiveTwoPhaseEulerFoam
   with cohesionModel none, Gu, and Gu plus the five statistics.
2. scaling: strong scaling of the pseudo-2D bed, serial and 2 ranks with
   metis and simple decomposition.
3. lambertW: evaluations per second and maximum relative error of the
   winitzki and exact Lambert W (bench/lambertW/Bench-lambertW).
4. memory: peak resident set of the serial solver processes, per cell.
5. regime: achieved mean time step and wall time per simulated second at the
   regime points, adjustTimeStep yes as in the tutorial.
6. throughput: bed-seconds per core-hour on the 2D bed at the study's 4 d_p
   mesh, from a developed bed: stock twoPhaseEulerFoam and
   cohesiveTwoPhaseEulerFoam with the tutorial's previous settings
   (maxDeltaT 1e-4, 3 outer correctors, energy solved) against the
   tutorial's current defaults, and the projected wall time of a 5 s point
   and of a 30-point map on 2 cores.

Targets are printed next to the measurements; nothing here asserts them.
"""

from __future__ import annotations

import argparse
import csv
import datetime
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

TOP = Path(__file__).resolve().parent.parent
BENCH = TOP / "bench"
TUTORIALS = TOP / "tutorials" / "cohesiveFluidisedBed"
CASE_2D = TUTORIALS / "liBed2D"
CASE_PSEUDO = TUTORIALS / "liBedPseudo2D"
LAMBERTW_REFERENCE = TOP / "tests" / "fixtures" / "lambertW" / "reference.dat"

COHESIVE_SOLVER = "cohesiveTwoPhaseEulerFoam"
STOCK_SOLVER = "twoPhaseEulerFoam"
# Every variant loads them, the stock one too: the reference bed's walls
# (adhesiveJohnsonJacksonSlip at wallAdhesion 0: Johnson-Jackson) and schemes
# (consistent*) are ours
COHESIVE_LIBS = (
    '("libcohesiveKineticTheoryModels.so" "libcohesiveInterpolationSchemes.so"'
    ' "libcohesiveFunctionObjects.so")'
)

FIXED_DELTA_T = 1e-4
# The tutorial's statistics (system/cohesiveStatistics)
STATISTICS = (
    "shearYieldRatio",
    "solidsVelocityVariance",
    "granularTemperatureAverage",
    "bedStatistics",
    "fluidizationRegime",
    "agglomerates",
)
WARMUP_STEPS = 5

# Targets of issue 8 (printed, never asserted)
TARGET_STEP_RATIO = 1.0 / 1.10  # rate / stock rate: cost at most +10 %
TARGET_EFFICIENCY = 0.85
TARGET_EXACT_RATE = 20e6

# The regime points (N_Bo, alpha_coh,1) at u = 5 u_mf
REGIME_POINTS: tuple[tuple[float, float], ...] = (
    (48, 0.01),
    (3840, 0.01),
    (3840, 0.05),
    (960, 10),
)

CSV_FIELDS = (
    "section",
    "case",
    "metric",
    "unit",
    "cells",
    "repeats",
    "median",
    "min",
    "max",
    "spread_pct",
    "baseline",
    "ratio",
    "target",
    "notes",
)


@dataclass(frozen=True)
class Mode:
    """What a run measures: the full suite or the quick check of it."""

    name: str
    step_resolution: str
    step_steps: int
    scaling_resolution: str
    scaling_steps: int
    lambertw_evaluations: int
    regime_resolution: str
    regime_window: float
    instructions_resolution: str
    instructions_steps: tuple[int, int]
    throughput_resolution: str
    throughput_developed: float
    throughput_window: float


FULL = Mode(
    "full",
    "coarse",
    30,
    "fine",
    20,
    10_000_000,
    "preview",
    0.05,
    "coarse",
    (3, 6),
    "fine",
    0.3,
    0.1,
)
QUICK = Mode(
    "quick",
    "preview",
    20,
    "preview",
    3,
    2_000_000,
    "preview",
    0.01,
    "preview",
    (1, 2),
    "preview",
    0.05,
    0.02,
)

# Throughput: the tutorial's settings before issue 12 (time-step cap,
# outer correctors, energy equations); the current ones are the tutorial's
PREVIOUS_SETTINGS = {"maxDeltaT": "1e-4", "nOuterCorrectors": "3", "solveEnergy": "yes"}
THROUGHPUT_POINT = (960.0, 0.05)  # the tutorial's own point, u = 5 u_mf
POINT_SECONDS = 5.0
MAP_POINTS = 30
MAP_CORES = 2


@dataclass
class RunResult:
    """One solver process: its wall clock, resources and log."""

    wall: float
    cpu: float
    maxrss_bytes: int
    log: str
    returncode: int

    def loop_times(self) -> list[float]:
        """ExecutionTime (process CPU) after each time step."""
        return [
            float(m.group(1))
            for m in re.finditer(r"^ExecutionTime = (\S+) s", self.log, re.M)
        ]

    def sim_times(self) -> list[float]:
        return [
            float(m.group(1)) for m in re.finditer(r"^Time = (\S+)", self.log, re.M)
        ]


@dataclass
class Row:
    """One line of the table: repeated samples of a metric."""

    section: str
    case: str
    metric: str
    unit: str
    cells: int | None = None
    samples: list[float] = field(default_factory=list)
    baseline: str = ""
    ratios: list[float] = field(default_factory=list)
    target: str = ""
    notes: str = ""

    def fields(self) -> dict[str, str]:
        finite = [s for s in self.samples if math.isfinite(s)]
        med = statistics.median(finite) if finite else math.nan
        lo = min(finite) if finite else math.nan
        hi = max(finite) if finite else math.nan
        spread = 100.0 * (hi - lo) / abs(med) if finite and med != 0 else math.nan
        rat = [r for r in self.ratios if math.isfinite(r)]
        ratio = statistics.median(rat) if rat else math.nan
        notes = self.notes
        if len(finite) < len(self.samples):
            notes = (notes + "; " if notes else "") + (
                f"{len(self.samples) - len(finite)} of {len(self.samples)} "
                "repeats failed"
            )
        return {
            "section": self.section,
            "case": self.case,
            "metric": self.metric,
            "unit": self.unit,
            "cells": "" if self.cells is None else str(self.cells),
            "repeats": str(len(finite)),
            "median": _num(med),
            "min": _num(lo),
            "max": _num(hi),
            "spread_pct": _num(spread, 3),
            "baseline": self.baseline,
            "ratio": "" if not self.baseline else _num(ratio, 4),
            "target": self.target,
            "notes": notes,
        }


def _num(value: float, digits: int = 5) -> str:
    return "nan" if not math.isfinite(value) else f"{value:.{digits}g}"


class Bench:
    """Runs the measurements in a work directory, in the project environment."""

    def __init__(self, work: Path, verbose: bool) -> None:
        self.work = work
        self.verbose = verbose
        self.env = _bashrc_environment()
        self.root = os.getuid() == 0

    def say(self, text: str) -> None:
        print(f"bench: {text}", file=sys.stderr, flush=True)

    def run(
        self,
        args: Sequence[str | os.PathLike[str]],
        cwd: Path,
        log: str,
        check: bool = True,
    ) -> RunResult:
        """Run one process; wall clock, CPU and peak RSS of it (wait4)."""
        argv = [str(a) for a in args]
        if self.verbose:
            self.say(f"{cwd.name}: {' '.join(argv)}")
        logfile = cwd / log
        with open(logfile, "w") as out:
            start = time.perf_counter()
            proc = subprocess.Popen(
                argv,
                cwd=cwd,
                env=self.env,
                stdin=subprocess.DEVNULL,
                stdout=out,
                stderr=subprocess.STDOUT,
            )
            _, status, usage = os.wait4(proc.pid, 0)
            wall = time.perf_counter() - start
            proc.returncode = os.waitstatus_to_exitcode(status)
        text = logfile.read_text(errors="replace")
        result = RunResult(
            wall=wall,
            cpu=usage.ru_utime + usage.ru_stime,
            maxrss_bytes=usage.ru_maxrss * 1024,
            log=text,
            returncode=proc.returncode,
        )
        if check and proc.returncode != 0:
            tail = "\n".join(text.splitlines()[-20:])
            raise RuntimeError(
                f"{' '.join(argv)} exited {proc.returncode} in {cwd}:\n{tail}"
            )
        return result

    def mpirun(self, n: int) -> list[str]:
        argv = ["mpirun", "-np", str(n), "--oversubscribe"]
        if self.root:
            argv.append("--allow-run-as-root")
        return argv


def _bashrc_environment() -> dict[str, str]:
    out = subprocess.run(
        ["bash", "-c", 'source "$1/etc/bashrc" && env -0', "bash", str(TOP)],
        check=True,
        capture_output=True,
    ).stdout.decode()
    return dict(item.split("=", 1) for item in out.split("\0") if "=" in item)


# ---------------------------------------------------------------------------
# Cases


def _copy_reference(dst: Path, pseudo: bool) -> Path:
    """A clean copy of liBed2D (or its pseudo-2D form) with 0 from 0.orig."""
    ignore = shutil.ignore_patterns(
        "log.*", "postProcessing", "processor*", "runOptions", "[0-9]*", "*.foam"
    )
    if dst.exists():  # a --workdir of an earlier run
        shutil.rmtree(dst)
    shutil.copytree(CASE_2D, dst, ignore=ignore)
    shutil.copytree(CASE_2D / "0.orig", dst / "0")
    if pseudo:
        text = (CASE_PSEUDO / "system" / "meshParameters").read_text()
        text = text.replace(
            '"../../liBed2D/system/meshParameters"',
            f'"{CASE_2D / "system" / "meshParameters"}"',
        )
        (dst / "system" / "meshParameters").write_text(text)
    return dst


def _write_run_options(case: Path, entries: dict[str, str]) -> None:
    """system/runOptions: included last by the tutorial dictionaries."""
    text = "".join(f"{key} {value};\n" for key, value in entries.items())
    (case / "system" / "runOptions").write_text(text)


def _set_model(case: Path, ras_model: str, cohesion: str) -> None:
    path = case / "constant" / "turbulenceProperties.particles"
    text = path.read_text()
    text = re.sub(r"^(\s*RASModel\s+)\w+;", rf"\g<1>{ras_model};", text, flags=re.M)
    text = re.sub(r"^(\s*cohesionModel\s+)\w+;", rf"\g<1>{cohesion};", text, flags=re.M)
    path.write_text(text)


def _write_fixed_step_control(
    case: Path,
    application: str,
    end_time: float,
    statistics_on: bool,
    write_interval: int = 100_000_000,
) -> None:
    """system/controlDict of the fixed-step runs, from the latest time."""
    # The runs start from a prepared later time: the statistics average
    # from there on purpose (without restartOnRestart a restart after their
    # timeStart without a stored state is an error)
    functions = (
        '    #include "cohesiveStatistics"\n'
        + "".join(f"    {name} {{ restartOnRestart true; }}\n" for name in STATISTICS)
        if statistics_on
        else ""
    )
    text = f"""FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "system";
    object      controlDict;
}}
// bench/run: fixed time step, no writes, functions only where measured

application     {application};
libs            {COHESIVE_LIBS};
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         {end_time:.10g};
deltaT          {FIXED_DELTA_T:g};
adjustTimeStep  no;
writeControl    timeStep;
writeInterval   {write_interval};
purgeWrite      0;
writeFormat     ascii;
writePrecision  6;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable no;

functions
{{
{functions}}}
"""
    (case / "system" / "controlDict").write_text(text)


def _is_time(name: str) -> bool:
    try:
        float(name)
    except ValueError:
        return False
    return True


def _n_cells(case: Path) -> int:
    owner = (case / "constant" / "polyMesh" / "owner").read_text(errors="replace")
    match = re.search(r"nCells:\s*(\d+)", owner)
    if match is None:
        raise RuntimeError(f"no nCells in {case}/constant/polyMesh/owner")
    return int(match.group(1))


def _prepare_fixed_step_case(
    bench: Bench, dst: Path, resolution: str, pseudo: bool
) -> tuple[Path, int, float]:
    """Mesh, fields and WARMUP_STEPS steps of the cohesive solver (Gu),
    written: the start state of every variant.  Returns case, cells, time."""
    case = _copy_reference(dst, pseudo)
    _write_run_options(case, {"resolution": resolution, "averageStart": "0"})
    bench.run(["blockMesh"], case, "log.blockMesh")
    bench.run(["setFields"], case, "log.setFields")
    start = WARMUP_STEPS * FIXED_DELTA_T
    _write_fixed_step_control(
        case,
        COHESIVE_SOLVER,
        start,
        statistics_on=False,
        write_interval=WARMUP_STEPS,
    )
    bench.run([COHESIVE_SOLVER], case, "log.warmup")
    shutil.rmtree(case / "postProcessing", ignore_errors=True)
    return case, _n_cells(case), start


@dataclass(frozen=True)
class Variant:
    name: str
    application: str
    ras_model: str
    cohesion: str
    statistics_on: bool


STEP_VARIANTS = (
    Variant("stock kineticTheory", STOCK_SOLVER, "kineticTheory", "none", False),
    Variant("cohesive none", COHESIVE_SOLVER, "cohesiveKineticTheory", "none", False),
    Variant("cohesive Gu", COHESIVE_SOLVER, "cohesiveKineticTheory", "Gu", False),
    Variant(
        "cohesive Gu + 6 FOs", COHESIVE_SOLVER, "cohesiveKineticTheory", "Gu", True
    ),
)


def _variant_case(prepared: Path, dst: Path, variant: Variant, end_time: float) -> Path:
    if dst.exists():
        shutil.rmtree(dst)
    shutil.copytree(prepared, dst, ignore=shutil.ignore_patterns("log.*"))
    _set_model(dst, variant.ras_model, variant.cohesion)
    _write_fixed_step_control(dst, variant.application, end_time, variant.statistics_on)
    return dst


def _rates(result: RunResult, cells: int, steps: int) -> tuple[float, float]:
    """Cell-steps per second over the process wall clock and over the CPU
    time of the time loop (ExecutionTime after the first step to the last)."""
    if result.returncode != 0:
        return math.nan, math.nan
    wall_rate = cells * steps / result.wall
    loop = result.loop_times()
    if len(loop) >= 2 and loop[-1] > loop[0]:
        loop_rate = cells * (len(loop) - 1) / (loop[-1] - loop[0])
    else:
        loop_rate = math.nan
    if len(loop) != steps:
        return math.nan, math.nan
    return wall_rate, loop_rate


# ---------------------------------------------------------------------------
# Sections


def section_step(
    bench: Bench, mode: Mode, repeats: int, rows: list[Row]
) -> dict[str, float]:
    """1. Step cost on the 2D bed; returns the peak RSS of each variant."""
    bench.say(f"step cost: 2D bed, {mode.step_resolution} mesh, preparing")
    base = bench.work / "step"
    base.mkdir(parents=True, exist_ok=True)
    prepared, cells, start = _prepare_fixed_step_case(
        bench, base / "prepared", mode.step_resolution, pseudo=False
    )
    steps = mode.step_steps
    end = start + steps * FIXED_DELTA_T
    wall: dict[str, list[float]] = {v.name: [] for v in STEP_VARIANTS}
    loop: dict[str, list[float]] = {v.name: [] for v in STEP_VARIANTS}
    rss: dict[str, list[float]] = {v.name: [] for v in STEP_VARIANTS}
    for rep in range(repeats):
        for variant in STEP_VARIANTS:  # interleaved: drift hits every variant
            bench.say(f"step cost: {variant.name}, repeat {rep + 1}/{repeats}")
            case = _variant_case(prepared, base / "run", variant, end)
            result = bench.run([variant.application], case, "log.solver", check=False)
            w, lp = _rates(result, cells, steps)
            if not math.isfinite(w):
                bench.say(f"  {variant.name} FAILED (see {case}/log.solver)")
                shutil.copy(case / "log.solver", base / f"log.failed.{rep}")
            wall[variant.name].append(w)
            loop[variant.name].append(lp)
            rss[variant.name].append(
                float(result.maxrss_bytes) if result.returncode == 0 else math.nan
            )
    stock = STEP_VARIANTS[0].name
    note = f"{steps} steps of {FIXED_DELTA_T:g} s after {WARMUP_STEPS} warm-up steps"
    for metric, data, unit_note in (
        ("cell-steps/s (solver wall)", wall, "wall clock of the solver process"),
        ("cell-steps/s (loop CPU)", loop, "ExecutionTime of the time loop"),
    ):
        for variant in STEP_VARIANTS:
            rows.append(
                Row(
                    "step",
                    f"2D {mode.step_resolution} {variant.name}",
                    metric,
                    "cell-steps/s",
                    cells,
                    data[variant.name],
                    baseline="" if variant.name == stock else stock,
                    ratios=[
                        a / b
                        for a, b in zip(data[variant.name], data[stock], strict=True)
                    ],
                    target=""
                    if variant.name == stock
                    else f"ratio >= {TARGET_STEP_RATIO:.3f} (cost <= +10 %)",
                    notes=f"{note}; {unit_note}",
                )
            )
    peaks = {}
    for variant in STEP_VARIANTS:
        finite = [r for r in rss[variant.name] if math.isfinite(r)]
        peaks[variant.name] = statistics.median(finite) if finite else math.nan
        rows.append(
            Row(
                "memory",
                f"2D {mode.step_resolution} {variant.name}",
                "peak RSS",
                "MB",
                cells,
                [r / 1e6 for r in rss[variant.name]],
                notes="max resident set of the serial solver process",
            )
        )
        rows.append(
            Row(
                "memory",
                f"2D {mode.step_resolution} {variant.name}",
                "peak RSS per cell",
                "kB/cell",
                cells,
                [r / cells / 1e3 for r in rss[variant.name]],
                notes="includes the fixed cost of the process (libraries)",
            )
        )
    peaks["cells"] = float(cells)
    return peaks


def _scaling_runs(
    bench: Bench,
    base: Path,
    resolution: str,
    pseudo: bool,
    configs: Sequence[tuple[str, int, str]],
    steps: int,
    repeats: int,
) -> tuple[int, dict[str, list[float]], list[float]]:
    """Cell-steps per second (solver wall) of each (name, ranks, method) of
    configs on one bed, repeats interleaved; the serial runs' peak RSS."""
    base.mkdir(parents=True, exist_ok=True)
    prepared, cells, start = _prepare_fixed_step_case(
        bench, base / "prepared", resolution, pseudo=pseudo
    )
    variant = STEP_VARIANTS[-1]  # the production configuration: Gu + statistics
    end = start + steps * FIXED_DELTA_T
    cases: dict[str, Path] = {}
    for name, n, method in configs:
        case = _variant_case(prepared, base / name.replace(" ", "-"), variant, end)
        if n > 1:
            (case / "system" / "decomposeParDict").write_text(
                "FoamFile { version 2.0; format ascii; class dictionary; "
                "object decomposeParDict; }\n"
                f"numberOfSubdomains {n};\nmethod {method};\n"
                f"simpleCoeffs {{ n (1 {n} 1); delta 0.001; }}\n"
            )
            bench.run(["decomposePar", "-latestTime"], case, "log.decomposePar")
        cases[name] = case
    wall: dict[str, list[float]] = {c[0]: [] for c in configs}
    rss: list[float] = []
    bed = "pseudo-2D" if pseudo else "2D"
    for rep in range(repeats):
        for name, n, _ in configs:
            bench.say(f"scaling: {bed} {name}, repeat {rep + 1}/{repeats}")
            case = cases[name]
            for stale in [*case.glob("[0-9]*"), *case.glob("processor*/[0-9]*")]:
                if _is_time(stale.name) and float(stale.name) > start * (1 + 1e-9):
                    shutil.rmtree(stale)
            shutil.rmtree(case / "postProcessing", ignore_errors=True)
            argv: list[str] = [variant.application]
            if n > 1:
                argv = [*bench.mpirun(n), variant.application, "-parallel"]
            result = bench.run(argv, case, "log.solver", check=False)
            rate, _ = _rates(result, cells, steps)
            if not math.isfinite(rate):
                bench.say(f"  {name} FAILED (see {case}/log.solver)")
            wall[name].append(rate)
            if n == 1:
                rss.append(
                    float(result.maxrss_bytes) if result.returncode == 0 else math.nan
                )
    return cells, wall, rss


def _scaling_rows(
    rows: list[Row],
    label: str,
    cells: int,
    configs: Sequence[tuple[str, int, str]],
    wall: dict[str, list[float]],
    note: str,
) -> None:
    for name, n, _ in configs:
        rows.append(
            Row(
                "scaling",
                f"{label} {name}",
                "cell-steps/s (solver wall)",
                "cell-steps/s",
                cells,
                wall[name],
                baseline="" if n == 1 else "serial",
                ratios=[a / b for a, b in zip(wall[name], wall["serial"], strict=True)],
                notes=note,
            )
        )
        if n > 1:
            rows.append(
                Row(
                    "scaling",
                    f"{label} {name}",
                    "parallel efficiency",
                    "-",
                    cells,
                    [
                        a / b / n
                        for a, b in zip(wall[name], wall["serial"], strict=True)
                    ],
                    target=f">= {TARGET_EFFICIENCY:.2f}",
                    notes=f"speed-up over serial / {n}, paired by repeat; "
                    f"{cells // n} cells per rank",
                )
            )


def section_scaling(
    bench: Bench, mode: Mode, repeats: int, rows: list[Row], peaks_2d: dict[str, float]
) -> None:
    """2. Strong scaling of the 2D and the pseudo-2D bed (and 4. the
    pseudo-2D bed's memory).  The 2D bed at 4 d_p is what the study tool's
    MIN_CELLS_PER_RANK decides about (python/cohesivefoam/runner.py)."""
    variant = STEP_VARIANTS[-1]
    steps = mode.scaling_steps
    note = (
        f"{variant.name}; {steps} steps of {FIXED_DELTA_T:g} s after {WARMUP_STEPS} "
        "warm-up steps; wall clock of the solver process (mpirun)"
    )
    resolution = mode.scaling_resolution
    configs_2d: list[tuple[str, int, str]] = [
        ("serial", 1, ""),
        ("metis 2 ranks", 2, "metis"),
    ]
    bench.say(f"scaling: 2D bed, {resolution} mesh, preparing")
    cells_2d_bed, wall_2d, _ = _scaling_runs(
        bench, bench.work / "scaling-2D", resolution, False, configs_2d, steps, repeats
    )
    _scaling_rows(rows, f"2D {resolution}", cells_2d_bed, configs_2d, wall_2d, note)

    configs: list[tuple[str, int, str]] = [
        ("serial", 1, ""),
        ("metis 2 ranks", 2, "metis"),
        ("simple 2 ranks", 2, "simple"),
    ]
    bench.say(f"scaling: pseudo-2D bed, {resolution} mesh, preparing")
    cells, wall, rss = _scaling_runs(
        bench, bench.work / "scaling", resolution, True, configs, steps, repeats
    )
    _scaling_rows(rows, f"pseudo-2D {resolution}", cells, configs, wall, note)
    rows.append(
        Row(
            "memory",
            f"pseudo-2D {mode.scaling_resolution} serial {variant.name}",
            "peak RSS",
            "MB",
            cells,
            [r / 1e6 for r in rss],
            notes="max resident set of the serial solver process",
        )
    )
    rows.append(
        Row(
            "memory",
            f"pseudo-2D {mode.scaling_resolution} serial {variant.name}",
            "peak RSS per cell",
            "kB/cell",
            cells,
            [r / cells / 1e3 for r in rss],
            notes="includes the fixed cost of the process (libraries)",
        )
    )
    cells_2d = peaks_2d.get("cells", math.nan)
    rss_2d = peaks_2d.get(variant.name, math.nan)
    if math.isfinite(cells_2d) and cells != cells_2d:
        rows.append(
            Row(
                "memory",
                f"{variant.name} 2D -> pseudo-2D",
                "marginal RSS per cell",
                "kB/cell",
                cells,
                [(r - rss_2d) / (cells - cells_2d) / 1e3 for r in rss],
                notes="(RSS pseudo-2D - RSS 2D)/(cells pseudo-2D - cells 2D): "
                "without the fixed cost",
            )
        )


def _callgrind_instructions(bench: Bench, case: Path, application: str) -> float:
    """Instructions executed by one solver run under callgrind (nan if it
    failed)."""
    out = case / "callgrind.out"
    result = bench.run(
        [
            "valgrind",
            "--tool=callgrind",
            f"--callgrind-out-file={out}",
            application,
        ],
        case,
        "log.callgrind",
        check=False,
    )
    if result.returncode != 0 or not out.is_file():
        return math.nan
    for line in out.read_text(errors="replace").splitlines():
        if line.startswith("totals:"):
            return float(line.split()[1])
    return math.nan


def section_instructions(bench: Bench, mode: Mode, rows: list[Row]) -> None:
    """1b. Step cost as instructions (callgrind): repeatable on a shared
    machine, where the timings of section 1 are not.  Each variant runs
    n1 and n2 steps from the same start; the difference is the cost of
    n2 - n1 steps without the start-up."""
    if shutil.which("valgrind") is None:
        bench.say("instructions: valgrind not installed (etc/setup installs it)")
        rows.append(
            Row(
                "instructions",
                "-",
                "instructions per cell-step",
                "1",
                samples=[math.nan],
                notes="valgrind not installed",
            )
        )
        return
    n1, n2 = mode.instructions_steps
    res = mode.instructions_resolution
    bench.say(f"instructions: 2D bed, {res} mesh, preparing")
    base = bench.work / "instructions"
    base.mkdir(parents=True, exist_ok=True)
    prepared, cells, start = _prepare_fixed_step_case(
        bench, base / "prepared", res, pseudo=False
    )
    per_step: dict[str, float] = {}
    for variant in STEP_VARIANTS:
        counts = []
        for n in (n1, n2):
            bench.say(f"instructions: {variant.name}, {n} steps under callgrind")
            case = _variant_case(
                prepared, base / "run", variant, start + n * FIXED_DELTA_T
            )
            counts.append(_callgrind_instructions(bench, case, variant.application))
        per_step[variant.name] = (counts[1] - counts[0]) / (n2 - n1)
    stock = STEP_VARIANTS[0].name
    for variant in STEP_VARIANTS:
        value = per_step[variant.name]
        rows.append(
            Row(
                "instructions",
                f"2D {res} {variant.name}",
                "instructions per cell-step",
                "1",
                cells,
                [value / cells],
                baseline="" if variant.name == stock else stock,
                # a rate ratio, as in section 1: stock cost / variant cost
                ratios=[] if variant.name == stock else [per_step[stock] / value],
                target=""
                if variant.name == stock
                else f"ratio >= {TARGET_STEP_RATIO:.3f} (cost <= +10 %)",
                notes=f"callgrind, {n2} minus {n1} steps of {FIXED_DELTA_T:g} s "
                f"after {WARMUP_STEPS} warm-up steps",
            )
        )


def section_lambertw(bench: Bench, mode: Mode, repeats: int, rows: list[Row]) -> None:
    """3. Lambert W throughput and accuracy."""
    bench.say("lambertW: building bench/lambertW/Bench-lambertW")
    bench.run([BENCH / "Allwmake"], BENCH, "log.Allwmake")
    (bench.work / "lambertW").mkdir(parents=True, exist_ok=True)
    keys = (
        ("evalsPerCpuSecond", "W evaluations/s (CPU)", "1/s"),
        ("evalsPerWallSecond", "W evaluations/s (wall)", "1/s"),
        ("evalsPerCpuSecondWbyX", "W/x evaluations/s (CPU)", "1/s"),
        ("maxRelErrW", "max relative error of W", "-"),
        ("maxRelErrWbyX", "max relative error of W/x", "-"),
    )
    data: dict[tuple[str, str], list[float]] = {}
    n_ref = 0
    for rep in range(repeats):
        bench.say(f"lambertW: repeat {rep + 1}/{repeats}")
        result = bench.run(
            ["Bench-lambertW", LAMBERTW_REFERENCE, str(mode.lambertw_evaluations)],
            bench.work / "lambertW",
            "log.Bench-lambertW",
        )
        for line in result.log.splitlines():
            words = line.split()
            if len(words) < 2 or words[0] != "method":
                continue
            values = dict(zip(words[2::2], words[3::2], strict=False))
            n_ref = int(values["nReference"])
            for key, _, _ in keys:
                data.setdefault((words[1], key), []).append(float(values[key]))
    for method in ("winitzki", "exact"):
        for key, metric, unit in keys:
            samples = data.get((method, key), [math.nan])
            is_rate = key.startswith("evals")
            target = ""
            if method == "exact" and key == "evalsPerCpuSecond":
                target = f">= {TARGET_EXACT_RATE:.3g} /s on one core"
            rows.append(
                Row(
                    "lambertW",
                    method,
                    metric,
                    unit,
                    None,
                    samples,
                    baseline="winitzki" if method == "exact" and is_rate else "",
                    ratios=[
                        a / b
                        for a, b in zip(
                            samples, data.get(("winitzki", key), []), strict=False
                        )
                    ],
                    target=target,
                    notes=(
                        f"{mode.lambertw_evaluations:.3g} evaluations, x log-uniform "
                        "in [1e-12, 1e12]"
                        if is_rate
                        else f"against {n_ref} mpmath values "
                        "(tests/fixtures/lambertW/reference.dat)"
                    ),
                )
            )


def section_regime(bench: Bench, mode: Mode, repeats: int, rows: list[Row]) -> None:
    """5. Achieved time step at the regime points (adjustTimeStep yes)."""
    bench.say(f"regime points: 2D bed, {mode.regime_resolution} mesh, preparing")
    base = bench.work / "regime"
    base.mkdir(parents=True, exist_ok=True)
    prepared = _copy_reference(base / "prepared", pseudo=False)
    _write_run_options(prepared, {"resolution": mode.regime_resolution})
    bench.run(["blockMesh"], prepared, "log.blockMesh")
    bench.run(["setFields"], prepared, "log.setFields")
    cells = _n_cells(prepared)
    window = mode.regime_window
    dt: dict[tuple[float, float], list[float]] = {p: [] for p in REGIME_POINTS}
    per_s: dict[tuple[float, float], list[float]] = {p: [] for p in REGIME_POINTS}
    nsteps: dict[tuple[float, float], list[float]] = {p: [] for p in REGIME_POINTS}
    for rep in range(repeats):
        for point in REGIME_POINTS:
            n_bo, alpha = point
            bench.say(
                f"regime: N_Bo {n_bo:g}, alphaCoh1 {alpha:g}, "
                f"repeat {rep + 1}/{repeats}"
            )
            case = base / "run"
            if case.exists():
                shutil.rmtree(case)
            shutil.copytree(prepared, case, ignore=shutil.ignore_patterns("log.*"))
            _write_run_options(
                case,
                {
                    "resolution": mode.regime_resolution,
                    "N_Bo": f"{n_bo:g}",
                    "alphaCoh1": f"{alpha:g}",
                    "endTime": f"{window:g}",
                    "writeInterval": "1000",
                },
            )
            result = bench.run([COHESIVE_SOLVER], case, "log.solver", check=False)
            times = result.sim_times()
            reached = times[-1] if times else 0.0
            # Time stops within half a step of endTime: a run that ended
            # ("End") with its steps is complete
            ended = re.search(r"^End\s*$", result.log, re.M) is not None
            if result.returncode != 0 or not times or not ended:
                bench.say(f"  FAILED at t = {reached:g} (see {case}/log.solver)")
                shutil.copy(
                    case / "log.solver", base / f"log.failed.{n_bo:g}_{alpha:g}.{rep}"
                )
                dt[point].append(math.nan)
                per_s[point].append(math.nan)
                nsteps[point].append(math.nan)
                continue
            dt[point].append(reached / len(times))
            per_s[point].append(result.wall / reached)
            nsteps[point].append(float(len(times)))
    for point in REGIME_POINTS:
        n_bo, alpha = point
        label = f"N_Bo {n_bo:g} alphaCoh1 {alpha:g}"
        note = (
            f"u = 5 u_mf, {mode.regime_resolution} mesh, 0 to {window:g} s from the "
            "packed bed, tutorial controlDict (maxCo 0.5, maxDeltaT 1e-4)"
        )
        rows.append(
            Row("regime", label, "mean time step", "s", cells, dt[point], notes=note)
        )
        rows.append(
            Row("regime", label, "time steps", "-", cells, nsteps[point], notes=note)
        )
        rows.append(
            Row(
                "regime",
                label,
                "wall per simulated second",
                "s/s",
                cells,
                per_s[point],
                notes=note + "; wall clock of the solver process",
            )
        )


def _set_controls(bench: Bench, case: Path, settings: dict[str, str]) -> None:
    """maxDeltaT in controlDict, PIMPLE entries in fvSolution (foamDictionary)."""
    for key, value in settings.items():
        if key == "maxDeltaT":
            target, entry = "system/controlDict", key
        else:
            target, entry = "system/fvSolution", f"PIMPLE/{key}"
        bench.run(
            ["foamDictionary", "-entry", entry, "-set", value, target],
            case,
            "log.foamDictionary",
        )


def section_throughput(bench: Bench, mode: Mode, repeats: int, rows: list[Row]) -> None:
    """6. Bed-seconds per core-hour, previous settings against the defaults."""
    res = mode.throughput_resolution
    n_bo, alpha = THROUGHPUT_POINT
    base = bench.work / "throughput"
    base.mkdir(parents=True, exist_ok=True)
    developed = mode.throughput_developed
    window = mode.throughput_window
    bench.say(f"throughput: 2D bed, {res} mesh, developing the bed to {developed:g} s")
    prepared = _copy_reference(base / "prepared", pseudo=False)
    options = {
        "resolution": res,
        "N_Bo": f"{n_bo:g}",
        "alphaCoh1": f"{alpha:g}",
        "averageStart": "0",
        "endTime": f"{developed:g}",
        "writeInterval": f"{developed:g}",
    }
    _write_run_options(prepared, options)
    bench.run(["blockMesh"], prepared, "log.blockMesh")
    bench.run(["setFields"], prepared, "log.setFields")
    bench.run([COHESIVE_SOLVER], prepared, "log.develop")
    cells = _n_cells(prepared)

    variants = (
        ("stock, previous settings", STOCK_SOLVER, PREVIOUS_SETTINGS),
        ("cohesive, previous settings", COHESIVE_SOLVER, PREVIOUS_SETTINGS),
        ("cohesive, tutorial defaults", COHESIVE_SOLVER, {}),
    )
    rates: dict[str, list[float]] = {v[0]: [] for v in variants}
    dts: dict[str, list[float]] = {v[0]: [] for v in variants}
    for rep in range(repeats):
        for label, solver, settings in variants:
            bench.say(f"throughput: {label}, repeat {rep + 1}/{repeats}")
            case = base / "run"
            if case.exists():
                shutil.rmtree(case)
            shutil.copytree(prepared, case, ignore=shutil.ignore_patterns("log.*"))
            _write_run_options(
                case,
                {
                    **options,
                    "endTime": f"{developed + window:g}",
                    "writeInterval": f"{window:g}",
                },
            )
            _set_controls(bench, case, settings)
            bench.run(
                [
                    "foamDictionary",
                    "-entry",
                    "startFrom",
                    "-set",
                    "latestTime",
                    "system/controlDict",
                ],
                case,
                "log.foamDictionary",
            )
            result = bench.run([solver], case, "log.solver", check=False)
            times = [t for t in result.sim_times() if t > developed]
            ended = re.search(r"^End\s*$", result.log, re.M) is not None
            if result.returncode != 0 or not ended or not times:
                bench.say(f"  FAILED (see {case}/log.solver)")
                shutil.copy(case / "log.solver", base / f"log.failed.{rep}.{solver}")
                rates[label].append(math.nan)
                dts[label].append(math.nan)
                continue
            rates[label].append(window / (result.cpu / 3600.0))
            dts[label].append(window / len(times))

    baseline = variants[0][0]
    note = (
        f"N_Bo {n_bo:g}, alphaCoh1 {alpha:g}, u = 5 u_mf, {res} mesh, "
        f"{developed:g} to {developed + window:g} s from a bed developed with the "
        "defaults; previous settings: maxDeltaT 1e-4, 3 outer correctors, energy "
        "solved; process CPU"
    )
    for label, _, _ in variants:
        ratios = [
            r / b
            for r, b in zip(rates[label], rates[baseline], strict=True)
            if math.isfinite(r) and math.isfinite(b)
        ]
        defaults = "defaults" in label

        def row(
            metric: str,
            unit: str,
            samples: list[float],
            label: str = label,
            **extra: object,
        ) -> Row:
            return Row("throughput", label, metric, unit, cells, samples, **extra)  # type: ignore[arg-type]

        point_h = [POINT_SECONDS / r for r in rates[label]]
        rows += [
            row(
                "bed-seconds per core-hour",
                "s/h",
                rates[label],
                baseline=baseline,
                ratios=ratios,
                target=">= 10 x stock (defaults)" if defaults else "",
                notes=note,
            ),
            row("mean time step", "s", dts[label], notes=note),
            row(
                f"projected {POINT_SECONDS:g} s point on 1 core",
                "h",
                point_h,
                target="<= 1/3 h (defaults, 4 d_p)" if defaults else "",
                notes=note,
            ),
            row(
                f"projected {MAP_POINTS}-point map on {MAP_CORES} cores",
                "h",
                [h * MAP_POINTS / MAP_CORES for h in point_h],
                target="<= 6 h (defaults, 4 d_p)" if defaults else "",
                notes=note + "; points concurrent, one per core",
            ),
        ]


# ---------------------------------------------------------------------------
# Output


def _print_table(rows: Sequence[dict[str, str]], out: Callable[[str], None]) -> None:
    columns = (
        "section",
        "case",
        "metric",
        "median",
        "min",
        "max",
        "spread_pct",
        "ratio",
        "target",
    )
    heads = {"spread_pct": "spread %", "ratio": "ratio"}
    cells = [[heads.get(c, c) for c in columns]] + [
        [
            r[c]
            + (f" {r['unit']}" if c == "median" and r["unit"] not in ("-", "") else "")
            for c in columns
        ]
        for r in rows
    ]
    widths = [max(len(row[i]) for row in cells) for i in range(len(columns))]
    for i, row in enumerate(cells):
        out("  ".join(v.ljust(w) for v, w in zip(row, widths, strict=True)).rstrip())
        if i == 0:
            out("  ".join("-" * w for w in widths))


def _git_commit() -> str:
    proc = subprocess.run(
        ["git", "-C", str(TOP), "rev-parse", "--short", "HEAD"],
        capture_output=True,
        text=True,
        check=False,
    )
    return proc.stdout.strip() or "unknown"


def main(argv: Sequence[str] | None = None) -> int:
    sections = ("step", "instructions", "scaling", "lambertW", "regime", "throughput")
    parser = argparse.ArgumentParser(
        prog="bench/run",
        description="cohesiveFoam benchmarks: prints a table and writes "
        "bench/results/<timestamp>.csv (see bench/README.md)",
    )
    parser.add_argument(
        "--quick", action="store_true", help="small meshes, few steps (< 5 min)"
    )
    parser.add_argument(
        "--repeats", type=int, default=3, help="repeats of every measurement (3)"
    )
    parser.add_argument(
        "--only",
        nargs="+",
        choices=sections,
        default=list(sections),
        help="sections to run (memory comes with step and scaling)",
    )
    parser.add_argument("--steps", type=int, help="time steps of the step-cost runs")
    parser.add_argument(
        "--scaling-steps", type=int, help="time steps of the scaling runs"
    )
    parser.add_argument(
        "--scaling-resolution", help="mesh of the scaling runs (coarse, fine, ...)"
    )
    parser.add_argument(
        "--workdir",
        type=Path,
        help="keep the cases here (default: a temporary directory)",
    )
    parser.add_argument(
        "--output", type=Path, help="CSV file (default bench/results/<timestamp>.csv)"
    )
    parser.add_argument("--verbose", action="store_true", help="print every command")
    args = parser.parse_args(argv)
    if args.repeats < 1:
        parser.error("--repeats must be at least 1")

    mode = QUICK if args.quick else FULL
    overrides: dict[str, object] = {}
    if args.steps:
        overrides["step_steps"] = args.steps
    if args.scaling_steps:
        overrides["scaling_steps"] = args.scaling_steps
    if args.scaling_resolution:
        overrides["scaling_resolution"] = args.scaling_resolution
    if overrides:
        mode = Mode(**{**mode.__dict__, **overrides})  # type: ignore[arg-type]

    stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
    output = args.output or BENCH / "results" / f"{stamp}.csv"
    tmp = None
    if args.workdir is None:
        tmp = tempfile.TemporaryDirectory(prefix="cohesiveFoam-bench-")
        work = Path(tmp.name)
    else:
        work = args.workdir.resolve()
        work.mkdir(parents=True, exist_ok=True)
    bench = Bench(work, args.verbose)
    load_start = os.getloadavg()
    started = time.perf_counter()
    rows: list[Row] = []
    try:
        peaks_2d: dict[str, float] = {}
        if "step" in args.only:
            peaks_2d = section_step(bench, mode, args.repeats, rows)
        if "instructions" in args.only:
            section_instructions(bench, mode, rows)
        if "scaling" in args.only:
            section_scaling(bench, mode, args.repeats, rows, peaks_2d)
        if "lambertW" in args.only:
            section_lambertw(bench, mode, args.repeats, rows)
        if "regime" in args.only:
            section_regime(bench, mode, args.repeats, rows)
        if "throughput" in args.only:
            section_throughput(bench, mode, args.repeats, rows)
    finally:
        if tmp is not None:
            tmp.cleanup()
    load_end = os.getloadavg()
    elapsed = time.perf_counter() - started
    meta = (
        f"mode {mode.name}; commit {_git_commit()}; {os.cpu_count()} cores; "
        f"load average (1 min) {load_start[0]:.2f} at start, {load_end[0]:.2f} at end"
    )
    rows.append(
        Row(
            "meta",
            "suite",
            "load average at start (1 min)",
            "-",
            samples=[load_start[0]],
            notes=meta,
        )
    )
    rows.append(
        Row(
            "meta",
            "suite",
            "load average at end (1 min)",
            "-",
            samples=[load_end[0]],
            notes=meta,
        )
    )
    rows.append(Row("meta", "suite", "elapsed", "s", samples=[elapsed], notes=meta))

    table = [r.fields() for r in rows]
    output.parent.mkdir(parents=True, exist_ok=True)
    with open(output, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=CSV_FIELDS)
        writer.writeheader()
        writer.writerows(table)
    print(f"cohesiveFoam benchmarks ({meta}; repeats {args.repeats})")
    _print_table(table, print)
    print(f"written: {output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
