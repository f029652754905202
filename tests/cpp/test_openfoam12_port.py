"""The OpenFOAM-12 port (issue 17, item 2): libcohesiveKineticTheoryModels
built by src/multiphaseEuler/Allwmake in OpenFOAM-12's environment.

- the closures (Lambert W, cohesion models none and Gu with its switches)
  are the v1912 sources: Test-cohesionModels, built on both platforms from
  one source, prints the same rows;
- the RAS model cohesiveKineticTheory with cohesionModel none gives
  OpenFOAM-12's stock kineticTheory bit for bit (its fluidisedBed
  tutorial, a few time steps);
- with Gu it runs, changes the bed, writes the diagnostics, and a run
  without the Theta source (constant/fvModels) is a fatal error;
- the solver module cohesiveMultiphaseEuler (libcohesiveMultiphaseEuler):
  selected by foamRun -solver, it runs the tutorial with the implicit phase
  pressure serially and on 2 ranks (agreeing to a stated tolerance), its
  maxTensionCo limits the time step, its divergence guard writes the last
  good time step complete and exits non-zero, and with cohesionModel none
  it is stock multiphaseEuler + kineticTheory bit for bit.

Skipped, with one line saying how to build it, when the OpenFOAM-12
platform is not built.  Nothing here runs on v1912 beyond one build of
Test-cohesionModels (made by ./Allwmake).
"""

from __future__ import annotations

import filecmp
import re
import shutil
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest
import test_cohesionModels as tcm
from foamlib import FoamFile
from test_solver import TURB, reference_bed, set_entry

from conftest import TOP, Runner, copy_case, of12, of12_has

APP = TOP / "tests/apps/Test-cohesionModels"
STEPS = 10  # time steps of the fluidisedBed runs
# The states of tests/cpp/test_cohesionModels.py plus both sides of eps_c
STATES = [*tcm.STATES, (0.6, 1e-3, 1.0), (0.61, 1e-3, 1.0)]
SWITCHES = {
    # tau_y = 0: x = a_w rho Theta/tau_small must stay finite on both
    # platforms (OpenFOAM-12's VSMALL is DBL_MIN, v1912's 1e-300)
    "no-cohesion": "N_Bo 0;",
    "winitzki": "N_Bo 960; alphaCoh1 5e-2;",
    "exact-unlimited": "N_Bo 960; alphaCoh1 5e-2; lambertW exact;"
    " jammingLimit unlimited;",
    "Fmax-prefactors": "Fmax 2e-6; alphaCoh1 1e-2; alphaCoh2 2e-2;"
    " alphaCoh3 0.5; aW 3; alphaA 0.45; alphaC 0.58; delta 1e-4;"
    " gammaDotSmall 1e-3; fPhiCoeffs (1e-3 4e-3 -2e-2 2.5e-2);"
    " shearStress total; cohesiveHeating on; dissipationTerm source;",
}


class Of12Runner(Runner):
    """Runner's interface, for commands in OpenFOAM-12's environment; bin
    (the OpenFOAM-12 build of Test-cohesionModels) comes first on PATH, the
    project's OpenFOAM-12 library directory on LD_LIBRARY_PATH."""

    def __init__(self, bin_dir: Path, lib_dir: Path) -> None:
        super().__init__({})
        self.bin_dir = bin_dir
        self.lib_dir = lib_dir

    def __call__(
        self,
        args: Sequence[str | object],
        cwd: Path | None = None,
        log: str | None = None,
        check: bool = True,
        stdin: str | None = None,
        timeout: float | None = 3600,
    ) -> object:
        proc = of12(
            "bash",
            "-c",
            'PATH="$1:$PATH" LD_LIBRARY_PATH="$2:$LD_LIBRARY_PATH" && shift 2'
            ' && exec "$@"',
            "_",
            str(self.bin_dir),
            str(self.lib_dir),
            *[str(a) for a in args],
            cwd=cwd,
        )
        if log is not None and cwd is not None:
            (Path(cwd) / log).write_text(proc.stdout + proc.stderr)
        if check and proc.returncode != 0:
            tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-40:])
            raise AssertionError(f"{args} exited {proc.returncode} in {cwd}:\n{tail}")
        return proc


@pytest.fixture(scope="module")
def of12_lib() -> Path:
    """libcohesiveKineticTheoryModels of OpenFOAM-12 (built, incrementally)."""
    of12_has(
        'test -f "$FOAM_LIBBIN/libmultiphaseEulerMomentumTransportModels.so"'
        ' -a -x "$FOAM_APPBIN/foamRun"',
        "multiphaseEuler not built",
    )
    proc = of12(str(TOP / "src/multiphaseEuler/Allwmake"))
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    lib = Path(proc.stdout.strip().splitlines()[-1].split("built ")[-1])
    assert lib.is_file(), proc.stdout
    return lib


