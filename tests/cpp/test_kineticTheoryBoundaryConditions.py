"""The particle-wall conditions of src/cohesiveKineticTheoryModels.

JohnsonJacksonParticleSlipZeroRef:
every constructor leaves the wall reference velocity at zero, where v1912's
JohnsonJacksonParticleSlip leaves whatever the heap held (the cause of the
solids leaking through the walls and of a parallel liBed2D run ending in a
floating-point exception at its second step).

Test-JohnsonJacksonParticleSlipZeroRef fills freed heap blocks of the
patch's size with 1e300 before each construction, so uninitialised memory
shows as 1e300.

adhesiveJohnsonJacksonSlip: without adhesion it is the condition above bit
for bit; an adhesion no flow can overcome holds the solids (no slip); its
entries are checked.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFieldFile, FoamFile
from test_cohesionModels import write_case
from test_solver import fatal_run, reference_bed

from conftest import Runner

CONSTRUCTORS = ("dictionary", "patch", "mapped", "copy")


@pytest.fixture(scope="module")
def case(foam: Runner, tmp_path_factory: pytest.TempPathFactory) -> Path:
    case = tmp_path_factory.mktemp("wall")
    write_case(case, 50)
    foam(["blockMesh"], cwd=case, log="log.blockMesh")
    return case


def reference_velocity(foam: Runner, case: Path, patch_type: str) -> dict[str, float]:
    out = foam(
        ["Test-JohnsonJacksonParticleSlipZeroRef", "-patch", "walls", "-type"]
        + [patch_type],
        cwd=case,
    ).stdout
    rows = [line.split() for line in out.splitlines() if line.startswith("ref ")]
    return {name: float(value) for _, name, value in rows}


def test_zero_reference_velocity_from_every_constructor(
    foam: Runner, case: Path
) -> None:
    ref = reference_velocity(foam, case, "JohnsonJacksonParticleSlipZeroRef")
    assert ref == dict.fromkeys(CONSTRUCTORS, 0.0)


def test_stock_condition_leaves_it_uninitialised(foam: Runner, case: Path) -> None:
    """The reason for the class: the heap's 1e300 comes through."""
    ref = reference_velocity(foam, case, "JohnsonJacksonParticleSlip")
    assert set(ref) == set(CONSTRUCTORS)
    assert ref["dictionary"] >= 1e299


# --------------------------------------------------------------------------
# adhesiveJohnsonJacksonSlip: the Johnson-Jackson slip plus wall adhesion

STEPS, DT_BED = 20, 1e-4


def walls_condition(case: Path, lines: str) -> None:
    """Replace the particle-wall condition of 0/U.particles (the tutorial's
    type and wallAdhesion entries) by lines."""
    path = case / "0/U.particles"
    text = path.read_text()
    old = "type            adhesiveJohnsonJacksonSlip;"
    adhesion = re.compile(r"^\s*wallAdhesion\s+\$wallAdhesion;.*\n", re.MULTILINE)
    assert text.count(old) == 1 and len(adhesion.findall(text)) == 1, text
    path.write_text(adhesion.sub("", text).replace(old, lines))


def wall_values(case: Path, name: str) -> np.ndarray:
    """The values of field name on the wall patch at the end, one row per
    face (a uniform value, as OpenFOAM writes equal values, repeated)."""
    time = f"{STEPS * DT_BED:.6g}"
    boundary = (case / "constant/polyMesh/boundary").read_text()
    faces = int(re.search(r"walls\s*\{[^}]*nFaces\s+(\d+);", boundary)[1])
    walls = FoamFile(case / time / name)["boundaryField"]["walls"]
    values = np.asarray(walls["value"], dtype=float)
    if values.ndim == 0 or values.shape == (3,):
        values = np.broadcast_to(values, (faces, *values.shape))
    assert len(values) == faces
    return values


@pytest.fixture(scope="module")
def slip_beds(
    foam: Runner, tmp_path_factory: pytest.TempPathFactory
) -> dict[str, Path]:
    """The reference bed, 20 steps, with three particle-wall conditions."""
    root = tmp_path_factory.mktemp("adhesion")
    beds: dict[str, Path] = {}
    for name, lines in (
        ("stock", "type            JohnsonJacksonParticleSlipZeroRef;"),
        (
            "none",
            "type            adhesiveJohnsonJacksonSlip;\n        wallAdhesion 0;",
        ),
        (
            "held",
            "type            adhesiveJohnsonJacksonSlip;\n        wallAdhesion 1e12;",
        ),
    ):
        case = reference_bed(foam, root / name, STEPS, DT_BED)
        walls_condition(case, lines)
        foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.run")
        beds[name] = case
    return beds


def test_no_adhesion_is_johnson_jackson(slip_beds: dict[str, Path]) -> None:
    """wallAdhesion 0: the Johnson-Jackson condition bit for bit."""
    time = f"{STEPS * DT_BED:.6g}"
    for name in ("U.particles", "alpha.particles", "Theta.particles", "p"):
        a = FoamFieldFile(slip_beds["stock"] / time / name).internal_field
        b = FoamFieldFile(slip_beds["none"] / time / name).internal_field
        assert np.array_equal(np.asarray(a), np.asarray(b)), name
    assert np.array_equal(
        wall_values(slip_beds["stock"], "U.particles"),
        wall_values(slip_beds["none"], "U.particles"),
    )


def test_strong_adhesion_holds_the_solids(slip_beds: dict[str, Path]) -> None:
    """An adhesion far above any wall stress the flow can exert: no slip
    (f = 1, the wall value exactly 0) where the yield stress is positive;
    the Johnson-Jackson walls let the solids slip."""
    tau_walls = wall_values(slip_beds["held"], "tauYield.particles")
    held = wall_values(slip_beds["held"], "U.particles")
    slip = np.linalg.norm(wall_values(slip_beds["stock"], "U.particles"), axis=1)
    cohesive = tau_walls > 0
    assert cohesive.sum() > 10
    assert np.all(held[cohesive] == 0.0)
    assert slip[cohesive].max() > 1e-6


@pytest.mark.parametrize(
    ("lines", "words"),
    [
        ("", ["'wallAdhesion' not found", "U.particles.boundaryField.wall"]),
        ("wallAdhesion -0.1;", ["'wallAdhesion' = -0.1", "wallAdhesion >= 0"]),
        ("wallAdhesion 0.1; wallAdhesio 1;", ["'wallAdhesio'", "wallAdhesion"]),
    ],
)
def test_adhesion_input_checks(
    foam: Runner, tmp_path: Path, lines: str, words: list[str]
) -> None:
    case = reference_bed(foam, tmp_path / "bad", 1, DT_BED)
    walls_condition(case, f"type            adhesiveJohnsonJacksonSlip;\n  {lines}")
    out = fatal_run(foam, case, "log.run")
    text = " ".join(out.split())
    for word in words:
        assert word in text, text[-2000:]
