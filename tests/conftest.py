"""Shared fixtures of the cohesiveFoam test suite.

Every OpenFOAM command runs with the environment of etc/bashrc, from an
argument list (never a shell string), with its output kept in a log file
next to the case so that a failure can be read afterwards.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from collections.abc import Sequence
from pathlib import Path

import pytest

TOP = Path(__file__).resolve().parent.parent
STOCK_TUTORIALS = Path("/usr/share/doc/openfoam-examples/examples")


def _bashrc_environment() -> dict[str, str]:
    out = subprocess.run(
        ["bash", "-c", 'source "$1/etc/bashrc" && env -0', "bash", str(TOP)],
        check=True,
        capture_output=True,
    ).stdout.decode()
    return dict(item.split("=", 1) for item in out.split("\0") if "=" in item)


FOAM_ENV = _bashrc_environment()


class Runner:
    """Runs commands in the project's OpenFOAM environment."""

    def __init__(self, env: dict[str, str]) -> None:
        self.env = env

    def __call__(
        self,
        args: Sequence[str | os.PathLike[str]],
        cwd: Path | None = None,
        log: str | None = None,
        check: bool = True,
        stdin: str | None = None,
        timeout: float | None = 3600,
    ) -> subprocess.CompletedProcess[str]:
        argv = [str(a) for a in args]
        proc = subprocess.run(
            argv,
            cwd=cwd,
            env=self.env,
            input=stdin,
            capture_output=True,
            text=True,
            timeout=timeout,
        )
        if log is not None and cwd is not None:
            (Path(cwd) / log).write_text(proc.stdout + proc.stderr)
        if check and proc.returncode != 0:
            tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-40:])
            raise AssertionError(
                f"{' '.join(argv)} exited {proc.returncode} in {cwd}:\n{tail}"
            )
        return proc


@pytest.fixture(scope="session")
def foam() -> Runner:
    return Runner(FOAM_ENV)


def copy_case(src: Path, dst: Path) -> Path:
    """Copy a case, uncompressing the stock tutorials' .gz files."""
    shutil.copytree(src, dst)
    for gz in dst.rglob("*.gz"):
        target = gz.with_suffix("")
        if not target.exists():
            subprocess.run(["gunzip", str(gz)], check=True)
        else:
            gz.unlink()
    return dst


@pytest.fixture()
def stock_fluidised_bed(tmp_path: Path) -> Path:
    """A copy of the stock twoPhaseEulerFoam RAS fluidisedBed tutorial."""
    return copy_case(
        STOCK_TUTORIALS / "multiphase/twoPhaseEulerFoam/RAS/fluidisedBed",
        tmp_path / "fluidisedBed",
    )


OF12_BUILD_HINT = "run etc/setup --platform openfoam-12"


def of12(
    *args: str, cwd: Path | None = None, timeout: float = 1800
) -> subprocess.CompletedProcess[str]:
    """A command in OpenFOAM-12's clean environment (etc/setup --exec)."""
    return subprocess.run(
        [str(TOP / "etc/setup"), "--platform", "openfoam-12", "--exec", *args],
        cwd=cwd,
        env=os.environ.copy(),
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def of12_has(test: str, what: str) -> None:
    """Skip, with one line saying how to build it, unless the shell test
    holds in OpenFOAM-12's environment."""
    if of12("bash", "-c", test).returncode != 0:
        pytest.skip(f"OpenFOAM-12 {what}: {OF12_BUILD_HINT}")


# ---------------------------------------------------------------------------
# The pictures of a case (test_case_pictures.py, test_main_job.py)

TUTORIAL = TOP / "tutorials" / "cohesiveFluidisedBed" / "liBed2D"
PNGS = (
    "voidage.png",
    "snapshots.png",
    "tensile.png",
    "voidageMean.png",
    "cdf.png",
    "profile.png",
)


def png_size(path: Path) -> tuple[int, int]:
    import matplotlib.image  # only the picture tests pay for matplotlib

    image = matplotlib.image.imread(path)
    return image.shape[1], image.shape[0]


def assert_picture(path: Path, min_bytes: int = 15_000) -> None:
    import matplotlib.image
    import numpy as np

    assert path.is_file(), path
    assert path.stat().st_size > min_bytes, (path, path.stat().st_size)
    width, height = png_size(path)
    assert width >= 400 and height >= 400, (path, width, height)
    image = matplotlib.image.imread(path)
    # not a blank canvas: many distinct colours
    assert len(np.unique(image.reshape(-1, image.shape[-1]), axis=0)) > 50


def pytest_report_header() -> list[str]:
    """Which platforms this run tests (issue 17): v1912 always, OpenFOAM-12
    when etc/setup --platform openfoam-12 has built it."""
    check = subprocess.run(
        [str(TOP / "etc/setup"), "--platform", "openfoam-12", "--check"],
        capture_output=True,
        text=True,
    )
    of12 = (
        "tested"
        if check.returncode == 0
        else "not built, its tests skip (build: etc/setup --platform openfoam-12)"
    )
    return [
        f"cohesiveFoam platforms: v1912 (Debian's "
        f"{FOAM_ENV.get('COHESIVEFOAM_OPENFOAM_VERSION', '?')}) tested; "
        f"openfoam-12 {of12}"
    ]
