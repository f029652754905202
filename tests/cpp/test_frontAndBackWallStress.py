"""The fvOption frontAndBackWallStress: the front and back walls of a
pseudo-2D bed on a 2D mesh (issue 13, docs/model-identification.md).

Test-frontAndBackWallStress builds the option on uniform fields and prints
its sink coefficient K and wall stress tau; here the wall law is evaluated
independently from its definition (the plane Poiseuille wall, d = 6/W):

    f_JJ = c/(c + d),  c = pi alpha g0 phi sqrt(3 Theta)/(6 (nu - nu_fric) alphaMax)
    f    = min(f_JJ + wallAdhesion tau_y/(alpha rho nu d |u|), 1)
    tau  = alpha rho nu d f |u|,   K = (2/W) alpha rho nu d f

and checked in its limits: no walls (K = 0), Johnson-Jackson alone, the
adhesion, the held bed (the Hele-Shaw friction 12 alpha rho nu/W^2), a bed
at rest.  On the solver: walls of zero specularity and adhesion change no
bit, and walls that hold slow the solids.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFieldFile
from test_cohesionModels import write_case
from test_solver import reference_bed

from conftest import Runner

HEADER = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"
DEPTH = 0.0032  # the 2D mesh's thickness [m]
STATE = {
    "alpha": 0.55,
    "rho": 1500.0,
    "nu": 2e-3,
    "nuFric": 5e-4,
    "gs0": 4.0,
    "Theta": 1e-4,
    "tauY": 50.0,
    "Ux": 0.012,
    "Uy": -0.016,
    "alphaMax": 0.63,
}


def law(
    state: dict[str, float], specularity: float, adhesion: float, depth: float
) -> tuple[float, float]:
    """(K, tau) of the wall law, from its definition."""
    s = state
    d = 6 / depth
    c = (
        math.pi
        * s["alpha"]
        * s["gs0"]
        * specularity
        * math.sqrt(3 * s["Theta"])
        / (6 * (s["nu"] - s["nuFric"]) * s["alphaMax"])
    )
    speed = math.hypot(s["Ux"], s["Uy"])
    no_slip = s["alpha"] * s["rho"] * s["nu"] * d  # stress per f and |u|
    f_adhesion = adhesion * s["tauY"] / (no_slip * speed) if speed > 0 else math.inf
    f = min(c / (c + d) + (f_adhesion if adhesion > 0 else 0.0), 1.0)
    return 2 / depth * no_slip * f, no_slip * f * speed


def write_mesh_case(case: Path, depth_cells: int = 0) -> None:
    """A 4 x 3 cell 2D bed 3.2 mm thick (front and back empty), or with
    depth_cells its depth resolved between front and back walls."""
    (case / "system").mkdir(parents=True, exist_ok=True)
    (case / "constant").mkdir(exist_ok=True)
    (case / "system/controlDict").write_text(
        HEADER % "controlDict" + "application none;\nstartTime 0;\nendTime 1;\n"
        "deltaT 1;\nwriteControl timeStep;\nwriteInterval 1;\n"
    )
    (case / "system/fvSchemes").write_text(
        HEADER % "fvSchemes" + "ddtSchemes { default Euler; }\n"
        "gradSchemes { default Gauss linear; }\ndivSchemes { default none; }\n"
        "laplacianSchemes { default none; }\n"
        "interpolationSchemes { default linear; }\n"
        "snGradSchemes { default corrected; }\n"
    )
    (case / "system/fvSolution").write_text(HEADER % "fvSolution")
    nz = depth_cells or 1
    front = "wall" if depth_cells else "empty"
    (case / "system/blockMeshDict").write_text(
        HEADER
        % "blockMeshDict"
        + f"vertices ((0 0 0) (0.01 0 0) (0.01 0.01 0) (0 0.01 0) (0 0 {DEPTH})"
        f" (0.01 0 {DEPTH}) (0.01 0.01 {DEPTH}) (0 0.01 {DEPTH}));\n"
        f"blocks (hex (0 1 2 3 4 5 6 7) (4 3 {nz}) simpleGrading (1 1 1));\n"
        "boundary ( walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4)"
        f" (3 7 6 2)); }} frontAndBack {{ type {front};"
        " faces ((0 3 2 1) (4 5 6 7)); } );\n"
    )


def write_option(case: Path, body: str) -> None:
    (case / "constant/fvOptions").write_text(
        HEADER % "fvOptions"
        + "walls\n{\n    type frontAndBackWallStress;\n    phase particles;\n"
        + body
        + "\n}\n"
    )


def evaluate(
    foam: Runner, case: Path, body: str, check: bool = True, **state: float
) -> dict[str, float] | str:
    write_option(case, body)
    values = {**STATE, **state}
    args = [a for k, v in values.items() for a in (f"-{k}", repr(float(v)))]
    proc = foam(["Test-frontAndBackWallStress", *args], cwd=case, check=check)
    if not check:
        return proc.stdout + proc.stderr
    rows = [line.split() for line in proc.stdout.splitlines()]
    keys = ("K", "tau", "uniform", "inactive")
    return {r[0]: float(r[1]) for r in rows if len(r) == 2 and r[0] in keys}


@pytest.fixture(scope="module")
def case(foam: Runner, tmp_path_factory: pytest.TempPathFactory) -> Path:
    case = tmp_path_factory.mktemp("frontAndBack")
    write_mesh_case(case)
    foam(["blockMesh"], cwd=case, log="log.blockMesh")
    return case


@pytest.mark.parametrize(
    ("specularity", "adhesion", "state", "regime"),
    [
        (0.0, 0.0, {}, "no walls"),
        (0.5, 0.0, {}, "Johnson-Jackson"),
        (0.01, 0.5, {}, "adhesion"),
        (0.01, 0.5, {"tauY": 500.0}, "held"),
        (0.01, 0.5, {"Ux": 0.0, "Uy": 0.0}, "at rest"),
        (1.0, 0.0, {"Theta": 0.0}, "no fluctuations"),
    ],
    ids=lambda v: v if isinstance(v, str) else None,
)
def test_the_option_is_the_wall_law(
    foam: Runner,
    case: Path,
    specularity: float,
    adhesion: float,
    state: dict[str, float],
    regime: str,
) -> None:
    out = evaluate(
        foam,
        case,
        f"specularityCoefficient {specularity}; wallAdhesion {adhesion};",
        **state,
    )
    assert isinstance(out, dict)
    assert out["uniform"] == 1
    k, tau = law({**STATE, **state}, specularity, adhesion, DEPTH)
    assert out["K"] == pytest.approx(k, rel=1e-12, abs=0), regime
    assert out["tau"] == pytest.approx(tau, rel=1e-12, abs=0), regime
    hele_shaw = 12 * STATE["alpha"] * STATE["rho"] * STATE["nu"] / DEPTH**2
    if regime in ("no walls", "no fluctuations"):
        # no wall collisions without fluctuations: Johnson-Jackson is free slip
        assert out["K"] == 0 and out["tau"] == 0
    elif regime in ("held", "at rest"):
        assert out["K"] == pytest.approx(hele_shaw, rel=1e-12)
    else:
        assert 0 < out["K"] < hele_shaw


def test_depth_entry_overrides_the_mesh(foam: Runner, case: Path) -> None:
    """depth: the walls' distance when the mesh's thickness is not it."""
    out = evaluate(
        foam, case, "specularityCoefficient 0.2; wallAdhesion 0.1; depth 0.01;"
    )
    assert isinstance(out, dict)
    k, tau = law(STATE, 0.2, 0.1, 0.01)
    assert out["K"] == pytest.approx(k, rel=1e-12)
    assert out["tau"] == pytest.approx(tau, rel=1e-12)


@pytest.mark.parametrize(
    ("body", "words"),
    [
        (
            "specularityCoefficient 0.01; wallAdhesion 0.5; wallAdhesio 1;",
            ["'wallAdhesio'", "walls", "frontAndBackWallStress"],
        ),
        (
            "specularityCoefficient 0.01; wallAdhesion 0.5; depth 0;",
            ["'depth' = 0", "depth > 0"],
        ),
        (
            "specularityCoefficient 2; wallAdhesion 0.5;",
            ["'specularityCoefficient' = 2", "specularityCoefficient <= 1"],
        ),
        ("specularityCoefficient 0.01;", ["'wallAdhesion'"]),
    ],
    ids=["unknown-entry", "depth-zero", "specularity-range", "missing-adhesion"],
)
def test_bad_entries_are_fatal(
    foam: Runner, case: Path, body: str, words: list[str]
) -> None:
    out = evaluate(foam, case, body, check=False)
    assert isinstance(out, str)
    assert "FOAM FATAL" in out, out[-2000:]
    text = " ".join(out.split())
    for word in words:
        assert word in text, text[-2000:]


def test_a_mesh_with_the_walls_refuses_them(foam: Runner, tmp_path: Path) -> None:
    """A pseudo-2D mesh (depth resolved, front and back walls) has the walls:
    active there the option is a fatal error; inactive it is accepted."""
    write_mesh_case(tmp_path, depth_cells=3)
    foam(["blockMesh"], cwd=tmp_path, log="log.blockMesh")
    body = "specularityCoefficient 0.01; wallAdhesion 0.5;"
    out = evaluate(foam, tmp_path, body, check=False)
    assert isinstance(out, str)
    text = " ".join(out.split())
    assert "FOAM FATAL" in text and "on a 2D mesh" in text, text[-2000:]
    assert "3 geometric directions" in text
    inactive = evaluate(foam, tmp_path, "active no; " + body)
    assert isinstance(inactive, dict) and inactive["inactive"] == 1


def test_a_1D_line_of_cells_is_refused(foam: Runner, tmp_path: Path) -> None:
    write_case(tmp_path, 5)  # walls all round: geometrically 3D
    foam(["blockMesh"], cwd=tmp_path, log="log.blockMesh")
    out = evaluate(
        foam, tmp_path, "specularityCoefficient 0; wallAdhesion 0;", check=False
    )
    assert isinstance(out, str) and "on a 2D mesh" in " ".join(out.split())


STEPS, DT_BED = 20, 1e-4


@pytest.fixture(scope="module")
def beds(foam: Runner, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """The reference bed, 20 steps: without the option (the tutorial's
    default, off), with walls of zero specularity and adhesion, and with
    walls that hold a cohesive powder (wallAdhesion 1e3) on all four sides
    and on the side walls only."""
    root = tmp_path_factory.mktemp("frontAndBackBeds")
    out: dict[str, Path] = {}
    for name, options in (
        ("off", "specularity 0;"),
        ("zero", "specularity 0; wallAdhesion 0; frontAndBackWalls on;"),
        ("held", "wallAdhesion 1e3; frontAndBackWalls on;"),
        ("side", "wallAdhesion 1e3; frontAndBackWalls off;"),
    ):
        case = reference_bed(foam, root / name, STEPS, DT_BED)
        run_options = case / "system/runOptions"
        run_options.write_text(run_options.read_text() + options + "\n")
        foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.run")
        out[name] = case
    return out


def end_field(case: Path, name: str) -> np.ndarray:
    return np.asarray(
        FoamFieldFile(case / f"{STEPS * DT_BED:.6g}" / name).internal_field
    )


def test_walls_of_nothing_change_no_bit(beds: dict[str, Path]) -> None:
    """Specularity 0 and adhesion 0: K = 0, the run equals the one without
    the option bit for bit; only the walls' stress field is added (0)."""
    for name in ("U.particles", "U.air", "alpha.particles", "Theta.particles", "p"):
        assert np.array_equal(
            end_field(beds["off"], name), end_field(beds["zero"], name)
        ), name
    assert np.all(end_field(beds["zero"], "tauFrontAndBack.particles") == 0)
    end = beds["off"] / f"{STEPS * DT_BED:.6g}"
    assert not (end / "tauFrontAndBack.particles").exists()
    log = (beds["zero"] / "log.run").read_text()
    assert "front and back walls of phase particles: depth 0.0032" in log


def test_walls_that_hold_slow_the_solids(beds: dict[str, Path]) -> None:
    """Walls that hold a cohesive powder: with the front and back walls too
    the solids move slower than with the side walls alone, and the walls'
    stress is positive in the bed."""
    alpha = end_field(beds["held"], "alpha.particles")
    bed = alpha > 0.3

    def speed(case: Path) -> float:
        u = np.linalg.norm(end_field(case, "U.particles"), axis=1)
        return float(np.average(u[bed], weights=alpha[bed]))

    assert speed(beds["held"]) < 0.2 * speed(beds["side"])  # measured: 0.06
    tau = end_field(beds["held"], "tauFrontAndBack.particles")
    assert tau[bed].max() > 0
