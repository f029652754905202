"""src/compat/cohesiveFoamCompat.H: one spelling for the v1912 and
OpenFOAM-12 APIs (getOrDefault/lookupOrDefault, get/lookup, readEntry,
findObject, Enum).  tests/apps/Test-compat prints what each call returns;
both platforms must print the same.

On v1912 the test application is built by ./Allwmake.  Against OpenFOAM-12
it is compiled (headers only) once the source is unpacked, and built and
run once libOpenFOAM is built; otherwise those tests are skipped with one
line saying how to get there.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from conftest import TOP, Runner, of12, of12_has

APP = TOP / "tests/apps/Test-compat"
GOOD = "a 1.5;\nn 3;\nw hello;\nm exact;\n"
EXPECTED = [
    "a 1.5",
    "b 7",
    "n 3",
    "w hello",
    "m exact",
    "mDefault winitzki",
    "names winitzki exact",
    "found yes no",
    "value exact",
    "tmpNew 7.5",
]


def write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


def test_v1912_answers(foam: Runner, tmp_path: Path) -> None:
    out = foam(["Test-compat", write(tmp_path / "dict", GOOD)]).stdout
    assert out.splitlines() == EXPECTED


def test_v1912_unknown_name_is_fatal_with_valid_names(
    foam: Runner, tmp_path: Path
) -> None:
    bad = write(tmp_path / "dict", GOOD + "bad bogus;\n")
    proc = foam(["Test-compat", bad], check=False)
    assert proc.returncode != 0
    assert "bad accepted" not in proc.stdout
    err = proc.stdout + proc.stderr
    assert "bogus is not in enumeration: 2(winitzki exact)" in err
    assert str(bad) in err


def test_compiles_against_openfoam12_headers() -> None:
    of12_has(
        'test -d "$WM_PROJECT_DIR/src/OpenFOAM/lnInclude"',
        "source not unpacked with its lnInclude directories",
    )
    # The flags of OpenFOAM-12's wmake rules (c++14, DP, Int32), headers
    # only: this needs no OpenFOAM-12 library
    proc = of12(
        "bash",
        "-c",
        "g++ -std=c++14 -m64 -Dlinux64 -DWM_ARCH_OPTION=64 -DWM_DP "
        "-DWM_LABEL_SIZE=32 -DNoRepository -ftemplate-depth-100 "
        "-Wall -Wextra -Wold-style-cast -Wno-unused-parameter -Werror "
        '-I"$1/src/compat" -I"$WM_PROJECT_DIR/src/OpenFOAM/lnInclude" '
        '-I"$WM_PROJECT_DIR/src/OSspecific/POSIX/lnInclude" '
        '-fsyntax-only "$1/tests/apps/Test-compat/Test-compat.C"',
        "_",
        str(TOP),
    )
    assert proc.returncode == 0, proc.stderr


@pytest.fixture(scope="module")
def of12_app(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Test-compat built with OpenFOAM-12's wmake, outside the checkout."""
    of12_has('test -f "$FOAM_LIBBIN/libOpenFOAM.so"', "libOpenFOAM not built")
    work = tmp_path_factory.mktemp("of12compat")
    shutil.copytree(
        APP, work / "Test-compat", ignore=shutil.ignore_patterns("linux64*")
    )
    proc = of12(
        "bash",
        "-c",
        'export COHESIVEFOAM_DIR="$1" FOAM_USER_APPBIN="$2/bin" '
        '&& cd "$2/Test-compat" && wmake',
        "_",
        str(TOP),
        str(work),
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return work / "bin/Test-compat"


def test_openfoam12_answers_equal_v1912(of12_app: Path, tmp_path: Path) -> None:
    proc = of12(str(of12_app), str(write(tmp_path / "dict", GOOD)))
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.splitlines() == EXPECTED


def test_openfoam12_unknown_name_is_fatal_with_valid_names(
    of12_app: Path, tmp_path: Path
) -> None:
    bad = write(tmp_path / "dict", GOOD + "bad bogus;\n")
    proc = of12(str(of12_app), str(bad))
    assert proc.returncode != 0
    assert "bad accepted" not in proc.stdout
    err = proc.stdout + proc.stderr
    assert "bad bogus is not in enumeration: 2(winitzki exact)" in err
    assert str(bad) in err
