#!/usr/bin/env python3
"""Bad inputs, faults and interruptions of the study tool, tallied.

    .venv/bin/python tests/studytool/tally.py [-v]

Each case runs ``cohesivefoam`` (on the fake solver and template of
tests/studytool) in a scratch directory and is judged:

- error: exit status non-zero, one line ``cohesivefoam: error: ...`` (or
  argparse's usage error), no traceback;
- handled: the right outcome without an error (e.g. a resume that skips a
  cut time directory, a CSV that lists every point);
- crash: a Python traceback;
- silent: accepted although wrong, or data lost, without a word.

Run it with another checkout's package first on PYTHONPATH to tally that
one (the "before" column of issue 14's note).
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

HERE = Path(__file__).resolve().parent
TEMPLATE = HERE / "fakeBed"
TOOL = [sys.executable, "-m", "cohesivefoam.cli"]

Result = subprocess.CompletedProcess[str]


def env(sleep: float = 0.0) -> dict[str, str]:
    e = dict(os.environ)
    e["PATH"] = f"{HERE / 'bin'}{os.pathsep}{e['PATH']}"
    e["FAKE_STEP_SLEEP"] = str(sleep)
    e.setdefault("WM_PROJECT_DIR", "/nonexistent-no-foam-needed")
    return e


def run(cwd: Path, *args: str, template: Path = TEMPLATE, **kw: str) -> Result:
    argv = [*TOOL, *args]
    if args and args[0] == "regime-map":
        argv += ["--progress", "plain"]
        if "--template" not in args:
            argv += ["--template", str(template)]
        if "--nbo" not in args:
            argv += ["--nbo", "48"]
        if "--alpha-coh1" not in args:
            argv += ["--alpha-coh1", "0.01"]
    e = env()
    e.update(kw)
    try:
        return subprocess.run(
            argv, cwd=cwd, env=e, capture_output=True, text=True, timeout=60,
            check=False,
        )  # fmt: skip
    except subprocess.TimeoutExpired:
        # accepted, and never ends (an infinite end time): end what it left
        end_processes_in(cwd)
        return subprocess.CompletedProcess(argv, 0, "", "(timed out: accepted)")


def end_processes_in(root: Path) -> None:
    for p in Path("/proc").iterdir():
        if not p.name.isdigit():
            continue
        try:
            cwd = Path(os.readlink(p / "cwd"))
        except OSError:
            continue
        if cwd == root or root in cwd.parents:
            try:
                os.kill(int(p.name), signal.SIGKILL)
            except ProcessLookupError:
                pass


def judge(proc: Result, wrong: bool = False) -> str:
    """error | crash | silent from a run that should have been refused."""
    if "Traceback" in proc.stderr:
        return "crash"
    if proc.returncode != 0:
        lines = proc.stderr.strip().splitlines()
        if lines and ("error:" in lines[-1]) and len(lines) <= 3:
            return "error"
        return "silent" if wrong else "error"
    return "silent"


def refused(*args: str) -> Callable[[Path], str]:
    def case(tmp: Path) -> str:
        proc = run(tmp, "regime-map", *args)
        return judge(proc)

    return case


def csv_rows(path: Path) -> dict[str, dict[str, str]]:
    with path.open() as f:
        return {r["name"]: r for r in csv.DictReader(f)}


# -- cases that need a setup ------------------------------------------------


def names_collide(tmp: Path) -> str:
    proc = run(tmp, "regime-map", "--nbo", "960,960.0001", "--end-time", "0.25")
    if proc.returncode == 2:
        return judge(proc)
    if "Traceback" in proc.stderr:
        return "crash"
    rows = csv_rows(tmp / "regimeMap/regime-map.csv")
    return "handled" if len(rows) == 2 else "silent"


def parameters_outside(tmp: Path) -> str:
    outside = tmp / "params"
    shutil.copy(TEMPLATE / "constant/cohesionParameters", outside)
    before = outside.read_bytes()
    proc = run(tmp, "regime-map", "--parameters-file", str(outside))
    if outside.read_bytes() != before:
        return "silent"
    return judge(proc)


def parameters_relative_escape(tmp: Path) -> str:
    outside = tmp / "params"
    shutil.copy(TEMPLATE / "constant/cohesionParameters", outside)
    before = outside.read_bytes()
    rel = os.path.relpath(outside, TEMPLATE)
    proc = run(tmp, "regime-map", "--parameters-file", rel)
    if outside.read_bytes() != before:
        return "silent"
    return judge(proc)


def parameters_symlink(tmp: Path) -> str:
    outside = tmp / "params"
    shutil.copy(TEMPLATE / "constant/cohesionParameters", outside)
    before = outside.read_bytes()
    tpl = tmp / "tpl"
    shutil.copytree(TEMPLATE, tpl)
    (tpl / "constant/cohesionParameters").unlink()
    (tpl / "constant/cohesionParameters").symlink_to(outside)
    proc = run(
        tmp, "regime-map", "--nbo", "48,3840", "--end-time", "0.25", template=tpl
    )
    if outside.read_bytes() != before:
        return "silent"
    return "handled" if proc.returncode == 0 else judge(proc)


def inside_template(tmp: Path) -> str:
    tpl = tmp / "tpl"
    shutil.copytree(TEMPLATE, tpl)
    proc = run(tmp, "regime-map", "--study-dir", "tpl/s", template=tpl)
    deep = sum(1 for _ in tpl.rglob("constant"))
    return "silent" if deep > 3 and proc.returncode == 0 else judge(proc, wrong=True)


def file_as(where: str, *args: str) -> Callable[[Path], str]:
    def case(tmp: Path) -> str:
        (tmp / where).write_text("")
        return judge(run(tmp, *args))

    return case


def corrupt_manifest(tmp: Path) -> str:
    (tmp / "regimeMap").mkdir()
    (tmp / "regimeMap/study.json").write_text("{not json")
    return judge(run(tmp, "regime-map"))


def other_template_manifest(tmp: Path) -> str:
    (tmp / "regimeMap").mkdir()
    (tmp / "regimeMap/study.json").write_text(
        json.dumps({"settings": {"template": "/elsewhere"}, "points": {}})
    )
    return judge(run(tmp, "regime-map"))


def background_tool(tmp: Path, ready: str) -> tuple[subprocess.Popen[bytes], Path]:
    """A first tool on one point, in the background, once its case holds
    ``ready`` (or after 60 s); the case."""
    first = subprocess.Popen(
        [*TOOL, "regime-map", "--nbo", "48", "--alpha-coh1", "0.01", "--template",
         str(TEMPLATE), "--end-time", "5", "--progress", "plain"],
        cwd=tmp, env=env(0.1), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )  # fmt: skip
    case = tmp / "regimeMap/NBo48_aCoh0.01_u5"
    t0 = time.monotonic()
    while not (case / ready).exists() and time.monotonic() - t0 < 60:
        time.sleep(0.05)
    return first, case


def second_tool(tmp: Path) -> str:
    first, case = background_tool(tmp, "fake-runs.txt")
    try:
        proc = run(tmp, "regime-map", "--end-time", "5")
    finally:
        first.send_signal(signal.SIGINT)
        first.wait(60)
    runs = (case / "fake-runs.txt").read_text().splitlines()
    if len(runs) > 1 and proc.returncode != 2:
        return "silent"  # a second solver in the same case
    return judge(proc)


def running(pid: int) -> bool:
    """Alive and not a zombie (a reaped-later child of a dead parent)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


