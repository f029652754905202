"""The consistent TVD schemes (src/interpolationSchemes) against OpenFOAM's:
the same limiter and face value wherever the field is not flat across a face,
and on flat faces a limiter that depends neither on the sign of round-off nor
on which side of the face it is computed from (what makes serial and
decomposed runs assemble the same matrices; see test_solver.py for the runs).

Test-consistentLimitedSchemes evaluates the schemes face by face on a 1D mesh.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from test_cohesionModels import fmt, write_case

from conftest import Runner

PAIRS = (
    ("limitedLinear 1", "consistentLimitedLinear 1"),
    ("vanLeer", "consistentVanLeer"),
    ("MUSCL", "consistentMUSCL"),
    ("Minmod", "consistentMinmod"),
)
SCHEMES = [scheme for pair in PAIRS for scheme in pair]


@pytest.fixture(scope="module")
def case(foam: Runner, tmp_path_factory: pytest.TempPathFactory) -> Path:
    case = tmp_path_factory.mktemp("limiters")
    write_case(case, 40)
    foam(["blockMesh"], cwd=case, log="log.blockMesh")
    return case


def evaluate(
    foam: Runner, case: Path, values: np.ndarray, ux: float = 1.0
) -> tuple[np.ndarray, np.ndarray]:
    """Limiters and face values, one column per scheme of SCHEMES."""
    (case / "system/limiterTestDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary;"
        " object limiterTestDict; }\n"
        f"U ({ux} 0 0);\nfield {fmt(values)};\n"
        "schemes (" + " ".join(f'"{s}"' for s in SCHEMES) + ");\n"
    )
    out = foam(["Test-consistentLimitedSchemes"], cwd=case).stdout
    rows = np.array(
        [
            [float(v) for v in line.split()[2:]]
            for line in out.splitlines()
            if line.startswith("row ")
        ]
    )
    n = len(SCHEMES)
    assert rows.shape == (values.size - 1, 2 * n)
    return rows[:, :n], rows[:, n:]


def test_same_as_openfoam_where_not_flat(foam: Runner, case: Path) -> None:
    rng = np.random.default_rng(7)
    x = (np.arange(40) + 0.5) / 40
    # smooth, a step and noise: no face is flat
    values = np.sin(6 * x) + (x > 0.5) + 1e-3 * rng.standard_normal(40)
    for ux in (1.0, -1.0):
        lim, face = evaluate(foam, case, values, ux)
        for stock, ours in PAIRS:
            j = SCHEMES.index(ours)
            k = SCHEMES.index(stock)
            assert np.array_equal(lim[:, j], lim[:, k]), (ours, ux)
            assert np.array_equal(face[:, j], face[:, k]), (ours, ux)
        # and the limiters do limit: both 0 (extrema) and 1 (smooth) occur
        assert lim[:, 0].min() == 0 and lim[:, 0].max() == 1


def test_flat_face_is_central_whatever_the_upwind_gradient(
    foam: Runner, case: Path
) -> None:
    """A flat face downstream of a rise and of a fall: OpenFOAM's limiter
    follows the sign of the upwind gradient (1 after the rise, 0 after the
    fall), the consistent one is 1 (smooth) on both."""
    rise = np.array([1.0] * 20 + [2.0] * 20)
    fall = np.array([3.0] * 20 + [2.0] * 20)
    flat_face = 20  # between cells 20 and 21, both 2, upwind cell 20
    lim_rise, face_rise = evaluate(foam, case, rise)
    lim_fall, face_fall = evaluate(foam, case, fall)
    for stock, ours in PAIRS:
        j, k = SCHEMES.index(ours), SCHEMES.index(stock)
        assert lim_rise[flat_face, j] == lim_fall[flat_face, j] == 1, ours
        # the face value is 2 whatever the limiter
        assert face_rise[flat_face, j] == face_fall[flat_face, j] == 2.0
        assert face_rise[flat_face, k] == 2.0
    assert lim_rise[flat_face, 0] == 1 and lim_fall[flat_face, 0] == 0


def test_mirror_image_gives_the_same_limiter(foam: Runner, case: Path) -> None:
    """The two sides of a processor face see the same face mirrored (the flux
    and the face difference change sign).  On a bed at rest with round-off
    noise, the consistent limiter is mirror-invariant to round-off (it is
    continuous where the field is not flat) and OpenFOAM's flips between 0
    and 1 on flat faces."""
    rng = np.random.default_rng(3)
    values = np.full(40, 600.0)
    values[:10] = 300.0
    values *= 1 + 2e-16 * rng.integers(-2, 3, 40)  # round-off of a uniform field
    lim, _ = evaluate(foam, case, values, 1.0)
    lim_mirror, _ = evaluate(foam, case, values[::-1].copy(), -1.0)
    lim_mirror = lim_mirror[::-1]
    for stock, ours in PAIRS:
        j, k = SCHEMES.index(ours), SCHEMES.index(stock)
        assert np.max(np.abs(lim[:, j] - lim_mirror[:, j])) <= 1e-12, ours
        assert np.max(np.abs(lim[:, k] - lim_mirror[:, k])) >= 0.5, stock
