"""``cohesivefoam plot STUDYDIR``: regime map, CDFs and mixing charts.

Everything is drawn from ``STUDYDIR/regime-map.json`` (written by
``cohesivefoam regime-map``) and the points' function-object outputs, and
saved as PNG and SVG under ``STUDYDIR/plots/``.  N_Bo and alpha_coh,1 are on
log axes; a value 0 is drawn one decade below the smallest positive value,
at a tick labelled "0", separated from the rest by an axis break (``//``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

from matplotlib.axes import Axes  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator  # noqa: E402

from cohesivefoam import outputs  # noqa: E402
from cohesivefoam.regimes import REGIMES, UNKNOWN  # noqa: E402
from cohesivefoam.study import read_report  # noqa: E402

LABEL_NBO = r"Bond number $N_\mathrm{Bo}$"
LABEL_ALPHA = r"tensile prefactor $\alpha_\mathrm{coh,1}$"
LABEL_U = r"$u/u_\mathrm{mf}$"

#: marker, colour, legend label of each regime (and of the non-regimes)
STYLE: dict[str, tuple[str, str, str]] = {
    "bubbling": ("o", "tab:blue", "bubbling"),
    "bubblingClustering": ("s", "tab:orange", "bubbling-clustering"),
    "bubblelessExpansion": ("^", "tab:green", "bubble-less expansion"),
    "stationary": ("X", "tab:red", "stationary"),
    "liftedPlug": ("P", "tab:brown", "lifted plug (no regime)"),
    UNKNOWN: ("d", "tab:gray", "unknown"),
    "failed": ("x", "black", "failed"),
    "unfinished": ("+", "tab:purple", "unfinished"),
}

FORMATS = ("png", "svg")


def format_value(x: float) -> str:
    """A value on a tick or in a title: 6 digits (the point names have 12)."""
    return f"{x:g}"


def marker_key(record: dict[str, Any]) -> str:
    status = record.get("status")
    if status == "failed":
        return "failed"
    if status != "done":
        return "unfinished"
    regime = record.get("regime", UNKNOWN)
    return regime if regime in STYLE else UNKNOWN


# ---------------------------------------------------------------------------
# Log axes that show zero


def zero_position(values: Sequence[float]) -> float:
    positive = [v for v in values if v > 0]
    if not positive:
        return 1.0
    return 10.0 ** (math.floor(math.log10(min(positive))) - 1)


def placed(value: float, zero_at: float) -> float:
    return value if value > 0 else zero_at


def log_axis_with_zero(
    ax: Axes, which: str, values: Sequence[float], label: str
) -> float:
    """Log scale with ticks at the studied values; 0 shown at its own tick.

    Returns the position where zero is drawn.
    """
    values = sorted(set(values))
    zero_at = zero_position(values)
    ticks = sorted({placed(v, zero_at) for v in values})
    has_zero = any(v <= 0 for v in values)
    axis = ax.xaxis if which == "x" else ax.yaxis
    (ax.set_xscale if which == "x" else ax.set_yscale)("log")
    (ax.set_xlabel if which == "x" else ax.set_ylabel)(label)
    axis.set_major_locator(FixedLocator(ticks))
    axis.set_minor_locator(NullLocator())

    def fmt(x: float, _pos: int | None = None) -> str:
        if has_zero and math.isclose(x, zero_at):
            return "0"
        return format_value(x)

    axis.set_major_formatter(FuncFormatter(fmt))
    lo, hi = min(ticks), max(ticks)
    (ax.set_xlim if which == "x" else ax.set_ylim)(lo / 2.5, hi * 2.5)
    positive = [v for v in values if v > 0]
    if has_zero and positive:
        brk = math.sqrt(zero_at * min(positive))
        if which == "x":
            ax.axvline(brk, color="0.7", lw=0.8, ls=":", gid="axis-break")
            ax.text(
                brk,
                0,
                "//",
                transform=ax.get_xaxis_transform(),
                ha="center",
                va="center",
                clip_on=False,
                gid="axis-break",
            )
        else:
            ax.axhline(brk, color="0.7", lw=0.8, ls=":", gid="axis-break")
            ax.text(
                0,
                brk,
                "//",
                transform=ax.get_yaxis_transform(),
                ha="center",
                va="center",
                rotation=90,
                clip_on=False,
                gid="axis-break",
            )
    return zero_at


# ---------------------------------------------------------------------------
# Figures


def switches_of(record: dict[str, Any]) -> str:
    """The record's model switches, ``a=x; b=y`` ("" for the template's)."""
    return str(record.get("switches") or "")


def regime_map_figure(records: list[dict[str, Any]]) -> Figure:
    """One panel per u/u_mf and model-switch variant: N_Bo (x) and
    alpha_coh,1 (y), marker per regime."""
    panels = sorted({(float(r["uByUmf"]), switches_of(r)) for r in records}) or [
        (math.nan, "")
    ]
    fig = Figure(figsize=(6.0 * len(panels) + 2.5, 4.6), layout="constrained")
    axes = fig.subplots(1, len(panels), squeeze=False)[0]
    nbo_all = [float(r["N_Bo"]) for r in records]
    alpha_all = [float(r["alphaCoh1"]) for r in records]
    shown: set[str] = set()
    for ax, (u, variant) in zip(axes, panels, strict=True):
        x0 = log_axis_with_zero(ax, "x", nbo_all or [1.0], LABEL_NBO)
        y0 = log_axis_with_zero(ax, "y", alpha_all or [1.0], LABEL_ALPHA)
        title = f"{LABEL_U} = {format_value(u)}"
        ax.set_title(f"{title}\n{variant}" if variant else title, fontsize=9)
        for r in (
            r for r in records if float(r["uByUmf"]) == u and switches_of(r) == variant
        ):
            key = marker_key(r)
            shown.add(key)
            marker, colour, _ = STYLE[key]
            x, y = placed(float(r["N_Bo"]), x0), placed(float(r["alphaCoh1"]), y0)
            ax.scatter([x], [y], marker=marker, color=colour, s=70, zorder=3)
            if r.get("F_Rtau_lt_1") is not None:
                ax.annotate(
                    f"F={r['F_Rtau_lt_1']:.2f}",
                    (x, y),
                    textcoords="offset points",
                    xytext=(6, 6),
                    fontsize=7,
                )
        ax.grid(True, which="major", alpha=0.3)
    keys = [*REGIMES, *(k for k in (UNKNOWN, "failed", "unfinished") if k in shown)]
    handles = [
        Line2D(
            [],
            [],
            ls="",
            marker=STYLE[k][0],
            color=STYLE[k][1],
            markersize=8,
            label=STYLE[k][2],
        )
        for k in keys
    ]
    axes[-1].legend(
        handles=handles, loc="center left", bbox_to_anchor=(1.02, 0.5), title="regime"
    )
    fig.suptitle("Fluidization regime map")
    return fig


def _cdf(case: Path, filename: str, x: str) -> tuple[list[float], list[float]] | None:
    try:
        table = outputs.read_latest(case, filename)
        if table is None or len(table) == 0:
            return None
        return list(table.column(x)), list(table.column("CDF"))
    except (OSError, ValueError):
        return None


def cdf_figure(records: list[dict[str, Any]]) -> Figure:
    """R_tau and eps_s CDFs, one line per point."""
    fig = Figure(figsize=(11, 4.2), layout="constrained")
    ax_r, ax_a = fig.subplots(1, 2)
    for r in records:
        case = Path(r["case"])
        rt = _cdf(case, "RtauCDF.dat", "Rtau_upper")
        if rt is not None:
            xs = [max(v, 1e-12) for v in rt[0]]
            ax_r.plot(xs, rt[1], label=r["name"])
        al = _cdf(case, "alphaCDF.dat", "alpha_upper")
        if al is not None:
            ax_a.plot(al[0], al[1], label=r["name"])
    ax_r.set_xscale("log")
    ax_r.axvline(1.0, color="k", ls="--", lw=0.8)
    ax_r.set_xlabel(r"$R_\tau = \tau_\mathrm{shear}/\tau_\mathrm{yield}$")
    ax_r.set_ylabel("CDF")
    ax_r.set_title(r"CDF of $R_\tau$")
    ax_a.set_xlabel(r"solids fraction $\varepsilon_s$")
    ax_a.set_ylabel("CDF")
    ax_a.set_title(r"CDF of $\varepsilon_s$")
    for ax in (ax_r, ax_a):
        ax.set_ylim(0, 1.02)
        ax.grid(True, alpha=0.3)
        if ax.get_lines() and any(
            line.get_label()[0] != "_" for line in ax.get_lines()
        ):
            ax.legend(fontsize=7)
        else:
            ax.text(0.5, 0.5, "no data", transform=ax.transAxes, ha="center")
    return fig


def _trend_panels(
    fig: Figure,
    records: list[dict[str, Any]],
    series: Sequence[tuple[str, str, str]],
    ylabel: str,
) -> None:
    """Quantities of the finished points against N_Bo (left) and alpha_coh,1
    (right), one line per value of the other parameter and u/u_mf."""
    ax_n, ax_a = fig.subplots(1, 2)
    records = [r for r in records if r.get("status") == "done"]
    nbo_all = [float(r["N_Bo"]) for r in records] or [1.0]
    alpha_all = [float(r["alphaCoh1"]) for r in records] or [1.0]
    x0 = log_axis_with_zero(ax_n, "x", nbo_all, LABEL_NBO)
    a0 = log_axis_with_zero(ax_a, "x", alpha_all, LABEL_ALPHA)
    for ax, xkey, zero_at, other, other_tex in (
        (ax_n, "N_Bo", x0, "alphaCoh1", r"$\alpha_\mathrm{coh,1}$"),
        (ax_a, "alphaCoh1", a0, "N_Bo", r"$N_\mathrm{Bo}$"),
    ):
        groups = sorted(
            {(float(r[other]), float(r["uByUmf"]), switches_of(r)) for r in records}
        )
        for gv, u, variant in groups:
            members = sorted(
                (
                    r
                    for r in records
                    if float(r[other]) == gv
                    and float(r["uByUmf"]) == u
                    and switches_of(r) == variant
                ),
                key=lambda r: float(r[xkey]),
            )
            for attr, style, what in series:
                pts = [(placed(float(r[xkey]), zero_at), r.get(attr)) for r in members]
                pts = [(x, y) for x, y in pts if y is not None]
                if not pts:
                    continue
                label = (
                    f"{other_tex} = {format_value(gv)}, {LABEL_U} = {format_value(u)}"
                )
                if variant:
                    label = f"{label}, {variant}"
                if what:
                    label = f"{what}, {label}"
                ax.plot([p[0] for p in pts], [p[1] for p in pts], style, label=label)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        if any(line.get_label()[0] != "_" for line in ax.get_lines()):
            ax.legend(fontsize=7)
        else:
            ax.text(0.5, 0.5, "no data", transform=ax.transAxes, ha="center")


def theta_figure(records: list[dict[str, Any]]) -> Figure:
    fig = Figure(figsize=(11, 4.2), layout="constrained")
    _trend_panels(
        fig,
        records,
        [("Theta_mean", "o-", "")],
        r"mean granular temperature $\langle\Theta\rangle$ [m$^2$/s$^2$]",
    )
    fig.suptitle("Micromixing: solids-weighted mean granular temperature")
    return fig


def variance_figure(records: list[dict[str, Any]]) -> Figure:
    fig = Figure(figsize=(11, 4.2), layout="constrained")
    _trend_panels(
        fig,
        records,
        [("variance_axial", "o-", "axial"), ("variance_lateral", "s--", "lateral")],
        r"solids velocity variance [m$^2$/s$^2$]",
    )
    fig.suptitle("Macromixing: solids velocity variance")
    return fig


def make_plots(study_dir: Path) -> dict[str, Figure]:
    """Draw every figure and save it as PNG and SVG under STUDYDIR/plots/."""
    records = read_report(study_dir)
    figures = {
        "regime-map": regime_map_figure(records),
        "cdfs": cdf_figure(records),
        "granular-temperature": theta_figure(records),
        "velocity-variance": variance_figure(records),
    }
    out = study_dir / "plots"
    out.mkdir(exist_ok=True)
    for name, fig in figures.items():
        for ext in FORMATS:
            fig.savefig(out / f"{name}.{ext}", dpi=120)
    return figures
