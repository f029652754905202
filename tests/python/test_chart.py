"""The fluidization chart (cohesivefoam.chart, ``cohesivefoam chart``) and the
particle-diameter sweep of ``regime-map --dp``.

The expected numbers are worked out by hand for the template liBed2D
(rho_s 1500 kg/m3; air at 1e5 Pa and 292.6 K, M 28.9 kg/kmol:
rho_g = 1e5 * 28.9 / (8314.462618 * 292.6) = 1.18793 kg/m3; mu_g 1.79e-5
Pa s; g 9.81 m/s2; d_p 148 um; u = 5 * 1.73e-2 m/s):

    Ar = rho_g (rho_s - rho_g) g d_p^3 / mu_g^2 = 176.72,  d* = 5.6117
    u* = 0.0865 * (rho_g^2 / (mu_g (rho_s - rho_g) g))^(1/3) = 0.15140
    Wen & Yu: Re_mf = sqrt(33.7^2 + 0.0408 * 176.72) - 33.7 = 0.10681,
              u_mf = Re_mf mu_g / (rho_g d_p) = 1.0874e-2 m/s
    Grace: A/B d* = (1.03e6 * (1498.81/1.18793)^-1.275)^(1/3) = 4.8570,
           B/D d* = (1.45e5)^(1/3) = 52.536
"""

from __future__ import annotations

import csv
import shutil
from pathlib import Path

import pytest
from foamlib import FoamFile

from cohesivefoam import chart, cli, study
from conftest import FOAM_ENV, TOP

TEMPLATE = TOP / "tutorials/cohesiveFluidisedBed/liBed2D"


@pytest.fixture(scope="module")
def material() -> chart.Material:
    return chart.read_material(TEMPLATE)


def test_material_of_the_template(material: chart.Material) -> None:
    assert material.rho_s == 1500
    assert material.rho_g == pytest.approx(1.18793, rel=1e-5)
    assert material.mu_g == 1.79e-5
    assert material.g == pytest.approx(9.81)
    assert material.dp == pytest.approx(148e-6)
    assert material.umf == pytest.approx(1.73e-2)


def test_dimensionless_numbers_by_hand(material: chart.Material) -> None:
    assert chart.archimedes(148e-6, material) == pytest.approx(176.72, rel=1e-4)
    assert chart.d_star(148e-6, material) == pytest.approx(5.6117, rel=1e-4)
    assert chart.u_star(5 * 1.73e-2, material) == pytest.approx(0.15140, rel=1e-4)
    assert chart.umf_wen_yu(148e-6, material) == pytest.approx(1.0874e-2, rel=1e-4)
    bounds = chart.geldart_boundaries(material)
    assert bounds["A/B"] == pytest.approx(4.8570, rel=1e-4)
    assert bounds["B/D"] == pytest.approx(52.536, rel=1e-4)
    # d* is linear in d_p, u* in u
    assert chart.d_star(296e-6, material) == pytest.approx(2 * 5.6117, rel=1e-4)


def test_diameter_sweep_points(material: chart.Material) -> None:
    base = study.make_points([960], [0.05], [5])
    pts = chart.diameter_points(base, [148e-6, 74e-6], material, fixed_force=False)
    assert [p.name for p in pts] == [
        "NBo960_aCoh0.05_u5_dp0.000148",
        "NBo960_aCoh0.05_u5_dp7.4e-05",
    ]
    # the template's diameter keeps its u_mf; the other is scaled by Wen & Yu
    assert pts[0].umf == pytest.approx(1.73e-2, rel=1e-12)
    ratio = chart.umf_wen_yu(74e-6, material) / chart.umf_wen_yu(148e-6, material)
    assert pts[1].umf == pytest.approx(1.73e-2 * ratio, rel=1e-10)
    assert 0.2 < ratio < 0.3  # about (1/2)^2 in the Stokes range
    # the same cohesive force on a particle 8 times lighter: N_Bo x 8
    fixed = chart.diameter_points(base, [74e-6], material, fixed_force=True)
    assert fixed[0].nbo == pytest.approx(7680)
    with pytest.raises(study.StudyError, match="must be > 0"):
        chart.diameter_points(base, [-1e-4], material, fixed_force=False)
    # the manifest round trip keeps the diameter (resumed studies)
    assert study.Point.from_dict(pts[1].as_dict()) == pts[1]


