"""cohesiveTwoPhaseEulerFoam (issue 4), fast cases: equality with stock
twoPhaseEulerFoam without cohesion, restart continuity, the time-step log
and the divergence guard on the stock fluidisedBed; serial versus
METIS-parallel agreement on the reference bed (liBed2D) and, for the
schemes, on the fluidisedBed.  The 2 s regime-point runs are measurements
(bench/, docs/throughput.md), not tests."""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFieldFile, FoamFile

from conftest import STOCK_TUTORIALS, TOP, Runner, copy_case

TURB = "constant/turbulenceProperties.particles"
DT = 2e-4  # the stock case's fixed time step


def set_entry(foam: Runner, case: Path, file: str, entry: str, value: str) -> None:
    foam(["foamDictionary", "-entry", entry, "-set", value, case / file])


def add_entry(foam: Runner, case: Path, file: str, entry: str, value: str) -> None:
    foam(["foamDictionary", "-entry", entry, "-add", value, case / file])


def stock_case(foam: Runner, dst: Path, steps: int, write_every: int) -> Path:
    case = copy_case(
        STOCK_TUTORIALS / "multiphase/twoPhaseEulerFoam/RAS/fluidisedBed", dst
    )
    foam(["blockMesh"], cwd=case, log="log.blockMesh")
    for name in ("alpha.air", "alpha.particles"):
        shutil.copy(case / "0" / f"{name}.orig", case / "0" / name)
    foam(["setFields"], cwd=case, log="log.setFields")
    control = "system/controlDict"
    set_entry(foam, case, control, "endTime", f"{steps * DT:.6g}")
    set_entry(foam, case, control, "writeControl", "timeStep")
    set_entry(foam, case, control, "writeInterval", str(write_every))
    set_entry(foam, case, control, "writePrecision", "17")
    set_entry(foam, case, control, "timePrecision", "12")
    # the stock case's fieldAverage would restart its averages differently
    set_entry(foam, case, control, "functions", "{}")
    return case


def make_cohesive(foam: Runner, case: Path, coeffs: str) -> None:
    set_entry(foam, case, TURB, "RAS/RASModel", "cohesiveKineticTheory")
    add_entry(foam, case, TURB, "RAS/kineticTheoryCoeffs/cohesionModel", "Gu")
    add_entry(foam, case, TURB, "RAS/kineticTheoryCoeffs/writeDiagnostics", "on")
    add_entry(foam, case, TURB, "RAS/kineticTheoryCoeffs/GuCoeffs", coeffs)
    add_entry(
        foam,
        case,
        "system/controlDict",
        "libs",
        '("libcohesiveKineticTheoryModels.so")',
    )


def tighten_solvers(case: Path) -> None:
    """Converge every linear solver to round-off: a perturbation at round-off
    level (another domain decomposition, a restart) then stays at round-off
    instead of moving the result by the solver tolerance."""
    solution = FoamFile(case / "system/fvSolution")
    for solver in solution["solvers"]:
        for key, value in (("tolerance", 1e-12), ("relTol", 0), ("maxIter", 500)):
            solution["solvers", solver, key] = value


def field(case: Path, time: str, name: str) -> np.ndarray:
    return np.asarray(FoamFile(case / time / name)["internalField"], dtype=float)


def rel_diff(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(a)), 1e-300))


def mpirun(n: int) -> list[str]:
    args = ["mpirun", "-np", str(n), "--oversubscribe"]
    return args + (["--allow-run-as-root"] if os.geteuid() == 0 else [])


def test_same_as_stock_without_cohesion(foam: Runner, tmp_path: Path) -> None:
    stock = stock_case(foam, tmp_path / "stock", 50, 50)
    ours = copy_case(stock, tmp_path / "ours")
    foam(["twoPhaseEulerFoam"], cwd=stock, log="log.twoPhaseEulerFoam")
    log = foam(
        ["cohesiveTwoPhaseEulerFoam"], cwd=ours, log="log.cohesiveTwoPhaseEulerFoam"
    ).stdout
    assert "Tension Courant Number max: 0 " in log
    t = "0.01"
    for name in ("alpha.particles", "U.particles", "U.air", "Theta.particles", "p"):
        assert rel_diff(field(stock, t, name), field(ours, t, name)) <= 1e-10, name