@pytest.fixture(scope="module")
def of12_foam(of12_lib: Path, tmp_path_factory: pytest.TempPathFactory) -> Runner:
    """Test-cohesionModels built with OpenFOAM-12's wmake, outside the
    checkout, against the OpenFOAM-12 library."""
    work = tmp_path_factory.mktemp("of12closures")
    shutil.copytree(APP, work / APP.name, ignore=shutil.ignore_patterns("linux64*"))
    proc = of12(
        "bash",
        "-c",
        'export COHESIVEFOAM_DIR="$1" FOAM_USER_LIBBIN="$2" '
        'FOAM_USER_APPBIN="$3/bin" && cd "$3/$4" && wmake',
        "_",
        str(TOP),
        str(of12_lib.parent),
        str(work),
        APP.name,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return Of12Runner(work / "bin", of12_lib.parent)  # type: ignore[return-value]


@pytest.mark.parametrize("switches", sorted(SWITCHES))
def test_closures_equal_v1912(
    foam: Runner,
    of12_foam: Runner,
    tmp_path: Path,
    switches: str,
) -> None:
    alpha, theta, gd = (list(v) for v in zip(*STATES, strict=True))
    rows = {}
    for name, runner in (("v1912", foam), ("openfoam-12", of12_foam)):
        out = tcm.evaluate(
            runner, tmp_path / name, alpha, theta, gd, coeffs=SWITCHES[switches]
        )
        assert isinstance(out, dict)
        rows[name] = out
    for column in tcm.COLUMNS:
        # the same source and compiler: the same doubles
        assert list(rows["openfoam-12"][column]) == list(rows["v1912"][column]), column
    if switches != "no-cohesion":  # the comparison compares something
        assert rows["v1912"]["muCoh"].max() > 0


def test_openfoam12_unknown_cohesion_model(of12_foam: Runner, tmp_path: Path) -> None:
    out = tcm.evaluate(of12_foam, tmp_path, [0.3], model="Gus", check=False)
    assert isinstance(out, str)
    assert "Unknown cohesionModel type Gus" in out
    assert "2(Gu none)" in out


def test_openfoam12_gu_input_check(of12_foam: Runner, tmp_path: Path) -> None:
    out = tcm.evaluate(
        of12_foam, tmp_path, [0.3], coeffs="N_Bo 960; aw 2;", check=False
    )
    assert isinstance(out, str)
    assert "Unknown entry 'aw' (did you mean 'aW'?)" in out


# -- cohesiveKineticTheory in foamRun -solver multiphaseEuler ---------------


def stock_case(dst: Path, adjust: bool = False) -> Path:
    """OpenFOAM-12's fluidisedBed tutorial, STEPS fixed time steps, the last
    one written; adjust: its adjustable time step (maxCo 2, growth from
    2e-4 s) to the write time 2 ms instead."""
    tree = of12("bash", "-c", 'echo "$WM_PROJECT_DIR"').stdout.strip()
    shutil.copytree(Path(tree) / "tutorials/multiphaseEuler/fluidisedBed", dst)
    for phase in ("air", "particles"):
        shutil.copy(dst / f"0/alpha.{phase}.orig", dst / f"0/alpha.{phase}")
    control = dst / "system/controlDict"
    text = control.read_text()
    controls = (
        (
            ("endTime", "2e-3"),
            ("writeControl", "adjustableRunTime"),
            ("writeInterval", "2e-3"),
            ("adjustTimeStep", "yes"),
        )
        if adjust
        else (
            ("endTime", f"{STEPS * 2e-4:g}"),
            ("writeControl", "timeStep"),
            ("writeInterval", str(STEPS)),
            ("adjustTimeStep", "no"),
        )
    )
    for key, value in (*controls, ("deltaT", "2e-4"), ("writeFormat", "ascii")):
        text, n = re.subn(rf"^{key}\s+.*;", f"{key} {value};", text, flags=re.M)
        assert n == 1, key
    control.write_text(text)
    return dst


def cohesive_case(
    dst: Path, lib: Path, model: str, fv_model: bool = True, adjust: bool = False
) -> Path:
    """The stock case with cohesiveKineticTheory and cohesionModel model."""
    case = stock_case(dst, adjust)
    control = case / "system/controlDict"
    control.write_text(control.read_text() + f'\nlibs ("{lib}");\n')
    mt = case / "constant/momentumTransport.particles"
    text = mt.read_text()
    text = text.replace("model    kineticTheory;", "model    cohesiveKineticTheory;")
    extra = (
        "cohesionModel none;"
        if model == "none"
        else (
            "cohesionModel Gu; writeDiagnostics on;"
            " GuCoeffs { N_Bo 100; alphaCoh1 5e-2; }"
        )
    )
    text, n = re.subn(
        r"kineticTheoryCoeffs\n(\s*)\{",
        rf"cohesiveKineticTheoryCoeffs\n\1{{\n        {extra}",
        text,
    )
    assert n == 1 and "model    cohesiveKineticTheory;" in text
    mt.write_text(text)
    if fv_model:
        (case / "constant/fvModels").write_text(
            "FoamFile { format ascii; class dictionary; object fvModels; }\n"
            "cohesiveTheta\n{\n    type    cohesiveKineticTheorySource;\n"
            f'    libs    ("{lib}");\n    phase   particles;\n}}\n'
        )
    return case


def run(case: Path, check: bool = True, solver: str | None = None) -> str:
    for app in ("blockMesh", "setFields", "foamRun"):
        args = [app, "-solver", solver] if app == "foamRun" and solver else [app]
        proc = of12(*args, cwd=case, timeout=3600)
        (case / f"log.{app}").write_text(proc.stdout + proc.stderr)
        if proc.returncode != 0:
            assert not check, f"{app} failed in {case}:\n{proc.stdout[-3000:]}"
            return proc.stdout + proc.stderr
    return proc.stdout


@pytest.fixture(scope="module")
def stock_run(of12_lib: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    case = stock_case(tmp_path_factory.mktemp("of12stock") / "stock")
    run(case)
    return case / f"{STEPS * 2e-4:g}"


def test_none_equals_stock_bit_for_bit(
    of12_lib: Path, stock_run: Path, tmp_path: Path
) -> None:
    case = cohesive_case(tmp_path / "none", of12_lib, "none")
    log = run(case)
    assert "Selecting cohesionModel none" in log
    last = case / stock_run.name
    fields = sorted(p.name for p in stock_run.iterdir() if p.is_file())
    assert "Theta.particles" in fields and "U.particles" in fields
    assert sorted(p.name for p in last.iterdir() if p.is_file()) == fields
    match, mismatch, errors = filecmp.cmpfiles(stock_run, last, fields, shallow=False)
    assert not mismatch and not errors, (mismatch, errors)


@pytest.fixture(scope="module")
def stock_run_adjusted(
    of12_lib: Path, tmp_path_factory: pytest.TempPathFactory
) -> Path:
    case = stock_case(tmp_path_factory.mktemp("of12adjusted") / "stock", adjust=True)
    run(case)
    return case / "0.002"


@pytest.mark.parametrize("adjust", [False, True], ids=["fixed", "adjustable"])
def test_module_none_equals_stock_bit_for_bit(
    of12_lib: Path,
    stock_run: Path,
    stock_run_adjusted: Path,
    tmp_path: Path,
    adjust: bool,
) -> None:
    """cohesiveMultiphaseEuler with cohesionModel none against stock
    multiphaseEuler + kineticTheory (fluidisedBed, implicitPhasePressure
    yes; 10 fixed steps, or the adjustable step to 2 ms): every written
    file byte for byte, uniform/time too."""
    if adjust:
        stock_run = stock_run_adjusted
    case = cohesive_case(tmp_path / "module", of12_lib, "none", adjust=adjust)
    env = f'LD_LIBRARY_PATH="{of12_lib.parent}:$LD_LIBRARY_PATH"'
    for app in ("blockMesh", "setFields"):
        assert of12(app, cwd=case).returncode == 0, app
    proc = of12(
        "bash",
        "-c",
        f"{env} exec foamRun -solver cohesiveMultiphaseEuler",
        cwd=case,
        timeout=3600,
    )
    (case / "log.foamRun").write_text(proc.stdout + proc.stderr)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "implicitPhasePressure yes" in (case / "system/fvSolution").read_text()
    if adjust:  # the module's maxDeltaT() ran, found no tension
        assert "Tension Courant Number max: 0  min(pPrimef): 0" in proc.stdout
        assert "deltaT limited by" in proc.stdout
    else:  # adjustTimeStep no: not asked for a step
        assert "Tension Courant Number" not in proc.stdout
    last = case / stock_run.name
    files = sorted(
        str(p.relative_to(stock_run)) for p in stock_run.rglob("*") if p.is_file()
    )
    assert "uniform/time" in files and "alpha.particles" in files
    assert (
        sorted(str(p.relative_to(last)) for p in last.rglob("*") if p.is_file())
        == files
    )
    match, mismatch, errors = filecmp.cmpfiles(stock_run, last, files, shallow=False)
    assert not mismatch and not errors, (mismatch, errors)


def internal_values(path: Path) -> list[float]:
    text = path.read_text()
    m = re.search(
        r"internalField\s+nonuniform\s+List<scalar>\s*\d+\s*\(([^)]*)\)", text
    )
    assert m, f"no nonuniform internalField in {path}"
    return [float(v) for v in m.group(1).split()]


def test_gu_runs_and_changes_the_bed(
    of12_lib: Path, stock_run: Path, tmp_path: Path
) -> None:
    case = cohesive_case(tmp_path / "Gu", of12_lib, "Gu")
    log = run(case)
    assert "Selecting cohesionModel Gu" in log
    last = case / stock_run.name
    theta = internal_values(last / "Theta.particles")
    assert theta != internal_values(stock_run / "Theta.particles")
    p_tensile = internal_values(last / "pTensile.particles")
    assert max(p_tensile) <= 0 < -min(p_tensile)
    assert max(internal_values(last / "nuCoh.particles")) > 0
    assert (last / "Rtau.particles").is_file()
    # p_kt + p_fc (registered for the function objects): compressive
    p_compressive = internal_values(last / "pCompressive.particles")
    assert min(p_compressive) >= 0 < max(p_compressive)


def test_gu_without_the_theta_source_is_fatal(of12_lib: Path, tmp_path: Path) -> None:
    case = cohesive_case(tmp_path / "noSource", of12_lib, "Gu", fv_model=False)
    out = run(case, check=False)
    assert "was solved without its cohesive terms" in out
    assert "type    cohesiveKineticTheorySource;" in out
    assert "constant/fvModels" in out


# -- the tutorial ------------------------------------------------------------


def tutorial(tmp_path: Path, statistics: bool = True, **controls: str) -> Path:
    """A copy of liBed2D-openfoam-12 in the checkout's layout (its Allrun
    finds the libraries in ../../../platforms), with controls set in its
    system/controlDict; without statistics, no function objects."""
    top = tmp_path / "checkout"
    shutil.copytree(
        TOP / "tutorials/cohesiveFluidisedBed",
        top / "tutorials/cohesiveFluidisedBed",
        ignore=lambda _, names: [
            n for n in names if re.fullmatch(r"processor\d+|log\..*|[\d.e+-]+", n)
        ],
    )
    (top / "platforms").symlink_to(TOP / "platforms")
    (top / "etc").symlink_to(TOP / "etc")  # the statistics' templates
    case = top / "tutorials/cohesiveFluidisedBed/liBed2D-openfoam-12"
    control = case / "system/controlDict"
    text = control.read_text()
    if not statistics:
        assert text.count('#include "cohesiveStatistics"') == 1
        text = text.replace('#include "cohesiveStatistics"', "")
    for key, value in controls.items():
        text, n = re.subn(rf"^{key}\s+[^;]*;", f"{key} {value};", text, flags=re.M)
        if n == 0:  # before the runOptions, which may override it
            text = text.replace(
                "#includeIfPresent", f"{key} {value};\n#includeIfPresent"
            )
    control.write_text(text)
    return case


def allrun(case: Path, *options: str, check: bool = True) -> str:
    proc = of12("./Allrun", *options, cwd=case, timeout=3600)
    if check:
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return (case / "log.foamRun").read_text() if (case / "log.foamRun").exists() else ""


def test_tutorial_runs_a_few_steps(of12_lib: Path, tmp_path: Path) -> None:
    """liBed2D-openfoam-12 with Gu (N_Bo 960) on cohesiveMultiphaseEuler
    with implicitPhasePressure yes, serially, 0.5 ms: the end time is
    written, the diagnostics show tension and the statistics
    (system/cohesiveStatistics, from time 0 here) sampled every step, the
    packed bed's cells tensile (pTensile + pCompressive < 0)."""
    case = tutorial(tmp_path)
    log = allrun(case, "-endTime", "0.0005", "-averageStart", "0")
    assert "Selecting cohesionModel Gu" in log and log.rstrip().endswith("End")
    assert "tension-stable phase pressure of phase particles" in log
    assert re.search(
        r"implicitPhasePressure\s+yes;", (case / "system/fvSolution").read_text()
    )
    p_tensile = internal_values(case / "0.0005/pTensile.particles")
    assert min(p_tensile) < 0
    steps = log.count("\nTime = ")
    regime = case / "postProcessing/fluidizationRegime/0/regime.dat"
    first, *lines = regime.read_text().splitlines()
    header, rows = first.lstrip("#").split(), [ln.split() for ln in lines]
    assert len(rows) == steps > 10
    assert rows[-1][0] == "0.0005"
    tensile = float(rows[-1][header.index("tensileCellFraction")])
    assert tensile > 0.5
    for func in ("shearYieldRatio", "bedStatistics", "agglomerates"):
        assert (case / "postProcessing" / func / "0").is_dir(), func


def field(case: Path, time: str, name: str) -> np.ndarray:
    return np.asarray(FoamFile(case / time / name)["internalField"], dtype=float)


def rel_diff(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(a)), 1e-300))