def test_clone_sets_diameter_and_umf(tmp_path: Path, material: chart.Material) -> None:
    (point,) = chart.diameter_points(
        study.make_points([48], [0.05], [5]), [1e-4], material, fixed_force=False
    )
    dst = tmp_path / point.name
    study.clone_point(TEMPLATE, dst, point, None, env=FOAM_ENV)
    d = FoamFile(dst / "constant/phaseProperties")["particles", "constantCoeffs", "d"]
    assert d == pytest.approx(1e-4)
    params = FoamFile(dst / "constant/cohesionParameters")
    assert params["umf"] == pytest.approx(point.umf)
    assert params["N_Bo"] == 48
    # the template is untouched
    assert chart.read_material(TEMPLATE).dp == pytest.approx(148e-6)


def test_fixed_force_needs_dp(capsys: pytest.CaptureFixture[str]) -> None:
    args = ["regime-map", "--nbo", "48", "--alpha-coh1", "0.05"]
    assert cli.main([*args, "--fixed-cohesion-force"]) == 2
    assert "--fixed-cohesion-force needs --dp" in capsys.readouterr().err
    assert cli.main([*args, "--dp=-1e-4"]) == 2
    assert "--dp" in capsys.readouterr().err


def _fake_study(tmp_path: Path) -> Path:
    """Two points (148 and 296 um) whose cases hold only what the chart reads."""
    sd = tmp_path / "study"
    names = {"NBo960_aCoh0.05_u5": 148e-6, "NBo3840_aCoh0.05_u5_dp0.000296": 296e-6}
    regimes = {"NBo960_aCoh0.05_u5": "bubbling"}
    for name, dp in names.items():
        case = sd / name
        shutil.copytree(TEMPLATE / "constant", case / "constant")
        shutil.copytree(TEMPLATE / "0.orig", case / "0.orig")
        study.set_diameter(case / "constant/phaseProperties", dp)
        study.set_entries(
            case / "constant/cohesionParameters",
            {"N_Bo": 3840.0 if dp > 2e-4 else 960.0},
        )
    study.write_json_atomic(
        sd / "study.json",
        {
            "version": 2,
            "settings": {},
            "points": {n: {"status": "done"} for n in names},
        },
    )
    study.write_json_atomic(
        sd / "regime-map.json",
        {
            "points": [
                {"name": n, "regime": r, "switches": "dissipationTerm=source"}
                for n, r in regimes.items()
            ]
        },
    )
    return sd


def test_chart_of_a_study(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    sd = _fake_study(tmp_path)
    assert cli.main(["chart", str(sd)]) == 0
    printed = capsys.readouterr().out.split()
    assert {Path(p).name for p in printed} == {"chart.png", "chart.svg", "chart.csv"}
    assert (sd / "plots/chart.png").stat().st_size > 10_000
    with (sd / "plots/chart.csv").open() as f:
        rows = {r["name"]: r for r in csv.DictReader(f)}
    first = rows["NBo960_aCoh0.05_u5"]
    assert float(first["d_star"]) == pytest.approx(5.6117, rel=1e-4)
    assert float(first["u_star"]) == pytest.approx(0.15140, rel=1e-4)
    assert first["regime"] == "bubbling" and float(first["N_Bo"]) == 960
    assert first["switches"] == "dissipationTerm=source"  # tells variants apart
    second = rows["NBo3840_aCoh0.05_u5_dp0.000296"]
    assert float(second["d_star"]) == pytest.approx(2 * 5.6117, rel=1e-4)
    assert second["regime"] == "n/a"  # not classified (no report row)


def test_chart_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["chart", str(tmp_path / "none")]) == 2
    assert "not a study directory" in capsys.readouterr().err
    sd = _fake_study(tmp_path)
    (sd / "NBo960_aCoh0.05_u5/constant/thermophysicalProperties.particles").unlink()
    assert cli.main(["chart", str(sd)]) == 2
    err = capsys.readouterr().err
    assert "thermophysicalProperties.particles does not exist" in err
    assert "Traceback" not in err
