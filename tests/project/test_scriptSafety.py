"""The shell scripts never lose user data and refuse bad options early
(issue 14, items 1, 2 (script options), 6 and 7).

Every test runs the scripts of a throw-away copy of the checkout (the
scripts, etc/ and the tutorials; the build, the venv and python/ linked in),
so that a script that deletes the wrong thing can only harm the copy.  The
user's files are trees of small files next to and inside the directories a
script works on; after the script they are compared file by file.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFieldFile

from conftest import TOP

MARKER = ".cohesiveFoam-created"
RESOLUTIONS = ("coarse", "fine", "umf", "preview")


# ---------------------------------------------------------------------------
# A copy of the checkout and the user's files


@pytest.fixture()
def checkout(tmp_path: Path) -> Path:
    """The scripts, etc/ and tutorials/ of the checkout, copied; the build
    products, the venv and the Python package linked (read only by the
    scripts under test)."""
    top = tmp_path / "cohesiveFoam"
    top.mkdir()
    for script in ("Allrun", "Allclean", "Allwmake", "Alltest"):
        shutil.copy2(TOP / script, top / script)
    shutil.copytree(TOP / "etc", top / "etc")
    shutil.copytree(
        TOP / "tutorials",
        top / "tutorials",
        ignore=shutil.ignore_patterns("log.*", "processor*", "postProcessing"),
    )
    for name in (".venv", "python"):
        (top / name).symlink_to(TOP / name, target_is_directory=True)
    # the build as Allwmake leaves it (marked), its contents linked: removing
    # the copy's platforms/ removes the link, not the build
    mark(top / "platforms")
    (top / "platforms" / "linux64Gcc").symlink_to(
        TOP / "platforms" / "linux64Gcc", target_is_directory=True
    )
    return top


def bashrc_env(top: Path) -> dict[str, str]:
    out = subprocess.run(
        ["bash", "-c", 'source "$1/etc/bashrc" && env -0', "bash", str(top)],
        check=True,
        capture_output=True,
    ).stdout.decode()
    return dict(item.split("=", 1) for item in out.split("\0") if "=" in item)


def run(
    argv: Sequence[str | os.PathLike[str]],
    cwd: Path,
    env: dict[str, str] | None = None,
    timeout: float = 300,
) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(a) for a in argv],
        cwd=cwd,
        env={**(env if env is not None else os.environ), "PWD": str(cwd)},
        capture_output=True,
        text=True,
        timeout=timeout,
        stdin=subprocess.DEVNULL,
    )


def user_files(directory: Path) -> Path:
    """A small tree of the user's own files in directory."""
    (directory / "results").mkdir(parents=True, exist_ok=True)
    (directory / "notes.txt").write_text("mine\n")
    (directory / "results" / "table.dat").write_text("1 2 3\n")
    return directory


def tree(directory: Path) -> dict[str, str]:
    """Every file below directory with its content (links by target)."""
    found = {}
    for p in sorted(directory.rglob("*")):
        key = os.fspath(p.relative_to(directory))
        if p.is_symlink():
            found[key] = "-> " + os.readlink(p)
        elif p.is_file():
            found[key] = p.read_text(errors="replace")
        else:
            found[key] = "<dir>"
    return found


def mark(directory: Path) -> Path:
    directory.mkdir(parents=True, exist_ok=True)
    (directory / MARKER).write_text("made by the test as a script would\n")
    return directory


def one_line_error(proc: subprocess.CompletedProcess[str], *words: str) -> None:
    """Exit status non-zero and an error line naming every word."""
    assert proc.returncode != 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert "Traceback" not in proc.stderr
    lines = [line for line in proc.stderr.splitlines() if all(w in line for w in words)]
    assert lines, (words, proc.stderr[-3000:])


# ---------------------------------------------------------------------------
# Main job (top-level Allrun): options validated before anything


def test_bad_resolution_leaves_runDir_untouched(checkout: Path, tmp_path: Path) -> None:
    run_dir = tmp_path / "DIR"
    user_files(run_dir / "common")
    user_files(run_dir / "liBed2D")
    user_files(run_dir)
    before = tree(run_dir)
    proc = run(
        [checkout / "Allrun", "-noBuild", "-runDir", run_dir, "-resolution", "huge"],
        cwd=tmp_path,
    )
    one_line_error(proc, "-resolution", "huge")
    for name in RESOLUTIONS:
        assert name in proc.stderr
    assert tree(run_dir) == before