# Serial against 2 ranks after PARALLEL_STEPS fixed steps of 1e-5 s: the
# largest difference relative to the field's largest value.  alpha, p and
# the gas velocity agree to round-off of the linear solvers; the particle
# velocity and the granular temperature do not, and no more than the stock
# module's: OpenFOAM-12's TVD limiters differ across a processor face where
# the field is flat (on v1912 the project's consistent schemes remove that;
# not ported).  Measured on this case (implicitPhasePressure no, 10 steps):
# stock multiphaseEuler 6.1e-10 (alpha), 1.5e-10 (p), 6.4e-7 (U.air),
# 2.2e-3 (U.particles), 5.6e-2 (Theta); cohesiveMultiphaseEuler 5.5e-10,
# 8.5e-11, 1.5e-7, 2.1e-3, 4.9e-2; with implicitPhasePressure yes (this
# test) 1.7e-10 to 3.1e-9, 6.4e-11 to 1.3e-10, 1.1e-7 to 4.8e-7, 1.2e-3,
# 4.2e-2 to 6.3e-2 (two runs: the parallel run is not bit-reproducible).
PARALLEL_STEPS = 10
PARALLEL_TOLERANCE = {
    "alpha.particles": 1e-7,
    "p": 1e-9,
    "p_rgh": 1e-9,
    "U.air": 1e-5,
    "U.particles": 1e-2,
    "Theta.particles": 2e-1,
}