GU = "{ N_Bo 960; alphaCoh1 5e-2; }"


LIBED2D = TOP / "tutorials/cohesiveFluidisedBed/liBed2D"


def reference_bed(
    foam: Runner,
    dst: Path,
    steps: int,
    dt: float,
    statistics: bool = False,
    average_start: float = 0,
) -> Path:
    """The liBed2D tutorial (Gu, N_Bo and alpha_coh,1 of its
    constant/cohesionParameters) on the preview mesh, fixed time step,
    written at the end only, solvers converged to round-off; without
    function objects, or with the tutorial's (statistics from
    average_start)."""
    case = copy_case(LIBED2D, dst)
    options = "resolution preview;\n" + (
        f"averageStart {average_start:g};\n" if statistics else ""
    )
    (case / "system/runOptions").write_text(options)
    shutil.copytree(case / "0.orig", case / "0")
    foam(["blockMesh"], cwd=case, log="log.blockMesh")
    foam(["setFields"], cwd=case, log="log.setFields")
    control = "system/controlDict"
    for name, value in (
        ("adjustTimeStep", "no"),
        ("deltaT", f"{dt:g}"),
        ("endTime", f"{steps * dt:.6g}"),
        ("writeControl", "timeStep"),
        ("writeInterval", str(steps)),
        ("writePrecision", "17"),
        ("timePrecision", "12"),
        *([] if statistics else [("functions", "{}")]),
    ):
        set_entry(foam, case, control, name, value)
    tighten_solvers(case)
    return case


def decompose_metis(foam: Runner, case: Path) -> None:
    (case / "system/decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary;"
        " object decomposeParDict; }\nnumberOfSubdomains 2;\nmethod metis;\n"
    )
    log = foam(["decomposePar"], cwd=case, log="log.decomposePar").stdout
    assert "Selecting decompositionMethod metis" in log


def run_parallel(foam: Runner, case: Path, solver: str) -> None:
    foam([*mpirun(2), solver, "-parallel"], cwd=case, log="log.parallel")
    foam(["reconstructPar", "-latestTime"], cwd=case, log="log.reconstructPar")


PARALLEL_STEPS, PARALLEL_DT = 20, 2e-5


@pytest.fixture(scope="module")
def serial_and_parallel(
    foam: Runner, tmp_path_factory: pytest.TempPathFactory
) -> tuple[Path, Path]:
    """20 cohesive steps of the reference bed, serial and on 2 METIS ranks."""
    root = tmp_path_factory.mktemp("parallel")
    serial = reference_bed(foam, root / "serial", PARALLEL_STEPS, PARALLEL_DT)
    # the stock energy path (the tutorial's solveEnergy no differs by 5e-8
    # in U.particles after 20 steps, an open question: docs/throughput.md)
    set_entry(foam, serial, "system/fvSolution", "PIMPLE/solveEnergy", "yes")
    parallel = copy_case(serial, root / "parallel")
    foam(["cohesiveTwoPhaseEulerFoam"], cwd=serial, log="log.serial")
    decompose_metis(foam, parallel)
    run_parallel(foam, parallel, "cohesiveTwoPhaseEulerFoam")
    return serial, parallel


