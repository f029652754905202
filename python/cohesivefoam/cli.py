"""Command-line entry point ``cohesivefoam``.

cohesivefoam regime-map --nbo 48,960,3840 --alpha-coh1 0.01,0.05 --u-ratio 5
cohesivefoam plot regimeMap
cohesivefoam chart regimeMap
cohesivefoam summary regimeMap/NBo960_aCoh0.05_u5
cohesivefoam pictures run/liBed2D
cohesivefoam umf 0.0087=cases/UbyUmf0.5 0.0346=cases/UbyUmf2
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from cohesivefoam import switches
from cohesivefoam.runner import MIN_CELLS_PER_RANK
from cohesivefoam.study import (
    DEFAULT_ENTRIES,
    DEFAULT_TEMPLATE,
    PARAMETERS_FILE,
    StudyError,
)
from cohesivefoam.switches import KNOWN as KNOWN_SWITCHES


def _values(text: str) -> list[float]:
    from cohesivefoam.study import parse_values

    try:
        return parse_values(text)
    except StudyError as err:
        raise argparse.ArgumentTypeError(str(err)) from None


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {value}")
    return value


def _check_out_dir(out: Path) -> None:
    """--out can be created: its nearest existing ancestor is a writable
    directory (checked before the case is read, so no work is lost)."""
    probe = out.absolute()
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    if not probe.is_dir():
        raise StudyError(f"--out {out}: {probe} is not a directory")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise StudyError(f"--out {out}: {probe} is not writable")


def _regime_map_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "regime-map",
        help="run a (N_Bo, alpha_coh,1, u/u_mf) sweep and classify every point",
        description="Clone one case per point, run them concurrently (resumable: "
        "rerun the same command to continue), classify each point and write "
        "regime-map.csv and regime-map.json. Values: comma-separated numbers "
        "or ranges start:stop:count[:log].",
    )
    p.add_argument(
        "--nbo", type=_values, required=True, help="N_Bo values, e.g. 48,960,3840"
    )
    p.add_argument(
        "--alpha-coh1",
        type=_values,
        required=True,
        help="alpha_coh,1 values, e.g. 0,0.01,0.05 or 1e-2:10:4:log",
    )
    p.add_argument(
        "--u-ratio", type=_values, default=[5.0], help="u/u_mf values (default 5)"
    )
    p.add_argument(
        "--dp",
        type=_values,
        help="particle diameters [m], e.g. 1e-4,148e-6 (default: the template's); "
        "u_mf follows Wen & Yu (1966) scaled to the template's u_mf",
    )
    p.add_argument(
        "--fixed-cohesion-force",
        action="store_true",
        help="with --dp: keep the cohesive force F_coh,max of the template's "
        "diameter (N_Bo scales with d_p^-3) instead of N_Bo",
    )
    p.add_argument(
        "--switch",
        dest="switches",
        action="append",
        default=[],
        metavar="NAME=V1,V2",
        help="also sweep a model switch (repeatable: the product of all): a "
        "known reading by name, "
        + ", ".join(KNOWN_SWITCHES)
        + ", or any entry as FILE:KEY/KEY=V1,V2 (e.g. "
        "constant/turbulenceProperties.particles:RAS/kineticTheoryCoeffs/maxNut"
        "=1000,1); each point's name and the switches column say its values",
    )
    p.add_argument(
        "--template",
        type=Path,
        default=DEFAULT_TEMPLATE,
        help=f"template case (default {DEFAULT_TEMPLATE})",
    )
    p.add_argument(
        "--parameters-file",
        default=PARAMETERS_FILE,
        help=f"template file with the parameters (default {PARAMETERS_FILE})",
    )
    p.add_argument(
        "--entry-names",
        default=",".join(DEFAULT_ENTRIES),
        help="names of the N_Bo, alpha_coh,1 and u/u_mf entries in the parameters "
        f"file (default {','.join(DEFAULT_ENTRIES)})",
    )
    p.add_argument(
        "--end-time",
        type=float,
        help="endTime of every point (default: the template's)",
    )
    p.add_argument(
        "--average-from",
        type=float,
        help="averaging window start for the classification (default: all samples)",
    )
    p.add_argument(
        "--study-dir",
        type=Path,
        default=Path("regimeMap"),
        help="study directory (default regimeMap)",
    )
    p.add_argument(
        "--max-parallel",
        type=_positive_int,
        help="at most this many points at once (default: as the layout chooses)",
    )
    p.add_argument(
        "--cores",
        type=_positive_int,
        help="cores to use (default: the cores this process may run on)",
    )
    p.add_argument(
        "--ranks-per-point",
        "--ranks",
        dest="ranks",
        type=_positive_int,
        help="MPI ranks per point, 1 to --cores (default: chosen from the points, "
        "the cores and the mesh: points concurrently when there are at least as "
        "many points as cores, else floor(cores / points) ranks per point, at "
        f"most one per {MIN_CELLS_PER_RANK} cells; the choice is printed)",
    )
    p.add_argument(
        "--retry-failed",
        action="store_true",
        help="run failed points again (default: keep them failed)",
    )
    p.add_argument(
        "--progress",
        choices=("auto", "live", "plain"),
        default="auto",
        help="live display (terminal) or one line per event (default: auto)",
    )
    p.add_argument("--slurm", action="store_true", help="submit each point with sbatch")
    p.add_argument("--partition", help="Slurm partition (--slurm)")
    p.add_argument(
        "--time", dest="time_limit", help="Slurm time limit, e.g. 12:00:00 (--slurm)"
    )
    p.add_argument(
        "--sbatch-arg",
        action="append",
        default=[],
        help="extra sbatch argument (repeatable, --slurm)",
    )
    th = p.add_argument_group(
        "regime thresholds: the fluidizationRegime entries (used when a case "
        "has no regime.dat)"
    )
    from cohesivefoam.regimes import Thresholds

    for name, value in Thresholds().as_dict().items():
        th.add_argument(
            f"--{name.replace('_', '-')}",
            dest=f"th_{name}",
            type=float,
            default=value,
            help=f"(default {value:g})",
        )


def _run_regime_map(args: argparse.Namespace) -> int:
    from cohesivefoam.regimes import ThresholdError, Thresholds
    from cohesivefoam.runner import RunOptions, SlurmOptions, StudySettings, run_study
    from cohesivefoam.study import make_points

    try:
        thresholds = Thresholds(
            **{k[3:]: v for k, v in vars(args).items() if k.startswith("th_")}
        )
    except ThresholdError as err:
        flag = "--" + err.name.replace("_", "-")
        raise StudyError(f"{flag}: {err}") from None
    if args.cores is not None and args.ranks is not None and args.ranks > args.cores:
        raise StudyError(
            f"--ranks-per-point {args.ranks}: valid is 1 to --cores ({args.cores})"
        )
    names = tuple(n.strip() for n in args.entry_names.split(","))
    if len(names) != 3 or not all(names):
        raise StudyError(f"--entry-names needs three names, got {args.entry_names!r}")
    try:
        variants = switches.combinations(args.switches)
        switches.check_template(args.template, variants, args.parameters_file)
    except switches.SwitchError as err:
        raise StudyError(str(err)) from None
    points = make_points(args.nbo, args.alpha_coh1, args.u_ratio, variants)
    if args.fixed_cohesion_force and args.dp is None:
        raise StudyError("--fixed-cohesion-force needs --dp")
    if args.dp is not None:
        from cohesivefoam.chart import diameter_points, read_material

        points = diameter_points(
            points,
            args.dp,
            read_material(args.template),
            args.fixed_cohesion_force,
        )
    settings = StudySettings(
        template=args.template,
        study_dir=args.study_dir,
        points=points,
        end_time=args.end_time,
        average_from=args.average_from,
        parameters_file=args.parameters_file,
        entry_names=(names[0], names[1], names[2]),
        thresholds=thresholds,
    )
    slurm = (
        SlurmOptions(
            partition=args.partition, time=args.time_limit, extra=args.sbatch_arg
        )
        if args.slurm
        else None
    )
    options = RunOptions(
        max_parallel=args.max_parallel,
        ranks=args.ranks,
        cores=args.cores,
        retry_failed=args.retry_failed,
        progress=args.progress,
        slurm=slurm,
    )
    outcome = run_study(settings, options)
    if outcome.interrupted:
        print(
            f"interrupted: the study state is in {args.study_dir / 'study.json'}; "
            "rerun the same command to continue",
            file=sys.stderr,
        )
        return 130
    failed = [r for r in outcome.records if r["status"] == "failed"]
    print(
        f"{len(outcome.records)} points: "
        + ", ".join(f"{n} {s}" for s, n in sorted(outcome.counts.items()))
        + f"; results in {args.study_dir / 'regime-map.csv'} and regime-map.json"
    )
    for r in outcome.records:
        for warning in r.get("warnings") or []:
            print(f"warning: {r['name']}: {warning}", file=sys.stderr)
    for r in failed:
        print(f"FAILED {r['name']}: {r['message']}", file=sys.stderr)
    return 1 if failed else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="cohesivefoam", description="cohesiveFoam study tool"
    )
    parser.add_argument("--version", action="store_true", help="print the version")
    sub = parser.add_subparsers(dest="command")
    _regime_map_parser(sub)
    p_plot = sub.add_parser(
        "plot", help="plot a regime-map study (PNG and SVG in STUDYDIR/plots)"
    )
    p_plot.add_argument("study_dir", type=Path, metavar="STUDYDIR")
    p_table = sub.add_parser(
        "table",
        help="print a study's deciding figures, each average with its standard "
        "error (Markdown or CSV)",
    )
    p_table.add_argument("study_dir", type=Path, metavar="STUDYDIR")
    p_table.add_argument(
        "--format",
        dest="table_format",
        choices=("markdown", "csv"),
        default="markdown",
        help="markdown (default) or csv",
    )
    p_chart = sub.add_parser(
        "chart",
        help="place a study on the fluidization chart of Grace (d*, u*) with "
        "Geldart's groups (PNG, SVG and CSV in STUDYDIR/plots)",
    )
    p_chart.add_argument("study_dir", type=Path, metavar="STUDYDIR")
    p_agg = sub.add_parser(
        "agglomerates",
        help="print one case's agglomerate figures (agglomerates.dat)",
    )
    p_agg.add_argument("case", type=Path, metavar="CASE")
    p_agg.add_argument("--from", dest="start", type=float, help="first sample time [s]")
    p_sum = sub.add_parser("summary", help="print one case's outcome")
    p_sum.add_argument("case", type=Path, metavar="CASE")
    p_sum.add_argument("--average-from", type=float, help="averaging window start")
    p_pic = sub.add_parser(
        "pictures", help="draw one case's pictures (PNG in CASE/pictures)"
    )
    p_pic.add_argument("case", type=Path, metavar="CASE")
    p_pic.add_argument(
        "--out", type=Path, help="output directory (default CASE/pictures)"
    )
    from cohesivefoam import umf

    p_umf = sub.add_parser(
        "umf",
        help="minimum fluidisation velocity of a velocity sweep",
        description=(umf.__doc__ or "").splitlines()[0],
    )
    umf.add_arguments(p_umf)
    args = parser.parse_args(argv)

    if args.version:
        from cohesivefoam import __version__

        print(__version__)
        return 0
    try:
        if args.command == "regime-map":
            return _run_regime_map(args)
        if args.command == "plot":
            from cohesivefoam.study_plots import make_plots

            figures = make_plots(args.study_dir)
            for name in figures:
                print(os.fspath(args.study_dir / "plots" / f"{name}.png"), "(and .svg)")
            return 0
        if args.command == "table":
            from cohesivefoam.study_table import table

            print(table(args.study_dir, args.table_format), end="")
            return 0
        if args.command == "chart":
            from cohesivefoam.chart import make_chart

            for path in make_chart(args.study_dir):
                print(os.fspath(path))
            return 0
        if args.command == "agglomerates":
            from cohesivefoam.agglomerate_stats import figures

            for label, value in figures(args.case, args.start).lines():
                print(f"{label:<24} {value}")
            return 0
        if args.command == "summary":
            from cohesivefoam.summary import format_summary, summary_lines

            if not (args.case / "system/controlDict").is_file():
                raise StudyError(
                    f"{args.case} is not an OpenFOAM case (no system/controlDict)"
                )
            print(format_summary(summary_lines(args.case, args.average_from)))
            return 0
        if args.command == "pictures":
            from cohesivefoam.case_pictures import PicturesError, make_pictures

            if args.out is not None:
                _check_out_dir(args.out)
            try:
                files = make_pictures(args.case, args.out)
            except PicturesError as err:
                raise StudyError(str(err)) from None
            for path in files:
                print(os.fspath(path))
            return 0
        if args.command == "umf":
            try:
                return umf.run(args)
            except ValueError as err:
                raise StudyError(str(err)) from None
    except StudyError as err:
        print(f"cohesivefoam: error: {err}", file=sys.stderr)
        return 2
    except OSError as err:
        # a read-only or full disk, a missing directory: the user's to fix
        where = f": {err.filename}" if err.filename else ""
        print(f"cohesivefoam: error: {err.strerror or err}{where}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    parser.print_help()
    return 0


if __name__ == "__main__":
    sys.exit(main())