def test_module_serial_equals_parallel(of12_lib: Path, tmp_path: Path) -> None:
    end = f"{PARALLEL_STEPS * 1e-5:g}"
    cases = {}
    for n in ("1", "2"):
        case = tutorial(
            tmp_path / f"np{n}", adjustTimeStep="no", deltaT="1e-5", writePrecision="15"
        )
        log = allrun(case, "-endTime", end, "-writeInterval", end, "-np", n)
        assert log.count("\nTime = ") == PARALLEL_STEPS and "\nEnd\n" in log
        cases[n] = case
    assert (cases["2"] / "processor1").is_dir()
    diffs = {
        name: rel_diff(field(cases["1"], end, name), field(cases["2"], end, name))
        for name in PARALLEL_TOLERANCE
    }
    print("serial vs 2 ranks:", diffs)
    for name, tolerance in PARALLEL_TOLERANCE.items():
        assert diffs[name] <= tolerance, (name, diffs)
    # the comparison compares a bed under tension
    assert min(internal_values(cases["1"] / end / "pTensile.particles")) < 0


def test_max_tension_co_limits_the_step(of12_lib: Path, tmp_path: Path) -> None:
    """maxTensionCo 1e-3 (the default 0.5 never limits this bed in 0.3 ms):
    the log names it as the limiter, and once it limits, the tension
    Courant number stays near its bound."""
    case = tutorial(tmp_path, maxTensionCo="1e-3")
    log = allrun(case, "-endTime", "0.0003")
    limits = re.findall(r"^deltaT limited by (\w+)$", log, flags=re.M)
    assert "maxTensionCo" in limits, sorted(set(limits))
    co = [
        float(v)
        for v in re.findall(r"^Tension Courant Number max: (\S+)", log, flags=re.M)
    ]
    first = limits.index("maxTensionCo")
    assert max(co[first + 1 :]) <= 1e-3 * 1.25, co[first:]
    assert max(co) > 0


