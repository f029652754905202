"""The OpenFOAM-12 port (issue 17, item 2): libcohesiveKineticTheoryModels
built by src/multiphaseEuler/Allwmake in OpenFOAM-12's environment.

- the closures (Lambert W, cohesion models none and Gu with its switches)
  are the v1912 sources: Test-cohesionModels, built on both platforms from
  one source, prints the same rows;
- the RAS model cohesiveKineticTheory with cohesionModel none gives
  OpenFOAM-12's stock kineticTheory bit for bit (its fluidisedBed
  tutorial, a few time steps);
- with Gu it runs, changes the bed, writes the diagnostics, and a run
  without the Theta source (constant/fvModels) is a fatal error.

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

import pytest
import test_cohesionModels as tcm

from conftest import TOP, Runner, of12, of12_has

APP = TOP / "tests/cohesionModels/Test-cohesionModels"
STEPS = 10  # time steps of the fluidisedBed runs
# The states of tests/test_cohesionModels.py plus both sides of eps_c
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


def stock_case(dst: Path) -> Path:
    """OpenFOAM-12's fluidisedBed tutorial, STEPS fixed time steps, the last
    one written."""
    tree = of12("bash", "-c", 'echo "$WM_PROJECT_DIR"').stdout.strip()
    shutil.copytree(Path(tree) / "tutorials/multiphaseEuler/fluidisedBed", dst)
    for phase in ("air", "particles"):
        shutil.copy(dst / f"0/alpha.{phase}.orig", dst / f"0/alpha.{phase}")
    control = dst / "system/controlDict"
    text = control.read_text()
    for key, value in (
        ("endTime", f"{STEPS * 2e-4:g}"),
        ("deltaT", "2e-4"),
        ("writeControl", "timeStep"),
        ("writeInterval", str(STEPS)),
        ("adjustTimeStep", "no"),
        ("writeFormat", "ascii"),
    ):
        text, n = re.subn(rf"^{key}\s+.*;", f"{key} {value};", text, flags=re.M)
        assert n == 1, key
    control.write_text(text)
    return dst


def cohesive_case(dst: Path, lib: Path, model: str, fv_model: bool = True) -> Path:
    """The stock case with cohesiveKineticTheory and cohesionModel model."""
    case = stock_case(dst)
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


def run(case: Path, check: bool = True) -> str:
    for app in ("blockMesh", "setFields", "foamRun"):
        proc = of12(app, cwd=case, timeout=3600)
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


def test_tutorial_runs_a_few_steps(of12_lib: Path, tmp_path: Path) -> None:
    """liBed2D-openfoam-12 with Gu (N_Bo 960), serially, 0.5 ms: the end
    time is written, the diagnostics show tension and the statistics
    (system/cohesiveStatistics, from time 0 here) sampled every step, the
    packed bed's cells tensile (pTensile + pCompressive < 0).  The copy keeps the
    checkout's layout (the Allrun finds the libraries in ../../../platforms,
    the statistics' templates in ../../../etc)."""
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
    proc = of12(
        "./Allrun", "-endTime", "0.0005", "-averageStart", "0", cwd=case, timeout=3600
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    log = (case / "log.foamRun").read_text()
    assert "Selecting cohesionModel Gu" in log and log.rstrip().endswith("End")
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


def test_tutorial_refuses_the_v1912_environment(foam: Runner) -> None:
    case = TOP / "tutorials/cohesiveFluidisedBed/liBed2D-openfoam-12"
    proc = foam(["./Allrun"], cwd=case, check=False)
    assert proc.returncode != 0
    assert "needs OpenFOAM-12's environment" in proc.stderr
    assert not (case / "0").exists()
