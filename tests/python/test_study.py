"""The study's points and files (cohesivefoam.study): values, names,
dictionary entries, the template and its clones, incomplete times, the
manifest and the reports; the checks of the template and of the study
directory, run through ``cohesivefoam regime-map`` on the fake solver."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import numpy as np
import pytest
from fake_study import (
    TEMPLATE,
    one_line_error,
    read_csv,
    regime_map,
)
from foamlib import FoamFile

from cohesivefoam import (
    analysis,
    outputs,
    study,
)


def test_the_regime_map_csv_carries_the_uncertainty(tmp_path: Path) -> None:
    """regime-map.csv, the table users compare, has each deciding average's
    standard error, the window's largest |drift| and its start."""
    result = analysis.CaseResult(regime="bubbling", F_Rtau_lt_1=0.5)
    result.standard_errors = {"F_Rtau_lt_1": 0.031, "Theta_mean": 2e-6}
    result.drifts = {"F_Rtau_lt_1": 0.4, "meanSolidsSpeed": -9.4}
    result.window = {"start": 0.5, "end": 1.2, "nBatches": 22, "batchSize": 32}
    point = study.Point(nbo=48.0, alpha_coh1=0.01, u_ratio=5.0)
    record = study.point_record(point, "done", "", tmp_path / "p", result)
    study.write_reports(tmp_path, [record], {})
    rows = read_csv(tmp_path / "regime-map.csv")
    row = rows[point.name]
    assert row["F_Rtau_lt_1_stdErr"] == "0.031"
    assert row["Theta_mean_stdErr"] == "2e-06"
    assert row["alphaBed_stdErr"] == ""  # not measured: empty, not 0
    assert row["max_abs_drift"] == "9.4"
    assert row["window_start"] == "0.5"


def test_parse_values_lists_and_ranges() -> None:
    assert study.parse_values("48,960,3840") == [48.0, 960.0, 3840.0]
    assert study.parse_values("0:1:3") == [0.0, 0.5, 1.0]
    assert study.parse_values("0.01:10:4:log") == [0.01, 0.1, 1.0, 10.0]
    assert study.parse_values("0, 0.01:0.1:2:log, 0.1") == [0.0, 0.01, 0.1]
    for bad in ("", "a", "1:2", "0:1:3:lin", "0:1:0", "0:1:3:log", "inf"):
        with pytest.raises(study.StudyError):
            study.parse_values(bad)


def test_point_names_are_readable() -> None:
    assert study.Point(960, 0.05, 5).name == "NBo960_aCoh0.05_u5"
    assert study.Point(4.8, 0.003, 2).name == "NBo4.8_aCoh0.003_u2"
    assert study.Point(0, 0, 5).name == "NBo0_aCoh0_u5"
    points = study.make_points([48, 960], [0.01, 0.05], [5])
    assert len({p.name for p in points}) == 4
    with pytest.raises(study.StudyError):
        study.make_points([-1], [0.01], [5])


def test_set_entries_changes_the_dictionary(tmp_path: Path) -> None:
    path = tmp_path / "cohesionParameters"
    path.write_text((TEMPLATE / "constant/cohesionParameters").read_text())
    study.set_entries(path, {"N_Bo": 3840.0, "alphaCoh1": 0.01, "UbyUmf": 2.0})
    back = FoamFile(path)
    assert (back["N_Bo"], back["alphaCoh1"], back["UbyUmf"]) == (3840, 0.01, 2)
    assert "cohesive parameters" in path.read_text()  # comments kept


def test_a_typo_in_a_parameter_name_is_an_error(tmp_path: Path) -> None:
    path = tmp_path / "cohesionParameters"
    path.write_text((TEMPLATE / "constant/cohesionParameters").read_text())
    before = path.read_text()
    with pytest.raises(study.MissingEntryError, match="'N_BO'.*N_Bo"):
        study.set_entries(path, {"alphaCoh1": 0.1, "N_BO": 48.0})
    assert path.read_text() == before  # nothing written, nothing added
    assert "N_BO" not in FoamFile(path)


