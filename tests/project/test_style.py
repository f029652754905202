"""The project's Python is formatted and linted with ruff (ruff.toml); its
C++ follows the house rules: lines of at most 80 columns, no tabs, no
trailing white space, and the licence banner on every file (the
derivative-work statement, where there is one, names a file of the
OpenFOAM v1912 sources)."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

from conftest import FOAM_ENV, TOP

RUFF = TOP / ".venv/bin/ruff"

#: where the project's C++ lives; every tracked C++ file must be under one
#: (test_cpp_walk_covers_every_tracked_source)
CPP_DIRS = ("src", "applications", "tests", "bench", "tutorials", "etc")
CPP_SUFFIXES = {".C", ".H", ".c", ".h", ".cc", ".hh", ".cpp", ".hpp", ".cxx"}
#: build products, OpenFOAM's lnInclude links and run output are not sources
NOT_SOURCES = {"lnInclude", "Make", "platforms", "dynamicCode", "run"}
BANNER_TOP = "/*" + "-" * 75 + "*\\"
BANNER = (
    BANNER_TOP,
    "  cohesiveFoam: cohesive powder fluidization with the two-fluid model",
    "  Copyright (C) 2026 cohesiveFoam contributors",
    "  License GPL-3.0-or-later: GNU General Public License v3 or later (COPYING)",
)
#: the banner's fifth line: more header sections follow, or the banner ends
BANNER_NEXT = ("-" * 79, "\\*" + "-" * 75 + "*/")
MAX_COLUMNS = 80


def cpp_files(top: Path = TOP) -> list[Path]:
    """The C++ sources under top's CPP_DIRS."""
    return [
        p
        for d in CPP_DIRS
        for p in sorted((top / d).rglob("*"))
        if p.suffix in CPP_SUFFIXES
        and p.is_file()
        and not p.is_symlink()
        and not NOT_SOURCES & set(p.relative_to(top).parts)
    ]


def line_problems(text: str, where: str) -> list[str]:
    """Lines longer than MAX_COLUMNS, tabs and trailing white space, each
    as 'where:line: what'."""
    bad = []
    for n, line in enumerate(text.split("\n"), 1):
        at = f"{where}:{n}"
        if len(line) > MAX_COLUMNS:
            bad.append(f"{at}: {len(line)} columns")
        if "\t" in line:
            bad.append(f"{at}: tab")
        if line != line.rstrip():
            bad.append(f"{at}: trailing white space")
    return bad


def has_banner(text: str) -> bool:
    """The file opens with the project's banner, line for line."""
    head = text.split("\n")[: len(BANNER) + 1]
    return tuple(head[: len(BANNER)]) == BANNER and (
        len(head) > len(BANNER) and head[len(BANNER)] in BANNER_NEXT
    )


