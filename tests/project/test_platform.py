"""The platform chain of issue 2: SDK headers + wmake + Debian's libraries,
the project's METIS library, and Open MPI, on the stock fluidisedBed case."""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

import pytest

from conftest import FOAM_ENV, TOP, Runner


def set_entry(foam: Runner, case: Path, file: str, entry: str, value: str) -> None:
    foam(["foamDictionary", "-entry", entry, "-set", value, case / file])


def prepare(foam: Runner, case: Path, end_time: str = "0.001") -> None:
    foam(["blockMesh"], cwd=case, log="log.blockMesh")
    for name in ("alpha.air", "alpha.particles"):
        shutil.copy(case / "0" / f"{name}.orig", case / "0" / name)
    foam(["setFields"], cwd=case, log="log.setFields")
    set_entry(foam, case, "system/controlDict", "endTime", end_time)
    set_entry(foam, case, "system/controlDict", "writeInterval", end_time)


def test_user_library_outside_repo_selected_by_stock_solver(
    tmp_path: Path, stock_fluidised_bed: Path
) -> None:
    src = tmp_path / "uniformRadial"
    shutil.copytree(TOP / "tests/fixtures/userLibrary/uniformRadial", src)
    env = dict(FOAM_ENV)
    env["FOAM_USER_LIBBIN"] = str(tmp_path / "lib")
    env["LD_LIBRARY_PATH"] = f"{tmp_path / 'lib'}:{env['LD_LIBRARY_PATH']}"
    user = Runner(env)
    # exactly what a user types, through bash: source etc/bashrc; wmake libso
    user(
        [
            "bash",
            "-c",
            'export FOAM_USER_LIBBIN_KEEP="$FOAM_USER_LIBBIN"; '
            'source "$1/etc/bashrc"; export FOAM_USER_LIBBIN="$FOAM_USER_LIBBIN_KEEP"; '
            "wmake libso",
            "bash",
            str(TOP),
        ],
        cwd=src,
        log="log.wmake",
    )
    assert (tmp_path / "lib/libuniformRadial.so").is_file()

    case = stock_fluidised_bed
    prepare(user, case)
    set_entry(
        user,
        case,
        "constant/turbulenceProperties.particles",
        "RAS/kineticTheoryCoeffs/radialModel",
        "uniformRadial",
    )
    set_entry(user, case, "system/controlDict", "libs", '("libuniformRadial.so")')
    log = user(["twoPhaseEulerFoam"], cwd=case, log="log.twoPhaseEulerFoam").stdout
    assert "Selecting radialModel uniformRadial" in log
    assert "uniformRadial: user library loaded" in log
    assert log.rstrip().endswith("End")


def mpirun(n: int) -> list[str]:
    args = ["mpirun", "-np", str(n)]
    if os.geteuid() == 0:
        args.append("--allow-run-as-root")
    return args + ["--oversubscribe"]


@pytest.mark.parallel
def test_metis_decomposition_and_parallel_run(
    foam: Runner, stock_fluidised_bed: Path
) -> None:
    case = stock_fluidised_bed
    prepare(foam, case, end_time="0.002")
    (case / "system/decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary;"
        " object decomposeParDict; }\n"
        "numberOfSubdomains 2;\nmethod metis;\n"
    )
    log = foam(["decomposePar"], cwd=case, log="log.decomposePar").stdout
    assert "Selecting decompositionMethod metis" in log
    cells = [int(n) for n in re.findall(r"Number of cells = (\d+)", log)]
    assert len(cells) == 2 and sum(cells) == 6000
    assert max(cells) - min(cells) <= 0.02 * sum(cells) / 2
    for p in ("processor0", "processor1"):
        assert (case / p / "constant/polyMesh/owner").is_file()

    run = foam(
        [*mpirun(2), "twoPhaseEulerFoam", "-parallel"],
        cwd=case,
        log="log.twoPhaseEulerFoam",
    ).stdout
    assert "nProcs : 2" in run
    assert "\nEnd\n" in run
    assert (case / "processor1/0.002/alpha.particles").is_file()


def test_debian_stub_is_not_used(foam: Runner, stock_fluidised_bed: Path) -> None:
    """Without the project's lib dir first, Debian's stub refuses metis:
    the test above therefore really used the project's METIS build."""
    case = stock_fluidised_bed
    foam(["blockMesh"], cwd=case, log="log.blockMesh")
    (case / "system/decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary;"
        " object decomposeParDict; }\nnumberOfSubdomains 2;\nmethod metis;\n"
    )
    env = dict(FOAM_ENV)
    env["LD_LIBRARY_PATH"] = "/usr/lib/openmpi-system:/usr/lib"
    proc = Runner(env)(["decomposePar"], cwd=case, check=False)
    assert proc.returncode != 0
    assert "dummy metisDecomp stub" in proc.stdout + proc.stderr
