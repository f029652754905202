"""libcohesiveFunctionObjects on OpenFOAM-12 (issue 17): src/functionObjects'
sources, built by src/multiphaseEuler/Allwmake in OpenFOAM-12's environment
(src/multiphaseEuler/functionObjects/Make, through src/compat).

- on synthetic fields (random, written into time directories; the file
  format is the same on both platforms) foamPostProcess on OpenFOAM-12
  writes the numbers postProcess writes on v1912;
- serial and 2 ranks (decomposePar, mpirun foamPostProcess -parallel) agree
  on OpenFOAM-12;
- in a run of OpenFOAM-12's fluidisedBed (foamRun -solver multiphaseEuler),
  with the objects from #includeFunc, the function-object state is stored
  at the write times and read back by a restart.

Skipped, with one line saying how to build it, when the OpenFOAM-12
platform is not built.
"""

from __future__ import annotations

import re
import shutil
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest
import test_functionObjects as tfo
from test_functionObjects import meshed_bed, site_foam  # noqa: F401

from conftest import TOP, Runner, of12, of12_has

#: the functions compared between the platforms (agglomerates: its own test)
FUNCS = tfo.ALL_FUNCS


class Of12Site(Runner):
    """Runner's interface, for commands in OpenFOAM-12's environment with the
    project's OpenFOAM-12 libraries on LD_LIBRARY_PATH (libs
    ("libcohesiveFunctionObjects.so") of the templates) and its etc/ as the
    site directory (WM_PROJECT_SITE: #includeFunc, foamPostProcess -func)."""

    def __init__(self, lib_dir: Path) -> None:
        super().__init__({})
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
            'export LD_LIBRARY_PATH="$1:$LD_LIBRARY_PATH" WM_PROJECT_SITE="$2"'
            ' && shift 2 && exec nice -n 10 "$@"',
            "_",
            str(self.lib_dir),
            str(TOP),
            *[str(a) for a in args],
            cwd=cwd,
            timeout=timeout or 3600,
        )
        if log is not None and cwd is not None:
            (Path(cwd) / log).write_text(proc.stdout + proc.stderr)
        if check and proc.returncode != 0:
            tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-40:])
            raise AssertionError(f"{args} exited {proc.returncode} in {cwd}:\n{tail}")
        return proc


@pytest.fixture(scope="module")
def of12_site() -> Of12Site:
    """libcohesiveFunctionObjects of OpenFOAM-12, built (incrementally) by
    src/multiphaseEuler/Allwmake, and a runner that finds it."""
    of12_has(
        'test -f "$FOAM_LIBBIN/libmultiphaseEulerMomentumTransportModels.so"'
        ' -a -x "$FOAM_APPBIN/foamRun" -a -x "$FOAM_APPBIN/foamPostProcess"',
        "multiphaseEuler not built",
    )
    proc = of12(str(TOP / "src/multiphaseEuler/Allwmake"))
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    built = re.findall(r"built\s+(\S*libcohesiveFunctionObjects\.so)", proc.stdout)
    assert built, proc.stdout[-3000:]
    lib = Path(built[-1])
    assert lib.is_file()
    return Of12Site(lib.parent)


def random_fields(case: Path, seed: int = 5) -> Path:
    """Saved times 1..4 with random fields (tests/test_functionObjects.py's
    serial-versus-parallel case), written with 17 digits."""
    rng = np.random.default_rng(seed)
    n = tfo.NCELLS
    for t in tfo.TIMES:
        tfo.write_solids(
            case, t, rng.uniform(0, 0.6, n), rng.normal(0, 0.3, (n, 3)) * [1, 1, 0]
        )
        tfo.write_field(
            case, t, "Theta.particles", rng.uniform(0, 1e-3, n), "[0 2 -2 0 0 0 0]"
        )
        tfo.write_field(case, t, "Rtau.particles", 10 ** rng.uniform(-3, 3, n))
        tfo.write_field(
            case, t, "pTensile.particles", -rng.uniform(0, 2, n), "[1 -1 -2 0 0 0 0]"
        )
        tfo.write_field(
            case,
            t,
            "pCompressive.particles",
            rng.uniform(0, 3, n),
            "[1 -1 -2 0 0 0 0]",
        )
    tfo.set_control(case, "", writePrecision="17")
    return case