@pytest.mark.parametrize(
    ("args", "option"),
    [
        (["-endTime", "1e-300", "-averageStart", "0"], "-endTime"),
        (["-endTime", "nan"], "-endTime"),
        (["-endTime", "inf"], "-endTime"),
        (["-endTime", "0x10"], "-endTime"),
        (["-writeInterval", "1e-305"], "-writeInterval"),
        (["-writeInterval", "0"], "-writeInterval"),
        (["-averageStart", "-1"], "-averageStart"),
        (["-NBo", "960; endTime 100"], "-NBo"),
        (["-NBo", "-5"], "-NBo"),
        (["-alphaCoh1", "lots"], "-alphaCoh1"),
        (["-UbyUmf", "0"], "-UbyUmf"),
        (["-np", "two"], "-np"),
        (["-resolution", "coarse;endTime 9"], "-resolution"),
    ],
)
def test_main_job_refuses_bad_numbers_before_anything(
    checkout: Path, tmp_path: Path, args: list[str], option: str
) -> None:
    run_dir = user_files(tmp_path / "DIR")
    mark(run_dir / "liBed2D")  # a previous run: would be replaced
    before = tree(run_dir)
    proc = run([checkout / "Allrun", "-noBuild", "-runDir", run_dir, *args], tmp_path)
    one_line_error(proc, option)
    assert tree(run_dir) == before


def test_unmarked_case_in_runDir_is_not_replaced(
    checkout: Path, tmp_path: Path
) -> None:
    """A DIR/liBed2D or DIR/common the main job did not make stays."""
    run_dir = tmp_path / "DIR"
    user_files(run_dir / "liBed2D")
    before = tree(run_dir)
    proc = run(
        [checkout / "Allrun", "-noBuild", "-noPictures", "-runDir", run_dir]
        + ["-endTime", "0.0001", "-averageStart", "0"],
        cwd=tmp_path,
    )
    one_line_error(proc, str(run_dir / "liBed2D"), MARKER)
    assert tree(run_dir) == before


def test_relative_runDir_is_the_callers(checkout: Path, tmp_path: Path) -> None:
    """-runDir rel is $PWD/rel, not <checkout>/rel."""
    cwd = tmp_path / "work"
    user_files(cwd / "rel" / "liBed2D")  # refused: shows which one is meant
    proc = run(
        [checkout / "Allrun", "-noBuild", "-noPictures", "-runDir", "rel"]
        + ["-endTime", "0.0001", "-averageStart", "0"],
        cwd=cwd,
    )
    one_line_error(proc, str(cwd / "rel" / "liBed2D"))
    assert not (checkout / "rel").exists()


@pytest.mark.parametrize(
    "inside",
    ["tutorials/cohesiveFluidisedBed", "tutorials", ".", "etc", "run/../tutorials"],
)
def test_runDir_inside_the_source_tree_is_refused(
    checkout: Path, tmp_path: Path, inside: str
) -> None:
    before = tree(checkout / "tutorials")
    proc = run(
        [checkout / "Allrun", "-noBuild", "-noPictures", "-runDir", inside]
        + ["-endTime", "0.0001", "-averageStart", "0"],
        cwd=checkout,
    )
    one_line_error(proc, "-runDir")
    assert tree(checkout / "tutorials") == before


def test_failed_step_is_named_on_the_console(checkout: Path, tmp_path: Path) -> None:
    """A step of the tutorial fails: the console names it and its log."""
    dict_ = checkout / "tutorials/cohesiveFluidisedBed/liBed2D/system/blockMeshDict"
    dict_.write_text(dict_.read_text().replace("vertices", "verticez", 1))
    run_dir = tmp_path / "DIR"
    proc = run(
        [checkout / "Allrun", "-noBuild", "-noPictures", "-runDir", run_dir]
        + ["-endTime", "0.0001", "-averageStart", "0"],
        cwd=tmp_path,
    )
    assert proc.returncode != 0
    log = run_dir / "liBed2D" / "log.blockMesh"
    assert log.is_file()
    assert "blockMesh FAILED" in proc.stderr, proc.stderr[-3000:]
    assert str(log) in proc.stderr
    assert "FOAM FATAL" in proc.stderr  # the reason, from the log's tail


# ---------------------------------------------------------------------------
# Top-level Allclean