def test_clone_point_sets_the_entries_and_end_time(tmp_path: Path) -> None:
    point = study.Point(48, 0.3, 2)
    dst = tmp_path / point.name
    study.clone_point(TEMPLATE, dst, point, end=0.5)
    params = FoamFile(dst / study.PARAMETERS_FILE)
    assert (params["N_Bo"], params["alphaCoh1"], params["UbyUmf"]) == (48, 0.3, 2)
    control = FoamFile(dst / "system/controlDict")
    assert (control["endTime"], control["startFrom"]) == (0.5, "startTime")
    # the template itself is untouched
    assert FoamFile(TEMPLATE / study.PARAMETERS_FILE)["N_Bo"] == 960


def test_template_without_parameters_is_a_clear_error(tmp_path: Path) -> None:
    bad = tmp_path / "bad"
    (bad / "system").mkdir(parents=True)
    (bad / "system/controlDict").write_text("application x;\nendTime 1;\n")
    with pytest.raises(study.StudyError, match="cohesionParameters"):
        study.check_template(bad)
    (bad / "constant").mkdir()
    (bad / "constant/cohesionParameters").write_text("N_Bo 1;\nalphaCoh1 0.1;\n")
    with pytest.raises(study.MissingEntryError, match="UbyUmf"):
        study.check_template(bad)


def test_clone_links_the_tutorial_siblings_and_runs_allclean(tmp_path: Path) -> None:
    tutorials = tmp_path / "tutorials"
    template = tutorials / "bed"
    shutil.copytree(TEMPLATE, template)
    (tutorials / "common").mkdir()
    (tutorials / "common/RunFunctions").write_text("shared=1\n")
    (template / "Allclean").write_text(
        '#!/bin/bash\ncd "${0%/*}" || exit 1\n. ../common/RunFunctions\n'
        'rm -rf stale; echo "$CLEAN_MARK $shared" > cleaned\n'
    )
    (template / "Allclean").chmod(0o755)
    (template / "stale").mkdir()
    dst = tmp_path / "study" / "NBo48_aCoh0.01_u5"
    env = dict(os.environ, CLEAN_MARK="env-passed")
    study.clone_point(template, dst, study.Point(48, 0.01, 5), 0.5, env=env)
    assert (tmp_path / "study/common").resolve() == (tutorials / "common").resolve()
    assert (dst / "cleaned").read_text() == "env-passed 1\n"
    assert not (dst / "stale").exists() and (template / "stale").exists()
    # a failing Allclean is an error with its output
    (template / "Allclean").write_text("#!/bin/bash\necho broken >&2\nexit 3\n")
    with pytest.raises(study.StudyError, match=r"exited 3:\nbroken"):
        study.clone_point(template, dst, study.Point(48, 0.01, 5), 0.5, env=env)


@pytest.mark.skipif(
    not (study.DEFAULT_TEMPLATE / study.PARAMETERS_FILE).is_file(),
    reason="the liBed2D tutorial has no constant/cohesionParameters yet",
)
def test_default_template_has_the_parameters(tmp_path: Path) -> None:
    study.check_template(study.DEFAULT_TEMPLATE)
    copy = tmp_path / "cohesionParameters"
    shutil.copy(study.DEFAULT_TEMPLATE / study.PARAMETERS_FILE, copy)
    study.set_entries(copy, study.Point(3840, 0.3, 2).entries())
    back = FoamFile(copy)
    assert (back["N_Bo"], back["alphaCoh1"], back["UbyUmf"]) == (3840, 0.3, 2)


