"""Tests of libcohesiveFunctionObjects.so (src/functionObjects).

Synthetic checks run ``postProcess -func`` on time directories written here
with known fields; in-run checks use the stock RAS fluidisedBed (6000 cells,
kineticTheory: no Rtau there, so R_tau is taken from given fields).
"""

from __future__ import annotations

import functools
import hashlib
import math
import re
import shutil
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFile
from test_solver import field

from cohesivefoam.regimes import REGIMES as REGIME_NAMES
from conftest import FOAM_ENV, STOCK_TUTORIALS, TOP, Runner, copy_case

FLUIDISED_BED = STOCK_TUTORIALS / "multiphase/twoPhaseEulerFoam/RAS/fluidisedBed"
LIBS = 'libs ("libcohesiveFunctionObjects.so");'
NCELLS = 6000

# #includeFunc / postProcess -func find the project's templates through
# WM_PROJECT_SITE (the project's etc/ as a site etc directory)
SITE_ENV = {**FOAM_ENV, "WM_PROJECT_SITE": str(TOP)}


@pytest.fixture(scope="session")
def site_foam() -> Runner:
    return Runner(SITE_ENV)


@pytest.fixture(scope="session")
def meshed_bed(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The stock fluidisedBed with its mesh and initial fields made."""
    case = copy_case(FLUIDISED_BED, tmp_path_factory.mktemp("bed") / "base")
    runner = Runner(FOAM_ENV)
    runner(["blockMesh"], cwd=case, log="log.blockMesh")
    shutil.copy(case / "0/alpha.particles.orig", case / "0/alpha.particles")
    shutil.copy(case / "0/alpha.air.orig", case / "0/alpha.air")
    runner(["setFields"], cwd=case, log="log.setFields")
    return case


def clone(meshed: Path, dst: Path) -> Path:
    shutil.copytree(meshed, dst)
    return dst


# --------------------------------------------------------------------------
# Case editing and output reading


def set_control(case: Path, functions: str, **entries: str) -> None:
    """Replace the functions of system/controlDict and set entries."""
    path = case / "system/controlDict"
    text = path.read_text()
    text = text[: text.index("functions")]
    for key, value in entries.items():
        text, n = re.subn(rf"(?m)^{key}\s+[^;]*;", f"{key} {value};", text)
        if n == 0:
            text += f"\n{key} {value};\n"
    path.write_text(text + "\nfunctions\n{\n" + functions + "\n}\n")


def patches(case: Path) -> list[tuple[str, str]]:
    text = (case / "constant/polyMesh/boundary").read_text()
    return re.findall(r"(\w+)\s*\{\s*type\s+(\w+);", text)


def write_field(
    case: Path,
    time: str,
    name: str,
    values: float | Sequence[float] | np.ndarray,
    dims: str = "[0 0 0 0 0 0 0]",
) -> None:
    """Write a volScalarField/volVectorField with calculated patches."""
    arr = np.asarray(values, dtype=float)
    vector = arr.shape[-1:] == (3,)
    cls = "volVectorField" if vector else "volScalarField"

    def fmt(v: np.ndarray) -> str:
        return (
            "(" + " ".join(repr(float(x)) for x in v) + ")"
            if vector
            else repr(float(v))
        )

    if arr.ndim == (1 if vector else 0):
        internal = f"uniform {fmt(arr)}"
        zero = internal
    else:
        kind = "List<vector>" if vector else "List<scalar>"
        body = "\n".join(fmt(v) for v in arr)
        internal = f"nonuniform {kind} {len(arr)}\n(\n{body}\n)"
        zero = "uniform (0 0 0)" if vector else "uniform 0"
    bcs = "\n".join(
        f"    {p} {{ type empty; }}"
        if t == "empty"
        else f"    {p} {{ type calculated; value {zero}; }}"
        for p, t in patches(case)
    )
    (case / time).mkdir(exist_ok=True)
    (case / time / name).write_text(
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
        f"    class {cls};\n    object {name};\n}}\n"
        f"dimensions {dims};\ninternalField {internal};\n"
        f"boundaryField\n{{\n{bcs}\n}}\n"
    )


def face_geometry(case: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Area vectors S_f, owners and neighbours (internal faces) of the mesh."""
    mesh = case / "constant/polyMesh"
    digest = hashlib.sha1()
    for name in ("points", "faces", "owner", "neighbour"):
        digest.update((mesh / name).read_bytes())
    return _face_geometry(digest.hexdigest(), mesh)


@functools.cache
def _face_geometry(
    digest: str, mesh: Path
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """face_geometry of the mesh whose files hash to digest (parsed once:
    every clone of the stock bed has the same mesh)."""
    points = np.asarray(FoamFile(mesh / "points")[None], dtype=float)
    sf = []
    for face in FoamFile(mesh / "faces")[None]:
        loop = points[np.asarray(face, dtype=int)]
        # the polygon's area vector: half the sum of the edge cross products
        sf.append(0.5 * np.cross(loop, np.roll(loop, -1, axis=0)).sum(axis=0))
    owner = np.asarray(FoamFile(mesh / "owner")[None], dtype=int)
    neighbour = np.asarray(FoamFile(mesh / "neighbour")[None], dtype=int)
    return np.array(sf), owner, neighbour


def write_solids(
    case: Path,
    time: str,
    alpha: float | Sequence[float] | np.ndarray,
    u: Sequence[float] | np.ndarray,
) -> None:
    """alpha.particles, U.particles and their solids' volume flux
    alphaPhi.particles = (eps_s U)_f . S_f (linear interpolation inside,
    the cell's value on the boundary faces), the face field that
    solidsMotion flux (the default) reads on saved times.  For a uniform
    eps_s U its reconstruction is eps_s U exactly."""
    write_field(case, time, "alpha.particles", alpha)
    write_field(case, time, "U.particles", u, "[0 1 -1 0 0 0 0]")
    sf, owner, neighbour = face_geometry(case)
    ncells = int(owner.max()) + 1
    j = np.broadcast_to(
        np.asarray(alpha, dtype=float).reshape(-1, 1) * np.asarray(u, dtype=float),
        (ncells, 3),
    )
    nin = len(neighbour)
    jf = np.concatenate([0.5 * (j[owner[:nin]] + j[neighbour]), j[owner[nin:]]])
    flux = np.einsum("ij,ij->i", jf, sf)
    boundary = (case / "constant/polyMesh/boundary").read_text()
    bcs = []
    for name, kind, n, start in re.findall(
        r"(\w+)\s*\{\s*type\s+(\w+);[^}]*?nFaces\s+(\d+);\s*startFace\s+(\d+);",
        boundary,
    ):
        if kind == "empty":
            bcs.append(f"    {name} {{ type empty; }}")
            continue
        first = int(start)
        values = " ".join(repr(float(f)) for f in flux[first : first + int(n)])
        bcs.append(
            f"    {name} {{ type calculated;"
            f" value nonuniform List<scalar> {n}({values}); }}"
        )
    internal = "\n".join(repr(float(f)) for f in flux[:nin])
    (case / time / "alphaPhi.particles").write_text(
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
        "    class surfaceScalarField;\n    object alphaPhi.particles;\n}\n"
        "dimensions [0 3 -1 0 0 0 0];\noriented oriented;\n"
        f"internalField nonuniform List<scalar> {nin}\n(\n{internal}\n);\n"
        "boundaryField\n{\n" + "\n".join(bcs) + "\n}\n"
    )


def read_dat(path: Path) -> tuple[list[str], list[list[str]]]:
    lines = path.read_text().splitlines()
    assert lines[0].startswith("#"), path
    rows = [ln.split() for ln in lines[1:] if ln.strip()]
    return lines[0][1:].split(), rows


def last_row(path: Path) -> dict[str, float]:
    header, rows = read_dat(path)
    return {k: float(v) for k, v in zip(header, rows[-1], strict=True) if k != "regime"}


def out(case: Path, name: str, fname: str, start: str = "0") -> Path:
    return case / "postProcessing" / name / start / fname


# --------------------------------------------------------------------------
# Synthetic postProcess checks

TIMES = ["1", "2", "3", "4"]


@pytest.fixture()
def synthetic(meshed_bed: Path, tmp_path: Path) -> Path:
    """Saved times 1..4 with prescribed fields (bed fully at eps_s 0.5/0.25).

    U alternates between (1 3 0) and (0 1 0) with eps_s 0.5 and 0.25;
    Theta = 0.01 t; Rtau = 0.5 at odd, 2 at even times; pTensile = -1,
    pCompressive = 4.
    """
    case = clone(meshed_bed, tmp_path / "synthetic")
    for i, t in enumerate(TIMES):
        even = i % 2 == 1
        write_solids(case, t, 0.25 if even else 0.5, [0, 1, 0] if even else [1, 3, 0])
        write_field(case, t, "Theta.particles", 0.01 * float(t), "[0 2 -2 0 0 0 0]")
        write_field(case, t, "Rtau.particles", 2.0 if even else 0.5)
        write_field(case, t, "pTensile.particles", -1.0, "[1 -1 -2 0 0 0 0]")
        write_field(case, t, "pCompressive.particles", 4.0, "[1 -1 -2 0 0 0 0]")
    return case


def post(runner: Runner, case: Path, func: str, *extra: str) -> None:
    runner(
        ["postProcess", "-func", func, "-noZero", *extra], cwd=case, log=f"log.{func}"
    )


def decompose(runner: Runner, case: Path, n: str) -> None:
    """Split the saved times 1:4 over two ranks, simple (n: ranks per axis)."""
    (case / "system/decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary;"
        " object decomposeParDict; }\n"
        "numberOfSubdomains 2;\nmethod simple;\n"
        f"coeffs {{ n ({n}); }}\nsimpleCoeffs {{ n ({n}); delta 0.001; }}\n"
    )
    runner(["decomposePar", "-time", "1:4"], cwd=case, log="log.decomposePar")


def post_parallel(runner: Runner, case: Path, func: str) -> None:
    """postProcess -func on the two ranks of a decomposed case."""
    runner(
        [
            "mpirun",
            "--allow-run-as-root",
            "--oversubscribe",
            "-np",
            "2",
            "postProcess",
            "-func",
            func,
            "-noZero",
            "-parallel",
        ],
        cwd=case,
        log=f"log.{func}",
    )


def test_variance_of_alternating_velocity(site_foam: Runner, synthetic: Path) -> None:
    post(site_foam, synthetic, "solidsVelocityVariance")
    # weights 0.5, 0.25: U_s = (2/3, 7/3); var = w1 w2/(w1+w2)^2 d^2, d = (1, 2)
    c = 0.5 * 0.25 / 0.75**2
    row = last_row(out(synthetic, "solidsVelocityVariance", "variance.dat"))
    assert row["axial"] == pytest.approx(4 * c, rel=1e-10)
    assert row["lateral"] == pytest.approx(c, rel=1e-10)
    # the per-cell fields are written at the last time
    umean = (synthetic / "4" / "solidsVelocityVariance:UMean").read_text()
    m = re.search(r"internalField\s+uniform\s+\(([^)]*)\)", umean)
    assert m is not None, umean[:400]
    assert [float(v) for v in m.group(1).split()] == pytest.approx(
        [2 / 3, 7 / 3, 0], abs=1e-14
    )
    var = (synthetic / "4" / "solidsVelocityVariance:UVariance").read_text()
    m = re.search(r"internalField\s+uniform\s+\(([^)]*)\)", var)
    assert m is not None, var[:400]
    # xx xy xz yy yz zz
    assert [float(v) for v in m.group(1).split()] == pytest.approx(
        [c, 2 * c, 0, 4 * c, 0, 0], abs=1e-14
    )


@pytest.mark.parametrize(
    ("func", "typo", "meant"),
    [
        ("fluidizationRegime", "alphamin", "alphaMin"),
        ("bedStatistics", "nAlphabins", "nAlphaBins"),
        ("shearYieldRatio", "rtauMax", "RtauMax"),
        ("granularTemperatureAverage", "theta", "Theta"),
        ("solidsVelocityVariance", "restartOnrestart", "restartOnRestart"),
    ],
)
def test_misspelled_entry_is_an_error(
    site_foam: Runner, synthetic: Path, func: str, typo: str, meant: str
) -> None:
    """Issue 14: a misspelled entry is a fatal error that names it and the
    entry meant (it used to be ignored, the default silently used)."""
    proc = site_foam(
        ["postProcess", "-func", f"{func}({typo}=1)", "-noZero"],
        cwd=synthetic,
        log=f"log.{func}.typo",
        check=False,
    )
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0, text[-2000:]
    assert f"Unknown entry '{typo}' (did you mean '{meant}'?)" in text, text[-2000:]


def test_notes_entry_is_ignored(site_foam: Runner, synthetic: Path) -> None:
    """The documented opt-out: an entry 'notes' is accepted and ignored."""
    func = "granularTemperatureAverage(notes=tried)"
    post(site_foam, synthetic, func)
    # postProcess names the object after the call, arguments included
    assert out(synthetic, func, "Theta.dat").is_file()


def test_window_after_the_end_is_warned(
    site_foam: Runner, meshed_bed: Path, tmp_path: Path
) -> None:
    """Issue 14: timeStart after the run's endTime used to write nothing
    without a word; now a warning names the object and both times."""
    case = clone(meshed_bed, tmp_path / "late")
    functions = (
        "    granularTemperatureAverage { #includeEtc "
        '"caseDicts/postProcessing/granularTemperatureAverage" timeStart 1; }'
    )
    set_control(case, functions, endTime="0.0004")
    proc = site_foam(["twoPhaseEulerFoam"], cwd=case, log="log.run")
    text = proc.stdout + proc.stderr
    assert "timeStart = 1 is after the run's endTime = 0.0004" in text, text[-3000:]


def test_granular_temperature_mean(site_foam: Runner, synthetic: Path) -> None:
    post(site_foam, synthetic, "granularTemperatureAverage")
    header, rows = read_dat(out(synthetic, "granularTemperatureAverage", "Theta.dat"))
    assert header == [
        "time",
        "Theta_instant",
        "Theta_mean",
        "Theta_stdErr",
        "nBatches",
        "batchSize",
        "windowStart",
        "Theta_drift",
    ]
    assert [r[0] for r in rows] == TIMES
    # 4 samples: 4 closed batches of 1 (the standard error is the batch
    # means' one: 4 batches are enough to have one), window from time 1;
    # the drift needs 8 batches
    assert [r[4:] for r in rows][-1] == ["4", "1", "1", "nan"]
    w = np.array([0.5, 0.25, 0.5, 0.25])
    theta = 0.01 * np.arange(1, 5)
    expected = np.cumsum(w * theta) / np.cumsum(w)
    assert [float(r[1]) for r in rows] == pytest.approx(theta, rel=1e-10)
    assert [float(r[2]) for r in rows] == pytest.approx(expected, rel=1e-10)


def test_uniform_rtau_gives_step_cdf(site_foam: Runner, synthetic: Path) -> None:
    post(site_foam, synthetic, "shearYieldRatio")
    header, rows = read_dat(out(synthetic, "shearYieldRatio", "F.dat"))
    assert header == ["time", "F_Rtau_lt_1", "nSamples"]
    assert [float(r[1]) for r in rows] == pytest.approx([1, 0.5, 2 / 3, 0.5])
    assert [float(r[2]) for r in rows] == [1, 2, 3, 4]
    header, rows = read_dat(out(synthetic, "shearYieldRatio", "RtauCDF.dat"))
    assert header == ["Rtau_upper", "count", "CDF"]
    assert len(rows) == 80 + 2
    upper = np.array([float(r[0]) for r in rows])
    count = np.array([float(r[1]) for r in rows])
    cdf = np.array([float(r[2]) for r in rows])
    assert upper[0] == pytest.approx(1e-4) and upper[-2] == pytest.approx(1e4)
    assert math.isinf(upper[-1])
    assert count.sum() == 4 * NCELLS
    # two steps: half of the samples at 0.5, half at 2
    assert set(np.nonzero(count)[0]) == {
        int(np.searchsorted(upper, 0.5, side="right")),
        int(np.searchsorted(upper, 2.0, side="right")),
    }
    assert cdf[upper < 0.5].max(initial=0) == 0
    assert cdf[(upper > 0.5) & (upper < 2)] == pytest.approx(0.5)
    assert cdf[-1] == pytest.approx(1)


def test_bed_statistics_and_regime(site_foam: Runner, synthetic: Path) -> None:
    post(site_foam, synthetic, "bedStatistics")
    row = last_row(out(synthetic, "bedStatistics", "bedStatistics.dat"))
    assert row["alphaBed"] == pytest.approx(0.375, rel=1e-10)
    # emulsion (eps_s >= 0.3): only the eps_s = 0.5 samples
    assert row["alphaEmulsion"] == pytest.approx(0.5, rel=1e-10)
    speed = (0.5 * math.sqrt(10) + 0.25 * 1) / 0.75
    assert row["meanSolidsSpeed"] == pytest.approx(speed, rel=1e-10)
    assert row["tensileToCompressive"] == pytest.approx(0.25, rel=1e-10)
    _, prof = read_dat(out(synthetic, "bedStatistics", "alphaProfile.dat"))
    assert len(prof) == 50
    assert [float(r[1]) for r in prof] == pytest.approx([0.375] * 50, rel=1e-10)
    _, cdf = read_dat(out(synthetic, "bedStatistics", "alphaCDF.dat"))
    counts = {i: float(r[1]) for i, r in enumerate(cdf) if float(r[1]) > 0}
    assert counts == {25: 2 * NCELLS, 50: 2 * NCELLS}
    voidage = (synthetic / "4" / "bedStatistics:voidageMean").read_text()
    assert re.search(r"internalField\s+uniform 0.625;", voidage), voidage[:400]

    post(site_foam, synthetic, "fluidizationRegime")
    header, rows = read_dat(out(synthetic, "fluidizationRegime", "regime.dat"))
    assert header[:3] == ["time", "regime", "F_Rtau_lt_1"]
    # the whole bed rises (u_y 3 and 1 with eps_s 0.5 and 0.25): its centre
    # of mass at sum(eps_s u_y V)/sum(eps_s V) = 1.75/0.75, a lifted plug
    lift = float(rows[-1][header.index("liftVelocity")])
    assert lift == pytest.approx(1.75 / 0.75, rel=1e-10)
    assert {r[1] for r in rows} == {"liftedPlug"}
    # with the lift-off test out of reach, F decides: 1 after the first
    # sample, but the bed moves: not bubble-less; then F = 0.5
    func = "fluidizationRegime(liftVelocityMax=100)"
    post(site_foam, synthetic, func)
    header, rows = read_dat(out(synthetic, func, "regime.dat"))
    assert rows[0][1] == "bubblingClustering"
    assert rows[-1][1] == "bubbling"  # F = 0.5
    assert float(rows[-1][3]) == pytest.approx(0.125, rel=1e-10)  # eps_s std


@pytest.mark.parametrize(
    ("rtau", "u", "ptensile", "alpha", "expected"),
    [
        (0.5, [0, 0, 0], -1.0, 0.41, "bubblelessExpansion"),
        # tensile and still: expanded and without a channel, bubble-less;
        # not expanded (eps_s >= alphaFixedBed 0.5), a fixed bed: stationary
        (0.5, [0, 0, 0], -5.0, 0.41, "bubblelessExpansion"),
        (0.5, [0, 0, 0], -5.0, 0.55, "stationary"),
        # still and not expanded, not tensile but yield-dominated (F = 1):
        # held by cohesion, stationary (the packed beds of the screening)
        (0.5, [0, 0, 0], -1.0, 0.55, "stationary"),
        # the same bed with R_tau > 1: not held, not bubble-less either
        (3.0, [0, 0, 0], -1.0, 0.55, "bubbling"),
        # moving sideways: the bed stays, it is not at rest
        (0.5, [0.5, 0, 0], -1.0, 0.41, "bubblingClustering"),
        (3.0, [0.5, 0, 0], -1.0, 0.41, "bubbling"),
        # rising as one body (against g = (0 -9.81 0)), slowly or fast,
        # tensile or not: a lifted plug
        (0.5, [0, 0.006, 0], -1.0, 0.41, "liftedPlug"),
        (0.5, [0, 0.5, 0], -5.0, 0.41, "liftedPlug"),
        # falling: no plug lifting off
        (3.0, [0, -0.5, 0], -1.0, 0.41, "bubbling"),
    ],
)
def test_regime_classes(
    site_foam: Runner,
    meshed_bed: Path,
    tmp_path: Path,
    rtau: float,
    u: list[float],
    ptensile: float,
    alpha: float,
    expected: str,
) -> None:
    case = clone(meshed_bed, tmp_path / "regime")
    for t in ["1", "2"]:
        write_solids(case, t, alpha, u)
        write_field(case, t, "Rtau.particles", rtau)
        write_field(case, t, "pTensile.particles", ptensile, "[1 -1 -2 0 0 0 0]")
        write_field(case, t, "pCompressive.particles", 4.0, "[1 -1 -2 0 0 0 0]")
    post(site_foam, case, "fluidizationRegime")
    header, rows = read_dat(out(case, "fluidizationRegime", "regime.dat"))
    assert [r[1] for r in rows] == [expected, expected]
    tensile = float(rows[-1][header.index("tensileCellFraction")])
    assert tensile == (1.0 if ptensile < -4 else 0.0)
    # the centre of mass moves with the uniform bed; one eps_s band holds it
    lift = float(rows[-1][header.index("liftVelocity")])
    assert lift == pytest.approx(u[1], rel=1e-10, abs=1e-15)
    assert float(rows[-1][header.index("bandFraction")]) == 1.0
    assert float(rows[-1][header.index("channelFraction")]) == 0.0
    # a uniform bed from the distributor (y = 0) to the top: its centre of
    # mass at half the height, its solids height eps_s times the height
    height = float(rows[-1][header.index("massCentreHeight")])
    assert height == pytest.approx(1 / (2 * alpha), rel=1e-10)


def test_a_bed_standing_at_the_outlet_is_a_lifted_plug(
    site_foam: Runner, meshed_bed: Path, tmp_path: Path
) -> None:
    """massCentreHeight: the solids' centre-of-mass height over their
    solids height.  A bed at rest against the outlet (eps_s 0.6 in the top
    60 of the 200 rows of 5 mm, nothing below: the plug of the N_Bo 3840
    runs once it has reached the outlet) has liftVelocity 0, and only its
    height tells it from a stationary bed; a uniform bed at rest (eps_s 0.5,
    1/(2 eps_s) = 1) is not lifted."""
    case = clone(meshed_bed, tmp_path / "outlet")
    rows_up = np.arange(NCELLS) >= 140 * 30  # blockMesh (30 200 1): x fastest
    plug = np.where(rows_up, 0.6, 0.0)
    for t, alpha in (("1", 0.5), ("2", plug)):
        write_solids(case, t, alpha, [0, 0, 0])
        write_field(case, t, "Rtau.particles", 0.5)
        write_field(case, t, "pTensile.particles", -1.0, "[1 -1 -2 0 0 0 0]")
        write_field(case, t, "pCompressive.particles", 4.0, "[1 -1 -2 0 0 0 0]")
    # the plug's centre of mass at 0.85 m, its solids height 0.6 x 0.3 m
    up = 0.85 / (0.6 * 0.3)
    for func, regimes_seen in (
        ("fluidizationRegime", ["stationary", "liftedPlug"]),
        # just above the two samples' mean: still a stationary bed
        (
            f"fluidizationRegime(massCentreHeightMax={(1 + up) / 2 * 1.001!r})",
            ["stationary", "stationary"],
        ),
    ):
        post(site_foam, case, func)
        header, rows = read_dat(out(case, func, "regime.dat"))
        assert [r[1] for r in rows] == regimes_seen
        heights = [float(r[header.index("massCentreHeight")]) for r in rows]
        assert heights == pytest.approx([1.0, (1 + up) / 2], rel=1e-10)
        lift = float(rows[-1][header.index("liftVelocity")])
        assert lift == 0.0


@pytest.mark.parametrize(
    ("motion", "speed", "lift", "expected"),
    [
        # no solids cross a face: at rest, a fixed tensile bed
        ("", 0.0, 0.0, "stationary"),
        ("flux", 0.0, 0.0, "stationary"),
        # eps_s U: moving down at 0.1 m/s, so not at rest
        ("velocity", 0.1, -0.1, "bubblingClustering"),
    ],
)
def test_solids_motion_of_a_packed_bed(
    site_foam: Runner,
    meshed_bed: Path,
    tmp_path: Path,
    motion: str,
    speed: float,
    lift: float,
    expected: str,
) -> None:
    """A packed bed whose U.particles points down while no solids cross a
    face (the screening's (960, 10) bed: U -0.1 m/s, its centre of mass
    still): solidsMotion flux (the default) measures the flux, velocity
    eps_s U; bedStatistics and fluidizationRegime alike."""
    case = clone(meshed_bed, tmp_path / "packed")
    for t in ("1", "2"):
        write_solids(case, t, 0.62, [0, 0, 0])
        write_field(case, t, "U.particles", [0, -0.1, 0], "[0 1 -1 0 0 0 0]")
        write_field(case, t, "Rtau.particles", 0.5)
        write_field(case, t, "pTensile.particles", -5.0, "[1 -1 -2 0 0 0 0]")
        write_field(case, t, "pCompressive.particles", 4.0, "[1 -1 -2 0 0 0 0]")
    args = f"(solidsMotion={motion})" if motion else ""
    post(site_foam, case, f"fluidizationRegime{args}")
    row = last_row(out(case, f"fluidizationRegime{args}", "regime.dat"))
    assert row["meanSolidsSpeed"] == pytest.approx(speed, rel=1e-12, abs=1e-15)
    assert row["liftVelocity"] == pytest.approx(lift, rel=1e-12, abs=1e-15)
    _, rows = read_dat(out(case, f"fluidizationRegime{args}", "regime.dat"))
    assert [r[1] for r in rows] == [expected, expected]
    post(site_foam, case, f"bedStatistics{args}")
    row = last_row(out(case, f"bedStatistics{args}", "bedStatistics.dat"))
    assert row["meanSolidsSpeed"] == pytest.approx(speed, rel=1e-12, abs=1e-15)


def test_solids_flux_missing_on_saved_times(
    site_foam: Runner, meshed_bed: Path, tmp_path: Path
) -> None:
    """solidsMotion flux on saved times without alphaPhi.particles: a fatal
    error naming the entry, the field and the way out."""
    case = clone(meshed_bed, tmp_path / "noflux")
    write_field(case, "1", "alpha.particles", 0.5)
    write_field(case, "1", "U.particles", [0, 0, 0], "[0 1 -1 0 0 0 0]")
    proc = site_foam(
        ["postProcess", "-func", "bedStatistics", "-noZero"],
        cwd=case,
        log="log.post",
        check=False,
    )
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "Entry 'solidsMotion' = flux" in text, text[-2000:]
    assert "alphaPhi.particles (entry alphaPhi)" in text
    assert "Set solidsMotion velocity" in text
    assert "writeSolidsFlux" in text


@pytest.mark.parametrize(
    ("uniform", "width", "expected"),
    [
        # 3600 of the 6000 equal cells at eps_s 0.41, the rest at 0.55:
        # bandFraction 0.6 exactly, at bandFractionMin; one cell fewer, under
        (3600, 0.03, "bubblelessExpansion"),
        (3599, 0.03, "bubblingClustering"),
        # a band wide enough for both values: 1
        (3599, 0.15, "bubblelessExpansion"),
    ],
)
def test_band_fraction_decides_uniformity(
    site_foam: Runner,
    meshed_bed: Path,
    tmp_path: Path,
    uniform: int,
    width: float,
    expected: str,
) -> None:
    """bandFraction: the largest share of the bed volume in one eps_s band,
    pooled over the samples; the bubble-less test is inclusive, here and in
    the Python rule."""
    from cohesivefoam.regimes import Evidence, Thresholds, classify

    case = clone(meshed_bed, tmp_path / "band")
    cells = np.arange(NCELLS)
    for t in ("1", "2"):
        write_solids(case, t, np.where(cells < uniform, 0.41, 0.55), [0, 0, 0])
        write_field(case, t, "Rtau.particles", 0.5)
    # every cell is emulsion: alphaBed = alphaEmulsion
    func = f"fluidizationRegime(bandWidth={width})"
    post(site_foam, case, func)
    header, rows = read_dat(out(case, func, "regime.dat"))
    row = dict(zip(header, rows[-1], strict=True))
    band = float(row["bandFraction"])
    wanted = 1.0 if width > 0.14 else uniform / NCELLS
    assert band == pytest.approx(wanted, rel=1e-11)
    assert row["regime"] == expected, row
    names = ("alphaBed", "alphaEmulsion", "alphaSpread", "meanSolidsSpeed")
    evidence = Evidence(
        F_Rtau_lt_1=1.0,
        tensileCellFraction=0.0,
        bandFraction=uniform / NCELLS if width < 0.1 else 1.0,
        liftVelocity=0.0,
        **{n: float(row[n]) for n in names},
    )
    assert classify(evidence, Thresholds(bandWidth=width)).regime == expected


@pytest.mark.parametrize(
    ("below", "tensile", "alpha", "expected"),
    [
        # F = below/NCELLS exactly at FBubbling = 0.8, and one cell under
        (4800, 0, 0.41, "bubblingClustering"),
        (4799, 0, 0.41, "bubbling"),
        # F at FBubbleless = 0.98 in a uniform bed at rest, and one cell under
        (5880, 0, 0.41, "bubblelessExpansion"),
        (5879, 0, 0.41, "bubblingClustering"),
        # tensileCellFraction at tensileFractionStationary = 0.5, and under,
        # in a bed exactly at alphaFixedBed = 0.5 (not expanded)
        (4800, 3000, 0.5, "stationary"),
        (4800, 2999, 0.5, "bubblingClustering"),
        # the same tensile bed just under alphaFixedBed: expanded, no channel
        (4800, 3000, 0.49, "bubblingClustering"),
        # not tensile but yield-dominated (F at FBubbleless) in that fixed
        # bed: held by cohesion, stationary; one cell under, not held
        (5880, 0, 0.5, "stationary"),
        (5879, 0, 0.5, "bubblingClustering"),
    ],
)
def test_regime_thresholds_are_inclusive(
    site_foam: Runner,
    meshed_bed: Path,
    tmp_path: Path,
    below: int,
    tensile: int,
    alpha: float,
    expected: str,
) -> None:
    """A value exactly at a threshold meets it, here and in the Python rule
    (cohesivefoam.regimes.classify) applied to the same evidence."""
    from cohesivefoam.regimes import Evidence, classify

    case = clone(meshed_bed, tmp_path / "regime")
    cells = np.arange(NCELLS)
    write_solids(case, "1", alpha, [0, 0, 0])
    write_field(case, "1", "Rtau.particles", np.where(cells < below, 0.5, 2.0))
    write_field(
        case,
        "1",
        "pTensile.particles",
        np.where(cells < tensile, -5.0, -1.0),
        "[1 -1 -2 0 0 0 0]",
    )
    write_field(case, "1", "pCompressive.particles", 4.0, "[1 -1 -2 0 0 0 0]")
    post(site_foam, case, "fluidizationRegime")
    header, rows = read_dat(out(case, "fluidizationRegime", "regime.dat"))
    row = dict(zip(header, rows[-1], strict=True))
    assert row["regime"] == expected, row
    # the written fractions: counts over NCELLS (4800/6000 is 0.8 to the
    # last bit, as in the object's own division), printed to 12 digits
    assert float(row["F_Rtau_lt_1"]) == pytest.approx(below / NCELLS, rel=1e-11)
    assert float(row["tensileCellFraction"]) == pytest.approx(
        tensile / NCELLS, rel=1e-11
    )
    names = (
        "alphaBed",
        "alphaEmulsion",
        "alphaSpread",
        "meanSolidsSpeed",
        "bandFraction",
        "liftVelocity",
        "channelFraction",
    )
    evidence = Evidence(
        F_Rtau_lt_1=below / NCELLS,
        tensileCellFraction=tensile / NCELLS,
        **{n: float(row[n]) for n in names},
    )
    assert classify(evidence).regime == expected


NX_BED = 30  # the stock fluidisedBed: 30 x 200 cells, inlet below, outlet above

#: lean paths (cells (i, j), i across, j up) through a bed at eps_s 0.41
CHANNEL_FRAMES: dict[str, list[tuple[int, int]]] = {
    # a straight channel from the inlet row to the outlet row
    "1": [(15, j) for j in range(200)],
    # from the inlet, stopping 10 rows short of the outlet: no channel
    "2": [(15, j) for j in range(190)],
    # from the outlet down, 10 rows short of the inlet: no channel
    "3": [(15, j) for j in range(10, 200)],
    # up, across and up again: a channel that turns
    "4": [(15, j) for j in range(100)]
    + [(i, 99) for i in range(15, 21)]
    + [(20, j) for j in range(99, 200)],
}


@pytest.fixture()
def channelled_bed(meshed_bed: Path, tmp_path: Path) -> Path:
    """Saved times 1..4: a still tensile bed at eps_s 0.41 with R_tau 0.5,
    crossed by the lean (eps_s 0.01) paths of CHANNEL_FRAMES."""
    case = clone(meshed_bed, tmp_path / "channel")
    for t, path in CHANNEL_FRAMES.items():
        alpha = np.full(NCELLS, 0.41)
        alpha[[j * NX_BED + i for i, j in path]] = 0.01
        write_solids(case, t, alpha, [0, 0, 0])
        write_field(case, t, "Rtau.particles", 0.5)
        write_field(case, t, "pTensile.particles", -5.0, "[1 -1 -2 0 0 0 0]")
        write_field(case, t, "pCompressive.particles", 4.0, "[1 -1 -2 0 0 0 0]")
    return case


@pytest.mark.parametrize(
    ("entries", "fractions", "regimes"),
    [
        # channels at samples 1 and 4: 1, 1/2, 1/3, 1/2; all >= 0.25
        ("", [1, 0.5, 1 / 3, 0.5], ["stationary"] * 4),
        # channelFractionMin exactly at the last fraction, and just above
        (
            "channelFractionMin=0.5",
            [1, 0.5, 1 / 3, 0.5],
            ["stationary", "stationary", "bubblelessExpansion", "stationary"],
        ),
        (
            "channelFractionMin=0.51",
            [1, 0.5, 1 / 3, 0.5],
            [
                "stationary",
                "bubblelessExpansion",
                "bubblelessExpansion",
                "bubblelessExpansion",
            ],
        ),
        # the paths (eps_s 0.01) are not lean below channelAlpha 0.005
        ("channelAlpha=0.005", [0, 0, 0, 0], ["bubblelessExpansion"] * 4),
    ],
)
def test_gas_channel(
    site_foam: Runner,
    channelled_bed: Path,
    entries: str,
    fractions: list[float],
    regimes: list[str],
) -> None:
    """channelFraction: the share of the samples with a lean path from a
    cell on the inlet to a cell on the outlet; a still tensile bed that is
    channelled often enough is stationary, else (expanded, uniform) it is
    bubble-less; the Python rule agrees on the same evidence."""
    from cohesivefoam.regimes import Evidence, Thresholds, classify

    func = f"fluidizationRegime({entries})" if entries else "fluidizationRegime"
    post(site_foam, channelled_bed, func)
    header, rows = read_dat(out(channelled_bed, func, "regime.dat"))
    got = [float(r[header.index("channelFraction")]) for r in rows]
    assert got == pytest.approx(fractions, rel=1e-12, abs=0)
    assert [r[1] for r in rows] == regimes
    row = dict(zip(header, rows[-1], strict=True))
    names = (
        "alphaBed",
        "alphaEmulsion",
        "alphaSpread",
        "meanSolidsSpeed",
        "tensileCellFraction",
        "bandFraction",
        "liftVelocity",
        "channelFraction",
    )
    thresholds = Thresholds(
        **{
            k: float(v)
            for k, v in (e.split("=") for e in entries.split(",") if e)
            if k != "channelAlpha"
        }
    )
    evidence = Evidence(
        F_Rtau_lt_1=float(row["F_Rtau_lt_1"]), **{n: float(row[n]) for n in names}
    )
    assert classify(evidence, thresholds).regime == regimes[-1]


def test_gas_channel_serial_equals_parallel(
    site_foam: Runner, channelled_bed: Path, tmp_path: Path
) -> None:
    """The channels cross the boundary of two ranks (split in height): each
    is found as on one rank, the straight one and the one that turns."""
    par = clone(channelled_bed, tmp_path / "channel-parallel")
    decompose(site_foam, par, "1 2 1")
    post(site_foam, channelled_bed, "fluidizationRegime")
    post_parallel(site_foam, par, "fluidizationRegime")
    a = read_dat(out(channelled_bed, "fluidizationRegime", "regime.dat"))
    b = read_dat(out(par, "fluidizationRegime", "regime.dat"))
    header, rows = b
    assert a[0] == header
    c = header.index("channelFraction")
    for ra, rb in zip(a[1], rows, strict=True):
        assert rb[1] == ra[1]  # the regime
        assert rb[c] == ra[c]  # the channel fraction, to the digit
        # the rest to round-off (the spread of a uniform bed is ~3e-14)
        assert [float(v) for v in rb[2:]] == pytest.approx(
            [float(v) for v in ra[2:]], rel=1e-11, abs=1e-12, nan_ok=True
        )
    assert [float(r[c]) for r in rows] == pytest.approx([1, 0.5, 1 / 3, 0.5], rel=1e-12)


@pytest.fixture()
def bed_and_freeboard(meshed_bed: Path, tmp_path: Path) -> Path:
    """One saved time: cells 0-2999 bed (eps_s 0.5), 3000-5999 dilute
    (eps_s 0.01); R_tau 0.5 in cells 0-1499 and 3000-5999, 2 in 1500-2999;
    p_s < 0 in cells 0-749 (bed) and 3000-3999 (dilute)."""
    case = clone(meshed_bed, tmp_path / "freeboard")
    cells = np.arange(NCELLS)
    write_solids(case, "1", np.where(cells < 3000, 0.5, 0.01), [0, 0, 0])
    write_field(
        case,
        "1",
        "Rtau.particles",
        np.where((cells >= 1500) & (cells < 3000), 2.0, 0.5),
    )
    tensile = (cells < 750) | ((cells >= 3000) & (cells < 4000))
    write_field(
        case,
        "1",
        "pTensile.particles",
        np.where(tensile, -5.0, -1.0),
        "[1 -1 -2 0 0 0 0]",
    )
    write_field(case, "1", "pCompressive.particles", 4.0, "[1 -1 -2 0 0 0 0]")
    return case


@pytest.mark.parametrize(
    ("cells", "F", "n"),
    [
        # bed: 1500 of the 3000 bed cells have R_tau < 1
        ("", 0.5, 3000),
        ("bed", 0.5, 3000),
        # all: those 1500 and the 3000 dilute cells, of 6000
        ("all", 0.75, 6000),
    ],
)
def test_rtau_cells(
    site_foam: Runner, bed_and_freeboard: Path, cells: str, F: float, n: int
) -> None:
    """Issue 13: RtauCells bed|all sets the cells of F(R_tau < 1) in both
    objects that compute it; the default is bed; the tensile fraction
    stays over the bed (750 of 3000) whatever RtauCells."""
    case = bed_and_freeboard
    args = f"(RtauCells={cells})" if cells else ""
    post(site_foam, case, f"shearYieldRatio{args}")
    row = last_row(out(case, f"shearYieldRatio{args}", "F.dat"))
    assert row["F_Rtau_lt_1"] == F
    _, cdf = read_dat(out(case, f"shearYieldRatio{args}", "RtauCDF.dat"))
    assert sum(float(r[1]) for r in cdf) == n

    post(site_foam, case, f"fluidizationRegime{args}")
    row = last_row(out(case, f"fluidizationRegime{args}", "regime.dat"))
    assert row["F_Rtau_lt_1"] == F
    assert row["tensileCellFraction"] == 0.25
    assert row["alphaBed"] == pytest.approx(0.5, rel=1e-12)


@pytest.mark.parametrize("func", ["shearYieldRatio", "fluidizationRegime"])
def test_rtau_cells_unknown_value(
    site_foam: Runner, synthetic: Path, func: str
) -> None:
    proc = site_foam(
        ["postProcess", "-func", f"{func}(RtauCells=every)", "-noZero"],
        cwd=synthetic,
        log=f"log.{func}.RtauCells",
        check=False,
    )
    text = " ".join((proc.stdout + proc.stderr).split())
    assert proc.returncode != 0, text[-2000:]
    assert (
        f"Entry 'RtauCells' = every in \"functions.{func}(RtauCells=every)\""
        " is not valid: valid are bed or all"
    ) in text, text[-2000:]


# --------------------------------------------------------------------------
# Serial versus parallel

ALL_FUNCS = [
    "shearYieldRatio",
    "solidsVelocityVariance",
    "granularTemperatureAverage",
    "bedStatistics",
    "fluidizationRegime",
]
# every word the regime column can hold (the classifier's own list)
REGIMES = set(REGIME_NAMES)
DAT_FILES = {
    "shearYieldRatio": ["F.dat", "RtauCDF.dat"],
    "solidsVelocityVariance": ["variance.dat"],
    "granularTemperatureAverage": ["Theta.dat"],
    "bedStatistics": ["bedStatistics.dat", "alphaProfile.dat", "alphaCDF.dat"],
    "fluidizationRegime": ["regime.dat"],
}


def numeric(rows: list[list[str]]) -> np.ndarray:
    """The numeric columns (the regime name left out)."""
    return np.array([[float(v) for v in r if v not in REGIMES] for r in rows])


def assert_same_outputs(
    a: Path, b: Path, rtol: float, names: Sequence[str] = ALL_FUNCS
) -> None:
    for func in names:
        for fname in DAT_FILES[func]:
            ha, ra = read_dat(out(a, func, fname))
            hb, rb = read_dat(out(b, func, fname))
            assert ha == hb
            assert [r[1] for r in ra if r[1] in REGIMES] == [
                r[1] for r in rb if r[1] in REGIMES
            ]
            # A standard error is a difference of sums (sum_k (N_k - R D_k)^2):
            # it magnifies the reductions' round-off, so it gets 1e3 rtol
            numbers = [h for h in ha if h != "regime"]
            errors = np.array([h.endswith(("_stdErr", "_drift")) for h in numbers])
            for cols, tol in ((~errors, rtol), (errors, 1e3 * rtol)):
                np.testing.assert_allclose(
                    numeric(ra)[:, cols],
                    numeric(rb)[:, cols],
                    rtol=tol,
                    atol=1e-300,
                    err_msg=f"{func}/{fname}",
                )


@pytest.mark.parallel
def test_serial_equals_parallel(
    site_foam: Runner, meshed_bed: Path, tmp_path: Path
) -> None:
    rng = np.random.default_rng(5)
    case = clone(meshed_bed, tmp_path / "random")
    for t in TIMES:
        write_solids(
            case,
            t,
            rng.uniform(0, 0.6, NCELLS),
            rng.normal(0, 0.3, (NCELLS, 3)) * [1, 1, 0],
        )
        write_field(
            case, t, "Theta.particles", rng.uniform(0, 1e-3, NCELLS), "[0 2 -2 0 0 0 0]"
        )
        write_field(case, t, "Rtau.particles", 10 ** rng.uniform(-3, 3, NCELLS))
        write_field(
            case,
            t,
            "pTensile.particles",
            -rng.uniform(0, 2, NCELLS),
            "[1 -1 -2 0 0 0 0]",
        )
        write_field(
            case,
            t,
            "pCompressive.particles",
            rng.uniform(0, 3, NCELLS),
            "[1 -1 -2 0 0 0 0]",
        )
    # decomposePar writes the processor fields with the case's precision
    set_control(case, "", writePrecision="17")
    par = clone(case, tmp_path / "random-parallel")
    decompose(site_foam, par, "2 1 1")
    for func in ALL_FUNCS:
        post(site_foam, case, func)
        post_parallel(site_foam, par, func)
    assert_same_outputs(case, par, rtol=1e-11)


# --------------------------------------------------------------------------
# In-run: restart continuity and postProcess equality on the stock bed

IN_RUN = """
    #includeFunc solidsVelocityVariance
    #includeFunc granularTemperatureAverage
    #includeFunc bedStatistics
    shearYieldRatio
    {
        #includeEtc "caseDicts/postProcessing/shearYieldRatio"
        tauShear Theta.particles;
        tauYield nut.particles;
    }
    fluidizationRegime
    {
        #includeEtc "caseDicts/postProcessing/fluidizationRegime"
        tauShear Theta.particles;
        tauYield nut.particles;
    }
"""

# Restart-state entries compared between the runs, at any depth (the
# batch-means states are sub-dictionaries: they hold the sums of the
# averages that carry a standard error, each sum stored once)
STATE_KEYS = [
    "nSamples",
    "sums",
    "alphaCounts",
    "counts",
    "nBelowOne",
    "nBed",
    "alphaMean",
    "alphaM2",
    "batchSize",
    "numSum",
    "denSum",
    "openNum",
    "openDen",
    "openCount",
    "batchNum",
    "batchDen",
]


# The .dat columns measured from the solids' flux (solidsMotion flux): a
# restart moves them by the alpha solver's tolerance, more than the others
MOTION_COLUMNS = ("meanSolidsSpeed", "liftVelocity")


def state_numbers(case: Path, time: str) -> dict[str, np.ndarray]:
    """The STATE_KEYS entries of the state, named <object>[.<sub>].<key>."""
    text = (
        case / time / "uniform/functionObjects/functionObjectProperties"
    ).read_text()
    found: dict[str, np.ndarray] = {}
    scope: list[str] = []
    # an entry (a list of equal values is written n {value}), a
    # sub-dictionary's start, its end
    token = r"(\w+)\s+(\d+\s*\{[^}]*\}|[^;{}]*);|(\w+)\s*\{|\}"
    for m in re.finditer(token, text):
        if m.group(3):
            scope.append(m.group(3))
        elif m.group(0) == "}":
            scope.pop()
        elif m.group(1) in STATE_KEYS and scope:
            value = m.group(2).strip()
            uniform = re.fullmatch(r"(\d+)\s*\{(.*)\}", value)
            if uniform:
                nums = [float(uniform.group(2))] * int(uniform.group(1))
            else:
                nums = [
                    float(v)
                    for v in re.sub(r"^\d+\s*\(", "", value).strip("()\n ").split()
                ]
            found[".".join([*scope, m.group(1)])] = np.array(nums)
    return found


@pytest.mark.slow
def test_restart_continuity(
    site_foam: Runner, meshed_bed: Path, tmp_path: Path
) -> None:
    """0 -> T equals 0 -> T/2 -> T, bit for bit: cohesiveTwoPhaseEulerFoam
    restarts exactly (binary fields), so the statistics must too."""
    full = clone(meshed_bed, tmp_path / "full")
    # the project's kinetic theory without cohesion (the stock model's bulk
    # viscosity restarts from zero, so the stock model does not restart
    # exactly)
    _cohesive_kinetic_theory(full)
    set_control(
        full,
        IN_RUN,
        endTime="0.01",
        writeInterval="0.005",
        writeFormat="binary",
        libs='("libcohesiveKineticTheoryModels.so")',
    )
    halves = clone(full, tmp_path / "halves")
    site_foam(["cohesiveTwoPhaseEulerFoam"], cwd=full, log="log.run")

    set_control(
        halves,
        IN_RUN,
        endTime="0.005",
        writeInterval="0.005",
        writeFormat="binary",
        libs='("libcohesiveKineticTheoryModels.so")',
    )
    site_foam(["cohesiveTwoPhaseEulerFoam"], cwd=halves, log="log.run1")
    set_control(
        halves,
        IN_RUN,
        endTime="0.01",
        writeInterval="0.005",
        writeFormat="binary",
        startFrom="latestTime",
        libs='("libcohesiveKineticTheoryModels.so")',
    )
    legacy = clone(halves, tmp_path / "legacy")
    run2 = site_foam(["cohesiveTwoPhaseEulerFoam"], cwd=halves, log="log.run2")
    assert "restarting" in run2.stdout

    # Up to T/2 both runs are the same computation: identical state
    a, b = state_numbers(full, "0.005"), state_numbers(halves, "0.005")
    # 12 entries of the objects, 9 of each of the 9 batch-means states (8
    # of fluidizationRegime, 1 of granularTemperatureAverage)
    assert set(a) == set(b) and len(a) == 93, sorted(a)
    for key in a:
        np.testing.assert_array_equal(b[key], a[key], err_msg=key)

    # At T: the restarted accumulation continues the stored one (a lost
    # state would differ by O(1): first-half samples missing).  Measured:
    # 8e-11 relative at most, the solver tolerances acting on round-off.
    a, b = state_numbers(full, "0.01"), state_numbers(halves, "0.01")
    assert set(a) == set(b)
    # The solids' motion is measured from the face flux (solidsMotion
    # flux), whose implicit phase-pressure part carries the alpha solver's
    # tolerance: the restarted fields differ from the continuous ones by up
    # to 1e-5 relative in places at T, and the flux by more.  Measured: 2.1e-7
    # in the sums, 6.7e-6 in a batch; a lost state would still be O(1)
    motion = (
        "bedStatistics.sums",
        "fluidizationRegime.speedBatches",
        "fluidizationRegime.liftBatches",
    )
    for key in a:
        if key.startswith(motion):
            sums = key.rsplit(".", 1)[-1] in ("sums", "numSum")
            np.testing.assert_allclose(
                b[key], a[key], rtol=1e-6 if sums else 1e-4, err_msg=key
            )
        elif key.endswith("ounts"):
            # histograms: a cell at a bin edge may change bins
            assert b[key].sum() == a[key].sum(), key
            np.testing.assert_allclose(b[key], a[key], atol=1e-3 * a[key].sum())
        elif key.rsplit(".", 1)[-1] in ("batchNum", "batchDen", "openNum"):
            # a batch sums a few samples: the restart's round-off (above) is
            # relatively larger there (measured 1.3e-9)
            np.testing.assert_allclose(b[key], a[key], rtol=1e-7, err_msg=key)
        else:
            np.testing.assert_allclose(b[key], a[key], rtol=1e-9, err_msg=key)
    assert b["solidsVelocityVariance.nSamples"][0] == 50
    for func in [
        "solidsVelocityVariance",
        "bedStatistics",
        "granularTemperatureAverage",
        "shearYieldRatio",
    ]:
        ra = last_row(out(full, func, DAT_FILES[func][0]))
        rb = last_row(out(halves, func, DAT_FILES[func][0], start="0.005"))
        assert ra.keys() == rb.keys()
        for key in ra:
            # the flux-measured speed: as its sums above
            rel = 1e-6 if key.startswith(MOTION_COLUMNS) else 1e-7
            assert rb[key] == pytest.approx(ra[key], rel=rel, abs=1e-15), (
                func,
                key,
            )
    _, rows = read_dat(out(halves, "shearYieldRatio", "F.dat", start="0.005"))
    assert rows[-1][2] == "50"
    # The second half alone gives a clearly different mean: the test can
    # tell a continued accumulation from a fresh one
    _, rows = read_dat(out(full, "granularTemperatureAverage", "Theta.dat"))
    second = np.mean([float(r[1]) for r in rows[25:]])
    assert abs(second - float(rows[-1][2])) > 1e-3 * abs(float(rows[-1][2]))

    # A state written before the standard errors existed (the sums alone,
    # no batch means) still restarts: the averages continue, the errors
    # start afresh with a warning
    _to_pre_batch_means_state(legacy, "0.005")
    run3 = site_foam(["cohesiveTwoPhaseEulerFoam"], cwd=legacy, log="log.run2")
    assert "no entry FBatches" in run3.stdout + run3.stderr
    assert "no entry ThetaBatches" in run3.stdout + run3.stderr
    for func, keys in (
        ("granularTemperatureAverage", ["Theta_mean"]),
        (
            "fluidizationRegime",
            [
                "F_Rtau_lt_1",
                "alphaSpread",
                "alphaBed",
                "alphaEmulsion",
                "meanSolidsSpeed",
                "tensileCellFraction",
            ],
        ),
    ):
        ra = last_row(out(full, func, DAT_FILES[func][0]))
        rb = last_row(out(legacy, func, DAT_FILES[func][0], start="0.005"))
        for key in keys:
            rel = 1e-6 if key.startswith(MOTION_COLUMNS) else 1e-7  # as above
            assert rb[key] == pytest.approx(ra[key], rel=rel, abs=1e-15), (
                func,
                key,
            )


BATCH_STATES = (
    "FBatches",
    "alphaBedBatches",
    "alphaEmulsionBatches",
    "speedBatches",
    "tensileBatches",
    "ThetaBatches",
)


def _to_pre_batch_means_state(case: Path, time: str) -> None:
    """Rewrite the state of time as the objects wrote it before the batch
    means: fluidizationRegime's 8 running sums in the list sums (N(R<1),
    N bed, N tensile, bed V, emulsion alpha V, emulsion V, bed alpha V,
    bed alpha |U| V), granularTemperatureAverage's sumAlphaThetaV and
    sumAlphaV, no batch-means sub-dictionaries."""
    path = case / time / "uniform/functionObjects/functionObjectProperties"
    text = path.read_text()
    state = state_numbers(case, time)

    def total(obj: str, batches: str, which: str) -> str:
        return repr(float(state[f"{obj}.{batches}.{which}Sum"][0]))

    regime = "fluidizationRegime"
    assert total(regime, "speedBatches", "den") == total(
        regime, "alphaBedBatches", "num"
    )
    sums = [
        total(regime, "FBatches", "num"),
        total(regime, "FBatches", "den"),
        total(regime, "tensileBatches", "num"),
        total(regime, "alphaBedBatches", "den"),
        total(regime, "alphaEmulsionBatches", "num"),
        total(regime, "alphaEmulsionBatches", "den"),
        total(regime, "alphaBedBatches", "num"),
        total(regime, "speedBatches", "num"),
    ]
    theta = "granularTemperatureAverage"
    text = re.sub(
        rf"(?m)^{regime}\s*\{{",
        f"{regime}\n{{\n    sums 8({' '.join(sums)});",
        text,
    )
    text = re.sub(
        rf"(?m)^{theta}\s*\{{",
        f"{theta}\n{{\n    sumAlphaThetaV {total(theta, 'ThetaBatches', 'num')};"
        f"\n    sumAlphaV {total(theta, 'ThetaBatches', 'den')};",
        text,
    )
    # a batch-means block, its lists of equal values (n {value}) included
    block = r"\s*\{(?:[^{}]|\{[^{}]*\})*\}"
    text, n = re.subn(rf"(?m)^\s*({'|'.join(BATCH_STATES)}){block}", "", text)
    assert n == len(BATCH_STATES)
    path.write_text(text)


def _own_write_interval_functions(steps: int) -> str:
    """The five objects, each with its own writeControl every `steps` steps."""
    return "\n".join(
        f'    {f} {{ #includeEtc "caseDicts/postProcessing/{f}"'
        f" writeControl timeStep; writeInterval {steps};"
        + (
            " tauShear Theta.particles; tauYield nut.particles;"
            if f in ("shearYieldRatio", "fluidizationRegime")
            else ""
        )
        + " }"
        for f in DAT_FILES
    )


def _cohesive_kinetic_theory(case: Path) -> None:
    turbulence = case / "constant/turbulenceProperties.particles"
    text = (
        turbulence.read_text()
        .replace("RASModel kineticTheory;", "RASModel cohesiveKineticTheory;")
        .replace(
            "kineticTheoryCoeffs\n    {",
            "kineticTheoryCoeffs\n    {\n        cohesionModel none;",
        )
    )
    assert "cohesionModel none;" in text
    assert "cohesiveKineticTheory" in text
    turbulence.write_text(text)


@pytest.mark.slow
def _assert_restart_continues(full: Path, halves: Path) -> None:
    """The run restarted at 0.006 s ends at 0.012 s with all 60 samples and
    the uninterrupted run's statistics.  The averages continue the stored
    ones (the sample count is the signature of a lost state); the flow
    itself restarts to the solver tolerances (not tightened here), which the
    velocity variance, a small difference of velocities, magnifies to 4e-7
    (measured), and the flux-measured solids' motion to 1.2e-5 (its
    standard error) and 1.0e-4 (the drift of liftVelocity, a difference of
    two halves' means)."""
    _, rows = read_dat(out(halves, "shearYieldRatio", "F.dat", start="0.006"))
    assert rows[-1][0] == "0.012"
    assert rows[-1][2] == "60"
    for func in DAT_FILES:
        ra = last_row(out(full, func, DAT_FILES[func][0]))
        rb = last_row(out(halves, func, DAT_FILES[func][0], start="0.006"))
        for key in ra:
            moving = key.startswith(MOTION_COLUMNS)
            rel = (1e-3 if key.endswith("_drift") else 1e-4) if moving else 1e-5
            assert rb[key] == pytest.approx(ra[key], rel=rel, abs=1e-15), (
                func,
                key,
            )


def test_state_stored_at_every_case_write(
    site_foam: Runner, meshed_bed: Path, tmp_path: Path
) -> None:
    """Issue 14: the case writes every 10 steps, the objects' own
    writeControl every 20.  A restart from step 30 (a case write that is no
    object write) must resume with all 30 samples; before, the stored state
    was that of step 20, and the restarted run ended with 50 of 60."""
    functions = _own_write_interval_functions(20)
    common = {
        "writeControl": "timeStep",
        "writeInterval": "10",
        "writeFormat": "binary",
        "libs": '("libcohesiveKineticTheoryModels.so")',
    }
    full = clone(meshed_bed, tmp_path / "full")
    _cohesive_kinetic_theory(full)
    set_control(full, functions, endTime="0.012", **common)
    halves = clone(full, tmp_path / "halves")
    site_foam(["cohesiveTwoPhaseEulerFoam"], cwd=full, log="log.run")

    set_control(halves, functions, endTime="0.006", **common)
    site_foam(["cohesiveTwoPhaseEulerFoam"], cwd=halves, log="log.run1")
    set_control(halves, functions, endTime="0.012", startFrom="latestTime", **common)
    site_foam(["cohesiveTwoPhaseEulerFoam"], cwd=halves, log="log.run2")

    _assert_restart_continues(full, halves)


def test_end_of_run_written_off_the_write_grid(
    site_foam: Runner, meshed_bed: Path, tmp_path: Path
) -> None:
    """controlDict writeAtEnd (default yes): the step that ends a run is
    written, with the objects' state, when it is no write time.  The case
    writes every 25 steps; run to step 30, then continued to step 60, it
    ends at 0.012 s exactly as the uninterrupted run does, with the same
    statistics.  writeAtEnd no is v1912's behaviour: steps 26 to 30 are lost
    (before, a restarted study point lost its last 0.06 s this way)."""
    functions = _own_write_interval_functions(25)
    common = {
        "writeControl": "timeStep",
        "writeInterval": "25",
        "writeFormat": "binary",
        "libs": '("libcohesiveKineticTheoryModels.so")',
    }
    full = clone(meshed_bed, tmp_path / "full")
    _cohesive_kinetic_theory(full)
    set_control(full, functions, endTime="0.012", **common)
    halves = clone(full, tmp_path / "halves")
    stock = clone(full, tmp_path / "stock")
    site_foam(["cohesiveTwoPhaseEulerFoam"], cwd=full, log="log.run")
    assert (full / "0.012/uniform/functionObjects/functionObjectProperties").is_file()

    set_control(halves, functions, endTime="0.006", **common)
    site_foam(["cohesiveTwoPhaseEulerFoam"], cwd=halves, log="log.run1")
    assert (halves / "0.006/uniform/functionObjects/functionObjectProperties").is_file()
    set_control(halves, functions, endTime="0.012", startFrom="latestTime", **common)
    site_foam(["cohesiveTwoPhaseEulerFoam"], cwd=halves, log="log.run2")
    assert (halves / "0.012/alpha.particles").is_file()
    _assert_restart_continues(full, halves)

    set_control(stock, functions, endTime="0.006", writeAtEnd="no", **common)
    site_foam(["cohesiveTwoPhaseEulerFoam"], cwd=stock, log="log.run")
    assert (stock / "0.005/alpha.particles").is_file()
    assert not (stock / "0.006").exists()


_BAD_RATIO = (
    '    shearYieldRatio { #includeEtc "caseDicts/postProcessing/shearYieldRatio"'
    " tauShear Theta.particles; tauYield nut.particles;"
    " restartOnRestart sometimes; }"
)


@pytest.mark.parametrize(
    ("file", "entry", "functions"),
    [
        ("system/controlDict", "writeAtEnd", ""),
        ("system/fvSolution", "PIMPLE/solveEnergy", ""),
        (
            "constant/turbulenceProperties.particles",
            "RAS/kineticTheoryCoeffs/writeDiagnostics",
            "",
        ),
        ("system/controlDict", "restartOnRestart", _BAD_RATIO),
    ],
    ids=["writeAtEnd", "solveEnergy", "writeDiagnostics", "restartOnRestart"],
)
def test_switch_value_is_checked(
    site_foam: Runner,
    meshed_bed: Path,
    tmp_path: Path,
    file: str,
    entry: str,
    functions: str,
) -> None:
    """The project's own yes/no entries (strictEntries::readSwitch, in the
    solver, the model and the function objects): any other word is a fatal
    error in the form of the other entry checks, naming the entry, its file
    and the valid words, before the first step (v1912's bool reader says
    "Expected 'true/false', 'on/off' ... found sometimes")."""
    case = clone(meshed_bed, tmp_path / "case")
    _cohesive_kinetic_theory(case)
    set_control(
        case,
        functions,
        endTime="0.0004",
        libs='("libcohesiveKineticTheoryModels.so")',
    )
    if not functions:
        site_foam(["foamDictionary", "-entry", entry, "-add", "sometimes", case / file])
    proc = site_foam(
        ["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.run", check=False
    )
    assert proc.returncode != 0
    text = proc.stdout + proc.stderr
    key = entry.split("/")[-1]
    assert f"Entry '{key}' = sometimes" in text
    assert file.split("/")[-1] in text
    assert "valid are yes or no" in text
    assert "Time = 0.0002" not in text


@pytest.mark.slow
def test_missing_state_is_an_error(
    site_foam: Runner, meshed_bed: Path, tmp_path: Path
) -> None:
    """Issue 14: a restart after timeStart without the stored state (deleted
    uniform/functionObjects, or a missing per-cell accumulator) stops with
    the file named instead of silently averaging afresh; restartOnRestart
    true is the way to average afresh on purpose."""
    functions = _own_write_interval_functions(10)
    common = {
        "writeControl": "timeStep",
        "writeInterval": "10",
        "libs": '("libcohesiveKineticTheoryModels.so")',
    }
    case = clone(meshed_bed, tmp_path / "case")
    _cohesive_kinetic_theory(case)
    set_control(case, functions, endTime="0.002", **common)
    site_foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.run1")
    set_control(case, functions, endTime="0.004", startFrom="latestTime", **common)

    shutil.rmtree(case / "0.002/uniform/functionObjects")
    proc = site_foam(
        ["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.run2", check=False
    )
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "functionObjectProperties" in text and "restartOnRestart" in text
    assert not (case / "0.004").exists()

    # Averaging afresh on purpose
    fresh = functions.replace("}", " restartOnRestart true; }")
    set_control(case, fresh, endTime="0.004", startFrom="latestTime", **common)
    site_foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.run3")
    _, rows = read_dat(out(case, "shearYieldRatio", "F.dat", start="0.002"))
    assert rows[-1][2] == "10"

    # A state sampled over other cells (RtauCells) than the restart asks
    for func in ("shearYieldRatio", "fluidizationRegime"):
        other = functions.replace(
            f'postProcessing/{func}"', f'postProcessing/{func}" RtauCells all;'
        )
        assert other != functions
        set_control(case, other, endTime="0.006", startFrom="latestTime", **common)
        proc = site_foam(
            ["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.cells", check=False
        )
        text = " ".join((proc.stdout + proc.stderr).split())
        assert proc.returncode != 0, text[-2000:]
        assert "Entry 'RtauCells' = all in" in text, text[-2000:]
        assert f"differs from RtauCells = bed of the stored state of {func}" in (
            text
        ), text[-2000:]
    assert not (case / "0.006").exists()

    # A missing per-cell accumulator of a stored state
    (case / "0.004/solidsVelocityVariance:UMean").unlink()
    set_control(case, functions, endTime="0.006", startFrom="latestTime", **common)
    proc = site_foam(
        ["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.run4", check=False
    )
    assert proc.returncode != 0
    assert "solidsVelocityVariance:UMean" in proc.stdout + proc.stderr


@pytest.mark.slow
def test_postprocess_equals_in_run(
    site_foam: Runner, meshed_bed: Path, tmp_path: Path
) -> None:
    """Objects sampling at write times in-run = postProcess -func on those times."""
    case = clone(meshed_bed, tmp_path / "inrun")
    funcs = "\n".join(
        f'    {f} {{ #includeEtc "caseDicts/postProcessing/{f}"'
        " executeControl writeTime; writeControl writeTime;"
        + (
            " tauShear Theta.particles; tauYield nut.particles;"
            if f in ("shearYieldRatio", "fluidizationRegime")
            else ""
        )
        + " }"
        for f in ALL_FUNCS
    )
    # the stock solver does not write the solids' flux that solidsMotion
    # flux reads on saved times: the template writes it
    funcs += "\n    #includeFunc writeSolidsFlux"
    set_control(
        case, funcs, endTime="0.01", writeInterval="0.002", writeFormat="binary"
    )
    site_foam(["twoPhaseEulerFoam"], cwd=case, log="log.run")
    assert (case / "0.01/alphaPhi.particles").is_file()
    post_case = tmp_path / "post"
    shutil.copytree(case, post_case)
    shutil.rmtree(post_case / "postProcessing")
    (post_case / "system/controlDict").write_text(
        (post_case / "system/controlDict")
        .read_text()
        .replace("functions\n{", "functions0\n{")
    )
    for func in ALL_FUNCS:
        args = ["postProcess", "-func", func, "-noZero"]
        if func in ("shearYieldRatio", "fluidizationRegime"):
            args = [
                "postProcess",
                "-func",
                f"{func}(tauShear=Theta.particles,tauYield=nut.particles)",
                "-noZero",
            ]
        site_foam(args, cwd=post_case, log=f"log.{func}")
    # the argument form gives the object a longer name: move it back
    for func in ("shearYieldRatio", "fluidizationRegime"):
        src = (
            post_case
            / "postProcessing"
            / f"{func}(tauShear=Theta.particles,tauYield=nut.particles)"
        )
        src.rename(post_case / "postProcessing" / func)
    _, rows = read_dat(out(case, "granularTemperatureAverage", "Theta.dat"))
    assert [r[0] for r in rows] == ["0.002", "0.004", "0.006", "0.008", "0.01"]
    assert_same_outputs(case, post_case, rtol=1e-10)


# --------------------------------------------------------------------------
# Configuration errors: fatal, naming the entry


def fatal_configuration(
    site_foam: Runner, meshed_bed: Path, tmp_path: Path, func: str, entries: str
) -> str:
    """The output of a run whose function object func has the entries: it
    must stop with a FATAL IO ERROR."""
    case = clone(meshed_bed, tmp_path / "bad")
    set_control(
        case,
        f'    {func} {{ #includeEtc "caseDicts/postProcessing/{func}" {entries} }}',
        endTime="0.0004",
    )
    proc = site_foam(["twoPhaseEulerFoam"], cwd=case, log="log.run", check=False)
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0, text[-2000:]
    assert "FATAL IO ERROR" in text, text[-2000:]
    return text


@pytest.mark.parametrize(
    ("func", "entries", "named"),
    [
        ("bedStatistics", "phase gas2;", "phase"),
        ("shearYieldRatio", "", "Rtau"),
        ("shearYieldRatio", "tauShear Theta.particles;", "tauYield"),
        (
            "shearYieldRatio",
            "tauShear Theta.particles; tauYield nut.particles; RtauMax 1e-5;",
            "RtauMax",
        ),
        ("granularTemperatureAverage", "Theta missingTheta;", "Theta"),
        ("fluidizationRegime", "FBubbling 1.5;", "FBubbling"),
        ("fluidizationRegime", "distributorPatches (bottom);", "distributorPatches"),
        ("fluidizationRegime", "FBubbleless 0.5;", "FBubbleless"),
        ("fluidizationRegime", "solidsMotion fluxes;", "solidsMotion"),
        ("bedStatistics", "timeStart 1; timeEnd 0.5;", "timeStart"),
        ("bedStatistics", "nHeightBins 0;", "nHeightBins"),
        ("solidsVelocityVariance", "U Ubogus;", "U"),
    ],
)
def test_configuration_errors(
    site_foam: Runner,
    meshed_bed: Path,
    tmp_path: Path,
    func: str,
    entries: str,
    named: str,
) -> None:
    text = fatal_configuration(site_foam, meshed_bed, tmp_path, func, entries)
    assert re.search(rf"Entry '?{named}\b", text), text[-2000:]


@pytest.mark.parametrize(
    ("func", "entries", "valid"),
    [
        # Before: "valid range is [0, 1]" for a check that refused 1 (the
        # bound was 1 - SMALL, printed as 1)
        (
            "fluidizationRegime",
            "alphaMin 1;",
            "valid is alphaMin >= 0 and alphaMin < 1",
        ),
        (
            "fluidizationRegime",
            "FBubbling 1.5;",
            "valid is FBubbling >= 0 and FBubbling <= 1",
        ),
        (
            "fluidizationRegime",
            "FBubbleless 0.5;",
            "valid is FBubbleless >= 0.8 (FBubbling) and FBubbleless <= 1",
        ),
        (
            "fluidizationRegime",
            "channelAlpha 0.5;",
            "valid is channelAlpha > 0 and channelAlpha <= 0.3 (emulsionAlpha)",
        ),
        (
            "fluidizationRegime",
            "alphaFixedBed 0;",
            "valid is alphaFixedBed > 0 and alphaFixedBed <= 1",
        ),
        (
            "fluidizationRegime",
            "massCentreHeightMax 0;",
            "valid is massCentreHeightMax > 0 and finite",
        ),
        (
            "bedStatistics",
            "emulsionAlpha 0;",
            "valid is emulsionAlpha > 0 and emulsionAlpha <= 1",
        ),
        (
            "bedStatistics",
            "nHeightBins 0;",
            "valid is nHeightBins >= 1 and nHeightBins <= 100000",
        ),
        (
            "bedStatistics",
            "writePrecision 18;",
            "valid is writePrecision >= 1 and writePrecision <= 17",
        ),
        (
            "shearYieldRatio",
            "tauShear Theta.particles; tauYield nut.particles; RtauMax 1e-5;",
            "valid is RtauMax > 0.0001 (RtauMin) and finite",
        ),
    ],
)
def test_range_errors_state_the_enforced_bound(
    site_foam: Runner,
    meshed_bed: Path,
    tmp_path: Path,
    func: str,
    entries: str,
    valid: str,
) -> None:
    """Every bounded function-object entry is read by the project's one
    range reader (strictEntries.H): the error names the entry, its
    dictionary and the range as it is enforced."""
    text = fatal_configuration(site_foam, meshed_bed, tmp_path, func, entries)
    text = " ".join(text.split())
    assert f"system/controlDict.functions.{func}" in text, text[-2000:]
    assert valid in text, text[-2000:]


@pytest.mark.slow
def test_lift_velocity_is_the_centre_of_mass_velocity(
    site_foam: Runner, meshed_bed: Path, tmp_path: Path
) -> None:
    """In a run, liftVelocity (solidsMotion flux) of one step is the rise of
    the solids' centre of mass over that step, from the written eps_s:
    sum(J . e_up V)/sum(eps_s V) with J from the face flux that moved
    eps_s.  The stock bed settling from rest, cohesiveTwoPhaseEulerFoam,
    fixed step, the last two steps written."""
    case = clone(meshed_bed, tmp_path / "lift")
    _cohesive_kinetic_theory(case)
    dt, steps = 2e-4, 20
    last = f"{steps * dt:.6g}"
    regime = (
        '    fluidizationRegime { #includeEtc "caseDicts/postProcessing/'
        f'fluidizationRegime" timeStart {last}; tauShear Theta.particles;'
        " tauYield nut.particles; }"
    )
    set_control(
        case,
        regime,
        endTime=last,
        deltaT=f"{dt:g}",
        adjustTimeStep="no",
        writeControl="timeStep",
        writeInterval="1",
        writePrecision="17",
        timePrecision="12",
        libs='("libcohesiveKineticTheoryModels.so")',
    )
    site_foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.run")
    site_foam(
        ["postProcess", "-func", "writeCellCentres", "-time", "0"],
        cwd=case,
        log="log.centres",
    )
    site_foam(
        ["postProcess", "-func", "writeCellVolumes", "-time", "0"],
        cwd=case,
        log="log.volumes",
    )
    y = field(case, "0", "C")[:, 1]
    vol = field(case, "0", "V")
    before = f"{(steps - 1) * dt:.6g}"

    def centre(time: str) -> tuple[float, float]:
        alpha_v = field(case, time, "alpha.particles") * vol
        return float((alpha_v * y).sum() / alpha_v.sum()), float(alpha_v.sum())

    (y0, m0), (y1, m1) = centre(before), centre(last)
    rise = (y1 - y0) / dt
    row = last_row(out(case, "fluidizationRegime", "regime.dat"))
    assert row["time"] == pytest.approx(float(last))
    # the bed moves: a comparison of something
    assert abs(rise) > 1e-4, rise
    # the solids' volume changes only by the gas's compressibility terms of
    # the alpha equation (their share is m1/m0 - 1)
    assert abs(m1 / m0 - 1) < 1e-6
    # measured: 1.8e-4 relative (the flux reconstructed to the cells against
    # the face sums of the update)
    assert row["liftVelocity"] == pytest.approx(rise, rel=1e-3)
    # eps_s U.particles tells another motion (measured: 9 % off)
    u_y = field(case, last, "U.particles")[:, 1]
    alpha = field(case, last, "alpha.particles")
    by_velocity = float((alpha * u_y * vol).sum() / (alpha * vol).sum())
    assert abs(by_velocity - rise) > 0.05 * abs(rise)