def assert_fatal_before_first_step(case: Path, message: str, file: str) -> None:
    """The tutorial's run fails with the message, naming the file, before
    its first time step and without a stack trace."""
    proc = of12("./Allrun", "-endTime", "1e-4", cwd=case, timeout=600)
    assert proc.returncode != 0
    log = (case / "log.foamRun").read_text()
    assert message in log, log[-2000:]
    assert file in log and "printStack" not in log
    assert "\nTime = " not in log


@pytest.mark.parametrize(
    ("entry", "message"),
    [
        ("maxTensionCo 0;", "Entry 'maxTensionCo' = 0 in"),
        ("maxAlphaCo 0.1;", "Entry 'maxAlphaCo' in"),
        (
            "divergenceGuard { alphaTolerence 1e-2; }",
            "Unknown entry 'alphaTolerence' (did you mean 'alphaTolerance'?)",
        ),
        ("divergenceGuard { maxNonConverged 0; }", "Entry 'maxNonConverged' = 0"),
    ],
    ids=["maxTensionCo", "maxAlphaCo", "guard-typo", "guard-range"],
)
def test_module_input_errors_are_fatal(
    of12_lib: Path, tmp_path: Path, entry: str, message: str
) -> None:
    """A bad control is a fatal error naming the entry and
    system/controlDict, before the first step, without a stack trace."""
    case = tutorial(tmp_path)
    control = case / "system/controlDict"
    control.write_text(
        control.read_text().replace("#includeIfPresent", f"{entry}\n#includeIfPresent")
    )
    assert_fatal_before_first_step(case, message, "system/controlDict")


def set_phase_pressure_form(case: Path, *entries: str) -> None:
    """Entries after implicitPhasePressure in the phase-fraction solver
    dictionary of system/fvSolution."""
    path = case / "system/fvSolution"
    text, n = re.subn(
        r"^(\s*)(implicitPhasePressure\s+yes;)",
        lambda m: m.group(1) + m.group(2) + "".join(m.group(1) + e for e in entries),
        path.read_text(),
        flags=re.M,
    )
    assert n == 1
    path.write_text(text)


def form_run(tmp_path: Path, form: str, delta_t: float, steps: int) -> Path:
    case = tutorial(
        tmp_path / f"{form}-{delta_t:g}",
        statistics=False,
        adjustTimeStep="no",
        deltaT=f"{delta_t:g}",
        writePrecision="15",
    )
    set_phase_pressure_form(case, f"implicitPhasePressureForm {form};")
    end = f"{steps * delta_t:g}"
    log = allrun(case, "-endTime", end, "-writeInterval", end)
    assert f"implicit operator form {form}" in log
    assert log.count("\nTime = ") == steps and "\nEnd\n" in log
    return case / end


# The two forms of the implicit phase-pressure operator (multiphaseEuler's
# alpha_f rA_f max(pPrimef, 0), v1912's alpha_f (1 - alpha)_f (rA
# max(pPrime, 0))_f) split the same phase-pressure flux differently into
# an explicit and an implicit part.  They are not the same scheme as the
# step goes to zero: the explicit part the stock solve takes out again is
# alpha_f (linear) times the force flux that the phase flux carries with
# the upwinded alpha, and the two tension cut-offs differ (face against
# cell), both spatial, O(dx) differences.  Measured (tutorial, Gu N_Bo
# 960, 0.1 ms from the packed bed): the largest alpha.particles difference
# relative to its largest value 3.9e-3 at deltaT 1e-5 s, 6.0e-3 at 5e-6 s
# (so no test of convergence in deltaT).
FORM_STEPS = 10
FORM_DIFFERENCE = (1e-4, 2e-2)


def test_phase_pressure_form_two_phase_euler_foam(
    of12_lib: Path, tmp_path: Path
) -> None:
    """implicitPhasePressureForm twoPhaseEulerFoam is selected and runs
    (its cell pPrime rebuilt from copies of the stock sub-models passes
    the module's own check against the stock pPrimef at the first use),
    and moves the bed from the default form by a bounded amount."""
    ends = {
        form: form_run(tmp_path, form, 1e-5, FORM_STEPS)
        for form in ("multiphaseEuler", "twoPhaseEulerFoam")
    }
    alphas = {
        form: field(end.parent, end.name, "alpha.particles")
        for form, end in ends.items()
    }
    log = (ends["twoPhaseEulerFoam"].parent / "log.foamRun").read_text()
    assert "the rebuilt pPrime interpolates to the stock pPrimef within" in log
    diff = rel_diff(alphas["multiphaseEuler"], alphas["twoPhaseEulerFoam"])
    print("form difference (alpha.particles):", diff)
    assert FORM_DIFFERENCE[0] < diff < FORM_DIFFERENCE[1]
    # the comparison compares a bed under tension
    tensile = internal_values(ends["twoPhaseEulerFoam"] / "pTensile.particles")
    assert min(tensile) < 0