def test_parameters_file_outside_the_template_is_never_written(
    tmp_path: Path,
) -> None:
    outside = tmp_path / "mine/cohesionParameters"
    outside.parent.mkdir()
    shutil.copy(TEMPLATE / study.PARAMETERS_FILE, outside)
    before = outside.read_bytes()
    # an absolute --parameters-file outside the template: refused up front
    proc = regime_map(tmp_path, "--parameters-file", str(outside), nbo="48,3840")
    one_line_error(proc, "--parameters-file", str(outside), "not inside the template")
    assert outside.read_bytes() == before
    assert not (tmp_path / "regimeMap").exists()
    # a template whose parameters file links outside: each point gets a copy
    template = tmp_path / "linked"
    shutil.copytree(TEMPLATE, template)
    (template / study.PARAMETERS_FILE).unlink()
    (template / study.PARAMETERS_FILE).symlink_to(outside)
    proc = regime_map(tmp_path, "--end-time", "0.25", nbo="48,3840", template=template)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert outside.read_bytes() == before  # never written back
    for nbo in (48, 3840):
        case = tmp_path / f"regimeMap/NBo{nbo}_aCoh0.01_u5"
        params = case / study.PARAMETERS_FILE
        assert not params.is_symlink()
        assert FoamFile(params)["N_Bo"] == nbo
        # the label matches what ran
        assert f"N_Bo {nbo} " in (case / "log.fakeCohesiveFoam").read_text()


def test_point_names_are_exact_and_collisions_refused(tmp_path: Path) -> None:
    points = study.make_points([960, 960.0001], [0.05], [5])
    assert [p.name for p in points] == [
        "NBo960_aCoh0.05_u5",
        "NBo960.0001_aCoh0.05_u5",
    ]
    with pytest.raises(study.StudyError, match="would share the name"):
        study.make_points([0.1 + 0.2, 0.3], [0.05], [5])
    proc = regime_map(tmp_path, "--end-time", "0.25", nbo="960,960.0001")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    rows = read_csv(tmp_path / "regimeMap/regime-map.csv")
    assert sorted(rows) == ["NBo960.0001_aCoh0.01_u5", "NBo960_aCoh0.01_u5"]
    assert {r["N_Bo"] for r in rows.values()} == {"960", "960.0001"}
    case = tmp_path / "regimeMap/NBo960.0001_aCoh0.01_u5"
    assert FoamFile(case / study.PARAMETERS_FILE)["N_Bo"] == 960.0001


def test_incomplete_times_of_a_decomposed_case(tmp_path: Path) -> None:
    case = tmp_path / "c"
    shutil.copytree(TEMPLATE, case)
    for k in (0, 1):
        for t in ("0.25", "0.5"):
            d = case / f"processor{k}/{t}"
            (d / "uniform").mkdir(parents=True)
            (d / "alpha.particles").write_text("x")
            (d / "U").write_text("x")
            (d / "uniform/time").write_text("x")
    (case / "processor1/0.5/U").unlink()  # cut on one rank
    assert study.incomplete_times(case) == [
        ("0.5", "processor1: 1 files fewer than the previous time (missing U)")
    ]
    moved = study.set_aside_incomplete_times(case)
    assert len(moved) == 1 and "incomplete time 0.5" in moved[0]
    for k in (0, 1):
        assert outputs.time_directories(case / f"processor{k}") == [0.25]
        assert (case / f"incomplete-times/processor{k}/0.5/alpha.particles").is_file()
    assert study.incomplete_times(case) == []


def test_end_time_before_the_averaging_start_is_refused(tmp_path: Path) -> None:
    template = tmp_path / "tpl"
    shutil.copytree(TEMPLATE, template)
    (template / "system/cohesiveStatistics").write_text(
        "averageStart 0.5;\nfluidizationRegime\n{\n    timeStart $averageStart;\n}\n"
    )
    assert study.averaging_start(template) == 0.5
    assert study.averaging_start(study.DEFAULT_TEMPLATE) == 0.2
    proc = regime_map(tmp_path, "--end-time", "0.5", template=template)
    one_line_error(proc, "--end-time 0.5", "averaging start 0.5")
    assert not (tmp_path / "regimeMap").exists()


