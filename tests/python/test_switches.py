"""Model switches as a dimension of a study (cohesivefoam.switches; issue 13):
parsing and checking before anything is written, the product of several
switches, the values reaching each point's dictionaries, the names and the
regime-map.csv column, resume and plots; the fake solver of
tests/fixtures/studytool runs the points."""

from __future__ import annotations

import csv
import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest
from fake_study import COHESIVEFOAM, TEMPLATE, one_line_error, regime_map
from foamlib import FoamFile

from cohesivefoam import switches
from cohesivefoam.study import Point, make_points
from conftest import TOP

TURBULENCE = """\
FoamFile { version 2.0; format ascii; class dictionary; object
turbulenceProperties.particles; }
simulationType RAS;
RAS
{
    RASModel cohesiveKineticTheory;
    kineticTheoryCoeffs
    {
        maxNut 1000;
        cohesionModel Gu;
        GuCoeffs
        {
            N_Bo 960;
            dissipationTerm sink;
        }
    }
}
"""

MAX_NUT = "constant/turbulenceProperties.particles:RAS/kineticTheoryCoeffs/maxNut"


@pytest.fixture()
def template(tmp_path: Path) -> Path:
    """The fake bed with a model dictionary and the case's switch entries."""
    tpl = tmp_path / "tpl"
    shutil.copytree(TEMPLATE, tpl)
    (tpl / "constant/turbulenceProperties.particles").write_text(TURBULENCE)
    params = tpl / "constant/cohesionParameters"
    params.write_text(
        params.read_text() + "specularity 0.01;\ndragModel   SyamlalOBrien;\n"
    )
    return tpl


def test_known_switches_check_their_values() -> None:
    assert [s.value for s in switches.parse_switch("dissipationTerm=sink,source")] == [
        "sink",
        "source",
    ]
    spec = switches.parse_switch("specularity=0.5,1e-3,0.5")
    assert [s.value for s in spec] == [0.5, 1e-3]  # numbers, duplicates dropped
    adhesion = switches.parse_switch("wallAdhesion=0,0.5,2")
    assert [s.value for s in adhesion] == [0.0, 0.5, 2.0]  # no upper bound
    assert {s.file for s in adhesion} == {switches.PARAMETERS}
    walls = switches.parse_switch("frontAndBackWalls=off,on")
    assert [s.value for s in walls] == ["off", "on"]
    for bad, words in (
        ("dissipationTerm=sinks", ["'sinks'", "sink, source, boundedSource, off"]),
        ("specularity=2", ["'2'", "[0, 1]"]),
        ("specularity=nan", ["'nan'"]),
        ("wallAdhesion=-0.1", ["'-0.1'", "[0, inf]"]),
        ("wallAdhesion=inf", ["'inf'"]),
        ("frontAndBackWalls=yes", ["'yes'", "off, on"]),
        ("dragModel=Syamlal", ["SyamlalOBrien", "GidaspowErgunWenYu"]),
        ("heating=on", ["unknown switch 'heating'", "cohesiveHeating"]),
        ("cohesiveHeating", ["NAME=V1,V2"]),
        ("cohesiveHeating=", ["NAME=V1,V2"]),
        ("cohesiveHeating=on;off", ["letters, digits"]),
        ("/etc/passwd:x=1", ["inside the template"]),
        ("../other:x=1", ["inside the template"]),
    ):
        with pytest.raises(switches.SwitchError) as err:
            switches.parse_switch(bad)
        for word in words:
            assert word in str(err.value), (bad, str(err.value))


def test_product_of_switches_and_names() -> None:
    variants = switches.combinations(
        ["cohesiveHeating=off,on", "dissipationTerm=sink,source,off"]
    )
    assert len(variants) == 6
    assert switches.combinations([]) == [()]
    with pytest.raises(switches.SwitchError, match="given twice"):
        switches.combinations(["cohesiveHeating=on", "cohesiveHeating=off"])
    points = make_points([48.0, 3840.0], [0.01], [5.0], variants)
    assert len(points) == 12
    names = {p.name for p in points}
    assert len(names) == 12
    assert "NBo48_aCoh0.01_u5_cohesiveHeating-on_dissipationTerm-source" in names
    # a point without switches keeps the name it always had
    assert make_points([48.0], [0.01], [5.0])[0].name == "NBo48_aCoh0.01_u5"