def test_ruff_format() -> None:
    proc = subprocess.run(
        [RUFF, "format", "--check", "."], cwd=TOP, capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_ruff_check() -> None:
    proc = subprocess.run(
        [RUFF, "check", "--output-format", "concise", "."],
        cwd=TOP,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_cpp_walk_covers_every_tracked_source() -> None:
    """No tracked C++ file escapes the style checks below."""
    proc = subprocess.run(
        ["git", "ls-files", "-z"], cwd=TOP, capture_output=True, text=True
    )
    if proc.returncode != 0:
        pytest.skip("not a git checkout")
    tracked = {
        TOP / name
        for name in proc.stdout.split("\0")
        if Path(name).suffix in CPP_SUFFIXES and not (TOP / name).is_symlink()
    }
    assert tracked <= set(cpp_files()), sorted(tracked - set(cpp_files()))


def test_cpp_lines() -> None:
    """<= 80 columns, no tab, no trailing white space (file:line listed)."""
    files = cpp_files()
    assert len(files) > 40  # the walk found the tree
    bad = [
        problem
        for path in files
        for problem in line_problems(path.read_text(), str(path.relative_to(TOP)))
    ]
    assert not bad, "\n".join(bad)


def test_cpp_banner() -> None:
    """Every C++ file opens with the project's licence banner."""
    bad = [
        str(path.relative_to(TOP))
        for path in cpp_files()
        if not has_banner(path.read_text())
    ]
    assert not bad, "without the banner:\n" + "\n".join(bad)
    assert (
        (TOP / "COPYING")
        .read_text()
        .startswith(" " * 20 + "GNU GENERAL PUBLIC LICENSE\n" + " " * 23 + "Version 3,")
    )


def test_the_cpp_checks_find_each_fault(tmp_path: Path) -> None:
    """The checkers on texts and a tree written here: a clean file passes,
    each fault is found and named with its line."""
    body = "\n".join([*BANNER, BANNER_NEXT[1], "", "int main() {}", ""])
    assert has_banner(body) and not line_problems(body, "ok.C")
    assert has_banner("\n".join([*BANNER, BANNER_NEXT[0], "Description"]))
    assert not line_problems(body + "x" * MAX_COLUMNS + "\n", "ok.C")
    too_long = body + "x" * (MAX_COLUMNS + 1) + "\n"
    assert line_problems(too_long, "bad.C") == ["bad.C:8: 81 columns"]
    assert line_problems(body + "\tint i;\n", "bad.C") == ["bad.C:8: tab"]
    for end in (" ", "\r"):
        assert line_problems(body + "int i;" + end + "\n", "bad.H") == [
            "bad.H:8: trailing white space"
        ]
    # banners: missing, shifted down, any of its lines changed, not closed
    assert not has_banner("int main() {}\n")
    assert not has_banner("\n" + body)
    changes = (
        ("*\\", "*/"),
        ("two-fluid", "two fluid"),
        ("2026", "2025"),
        ("GPL-3.0-or-later", "GPL-2.0-only"),
    )
    for k, (old, new) in enumerate(changes):
        changed = [*BANNER]
        changed[k] = changed[k].replace(old, new)
        assert changed[k] != BANNER[k]
        assert not has_banner("\n".join([*changed, BANNER_NEXT[1], ""])), k
    assert not has_banner("\n".join([*BANNER, "", "int main() {}"]))
    assert not has_banner("\n".join(BANNER))
    # the walk: sources under the checked directories, not build products
    for name in ("src/lib/bad.C", "tests/apps/Test-x/x.H", "bench/b/b.cpp"):
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text("int main() {}\t \n")
    for name in ("src/lib/lnInclude/bad.C", "src/lib/Make/linux64/x.C", "doc/x.C"):
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text("")
    found = [str(p.relative_to(tmp_path)) for p in cpp_files(tmp_path)]
    assert sorted(found) == [
        "bench/b/b.cpp",
        "src/lib/bad.C",
        "tests/apps/Test-x/x.H",
    ]
    text = (tmp_path / "src/lib/bad.C").read_text()
    assert not has_banner(text)
    assert line_problems(text, "bad.C") == [
        "bad.C:1: tab",
        "bad.C:1: trailing white space",
    ]


def derived_sources() -> dict[str, str]:
    """file -> the OpenFOAM v1912 file its derivative-work statement names."""
    found = {}
    for path in cpp_files():
        text = path.read_text()
        m = re.search(
            r"derivative work of OpenFOAM: it follows, in OpenFOAM v1912,\n"
            r"((?: {8}\S+\n)+)",
            text,
        )
        if m:
            joined = "".join(line.strip() for line in m.group(1).splitlines())
            found[str(path.relative_to(TOP))] = joined.split(" ")[0]
    return found


def test_derivative_statements_name_v1912_files() -> None:
    derived = derived_sources()
    # the model, its registration, the solver, its time-step control, the
    # wall condition and the consistent schemes follow OpenFOAM files
    assert len(derived) == 8, derived
    sdk = Path(FOAM_ENV["WM_PROJECT_DIR"])
    if not (sdk / "src").is_dir():
        pytest.skip(f"no OpenFOAM sources at {sdk}")
    missing = {f: p for f, p in derived.items() if not (sdk / p).is_file()}
    assert not missing, missing


def test_ci_runs_exactly_the_readme_test_command() -> None:
    """The README's "Two commands" section shows each command in a code
    block of its own; the second is the test command, and .ci/run's only
    command after changing to the checkout is exactly it."""
    readme = (TOP / "README.md").read_text()
    section = readme.split("## Two commands", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```sh\n(.*?)```", section, flags=re.DOTALL)
    commands = [block.strip() for block in blocks]
    assert commands == ["./Allrun", "./Alltest"], commands
    ci = (TOP / ".ci/run").read_text().splitlines()
    steps = [
        line.strip()
        for line in ci
        if line.strip()
        and not line.lstrip().startswith("#")
        and not line.startswith(("set ", "cd "))
    ]
    assert steps == [commands[1]], steps
