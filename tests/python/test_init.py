"""The package itself (python/cohesivefoam/__init__.py): its version from
the metadata, the checkout it finds, and the command on PATH after
etc/bashrc."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from conftest import TOP


def test_version_is_the_package_metadata() -> None:
    """One place: python/pyproject.toml, read back from the metadata."""
    import tomllib

    import cohesivefoam

    project = tomllib.loads((TOP / "python/pyproject.toml").read_text())
    assert cohesivefoam.__version__ == project["project"]["version"]
    init = (TOP / "python/cohesivefoam/__init__.py").read_text()
    assert project["project"]["version"] not in init


def test_repository_root_from_cohesivefoam_dir(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from cohesivefoam import repository_root

    (tmp_path / "etc").mkdir()
    (tmp_path / "etc/bashrc").write_text("# a checkout\n")
    monkeypatch.setenv("COHESIVEFOAM_DIR", str(tmp_path))
    assert repository_root() == tmp_path
    # not a checkout, or unset: the checkout the package lies in
    monkeypatch.setenv("COHESIVEFOAM_DIR", str(tmp_path / "nothing"))
    assert repository_root() == TOP
    monkeypatch.delenv("COHESIVEFOAM_DIR")
    assert repository_root() == TOP


def test_cohesivefoam_is_on_path_after_bashrc() -> None:
    proc = subprocess.run(
        [
            "bash",
            "-c",
            'source "$1/etc/bashrc" && command -v cohesivefoam'
            " && cohesivefoam --version",
            "bash",
            str(TOP),
        ],
        env={k: v for k, v in os.environ.items() if k != "COHESIVEFOAM_DIR"},
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    where, version = proc.stdout.split()
    assert Path(where) == TOP / "bin/cohesivefoam"
    import cohesivefoam

    assert version == cohesivefoam.__version__