@pytest.mark.parallel
def test_serial_and_metis_parallel_agree(
    foam: Runner, serial_and_parallel: tuple[Path, Path]
) -> None:
    """alpha and U to a relative 1e-8 after 20 steps.  The particle velocity
    is compared where the kinetic theory models the particles
    (alpha.particles >= its residualAlpha): below that it is the velocity of
    a phase that is not there, set by the drag alone; the particle momentum
    alpha U is compared everywhere."""
    serial, parallel = serial_and_parallel
    t = f"{PARALLEL_STEPS * PARALLEL_DT:.6g}"
    turb = "constant/turbulenceProperties.particles"
    residual = float(
        foam(
            ["foamDictionary", "-entry", "RAS/kineticTheoryCoeffs/residualAlpha"]
            + ["-value", serial / turb]
        ).stdout
    )
    alpha_s = field(serial, t, "alpha.particles")
    alpha_p = field(parallel, t, "alpha.particles")
    u_s = field(serial, t, "U.particles")
    u_p = field(parallel, t, "U.particles")
    present = alpha_s >= residual
    diffs = {
        "alpha.particles": rel_diff(alpha_s, alpha_p),
        "U.air": rel_diff(field(serial, t, "U.air"), field(parallel, t, "U.air")),
        "U.particles (present)": float(
            np.max(np.abs(u_s - u_p)[present]) / np.max(np.abs(u_s))
        ),
        "alpha U.particles": rel_diff(alpha_s[:, None] * u_s, alpha_p[:, None] * u_p),
    }
    for name, diff in diffs.items():
        print(f"serial vs parallel {name}: {diff:.3e}")
        # measured 2.0e-12, 2.5e-10, 4.3e-9 and 4.1e-10
        assert diff <= 1e-8, name
    # the solids inventory is the same to round-off
    assert abs(alpha_s.sum() - alpha_p.sum()) <= 1e-12 * alpha_s.sum()
    # the case is not trivial: most of the particle cells are present, and
    # the cohesion is active
    assert present.sum() > 0.4 * present.size
    assert (field(serial, t, "pTensile.particles") < 0).any()


@pytest.mark.parallel
def test_consistent_schemes_make_decomposition_invisible(
    foam: Runner, tmp_path: Path
) -> None:
    """Why the tutorials use the consistent* schemes: on the stock
    fluidisedBed one step with OpenFOAM's limitedLinear/vanLeer differs by
    1e-4 (U) between 1 and 2 ranks, because the limiter of a face where the
    field is flat follows the sign of round-off and the two sides of a
    processor face disagree; with the consistent schemes it is round-off."""
    diffs = {}
    for variant in ("stock", "consistent"):
        serial = stock_case(foam, tmp_path / variant / "serial", 1, 1)
        tighten_solvers(serial)
        if variant == "consistent":
            schemes = serial / "system/fvSchemes"
            text = schemes.read_text()
            for name in ("limitedLinearV", "limitedLinear", "vanLeer"):
                text = text.replace(
                    f"Gauss {name}", f"Gauss consistent{name[0].upper()}{name[1:]}"
                )
            schemes.write_text(text)
            assert text.count("Gauss consistent") == 9
        parallel = copy_case(serial, tmp_path / variant / "parallel")
        foam(["cohesiveTwoPhaseEulerFoam"], cwd=serial, log="log.serial")
        decompose_metis(foam, parallel)
        run_parallel(foam, parallel, "cohesiveTwoPhaseEulerFoam")
        t = f"{DT:g}"
        diffs[variant] = max(
            rel_diff(field(serial, t, name), field(parallel, t, name))
            for name in ("alpha.particles", "U.particles", "U.air", "Theta.particles")
        )
        print(f"{variant} schemes, one step, serial vs parallel: {diffs[variant]:.3e}")
    # measured 2.4e-3 and 1.2e-10
    assert diffs["stock"] > 1e-5
    assert diffs["consistent"] <= 1e-8


