"""Tests of the agglomerates function object (src/functionObjects/agglomerates).

A 12 x 16 mesh of 1 mm cells, one cell thick (2D: circle-equivalent
diameters), d_p = 0.1 mm, with fields written here: known blobs of dense
(eps_s 0.55), tensile (p_s = pTensile + pCompressive = -1 Pa) cells in a bed
of eps_s 0.5 under compression, dilute freeboard from row 12.  postProcess
checks the figures, serial against decomposed; the stand-in solver
Test-agglomerates (tests/apps) checks tracking across restarts.
"""

from __future__ import annotations

import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from test_functionObjects import post_parallel, read_dat, write_field

from conftest import FOAM_ENV, TOP, Runner

SITE_ENV = {**FOAM_ENV, "WM_PROJECT_SITE": str(TOP)}
NX, NY, DX = 12, 16, 1e-3
DP = 1e-4
FREEBOARD_ROW = 12
CELL_V = DX**3
PRESSURE = "[1 -1 -2 0 0 0 0]"


@pytest.fixture(scope="session")
def site_foam() -> Runner:
    return Runner(SITE_ENV)


def _header(cls: str, obj: str, location: str = "system") -> str:
    return (
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
        f'    class {cls};\n    location "{location}";\n    object {obj};\n}}\n'
    )


CONTROL = """application Test-agglomerates;
startFrom startTime;
startTime 0;
stopAt endTime;
endTime 5;
deltaT 1;
writeControl timeStep;
writeInterval 1;
writeFormat ascii;
writePrecision 12;
timeFormat general;
timePrecision 6;
runTimeModifiable false;
"""

FUNCTIONS = """functions
{
    agglomerates
    {
        #includeEtc "caseDicts/postProcessing/agglomerates"
        surfaceQuantile 0.9;
        writeField true;
    }
}
"""


@pytest.fixture(scope="session")
def meshed(tmp_path_factory: pytest.TempPathFactory) -> Path:
    case = tmp_path_factory.mktemp("agg") / "base"
    (case / "system").mkdir(parents=True)
    (case / "constant").mkdir()
    (case / "system/controlDict").write_text(
        _header("dictionary", "controlDict") + CONTROL + FUNCTIONS
    )
    (case / "system/fvSchemes").write_text(
        _header("dictionary", "fvSchemes")
        + "ddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\n"
        + "divSchemes { default none; }\nlaplacianSchemes { default none; }\n"
        + "interpolationSchemes { default linear; }\nsnGradSchemes"
        + " { default corrected; }\n"
    )
    (case / "system/fvSolution").write_text(_header("dictionary", "fvSolution"))
    (case / "system/blockMeshDict").write_text(
        _header("dictionary", "blockMeshDict")
        + f"scale {DX};\n"
        + f"vertices ((0 0 0) ({NX} 0 0) ({NX} {NY} 0) (0 {NY} 0)"
        + f" (0 0 1) ({NX} 0 1) ({NX} {NY} 1) (0 {NY} 1));\n"
        + f"blocks (hex (0 1 2 3 4 5 6 7) ({NX} {NY} 1) simpleGrading (1 1 1));\n"
        + "boundary (\n"
        + " walls { type wall; faces ((0 4 7 3) (1 2 6 5)); }\n"
        + " inlet { type patch; faces ((0 1 5 4)); }\n"
        + " outlet { type patch; faces ((3 7 6 2)); }\n"
        + " frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }\n);\n"
    )
    (case / "system/decomposeParDict").write_text(
        _header("dictionary", "decomposeParDict")
        + "numberOfSubdomains 2;\nmethod simple;\n"
        + "coeffs { n (2 1 1); }\nsimpleCoeffs { n (2 1 1); delta 0.001; }\n"
    )
    (case / "constant/g").write_text(
        _header("uniformDimensionedVectorField", "g", "constant")
        + "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n"
    )
    (case / "constant/phaseProperties").write_text(
        _header("dictionary", "phaseProperties", "constant")
        + "phases (particles air);\n"
        + f"particles {{ diameterModel constant; constantCoeffs {{ d {DP}; }} }}\n"
        + "air { diameterModel constant; constantCoeffs { d 1; } }\n"
    )
    Runner(FOAM_ENV)(["blockMesh"], cwd=case, log="log.blockMesh")
    return case


