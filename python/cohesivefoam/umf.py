"""Minimum fluidisation velocity from a sweep of superficial gas velocities.

Each run of the sweep (tutorials/cohesiveFluidisedBed/umf) writes the
area-averaged pressure at the distributor and at the top (surfaceFieldValue
function objects ``pInlet`` and ``pOutlet``).  The bed pressure drop, their
difference averaged over the end of the run, rises linearly with the gas
velocity while the bed is packed and stays at the bed weight per unit area
once it is fluidised.  u_mf is where the two lines
meet: the plateau is the mean of the points within ``plateau_tol`` of the
highest pressure drop, the packed-bed line the least-squares line through the
origin of the points below ``packed_fraction`` of the plateau.  The points in
between (a two-fluid bed loosens before it fluidises, so the rise bends) are
on neither line.

    cohesivefoam umf [--window 0.5] [--reference 1.73e-2]
        [--plateau-tol 0.05] [--packed-fraction 0.5]
        [--bed-weight PA] [--table umf.dat] U1=CASE1 U2=CASE2 ...

(``python -m cohesivefoam.umf`` runs the same.)
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: u_mf of the non-cohesive powder found by Askarishahi et al. (2022), Table 5
STUDY_UMF = 1.73e-2


@dataclass(frozen=True)
class SweepPoint:
    """The time-averaged bed pressure drop of one run."""

    u: float  #: superficial gas velocity [m/s]
    dp: float  #: mean p(inlet) - p(outlet) over the window [Pa]
    dp_std: float  #: its standard deviation over the window [Pa]
    t_end: float  #: the last time written [s]


@dataclass(frozen=True)
class UmfFit:
    """The packed-bed line dp = slope*u and the plateau dp = plateau."""

    slope: float  #: [Pa s/m]
    plateau: float  #: [Pa]
    packed: tuple[float, ...]  #: velocities of the points on the line
    fluidised: tuple[float, ...]  #: velocities of the points on the plateau

    @property
    def umf(self) -> float:
        return self.plateau / self.slope


def read_surface_field_value(path: Path) -> np.ndarray:
    """Columns (time, value) of a surfaceFieldValue.dat of one field."""
    data = np.loadtxt(path, comments="#", ndmin=2)
    if data.shape[1] < 2:
        raise ValueError(f"{path}: expected a time and a value column")
    return data[:, :2]


def _latest_file(case: Path, name: str) -> Path:
    """postProcessing/<name>/<startTime>/surfaceFieldValue.dat; a restarted
    run has several start times: the latest is taken."""
    files = sorted(
        (case / "postProcessing" / name).glob("*/surfaceFieldValue.dat"),
        key=lambda p: float(p.parent.name),
    )
    if not files:
        raise FileNotFoundError(f"no postProcessing/{name} output in {case}")
    return files[-1]


def pressure_drop(case: Path, u: float, window: float) -> SweepPoint:
    """Mean bed pressure drop over the last ``window`` fraction of the run."""
    if not 0 < window <= 1:
        raise ValueError("window must be in (0, 1]")
    p_in = read_surface_field_value(_latest_file(case, "pInlet"))
    p_out = read_surface_field_value(_latest_file(case, "pOutlet"))
    n = min(len(p_in), len(p_out))
    if n == 0:
        raise ValueError(f"{case}: empty pressure output")
    t = p_in[:n, 0]
    dp = p_in[:n, 1] - p_out[:n, 1]
    t_end = float(t[-1])
    keep = t >= (1 - window) * t_end
    return SweepPoint(
        u=u,
        dp=float(dp[keep].mean()),
        dp_std=float(dp[keep].std()),
        t_end=t_end,
    )


def fit_umf(
    points: Sequence[SweepPoint],
    plateau_tol: float = 0.05,
    packed_fraction: float = 0.5,
) -> UmfFit:
    """The packed-bed line and the plateau of a sweep, and where they meet.

    plateau_tol: the plateau is the mean of the points within this fraction
    of the highest pressure drop (project choice 5 %).
    packed_fraction: the packed-bed line is fitted to the points below this
    fraction of the plateau (project choice 1/2), or to the slowest point if
    none is.
    """
    pts = sorted(points, key=lambda p: p.u)
    if len(pts) < 2:
        raise ValueError("need at least two velocities")
    u = np.array([p.u for p in pts])
    dp = np.array([p.dp for p in pts])
    on_plateau = dp >= (1 - plateau_tol) * dp.max()
    plateau = float(dp[on_plateau].mean())
    on_line = (dp <= packed_fraction * plateau) & ~on_plateau
    if not on_line.any():
        on_line = np.zeros_like(on_plateau)
        on_line[0] = True
    if on_line[0] and on_plateau[0]:
        raise ValueError("the pressure drop does not rise with the velocity")
    slope = float(u[on_line] @ dp[on_line] / (u[on_line] @ u[on_line]))
    if slope <= 0:
        raise ValueError("the pressure drop does not rise with the velocity")
    return UmfFit(
        slope=slope,
        plateau=plateau,
        packed=tuple(float(x) for x in u[on_line]),
        fluidised=tuple(float(x) for x in u[on_plateau]),
    )


def deviation_percent(value: float, reference: float) -> float:
    return 100.0 * (value - reference) / reference


def write_table(
    path: Path,
    points: Sequence[SweepPoint],
    fit: UmfFit,
    reference: float,
    bed_weight: float | None,
) -> None:
    lines = [
        "# Bed pressure drop versus superficial gas velocity",
        f"# u_mf {fit.umf:.6g} m/s (study {reference:.6g} m/s,"
        f" deviation {deviation_percent(fit.umf, reference):+.1f} %)",
        f"# packed-bed slope {fit.slope:.6g} Pa s/m, plateau {fit.plateau:.6g} Pa"
        + (f", bed weight {bed_weight:.6g} Pa" if bed_weight is not None else ""),
        "# branch: 1 packed-bed line, 2 plateau, 0 neither (transition)",
        "# u dp dp_std u_by_umf_study t_end branch",
    ]
    for p in sorted(points, key=lambda p: p.u):
        branch = 1 if p.u in fit.packed else 2 if p.u in fit.fluidised else 0
        lines.append(
            f"{p.u:.6g} {p.dp:.6g} {p.dp_std:.6g} {p.u / reference:.4g}"
            f" {p.t_end:.6g} {branch}"
        )
    path.write_text("\n".join(lines) + "\n")


def _parse_run(text: str) -> tuple[float, Path]:
    u, sep, case = text.partition("=")
    if not sep:
        raise argparse.ArgumentTypeError(f"expected U=CASE, got {text!r}")
    return float(u), Path(case)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``cohesivefoam umf``."""
    parser.add_argument("runs", nargs="+", type=_parse_run, metavar="U=CASE")
    parser.add_argument(
        "--window",
        type=float,
        default=0.5,
        help="averaged fraction at the end of each run (default 0.5)",
    )
    parser.add_argument("--reference", type=float, default=STUDY_UMF)
    parser.add_argument("--plateau-tol", type=float, default=0.05)
    parser.add_argument("--packed-fraction", type=float, default=0.5)
    parser.add_argument("--bed-weight", type=float, default=None)
    parser.add_argument("--table", type=Path, default=Path("umf.dat"))


