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

#: the C++ of the project (build products and lnInclude links left out)
CPP_DIRS = ("src", "applications", "tests", "bench")
BANNER_TOP = "/*" + "-" * 75 + "*\\"
COPYRIGHT = "  Copyright (C) 2026 cohesiveFoam contributors"
LICENCE = "GPL-3.0-or-later"


def cpp_files() -> list[Path]:
    files = [
        p
        for d in CPP_DIRS
        for p in sorted((TOP / d).rglob("*.[CH]"))
        if not {"lnInclude", "Make", "platforms"} & set(p.relative_to(TOP).parts)
        and not p.is_symlink()
    ]
    assert len(files) > 40  # the walk found the tree
    return files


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


def test_cpp_lines() -> None:
    """<= 80 columns, no tab, no trailing white space (file:line listed)."""
    bad = []
    for path in cpp_files():
        for n, line in enumerate(path.read_text().split("\n"), 1):
            where = f"{path.relative_to(TOP)}:{n}"
            if len(line) > 80:
                bad.append(f"{where}: {len(line)} columns")
            if "\t" in line:
                bad.append(f"{where}: tab")
            if line != line.rstrip():
                bad.append(f"{where}: trailing white space")
    assert not bad, "\n".join(bad)


def test_cpp_banner() -> None:
    """Every C++ file opens with the banner: copyright and licence lines."""
    bad = []
    for path in cpp_files():
        head = path.read_text().split("\n")[:8]
        if (
            head[0] != BANNER_TOP
            or COPYRIGHT not in head
            or not any(LICENCE in line for line in head)
        ):
            bad.append(str(path.relative_to(TOP)))
    assert not bad, "without the banner:\n" + "\n".join(bad)
    assert (
        (TOP / "COPYING")
        .read_text()
        .startswith(" " * 20 + "GNU GENERAL PUBLIC LICENSE\n" + " " * 23 + "Version 3,")
    )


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