def foam_post(runner: Runner, case: Path, func: str, *extra: str) -> None:
    runner(
        ["foamPostProcess", "-func", func, "-noZero", *extra],
        cwd=case,
        log=f"log.{func}",
    )


def test_synthetic_outputs_equal_v1912(
    site_foam: Runner,  # noqa: F811
    of12_site: Of12Site,
    meshed_bed: Path,  # noqa: F811
    tmp_path: Path,
) -> None:
    """The same fields, the same source, the same compiler: the same files.
    regime.dat and F.dat character for character, every other number to
    1e-12 (round-off of a different reduction order would be allowed)."""
    v1912 = random_fields(tfo.clone(meshed_bed, tmp_path / "v1912"))
    of12_case = tfo.clone(v1912, tmp_path / "openfoam-12")
    for func in FUNCS:
        tfo.post(site_foam, v1912, func)
        foam_post(of12_site, of12_case, func)
    for func, fname in (
        ("fluidizationRegime", "regime.dat"),
        ("shearYieldRatio", "F.dat"),
    ):
        a = tfo.out(v1912, func, fname).read_text()
        b = tfo.out(of12_case, func, fname).read_text()
        assert len(a.splitlines()) == 1 + len(tfo.TIMES)
        assert b == a, (func, fname)
    tfo.assert_same_outputs(v1912, of12_case, rtol=1e-12, names=FUNCS)
    # the comparison compares something: the regimes and F vary
    _, rows = tfo.read_dat(tfo.out(v1912, "shearYieldRatio", "F.dat"))
    assert 0 < float(rows[-1][1]) < 1


@pytest.mark.parallel
def test_of12_serial_equals_parallel(
    of12_site: Of12Site,
    meshed_bed: Path,  # noqa: F811
    tmp_path: Path,
) -> None:
    case = random_fields(tfo.clone(meshed_bed, tmp_path / "serial"))
    par = tfo.clone(case, tmp_path / "parallel")
    (par / "system/decomposeParDict").write_text(
        "FoamFile { format ascii; class dictionary; object decomposeParDict; }\n"
        "numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs { n (2 1 1); }\n"
    )
    of12_site(["decomposePar", "-time", "1:4"], cwd=par, log="log.decomposePar")
    assert (par / "processor1/4/alpha.particles").is_file()
    for func in FUNCS:
        foam_post(of12_site, case, func)
        of12_site(
            [
                "mpirun",
                "--allow-run-as-root",
                "--oversubscribe",
                "-np",
                "2",
                "foamPostProcess",
                "-func",
                func,
                "-noZero",
                "-parallel",
            ],
            cwd=par,
            log=f"log.{func}",
        )
        assert "Finalising parallel run" in (par / f"log.{func}").read_text()
    tfo.assert_same_outputs(case, par, rtol=1e-11, names=FUNCS)


# -- in a run: the state stored and read back ---------------------------------

STEPS = 20  # fixed steps of 2e-4 s, a write every 10
IN_RUN = tfo.IN_RUN  # #includeFunc and #includeEtc of the project's templates


def fluidised_bed(dst: Path, end_steps: int) -> Path:
    """OpenFOAM-12's fluidisedBed tutorial with the statistics (system/
    functions, as OpenFOAM-12 reads them), fixed steps, ascii 17 digits."""
    tree = of12("bash", "-c", 'echo "$WM_PROJECT_DIR"').stdout.strip()
    shutil.copytree(Path(tree) / "tutorials/multiphaseEuler/fluidisedBed", dst)
    for phase in ("air", "particles"):
        shutil.copy(dst / f"0/alpha.{phase}.orig", dst / f"0/alpha.{phase}")
    set_end(dst, end_steps)
    (dst / "system/functions").write_text(
        "FoamFile { format ascii; class dictionary; object functions; }\n" + IN_RUN
    )
    return dst


