"""cohesiveTwoPhaseEulerFoam's PIMPLE { solveEnergy no; } (issue 12): the
isothermal beds skip both energy equations.  On the reference bed (liBed2D,
gas and solids at 292.6 K, inlet too): default (and yes) is the stock path
bit for bit; no keeps the temperatures exactly, the gas density follows p
at them as closely as the energy path's thermo, and a short run stays close
to the energy run.  (The stock fluidisedBed blows 300 K air into a 600 K
bed: not isothermal, not a case for the option.)"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from test_solver import add_entry, field, reference_bed

from conftest import Runner, copy_case

STEPS = 40
DT = 1e-4
FIELDS = ("alpha.particles", "U.particles", "U.air", "Theta.particles", "p")
# thermophysicalProperties.air of liBed2D: molWeight 28.9
R_AIR = 8314.47 / 28.9


@pytest.fixture(scope="module")
def runs(foam: Runner, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    top = tmp_path_factory.mktemp("solveEnergy")
    default = reference_bed(foam, top / "default", STEPS, DT)
    # the tutorial sets solveEnergy no: the default is the entry left out
    solution = default / "system/fvSolution"
    foam(["foamDictionary", "-entry", "PIMPLE/solveEnergy", "-remove", solution])
    cases = {"default": default}
    for value in ("yes", "no"):
        case = copy_case(default, top / value)
        add_entry(foam, case, "system/fvSolution", "PIMPLE/solveEnergy", value)
        cases[value] = case
    for case in cases.values():
        log = foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.solver").stdout
        (case / "solver.out").write_text(log)
    return cases


def _end() -> str:
    return f"{STEPS * DT:.6g}"


def test_default_and_yes_are_the_stock_path(runs: dict[str, Path]) -> None:
    assert "Energy equations: solved" in (runs["default"] / "solver.out").read_text()
    for name in (*FIELDS, "T.air", "T.particles"):
        a = field(runs["default"], _end(), name)
        b = field(runs["yes"], _end(), name)
        np.testing.assert_array_equal(a, b, err_msg=name)


def test_no_keeps_temperatures_and_gas_density_consistent(
    runs: dict[str, Path],
) -> None:
    log = (runs["no"] / "solver.out").read_text()
    assert "Energy equations: not solved" in log
    assert "min T.air" not in log  # the energy block really was skipped
    for name in ("T.air", "T.particles"):
        initial = field(runs["no"], "0", name)
        final = field(runs["no"], _end(), name)
        np.testing.assert_array_equal(final, np.broadcast_to(initial, final.shape))
    # rho.air follows p at the fixed T as closely as the energy path's
    # thermo.correct() makes it (both are reset before the pressure equation,
    # whose own update of rho misses the psi gh part of p)
    deviation = {}
    for name in ("yes", "no"):
        p = field(runs[name], _end(), "p")
        T = field(runs[name], _end(), "T.air")
        rho = field(runs[name], _end(), "thermo:rho.air")
        deviation[name] = float(np.max(np.abs(rho * R_AIR * T / p - 1)))
    print(f"max |rho R T/p - 1|: {deviation}")
    assert deviation["no"] <= 2 * deviation["yes"] + 1e-14
    # and the energy run's temperature did move: the option changes something
    moved = field(runs["yes"], _end(), "T.air")
    assert np.max(np.abs(moved - T)) > 0


def _bed_averages(case: Path) -> dict[str, float]:
    alpha = field(case, _end(), "alpha.particles")
    speed = np.linalg.norm(field(case, _end(), "U.particles"), axis=1)
    theta = field(case, _end(), "Theta.particles")
    return {
        "solids speed": float(np.sum(alpha * speed) / np.sum(alpha)),
        "Theta": float(np.sum(alpha * theta) / np.sum(alpha)),
        "p": float(np.mean(field(case, _end(), "p"))),
    }


def test_no_stays_close_to_the_energy_run(runs: dict[str, Path]) -> None:
    """40 steps of 1e-4 s from the packed bed: the bed averages agree.

    Not field by field: in this start-up the energy run's gas cools by up
    to 2.6 K where the bed releases (expansion work), a physical difference
    the isothermal bed leaves out, and the flow amplifies it (U 1.5 %,
    Theta 15 % in the 2-norm).  Measured: eps_s-weighted solids speed
    0.5 %, Theta 10 %, mean p 5e-6; the statistics over seconds are the
    real check (docs/throughput.md)."""
    yes, no = _bed_averages(runs["yes"]), _bed_averages(runs["no"])
    print(f"energy {yes}\nisothermal {no}")
    for key, tolerance in (("solids speed", 0.02), ("Theta", 0.3), ("p", 1e-4)):
        assert no[key] == pytest.approx(yes[key], rel=tolerance), key