def run(args: argparse.Namespace) -> int:
    """Fit u_mf to the sweep, write the table and print the result."""
    points = [pressure_drop(case, u, args.window) for u, case in args.runs]
    fit = fit_umf(points, args.plateau_tol, args.packed_fraction)
    write_table(args.table, points, fit, args.reference, args.bed_weight)

    print(f"{'u [m/s]':>10} {'dp [Pa]':>10} {'std [Pa]':>10}  branch")
    for p in sorted(points, key=lambda p: p.u):
        branch = (
            "packed"
            if p.u in fit.packed
            else "plateau"
            if p.u in fit.fluidised
            else "transition"
        )
        print(f"{p.u:10.4g} {p.dp:10.4g} {p.dp_std:10.3g}  {branch}")
    print(f"packed-bed slope {fit.slope:.4g} Pa s/m, plateau {fit.plateau:.4g} Pa")
    if args.bed_weight is not None:
        print(f"bed weight per area {args.bed_weight:.4g} Pa")
    print(
        f"u_mf = {fit.umf:.4g} m/s (study: {args.reference:.4g} m/s,"
        f" deviation {deviation_percent(fit.umf, args.reference):+.1f} %)"
    )
    print(f"table: {args.table}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    from cohesivefoam.cli import main as cli_main

    return cli_main(["umf", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    raise SystemExit(main())
