"""What the tests of the study tool share: the fake solver and template
case of tests/fixtures/studytool (bin/fakeCohesiveFoam, a Python script
that steps in time with sleeps and writes the function-object outputs of
docs/CONVENTIONS.md, in fakeBed), so that nothing needs OpenFOAM and
everything is fast; synthetic outputs of known distributions; and the
checks of a one-line error."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from cohesivefoam import analysis, study

STUDYTOOL = Path(__file__).resolve().parent.parent / "fixtures/studytool"
TEMPLATE = STUDYTOOL / "fakeBed"

FAKE_BIN = STUDYTOOL / "bin"


COHESIVEFOAM = Path(sys.executable).parent / "cohesivefoam"


def interruptible() -> None:
    """Popen's preexec_fn for a tool the test interrupts with SIGINT: the
    default action back.  A shell that starts a job in the background
    (``./Alltest &``) starts it with SIGINT ignored, and Python keeps an
    ignored SIGINT ignored: Ctrl-C would then never reach the tool."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def fake_env(step_sleep: float = 0.0) -> dict[str, str]:
    env = dict(os.environ)
    env["PATH"] = f"{FAKE_BIN}{os.pathsep}{env['PATH']}"
    env["FAKE_STEP_SLEEP"] = str(step_sleep)
    env["WM_PROJECT_DIR"] = env.get("WM_PROJECT_DIR", "/nonexistent-no-foam-needed")
    return env


def rtau_samples(fraction_below_1: float, n: int = 10000) -> np.ndarray:
    rng = np.random.default_rng(7)
    k = round(fraction_below_1 * n)
    below = rng.uniform(0.01, 0.999, size=k)
    above = rng.uniform(1.001, 50.0, size=n - k)
    return np.concatenate([below, above])


def write_table(path: Path, header: str, rows: list[str]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("# " + header + "\n" + "".join(r + "\n" for r in rows))


def synthetic_case(
    root: Path, rtau: np.ndarray, alpha: np.ndarray, bed: tuple[float, ...]
) -> Path:
    """A case whose outputs are histograms of the given samples."""
    case = root / "case"
    (case / "system").mkdir(parents=True)
    (case / "system/controlDict").write_text("application x;\nendTime 1;\n")
    edges = np.array([0.001, 0.01, 0.1, 0.5, 1.0, 2.0, 10.0, 100.0])
    counts, _ = np.histogram(rtau, bins=np.concatenate([[0.0], edges]))
    cdf = np.cumsum(counts) / counts.sum()
    write_table(
        case / "postProcessing/shearYieldRatio/0/RtauCDF.dat",
        "Rtau_upper count CDF",
        [f"{u:g} {c} {f:.9g}" for u, c, f in zip(edges, counts, cdf, strict=True)],
    )
    a_edges = np.round(np.arange(1, 33) * 0.02, 2)
    a_counts, _ = np.histogram(alpha, bins=np.concatenate([[0.0], a_edges]))
    a_cdf = np.cumsum(a_counts) / a_counts.sum()
    write_table(
        case / "postProcessing/bedStatistics/0/alphaCDF.dat",
        "alpha_upper count CDF",
        [
            f"{u:.2f} {c} {f:.9g}"
            for u, c, f in zip(a_edges, a_counts, a_cdf, strict=True)
        ],
    )
    write_table(
        case / "postProcessing/bedStatistics/0/bedStatistics.dat",
        "time alphaBed alphaEmulsion meanSolidsSpeed tensileToCompressive",
        [
            f"0.5 {' '.join(f'{v:g}' for v in bed)}",
            f"1 {' '.join(f'{v:g}' for v in bed)}",
        ],
    )
    return case


def read_csv(path: Path) -> dict[str, dict[str, str]]:
    with path.open() as f:
        return {row["name"]: row for row in csv.DictReader(f)}


def fake_runs(case: Path) -> list[str]:
    return (case / "fake-runs.txt").read_text().split("\n")[:-1]


def wait_for(predicate: object, timeout: float) -> None:
    assert callable(predicate)
    t0 = time.monotonic()
    while not predicate():
        if time.monotonic() - t0 > timeout:
            raise AssertionError("timed out waiting")
        time.sleep(0.02)


def plot_study(tmp_path: Path) -> Path:
    """A study directory with records (zero values included) and CDFs."""
    study_dir = tmp_path / "study"
    records = []
    regime_of = {
        (0, 0): "bubbling",
        (48, 0.01): "bubbling",
        (960, 0.05): "bubblingClustering",
        (3840, 0.01): "bubblelessExpansion",
    }
    for u in (2.0, 5.0):
        for (nbo, a), regime in regime_of.items():
            point = study.Point(nbo, a, u)
            case = study_dir / point.name
            rng = np.random.default_rng(int(nbo))
            synthetic_case(
                case,
                rtau_samples(0.5),
                rng.uniform(0.3, 0.6, 500),
                (0.45, 0.55, 0.05, 0.1),
            )
            rec = study.point_record(
                point,
                "done",
                "",
                case / "case",
                analysis.CaseResult(
                    regime=regime,
                    Theta_mean=1e-3 * (1 + nbo / 1000),
                    variance_axial=2e-3,
                    variance_lateral=1e-3,
                ),
            )
            records.append(rec)
    records[-1]["status"] = "failed"
    study.write_reports(study_dir, records, {})
    return study_dir


def regime_map(
    tmp_path: Path,
    *extra: str,
    nbo: str = "48",
    template: Path = TEMPLATE,
    study_dir: str = "regimeMap",
    env_extra: dict[str, str] | None = None,
    step_sleep: float = 0.0,
) -> subprocess.CompletedProcess[str]:
    env = fake_env(step_sleep)
    env.update(env_extra or {})
    return subprocess.run(
        [
            str(COHESIVEFOAM),
            "regime-map",
            "--nbo",
            nbo,
            "--alpha-coh1",
            "0.01",
            "--template",
            str(template),
            "--study-dir",
            study_dir,
            "--progress",
            "plain",
            *extra,
        ],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


def one_line_error(proc: subprocess.CompletedProcess[str], *words: str) -> None:
    """Exit status 2, one line on stderr naming the words, no traceback."""
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stderr, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("cohesivefoam: error:"), lines
    for word in words:
        assert word in lines[0], lines[0]
