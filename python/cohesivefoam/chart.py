"""The fluidization chart: a regime-map study on Grace's dimensionless diagram.

``cohesivefoam chart STUDYDIR`` places every point of a study on the diagram
of Grace (1986) with the dimensionless particle diameter and gas velocity

    d* = d_p (rho_g (rho_s - rho_g) g / mu_g^2)^(1/3)   (d*^3 = Ar)
    u* = u (rho_g^2 / (mu_g (rho_s - rho_g) g))^(1/3),

coloured by its regime, with the cohesion level N_Bo as the marker, and the
Geldart group boundaries A/B and B/D as Grace (1986) gives them from
Geldart's (1973) classification in terms of the Archimedes number:

    A/B:  Ar = 1.03e6 ((rho_s - rho_g)/rho_g)^(-1.275)
    B/D:  Ar = 1.45e5

(vertical lines, d* = Ar^(1/3), for the study's densities).  The C/A
boundary is not drawn: it is set by the interparticle adhesion force
(Molerus 1982), which is what N_Bo measures; the marker carries it.

The minimum fluidization velocity of another particle diameter (``regime-map
--dp``) follows Wen & Yu (1966),

    Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7,   u_mf = Re_mf mu_g/(rho_g d_p),

scaled to the template: u_mf(d_p) = u_mf,template Re-law(d_p)/Re-law(d_p,
template), so that the template's own point keeps its calibrated u_mf.

Every number comes from the cases: d_p from constant/phaseProperties
(``<phase>/constantCoeffs/d``), rho_s from thermophysicalProperties.<phase>
(rhoConst), rho_g and mu_g from thermophysicalProperties.<gas> (perfectGas
at p and T of 0.orig/ or 0/, or rhoConst), g from constant/g, u = UbyUmf
umf of constant/cohesionParameters.

References:
    Geldart, D. (1973). Types of gas fluidization. Powder Technol. 7, 285-292.
    Grace, J.R. (1986). Contacting modes and behaviour classification of
        gas-solid and other two-phase suspensions. Can. J. Chem. Eng. 64,
        353-363.
    Molerus, O. (1982). Interpretation of Geldart's type A, B, C and D
        powders by taking into account interparticle cohesion forces.
        Powder Technol. 33, 81-87.
    Wen, C.Y., Yu, Y.H. (1966). A generalized method for predicting the
        minimum fluidization velocity. AIChE J. 12, 610-612.
"""

from __future__ import annotations

import csv
import io
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from foamlib import FoamFile

from cohesivefoam.study import (
    ENTRY_U_RATIO,
    Point,
    StudyError,
    load_manifest,
    write_text_atomic,
)

PHASE = "particles"
GAS = "air"
#: The template's u_mf entry (constant/cohesionParameters of liBed2D)
ENTRY_UMF = "umf"
#: Universal gas constant [J/(kmol K)] (CODATA 2018, as OpenFOAM's RR)
RR = 8314.462618

#: Grace (1986): the A/B boundary Ar = AB_COEFF ((rho_s-rho_g)/rho_g)^AB_EXP
AB_COEFF = 1.03e6
AB_EXP = -1.275
#: Grace (1986): the B/D boundary Ar = BD_AR
BD_AR = 1.45e5
#: Wen & Yu (1966): Re_mf = sqrt(C1^2 + C2 Ar) - C1
WEN_YU_C1 = 33.7
WEN_YU_C2 = 0.0408


