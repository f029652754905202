"""etc/setup --platform openfoam-12: the optional OpenFOAM-12 platform.

The stage logic, the source check and the clean-environment guard are tested
without the built platform (fake caches and fake installations); what needs
the built platform is skipped with one line saying how to build it.
"""

from __future__ import annotations

import fcntl
import os
import re
import subprocess
import tarfile
from pathlib import Path

import pytest

from conftest import FOAM_ENV, TOP

SCRIPT = TOP / "etc/setup-openfoam-12"
STAGES = [
    "packages",
    "unpack",
    "tools",
    "OpenFOAM",
    "finiteVolume",
    "thermophysics",
    "transport",
    "fvSupport",
    "multiphaseEuler",
    "meshUtilities",
    "parallel",
    "verify",
]
BUILD_STAGES = STAGES[1:-1]


def recorded_sha256() -> str:
    match = re.search(r"^sourceSha256=([0-9a-f]{64})$", SCRIPT.read_text(), re.M)
    assert match, "etc/setup-openfoam-12 records no sourceSha256"
    return match.group(1)


def setup(
    *args: str, env: dict[str, str] | None = None, base: dict[str, str] | None = None
) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(TOP / "etc/setup"), "--platform", "openfoam-12", *args],
        env={**(os.environ if base is None else base), **(env or {})},
        capture_output=True,
        text=True,
        timeout=300,
    )


def stage_states(stdout: str) -> dict[str, str]:
    states = {}
    for line in stdout.splitlines():
        m = re.match(
            r"cohesiveFoam setup \[openfoam-12\]: stage +(\d+)/(\d+) (\S+) +(.*)$",
            line,
        )
        assert m, f"unexpected --check line: {line!r}"
        assert int(m.group(2)) == len(STAGES)
        states[m.group(3)] = m.group(4)
    return states


def one_line(stderr: str) -> str:
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr
    return lines[0]


def fake_installation(root: Path, bashrc_extra: str = "") -> Path:
    """An OpenFOAM-12 folder whose etc/bashrc sets what the real one sets
    for the guard (version, project dir, lib dir), and nothing else."""
    tree = root / "OpenFOAM-12"
    (tree / "etc").mkdir(parents=True)
    (tree / "etc/bashrc").write_text(
        "export WM_PROJECT_VERSION=12\n"
        'export WM_PROJECT_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." '
        '&& pwd -P)"\n'
        'export FOAM_LIBBIN="$WM_PROJECT_DIR/platforms/lib"\n'
        f'export FAKE_SETTINGS="$*"\n{bashrc_extra}'
    )
    return tree


def test_check_on_empty_cache_reports_every_stage_missing(tmp_path: Path) -> None:
    cache = tmp_path / "cache"
    proc = setup("--check", env={"COHESIVEFOAM_CACHE": str(cache)})
    assert proc.returncode == 1, proc.stderr
    states = stage_states(proc.stdout)
    assert list(states) == STAGES
    for stage in BUILD_STAGES + ["verify"]:
        assert states[stage] == "missing", (stage, states[stage])
    assert not cache.exists(), "--check created files"


def test_check_trusts_only_stamps_of_this_source(tmp_path: Path) -> None:
    """A stage is done only with a stamp holding the recorded sha256 and the
    tree in place; a stamp of another source does not count."""
    root = tmp_path / "openfoam-12"
    (root / "OpenFOAM-12").mkdir(parents=True)
    (root / "stamps").mkdir()
    for stage in ("unpack", "tools"):
        (root / "stamps" / stage).write_text(recorded_sha256() + "\n")
    (root / "stamps/OpenFOAM").write_text("0" * 64 + "\n")
    proc = setup("--check", env={"COHESIVEFOAM_CACHE": str(tmp_path)})
    assert proc.returncode == 1
    states = stage_states(proc.stdout)
    assert states["unpack"].startswith("done")
    assert states["tools"].startswith("done")
    assert states["OpenFOAM"] == "missing"
    # without the tree no stamp counts
    (root / "OpenFOAM-12").rmdir()
    states = stage_states(
        setup("--check", env={"COHESIVEFOAM_CACHE": str(tmp_path)}).stdout
    )
    assert states["unpack"] == "missing"


