"""The cohesiveFluidisedBed tutorials of issue 6, run on shortened windows.

Each test copies the whole tutorial tree (the variants take their dictionaries
from liBed2D and their shell functions from common/) and runs a variant's
Allrun through its end-time option.
"""

from __future__ import annotations

import math
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFieldFile, FoamFile

from conftest import TOP, Runner, copy_case

TUTORIALS = TOP / "tutorials/cohesiveFluidisedBed"

# The reference case (Table 5 of Askarishahi et al. 2022) and project choices
WIDTH, HEIGHT, DEPTH = 0.0508, 0.13, 0.0032
H0, ALPHA_BED, RHO_S = 0.06, 0.58, 1500.0
U_MF_STUDY, U_BY_UMF = 1.73e-2, 5.0
RHO_G, MU_G = 1.188, 1.79e-5

# A few time steps: the first is 1e-5 s, they grow by 1.2 per step
SHORT = "0.001"
SHORT_PARALLEL = "0.0005"


@pytest.fixture()
def tutorials(tmp_path: Path, foam: Runner) -> Path:
    """A clean copy of tutorials/cohesiveFluidisedBed."""
    tree = copy_case(TUTORIALS, tmp_path / "cohesiveFluidisedBed")
    for clean in sorted(tree.glob("*/Allclean")):
        foam([clean], cwd=clean.parent)
    return tree


def allrun(foam: Runner, case: Path, *options: str, timeout: float = 1800) -> str:
    return foam(
        ["./Allrun", *options], cwd=case, log="log.Allrun", timeout=timeout
    ).stdout


def entry(foam: Runner, case: Path, file: str, name: str) -> str:
    """A dictionary value as the case reads it (includes, #eval expanded)."""
    return foam(
        ["foamDictionary", "-case", case, "-entry", name, "-value", case / file]
    ).stdout.strip()


def time_dirs(case: Path) -> list[float]:
    times = []
    for d in case.iterdir():
        try:
            times.append(float(d.name))
        except ValueError:
            continue
    return sorted(times)


def latest_time(case: Path) -> Path:
    t = time_dirs(case)[-1]
    return next(d for d in case.iterdir() if _is_time(d.name, t))


def _is_time(name: str, t: float) -> bool:
    try:
        return math.isclose(float(name), t, rel_tol=0, abs_tol=1e-12)
    except ValueError:
        return False


def check_mesh_cells(case: Path) -> int:
    log = (case / "log.checkMesh").read_text()
    assert "Mesh OK." in log, log[-2000:]
    found = re.search(r"^\s*cells:\s+(\d+)", log, re.MULTILINE)
    assert found, "no cell count in log.checkMesh"
    return int(found.group(1))


def solids_mass(foam: Runner, case: Path, time: str) -> float:
    """sum(alpha.particles*V)*rho_s at a time."""
    foam(
        ["postProcess", "-func", "writeCellVolumes", "-time", time],
        cwd=case,
        log=f"log.writeCellVolumes.{time}",
    )
    tdir = next(d for d in case.iterdir() if _is_time(d.name, float(time)))
    alpha = np.asarray(FoamFieldFile(tdir / "alpha.particles").internal_field)
    volume = np.asarray(FoamFieldFile(tdir / "V").internal_field)
    return float((alpha * volume).sum() * RHO_S)


def boundary(case: Path) -> dict[str, dict[str, object]]:
    entries = FoamFile(case / "constant/polyMesh/boundary")[None]
    assert isinstance(entries, list)
    return {name: dict(d) for name, d in entries}


def assert_solver_finished(case: Path, end_time: str) -> None:
    log = (case / "log.cohesiveTwoPhaseEulerFoam").read_text()
    assert re.search(r"^End$", log, re.MULTILINE), log[-3000:]
    assert "nan" not in log.lower()
    assert math.isclose(time_dirs(case)[-1], float(end_time), rel_tol=1e-9)


