"""The pictures of one case (cohesivefoam.case_pictures), drawn from small
synthetic cases whose fields are known, so that what the pictures compute
can be checked.  The main job that draws them: tests/cases/test_main_job.py.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from cohesivefoam import case_pictures, cli
from cohesivefoam.summary import summary_lines
from conftest import PNGS, TUTORIAL, Runner, assert_picture, png_size

# ---------------------------------------------------------------------------
# Synthetic cases


def _header(cls: str, name: str) -> str:
    return (
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
        f"    class {cls};\n    object {name};\n}}\n"
    )


def write_scalar(path: Path, values: np.ndarray, dims: str = "[0 0 0 0 0 0 0]") -> None:
    body = "\n".join(f"{v:.10g}" for v in values)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(
        _header("volScalarField", path.name)
        + f"dimensions {dims};\n"
        + f"internalField nonuniform List<scalar>\n{len(values)}\n(\n{body}\n);\n"
        + "boundaryField\n{\n}\n"
    )


def write_vector(path: Path, values: np.ndarray) -> None:
    body = "\n".join(f"({x:.10g} {y:.10g} {z:.10g})" for x, y, z in values)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(
        _header("volVectorField", path.name)
        + "dimensions [0 1 0 0 0 0 0];\n"
        + f"internalField nonuniform List<vector>\n{len(values)}\n(\n{body}\n);\n"
        + "boundaryField\n{\n}\n"
    )


NX, NY, DX = 4, 10, 0.005  # a 20 mm x 50 mm bed of 5 mm cells
TIMES = (0.0, 0.1, 0.2, 0.3)


def centres() -> np.ndarray:
    # OpenFOAM's blockMesh order: x fastest, then y
    iy, ix = np.divmod(np.arange(NX * NY), NX)
    return np.c_[(ix + 0.5) * DX, (iy + 0.5) * DX, np.full(NX * NY, 0.001)]


def alpha_at(t: float) -> np.ndarray:
    """A packed bed in the lower half, a bubble whose size grows with t."""
    c = centres()
    alpha = np.where(c[:, 1] < 0.025, 0.55, 0.0)
    bubble = (np.abs(c[:, 0] - 0.0125) < 0.004) & (np.abs(c[:, 1] - 0.0125) < 0.05 * t)
    alpha[bubble] = 0.05
    return alpha


def ps_at(t: float) -> np.ndarray:
    """Compressive at the bottom, tensile (-2 Pa) in the top row of the bed."""
    c = centres()
    ps = np.where(c[:, 1] < 0.025, 100.0 * (0.025 - c[:, 1]) / 0.025, 0.0)
    ps[(c[:, 1] > 0.020) & (c[:, 1] < 0.025)] = -2.0 - t
    return ps


@pytest.fixture
def synthetic_case(tmp_path: Path) -> Path:
    case = tmp_path / "bed"
    (case / "system").mkdir(parents=True)
    (case / "system" / "controlDict").write_text(
        _header("dictionary", "controlDict") + "application none;\n"
    )
    (case / "system" / "runOptions").write_text("N_Bo 48;\naverageStart 0.15;\n")
    (case / "constant").mkdir()
    (case / "constant" / "cohesionParameters").write_text(
        _header("dictionary", "cohesionParameters")
        + "N_Bo 960;\nalphaCoh1 5e-2;\numf 1.73e-2;\nUbyUmf 5;\nH0 0.025;\n"
    )
    for t in TIMES:
        d = case / f"{t:g}"
        write_scalar(d / "alpha.particles", alpha_at(t))
        if t > 0:
            write_scalar(d / "ps.particles", ps_at(t), "[1 -1 -2 0 0 0 0]")
            rtau = np.where(alpha_at(t) > 0.3, 0.1, 10.0)
            write_scalar(d / "Rtau.particles", rtau)
    write_vector(case / f"{TIMES[-1]:g}" / "C", centres())
    return case


# ---------------------------------------------------------------------------
# Fast tests


def test_grid_is_structured_and_matches_blockmesh_order() -> None:
    grid = case_pictures.make_grid(centres())
    assert grid.shape == (NY, NX)
    assert grid.image_index is not None
    assert grid.x_edges is not None and grid.y_edges is not None
    np.testing.assert_allclose(grid.x_edges, np.arange(NX + 1) * DX, atol=1e-12)
    np.testing.assert_allclose(grid.y_edges, np.arange(NY + 1) * DX, atol=1e-12)
    np.testing.assert_array_equal(grid.image_index, np.arange(NX * NY))
    assert grid.extent == pytest.approx((0.0, NX * DX, 0.0, NY * DX))


def test_unstructured_centres_fall_back_to_triangulation() -> None:
    rng = np.random.default_rng(1)
    grid = case_pictures.make_grid(np.c_[rng.random(30), rng.random(30), np.zeros(30)])
    assert grid.image_index is None
    h, a = case_pictures.lateral_profile(grid, np.ones(30), 5)
    assert len(h) == 5
    np.testing.assert_allclose(a[np.isfinite(a)], 1.0)


def test_lateral_profile_is_the_row_mean() -> None:
    grid = case_pictures.make_grid(centres())
    values = alpha_at(0.3)
    heights, profile = case_pictures.lateral_profile(grid, values, 50)
    expected = values.reshape(NY, NX).mean(axis=1)
    np.testing.assert_allclose(profile, expected)
    np.testing.assert_allclose(heights, (np.arange(NY) + 0.5) * DX)


def test_case_parameters_take_the_run_options(synthetic_case: Path) -> None:
    params = case_pictures.case_parameters(synthetic_case)
    assert params["N_Bo"] == 48  # system/runOptions overrides 960
    assert params["alphaCoh1"] == pytest.approx(0.05)
    assert params["UbyUmf"] == 5
    assert params["averageStart"] == pytest.approx(0.15)
    text = case_pictures.parameter_text(params)
    assert "48" in text and "0.05" in text and "5" in text


def test_mean_voidage_without_bedstatistics_averages_written_times(
    synthetic_case: Path,
) -> None:
    data = case_pictures.load_case(synthetic_case)
    mean, source = case_pictures.mean_voidage(data)
    # averageStart 0.15: the times 0.2 and 0.3
    expected = 1.0 - 0.5 * (alpha_at(0.2) + alpha_at(0.3))
    np.testing.assert_allclose(mean, expected)
    assert "mean over 2 written times" in source


def test_mean_voidage_prefers_bedstatistics(synthetic_case: Path) -> None:
    field = np.linspace(0.4, 1.0, NX * NY)
    write_scalar(synthetic_case / "0.3" / "bedStatistics:voidageMean", field)
    data = case_pictures.load_case(synthetic_case)
    mean, source = case_pictures.mean_voidage(data)
    np.testing.assert_allclose(mean, field)
    assert "bedStatistics" in source and "0.15 to 0.3" in source


def test_pressure_norm_is_centred_at_zero() -> None:
    norm = case_pictures.pressure_norm(np.array([-2.0, 0.0, 100.0]))
    assert norm(0.0) == pytest.approx(0.5)
    assert norm(-2.0) == pytest.approx(0.0)
    assert norm(100.0) == pytest.approx(1.0)
    # no tensile cell: still a diverging norm with 0 in the middle
    norm = case_pictures.pressure_norm(np.array([1.0, 5.0]))
    assert norm.vmin < 0 < norm.vmax and norm(0.0) == pytest.approx(0.5)


def test_f_rtau_from_fields_when_no_function_object_output(
    synthetic_case: Path,
) -> None:
    data = case_pictures.load_case(synthetic_case)
    values, _ = case_pictures._field_samples(data, "Rtau.particles")
    cdf = case_pictures._empirical_cdf(values)
    f = case_pictures.f_rtau(data, cdf)
    # the cells with alpha > 0.3 (R_tau 0.1) over the two sampled times
    dense = np.concatenate([alpha_at(t) > 0.3 for t in (0.2, 0.3)])
    assert f == pytest.approx(dense.mean())


def test_f_rtau_prefers_f_dat(synthetic_case: Path) -> None:
    out = synthetic_case / "postProcessing" / "shearYieldRatio" / "0"
    out.mkdir(parents=True)
    (out / "F.dat").write_text(
        "# time F_Rtau_lt_1 nSamples\n0.2 0.5 10\n0.3 0.625 20\n"
    )
    (out / "RtauCDF.dat").write_text(
        "# Rtau_upper count CDF\n0.01 1 0.1\n1 5 0.6\n100 4 1\ninf 0 1\n"
    )
    data = case_pictures.load_case(synthetic_case)
    rtau = case_pictures._cdf_from_table("RtauCDF.dat", data)
    assert rtau is not None and np.isfinite(rtau[0]).all() and len(rtau[0]) == 3
    assert case_pictures.f_rtau(data, rtau) == pytest.approx(0.625)


def test_make_pictures_writes_every_png(synthetic_case: Path) -> None:
    written = case_pictures.make_pictures(synthetic_case)
    assert sorted(p.name for p in written) == sorted(PNGS)
    for path in written:
        assert path.parent == synthetic_case / "pictures"
        assert_picture(path, min_bytes=8_000)
    # the tall bed gives tall map pictures
    width, height = png_size(synthetic_case / "pictures" / "voidage.png")
    assert height > width


def test_centres_from_polymesh_match_writecellcentres(
    foam: Runner, tmp_path: Path
) -> None:
    case = tmp_path / "mesh"
    (case / "system").mkdir(parents=True)
    (case / "constant").mkdir()
    for name in ("controlDict", "fvSchemes", "fvSolution"):
        (case / "system" / name).write_text(
            (TUTORIAL / "system" / name).read_text()
            if name != "controlDict"
            else _header("dictionary", name)
            + "application none;\nstartTime 0;\nendTime 1;\ndeltaT 1;\n"
            + "writeControl timeStep;\nwriteInterval 1;\n"
        )
    (case / "system" / "blockMeshDict").write_text(
        _header("dictionary", "blockMeshDict")
        + "vertices ((0 0 0) (0.02 0 0) (0.02 0.05 0) (0 0.05 0)"
        + " (0 0 0.003) (0.02 0 0.003) (0.02 0.05 0.003) (0 0.05 0.003));\n"
        + "blocks (hex (0 1 2 3 4 5 6 7) (4 10 1) simpleGrading (1 2 1));\n"
        + "boundary (walls { type wall; faces ((0 4 7 3) (2 6 5 1)); });\n"
    )
    foam(["blockMesh"], cwd=case, log="log.blockMesh")
    computed = case_pictures._polymesh_centres(case)
    (case / "0").mkdir()
    foam(["postProcess", "-func", "writeCellCentres", "-time", "0"], cwd=case)
    written = case_pictures.cell_centres(case)
    assert written.shape == (40, 3)
    np.testing.assert_allclose(computed, written, rtol=1e-5, atol=1e-9)
    # graded in y: not uniform rows, but still a structured grid
    assert case_pictures.make_grid(computed).shape == (10, 4)


def test_cli_pictures(
    synthetic_case: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    assert cli.main(["pictures", str(synthetic_case), "--out", str(out)]) == 0
    printed = capsys.readouterr().out.split()
    assert sorted(Path(p).name for p in printed) == sorted(PNGS)
    assert all(Path(p).parent == out for p in printed)
    assert cli.main(["pictures", str(tmp_path / "nothing")]) == 2
    assert "not an OpenFOAM case" in capsys.readouterr().err


def test_summary_lists_pictures_and_paraview(synthetic_case: Path) -> None:
    case_pictures.make_pictures(synthetic_case)
    (synthetic_case / "bed.foam").touch()
    lines = dict(summary_lines(synthetic_case))
    assert "voidage.png" in lines["pictures"]
    assert lines["ParaView"].endswith("bed.foam")


# ---------------------------------------------------------------------------
# The outlines of the agglomerates (their pictures: tests/cpp/test_agglomerates.py)


def test_outline_segments_follow_the_cell_edges() -> None:
    dx = 1e-3  # the 1 mm cells of tests/cpp/test_agglomerates.py
    iy, ix = np.divmod(np.arange(16), 4)
    grid = case_pictures.make_grid(
        np.c_[(ix + 0.5) * dx, (iy + 0.5) * dx, np.zeros(16)]
    )
    mask = np.zeros(16, dtype=bool)
    mask[[5, 6, 9, 10]] = True  # the middle 2 x 2 block
    segments = case_pictures.outline_segments(grid, mask)
    assert len(segments) == 8
    xs = {x for seg in segments for x, _ in seg}
    ys = {y for seg in segments for _, y in seg}
    assert min(xs) == pytest.approx(dx) and max(xs) == pytest.approx(3 * dx)
    assert min(ys) == pytest.approx(dx) and max(ys) == pytest.approx(3 * dx)
    length = sum(math.dist(a, b) for a, b in segments)
    assert length == pytest.approx(8 * dx)