@dataclass(frozen=True)
class Material:
    """What the dimensionless numbers need, in SI units."""

    rho_s: float
    rho_g: float
    mu_g: float
    g: float
    dp: float  #: particle diameter of the case
    umf: float | None = None  #: the case's u_mf entry, when it has one

    def check(self, where: Path) -> None:
        for name in ("rho_s", "rho_g", "mu_g", "g", "dp"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise StudyError(f"{where}: {name} = {value!r}: must be > 0")
        if self.rho_s <= self.rho_g:
            raise StudyError(
                f"{where}: rho_s = {self.rho_s:g} <= rho_g = {self.rho_g:g}:"
                " the particles must be denser than the gas"
            )


# ---------------------------------------------------------------------------
# The dimensionless numbers


def _buoyancy(m: Material) -> float:
    return m.rho_g * (m.rho_s - m.rho_g) * m.g


def d_star(dp: float, m: Material) -> float:
    """Grace's dimensionless diameter d* = Ar^(1/3)."""
    return dp * (_buoyancy(m) / m.mu_g**2) ** (1 / 3)


def u_star(u: float, m: Material) -> float:
    """Grace's dimensionless gas velocity."""
    return u * (m.rho_g**2 / (m.mu_g * (m.rho_s - m.rho_g) * m.g)) ** (1 / 3)


def archimedes(dp: float, m: Material) -> float:
    return d_star(dp, m) ** 3


def umf_wen_yu(dp: float, m: Material) -> float:
    """u_mf of Wen & Yu (1966)."""
    ar = archimedes(dp, m)
    re = math.sqrt(WEN_YU_C1**2 + WEN_YU_C2 * ar) - WEN_YU_C1
    return re * m.mu_g / (m.rho_g * dp)


def umf_for(dp: float, m: Material) -> float:
    """u_mf at another diameter: the template's u_mf scaled by Wen & Yu
    (Wen & Yu itself when the template has no u_mf)."""
    if m.umf is None:
        return umf_wen_yu(dp, m)
    return m.umf * umf_wen_yu(dp, m) / umf_wen_yu(m.dp, m)


def geldart_boundaries(m: Material) -> dict[str, float]:
    """d* of the A/B and B/D boundaries (Grace 1986)."""
    ratio = (m.rho_s - m.rho_g) / m.rho_g
    return {
        "A/B": (AB_COEFF * ratio**AB_EXP) ** (1 / 3),
        "B/D": BD_AR ** (1 / 3),
    }


def nbo_fixed_force(nbo: float, dp: float, m: Material) -> float:
    """N_Bo = F_coh,max/(m_p g) at diameter dp when F_coh,max is that of the
    template's diameter at N_Bo nbo: it scales with d_p^-3."""
    return nbo * (m.dp / dp) ** 3


def diameter_points(
    points: list[Point], dps: list[float], m: Material, fixed_force: bool
) -> list[Point]:
    """The points at every particle diameter of ``dps`` [m]: u_mf from
    umf_for; N_Bo kept (F_coh,max = N_Bo m_p g) or, with ``fixed_force``,
    the cohesive force of the template's diameter kept."""
    if any(not (math.isfinite(d) and d > 0) for d in dps):
        raise StudyError(f"--dp: the diameters must be > 0, got {dps}")
    out: list[Point] = []
    for dp in dps:
        umf = float(f"{umf_for(dp, m):.12g}")
        for p in points:
            nbo = nbo_fixed_force(p.nbo, dp, m) if fixed_force else p.nbo
            out.append(
                Point(
                    float(f"{nbo:.12g}"),
                    p.alpha_coh1,
                    p.u_ratio,
                    dp,
                    umf,
                    p.settings,
                )
            )
    return out


# ---------------------------------------------------------------------------
# Reading the cases


def _entry(path: Path, keys: tuple[str, ...]) -> Any:
    if not path.is_file():
        raise StudyError(f"{path} does not exist")
    try:
        value = FoamFile(path)[keys if len(keys) > 1 else keys[0]]
    except KeyError:
        raise StudyError(f"{path} has no entry {'/'.join(keys)}") from None
    except Exception as err:  # noqa: BLE001 - a file foamlib cannot parse
        raise StudyError(f"{path}: cannot be read ({err})") from None
    return value


def _number(path: Path, keys: tuple[str, ...]) -> float:
    value = _entry(path, keys)
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise StudyError(f"{path}: {'/'.join(keys)} is {value!r}, not a number")
    return float(value)


def _uniform(case: Path, name: str) -> float:
    for directory in ("0", "0.orig"):
        path = case / directory / name
        if path.is_file():
            value = _entry(path, ("internalField",))
            if isinstance(value, int | float) and not isinstance(value, bool):
                return float(value)
            raise StudyError(f"{path}: internalField is not uniform")
    raise StudyError(f"{case}: no 0/{name} or 0.orig/{name}")


def _density(case: Path, phase: str) -> float:
    path = case / "constant" / f"thermophysicalProperties.{phase}"
    eos = _entry(path, ("thermoType", "equationOfState"))
    if eos == "rhoConst":
        return _number(path, ("mixture", "equationOfState", "rho"))
    if eos == "perfectGas":
        w = _number(path, ("mixture", "specie", "molWeight"))
        return _uniform(case, "p") * w / (RR * _uniform(case, f"T.{phase}"))
    raise StudyError(
        f"{path}: equationOfState {eos}: the chart reads rhoConst or perfectGas"
    )


def read_material(case: Path) -> Material:
    """The material of a case (see the module's description)."""
    constant = case / "constant"
    g = _entry(constant / "g", ("value",))
    try:
        g_mag = math.sqrt(sum(float(c) ** 2 for c in g))
    except TypeError:
        raise StudyError(f"{constant / 'g'}: value is not a vector") from None
    params = constant / "cohesionParameters"
    umf = _number(params, (ENTRY_UMF,)) if params.is_file() else None
    m = Material(
        rho_s=_density(case, PHASE),
        rho_g=_density(case, GAS),
        mu_g=_number(
            constant / f"thermophysicalProperties.{GAS}",
            ("mixture", "transport", "mu"),
        ),
        g=g_mag,
        dp=_number(constant / "phaseProperties", (PHASE, "constantCoeffs", "d")),
        umf=umf,
    )
    m.check(case)
    return m


# ---------------------------------------------------------------------------
# The chart

CHART_COLUMNS = (
    "name",
    "d_p",
    "u",
    "d_star",
    "u_star",
    "N_Bo",
    "alphaCoh1",
    "uByUmf",
    "switches",
    "regime",
)

REGIME_COLOURS = {
    "bubbling": "tab:blue",
    "bubblingClustering": "tab:orange",
    "bubblelessExpansion": "tab:green",
    "stationary": "tab:red",
    "liftedPlug": "tab:brown",
}
MARKERS = "osD^v<>ph*"
#: sideways factor between points drawn at the same position
SPREAD = 1.12


def chart_rows(study_dir: Path) -> tuple[list[dict[str, Any]], Material]:
    """Every point of a study with its d*, u*, N_Bo and regime, and the
    material of the first point (the study's densities and viscosity)."""
    manifest = load_manifest(study_dir)
    report = study_dir / "regime-map.json"
    records: dict[str, dict[str, Any]] = {}
    if report.is_file():
        try:
            data = json.loads(report.read_text())
        except (json.JSONDecodeError, UnicodeDecodeError) as err:
            raise StudyError(f"{report} is not valid JSON: {err}") from None
        records = {str(r.get("name")): r for r in data.get("points", [])}
    rows: list[dict[str, Any]] = []
    first: Material | None = None
    for name in manifest.get("points", {}):
        case = study_dir / name
        if not (case / "constant").is_dir():
            continue
        m = read_material(case)
        first = first or m
        params = case / "constant" / "cohesionParameters"
        ratio = _number(params, (ENTRY_U_RATIO,))
        if m.umf is None:
            raise StudyError(f"{params} has no entry {ENTRY_UMF}")
        u = ratio * m.umf
        rec = records.get(name, {})
        rows.append(
            {
                "name": name,
                "d_p": m.dp,
                "u": u,
                "d_star": d_star(m.dp, m),
                "u_star": u_star(u, m),
                "N_Bo": _number(params, ("N_Bo",)),
                "alphaCoh1": _number(params, ("alphaCoh1",)),
                "uByUmf": ratio,
                "switches": rec.get("switches") or "",
                "regime": rec.get("regime") or "n/a",
            }
        )
    if first is None:
        raise StudyError(f"{study_dir}: no point case to place on the chart")
    return rows, first


def make_chart(study_dir: Path) -> list[Path]:
    """STUDYDIR/plots/chart.png, .svg and chart.csv."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows, m = chart_rows(study_dir)
    out = study_dir / "plots"
    out.mkdir(parents=True, exist_ok=True)

    text = io.StringIO(newline="")
    writer = csv.DictWriter(text, fieldnames=CHART_COLUMNS)
    writer.writeheader()
    for r in rows:
        writer.writerow(
            {k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()}
        )
    write_text_atomic(out / "chart.csv", text.getvalue())

    fig, ax = plt.subplots(figsize=(7, 5.5), layout="constrained")
    nbos = sorted({r["N_Bo"] for r in rows})
    marker = {v: MARKERS[k % len(MARKERS)] for k, v in enumerate(nbos)}
    # points at the same (d*, u*) (several N_Bo or alpha_coh,1) are spread
    # sideways by 12 % each so that none hides another; chart.csv has the
    # exact values
    groups: dict[tuple[float, float], list[int]] = {}
    for k, r in enumerate(rows):
        key = (round(math.log(r["d_star"]), 6), round(math.log(r["u_star"]), 6))
        groups.setdefault(key, []).append(k)
    shift = [1.0] * len(rows)
    for members in groups.values():
        for j, k in enumerate(members):
            shift[k] = SPREAD ** (j - (len(members) - 1) / 2)
    for r, f in zip(rows, shift, strict=True):
        ax.scatter(
            r["d_star"] * f,
            r["u_star"],
            marker=marker[r["N_Bo"]],
            s=70,
            c=REGIME_COLOURS.get(r["regime"], "grey"),
            edgecolors="k",
            linewidths=0.6,
            zorder=3,
        )
    xs = [r["d_star"] for r in rows]
    ys = [r["u_star"] for r in rows]
    lo_x, hi_x = min(xs) / 3, max(xs) * 3
    bounds = geldart_boundaries(m)
    lo_x = min(lo_x, bounds["A/B"] / 2)
    hi_x = max(hi_x, bounds["B/D"] * 2)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(lo_x, hi_x)
    ax.set_ylim(min(ys) / 5, max(ys) * 5)
    for label, x in bounds.items():
        ax.axvline(x, color="k", lw=1, ls="--")
        ax.text(x, ax.get_ylim()[1], f" {label}", va="top", ha="left", fontsize=9)
    # Wen & Yu's minimum fluidization line for these densities
    grid = [lo_x * (hi_x / lo_x) ** (k / 100) for k in range(101)]
    dps = [x / d_star(1.0, m) for x in grid]
    ax.plot(
        grid,
        [u_star(umf_wen_yu(dp, m), m) for dp in dps],
        color="grey",
        lw=1,
        label="$u_{mf}$ (Wen & Yu 1966)",
    )
    for regime, colour in REGIME_COLOURS.items():
        ax.scatter([], [], c=colour, edgecolors="k", label=regime)
    for value in nbos:
        ax.scatter(
            [],
            [],
            marker=marker[value],
            c="white",
            edgecolors="k",
            label=f"$N_{{Bo}}$ = {value:g}",
        )
    ax.legend(loc="lower right", fontsize=8)
    ax.set_xlabel(r"$d^* = d_p\,(\rho_g(\rho_s-\rho_g)g/\mu_g^2)^{1/3}$")
    ax.set_ylabel(r"$u^* = u\,(\rho_g^2/(\mu_g(\rho_s-\rho_g)g))^{1/3}$")
    ax.set_title(
        "fluidization chart (Grace 1986); Geldart A/B, B/D after Grace",
        fontsize=10,
    )
    ax.grid(alpha=0.3, which="both")
    written = [out / "chart.png", out / "chart.svg"]
    for path in written:
        fig.savefig(path, dpi=130)
    plt.close(fig)
    return [*written, out / "chart.csv"]