def killed_tool(tmp: Path) -> str:
    first, case = background_tool(tmp, "0.25")
    first.kill()
    first.wait(60)
    pid_file = case / "fake-pid"
    orphan = int(pid_file.read_text()) if pid_file.is_file() else None
    if orphan is None:  # the old fake has no pid file: find it
        for p in Path("/proc").iterdir():
            if p.name.isdigit():
                try:
                    if (
                        os.readlink(p / "cwd") == str(case)
                        and "fakeCohesive" in (p / "cmdline").read_text()
                    ):
                        orphan = int(p.name)
                except OSError:
                    continue
    proc = run(tmp, "regime-map", "--end-time", "5")
    still = orphan is not None and running(orphan)
    if orphan is not None:
        try:
            os.kill(orphan, signal.SIGKILL)
        except ProcessLookupError:
            pass
    if still:
        return "silent"
    return "handled" if proc.returncode == 0 else judge(proc)


def partial_time(retry: bool) -> Callable[[Path], str]:
    def case(tmp: Path) -> str:
        run(tmp, "regime-map", "--end-time", "0.5")
        c = tmp / "regimeMap/NBo48_aCoh0.01_u5"
        (c / "0.75").mkdir()
        (c / "0.75/alpha.particles").write_text("cut")
        if retry:
            m = json.loads((tmp / "regimeMap/study.json").read_text())
            m["points"][c.name]["status"] = "failed"
            (tmp / "regimeMap/study.json").write_text(json.dumps(m))
        proc = run(tmp, "regime-map", "--end-time", "1", *(["--retry-failed"] * retry))
        if "Traceback" in proc.stderr:
            return "crash"
        return "handled" if proc.returncode == 0 else "silent"

    return case