def assert_bed_mass(foam: Runner, case: Path, ny: int) -> float:
    """The initial bed mass against 0.0508*0.06*depth*0.58*1500: setFields
    fills whole cells, so the bed height is H0 to within one cell."""
    mass0 = solids_mass(foam, case, "0")
    analytic = WIDTH * H0 * DEPTH * ALPHA_BED * RHO_S
    one_layer = WIDTH * (HEIGHT / ny) * DEPTH * ALPHA_BED * RHO_S
    assert abs(mass0 - analytic) <= one_layer, (mass0, analytic)
    return mass0


# --------------------------------------------------------------------------- #


def test_liBed2D(foam: Runner, tutorials: Path) -> None:
    case = tutorials / "liBed2D"
    allrun(foam, case, "-endTime", SHORT, "-writeInterval", SHORT)
    assert_solver_finished(case, SHORT)

    # mesh: the parameters of system/meshParameters (default: coarse)
    nx = int(entry(foam, case, "system/meshParameters", "nx"))
    ny = int(entry(foam, case, "system/meshParameters", "ny"))
    assert (nx, ny) == (42, 108)
    assert check_mesh_cells(case) == nx * ny
    patches = boundary(case)
    assert list(patches) == ["inlet", "outlet", "walls", "frontAndBack"]
    assert patches["walls"]["type"] == "wall"
    assert patches["frontAndBack"]["type"] == "empty"

    # fields at the end time
    end = latest_time(case)
    for name in (
        "alpha.particles",
        "alpha.air",
        "U.air",
        "U.particles",
        "p",
        "p_rgh",
        "Theta.particles",
        "T.air",
        "nut.particles",
    ):
        assert (end / name).is_file(), name

    # the bed: its mass at the start and its conservation over the run
    mass0 = assert_bed_mass(foam, case, ny)
    mass1 = solids_mass(foam, case, SHORT)
    assert mass1 == pytest.approx(mass0, rel=1e-3)

    # inlet: superficial velocity u = 5 u_mf, interstitial u/alpha_gas
    u_air = FoamFieldFile(end / "U.air").boundary_field["inlet"]["value"]
    alpha_air = np.asarray(FoamFieldFile(end / "alpha.air").internal_field)
    u_y = np.asarray(u_air)[..., 1]
    bottom = alpha_air[:nx]  # blockMesh numbers the cells row by row
    assert np.allclose(u_y * bottom, U_BY_UMF * U_MF_STUDY, rtol=1e-3)

    # gas: perfect gas at the outlet pressure and 292.6 K gives rho_g
    molweight = float(
        entry(
            foam,
            case,
            "constant/thermophysicalProperties.air",
            "mixture/specie/molWeight",
        )
    )
    p_out = float(entry(foam, case, "0/p_rgh", "boundaryField/outlet/p").split()[-1])
    t_gas = float(entry(foam, case, "0/T.air", "internalField").split()[-1])
    assert p_out * molweight / (8314.47 * t_gas) == pytest.approx(RHO_G, rel=2e-3)
    mu = float(
        entry(
            foam, case, "constant/thermophysicalProperties.air", "mixture/transport/mu"
        )
    )
    assert mu == pytest.approx(MU_G)

    # the cohesive kinetic theory with the reference point's parameters
    coeffs = "RAS/kineticTheoryCoeffs"
    tp = "constant/turbulenceProperties.particles"
    assert entry(foam, case, tp, "RAS/RASModel") == "cohesiveKineticTheory"
    assert entry(foam, case, tp, f"{coeffs}/cohesionModel") == "Gu"
    assert float(entry(foam, case, tp, f"{coeffs}/GuCoeffs/N_Bo")) == 960
    assert float(entry(foam, case, tp, f"{coeffs}/GuCoeffs/alphaCoh1")) == 5e-2
    assert float(entry(foam, case, tp, f"{coeffs}/e")) == 0.9

    # pressure-drop function objects (used by the umf sweep)
    for name in ("pInlet", "pOutlet"):
        assert (case / f"postProcessing/{name}/0/surfaceFieldValue.dat").is_file()

    # Allclean removes everything the Allrun made
    foam(["./Allclean"], cwd=case)
    assert not (case / "0").exists()
    assert not (case / "system/runOptions").exists()
    assert not (case / "constant/polyMesh").exists()