def test_restart_continues_exactly(foam: Runner, tmp_path: Path) -> None:
    full = stock_case(foam, tmp_path / "full", 40, 20)
    make_cohesive(foam, full, GU)
    tighten_solvers(full)
    restarted = copy_case(full, tmp_path / "restarted")
    foam(["cohesiveTwoPhaseEulerFoam"], cwd=full, log="log.full")

    set_entry(foam, restarted, "system/controlDict", "endTime", f"{20 * DT:.6g}")
    foam(["cohesiveTwoPhaseEulerFoam"], cwd=restarted, log="log.first")
    assert (restarted / "0.004" / "pPrimeByA").is_file()
    set_entry(foam, restarted, "system/controlDict", "endTime", f"{40 * DT:.6g}")
    set_entry(foam, restarted, "system/controlDict", "startFrom", "latestTime")
    log = foam(["cohesiveTwoPhaseEulerFoam"], cwd=restarted, log="log.second").stdout
    assert "Reading pPrimeByA" in log
    assert "Reading thermo:rho.air for an exact restart" in log

    t = "0.008"
    worst = 0.0
    for name in ("alpha.particles", "U.particles", "U.air", "Theta.particles", "p_rgh"):
        diff = rel_diff(field(full, t, name), field(restarted, t, name))
        worst = max(worst, diff)
        assert diff <= 1e-10, (name, diff)
    print(f"restart: max relative difference {worst:.3e}")


