"""The switches of the pseudo-thermal energy terms (issue 13):
``cohesiveHeating`` (the cohesive shear stress heats Theta) and
``dissipationTerm`` (the alpha_coh,3 term a sink, a source or off), in
GuCoeffs.  Each is checked against the term written by hand: from one state
of the reference bed, one time step of 1e-9 s with the switch set one way
and the other; the difference of the new Theta is dt S / (1.5 eps_s rho_s)
to first order in dt, S the term's value from the state's fields (cell
centres' central differences for grad U, the written nuCoh, tauYield and
Theta, Lambert W by Newton with ``lambertW exact``)."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFile
from test_solver import TURB, field, reference_bed, set_entry

from conftest import Runner, copy_case

STEPS, DT = 40, 2e-5  # the state: 40 steps of the bed from rest
DT_PROBE = 1e-9  # the probe step
RHO_S, D_P, ALPHA_COH3 = 1500.0, 148e-6, 1.0
THETA_SMALL = 1e-6  # cohesiveKineticTheoryModel's ThetaSmall


def lambert_w(x: np.ndarray) -> np.ndarray:
    """Principal branch for x >= 0, by Newton (to round-off)."""
    w = np.log1p(x)
    for _ in range(60):
        e = np.exp(w)
        w = w - (w * e - x) / (e * (w + 1))
    return w


@pytest.fixture(scope="module")
def state(foam: Runner, tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("thetaTerms")
    case = reference_bed(foam, root / "state", STEPS, DT)
    set_entry(foam, case, TURB, "RAS/kineticTheoryCoeffs/GuCoeffs/lambertW", "exact")
    foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.state")
    foam(
        ["postProcess", "-func", "writeCellCentres", "-latestTime"],
        cwd=case,
        log="log.centres",
    )
    return case


def probe(foam: Runner, state: Path, dst: Path, entries: dict[str, str]) -> np.ndarray:
    """Theta after one step of DT_PROBE from the state, with the entries of
    GuCoeffs set."""
    case = copy_case(state, dst)
    for key, value in entries.items():
        set_entry(foam, case, TURB, f"RAS/kineticTheoryCoeffs/GuCoeffs/{key}", value)
    t0 = f"{STEPS * DT:.12g}"
    control = "system/controlDict"
    set_entry(foam, case, control, "startFrom", "latestTime")
    set_entry(foam, case, control, "deltaT", f"{DT_PROBE:g}")
    set_entry(foam, case, control, "endTime", f"{STEPS * DT + DT_PROBE:.12g}")
    set_entry(foam, case, control, "writeInterval", "1")
    foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.probe")
    times = sorted(
        (p for p in case.iterdir() if p.is_dir() and _is_time(p.name)),
        key=lambda p: float(p.name),
    )
    assert times[-1].name != t0, "the probe step wrote nothing"
    return field(case, times[-1].name, "Theta.particles")


def _is_time(name: str) -> bool:
    try:
        float(name)
    except ValueError:
        return False
    return True


def grid_gradient(state: Path, t: str) -> tuple[np.ndarray, np.ndarray]:
    """grad U of the particles at the interior cells of the uniform 2D mesh
    (central differences: what Gauss linear gives there), and their mask."""
    c = np.asarray(FoamFile(state / t / "C")["internalField"], dtype=float)
    u = field(state, t, "U.particles")
    # rounded to 0.1 um: centres of one row differ by round-off
    xs, ys = np.unique(c[:, 0].round(7)), np.unique(c[:, 1].round(7))
    dx = (c[:, 0].max() - c[:, 0].min()) / (len(xs) - 1)
    dy = (c[:, 1].max() - c[:, 1].min()) / (len(ys) - 1)
    # uniform (to the rounding): central differences are Gauss linear
    assert np.ptp(np.diff(xs)) < 1e-4 * dx and np.ptp(np.diff(ys)) < 1e-4 * dy
    i = np.searchsorted(xs, c[:, 0].round(7))
    j = np.searchsorted(ys, c[:, 1].round(7))
    grid = np.full((len(ys), len(xs), 3), np.nan)
    grid[j, i] = u
    grad = np.full((len(c), 3, 3), np.nan)  # grad[k, a, b] = d u_b / d x_a
    interior = (i > 0) & (i < len(xs) - 1) & (j > 0) & (j < len(ys) - 1)
    k = np.where(interior)[0]
    grad[k, 0] = (grid[j[k], i[k] + 1] - grid[j[k], i[k] - 1]) / (2 * dx)
    grad[k, 1] = (grid[j[k] + 1, i[k]] - grid[j[k] - 1, i[k]]) / (2 * dy)
    grad[k, 2] = 0
    return grad, interior


def compare(
    measured: np.ndarray, expected: np.ndarray, where: np.ndarray, rtol: float
) -> None:
    big = where & (np.abs(expected) > 1e-3 * np.abs(expected[where]).max())
    assert big.sum() > 50, big.sum()
    err = np.abs(measured[big] - expected[big]) / np.abs(expected[big])
    print(f"{big.sum()} cells, largest relative error {err.max():.2e}")
    assert err.max() < rtol


def test_cohesive_heating_adds_the_cohesive_stress_work(
    foam: Runner, state: Path, tmp_path: Path
) -> None:
    t = f"{STEPS * DT:.12g}"
    off = probe(foam, state, tmp_path / "off", {})
    on = probe(foam, state, tmp_path / "on", {"cohesiveHeating": "on"})
    grad, interior = grid_gradient(state, t)
    d = 0.5 * (grad + np.transpose(grad, (0, 2, 1)))
    dev = d - np.trace(d, axis1=1, axis2=2)[:, None, None] * np.eye(3) / 3
    nu_coh = field(state, t, "nuCoh.particles")
    alpha = field(state, t, "alpha.particles")
    work = 2 * RHO_S * nu_coh * np.einsum("kab,kab->k", dev, d)
    expected = DT_PROBE * work / (1.5 * alpha * RHO_S)
    dense = interior & (alpha > 0.3)
    assert (work[dense] > 0).all()  # the work of a viscous stress
    compare(on - off, expected, dense, rtol=1e-3)


def test_dissipation_term_sink_source_off(
    foam: Runner, state: Path, tmp_path: Path
) -> None:
    t = f"{STEPS * DT:.12g}"
    sink = probe(foam, state, tmp_path / "sink", {})
    off = probe(foam, state, tmp_path / "off", {"dissipationTerm": "off"})
    source = probe(foam, state, tmp_path / "source", {"dissipationTerm": "source"})
    alpha = field(state, t, "alpha.particles")
    theta = field(state, t, "Theta.particles")
    tau_y = field(state, t, "tauYield.particles")
    x = RHO_S * theta / np.maximum(tau_y, 1e-300)  # aW 1
    w_by_x = np.where(x > 0, lambert_w(x) / np.where(x > 0, x, 1), 1.0)
    k = ALPHA_COH3 * tau_y * w_by_x / D_P
    scale = DT_PROBE / (1.5 * alpha * RHO_S)
    dense = alpha > 0.3
    # the sink, implicit: K Theta / (sqrt(Theta) + sqrt(ThetaSmall))
    compare(
        off - sink,
        scale * k * theta / (np.sqrt(theta) + math.sqrt(THETA_SMALL)),
        dense,
        rtol=1e-3,
    )
    # the source, explicit: K sqrt(Theta)
    compare(source - off, scale * k * np.sqrt(theta), dense, rtol=1e-3)


def test_bounded_source_is_at_most_the_cohesive_stress_work(
    foam: Runner, state: Path, tmp_path: Path
) -> None:
    """dissipationTerm boundedSource: min(K sqrt(Theta), rho nu_coh 2
    dev(D):D), both branches taken somewhere in the bed.  With alphaCoh3 1
    the work is below the source in every dense cell of this state (their
    ratio's median 0.09): alphaCoh3 0.01 gives both branches (114 and 302
    cells a factor 2 apart)."""
    t = f"{STEPS * DT:.12g}"
    alpha_coh3 = 0.01
    entries = {"alphaCoh3": f"{alpha_coh3:g}"}
    off = probe(foam, state, tmp_path / "off", {**entries, "dissipationTerm": "off"})
    bounded = probe(
        foam,
        state,
        tmp_path / "bounded",
        {**entries, "dissipationTerm": "boundedSource"},
    )
    alpha = field(state, t, "alpha.particles")
    theta = field(state, t, "Theta.particles")
    tau_y = field(state, t, "tauYield.particles")
    x = RHO_S * theta / np.maximum(tau_y, 1e-300)
    w_by_x = np.where(x > 0, lambert_w(x) / np.where(x > 0, x, 1), 1.0)
    source = alpha_coh3 * tau_y * w_by_x / D_P * np.sqrt(theta)
    grad, interior = grid_gradient(state, t)
    d = 0.5 * (grad + np.transpose(grad, (0, 2, 1)))
    dev = d - np.trace(d, axis1=1, axis2=2)[:, None, None] * np.eye(3) / 3
    work = (
        2 * RHO_S * field(state, t, "nuCoh.particles") * np.einsum("kab,kab->k", dev, d)
    )
    dense = interior & (alpha > 0.3)
    # the bound decides in some cells, the source in others (a factor 2
    # apart, so that the gradient's round-off cannot swap them)
    assert (dense & (work < 0.5 * source)).sum() > 50
    assert (dense & (source < 0.5 * work)).sum() > 50
    clear = dense & ((work < 0.5 * source) | (source < 0.5 * work))
    expected = DT_PROBE * np.minimum(source, work) / (1.5 * alpha * RHO_S)
    # measured 3.4e-3 (a wrong branch would be a factor 2 off)
    compare(bounded - off, expected, clear, rtol=5e-3)


def test_switch_values_are_checked(foam: Runner, state: Path, tmp_path: Path) -> None:
    case = copy_case(state, tmp_path / "bad")
    set_entry(
        foam, case, TURB, "RAS/kineticTheoryCoeffs/GuCoeffs/dissipationTerm", "sinks"
    )
    proc = foam(["cohesiveTwoPhaseEulerFoam"], cwd=case, log="log.bad", check=False)
    text = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "sinks" in text and "sink" in text and "source" in text, text[-2000:]
    shutil.rmtree(case)