def lost_state(tmp: Path) -> str:
    drift = {"FAKE_F_DRIFT": "0.5", "FAKE_REGIME_DAT": "1"}
    run(tmp, "regime-map", "--end-time", "1", "--study-dir", "ref", **drift)
    run(tmp, "regime-map", "--end-time", "0.5", **drift)
    c = tmp / "regimeMap/NBo48_aCoh0.01_u5"
    state = c / "0.5/uniform/functionObjects/functionObjectProperties"
    if state.is_file():
        state.unlink()
    else:  # the old fake writes no state: drop the time's uniform/time instead
        (c / "0.5/uniform").mkdir(parents=True, exist_ok=True)
    proc = run(tmp, "regime-map", "--end-time", "1", **drift)
    if "Traceback" in proc.stderr:
        return "crash"

    def f(study_dir: str) -> float:
        data = json.loads((tmp / study_dir / "regime-map.json").read_text())
        return float(data["points"][0]["F_Rtau_lt_1"])

    return "handled" if abs(f("ref") - f("regimeMap")) < 1e-9 else "silent"


def subset_rerun(tmp: Path) -> str:
    run(tmp, "regime-map", "--nbo", "48,3840", "--end-time", "0.25")
    proc = run(tmp, "regime-map", "--nbo", "3840", "--end-time", "0.25")
    if "Traceback" in proc.stderr:
        return "crash"
    ok = len(csv_rows(tmp / "regimeMap/regime-map.csv")) == 2
    return "handled" if ok else "silent"


def shorter_end(tmp: Path) -> str:
    drift = {"FAKE_F_DRIFT": "0.5"}
    run(tmp, "regime-map", "--end-time", "1", **drift)
    proc = run(tmp, "regime-map", "--end-time", "0.5", **drift)
    if proc.returncode == 2:
        return judge(proc)
    rows = csv_rows(tmp / "regimeMap/regime-map.csv")
    row = rows["NBo48_aCoh0.01_u5"]
    return "handled" if row.get("end_time") == "0.5" else "silent"


def umask_mode(tmp: Path) -> str:
    old = os.umask(0o022)
    try:
        run(tmp, "regime-map", "--end-time", "0.25")
    finally:
        os.umask(old)
    mode = (tmp / "regimeMap/regime-map.csv").stat().st_mode & 0o777
    return "handled" if mode == 0o644 else "silent"


def synthetic_case(tmp: Path) -> Path:
    case = tmp / "case"
    (case / "system").mkdir(parents=True)
    (case / "system/controlDict").write_text("application x;\nendTime 1;\n")
    d = case / "postProcessing/shearYieldRatio/0"
    d.mkdir(parents=True)
    (d / "F.dat").write_text("# time F_Rtau_lt_1 nSamples\n0.1 0.5 10\n0.2 0.5 10\n")
    return case


def binary_regime(tmp: Path) -> str:
    case = synthetic_case(tmp)
    d = case / "postProcessing/fluidizationRegime/0"
    d.mkdir(parents=True)
    (d / "regime.dat").write_bytes(b"\x00\xff\xfe\x01")
    proc = run(tmp, "summary", str(case))
    if "Traceback" in proc.stderr:
        return "crash"
    return "handled" if "binary" in proc.stdout else "silent"


def corrupt_rows(tmp: Path) -> str:
    case = synthetic_case(tmp)
    f = case / "postProcessing/shearYieldRatio/0/F.dat"
    f.write_text(f.read_text() + "0.3 0.5\n0.4 zz 10\n0.5 0.5 10\n")
    proc = run(tmp, "summary", str(case))
    if "Traceback" in proc.stderr:
        return "crash"
    return "handled" if "2 corrupt rows" in proc.stdout else "silent"


def plots_dir_is_file(tmp: Path) -> str:
    run(tmp, "regime-map", "--end-time", "0.25")
    (tmp / "regimeMap/plots").write_text("")
    return judge(run(tmp, "plot", "regimeMap"))