@pytest.mark.parametrize(
    ("entries", "message"),
    [
        (
            ("implicitPhasePressureForm twoPhaseEuler;",),
            "Entry 'implicitPhasePressureForm' = twoPhaseEuler in",
        ),
        (
            ("implicitPhasePressure no;", "implicitPhasePressureForm multiphaseEuler;"),
            "has no effect without 'implicitPhasePressure yes'",
        ),
    ],
    ids=["misspelled", "without-implicit"],
)
def test_phase_pressure_form_errors_are_fatal(
    of12_lib: Path, tmp_path: Path, entries: tuple[str, ...], message: str
) -> None:
    """A misspelled form, or a form the run would not use, is a fatal error
    naming the entry and system/fvSolution before the first step."""
    case = tutorial(tmp_path, statistics=False)
    set_phase_pressure_form(case, *entries)
    assert_fatal_before_first_step(case, message, "system/fvSolution")


def test_divergence_guard_writes_the_last_good_time(
    of12_lib: Path, tmp_path: Path
) -> None:
    """A fixed step of 5e-4 s (12 to 50 times what the bed takes): alpha.particles
    leaves [0, alphaMax + 1e-2] after a few steps.  The run exits non-zero
    naming the field, after writing the previous step; that time holds the
    files of a normal write of it byte for byte, the statistics objects'
    state fields and state file included (before: without them, so the
    test ran without the objects), the broken step is not written, and
    the run and its statistics restart from it."""
    dt = 5e-4
    controls = {"adjustTimeStep": "no", "deltaT": f"{dt:g}"}
    statistics = ("-averageStart", "0")
    case = tutorial(tmp_path / "diverge", **controls)
    allrun(case, "-endTime", "0.05", "-writeInterval", "0.01", *statistics, check=False)
    log = (case / "log.foamRun").read_text()
    assert "Divergence: alpha.particles" in log, log[-3000:]
    assert "divergenceGuard: field alpha.particles" in log and " in cell " in log
    assert "is written (complete" in log
    assert "with the state of 6 statistics objects" in log
    last = log.split("writing the last good time step ")[1].split()[0]
    steps = round(float(last) / dt)
    assert steps >= 2
    assert not (case / f"{float(last) + dt:g}").exists()
    times = sorted(d.name for d in case.iterdir() if re.fullmatch(r"[\d.e+-]+", d.name))
    assert times == ["0", last]

    reference = tutorial(tmp_path / "reference", **controls)
    allrun(reference, "-endTime", last, "-writeInterval", last, *statistics)
    expected = written_files(reference / last)
    assert "uniform/time" in expected and "alpha.particles" in expected
    assert "bedStatistics:alphaMean" in expected
    assert "uniform/functionObjects/functionObjectProperties" in expected
    assert written_files(case / last) == expected
    match, mismatch, errors = filecmp.cmpfiles(
        reference / last, case / last, sorted(expected), shallow=False
    )
    assert not mismatch and not errors, (mismatch, errors)

    # latestTime is that time, and the run continues from it (smaller step)
    control = case / "system/controlDict"
    text = control.read_text().replace(
        "startFrom       startTime;", "startFrom latestTime;"
    )
    text = re.sub(r"^deltaT .*;", "deltaT 1e-5;", text, flags=re.M)
    control.write_text(text)
    (case / "system/runOptions").write_text(
        (case / "system/runOptions").read_text()
        + f"endTime {float(last) + 1e-5:.12g}; writeInterval 1e-5;\n"
    )
    # the statistics' templates (#includeEtc) as the Allrun finds them
    proc = of12(
        "bash",
        "-c",
        f'LD_LIBRARY_PATH="{of12_lib.parent}:$LD_LIBRARY_PATH"'
        f' WM_PROJECT_SITE="{TOP}" exec foamRun',
        cwd=case,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stdout[-3000:]
    assert proc.stdout.count("\nTime = ") == 1
    assert (case / f"{float(last) + 1e-5:.12g}" / "alpha.particles").is_file()
    for name in ("bedStatistics:alphaMean", "agglomerates:trackID"):
        assert f"restarting from {name} of time {last}" in proc.stdout, name


def test_divergence_guard_on_two_ranks(of12_lib: Path, tmp_path: Path) -> None:
    """The forced divergence on 2 ranks: every rank writes its part of the
    last good time step, whole, before the fatal exit aborts the others
    (before: rank 0's phi was cut off mid-write and reconstructPar failed
    on it), and reconstructPar makes the time from them."""
    dt = 5e-4
    case = tutorial(tmp_path, statistics=False, adjustTimeStep="no", deltaT=f"{dt:g}")
    allrun(case, "-endTime", "0.05", "-writeInterval", "0.01", "-np", "2", check=False)
    log = (case / "log.foamRun").read_text()
    assert "Divergence: " in log and "is written (complete" in log, log[-3000:]
    last = log.split("writing the last good time step ")[1].split()[0]
    assert float(last) >= dt
    parts = [written_files(case / f"processor{i}" / last) for i in (0, 1)]
    assert parts[0] == parts[1] and "alpha.particles" in parts[0]
    proc = of12("reconstructPar", "-latestTime", cwd=case, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert written_files(case / last) == parts[0]
    for name in ("alpha.particles", "p_rgh", "U.particles", "Theta.particles"):
        assert np.all(np.isfinite(field(case, last, name))), name


# -- The cohesive terms on one state, on both platforms ----------------------

# The state: the v1912 reference bed (preview mesh) after 40 steps of 2e-5 s
# from rest; its fields are put into the OpenFOAM-12 tutorial on the same
# mesh, and each platform takes PROBE_STEPS steps of 1e-9 s from it
STATE_STEPS, STATE_DT, PROBE_DT, PROBE_STEPS = 40, 2e-5, 1e-9, 1
STATE_FIELDS = (
    "alpha.particles alpha.air U.particles U.air p p_rgh Theta.particles"
    " T.air T.particles phi phi.air phi.particles nuCoh.particles"
).split()
THETA_READINGS = {
    "sink": {"dissipationTerm": "sink"},
    "source": {"dissipationTerm": "source"},
    "boundedSource": {"dissipationTerm": "boundedSource"},
    "cohesiveHeating": {"dissipationTerm": "off", "cohesiveHeating": "on"},
}


@pytest.fixture(scope="module")
def shared_state(
    foam: Runner, of12_lib: Path, tmp_path_factory: pytest.TempPathFactory
) -> tuple[Path, Path]:
    """The v1912 state, and the OpenFOAM-12 tutorial holding the same
    fields (internal values; each platform's own boundary conditions)."""
    root = tmp_path_factory.mktemp("sharedState")
    v1912 = reference_bed(foam, root / "v1912", STATE_STEPS, STATE_DT)
    foam(["cohesiveTwoPhaseEulerFoam"], cwd=v1912, log="log.state")
    foam(
        ["postProcess", "-func", "writeCellCentres", "-latestTime"],
        cwd=v1912,
        log="log.centres",
    )
    case = tutorial(root / "of12", statistics=False, adjustTimeStep="no", deltaT="1e-6")
    allrun(case, "-resolution", "preview", "-endTime", "1e-6", "-writeInterval", "1e-6")
    t0 = f"{STATE_STEPS * STATE_DT:.12g}"
    for name in STATE_FIELDS:
        values = np.asarray(FoamFile(v1912 / t0 / name)["internalField"], float)
        target = FoamFile(case / "1e-06" / name)
        target["internalField"] = float(values) if values.ndim == 0 else values
    for name in ("alphaRhoPhi.air", "alphaRhoPhi.particles"):
        (case / "1e-06" / name).unlink(missing_ok=True)  # made from phi
    return v1912, case


def probe_both(
    foam: Runner,
    of12_lib: Path,
    state: tuple[Path, Path],
    dst: Path,
    entries: dict[str, str],
    names: Sequence[str],
    steps: int = PROBE_STEPS,
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The fields names after steps steps of PROBE_DT from the shared
    state, with the GuCoeffs entries set: (v1912, OpenFOAM-12) each."""
    v1912 = copy_case(state[0], dst / "v1912")
    for key, value in entries.items():
        set_entry(foam, v1912, TURB, f"RAS/kineticTheoryCoeffs/GuCoeffs/{key}", value)
    t0 = STATE_STEPS * STATE_DT
    for key, value in (
        ("startFrom", "latestTime"),
        ("deltaT", f"{PROBE_DT:g}"),
        ("endTime", f"{t0 + steps * PROBE_DT:.12g}"),
        ("writeInterval", "1"),
    ):
        set_entry(foam, v1912, "system/controlDict", key, value)
    foam(["cohesiveTwoPhaseEulerFoam"], cwd=v1912, log="log.probe")

    case = dst / "of12"
    shutil.copytree(state[1], case, symlinks=True)
    # by text: foamlib writes the word "off" as the boolean "no", which the
    # switches' enumerations refuse
    transport = case / "constant/momentumTransport.particles"
    text = transport.read_text()
    for key, value in entries.items():
        text, n = re.subn(
            rf"^(\s*){key}\s+[^;]*;", rf"\g<1>{key} {value};", text, flags=re.M
        )
        if n == 0:
            text, n = re.subn(
                r"(\n\s*GuCoeffs\s*\n\s*\{)", rf"\1\n            {key} {value};", text
            )
        assert n == 1, (key, n)
    transport.write_text(text)
    end = 1e-6 + steps * PROBE_DT
    (case / "system/runOptions").write_text(
        (case / "system/runOptions").read_text()
        + f"startFrom latestTime; deltaT {PROBE_DT:g}; endTime {end:.12g};"
        " writeControl timeStep; writeInterval 1;"
        " writePrecision 17; timePrecision 12;\n"
    )
    proc = of12(
        "bash",
        "-c",
        f'LD_LIBRARY_PATH="{of12_lib.parent}:$LD_LIBRARY_PATH" exec foamRun',
        cwd=case,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stdout[-3000:]
    # both at the end time: OpenFOAM-12 counts a restart's writeInterval
    # from the time index of the start, not of the first step
    for run_case, time in ((v1912, t0 + steps * PROBE_DT), (case, end)):
        assert latest_time(run_case) == pytest.approx(time, rel=1e-12), run_case
    return {
        name: (
            field(v1912, f"{t0 + steps * PROBE_DT:.12g}", name),
            field(case, f"{end:.12g}", name),
        )
        for name in names
    }


def latest_time(case: Path) -> float:
    return max(
        float(d.name) for d in case.iterdir() if re.fullmatch(r"[\d.e+-]+", d.name)
    )


def inner_cells(state: tuple[Path, Path]) -> np.ndarray:
    """The cells two or more cells from the side walls: there the first step
    differs (the Johnson-Jackson slip of each platform starts from its own
    previous nut; docs/openfoam-12.md)."""
    t0 = f"{STATE_STEPS * STATE_DT:.12g}"
    x = np.asarray(FoamFile(state[0] / t0 / "C")["internalField"], dtype=float)[:, 0]
    width = np.min(np.diff(np.unique(np.round(x, 12))))
    return (x - x.min() > 1.5 * width) & (x.max() - x > 1.5 * width)


def comparable_cells(
    state: tuple[Path, Path],
    gamma_dot: tuple[np.ndarray, np.ndarray],
    rtol: float = 1e-4,
) -> np.ndarray:
    """The inner cells where the closures see the same state on both
    platforms: the same shear rate to rtol.  The solvers' first step moves
    a bed at rest differently: in its packed cells, where U is about 1e-5
    m/s, the shear rate differs by up to 2x, while the cohesive stress
    mu_coh gammaDot agrees to its digits."""
    g19, g12 = gamma_dot
    return inner_cells(state) & (np.abs(g12 - g19) <= rtol * np.abs(g19))


@pytest.mark.parametrize("reading", sorted(THETA_READINGS))
def test_theta_terms_equal_v1912(
    foam: Runner,
    of12_lib: Path,
    shared_state: tuple[Path, Path],
    tmp_path: Path,
    reading: str,
) -> None:
    """Each reading of the cohesive Theta terms changes Theta on
    OpenFOAM-12 (cohesiveKineticTheorySource) as on v1912: the difference
    of the new Theta from the run with the term off agrees cell by cell
    (comparable_cells) to 1e-3 of its largest value.  Before: OpenFOAM-12
    had no case for dissipationTerm boundedSource, which then added
    nothing (the same Theta as off)."""
    names = ("Theta.particles", "gammaDot.particles")
    off = {"dissipationTerm": "off", "cohesiveHeating": "off"}
    base = probe_both(foam, of12_lib, shared_state, tmp_path / "off", off, names)
    on = probe_both(
        foam,
        of12_lib,
        shared_state,
        tmp_path / reading,
        {**off, **THETA_READINGS[reading]},
        names,
    )
    cells = comparable_cells(shared_state, on["gammaDot.particles"])
    assert cells.sum() >= 0.5 * inner_cells(shared_state).sum()
    theta = "Theta.particles"
    d19 = (on[theta][0] - base[theta][0])[cells]
    d12 = (on[theta][1] - base[theta][1])[cells]
    scale = np.max(np.abs(d19))
    # far above the 17 digits' round-off of Theta
    assert scale > 1e-12 * np.max(np.abs(base[theta][0])), "the term changes nothing"
    assert np.max(np.abs(d12 - d19)) <= 1e-3 * scale, np.max(np.abs(d12 - d19)) / scale


def test_scale_bulk_viscosity_equals_v1912(
    foam: Runner, of12_lib: Path, shared_state: tuple[Path, Path], tmp_path: Path
) -> None:
    """scaleBulkViscosity on (before: a fatal error on OpenFOAM-12): the
    total bulk viscosity lambda (mu_KT + mu_coh)/mu_KT that OpenFOAM-12
    writes as the diagnostic lambda.particles equals v1912's in the
    comparable bed cells to 1e-3 (measured: 8e-5), and it reaches the
    particle momentum: the velocity after the second step differs from the
    run with the switch off, in the pattern of v1912's difference
    (correlation 0.994 measured, at least 0.9) and of its size (norm ratio
    1.29 measured, within 2x: each solver's pressure answers the extra
    stress in its own way)."""
    # two steps: the state's lambda is unscaled, and the scaled one of the
    # first step's correct() enters the second step's momentum equations
    names = ("lambda.particles", "gammaDot.particles", "U.particles")
    on = probe_both(
        foam,
        of12_lib,
        shared_state,
        tmp_path / "on",
        {"scaleBulkViscosity": "on"},
        names,
        steps=2,
    )
    # off: OpenFOAM-12 writes no lambda (the stock one is not written)
    off = probe_both(
        foam,
        of12_lib,
        shared_state,
        tmp_path / "off",
        {"scaleBulkViscosity": "off"},
        names[1:],
        steps=2,
    )
    # lambda's cohesive part goes as mu_coh ~ 1/gammaDot: compared in the
    # bed cells whose shear rates agree to 1e-3 (44 of 546 in this bed at
    # rest; in the others each solver's first step left another gammaDot)
    t0 = f"{STATE_STEPS * STATE_DT:.12g}"
    bed = field(shared_state[0], t0, "alpha.particles") > 0.05
    cells = comparable_cells(shared_state, on["gammaDot.particles"], 1e-3) & bed
    assert cells.sum() >= 20, cells.sum()
    lam19, lam12 = (v[cells] for v in on["lambda.particles"])
    assert np.min(lam19) > 0
    assert np.max(np.abs(lam12 - lam19) / lam19) <= 1e-3
    d19 = (on["U.particles"][0] - off["U.particles"][0])[cells]
    d12 = (on["U.particles"][1] - off["U.particles"][1])[cells]
    scale = np.max(np.abs(d19))
    assert scale > 0 and np.max(np.abs(d12)) > 0
    corr = float(np.corrcoef(d19.ravel(), d12.ravel())[0, 1])
    norms = float(np.linalg.norm(d12) / np.linalg.norm(d19))
    assert corr >= 0.9 and 0.5 <= norms <= 2, (corr, norms)


def written_files(time_dir: Path) -> set[str]:
    return {str(p.relative_to(time_dir)) for p in time_dir.rglob("*") if p.is_file()}


def test_tutorial_refuses_the_v1912_environment(foam: Runner) -> None:
    case = TOP / "tutorials/cohesiveFluidisedBed/liBed2D-openfoam-12"
    proc = foam(["./Allrun"], cwd=case, check=False)
    assert proc.returncode != 0
    assert "needs OpenFOAM-12's environment" in proc.stderr
    assert not (case / "0").exists()