def clone(src: Path, dst: Path) -> Path:
    shutil.copytree(src, dst)
    return dst


def cell(i: int, j: int) -> int:
    """blockMesh order: x fastest, then y."""
    return j * NX + i


Blob = list[tuple[int, int]]


def write_frame(
    case: Path,
    time: str,
    blobs: list[Blob],
    bubble: Blob = (),  # type: ignore[assignment]
    dilute_tensile: Blob = (),  # type: ignore[assignment]
) -> np.ndarray:
    """Bed eps_s 0.5 under compression (p_s = 1 Pa) below the freeboard;
    the blobs' cells eps_s 0.55 and p_s = -1 Pa; bubble cells eps_s 0.05;
    dilute_tensile cells p_s < 0 but eps_s 0.1 (not dense)."""
    alpha = np.zeros(NX * NY)
    alpha[: FREEBOARD_ROW * NX] = 0.5
    pt = np.zeros(NX * NY)
    for blob in blobs:
        for i, j in blob:
            alpha[cell(i, j)] = 0.55
            pt[cell(i, j)] = -2.0
    for i, j in bubble:
        alpha[cell(i, j)] = 0.05
    for i, j in dilute_tensile:
        alpha[cell(i, j)] = 0.1
        pt[cell(i, j)] = -2.0
    write_field(case, time, "alpha.particles", alpha)
    write_field(case, time, "pTensile.particles", pt, PRESSURE)
    write_field(case, time, "pCompressive.particles", 1.0, PRESSURE)
    return alpha


def rect(i0: int, i1: int, j0: int, j1: int) -> Blob:
    return [(i, j) for j in range(j0, j1 + 1) for i in range(i0, i1 + 1)]


# The known blobs, in the order of their lowest cell (height, then x)
EMULSION = rect(4, 5, 2, 3)
WALL = rect(0, 1, 5, 5)
CAP = rect(8, 9, 5, 5)
CAP_BUBBLE = rect(8, 9, 4, 4)
# U-shaped across the decomposition plane x = 6 mm: on processor 0 its two
# cells are apart, joined only through processor 1
U_SHAPE = [(5, 7), (6, 7), (6, 8), (6, 9), (5, 9)]
SURFACE = rect(5, 7, 11, 11)
KNOWN = [EMULSION, WALL, CAP, U_SHAPE, SURFACE]
LOCATIONS = ["emulsion", "wall", "bubbleCap", "emulsion", "surface"]


def regions(case: Path, name: str = "agglomerates") -> list[dict[str, str]]:
    header, rows = read_dat(case / "postProcessing" / name / "0" / "regions.dat")
    return [dict(zip(header, r, strict=True)) for r in rows]


def series(case: Path, start: str = "0") -> list[dict[str, float]]:
    path = case / "postProcessing/agglomerates" / start / "agglomerates.dat"
    header, rows = read_dat(path)
    return [{k: float(v) for k, v in zip(header, r, strict=True)} for r in rows]


def post(runner: Runner, case: Path, *extra: str, func: str = "agglomerates") -> None:
    runner(["postProcess", "-func", func, "-noZero", *extra], cwd=case, log="log.post")


