"""Exact reduction (issue 3): on the stock twoPhaseEulerFoam RAS fluidisedBed,
50 time steps of stock twoPhaseEulerFoam with the stock kineticTheory, with
cohesiveKineticTheory + cohesionModel none, and with cohesiveKineticTheory +
Gu at N_Bo = 0, give the same alpha, U and Theta to a relative 1e-10 (they
are in fact bit for bit identical; the test asserts the tolerance the issue
asks for and reports the measured maximum)."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import Runner

FIELDS = ("alpha.particles", "U.particles", "Theta.particles", "U.air", "p")
END = "0.01"  # 50 steps of 2e-4 s
TURB = "constant/turbulenceProperties.particles"


def prepare(foam: Runner, case: Path) -> None:
    foam(["blockMesh"], cwd=case, log="log.blockMesh")
    for name in ("alpha.air", "alpha.particles"):
        shutil.copy(case / "0" / f"{name}.orig", case / "0" / name)
    foam(["setFields"], cwd=case, log="log.setFields")
    for entry, value in (
        ("endTime", END),
        ("writeInterval", END),
        ("writePrecision", "17"),
    ):
        foam(
            [
                "foamDictionary",
                "-entry",
                entry,
                "-set",
                value,
                case / "system/controlDict",
            ]
        )


def make_cohesive(foam: Runner, case: Path, model: str, extra: str = "") -> None:
    d = case / TURB
    foam(
        ["foamDictionary", "-entry", "RAS/RASModel", "-set", "cohesiveKineticTheory", d]
    )
    foam(
        [
            "foamDictionary",
            "-entry",
            "RAS/kineticTheoryCoeffs/cohesionModel",
            "-add",
            model,
            d,
        ]
    )
    if extra:
        foam(
            [
                "foamDictionary",
                "-entry",
                "RAS/kineticTheoryCoeffs/GuCoeffs",
                "-add",
                extra,
                d,
            ]
        )
    foam(
        [
            "foamDictionary",
            "-entry",
            "libs",
            "-add",
            '("libcohesiveKineticTheoryModels.so")',
            case / "system/controlDict",
        ]
    )


def read(case: Path, name: str) -> np.ndarray:
    return np.asarray(FoamFile(case / END / name)["internalField"], dtype=float)


@pytest.fixture(scope="module")
def stock_run(foam: Runner, tmp_path_factory: pytest.TempPathFactory) -> Path:
    from conftest import STOCK_TUTORIALS, copy_case

    case = copy_case(
        STOCK_TUTORIALS / "multiphase/twoPhaseEulerFoam/RAS/fluidisedBed",
        tmp_path_factory.mktemp("stock") / "case",
    )
    prepare(foam, case)
    foam(["twoPhaseEulerFoam"], cwd=case, log="log.twoPhaseEulerFoam")
    return case


@pytest.mark.parametrize(
    ("model", "extra"),
    [("none", ""), ("Gu", "{ N_Bo 0; alphaCoh1 5e-2; alphaCoh2 1e-2; }")],
)
def test_same_fields_as_stock_kinetic_theory(
    foam: Runner, stock_run: Path, tmp_path: Path, model: str, extra: str
) -> None:
    from conftest import copy_case

    case = copy_case(stock_run, tmp_path / "case")
    shutil.rmtree(case / END)
    make_cohesive(foam, case, model, extra)
    log = foam(["twoPhaseEulerFoam"], cwd=case, log="log.twoPhaseEulerFoam").stdout
    assert f"Selecting cohesionModel {model}" in log
    assert "Selecting RAS turbulence model cohesiveKineticTheory" in log
    assert log.count("\nTime = ") == 50

    worst = 0.0
    for name in FIELDS:
        ref, got = read(stock_run, name), read(case, name)
        assert ref.shape == got.shape
        scale = np.max(np.abs(ref))
        assert scale > 0, name
        diff = np.max(np.abs(got - ref)) / scale
        worst = max(worst, diff)
        assert diff <= 1e-10, (name, diff)
    print(f"max relative difference to stock ({model}): {worst:.3e}")