def test_liBed2D_wall_and_drag_options(foam: Runner, tutorials: Path) -> None:
    """-specularity, -wallAdhesion, -frontAndBackWalls and -drag (issue
    13's switches of the case) reach the particle wall conditions, the
    front and back walls' stress and the drag law the solver selects;
    without them the case keeps its defaults (0.01, 0: the Johnson-Jackson
    wall, off, SyamlalOBrien)."""
    case = tutorials / "liBed2D"
    allrun(
        foam,
        case,
        *("-endTime", SHORT, "-writeInterval", SHORT),
        *("-specularity", "0.5", "-drag", "GidaspowErgunWenYu"),
        *("-wallAdhesion", "0.25", "-frontAndBackWalls", "on"),
    )
    assert_solver_finished(case, SHORT)
    end = latest_time(case)
    for name in ("U.particles", "Theta.particles"):
        wall = FoamFieldFile(end / name).boundary_field["walls"]
        value = wall["specularityCoefficient"]
        # v1912 writes it back as a dimensioned scalar
        assert float(np.ravel(getattr(value, "value", value))[-1]) == 0.5, name
    wall = FoamFieldFile(end / "U.particles").boundary_field["walls"]
    assert wall["type"] == "adhesiveJohnsonJacksonSlip"
    assert wall["wallAdhesion"] == 0.25
    # the front and back walls' stress (constant/fvOptions) with the same law
    tau = np.asarray(FoamFieldFile(end / "tauFrontAndBack.particles").internal_field)
    assert tau.max() > 0
    log = (case / "log.cohesiveTwoPhaseEulerFoam").read_text()
    assert "Selecting dragModel for (particles in air): GidaspowErgunWenYu" in log
    assert "specularity 0.5, wallAdhesion 0.25" in log  # frontAndBackWallStress

    defaults = FoamFile(case / "constant/cohesionParameters")
    assert defaults["specularity"] == 0.01
    assert defaults["dragModel"] == "SyamlalOBrien"
    assert defaults["wallAdhesion"] == 0
    assert defaults["frontAndBackWalls"] is False


def test_liBed2D_fine_mesh_is_the_studys(foam: Runner, tutorials: Path) -> None:
    """-fine selects the 0.6 mm (4 d_p) mesh of the study: 85 x 217 cells."""
    case = tutorials / "liBed2D"
    (case / "system/runOptions").write_text("resolution fine;\n")
    foam(["blockMesh"], cwd=case, log="log.blockMesh")
    foam(["checkMesh"], cwd=case, log="log.checkMesh")
    assert check_mesh_cells(case) == 85 * 217
    assert WIDTH / 85 == pytest.approx(4 * 148e-6, rel=0.02)


def test_liBedGmsh(foam: Runner, tutorials: Path) -> None:
    case = tutorials / "liBedGmsh"
    allrun(foam, case, "-endTime", SHORT, "-writeInterval", SHORT)
    assert_solver_finished(case, SHORT)
    assert (case / "liBed.msh").is_file()

    # the blockMesh variant's mesh, for comparison
    reference = tutorials / "liBed2D"
    foam(["blockMesh"], cwd=reference, log="log.blockMesh")
    ref_patches = boundary(reference)
    patches = boundary(case)
    assert set(patches) == set(ref_patches)
    for name, ref in ref_patches.items():
        assert patches[name]["type"] == ref["type"], name
        assert patches[name]["nFaces"] == ref["nFaces"], name

    nx = int(entry(foam, reference, "system/meshParameters", "nx"))
    ny = int(entry(foam, reference, "system/meshParameters", "ny"))
    assert check_mesh_cells(case) == nx * ny
    assert_bed_mass(foam, case, ny)
    for name in ("alpha.particles", "U.particles", "Theta.particles", "p"):
        assert (latest_time(case) / name).is_file(), name

    foam(["./Allclean"], cwd=case)
    assert not (case / "liBed.msh").exists()
    assert sorted(p.name for p in case.iterdir()) == ["Allclean", "Allrun", "liBed.geo"]