def test_time_step_log_names_the_limit(foam: Runner, tmp_path: Path) -> None:
    case = stock_case(foam, tmp_path / "adjust", 0, 1000)
    make_cohesive(foam, case, GU)
    control = "system/controlDict"
    set_entry(foam, case, control, "endTime", "0.004")
    set_entry(foam, case, control, "adjustTimeStep", "yes")
    set_entry(foam, case, control, "maxCo", "0.9")
    set_entry(foam, case, control, "maxDeltaT", "5e-4")
    add_entry(foam, case, control, "maxAlphaCo", "0.05")
    log = foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.run").stdout
    limits = [
        line.split()[-1] for line in log.splitlines() if line.startswith("deltaT = ")
    ]
    assert limits and set(limits) <= {
        "maxCo",
        "maxAlphaCo",
        "maxTensionCo",
        "maxDeltaT",
        "growth",
    }
    assert "maxAlphaCo" in limits
    alpha_co = [
        float(line.split()[4])
        for line in log.splitlines()
        if line.startswith("Phase-fraction Courant Number max:")
    ]
    # once limited, the phase-fraction Courant number stays near its bound
    assert max(alpha_co[len(alpha_co) // 2 :]) <= 0.05 * 1.25


def test_divergence_guard_stops_cleanly(foam: Runner, tmp_path: Path) -> None:
    # 10 good steps written at 0.002 s, then absurd tension at a 5x time step
    case = stock_case(foam, tmp_path / "diverge", 10, 10)
    make_cohesive(foam, case, GU)
    foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.good")
    assert (case / "0.002" / "alpha.particles").is_file()
    set_entry(
        foam,
        case,
        TURB,
        "RAS/kineticTheoryCoeffs/GuCoeffs",
        "{ N_Bo 3840; alphaCoh1 30; }",
    )
    control = "system/controlDict"
    set_entry(foam, case, control, "startFrom", "latestTime")
    set_entry(foam, case, control, "deltaT", "1e-3")
    set_entry(foam, case, control, "endTime", "0.1")
    set_entry(foam, case, control, "writeInterval", "50")
    proc = foam(
        ["cohesiveTwoPhaseEulerFoam"],
        cwd=case,
        log="log.diverge",
        check=False,
        timeout=900,
    )
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    # which field, where and when
    assert "divergenceGuard: field alpha.particles" in out, out[-3000:]
    assert " in cell " in out and " at time " in out
    assert "Divergence: alpha.particles" in out
    # the last good time step is on disk, complete, finite and bounded
    written = out.split("writing the last good time step ")[1].split()[0]
    assert float(written) > 0.002
    for name in (
        "alpha.particles",
        "U.particles",
        "U.air",
        "p",
        "p_rgh",
        "Theta.particles",
    ):
        values = field(case, written, name)
        assert np.all(np.isfinite(values)), name
    alpha = field(case, written, "alpha.particles")
    assert alpha.max() <= 0.62 + 1e-2 and alpha.min() >= -1e-2  # the tolerance
    # the broken step is not written, and nothing written before was lost
    failed = f"{float(written) + 1e-3:.12g}"
    assert not (case / failed).exists()
    assert (case / "0.002" / "alpha.particles").is_file()


def test_divergence_guard_stops_on_a_nan(foam: Runner, tmp_path: Path) -> None:
    """A NaN in the gas velocity (written in binary, the only way to put one
    in a field file), floating-point traps off: the NaN reaches the pressure
    equation in the first corrector, where the guard stops the run with the
    field's name; no time directory is written over the start."""
    case = stock_case(foam, tmp_path / "nan", 5, 5)
    velocity = FoamFieldFile(case / "0/U.air")
    u = np.tile(np.array([0.0, 0.25, 0.0]), (6000, 1))
    u[100, 1] = np.nan
    velocity.format = "binary"
    velocity.internal_field = u
    # the boundary values may not refer to a binary internal field
    raw = (case / "0/U.air").read_bytes()
    (case / "0/U.air").write_bytes(
        raw.replace(b"$internalField", b"uniform (0 0.25 0)")
    )
    untrapped = Runner({**foam.env, "FOAM_SIGFPE": "false"})
    proc = untrapped(
        ["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.nan", check=False
    )
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert re.search(r"divergenceGuard: field (p_rgh|p|U\.\w+) is not finite", out), (
        out[-3000:]
    )
    assert "(time step 1)" in out
    assert "the last good time step 0 is the start time" in out
    times = [d.name for d in case.iterdir() if re.fullmatch(r"[0-9.e+-]+", d.name)]
    assert times == ["0"]


# -- Strict input, honest restarts, a restartable last good time (issue 14) --


def fatal_run(foam: Runner, case: Path, log: str) -> str:
    """Run the solver, expecting a fatal input error (no crash)."""
    proc = foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log=log, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out[-2000:]
    assert "FOAM FATAL" in out, out[-2000:]
    for crash in ("sigFpe::sigHandler", "printStack", "sigSegv"):
        assert crash not in out, out[-3000:]
    return out


KT = "RAS/kineticTheoryCoeffs"
KT_BAD_INPUTS = [
    # (entry, value or None to remove, expected words of the message)
    ("cohesionModel", None, ["Entry 'cohesionModel' is missing", "(Gu none)"]),
    ("cohesionmodel", "Gu", ["'cohesionmodel'", "did you mean 'cohesionModel'?"]),
    ("writeDiagnostic", "on", ["did you mean", "writeDiagnostics"]),
    ("GuCoeffs/alphacoh1", "0.5", ["'alphacoh1'", "did you mean 'alphaCoh1'?"]),
    ("alphaMax", "1.5", ["'alphaMax' = 1.5", "alphaMax > 0 and alphaMax < 1"]),
    ("e", "1.2", ["'e' = 1.2", "e >= 0 and e <= 1"]),
    ("alphaMinFriction", "0.7", ["alphaMinFriction < 0.62 (alphaMax)"]),
    ("residualAlpha", "0", ["residualAlpha > 0"]),
    ("maxNut", "-1", ["maxNut > 0"]),
    ("JohnsonJacksonCoeffs/phi", "95", ["'phi' = 95", "phi < 90", "degrees"]),
    ("JohnsonJacksonCoeffs/alphaDeltaMin", "0", ["alphaDeltaMin > 0"]),
]


@pytest.mark.parametrize(("entry", "value", "words"), KT_BAD_INPUTS)
def test_kinetic_theory_input_checks(
    foam: Runner, tmp_path: Path, entry: str, value: str | None, words: list[str]
) -> None:
    """Before: each of these ran (a missing or misspelled cohesionModel as
    'none', a misspelled coefficient with its default, alphaMax 1.5 ...)."""
    case = stock_case(foam, tmp_path / "case", 1, 1)
    make_cohesive(foam, case, GU)
    target = case / TURB
    if value is None or entry == "cohesionmodel":
        foam(["foamDictionary", "-entry", f"{KT}/cohesionModel", "-remove", target])
    if value is not None:
        foam(["foamDictionary", "-entry", f"{KT}/{entry}", "-set", value, target])
    out = fatal_run(foam, case, "log.bad")
    assert "turbulenceProperties.particles" in out
    for word in words:
        assert word in out, (word, out[-2000:])
    assert sorted(d.name for d in case.iterdir() if d.name[0].isdigit()) == ["0"]


TIME_BAD_INPUTS = [
    # (entry, value, adjustTimeStep, expected range)
    ("deltaT", "-2e-4", "no", "deltaT > 0"),
    ("deltaT", "0", "no", "deltaT > 0"),
    ("deltaT", "0", "yes", "deltaT > 0"),
    ("maxDeltaT", "0", "yes", "maxDeltaT > 0"),
    ("maxDeltaT", "-1", "no", "maxDeltaT > 0"),
    ("maxCo", "0", "yes", "maxCo > 0"),
    ("maxCo", "-0.5", "no", "maxCo > 0"),
    ("maxAlphaCo", "0", "yes", "maxAlphaCo > 0"),
    ("maxTensionCo", "-1", "yes", "maxTensionCo > 0"),
    ("writeInterval", "0", "no", "writeInterval > 0"),
]


@pytest.mark.parametrize(("entry", "value", "adjust", "valid"), TIME_BAD_INPUTS)
def test_time_control_checks(
    foam: Runner, tmp_path: Path, entry: str, value: str, adjust: str, valid: str
) -> None:
    """Before: a negative deltaT ran backwards, deltaT 0 ended in a
    floating-point exception, maxDeltaT 0 or maxCo <= 0 ... were accepted.
    Now each is an error naming the entry, the file and the valid range,
    before the first time step."""
    case = stock_case(foam, tmp_path / "case", 2, 2)
    control = "system/controlDict"
    set_entry(foam, case, control, "adjustTimeStep", adjust)
    set_entry(foam, case, control, "writeControl", "adjustableRunTime")
    set_entry(foam, case, control, "writeInterval", f"{2 * DT:g}")
    if entry in ("maxAlphaCo", "maxTensionCo"):
        add_entry(foam, case, control, entry, value)
    else:
        set_entry(foam, case, control, entry, value)
    out = fatal_run(foam, case, "log.bad")
    assert f"Entry '{entry}' = {float(value):g}" in out, out[-2000:]
    assert "controlDict" in out and valid in out, out[-2000:]
    assert "\nTime = " not in out  # before the first time step
    assert sorted(d.name for d in case.iterdir() if d.name[0].isdigit()) == ["0"]


def test_no_spurious_warnings(foam: Runner, tmp_path: Path) -> None:
    """Before: every run of the tutorials printed 'Entry X is not a
    dictionary' for each plain entry of 'functions' (averageStart and the
    run options that system/cohesiveStatistics includes there)."""
    case = reference_bed(foam, tmp_path / "bed", 2, 1e-5)
    control = "system/controlDict"
    shutil.copy(LIBED2D / "system/controlDict", case / control)
    (case / "system/runOptions").write_text(
        "resolution preview; endTime 2e-05; averageStart 1e-05;\n"
    )
    for name, value in (("adjustTimeStep", "no"), ("deltaT", "1e-5")):
        set_entry(foam, case, control, name, value)
    # the statistics are there, from the run option's averageStart
    start = foam(
        ["foamDictionary", "-entry", "functions/bedStatistics/timeStart"]
        + ["-value", case / control]
    ).stdout
    assert float(start) == 1e-5
    proc = foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.run")
    out = proc.stdout + proc.stderr
    assert out.count("\nTime = ") == 2
    assert "is not a dictionary" not in out, out[:5000]
    # no warning at all, but the environment's (the test's working
    # directory is not $PWD)
    assert out.count("FOAM Warning") == out.count("PWD is not the cwd()"), out[:5000]


def test_restart_without_carried_state_warns(foam: Runner, tmp_path: Path) -> None:
    """Before: a restart without pPrimeByA (or nuCoh, gs0, he, ...) went on
    silently, inexactly.  Now each missing file is named with what it
    changes; a complete restart has no warning."""
    case = stock_case(foam, tmp_path / "case", 2, 2)
    make_cohesive(foam, case, GU)
    foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.first")
    control = "system/controlDict"
    set_entry(foam, case, control, "startFrom", "latestTime")
    set_entry(foam, case, control, "endTime", f"{3 * DT:.6g}")
    t = f"{2 * DT:g}"
    complete = copy_case(case, tmp_path / "complete")
    log = foam(["cohesiveTwoPhaseEulerFoam"], cwd=complete, log="log.second").stdout
    assert "restart from time" not in log
    for name in ("pPrimeByA", "nuCoh.particles", "gs0.particles", "e.air"):
        (case / t / name).unlink()
    proc = foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.second")
    out = proc.stdout + proc.stderr
    for name, consequence in (
        ("pPrimeByA", "implicit phase pressure"),
        ("nuCoh.particles", "cohesive viscosity"),
        ("gs0.particles", "radial distribution"),
        ("e.air", "energy is recomputed"),
    ):
        line = next((x for x in out.splitlines() if f'{t}/{name}":' in x), None)
        assert line is not None, (name, out[:6000])
        assert f"restart from time {t} without" in line
        assert consequence in line, line
    warned = {x for x in out.splitlines() if "does not continue exactly" in x}
    assert len(warned) == 4, warned


# The reference bed at a fixed time step far too large for it runs until the
# guard stops it, within DIVERGENT_STEPS (written at the end only)
DIVERGENT_STEPS = 1000


def written_files(time_dir: Path) -> set[str]:
    return {str(p.relative_to(time_dir)) for p in time_dir.rglob("*") if p.is_file()}


def diverge_then_write_normally(
    foam: Runner, case: Path, reference: Path, dt: float
) -> tuple[str, str, set[str]]:
    """Run case (a fixed step dt) until the guard stops it, then reference
    (a copy made before) to the guard's last good time, written there by a
    normal write: the guard's output, that time and the normal write's
    files."""
    proc = foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.diverge", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "Divergence: " in out, out[-3000:]
    last = out.split("writing the last good time step ")[1].split()[0]
    assert "is written (complete" in out
    steps = round(float(last) / dt)
    assert steps >= 1
    set_entry(foam, reference, "system/controlDict", "endTime", last)
    set_entry(foam, reference, "system/controlDict", "writeInterval", str(steps))
    foam(["cohesiveTwoPhaseEulerFoam"], cwd=reference, log="log.reference")
    return out, last, written_files(reference / last)


def restart_one_step(foam: Runner, case: Path, last: str) -> str:
    """One step of 1e-5 s from latestTime, which must be last; its log."""
    control = "system/controlDict"
    set_entry(foam, case, control, "startFrom", "latestTime")
    set_entry(foam, case, control, "deltaT", "1e-5")
    set_entry(foam, case, control, "endTime", f"{float(last) + 1e-5:.12g}")
    log = foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.restart").stdout
    assert log.count("\nTime = ") == 1
    return log


def test_divergence_guard_writes_a_complete_time(foam: Runner, tmp_path: Path) -> None:
    """Before: after 'adjustTimeStep no; deltaT 3e-3' the guard reported the
    last good time step as written, but it held 9 of the 35 files of a time
    and no uniform/time: the restart from it failed, and it hid the last
    complete time from latestTime.  Now it holds what a normal write holds,
    and the run restarts from it."""
    dt = 3e-3
    case = reference_bed(foam, tmp_path / "bed", DIVERGENT_STEPS, dt)
    reference = copy_case(case, tmp_path / "reference")
    # a normal write of the same time: the same files
    _, last, expected = diverge_then_write_normally(foam, case, reference, dt)
    assert "uniform/time" in expected
    # Ur = U1 - U2 included, which the stock write.H derives for viewing
    assert "Ur" in expected
    assert written_files(case / last) == expected
    for name in ("alpha.particles", "U.particles", "p_rgh", "T.particles", "Ur"):
        assert rel_diff(field(case, last, name), field(reference, last, name)) == 0

    # latestTime is that time, and the run continues from it (smaller step)
    log = restart_one_step(foam, case, last)
    assert "restart from time" not in log
    assert "Reading pPrimeByA" in log


@pytest.mark.parametrize("average_start", [0, 1], ids=["sampling", "before-window"])
def test_divergence_guard_writes_the_statistics_state(
    foam: Runner, tmp_path: Path, average_start: float
) -> None:
    """Before: with the tutorial's statistics the guard's last good time held
    the fields, uniform/time and the function-object state file, but not the
    state fields and snapshots that each statistics object writes after its
    sample of a write time (bedStatistics:alphaMean, agglomerates:trackID,
    ... : 10 files fewer than a write), although the message said
    "complete".  The study tool then set the time aside as incomplete
    (screening point (960, 0.3) at 1.74774 s), and a restart from it would
    have lost the averages.  Now the time holds what a normal write of that
    step holds, value for value, and the statistics restart from it.
    Before the statistics' window (averageStart 1 s, the bed diverges in
    its first steps) a normal write holds no state of theirs (OpenFOAM's
    timeControl does not run them), and neither does the guard's."""
    dt = 3e-3
    case = reference_bed(
        foam,
        tmp_path / "bed",
        DIVERGENT_STEPS,
        dt,
        statistics=True,
        average_start=average_start,
    )
    reference = copy_case(case, tmp_path / "reference")
    out, last, expected = diverge_then_write_normally(foam, case, reference, dt)
    state_fields = sorted(
        n for n in expected if ":" in n and "/" not in n and not n.startswith("thermo:")
    )
    if average_start > 0:
        assert "statistics objects" not in out, out[-3000:]
        assert not state_fields
        assert written_files(case / last) == expected
        return
    assert "with the state of 6 statistics objects" in out, out[-3000:]
    assert "bedStatistics:alphaMean" in state_fields
    assert "agglomerates:trackID" in state_fields
    assert "uniform/functionObjects/functionObjectProperties" in expected
    assert written_files(case / last) == expected
    for name in [*state_fields, "agglomerateID"]:
        assert rel_diff(field(case, last, name), field(reference, last, name)) == 0, (
            name
        )
    properties = "uniform/functionObjects/functionObjectProperties"
    state = FoamFile(case / last / properties).as_dict()
    assert state == FoamFile(reference / last / properties).as_dict()

    # the statistics continue from that state (a missing one is fatal)
    log = restart_one_step(foam, case, last)
    for name in ("bedStatistics:alphaMean", "agglomerates:trackID"):
        assert f"restarting from {name} of time {last}" in log, log[-3000:]


def test_divergence_guard_checks_the_thermodynamic_state(
    foam: Runner, tmp_path: Path
) -> None:
    """Before: alpha_coh,1 1e12 in the tutorial (its adjustable time step)
    ended in an abort with a stack trace ("Negative initial temperature
    T0"): the second corrector's energy equation left T.particles at
    -1.7e6 K and the third one's inversion aborted on it.  Now the guard
    names the field after that corrector."""
    case = copy_case(LIBED2D, tmp_path / "bed")
    (case / "system/runOptions").write_text(
        "resolution preview; alphaCoh1 1e12; endTime 1e-4;\n"
    )
    shutil.copytree(case / "0.orig", case / "0")
    foam(["blockMesh"], cwd=case, log="log.blockMesh")
    foam(["setFields"], cwd=case, log="log.setFields")
    set_entry(foam, case, "system/controlDict", "functions", "{}")
    # the energy equations are what breaks T (the tutorial skips them)
    set_entry(foam, case, "system/fvSolution", "PIMPLE/solveEnergy", "yes")
    proc = foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.run", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "Negative initial temperature" not in out, out[-3000:]
    assert "printStack" not in out, out[-3000:]
    assert "divergenceGuard: field T.particles = " in out, out[-3000:]
    assert "is not > 0 (a non-physical thermodynamic state)" in out
    assert "Divergence: T.particles" in out
    assert "the last good time step 0 is the start time" in out
    times = [d.name for d in case.iterdir() if re.fullmatch(r"[0-9.e+-]+", d.name)]
    assert times == ["0"]
