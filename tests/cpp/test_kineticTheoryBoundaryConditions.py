"""JohnsonJacksonParticleSlipZeroRef (src/cohesiveKineticTheoryModels):
every constructor leaves the wall reference velocity at zero, where v1912's
JohnsonJacksonParticleSlip leaves whatever the heap held (the cause of the
solids leaking through the walls and of a parallel liBed2D run ending in a
floating-point exception at its second step).

Test-JohnsonJacksonParticleSlipZeroRef fills freed heap blocks of the
patch's size with 1e300 before each construction, so uninitialised memory
shows as 1e300.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from test_cohesionModels import write_case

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