@pytest.mark.parallel
def test_liBedPseudo2D(foam: Runner, tutorials: Path) -> None:
    case = tutorials / "liBedPseudo2D"
    allrun(
        foam,
        case,
        "-np",
        "2",
        "-endTime",
        SHORT_PARALLEL,
        "-writeInterval",
        SHORT_PARALLEL,
    )
    assert_solver_finished(case, SHORT_PARALLEL)

    decompose = (case / "log.decomposePar").read_text()
    assert "Selecting decompositionMethod metis" in decompose
    for rank in (0, 1):
        assert (case / f"processor{rank}/constant/polyMesh").is_dir()
    log = (case / "log.cohesiveTwoPhaseEulerFoam").read_text()
    assert re.search(r"^nProcs\s*:\s*2$", log, re.MULTILINE)

    nx = int(entry(foam, case, "system/meshParameters", "nx"))
    ny = int(entry(foam, case, "system/meshParameters", "ny"))
    nz = int(entry(foam, case, "system/meshParameters", "nz"))
    assert (nx, ny, nz) == (42, 108, 3)
    assert check_mesh_cells(case) == nx * ny * nz

    # front and back are walls with the side walls' conditions: Johnson-
    # Jackson (adhesiveJohnsonJacksonSlip without adhesion is that exactly)
    patches = boundary(case)
    assert patches["frontAndBack"]["type"] == "wall"
    end = latest_time(case)
    for field, bc in (
        ("U.particles", "adhesiveJohnsonJacksonSlip"),
        ("Theta.particles", "JohnsonJacksonParticleTheta"),
    ):
        bf = FoamFieldFile(end / field).boundary_field
        assert bf["frontAndBack"]["type"] == bc
        assert bf["walls"]["type"] == bc
    particle_walls = FoamFieldFile(end / "U.particles").boundary_field
    assert particle_walls["frontAndBack"]["wallAdhesion"] == 0
    assert_bed_mass(foam, case, ny)


def test_liBed2D_conserves_the_solids(foam: Runner, tutorials: Path) -> None:
    """0.1 s on the preview mesh: the bed keeps its mass to 1e-6 (measured
    1.6e-7).  The walls use adhesiveJohnsonJacksonSlip, at wallAdhesion 0
    JohnsonJacksonParticleSlipZeroRef's law (a zero wall velocity); with v1912's
    JohnsonJacksonParticleSlip the wall velocity is whatever the heap held
    (test_kineticTheoryBoundaryConditions.py), and an earlier run of this
    tutorial lost 0.3 % of the bed per second."""
    case = tutorials / "liBed2D"
    allrun(foam, case, "-resolution", "preview", "-endTime", "0.1")
    assert_solver_finished(case, "0.1")
    mass0 = solids_mass(foam, case, "0")
    assert solids_mass(foam, case, "0.1") == pytest.approx(mass0, rel=1e-6)


@pytest.mark.slow
def test_umf_sweep(foam: Runner, tutorials: Path) -> None:
    case = tutorials / "umf"
    out = allrun(foam, case, "-quick")
    assert "u_mf =" in out and "deviation" in out
    table = np.loadtxt(case / "umf.dat", ndmin=2)
    assert table.shape[0] == 2
    header = (case / "umf.dat").read_text().splitlines()[1]
    found = re.search(r"u_mf (\S+) m/s", header)
    assert found
    u_mf = float(found.group(1))
    # same order of magnitude as the study's value (the quick sweep has a
    # single point on each line)
    assert 0.5 * U_MF_STUDY < u_mf < 2 * U_MF_STUDY
    # the fluidised bed carries its weight, less the share the walls take
    weight = H0 * ALPHA_BED * RHO_S * 9.81
    assert table[1, 1] == pytest.approx(weight, rel=0.1)
    assert table[0, 1] < 0.6 * weight  # 0.5 x study's u_mf: still packed
    for run in ("UbyUmf0.5", "UbyUmf2"):
        assert_solver_finished(case / "cases" / run, "0.3")


def test_tutorial_scripts_are_posix_sh() -> None:
    """The Allrun/Allclean scripts parse with sh -n."""
    scripts = sorted(TOP.glob("tutorials/**/All*"))
    assert len(scripts) >= 10
    for script in scripts:
        subprocess.run(["sh", "-n", str(script)], check=True)