def test_allclean_keeps_the_users_cases_in_run(checkout: Path) -> None:
    run_dir = checkout / "run"
    mark(run_dir / "liBed2D")
    mark(run_dir / "common")
    user_files(run_dir / "myCase")
    user_files(run_dir / "liBed2DmyCopy")
    kept = {k: v for k, v in tree(run_dir).items() if k.startswith("myCase")}
    proc = run([checkout / "Allclean"], cwd=checkout)
    assert proc.returncode == 0, proc.stderr
    assert not (run_dir / "liBed2D").exists()
    assert not (run_dir / "common").exists()
    assert {k: v for k, v in tree(run_dir).items() if k.startswith("myCase")} == kept
    assert (run_dir / "liBed2DmyCopy" / "notes.txt").is_file()


def test_allclean_removes_an_empty_marked_run_dir(checkout: Path) -> None:
    mark(mark(checkout / "run") / "liBed2D")
    proc = run([checkout / "Allclean"], cwd=checkout)
    assert proc.returncode == 0, proc.stderr
    assert not (checkout / "run").exists()


def test_allclean_through_a_symlink_works_on_the_checkout(
    checkout: Path, tmp_path: Path
) -> None:
    elsewhere = tmp_path / "elsewhere"
    for name in ("run", "platforms", "tests/output", ".venv"):
        user_files(elsewhere / name)
    (elsewhere / "Allclean").symlink_to(checkout / "Allclean")
    mark(checkout / "run" / "liBed2D")
    before = tree(elsewhere)
    proc = run([elsewhere / "Allclean"], cwd=elsewhere)
    assert proc.returncode == 0, proc.stderr
    assert tree(elsewhere) == before
    assert not (checkout / "run" / "liBed2D").exists()  # the real one cleaned


def test_allclean_outside_a_checkout_stops(tmp_path: Path) -> None:
    """A copy of Allclean alone finds no etc/bashrc: it stops, deleting
    nothing."""
    alone = tmp_path / "alone"
    for name in ("run", "platforms", "tests/output"):
        user_files(alone / name)
    shutil.copy2(TOP / "Allclean", alone / "Allclean")
    before = tree(alone)
    proc = run([alone / "Allclean"], cwd=alone)
    assert proc.returncode != 0
    assert "etc/bashrc" in proc.stderr
    assert tree(alone) == before


# ---------------------------------------------------------------------------
# Tutorials


def tutorial(checkout: Path, name: str) -> Path:
    return checkout / "tutorials/cohesiveFluidisedBed" / name


def test_umf_velocity_is_not_a_path(checkout: Path) -> None:
    umf = tutorial(checkout, "umf")
    victim = user_files(checkout / "tutorials" / "victim")
    mark(umf / "cases")
    mark(umf / "cases" / "UbyUmf0.25")  # an earlier run, so that ../ resolves
    before = tree(victim)
    proc = run(
        ["./Allrun", "-UbyUmf", "0.25/../../../../victim", "-endTime", "0.0001"],
        cwd=umf,
        env=bashrc_env(checkout),
    )
    one_line_error(proc, "-UbyUmf", "0.25/../../../../victim")
    assert tree(victim) == before


def test_umf_allclean_keeps_unmarked_cases(checkout: Path) -> None:
    umf = tutorial(checkout, "umf")
    mark(umf / "cases")
    mark(umf / "cases" / "UbyUmf0.5")
    user_files(umf / "cases" / "mine")
    proc = run(["./Allclean"], cwd=umf, env=bashrc_env(checkout))
    assert not (umf / "cases" / "UbyUmf0.5").exists()
    assert (umf / "cases" / "mine" / "results" / "table.dat").is_file()
    assert "mine" in proc.stdout + proc.stderr  # says what it kept


def test_gmsh_allclean_keeps_a_system_it_did_not_copy(checkout: Path) -> None:
    case = tutorial(checkout, "liBedGmsh")
    user_files(case / "system")
    user_files(case / "mine")
    before = tree(case)
    proc = run(["./Allclean"], cwd=case, env=bashrc_env(checkout))
    one_line_error(proc, str(case / "system"), MARKER)
    assert tree(case) == before


