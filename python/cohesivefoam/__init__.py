"""cohesiveFoam study tool: case handling, run summaries and regime maps."""

from __future__ import annotations

import os
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

try:
    #: the version of python/pyproject.toml, its one place (package metadata)
    __version__ = version("cohesivefoam")
except PackageNotFoundError:  # imported from the source tree, not installed
    __version__ = "0+unknown"


def repository_root() -> Path:
    """The cohesiveFoam checkout: ``$COHESIVEFOAM_DIR`` (set by etc/bashrc)
    when it names a checkout (it holds etc/bashrc), else the checkout this
    package lies in (python/cohesivefoam/ below the root)."""
    env = os.environ.get("COHESIVEFOAM_DIR")
    if env and (Path(env) / "etc/bashrc").is_file():
        return Path(env)
    return Path(__file__).resolve().parents[2]