def test_bad_checksum_fails_before_unpacking(tmp_path: Path) -> None:
    src = tmp_path / "src"
    fake_installation(src)
    tarball = tmp_path / "openfoam-12-0b487fc.tar.xz"
    with tarfile.open(tarball, "w:xz") as tar:
        tar.add(src / "OpenFOAM-12", arcname="OpenFOAM-12")
    cache = tmp_path / "cache"
    proc = setup("--source", str(tarball), env={"COHESIVEFOAM_CACHE": str(cache)})
    assert proc.returncode != 0
    line = one_line(proc.stderr)
    assert line.startswith("cohesiveFoam setup [openfoam-12]: FAILED [unpack]: ")
    assert f"not the recorded {recorded_sha256()}" in line
    assert "commit 0b487fc" in line, "says where to get the source"
    assert not cache.exists(), "touched the cache before validating the source"


def test_missing_source_names_where_to_get_it(tmp_path: Path) -> None:
    proc = setup(
        env={
            "COHESIVEFOAM_CACHE": str(tmp_path / "cache"),
            "COHESIVEFOAM_OF12_SOURCE": str(tmp_path / "nowhere.tar.xz"),
        }
    )
    assert proc.returncode != 0
    line = one_line(proc.stderr)
    assert "FAILED [unpack]: --source" in line and "no such file" in line
    assert "--source or COHESIVEFOAM_OF12_SOURCE" in line
    assert not (tmp_path / "cache").exists()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--bogus"], "unknown option '--bogus'"),
        (["-j", "0"], "-j '0': expected a whole number >= 1"),
        (["-j", "two"], "-j 'two': expected a whole number >= 1"),
        (["--source"], "--source needs a tarball path"),
        (["--exec"], "--exec needs a command"),
    ],
)
def test_bad_option_is_one_line(tmp_path: Path, args: list[str], message: str) -> None:
    proc = setup(*args, env={"COHESIVEFOAM_CACHE": str(tmp_path / "cache")})
    assert proc.returncode != 0
    assert message in one_line(proc.stderr)
    assert not (tmp_path / "cache").exists()


