"""The minimum-fluidization analysis (cohesivefoam.umf, ``cohesivefoam
umf``) on pressure drops written here: the fit of a packed-bed line and a
plateau, the subcommand against ``python -m cohesivefoam.umf``, and a bad
run argument.  The sweep of the umf tutorial: tests/cases/test_tutorials.py.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

from cohesivefoam import umf
from conftest import TOP


def test_umf_fit() -> None:
    """The analysis alone: a packed-bed line and a plateau meet at u_mf; the
    points of the bend between them are on neither."""
    slope, plateau = 2.4e4, 510.0
    us = (0.005, 0.01, 0.015, 0.02, 0.03, 0.04, 0.05)
    points = [
        umf.SweepPoint(u=u, dp=min(slope * u, plateau), dp_std=0, t_end=1) for u in us
    ]
    # a bend: the point nearest u_mf below both lines
    points[3] = umf.SweepPoint(u=0.02, dp=430.0, dp_std=0, t_end=1)
    fit = umf.fit_umf(points)
    assert fit.packed == (0.005, 0.01)
    assert fit.fluidised == (0.03, 0.04, 0.05)
    assert fit.umf == pytest.approx(plateau / slope)
    assert umf.deviation_percent(2.0, 1.0) == pytest.approx(100.0)
    with pytest.raises(ValueError):
        umf.fit_umf(points[:1])


def _umf_sweep(root: Path, slope: float, plateau: float) -> list[str]:
    """Cases whose pInlet - pOutlet is min(slope u, plateau); U=CASE args."""
    runs = []
    for u in (0.005, 0.01, 0.03, 0.04):
        case = root / f"u{u}"
        for name, p in (("pInlet", min(slope * u, plateau)), ("pOutlet", 0.0)):
            out = case / "postProcessing" / name / "0/surfaceFieldValue.dat"
            out.parent.mkdir(parents=True)
            out.write_text(
                "# Time areaAverage(p)\n"
                + "".join(f"{t:g} {1e5 + p:.12g}\n" for t in (0.1, 0.2, 0.3))
            )
        runs.append(f"{u}={case}")
    return runs


def test_umf_is_a_subcommand(tmp_path: Path) -> None:
    """cohesivefoam umf and python -m cohesivefoam.umf fit the same u_mf;
    a bad run argument is a one-line error."""
    runs = _umf_sweep(tmp_path, 2.4e4, 510.0)
    tool = TOP / "bin/cohesivefoam"
    outs = [
        subprocess.run(
            [*cmd, "--table", str(tmp_path / f"umf{i}.dat"), *runs],
            capture_output=True,
            text=True,
            check=False,
        )
        for i, cmd in enumerate(
            (
                [str(tool), "umf"],
                [str(TOP / ".venv/bin/python"), "-m", "cohesivefoam.umf"],
            )
        )
    ]
    for proc in outs:
        assert proc.returncode == 0, proc.stdout + proc.stderr
        found = re.search(r"u_mf = (\S+) m/s", proc.stdout)
        assert found and float(found.group(1)) == pytest.approx(510.0 / 2.4e4)
    assert (tmp_path / "umf0.dat").read_text() == (tmp_path / "umf1.dat").read_text()
    bad = subprocess.run(
        [str(tool), "umf", "0.01=" + str(tmp_path / "none"), runs[0]],
        capture_output=True,
        text=True,
        check=False,
    )
    assert bad.returncode == 2 and "Traceback" not in bad.stderr
    assert bad.stderr.startswith("cohesivefoam: error: no postProcessing/pInlet")