def test_study_dir_inside_the_template_or_with_spaces_is_refused(
    tmp_path: Path,
) -> None:
    template = tmp_path / "tpl"
    shutil.copytree(TEMPLATE, template)
    proc = regime_map(tmp_path, template=template, study_dir="tpl/study")
    one_line_error(proc, "inside the template")
    assert not (template / "study").exists()
    proc = regime_map(tmp_path, template=template, study_dir="my study")
    one_line_error(proc, "my study", "' '")
    assert not (tmp_path / "my study").exists()


def test_manifest_writes_are_o1_per_point(tmp_path: Path) -> None:
    m = study.Manifest(tmp_path, {"template": "t"})
    m.save()
    inode = (tmp_path / study.MANIFEST).stat().st_ino
    sizes = []
    for k in range(2000):
        m.update(f"p{k}", status="pending", message="")
        sizes.append((tmp_path / study.JOURNAL).stat().st_size)
    m.close()
    # study.json is not rewritten; each change adds one short journal line
    assert (tmp_path / study.MANIFEST).stat().st_ino == inode
    steps = np.diff(sizes)
    assert steps.max() < 120 and steps.max() - steps.min() <= 4
    back = study.load_manifest(tmp_path)["points"]
    assert len(back) == 2000 and back["p1999"]["status"] == "pending"
    # a line cut by a crash is skipped, the rest kept
    with (tmp_path / study.JOURNAL).open("a") as f:
        f.write('{"name": "p0", "fields": {"status": "do')
    assert study.load_manifest(tmp_path)["points"]["p0"]["status"] == "pending"
    m.save()  # compaction: everything in study.json, no journal
    assert not (tmp_path / study.JOURNAL).exists()
    assert len(json.loads((tmp_path / study.MANIFEST).read_text())["points"]) == 2000


def test_result_files_respect_the_umask(tmp_path: Path) -> None:
    env_umask = os.umask(0o022)
    try:
        proc = regime_map(tmp_path, "--end-time", "0.25")
    finally:
        os.umask(env_umask)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    study_dir = tmp_path / "regimeMap"
    for path in (
        study_dir / "regime-map.csv",
        study_dir / "regime-map.json",
        study_dir / "study.json",
        study_dir / "NBo48_aCoh0.01_u5" / study.DONE_MARKER,
    ):
        assert path.stat().st_mode & 0o777 == 0o644, path


def test_template_siblings_linked_by_two_points_at_once(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Points are prepared in threads: when another point links ../common
    between this one's check and its link, that is not a failure (it was,
    in a study of this session: "File exists" at setup); a link to another
    directory still is."""
    tutorials = tmp_path / "tutorials"
    template = tutorials / "bed"
    (tutorials / "common").mkdir(parents=True)
    template.mkdir()
    (template / "Allrun").write_text(". ../common/RunFunctions\n")
    study_dir = tmp_path / "regimeMap"
    original = Path.symlink_to

    def other_point_first(self: Path, target: str | Path, **kw: bool) -> None:
        original(self, target, **kw)  # the other thread's link
        original(self, target, **kw)  # this thread's: FileExistsError

    monkeypatch.setattr(Path, "symlink_to", other_point_first)
    assert study.link_template_siblings(template, study_dir) == []
    monkeypatch.undo()
    assert (study_dir / "common").resolve() == (tutorials / "common").resolve()

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (study_dir / "common").unlink()

    def stranger_first(self: Path, target: str | Path, **kw: bool) -> None:
        original(self, elsewhere, **kw)
        original(self, target, **kw)

    monkeypatch.setattr(Path, "symlink_to", stranger_first)
    with pytest.raises(FileExistsError):
        study.link_template_siblings(template, study_dir)