def test_unknown_platform_is_one_line() -> None:
    proc = subprocess.run(
        [str(TOP / "etc/setup"), "--platform", "openfoam-13", "--check"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode != 0
    assert "--platform 'openfoam-13': valid are v1912" in one_line(proc.stderr)


def test_installation_must_be_an_openfoam12_folder(tmp_path: Path) -> None:
    tree = fake_installation(tmp_path)
    renamed = tree.rename(tmp_path / "OpenFOAM-dev")
    proc = setup("--installation", str(renamed), "--check")
    assert proc.returncode != 0
    assert "must be named OpenFOAM-12" in one_line(proc.stderr)
    proc = setup("--installation", str(tmp_path / "none"), "--check")
    assert "no etc/bashrc there" in one_line(proc.stderr)


def test_exec_without_platform_says_how_to_build(tmp_path: Path) -> None:
    proc = setup("--exec", "true", env={"COHESIVEFOAM_CACHE": str(tmp_path)})
    assert proc.returncode != 0
    line = one_line(proc.stderr)
    assert (
        "OpenFOAM-12 platform not built: run etc/setup --platform openfoam-12" in line
    )


def test_clean_environment_from_a_v1912_shell(tmp_path: Path) -> None:
    """From a shell with the project's v1912 etc/bashrc sourced, the
    OpenFOAM-12 steps see none of it: env -i plus OpenFOAM-12's bashrc with
    the platform's settings."""
    assert FOAM_ENV.get("WM_PROJECT_VERSION") == "v1912"
    tree = fake_installation(tmp_path)
    proc = setup("--installation", str(tree), "--exec", "env", base=FOAM_ENV)
    assert proc.returncode == 0, proc.stderr
    env = dict(line.split("=", 1) for line in proc.stdout.splitlines() if "=" in line)
    assert env["WM_PROJECT_VERSION"] == "12"
    assert env["PATH"] == "/usr/bin:/bin"
    assert env["FAKE_SETTINGS"] == (
        "WM_MPLIB=SYSTEMOPENMPI SCOTCH_TYPE=system ZOLTAN_TYPE=none METIS_TYPE=none"
    )
    leaked = sorted(
        k for k in env if k.startswith(("COHESIVEFOAM_", "FOAM_USER", "LD_LIBRARY"))
    )
    assert leaked == [], leaked


@pytest.mark.parametrize(
    ("extra", "reason"),
    [
        ("export LD_LIBRARY_PATH=/usr/lib\n", "LD_LIBRARY_PATH holds /usr/lib"),
        (
            "export LD_LIBRARY_PATH=/opt/x:/usr/lib/openmpi-system\n",
            "LD_LIBRARY_PATH holds /usr/lib/openmpi-system",
        ),
        ("export WM_PROJECT_VERSION=v1912\n", 'WM_PROJECT_VERSION is "v1912"'),
        ("export FOAM_LIBBIN=/usr/lib\n", 'FOAM_LIBBIN is "/usr/lib"'),
    ],
)
def test_guard_refuses_an_environment_mixing_v1912(
    tmp_path: Path, extra: str, reason: str
) -> None:
    tree = fake_installation(tmp_path, extra)
    marker = tmp_path / "ran"
    proc = setup("--installation", str(tree), "--exec", "touch", str(marker))
    assert proc.returncode != 0
    line = one_line(proc.stderr)
    assert "FAILED [environment]: not a clean OpenFOAM-12 environment: " in line
    assert reason in line
    assert not marker.exists(), "the command ran despite the guard"


def test_installation_check_builds_nothing(tmp_path: Path) -> None:
    tree = fake_installation(tmp_path / "opt")
    cache = tmp_path / "cache"
    proc = setup(
        "--installation", str(tree), "--check", env={"COHESIVEFOAM_CACHE": str(cache)}
    )
    assert proc.returncode == 1
    states = stage_states(proc.stdout)
    for stage in ["packages", *BUILD_STAGES]:
        assert states[stage].startswith("not needed"), (stage, states[stage])
    assert states["verify"] == "missing"  # the fake has no foamRun
    assert not cache.exists()
    # building with an installation builds and installs nothing, and fails
    # in its last stage when the installation lacks the utilities
    proc = setup("--installation", str(tree), env={"COHESIVEFOAM_CACHE": str(cache)})
    assert proc.returncode != 0
    assert "stage 1/12 packages: not needed" in proc.stdout
    line = one_line(proc.stderr)
    assert "FAILED [verify]: missing products: foamRun" in line
    assert not (tree / "platforms").exists()


def stub_cache(cache: Path) -> Path:
    """A cache whose tree is unpacked (stamped) but whose wmake is a stub:
    it records each call, leaves one object file per directory, fails on the
    directory named in <tree>/fail-on and takes 12 s for the one in
    <tree>/slow-on.  Nothing is compiled."""
    tree = fake_installation(
        cache / "openfoam-12", 'export PATH="$WM_PROJECT_DIR/bin:$PATH"\n'
    )
    (tree / "bin").mkdir()
    wmake = tree / "bin/wmake"
    wmake.write_text(
        "#!/bin/bash\n"
        'dir="${@: -1}"\n'
        'echo "$dir" >> "$WM_PROJECT_DIR/wmake-calls"\n'
        'if [ "$(cat "$WM_PROJECT_DIR/fail-on" 2>/dev/null)" = "$dir" ]\n'
        'then echo "stub: error in $dir"; exit 1; fi\n'
        'if [ "$(cat "$WM_PROJECT_DIR/slow-on" 2>/dev/null)" = "$dir" ]\n'
        "then sleep 12; fi\n"
        'mkdir -p "$WM_PROJECT_DIR/platforms/$dir"\n'
        'touch "$WM_PROJECT_DIR/platforms/$dir/unit.o"\n'
    )
    wmake.chmod(0o755)
    for sub in ("src/Pstream", "src/OSspecific/POSIX"):
        allwmake = tree / sub / "Allwmake"
        allwmake.parent.mkdir(parents=True)
        allwmake.write_text(f"#!/bin/bash\nexec wmake -j 1 {sub}\n")
        allwmake.chmod(0o755)
    stamps = cache / "openfoam-12/stamps"
    stamps.mkdir()
    for stage in ("unpack", "tools"):
        (stamps / stage).write_text(recorded_sha256() + "\n")
    return tree


def times_table(cache: Path) -> dict[str, dict[str, str]]:
    lines = (cache / "openfoam-12/build-times.tsv").read_text().splitlines()
    header = lines[0].split("\t")
    rows = [dict(zip(header, line.split("\t"), strict=True)) for line in lines[1:]]
    return {row["stage"]: row for row in rows}


def test_stages_fail_in_one_line_and_resume(tmp_path: Path) -> None:
    """With a stub wmake: a failing directory stops its stage with one line
    naming the stage and its log; the next run skips the completed stages,
    re-runs the failed one and adds up its time over both runs."""
    cache = tmp_path / "cache"
    env = {"COHESIVEFOAM_CACHE": str(cache)}
    if not stage_states(setup("--check", env=env).stdout)["packages"] == "done":
        pytest.skip("build packages missing: the stage test would install them")
    tree = stub_cache(cache)
    (tree / "fail-on").write_text("src/finiteVolume\n")

    first = setup(env=env)
    assert first.returncode != 0
    log = cache / "openfoam-12/logs/finiteVolume.log"
    assert one_line(first.stderr) == (
        "cohesiveFoam setup [openfoam-12]: FAILED [finiteVolume]: "
        f"src/finiteVolume did not build: see {log}"
    )
    assert "stub: error in src/finiteVolume" in log.read_text()
    assert "stage 4/12 OpenFOAM: [3/3] src/OpenFOAM (elapsed" in first.stdout
    assert re.search(
        r"stage 4/12 OpenFOAM: done in \S+ \(cpu \d+s, 3 units", first.stdout
    )
    assert "stage 2/12 unpack: done earlier" in first.stdout
    assert (cache / "openfoam-12/stamps/OpenFOAM").is_file()
    assert not (cache / "openfoam-12/stamps/finiteVolume").exists()
    assert times_table(cache)["OpenFOAM"]["runs"] == "1"

    (tree / "fail-on").unlink()
    (tree / "wmake-calls").unlink()
    (tree / "slow-on").write_text("src/fvConstraints\n")
    second = setup(env={**env, "COHESIVEFOAM_OF12_PROGRESS": "5"})
    assert "stage 4/12 OpenFOAM: done earlier" in second.stdout
    # a long directory reports its progress while it builds
    assert re.search(
        r"stage 8/12 fvSupport: \[4/11\] src/fvConstraints: 3 units compiled "
        r"in this stage \(elapsed",
        second.stdout,
    ), second.stdout
    calls = (tree / "wmake-calls").read_text().split()
    assert "src/OpenFOAM" not in calls and calls[0] == "src/fileFormats"
    assert calls[-1] == "applications/utilities/parallelProcessing/reconstructPar"
    table = times_table(cache)
    assert table["finiteVolume"]["runs"] == "2"
    # the 7 directories of the stage: 6 in the failed run, 1 in this one
    assert table["finiteVolume"]["units"] == "7"
    assert set(table) == set(BUILD_STAGES[2:])  # unpack, tools: stamped
    # the stub built no foamRun: the last stage says what is missing
    assert second.returncode != 0
    line = one_line(second.stderr)
    # blockMesh is on the PATH (Debian's v1912 in /usr/bin), not in the tree
    assert line.startswith(
        "cohesiveFoam setup [openfoam-12]: FAILED [verify]: missing products: "
        "foamRun blockMesh setFields"
    )
    states = stage_states(setup("--check", env=env).stdout)
    assert all(states[s].startswith("done") for s in BUILD_STAGES), states
    assert states["verify"] == "missing"


def test_a_killed_build_keeps_the_time_it_spent(tmp_path: Path) -> None:
    """A build killed outright (SIGKILL: a session that ends runs no trap)
    in the middle of a stage: the next run counts that run's time and
    units too (its checkpoint), so build-times.tsv says what the stage
    really cost."""
    cache = tmp_path / "cache"
    env = {"COHESIVEFOAM_CACHE": str(cache)}
    if not stage_states(setup("--check", env=env).stdout)["packages"] == "done":
        pytest.skip("build packages missing: the stage test would install them")
    tree = stub_cache(cache)
    (tree / "slow-on").write_text("src/fvConstraints\n")
    proc = subprocess.Popen(
        [str(TOP / "etc/setup"), "--platform", "openfoam-12"],
        env={**os.environ, **env},
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,
    )
    assert proc.stdout is not None
    for line in proc.stdout:
        if "stage 8/12 fvSupport: [4/11] src/fvConstraints" in line:
            break
    else:
        pytest.fail("the build never reached the slow directory")
    os.killpg(proc.pid, 9)
    proc.wait(timeout=30)
    proc.stdout.close()
    (tree / "slow-on").unlink()

    setup(env=env)  # completes the stages (and fails in verify: a stub)
    table = times_table(cache)
    # fvSupport: 3 directories in the killed run, the other 8 in this one
    assert table["fvSupport"]["runs"] == "2", table["fvSupport"]
    assert table["fvSupport"]["units"] == "11", table["fvSupport"]
    assert table["transport"]["runs"] == "1"  # completed before the kill
    assert not list((cache / "openfoam-12/times").glob("*.run.*"))


def test_second_build_at_once_is_refused(tmp_path: Path) -> None:
    cache = tmp_path / "cache"
    env = {"COHESIVEFOAM_CACHE": str(cache)}
    if not stage_states(setup("--check", env=env).stdout)["packages"] == "done":
        pytest.skip("build packages missing: the stage test would install them")
    tree = stub_cache(cache)
    with open(cache / "openfoam-12/build.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        proc = setup(env=env)
        states = stage_states(setup("--check", env=env).stdout)
    assert proc.returncode != 0
    assert "another etc/setup --platform openfoam-12 is building" in one_line(
        proc.stderr
    )
    # --check names the stage being built (the first missing one) and its log
    log = cache / "openfoam-12/logs/OpenFOAM.log"
    assert states["OpenFOAM"] == f"missing (being built now, log {log})"
    assert states["finiteVolume"] == "missing"
    assert not (tree / "wmake-calls").exists(), "built while locked"


# ---------------------------------------------------------------------------
# The built platform


@pytest.fixture(scope="module")
def built() -> None:
    if setup("--check").returncode != 0:
        pytest.skip(
            "OpenFOAM-12 platform not built: run etc/setup --platform openfoam-12"
        )


@pytest.mark.usefixtures("built")
def test_foamrun_resolves_openfoam12_libraries() -> None:
    proc = setup(
        "--exec",
        "bash",
        "-c",
        'ldd "$(command -v foamRun)"; echo "TREE=$WM_PROJECT_DIR"',
    )
    assert proc.returncode == 0, proc.stderr
    tree = proc.stdout.rsplit("TREE=", 1)[1].strip()
    libs = dict(
        (parts[0], parts[2])
        for parts in (line.split() for line in proc.stdout.splitlines())
        if len(parts) >= 3 and parts[1] == "=>"
    )
    for lib in ("libOpenFOAM.so", "libPstream.so", "libfiniteVolume.so"):
        assert libs[lib].startswith(tree + "/"), (lib, libs[lib])


def v1912_objects(ld_debug: str) -> list[str]:
    """The shared objects that LD_DEBUG=files output shows initialised from
    where Debian's v1912 keeps its libraries: /usr/lib itself (system
    libraries live in /usr/lib/x86_64-linux-gnu) and /usr/lib/openmpi-system
    (v1912's libPstream), also seen as /lib/... (merged /usr)."""
    paths = re.findall(r"calling init: (\S+)", ld_debug)
    return sorted(
        {
            p
            for p in paths
            if re.fullmatch(r"(/usr)?/lib/([^/]+|openmpi-system/[^/]+)", p)
        }
    )


def test_v1912_objects_are_found_in_a_v1912_run() -> None:
    """The detector of the built-platform test, on a v1912 binary: it must
    see Debian's libOpenFOAM there (and nothing in a plain system tool)."""
    env = {**FOAM_ENV, "LD_DEBUG": "files"}
    run = subprocess.run(
        ["foamDictionary", "-help"], env=env, capture_output=True, text=True
    )
    found = v1912_objects(run.stderr)
    assert {"/lib/libOpenFOAM.so", "/usr/lib/libOpenFOAM.so"} & set(found), found
    assert "/usr/lib/openmpi-system/libPstream.so" in found
    plain = subprocess.run(["ls", "/"], env=env, capture_output=True, text=True)
    assert "calling init:" in plain.stderr
    assert v1912_objects(plain.stderr) == []


@pytest.mark.slow
@pytest.mark.usefixtures("built")
def test_fluidised_bed_runs_on_openfoam12_only(tmp_path: Path) -> None:
    """The stock multiphaseEuler fluidisedBed for two time steps with its
    run-time libraries (fieldAverage), then decomposePar (scotch): every
    library loaded is the tree's, none is v1912's from /usr/lib (where
    Debian also keeps a libPstream, libscotchDecomp and libmetisDecomp)."""
    case = tmp_path / "fluidisedBed"
    script = (
        'set -e; cp -r "$WM_PROJECT_DIR/tutorials/multiphaseEuler/fluidisedBed" "$1"'
        '; cd "$1"; blockMesh > log.blockMesh'
        '; for f in 0/alpha.*.orig; do cp "$f" "${f%.orig}"; done'
        "; setFields > log.setFields"
        "; foamDictionary -entry endTime -set 4e-4 system/controlDict > /dev/null"
        "; LD_DEBUG=files foamRun > log.foamRun 2> ld.foamRun"
        "; LD_DEBUG=files decomposePar > log.decomposePar 2> ld.decomposePar"
        '; echo "TREE=$WM_PROJECT_DIR"'
    )
    proc = setup("--exec", "bash", "-c", script, "_", str(case))
    assert proc.returncode == 0, proc.stderr[-3000:]
    tree = proc.stdout.rsplit("TREE=", 1)[1].strip()
    assert "End" in (case / "log.foamRun").read_text()
    assert (case / "processor1").is_dir()
    expected = {
        "foamRun": ("libmultiphaseEuler.so", "libfieldFunctionObjects.so"),
        "decomposePar": ("libscotchDecomp.so", "libPstream.so"),
    }
    for app, libs in expected.items():
        ld = (case / f"ld.{app}").read_text()
        assert v1912_objects(ld) == [], app
        inits = re.findall(r"calling init: (\S+)", ld)
        for lib in libs:
            loaded = [p for p in inits if p.endswith("/" + lib)]
            assert loaded, (app, lib)
            assert all(p.startswith(tree + "/") for p in loaded), (app, loaded)