def test_points_round_trip_through_the_manifest() -> None:
    (variant,) = switches.combinations(
        [
            "specularity=0.5",
            "constant/turbulenceProperties.particles:RAS/kineticTheoryCoeffs/maxNut=1",
        ]
    )
    point = Point(3840.0, 0.01, 5.0, settings=variant)
    data = json.loads(json.dumps(point.as_dict()))
    assert data["switches"] == "specularity=0.5; maxNut=1"
    assert Point.from_dict(data) == point


@pytest.mark.parametrize(
    ("name", "source", "table"),
    [
        (
            "dissipationTerm",
            "cohesionModel/cohesionModel.C",
            "dissipationTermTypeNames",
        ),
        ("shearStress", "cohesionModel/cohesionModel.C", "shearStressTypeNames"),
        ("jammingLimit", "Gu/GuCohesion.C", "jammingLimitTypeNames"),
        ("yieldStressLimit", "Gu/GuCohesion.C", "yieldStressLimitTypeNames"),
    ],
)
def test_switch_values_are_the_models(name: str, source: str, table: str) -> None:
    """A known switch offers the words of the C++ selection table, all of
    them: a reading added to the model is a reading the study can sweep."""
    path = TOP / "src/cohesiveKineticTheoryModels/cohesionModels" / source
    text = path.read_text()
    start = text.index(f"::{table}\n")
    body = text[start : text.index("});", start)]
    words = re.findall(r'\{\s*\w+::\w+,\s*"(\w+)"\s*\}', body)
    assert words, table
    assert sorted(switches.KNOWN[name].choices) == sorted(words)


def test_drag_laws_are_the_tutorials() -> None:
    text = (TOP / "tutorials/cohesiveFluidisedBed/common/RunFunctions").read_text()
    match = re.search(r'^dragLaws="([^"]*)"', text, re.MULTILINE)
    assert match, "dragLaws not found in common/RunFunctions"
    assert tuple(match.group(1).split()) == switches.DRAG_LAWS