@pytest.mark.parametrize(
    ("case", "args", "option"),
    [
        ("liBedPseudo2D", ["-np", "0"], "-np"),
        ("liBedPseudo2D", ["-np", "-2"], "-np"),
        ("liBedPseudo2D", ["-np", "1.5"], "-np"),
        ("liBedPseudo2D", ["-np", ""], "-np"),
        ("liBed2D", ["-resolution", "huge"], "-resolution"),
        ("liBed2D", ["-endTime", "1e-300", "-writeInterval", "2e-301"], "-endTime"),
        ("liBed2D", ["-writeInterval", "1e-305"], "-writeInterval"),
        ("liBed2D", ["-NBo", "1; endTime 100"], "-NBo"),
        ("liBed2D", ["-UbyUmf", "fast"], "-UbyUmf"),
        ("liBed2D", ["-averageStart", "2"], "-averageStart"),
        ("liBed2D", ["-specularity", "1.5"], "-specularity"),
        ("liBed2D", ["-specularity", "0.1;"], "-specularity"),
        ("liBed2D", ["-wallAdhesion", "-0.5"], "-wallAdhesion"),
        ("liBed2D", ["-wallAdhesion", "strong"], "-wallAdhesion"),
        ("liBed2D", ["-frontAndBackWalls", "yes"], "-frontAndBackWalls"),
        ("liBedPseudo2D", ["-frontAndBackWalls", "on"], "-frontAndBackWalls"),
        ("liBed2D", ["-drag", "Syamlal"], "-drag"),
        ("liBedPseudo2D", ["-drag", "TomiyamaAnalytic"], "-drag"),
        ("liBedGmsh", ["-alphaCoh1", "1e-3x"], "-alphaCoh1"),
        ("umf", ["-endTime", "0"], "-endTime"),
        ("umf", ["-UbyUmf", "0.5 0.50"], "-UbyUmf"),
        ("umf", ["-drag", "Gidaspow"], "-drag"),
    ],
)
def test_tutorial_refuses_bad_options_before_anything(
    checkout: Path, case: str, args: list[str], option: str
) -> None:
    directory = tutorial(checkout, case)
    before = tree(directory)
    proc = run(["./Allrun", *args], cwd=directory, env=bashrc_env(checkout))
    one_line_error(proc, option)
    if case in ("liBed2D", "liBedPseudo2D"):
        for name in RESOLUTIONS if option == "-resolution" else ():
            assert name in proc.stderr
    assert tree(directory) == before  # no log, no copy, no mesh


def test_tutorial_allrun_through_a_symlink(checkout: Path, tmp_path: Path) -> None:
    """Called through a link, the Allrun works in its real directory (and
    still refuses a bad option there before anything)."""
    link = tmp_path / "Allrun"
    link.symlink_to(tutorial(checkout, "liBed2D") / "Allrun")
    proc = run([link, "-resolution", "huge"], cwd=tmp_path, env=bashrc_env(checkout))
    one_line_error(proc, "-resolution")
    assert "RunFunctions" not in proc.stderr  # found ../common


