"""etc/setup: idempotent, and its failures are one actionable line."""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

import pytest

from conftest import TOP


def run_setup(
    *args: str, env: dict[str, str] | None = None
) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(TOP / "etc/setup"), *args],
        env={**os.environ, **(env or {})},
        capture_output=True,
        text=True,
        timeout=600,
    )


def test_second_run_has_nothing_to_do() -> None:
    check = run_setup("--check")
    assert check.returncode == 0, check.stderr
    assert check.stdout == ""
    again = run_setup()
    assert again.returncode == 0, again.stderr
    assert "installing" not in again.stdout and "downloading" not in again.stdout
    assert "all dependencies in place" in again.stdout


def security_only_sources(dst: Path) -> bool:
    """A copy of the machine's apt sources keeping only the security suite,
    which carries no openfoam source package."""
    src = Path("/etc/apt/sources.list.d/debian.sources")
    if not src.is_file():
        return False
    stanzas = [s for s in src.read_text().split("\n\n") if "security" in s]
    if not stanzas:
        return False
    (dst / "sources.list.d").mkdir(parents=True)
    (dst / "sources.list.d/debian.sources").write_text("\n\n".join(stanzas) + "\n")
    return True


def test_missing_deb_src_is_one_actionable_line(tmp_path: Path) -> None:
    apt = tmp_path / "apt"
    if not security_only_sources(apt):
        pytest.skip("machine has no deb822 security source to derive from")
    proc = run_setup(
        env={
            "COHESIVEFOAM_CACHE": str(tmp_path / "cache"),
            "COHESIVEFOAM_APT_DIR": str(apt),
        }
    )
    assert proc.returncode != 0
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert re.match(r"cohesiveFoam setup: FAILED \[sdk\]: no deb-src: ", lines[0])
    assert "openfoam" in lines[0]


def test_no_deb_entry_at_all(tmp_path: Path) -> None:
    (tmp_path / "apt/sources.list.d").mkdir(parents=True)
    proc = run_setup(
        env={
            "COHESIVEFOAM_CACHE": str(tmp_path / "cache"),
            "COHESIVEFOAM_APT_DIR": str(tmp_path / "apt"),
        }
    )
    assert proc.returncode != 0
    assert proc.stderr.count("\n") == 1
    assert "FAILED [sdk]: no deb-src: no 'deb' entry" in proc.stderr