def test_a_switch_study_sets_every_points_entries(
    tmp_path: Path, template: Path
) -> None:
    proc = regime_map(
        tmp_path,
        *("--switch", "dissipationTerm=sink,source"),
        *("--switch", "specularity=0.01,0.5"),
        *("--switch", "cohesiveHeating=on"),  # absent from GuCoeffs: added
        *("--switch", f"{MAX_NUT}=1e-2"),  # any entry; a number stays one
        *("--end-time", "0.3", "--average-from", "0.1"),
        template=template,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    study_dir = tmp_path / "regimeMap"
    with (study_dir / "regime-map.csv").open() as f:
        rows = {r["name"]: r for r in csv.DictReader(f)}
    assert len(rows) == 4
    gu = ("RAS", "kineticTheoryCoeffs", "GuCoeffs")
    for term in ("sink", "source"):
        for spec in ("0.01", "0.5"):
            name = (
                f"NBo48_aCoh0.01_u5_dissipationTerm-{term}"
                f"_specularity-{spec}_cohesiveHeating-on_maxNut-0.01"
            )
            assert rows[name]["status"] == "done", rows[name]
            assert rows[name]["switches"] == (
                f"dissipationTerm={term}; specularity={spec}; cohesiveHeating=on;"
                " maxNut=0.01"
            )
            case = study_dir / name
            turb = FoamFile(case / "constant/turbulenceProperties.particles")
            assert turb[(*gu, "dissipationTerm")] == term
            assert turb[(*gu, "cohesiveHeating")] is True
            assert turb[("RAS", "kineticTheoryCoeffs", "maxNut")] == 1e-2
            params = FoamFile(case / "constant/cohesionParameters")
            assert params["specularity"] == float(spec)
            assert params["N_Bo"] == 48
    # the template is never written
    assert (template / "constant/turbulenceProperties.particles").read_text() == (
        TURBULENCE
    )
    settings = json.loads((study_dir / "regime-map.json").read_text())["settings"]
    assert len(settings["switches"]) == 4
    # resumed: the same command finds every point done
    again = regime_map(
        tmp_path,
        *("--switch", "dissipationTerm=sink,source"),
        *("--switch", "specularity=0.01,0.5"),
        *("--switch", "cohesiveHeating=on"),
        *("--switch", f"{MAX_NUT}=1e-2"),
        *("--end-time", "0.3", "--average-from", "0.1"),
        template=template,
    )
    assert again.returncode == 0, again.stdout + again.stderr
    assert "4 points: 4 done" in again.stdout, again.stdout
    # one panel per variant in the regime map
    plot = subprocess.run(
        [str(COHESIVEFOAM), "plot", "regimeMap"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=False,
    )
    assert plot.returncode == 0, plot.stderr
    assert (study_dir / "plots/regime-map.png").stat().st_size > 1000


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (
            ["--switch", "dissipationTerm=sinks"],
            ["sinks", "sink, source, boundedSource, off"],
        ),
        (["--switch", "specularity=-1"], ["specularity", "[0, 1]"]),
        (["--switch", "nothing=1"], ["unknown switch 'nothing'"]),
        (
            ["--switch", "constant/cohesionParameters:nope=1,2"],
            ["cohesionParameters has no entry nope"],
        ),
        (
            ["--switch", "constant/missing:a=1"],
            ["the template has no constant/missing"],
        ),
    ],
)
def test_bad_switches_are_refused_before_anything_is_written(
    tmp_path: Path, template: Path, args: list[str], words: list[str]
) -> None:
    one_line_error(regime_map(tmp_path, *args, template=template), *words)
    assert not (tmp_path / "regimeMap").exists()


MESH_PARAMETERS = TOP / "tutorials/cohesiveFluidisedBed/liBed2D/system/meshParameters"


@pytest.fixture()
def meshed_template(template: Path) -> Path:
    """The fake bed with the tutorials' system/meshParameters (which foamlib
    cannot parse: ${resolutions.${resolution}.nx})."""
    shutil.copy(MESH_PARAMETERS, template / "system/meshParameters")
    return template


def test_resolution_switch_sets_each_points_mesh(
    tmp_path: Path, meshed_template: Path
) -> None:
    """--switch resolution=fine,coarse: each point's meshParameters differs
    from the template's in that one line, comments kept; the template is
    not written; resumed, every point is done."""
    args = ("--switch", "resolution=fine,coarse", "--end-time", "0.2")
    proc = regime_map(tmp_path, *args, template=meshed_template)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    original = MESH_PARAMETERS.read_text()
    assert (meshed_template / "system/meshParameters").read_text() == original
    before = re.findall(r"(?m)^resolution[ \t]+\w+;.*$", original)
    assert len(before) == 1
    for value in ("fine", "coarse"):
        case = tmp_path / f"regimeMap/NBo48_aCoh0.01_u5_resolution-{value}"
        text = (case / "system/meshParameters").read_text()
        changed = [
            (a, b)
            for a, b in zip(original.splitlines(), text.splitlines(), strict=True)
            if a != b
        ]
        if value == re.split(r"[ \t;]+", before[0])[1]:
            assert changed == []
        else:
            assert len(changed) == 1 and changed[0][1].startswith(
                f"resolution  {value};"
            ), changed
    again = regime_map(tmp_path, *args, template=meshed_template)
    assert again.returncode == 0 and "2 points: 2 done" in again.stdout, again.stdout