def test_end_time_is_a_write_time() -> None:
    """The write interval the tutorials use: the end time is always one of
    the write times (the solver writes only at write times)."""
    functions = TOP / "tutorials/cohesiveFluidisedBed/common/RunFunctions"
    cases = [
        ("0.01", "0.1", 0.01),
        ("0.01", "0.002", 0.002),
        ("1", "0.1", 0.1),
        ("0.35", "0.1", 0.0875),
        ("0.001", "0.001", 0.001),
        ("0.3", "1", 0.3),
    ]
    for end, interval, expected in cases:
        out = subprocess.run(
            ["sh", "-c", '. "$1"; endTimeWriteInterval "$2" "$3"', "sh"]
            + [str(functions), end, interval],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
        assert float(out) == pytest.approx(expected, rel=1e-12), (end, interval)
        n = float(end) / float(out)
        assert abs(n - round(n)) < 1e-9


def test_resolutions_are_those_of_meshParameters(checkout: Path) -> None:
    """The scripts' list of resolutions (read without OpenFOAM, before
    setup) is the one foamDictionary reads."""
    mesh = tutorial(checkout, "liBed2D") / "system/meshParameters"
    env = bashrc_env(checkout)
    functions = tutorial(checkout, "common") / "RunFunctions"
    ours = run(
        ["sh", "-c", '. "$1"; meshResolutions "$2"', "sh", functions, mesh],
        cwd=checkout,
        env=env,
    )
    assert ours.returncode == 0, ours.stderr
    theirs = run(
        ["foamDictionary", "-case", mesh.parent.parent, "-entry", "resolutions"]
        + ["-keywords", mesh],
        checkout,
        env,
    )
    assert theirs.returncode == 0, theirs.stderr
    assert ours.stdout.split() == theirs.stdout.split(), theirs.stdout
    assert sorted(ours.stdout.split()) == sorted(RESOLUTIONS)


def test_np_zero_never_reaches_decomposePar(checkout: Path) -> None:
    case = tutorial(checkout, "liBedPseudo2D")
    proc = run(["./Allrun", "-np", "0"], cwd=case, env=bashrc_env(checkout))
    one_line_error(proc, "-np", "0")
    assert "integer" in proc.stderr
    assert not (case / "log.decomposePar").exists()
    assert not (case / "log.blockMesh").exists()


def test_tutorial_allclean_keeps_the_users_files(checkout: Path) -> None:
    """After a tutorial's Allrun made its copies, its Allclean removes them
    and nothing of the user's next to or inside the case."""
    env = bashrc_env(checkout)
    case = tutorial(checkout, "liBedPseudo2D")
    user_files(case / "mine")
    (case / "system" / "myNotes").write_text("kept\n")
    # the copies the Allrun makes, without meshing or solving
    copy = run(
        ["sh", "-c", '. "$1"; copyReferenceCase 0.orig $sharedConstant', "sh"]
        + [str(tutorial(checkout, "common") / "RunFunctions")],
        cwd=case,
        env=env,
    )
    assert copy.returncode == 0, copy.stderr
    assert (case / "0" / MARKER).is_file() and (case / "constant" / MARKER).is_file()
    mine = tree(case / "mine")
    proc = run(["./Allclean"], cwd=case, env=env)
    assert proc.returncode == 0, proc.stderr
    assert not (case / "0").exists() and not (case / "constant").exists()
    assert tree(case / "mine") == mine
    assert (case / "system" / "myNotes").read_text() == "kept\n"


@pytest.mark.slow
@pytest.mark.parallel
def test_short_parallel_run_writes_its_end_time(checkout: Path) -> None:
    """Issue 14 item 6: 0.01 s on 2 ranks with the default write interval
    (0.1 s) used to write no time and fail in reconstructPar."""
    case = tutorial(checkout, "liBedPseudo2D")
    proc = run(
        ["./Allrun", "-np", "2", "-resolution", "coarse", "-endTime", "0.01"],
        cwd=case,
        env=bashrc_env(checkout),
        timeout=3600,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert (case / "0.01" / "alpha.particles").is_file()
    log = (case / "log.reconstructPar").read_text()
    assert re.search(r"^Time = 0\.01$", log, re.MULTILINE), log[-2000:]


@pytest.mark.parallel
def test_liBed2D_runs_decomposed_like_serially(checkout: Path, tmp_path: Path) -> None:
    """liBed2D/Allrun -np 2 (what the study tool's ranks per point run):
    decomposePar, mpirun, reconstructPar of the end time, and the fields of
    the serial run to the tutorial's solver tolerances (p_rgh relTol 0.01:
    measured 2.8e-5 in alpha, 2.5e-5 with the energy equations; exact
    agreement with tight tolerances is test_solver's)."""
    case = tutorial(checkout, "liBed2D")
    serial = tmp_path / "serial"
    shutil.copytree(case, serial, symlinks=True)
    shutil.copytree(case.parent / "common", tmp_path / "common", symlinks=True)
    for directory in (case, serial):  # the fields as computed, not rounded
        control = directory / "system/controlDict"
        control.write_text(
            re.sub(
                r"(?m)^writePrecision\s+\d+;", "writePrecision 17;", control.read_text()
            )
        )
    env = bashrc_env(checkout)
    args = ["-resolution", "preview", "-endTime", "0.002"]
    proc = run(["./Allrun", "-np", "2", *args], cwd=case, env=env, timeout=1800)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "(2 processes)" in proc.stdout
    assert (case / "processor1" / "0.002" / "alpha.particles").is_file()
    assert "numberOfSubdomains 2;" in (case / "system/runOptions").read_text()
    proc = run(["./Allrun", *args], cwd=serial, env=env, timeout=1800)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert not list(serial.glob("processor*"))  # -np defaults to 1 here

    def values(directory: Path, name: str) -> np.ndarray:
        internal = FoamFieldFile(directory / "0.002" / name).internal_field
        return np.asarray(internal, dtype=float)

    # the particle momentum alpha U (U.particles alone is, where there are
    # no particles, the velocity of an absent phase)
    compared = {
        name: (values(case, name), values(serial, name))
        for name in ("alpha.particles", "p_rgh")
    }
    compared["alpha U.particles"] = tuple(  # type: ignore[assignment]
        values(d, "alpha.particles")[:, None] * values(d, "U.particles")
        for d in (case, serial)
    )
    for name, (par, ser) in compared.items():
        scale = max(float(np.abs(ser).max()), 1e-30)
        assert float(np.abs(par - ser).max()) / scale < 1e-3, name


@pytest.mark.parametrize("args", [["--chek"], ["--check", "extra"], ["-check"]])
def test_setup_refuses_unknown_options(args: list[str]) -> None:
    """A mistyped --check used to run the whole setup (apt-get, builds)."""
    proc = run([TOP / "etc/setup", *args], cwd=TOP, timeout=60)
    one_line_error(proc, "unknown option", args[0])
    assert "installing" not in proc.stdout


def fake_solver(directory: Path) -> None:
    """An environment whose cohesiveTwoPhaseEulerFoam writes the end time
    of the case's controlDict and exits: the scripts' steps around the
    solver without its cost."""
    directory.mkdir(parents=True, exist_ok=True)
    solver = directory / "cohesiveTwoPhaseEulerFoam"
    solver.write_text(
        "#!/bin/sh\n"
        'echo "$0 $*"\n'
        '[ "${1:-}" = -parallel ] && { echo parallel; exit 3; }\n'
        "t=$(foamDictionary -entry endTime -value system/controlDict) || exit 1\n"
        'mkdir -p "$t" && cp 0/alpha.particles "$t"/ && echo End\n'
    )
    solver.chmod(0o755)


def test_np_one_runs_serially(checkout: Path, tmp_path: Path) -> None:
    """-np 1: no decomposePar, no mpirun; the end time is written."""
    case = tutorial(checkout, "liBedPseudo2D")
    env = bashrc_env(checkout)
    fake_solver(tmp_path / "bin")
    env["PATH"] = f"{tmp_path / 'bin'}:{env['PATH']}"
    proc = run(
        ["./Allrun", "-np", "1", "-endTime", "0.002", "-resolution", "umf"],
        cwd=case,
        env=env,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert not (case / "log.decomposePar").exists()
    assert not list(case.glob("processor*"))
    assert "parallel" not in (case / "log.cohesiveTwoPhaseEulerFoam").read_text()
    assert (case / "0.002" / "alpha.particles").is_file()
    # -endTime alone: at most a fifth of it between writes, and it divides
    options = (case / "system/runOptions").read_text()
    assert "writeInterval 0.0004;" in options, options


def test_allwmake_marks_platforms(checkout: Path) -> None:
    """The build directory carries the marker Allclean needs (the copy has
    no sources: Allwmake checks the setup and builds nothing)."""
    (checkout / "platforms" / MARKER).unlink()
    proc = run([checkout / "Allwmake"], cwd=checkout, env=bashrc_env(checkout))
    assert proc.returncode == 0, proc.stderr
    assert (checkout / "platforms" / MARKER).is_file()


@pytest.mark.parametrize("args", [["-x"], ["-all", "-x"], ["all"]])
def test_allclean_refuses_unknown_options(checkout: Path, args: list[str]) -> None:
    mark(checkout / "run" / "liBed2D")
    proc = run([checkout / "Allclean", *args], cwd=checkout)
    one_line_error(proc, "unknown option")
    assert (checkout / "run" / "liBed2D").is_dir()


def test_bad_subdomain_count_never_reaches_decomposePar(
    checkout: Path, tmp_path: Path
) -> None:
    """numberOfSubdomains 0 set after the run options (by hand): the count
    decomposePar would read is checked first (decomposePar crashes on it)."""
    case = tutorial(checkout, "liBedPseudo2D")
    decompose = case / "system/decomposeParDict"
    decompose.write_text(decompose.read_text() + "\nnumberOfSubdomains 0;\n")
    env = bashrc_env(checkout)
    fake_solver(tmp_path / "bin")
    env["PATH"] = f"{tmp_path / 'bin'}:{env['PATH']}"
    proc = run(
        ["./Allrun", "-np", "2", "-endTime", "0.002", "-resolution", "umf"],
        cwd=case,
        env=env,
    )
    one_line_error(proc, "numberOfSubdomains", "'0'", str(decompose))
    assert not (case / "log.decomposePar").exists()