CASES: list[tuple[str, Callable[[Path], str]]] = [
    ("--end-time -1", refused("--end-time", "-1")),
    ("--end-time 0", refused("--end-time", "0")),
    ("--end-time nan", refused("--end-time", "nan")),
    ("--end-time inf", refused("--end-time", "inf")),
    ("--end-time abc", refused("--end-time", "abc")),
    ("--average-from -1", refused("--average-from", "-1")),
    ("--average-from after the end", refused("--end-time", "1", "--average-from", "2")),
    ("--average-from nan", refused("--average-from", "nan")),
    ("--f-clustering nan", refused("--f-clustering", "nan")),
    ("--f-yield -3", refused("--f-yield", "-3")),
    ("--f-yield 2", refused("--f-yield", "2")),
    ("--f-clustering above --f-yield", refused("--f-clustering", "0.99")),
    ("--still-speed -1", refused("--still-speed", "-1")),
    ("--tensile-dominance inf", refused("--tensile-dominance", "inf")),
    ("--bed-alpha-min 1.5", refused("--bed-alpha-min", "1.5")),
    ("--nbo -1", refused("--nbo", "-1")),
    ("--nbo empty", refused("--nbo", "")),
    ("--nbo 1:2 (bad range)", refused("--nbo", "1:2")),
    ("--alpha-coh1 nan", refused("--alpha-coh1", "nan")),
    ("--u-ratio 0:1:0", refused("--u-ratio", "0:1:0")),
    ("--nbo 960,960.0001 (same name)", names_collide),
    ("--entry-names with two names", refused("--entry-names", "N_Bo,alphaCoh1")),
    ("--entry-names typo", refused("--entry-names", "N_BO,alphaCoh1,UbyUmf")),
    ("--parameters-file absolute outside", parameters_outside),
    ("--parameters-file ../ outside", parameters_relative_escape),
    ("--parameters-file missing", refused("--parameters-file", "constant/nope")),
    ("template parameters linked outside", parameters_symlink),
    ("--template missing", refused("--template", "/nonexistent")),
    ("--study-dir inside the template", inside_template),
    ("--study-dir with a space", refused("--study-dir", "my study")),
    ("--study-dir unwritable (/sys)", refused("--study-dir", "/sys/cohesivefoam")),
    ("--study-dir is a file", file_as("f", "regime-map", "--study-dir", "f")),
    ("--max-parallel 0", refused("--max-parallel", "0")),
    ("--ranks-per-point 0", refused("--ranks-per-point", "0")),
    ("--ranks-per-point 3, 2 cores", refused("--ranks-per-point", "3", "--cores", "2")),
    ("--ranks-per-point 2, serial template", refused("--ranks-per-point", "2")),
    ("--cores 0", refused("--cores", "0")),
    ("study.json not JSON", corrupt_manifest),
    ("study.json of another template", other_template_manifest),
    ("second tool on the same study", second_tool),
    ("SIGKILL of the tool, rerun", killed_tool),
    ("partial latest time, rerun", partial_time(False)),
    ("partial latest time, --retry-failed", partial_time(True)),
    ("lost function-object state on resume", lost_state),
    ("rerun of a subset: the CSV", subset_rerun),
    ("rerun with a shorter --end-time", shorter_end),
    ("umask 022: result file mode", umask_mode),
    ("summary: binary regime.dat", binary_regime),
    ("summary: corrupt F.dat rows", corrupt_rows),
    ("summary: not a case", lambda tmp: judge(run(tmp, "summary", str(tmp)))),
    ("plot: no study", lambda tmp: judge(run(tmp, "plot", str(tmp)))),
    ("plot: plots/ is a file", plots_dir_is_file),
    ("pictures: --out under a file",
     file_as("f", "pictures", str(TEMPLATE), "--out", "f/x")),
]  # fmt: skip


def main() -> int:
    verbose = "-v" in sys.argv
    tally: dict[str, int] = {}
    for name, case in CASES:
        with tempfile.TemporaryDirectory(
            prefix="cf-tally-", ignore_cleanup_errors=True
        ) as d:
            try:
                outcome = case(Path(d))
            except Exception as err:  # noqa: BLE001 - a broken case is a crash
                outcome = f"crash ({type(err).__name__})"
            end_processes_in(Path(d))
        tally[outcome.split()[0]] = tally.get(outcome.split()[0], 0) + 1
        if verbose:
            print(f"{outcome:10} {name}")
    print(
        f"tried {len(CASES)}: "
        + ", ".join(
            f"{k} {tally.get(k, 0)}" for k in ("error", "handled", "crash", "silent")
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