def test_geometry_switch_makes_the_bed_pseudo2D(
    tmp_path: Path, meshed_template: Path
) -> None:
    """--switch geometry=2D,pseudo2D: the 2D point's meshParameters is the
    template's; the pseudo-2D point's differs in exactly its two entries,
    frontAndBackType and nz, set as liBedPseudo2D overrides them."""
    args = ("--switch", "geometry=2D,pseudo2D", "--end-time", "0.2")
    proc = regime_map(tmp_path, *args, template=meshed_template)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    original = MESH_PARAMETERS.read_text().splitlines()
    flat = tmp_path / "regimeMap/NBo48_aCoh0.01_u5_geometry-2D"
    assert (flat / "system/meshParameters").read_text().splitlines() == original
    deep = tmp_path / "regimeMap/NBo48_aCoh0.01_u5_geometry-pseudo2D"
    text = (deep / "system/meshParameters").read_text()
    changed = {
        b.split()[0]: b.split(None, 1)[1].split(";")[0]
        for a, b in zip(original, text.splitlines(), strict=True)
        if a != b
    }
    pseudo = (
        TOP / "tutorials/cohesiveFluidisedBed/liBedPseudo2D/system/meshParameters"
    ).read_text()
    overrides = dict(re.findall(r"(?m)^(frontAndBackType|nz)\s+([^;]+);", pseudo))
    assert (
        changed
        == overrides
        == {
            "frontAndBackType": "wall",
            "nz": "${resolutions.${resolution}.nDepth}",
        }
    )


@pytest.mark.parametrize(
    ("spec", "words"),
    [
        ("geometry=3D", ["'3D'", "2D, pseudo2D"]),
        ("resolution=medium", ["'medium'", "coarse, fine, umf, preview"]),
        ("system/meshParameters:nz=2", ["foamlib cannot parse", "meshParameters"]),
    ],
    ids=["unknown-geometry", "unknown-resolution", "unparsable-file"],
)
def test_mesh_switch_errors(
    tmp_path: Path, meshed_template: Path, spec: str, words: list[str]
) -> None:
    """Refused with one line before anything is written, no traceback."""
    proc = regime_map(tmp_path, "--switch", spec, template=meshed_template)
    one_line_error(proc, *words)
    assert not (tmp_path / "regimeMap").exists()


def test_pseudo2D_needs_every_resolutions_depth(
    tmp_path: Path, meshed_template: Path
) -> None:
    """A resolution without nDepth could not be made pseudo-2D: refused in
    one line, naming it, before anything is written."""
    mesh = meshed_template / "system/meshParameters"
    text = mesh.read_text()
    assert text.count("nDepth 3;") == 1
    mesh.write_text(text.replace("nDepth 3;", ""))
    proc = regime_map(
        tmp_path, "--switch", "geometry=pseudo2D", template=meshed_template
    )
    one_line_error(proc, "resolutions coarse", "no nDepth")
    assert not (tmp_path / "regimeMap").exists()


def test_front_and_back_walls_stress_is_not_for_the_pseudo2D_bed(
    tmp_path: Path, meshed_template: Path
) -> None:
    """frontAndBackWalls=on stands for the walls a 2D bed lacks: with
    geometry=pseudo2D (which has them) refused in one line before anything
    is written; each alone is a valid variant."""
    params = meshed_template / "constant/cohesionParameters"
    params.write_text(params.read_text() + "frontAndBackWalls off;\n")
    proc = regime_map(
        tmp_path,
        *("--switch", "geometry=2D,pseudo2D"),
        *("--switch", "frontAndBackWalls=off,on"),
        template=meshed_template,
    )
    one_line_error(proc, "frontAndBackWalls=on with geometry=pseudo2D")
    assert not (tmp_path / "regimeMap").exists()


def test_a_known_switch_needs_its_dictionary(tmp_path: Path) -> None:
    """The fake bed has no turbulenceProperties.particles: refused."""
    proc = regime_map(tmp_path, "--switch", "yieldStressLimit=capped")
    one_line_error(proc, "turbulenceProperties.particles")
    assert not (tmp_path / "regimeMap").exists()