def set_end(case: Path, end_steps: int, restart: bool = False) -> None:
    control = case / "system/controlDict"
    text = control.read_text()
    for key, value in (
        ("endTime", f"{end_steps * 2e-4:g}"),
        ("deltaT", "2e-4"),
        ("writeControl", "timeStep"),
        ("writeInterval", "10"),
        ("adjustTimeStep", "no"),
        ("writeFormat", "ascii"),
        ("writePrecision", "17"),
        ("startFrom", "latestTime" if restart else "startTime"),
    ):
        text, n = re.subn(rf"(?m)^{key}\s+.*;", f"{key} {value};", text)
        assert n == 1, key
    control.write_text(text)


def state(case: Path, time: str) -> dict[str, np.ndarray]:
    path = case / time / "uniform/functionObjects/functionObjectProperties"
    assert path.is_file(), path
    return tfo.state_numbers(case, time)


@pytest.mark.slow
def test_of12_restart_reads_the_state_back(of12_site: Of12Site, tmp_path: Path) -> None:
    """0 -> T and 0 -> T/2 -> T on OpenFOAM-12.  multiphaseEuler does not
    restart bit for bit (its solution after T/2 differs in the last digits
    and beyond), so the check is on what only the stored state can give:
    the samples and batches of the first half, exactly, at T."""
    full = fluidised_bed(tmp_path / "full", STEPS)
    halves = fluidised_bed(tmp_path / "halves", STEPS // 2)
    for case in (full, halves):
        for app in ("blockMesh", "setFields"):
            of12_site([app], cwd=case, log=f"log.{app}")
    of12_site(["foamRun"], cwd=full, log="log.run")
    of12_site(["foamRun"], cwd=halves, log="log.run1")
    set_end(halves, STEPS, restart=True)
    run2 = of12_site(["foamRun"], cwd=halves, log="log.run2")
    out = run2.stdout  # type: ignore[attr-defined]
    assert "fluidizationRegime: restarting with 10 samples" in out
    assert "restarting from bedStatistics:alphaMean of time 0.002" in out

    half, end = f"{STEPS // 2 * 2e-4:g}", f"{STEPS * 2e-4:g}"
    # up to T/2 the same computation: the same state
    a, b = state(full, half), state(halves, half)
    # the v1912 test's 93: 12 entries, 9 of each of the 9 batch-means states
    assert set(a) == set(b) and len(a) == 93, sorted(a)
    for key in a:
        np.testing.assert_array_equal(b[key], a[key], err_msg=key)

    # at T: every sample counted once (none at the restart's start time)
    a, b = state(full, end), state(halves, end)
    assert set(a) == set(b)
    for obj in ("solidsVelocityVariance", "bedStatistics", "shearYieldRatio"):
        assert a[f"{obj}.nSamples"][0] == b[f"{obj}.nSamples"][0] == STEPS
    # the first half's batches (batch size 1 here: one sample each) come
    # from the stored state, bit for bit; a lost state would have none
    batches = [k for k in a if k.endswith(".batchNum")]
    assert len(batches) == 9  # 8 of fluidizationRegime, 1 of Theta
    for key in batches:
        assert len(a[key]) == len(b[key]) == STEPS, key
        np.testing.assert_array_equal(
            b[key][: STEPS // 2], a[key][: STEPS // 2], err_msg=key
        )
    _, rows = tfo.read_dat(tfo.out(halves, "shearYieldRatio", "F.dat", start=half))
    assert rows[-1][2] == str(STEPS)