@pytest.fixture(scope="session")
def known(meshed: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    case = clone(meshed, tmp_path_factory.mktemp("known") / "case")
    write_frame(case, "1", KNOWN, bubble=CAP_BUBBLE, dilute_tensile=[(10, 2)])
    return case


def test_known_blobs(site_foam: Runner, known: Path) -> None:
    post(site_foam, known, func="agglomerates(surfaceQuantile=0.9)")
    rows = regions(known, "agglomerates(surfaceQuantile=0.9)")
    assert [int(r["index"]) for r in rows] == [0, 1, 2, 3, 4]
    assert [r["location"] for r in rows] == LOCATIONS
    for row, blob in zip(rows, KNOWN, strict=True):
        n = len(blob)
        assert float(row["volume"]) == pytest.approx(n * CELL_V, rel=1e-12)
        assert float(row["solidsVolume"]) == pytest.approx(0.55 * n * CELL_V, rel=1e-12)
        # one cell thick: the circle of area n mm^2
        d = math.sqrt(4 * n * DX**2 / math.pi)
        assert float(row["d_mm"]) == pytest.approx(d * 1e3, rel=1e-10)
        assert float(row["d_dp"]) == pytest.approx(d / DP, rel=1e-10)
        assert float(row["alphaMean"]) == pytest.approx(0.55, rel=1e-12)
        cx = np.mean([(i + 0.5) * DX for i, _ in blob])
        cy = np.mean([(j + 0.5) * DX for _, j in blob])
        assert float(row["cx"]) == pytest.approx(cx, rel=1e-10)
        assert float(row["cy"]) == pytest.approx(cy, rel=1e-10)
        assert row["origin"] == "new"


def test_known_blobs_series(site_foam: Runner, known: Path) -> None:
    case = clone(known, known.parent / "series")
    shutil.rmtree(case / "postProcessing", ignore_errors=True)
    func = "agglomerates(writeField=true)"
    post(site_foam, case, func=func)
    path = case / "postProcessing" / func / "0"
    header, rows = read_dat(path / "agglomerates.dat")
    (row,) = [{k: float(v) for k, v in zip(header, r, strict=True)} for r in rows]
    alpha = write_frame(case, "1", KNOWN, bubble=CAP_BUBBLE, dilute_tensile=[(10, 2)])
    held = 0.55 * sum(len(b) for b in KNOWN)
    assert row["count"] == 5
    assert row["solidsFraction"] == pytest.approx(held / alpha.sum(), rel=1e-10)
    assert row["volumeFraction"] == pytest.approx(
        sum(len(b) for b in KNOWN) / (NX * NY), rel=1e-10
    )
    d = [math.sqrt(4 * len(b) / math.pi) * DX / DP for b in KNOWN]
    assert row["meanD_dp"] == pytest.approx(np.mean(d), rel=1e-10)
    assert row["maxD_dp"] == pytest.approx(max(d), rel=1e-10)
    # default surfaceQuantile 0.95 (template): the bed surface at 95 % of
    # the solids, 11.4 mm; the row-11 blob (11.5 mm) is still above it
    assert (row["nWall"], row["nSurface"], row["nBubbleCap"], row["nEmulsion"]) == (
        1,
        1,
        1,
        2,
    )
    assert row["nBorn"] == 5 and row["nEnded"] == 0
    # the ParaView field: identities 1..5 on the blobs' cells, 0 elsewhere
    text = (case / "1/agglomerateID").read_text()
    ids = np.array(re.findall(r"(?m)^(\d+)$", text.split("(", 1)[1]), dtype=float)
    assert len(ids) == NX * NY
    for k, blob in enumerate(KNOWN, start=1):
        assert {ids[cell(i, j)] for i, j in blob} == {k}
    assert (ids > 0).sum() == sum(len(b) for b in KNOWN)
    _, cdf = read_dat(path / "sizeCDF.dat")
    assert sum(float(r[1]) for r in cdf) == 5
    assert float(cdf[-1][2]) == 1


def test_rtau_criterion(site_foam: Runner, known: Path) -> None:
    """criterion Rtau: the cells with R_tau < 1 instead of p_s < 0."""
    case = clone(known, known.parent / "rtau")
    shutil.rmtree(case / "postProcessing", ignore_errors=True)
    rtau = np.full(NX * NY, 2.0)
    for i, j in EMULSION + SURFACE:
        rtau[cell(i, j)] = 0.5
    write_field(case, "1", "Rtau.particles", rtau)
    post(site_foam, case, func="agglomerates(criterion=Rtau)")
    rows = regions(case, "agglomerates(criterion=Rtau)")
    assert [float(r["volume"]) / CELL_V for r in rows] == pytest.approx([4, 3])


@pytest.mark.parallel
def test_serial_equals_parallel(site_foam: Runner, known: Path) -> None:
    """The U-shaped and the surface blob straddle the two ranks: each is
    counted once, with the serial figures and identities."""
    serial = clone(known, known.parent / "serial")
    par = clone(known, known.parent / "parallel")
    for c in (serial, par):
        shutil.rmtree(c / "postProcessing", ignore_errors=True)
        write_frame(c, "2", [EMULSION, WALL, CAP, U_SHAPE, rect(6, 7, 11, 11)])
    site_foam(["decomposePar", "-time", "1:2"], cwd=par, log="log.decomposePar")
    post(site_foam, serial)
    post_parallel(site_foam, par, "agglomerates")
    a, b = regions(serial), regions(par)
    assert len(a) == len(b) == 10
    for ra, rb in zip(a, b, strict=True):
        assert ra.keys() == rb.keys()
        for key in ra:
            try:
                assert float(rb[key]) == pytest.approx(float(ra[key]), rel=1e-12), key
            except ValueError:
                assert rb[key] == ra[key], key
    for ra, rb in zip(series(serial), series(par), strict=True):
        assert rb == pytest.approx(ra, rel=1e-12)

    # the decomposition splits the blobs as meant: the U's two cells on
    # processor 0 are joined only through processor 1
    def on_proc(k: int) -> set[int]:
        path = par / f"processor{k}/constant/polyMesh/cellProcAddressing"
        text = path.read_text().split("(", 1)[1].split(")", 1)[0]
        return {int(v) for v in text.split()}

    assert {cell(5, 7), cell(5, 9)} <= on_proc(0) - on_proc(1)
    assert {cell(6, 7), cell(6, 8), cell(6, 9)} <= on_proc(1)


# --------------------------------------------------------------------------
# Tracking: a blob that moves, one that splits and merges

P1 = rect(2, 3, 2, 3)
Q = rect(6, 10, 2, 3)
FRAMES: dict[str, list[Blob]] = {
    # P moves up a row per sample (overlap of one row), then jumps away
    "1": [P1, Q],
    "2": [rect(2, 3, 3, 4), rect(6, 7, 2, 3), rect(10, 10, 2, 3)],  # Q splits
    "3": [rect(2, 3, 4, 5), Q],  # Q merges again
    "4": [rect(2, 3, 8, 9), Q],  # P without overlap
    "5": [rect(2, 3, 8, 9), Q],
}
# (id, origin, parent) per sample in region order (lowest cell first)
EXPECTED_IDS = {
    "1": [(1, "new", 0), (2, "new", 0)],
    "2": [(2, "continued", 2), (3, "split", 2), (1, "continued", 1)],
    "3": [(2, "continued", 2), (1, "continued", 1)],
    "4": [(2, "continued", 2), (4, "new", 0)],
    "5": [(2, "continued", 2), (4, "continued", 4)],
}


@pytest.fixture(scope="session")
def tracked(meshed: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    case = clone(meshed, tmp_path_factory.mktemp("track") / "frames")
    write_frame(case, "0", [])
    for t, blobs in FRAMES.items():
        write_frame(case, t, blobs)
    return case


def _set_control(case: Path, **entries: str) -> None:
    path = case / "system/controlDict"
    text = path.read_text()
    for key, value in entries.items():
        text, n = re.subn(rf"(?m)^{key}\s+[^;]*;", f"{key} {value};", text)
        assert n == 1, key
    path.write_text(text)


def test_identities_and_lifetimes(site_foam: Runner, tracked: Path) -> None:
    case = clone(tracked, tracked.parent / "post")
    post(site_foam, case)
    rows = regions(case)
    got: dict[str, list[tuple[int, str, int]]] = {}
    for r in rows:
        got.setdefault(r["time"], []).append(
            (int(r["id"]), r["origin"], int(r["parent"]))
        )
    assert got == EXPECTED_IDS
    header, ended = read_dat(case / "postProcessing/agglomerates/0/lifetimes.dat")
    # id 3 (born by the split at 2) merges back at 3: one interval; id 1 (P)
    # is not found at 4: 4 - 1
    assert [(r[0], r[1], r[2], r[4], r[5], r[7]) for r in ended] == [
        ("3", "3", "2", "1", "1", "merged"),
        ("4", "1", "1", "3", "3", "vanished"),
    ]
    last = series(case)[-1]
    assert last["meanLifetime"] == pytest.approx(2.0)
    assert last["nEndedTotal"] == 2


def test_agglomerate_figures(
    site_foam: Runner, tracked: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """cohesivefoam agglomerates: the figures of the tracked frames."""
    from cohesivefoam import cli

    case = clone(tracked, tracked.parent / "figures")
    post(site_foam, case)
    cells = {"1": [4, 10], "2": [4, 2, 4], "3": [4, 10], "4": [4, 10], "5": [4, 10]}
    d = [math.sqrt(4 * n / math.pi) * DX / DP for t in cells for n in cells[t]]
    assert cli.main(["agglomerates", str(case)]) == 0
    lines = dict(line.split("  ", 1) for line in capsys.readouterr().out.splitlines())
    got = {k.strip(): v.strip() for k, v in lines.items()}
    assert got["samples"] == "5 (1 to 5 s)"
    assert float(got["mean count"]) == pytest.approx(11 / 5)
    assert float(got["mean d_eq [d_p]"]) == pytest.approx(np.mean(d), rel=5e-3)
    assert float(got["largest d_eq [d_p]"]) == pytest.approx(max(d), rel=5e-3)
    assert got["mean lifetime [s]"] == "2 (2 ended)"
    assert cli.main(["agglomerates", str(case), "--from", "4"]) == 0
    assert "2 (4 to 5 s)" in capsys.readouterr().out
    assert cli.main(["agglomerates", str(case), "--from", "9"]) == 2
    assert "no sample" in capsys.readouterr().err


def _state(case: Path, time: str) -> str:
    text = (
        case / time / "uniform/functionObjects/functionObjectProperties"
    ).read_text()
    m = re.search(r"(?ms)^agglomerates\s*\{(.*?)^\}", text)
    assert m is not None, text[:1000]
    return m.group(1)


def _internal(case: Path, time: str, name: str) -> str:
    return (
        (case / time / name)
        .read_text()
        .split("internalField", 1)[1]
        .split("boundaryField")[0]
    )


def test_restart_equals_uninterrupted(site_foam: Runner, tracked: Path) -> None:
    """0 -> 5 and 0 -> 2 -> 5 (restart between the split and the merge):
    the same state, identities and lifetimes."""
    full = clone(tracked, tracked.parent / "full")
    site_foam(["Test-agglomerates"], cwd=full, log="log.run")
    halves = clone(tracked, tracked.parent / "halves")
    _set_control(halves, endTime="2")
    site_foam(["Test-agglomerates"], cwd=halves, log="log.run1")
    _set_control(halves, endTime="5", startTime="2")
    run2 = site_foam(["Test-agglomerates"], cwd=halves, log="log.run2")
    assert "restarting with 2 samples" in run2.stdout

    assert _state(halves, "5") == _state(full, "5")
    assert "liveIds" in _state(full, "5")
    for name in ("agglomerates:trackID", "agglomerateID"):
        assert _internal(halves, "5", name) == _internal(full, "5", name)
    pp = "postProcessing/agglomerates"
    _, a = read_dat(full / pp / "0/lifetimes.dat")
    _, b = read_dat(halves / pp / "2/lifetimes.dat")
    assert a == b and len(a) == 2
    _, a = read_dat(full / pp / "0/regions.dat")
    _, b = read_dat(halves / pp / "2/regions.dat")
    assert [r for r in a if float(r[0]) > 2] == b
    # the in-run identities are the postProcess ones
    assert [(int(r[2]), r[12]) for r in a] == [
        (i, o) for t in FRAMES for i, o, _ in EXPECTED_IDS[t]
    ]

    # Without the stored state the restart stops, naming what is missing
    shutil.rmtree(halves / "2/uniform/functionObjects")
    proc = site_foam(["Test-agglomerates"], cwd=halves, log="log.run3", check=False)
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "functionObjectProperties" in text and "restartOnRestart" in text


def test_restart_after_the_window(site_foam: Runner, tracked: Path) -> None:
    """timeEnd 2, the case written every step, a restart from 4: OpenFOAM's
    timeControl calls no execute() after timeEnd, so the state fields of
    times 3 to 5 are never written; the window closed before the start,
    so no sample is lost and the restart must go on (it used to stop,
    'the stored state of the earlier samples (field
    agglomerates:trackID) is missing')."""
    case = clone(tracked, tracked.parent / "window")
    path = case / "system/controlDict"
    path.write_text(path.read_text().replace("writeField true;", "timeEnd 2;"))
    site_foam(["Test-agglomerates"], cwd=case, log="log.run1")
    assert (case / "2/agglomerates:trackID").is_file()
    assert not (case / "4/agglomerates:trackID").exists()
    _, rows = read_dat(case / "postProcessing/agglomerates/0/agglomerates.dat")
    assert [r[0] for r in rows] == ["1", "2"]

    _set_control(case, startTime="4")
    proc = site_foam(["Test-agglomerates"], cwd=case, log="log.run2", check=False)
    text = proc.stdout + proc.stderr
    assert proc.returncode == 0, text[-2000:]
    assert (case / "5").is_dir()
    # nothing sampled after the window
    assert not (case / "postProcessing/agglomerates/4/agglomerates.dat").exists()


@pytest.mark.parametrize(
    ("args", "named"),
    [
        # the project's one range reader (strictEntries.H): the bound as
        # enforced
        ("alphaMin=0", "Entry 'alphaMin' = 0 in"),
        ("alphaMin=0", "valid is alphaMin > 0 and alphaMin <= 1"),
        ("alphaMin=1.5", "Entry 'alphaMin' = 1.5 in"),
        (
            "bubbleAlpha=0.4",
            "valid is bubbleAlpha >= 0 and bubbleAlpha <= 0.3 (alphaMin)",
        ),
        ("surfaceQuantile=0", "valid is surfaceQuantile > 0 and surfaceQuantile <= 1"),
        ("nSizeBins=0", "valid is nSizeBins >= 1 and nSizeBins <= 10000"),
        ("sizeMax=0.5", "valid is sizeMax > 1 (sizeMin) and finite"),
        ("dp=-1", "valid is dp > 0 and finite"),
        (
            "criterion=bogus",
            "Entry 'criterion' = bogus in"
            ' "functions.agglomerates(criterion=bogus)" is not valid:'
            " valid are tensile or Rtau",
        ),
        ("alphamin=0.3", "Unknown entry 'alphamin' (did you mean 'alphaMin'?)"),
    ],
)
def test_input_checks(site_foam: Runner, known: Path, args: str, named: str) -> None:
    proc = site_foam(
        ["postProcess", "-func", f"agglomerates({args})", "-noZero"],
        cwd=known,
        log="log.bad",
        check=False,
    )
    text = " ".join((proc.stdout + proc.stderr).split())
    assert proc.returncode != 0, text[-2000:]
    assert named in text, text[-2000:]
    assert "valid" in text, text[-2000:]


def test_missing_particle_diameter(site_foam: Runner, known: Path) -> None:
    case = clone(known, known.parent / "nodp")
    (case / "constant/phaseProperties").unlink()
    proc = site_foam(
        ["postProcess", "-func", "agglomerates", "-noZero"],
        cwd=case,
        log="log.bad",
        check=False,
    )
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "Entry dp of agglomerates" in text, text[-2000:]


# --------------------------------------------------------------------------
# Pictures


def test_pictures_of_the_agglomerates(site_foam: Runner, known: Path) -> None:
    from cohesivefoam import case_pictures as pictures

    case = clone(known, known.parent / "pictures")
    shutil.rmtree(case / "postProcessing", ignore_errors=True)
    write_frame(case, "2", [EMULSION, rect(6, 7, 11, 11)])
    post(site_foam, case, func="agglomerates(writeField=true)")
    written = {p.name for p in pictures.make_pictures(case)}
    assert {"voidage.png", "agglomerates.png"} <= written
    image = pictures.matplotlib.image.imread(case / "pictures/agglomerates.png")
    assert len(np.unique(image.reshape(-1, image.shape[-1]), axis=0)) > 50
    # the outlines drawn on the voidage of time 1: the blobs' perimeters
    data = pictures.load_case(case)
    ids = pictures.agglomerate_ids(data, case / "1")
    assert ids is not None
    segments = pictures.outline_segments(data.grid, ids > 0.5)
    assert len(segments) == 8 + 6 + 6 + 12 + 8
