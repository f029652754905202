"""``cohesivefoam pictures CASE``: PNG pictures of one bed case.

Written into ``CASE/pictures/``:

- ``voidage.png``: instantaneous voidage 1 - alpha.particles at the last time;
- ``tensile.png``: solids pressure ps.particles on a diverging colour map
  centred at 0 (tensile-dominated cells, ps < 0, in blue) and the ps < 0 cells
  on top of the voidage;
- ``voidageMean.png``: time-averaged voidage (``bedStatistics:voidageMean`` or,
  when absent, the mean over the written times);
- ``cdf.png``: cumulative distributions of R_tau = tau_shear / tau_yield and
  of eps_s (``RtauCDF.dat``/``alphaCDF.dat``, or the written fields);
- ``profile.png``: laterally averaged eps_s along the height;
- ``snapshots.png``: the voidage at the last written times;
- ``agglomerates.png`` (when the case ran the ``agglomerates`` function
  object): the number of agglomerates and the solids fraction they hold over
  time, and their size distribution (d_eq/d_p, pooled and last sample).

The voidage picture outlines the agglomerates (cells with a non-zero
``agglomerateID``, written by ``agglomerates`` with ``writeField true``).

Fields are read with foamlib, the cell centres from the ``C`` field of
``postProcess -func writeCellCentres`` or computed from constant/polyMesh.
The maps assume a 2D case (one cell deep, x across, y up).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import numpy.typing as npt  # noqa: E402
from foamlib import FoamFile  # noqa: E402
from matplotlib import colors  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from cohesivefoam import outputs  # noqa: E402

FloatArray = npt.NDArray[np.float64]

PHASE = "particles"
#: eps_s from which a cell counts as emulsion (the study's figures)
EMULSION_ALPHA = 0.3
DPI = 130


class PicturesError(RuntimeError):
    """The case lacks what a picture needs."""


# ---------------------------------------------------------------------------
# Reading the case


def read_field(path: Path, n_cells: int) -> FloatArray:
    """The internal field of a volScalarField or volVectorField file."""
    value = FoamFile(path)["internalField"]
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0:
        return np.full(n_cells, float(arr))
    if arr.ndim == 1 and arr.shape[0] == 3 and n_cells != 3:
        return np.tile(arr, (n_cells, 1))
    if arr.shape[0] != n_cells:
        raise PicturesError(f"{path}: {arr.shape[0]} values for {n_cells} cells")
    return arr


def field_unit(path: Path) -> str:
    """The SI unit of a field file's dimensions, as text."""
    dims = FoamFile(path).get("dimensions")
    if dims is None:
        return ""
    names = ("kg", "m", "s", "K", "mol", "A", "cd")
    values = (
        [getattr(dims, a) for a in dims._fields] if hasattr(dims, "_fields") else []
    )
    known = {(1, -1, -2): "Pa", (0, 2, -2): "m²/s²", (0, 1, -1): "m/s"}
    key = tuple(int(v) for v in values[:3])
    if key in known and not any(values[3:]):
        return known[key]
    parts = [f"{n}^{v:g}" for n, v in zip(names, values, strict=False) if v]
    return " ".join(parts)


def _polymesh_centres(case: Path) -> FloatArray:
    """Cell centres as the mean of each cell's face centres (exact for boxes)."""
    mesh = case / "constant" / "polyMesh"
    points = np.asarray(FoamFile(mesh / "points")[None], dtype=float)
    faces = FoamFile(mesh / "faces")[None]
    owner = np.asarray(FoamFile(mesh / "owner")[None], dtype=int)
    neighbour = np.asarray(FoamFile(mesh / "neighbour")[None], dtype=int)
    centres = np.array([points[np.asarray(f, dtype=int)].mean(axis=0) for f in faces])
    n_cells = int(owner.max()) + 1
    total = np.zeros((n_cells, 3))
    count = np.zeros(n_cells)
    np.add.at(total, owner, centres)
    np.add.at(count, owner, 1.0)
    np.add.at(total, neighbour, centres[: len(neighbour)])
    np.add.at(count, neighbour, 1.0)
    return total / count[:, None]


def cell_centres(case: Path) -> FloatArray:
    """The C field of the latest time that has one, else computed."""
    for _, directory in reversed(outputs.time_dirs(case)):
        if (directory / "C").is_file():
            c = np.asarray(FoamFile(directory / "C")["internalField"], dtype=float)
            if c.ndim == 2 and c.shape[1] == 3:
                return c
    if (case / "constant" / "polyMesh" / "owner").is_file():
        return _polymesh_centres(case)
    raise PicturesError(
        f"{case}: no cell centres (no C field, run 'postProcess -func "
        "writeCellCentres', and no constant/polyMesh)"
    )


def _read_dictionary(path: Path) -> dict[str, object]:
    try:
        return dict(FoamFile(path))
    except Exception:  # noqa: BLE001 - a file foamlib cannot parse: no entries
        return {}


def case_parameters(case: Path) -> dict[str, float]:
    """N_Bo, alpha_coh,1 and u/u_mf of constant/cohesionParameters, with the
    Allrun's overrides (system/runOptions) applied."""
    entries = _read_dictionary(case / "constant" / "cohesionParameters")
    entries.update(_read_dictionary(case / "system" / "runOptions"))
    out: dict[str, float] = {}
    for key in ("N_Bo", "alphaCoh1", "UbyUmf", "H0", "averageStart"):
        value = entries.get(key)
        if isinstance(value, int | float) and not isinstance(value, bool):
            out[key] = float(value)
    return out


def parameter_text(params: dict[str, float]) -> str:
    names = (("N_Bo", "$N_{Bo}$"), ("alphaCoh1", r"$\alpha_{coh,1}$"))
    parts = [f"{label} = {params[k]:g}" for k, label in names if k in params]
    if "UbyUmf" in params:
        parts.append(f"$u/u_{{mf}}$ = {params['UbyUmf']:g}")
    return ", ".join(parts)


# ---------------------------------------------------------------------------
# Maps


@dataclass
class Grid:
    """Cell centres of a 2D case and, when they form a structured grid, the
    index of each cell in the (ny, nx) image and the cell edges."""

    x: FloatArray
    y: FloatArray
    image_index: npt.NDArray[np.intp] | None = None
    shape: tuple[int, int] = (0, 0)
    x_edges: FloatArray | None = None
    y_edges: FloatArray | None = None

    @property
    def extent(self) -> tuple[float, float, float, float]:
        if self.x_edges is not None and self.y_edges is not None:
            return (
                float(self.x_edges[0]),
                float(self.x_edges[-1]),
                float(self.y_edges[0]),
                float(self.y_edges[-1]),
            )
        return (
            float(self.x.min()),
            float(self.x.max()),
            float(self.y.min()),
            float(self.y.max()),
        )


def _edges(centres: FloatArray) -> FloatArray:
    mid = 0.5 * (centres[1:] + centres[:-1])
    first = centres[0] - (mid[0] - centres[0]) if len(mid) else centres[0] - 0.5
    last = centres[-1] + (centres[-1] - mid[-1]) if len(mid) else centres[0] + 0.5
    return np.concatenate([[first], mid, [last]])


def _levels(values: FloatArray, tol: float) -> tuple[FloatArray, npt.NDArray[np.intp]]:
    """The distinct values (within tol, as group means) and each value's level."""
    keys, inverse = np.unique(np.round(values / tol), return_inverse=True)
    inverse = inverse.reshape(-1)
    sums = np.bincount(inverse, values, len(keys))
    return sums / np.bincount(inverse, None, len(keys)), inverse


def make_grid(centres: FloatArray) -> Grid:
    x, y = centres[:, 0], centres[:, 1]
    span = max(float(np.ptp(x)), float(np.ptp(y)), 1e-300)
    tol = 1e-6 * span
    xs, ix = _levels(x, tol)
    ys, iy = _levels(y, tol)
    grid = Grid(x=x, y=y)
    if len(xs) * len(ys) == len(x) and len(xs) > 1 and len(ys) > 1:
        flat = iy * len(xs) + ix
        if len(np.unique(flat)) == len(x):
            grid.image_index = flat
            grid.shape = (len(ys), len(xs))
            grid.x_edges = _edges(xs)
            grid.y_edges = _edges(ys)
    return grid


def draw_map(
    ax: Axes,
    grid: Grid,
    values: FloatArray,
    cmap: str | colors.Colormap,
    norm: colors.Normalize,
) -> matplotlib.cm.ScalarMappable:
    """A cell field as a 2D map in millimetres with equal aspect."""
    if grid.image_index is not None:
        image = np.full(grid.shape[0] * grid.shape[1], np.nan)
        image[grid.image_index] = values
        assert grid.x_edges is not None and grid.y_edges is not None
        artist: matplotlib.cm.ScalarMappable = ax.pcolormesh(
            grid.x_edges * 1e3,
            grid.y_edges * 1e3,
            np.ma.masked_invalid(image.reshape(grid.shape)),
            cmap=cmap,
            norm=norm,
            shading="flat",
            rasterized=True,
        )
    else:
        artist = ax.tripcolor(
            grid.x * 1e3, grid.y * 1e3, values, cmap=cmap, norm=norm, shading="gouraud"
        )
    x0, x1, y0, y1 = grid.extent
    ax.set_xlim(x0 * 1e3, x1 * 1e3)
    ax.set_ylim(y0 * 1e3, y1 * 1e3)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("height [mm]")
    return artist


def _map_figure(
    n_panels: int, grid: Grid, colorbar: bool = True
) -> tuple[Figure, list[Axes]]:
    x0, x1, y0, y1 = grid.extent
    aspect = (y1 - y0) / max(x1 - x0, 1e-300)
    panel_width = (3.6 if n_panels == 1 else 2.6) if colorbar else 1.9
    height = min(max(panel_width * 0.62 * aspect, 3.0), 9.0) + 1.2
    fig, axes = plt.subplots(
        1,
        n_panels,
        figsize=(panel_width * n_panels + 0.6, height),
        squeeze=False,
        layout="constrained",
    )
    return fig, list(axes[0])


def _title(fig: Figure, what: str, case: Path, params: dict[str, float]) -> None:
    line = f"{case.name}: {what}"
    ptext = parameter_text(params)
    fig.suptitle(line + ("\n" + ptext if ptext else ""), fontsize=11)


#: tensile cells drawn on the voidage only from this eps_s on (the dilute
#: splash zone has tiny negative pressures)
TENSILE_MIN_ALPHA = 0.01
VOIDAGE_NORM = colors.Normalize(vmin=0.35, vmax=1.0)
VOIDAGE_CMAP = "viridis"


@dataclass
class CaseData:
    case: Path
    grid: Grid
    times: list[tuple[float, Path]]
    params: dict[str, float]

    @property
    def n_cells(self) -> int:
        return len(self.grid.x)

    def with_field(self, name: str) -> list[tuple[float, Path]]:
        return [(t, d) for t, d in self.times if (d / name).is_file()]

    def last(self, name: str) -> tuple[float, Path]:
        found = self.with_field(name)
        if not found:
            raise PicturesError(f"{self.case}: no time directory has {name}")
        return found[-1]

    def field(self, directory: Path, name: str) -> FloatArray:
        return read_field(directory / name, self.n_cells)


def load_case(case: Path) -> CaseData:
    if not (case / "system" / "controlDict").is_file():
        raise PicturesError(f"{case} is not an OpenFOAM case (no system/controlDict)")
    times = outputs.time_dirs(case)
    if not times:
        raise PicturesError(f"{case}: no time directory")
    return CaseData(case, make_grid(cell_centres(case)), times, case_parameters(case))


def _save(fig: Figure, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return path


def voidage_picture(data: CaseData, path: Path) -> Path:
    t, directory = data.last(f"alpha.{PHASE}")
    voidage = 1.0 - data.field(directory, f"alpha.{PHASE}")
    fig, (ax,) = _map_figure(1, data.grid)
    artist = draw_map(ax, data.grid, voidage, VOIDAGE_CMAP, VOIDAGE_NORM)
    fig.colorbar(artist, ax=ax, label=r"voidage $1-\varepsilon_s$ [-]", shrink=0.8)
    title = f"t = {t:g} s"
    ids = agglomerate_ids(data, directory)
    if ids is not None:
        draw_outlines(ax, data.grid, ids > 0.5)
        n = len(np.unique(np.round(ids[ids > 0.5])))
        title += f"\nred outlines: {n} agglomerates ({AGGLOMERATE_FIELD})"
    if (directory / f"U.{PHASE}").is_file():
        speed = _velocity_arrows(ax, data, directory, 1.0 - voidage)
        if speed is not None:
            title += f"\narrows: solids velocity (max {speed:.2g} m/s)"
    ax.set_title(title, fontsize=9)
    _title(fig, "voidage", data.case, data.params)
    return _save(fig, path)


def _velocity_arrows(
    ax: Axes, data: CaseData, directory: Path, alpha: FloatArray
) -> float | None:
    """Solids velocity arrows on a coarse subset of the cells with solids;
    returns the largest speed drawn (None when nothing is drawn)."""
    grid = data.grid
    if grid.image_index is None:
        return None
    u = data.field(directory, f"U.{PHASE}")
    if u.ndim != 2:
        return None
    ny, nx = grid.shape
    stride = max(1, round(nx / 12))
    iy, ix = np.divmod(grid.image_index, nx)
    pick = (ix % stride == stride // 2) & (iy % stride == stride // 2) & (alpha > 0.05)
    if not pick.any():
        return None
    speed = float(np.hypot(u[pick, 0], u[pick, 1]).max())
    if speed <= 0:
        return None
    ax.quiver(
        grid.x[pick] * 1e3,
        grid.y[pick] * 1e3,
        u[pick, 0],
        u[pick, 1],
        color="white",
        scale=speed * 14,
        width=0.006,
        alpha=0.9,
    )
    return speed


#: The per-cell agglomerate identities (0: none) of the agglomerates
#: function object
AGGLOMERATE_FIELD = "agglomerateID"
OUTLINE_COLOUR = "red"


def agglomerate_ids(data: CaseData, directory: Path) -> FloatArray | None:
    """The agglomerateID field of a time directory, None when absent."""
    if not (directory / AGGLOMERATE_FIELD).is_file():
        return None
    return data.field(directory, AGGLOMERATE_FIELD)


Segment = tuple[tuple[float, float], tuple[float, float]]


def outline_segments(grid: Grid, mask: npt.NDArray[np.bool_]) -> list[Segment]:
    """The cell faces between masked and other cells (the outlines of the
    masked regions along the cell edges), in metres; structured grids only
    (else none)."""
    if grid.image_index is None or grid.x_edges is None or grid.y_edges is None:
        return []
    ny, nx = grid.shape
    image = np.zeros(ny * nx, dtype=bool)
    image[grid.image_index] = mask
    padded = np.pad(image.reshape(ny, nx), 1)
    xe, ye = grid.x_edges, grid.y_edges
    segments: list[Segment] = []
    # faces normal to x: between columns k-1 and k of the padded image
    for j, k in zip(*np.nonzero(padded[1:-1, 1:] != padded[1:-1, :-1]), strict=True):
        segments.append(((xe[k], ye[j]), (xe[k], ye[j + 1])))
    for j, i in zip(*np.nonzero(padded[1:, 1:-1] != padded[:-1, 1:-1]), strict=True):
        segments.append(((xe[i], ye[j]), (xe[i + 1], ye[j])))
    return [((float(a), float(b)), (float(c), float(d))) for (a, b), (c, d) in segments]


def draw_outlines(ax: Axes, grid: Grid, mask: npt.NDArray[np.bool_]) -> None:
    """Outline the masked cells in red (millimetres); on an unstructured grid
    the cells are marked by dots."""
    from matplotlib.collections import LineCollection

    segments = outline_segments(grid, mask)
    if segments:
        scaled = [
            ((a * 1e3, b * 1e3), (c * 1e3, d * 1e3)) for (a, b), (c, d) in segments
        ]
        ax.add_collection(LineCollection(scaled, colors=OUTLINE_COLOUR, linewidths=0.9))
    elif mask.any():
        ax.scatter(grid.x[mask] * 1e3, grid.y[mask] * 1e3, s=2, c=OUTLINE_COLOUR)


def snapshots_picture(data: CaseData, path: Path, count: int = 6) -> Path:
    found = [(t, d) for t, d in data.with_field(f"alpha.{PHASE}") if t > 0]
    found = found[-count:] or data.with_field(f"alpha.{PHASE}")[-1:]
    fig, axes = _map_figure(len(found), data.grid, colorbar=False)
    artist = None
    for i, (ax, (t, directory)) in enumerate(zip(axes, found, strict=True)):
        voidage = 1.0 - data.field(directory, f"alpha.{PHASE}")
        artist = draw_map(ax, data.grid, voidage, VOIDAGE_CMAP, VOIDAGE_NORM)
        ax.set_title(f"t = {t:g} s", fontsize=10)
        if i:
            ax.set_ylabel("")
            ax.tick_params(labelleft=False)
    assert artist is not None
    fig.colorbar(artist, ax=axes, label=r"voidage $1-\varepsilon_s$ [-]", shrink=0.8)
    _title(fig, "voidage at the last written times", data.case, data.params)
    return _save(fig, path)


def pressure_norm(ps: FloatArray) -> colors.Normalize:
    """Diverging norm centred at 0, each side stretched to its own extreme
    (tensile pressures are much smaller than compressive ones)."""
    lo = float(np.nanmin(ps))
    hi = float(np.nanmax(ps))
    scale = max(abs(lo), abs(hi), 1e-12)
    lo = min(lo, -1e-3 * scale)
    hi = max(hi, 1e-3 * scale)
    return colors.TwoSlopeNorm(vmin=lo, vcenter=0.0, vmax=hi)


def tensile_picture(data: CaseData, path: Path) -> Path:
    name = f"ps.{PHASE}"
    t, directory = data.last(name)
    ps = data.field(directory, name)
    unit = field_unit(directory / name) or "Pa"
    alpha_file = directory / f"alpha.{PHASE}"
    voidage = (
        1.0 - data.field(directory, f"alpha.{PHASE}") if alpha_file.is_file() else None
    )
    tensile = ps < 0
    solids = (
        1.0 - voidage >= TENSILE_MIN_ALPHA
        if voidage is not None
        else np.ones_like(ps, bool)
    )
    fig, axes = _map_figure(2, data.grid)
    norm = pressure_norm(ps)
    artist = draw_map(axes[0], data.grid, ps, "RdBu_r", norm)
    bar = fig.colorbar(artist, ax=axes[0], label=f"$p_s$ [{unit}]", shrink=0.8)
    lo, hi = float(norm.vmin or 0), float(norm.vmax or 0)
    bar.set_ticks([lo, lo / 2, 0.0, hi / 2, hi])
    bar.ax.set_yticklabels([f"{v:.3g}" for v in (lo, lo / 2, 0.0, hi / 2, hi)])
    axes[0].set_title("solids pressure\n(blue: tensile, $p_s<0$)", fontsize=9)

    ax = axes[1]
    if voidage is not None:
        grey = draw_map(ax, data.grid, voidage, "gray", VOIDAGE_NORM)
        fig.colorbar(grey, ax=ax, label=r"voidage $1-\varepsilon_s$ [-]", shrink=0.8)
    shown = tensile & solids
    mask = np.where(shown, 1.0, np.nan)
    red = colors.ListedColormap(["tab:red"])
    overlay = draw_map(ax, data.grid, mask, red, colors.Normalize(0.0, 1.0))
    overlay.set_alpha(0.45)
    _zero_contour(ax, data.grid, np.where(solids, ps, np.nan))
    ax.set_title(
        rf"$p_s<0$ and $\varepsilon_s \geq$ {TENSILE_MIN_ALPHA:g} (red)"
        "\n(line: $p_s = 0$)"
        f"\n{int(shown.sum())} cells, {100.0 * shown.mean():.1f} %"
        f" (all $p_s<0$: {100.0 * tensile.mean():.1f} %)",
        fontsize=9,
    )
    ax.set_ylabel("")
    _title(fig, f"tensile-dominated regions, t = {t:g} s", data.case, data.params)
    return _save(fig, path)


def _zero_contour(ax: Axes, grid: Grid, values: FloatArray) -> None:
    """The line values = 0 (structured grids only)."""
    if grid.image_index is None or grid.x_edges is None or grid.y_edges is None:
        return
    image = np.full(grid.shape[0] * grid.shape[1], np.nan)
    image[grid.image_index] = values
    image = image.reshape(grid.shape)
    if not (np.nanmin(image) < 0 < np.nanmax(image)):
        return
    xc = 0.5 * (grid.x_edges[1:] + grid.x_edges[:-1]) * 1e3
    yc = 0.5 * (grid.y_edges[1:] + grid.y_edges[:-1]) * 1e3
    ax.contour(xc, yc, image, levels=[0.0], colors="tab:red", linewidths=1.2)


def mean_voidage(data: CaseData) -> tuple[FloatArray, str]:
    """The time-averaged voidage and where it comes from."""
    name = "bedStatistics:voidageMean"
    found = data.with_field(name)
    if found:
        t, directory = found[-1]
        start = data.params.get("averageStart")
        window = f"{start:g} to {t:g} s" if start is not None else f"to {t:g} s"
        return data.field(directory, name), f"time average {window} (bedStatistics)"
    alpha = f"alpha.{PHASE}"
    written = data.with_field(alpha)
    start = data.params.get("averageStart", 0.0)
    used = [(t, d) for t, d in written if t >= start] or written
    if not used:
        raise PicturesError(f"{data.case}: no {alpha} field")
    mean = np.mean([1.0 - data.field(d, alpha) for _, d in used], axis=0)
    return (
        mean,
        f"mean over {len(used)} written times {used[0][0]:g} to {used[-1][0]:g} s",
    )


def mean_voidage_picture(data: CaseData, path: Path) -> Path:
    mean, source = mean_voidage(data)
    fig, (ax,) = _map_figure(1, data.grid)
    artist = draw_map(ax, data.grid, mean, VOIDAGE_CMAP, VOIDAGE_NORM)
    fig.colorbar(
        artist,
        ax=ax,
        label=r"mean voidage $\langle 1-\varepsilon_s\rangle$ [-]",
        shrink=0.8,
    )
    ax.set_title(source.replace(" (", "\n("), fontsize=9)
    _title(fig, "time-averaged voidage", data.case, data.params)
    return _save(fig, path)


# ---------------------------------------------------------------------------
# Distributions and profile


def _cdf_from_table(
    filename: str, data: CaseData
) -> tuple[FloatArray, FloatArray] | None:
    table = outputs.read_latest(data.case, filename)
    if table is None or len(table) == 0:
        return None
    x = table.column(table.columns[0])
    cdf = table.column("CDF")
    keep = np.isfinite(x)
    return x[keep], cdf[keep]


def _field_samples(data: CaseData, name: str) -> tuple[FloatArray, str]:
    start = data.params.get("averageStart", 0.0)
    written = [(t, d) for t, d in data.with_field(name) if t > 0]
    used = [(t, d) for t, d in written if t >= start] or written
    if not used:
        return np.empty(0), "no samples"
    values = np.concatenate([data.field(d, name) for _, d in used])
    return values, f"{len(used)} written times"


def _empirical_cdf(values: FloatArray) -> tuple[FloatArray, FloatArray]:
    x = np.sort(values)
    return x, np.arange(1, len(x) + 1) / len(x)


def f_rtau(data: CaseData, rtau: tuple[FloatArray, FloatArray] | None) -> float | None:
    """F(R_tau < 1): F.dat's last row, else the CDF at R_tau = 1."""
    table = outputs.read_series(data.case, "F.dat")
    if table is not None and len(table):
        return float(table.column(table.columns[1])[-1])
    if rtau is None or len(rtau[0]) == 0:
        return None
    x, cdf = rtau
    below = x <= 1.0
    return float(cdf[below][-1]) if below.any() else 0.0


def cdf_picture(data: CaseData, path: Path) -> Path:
    fig, (ax_r, ax_a) = plt.subplots(1, 2, figsize=(10, 4.4), layout="constrained")
    rtau = _cdf_from_table("RtauCDF.dat", data)
    r_source = "RtauCDF.dat of shearYieldRatio"
    if rtau is None:
        values, r_source = _field_samples(data, f"Rtau.{PHASE}")
        values = values[np.isfinite(values) & (values > 0)]
        rtau = _empirical_cdf(values) if len(values) else None
    F = f_rtau(data, rtau)
    if rtau is not None and len(rtau[0]):
        x, cdf = rtau
        label = "CDF" if F is None else rf"$F(R_\tau<1)$ = {F:.3f}"
        ax_r.step(x, cdf, where="post", color="tab:blue", lw=2, label=label)
        ax_r.set_xscale("log")
    else:
        ax_r.text(0.5, 0.5, "no R_tau data", transform=ax_r.transAxes, ha="center")
    ax_r.axvline(1.0, color="k", ls="--", lw=1, label=r"$R_\tau = 1$")
    ax_r.axvspan(ax_r.get_xlim()[0], 1.0, color="tab:orange", alpha=0.08)
    ax_r.set_xlabel(r"$R_\tau = \tau_{shear}/\tau_{yield}$ [-]")
    ax_r.set_ylabel("cumulative fraction of cells [-]")
    ax_r.set_ylim(0, 1.02)
    ax_r.set_title(f"shear-to-yield ratio\n({r_source})", fontsize=9)
    ax_r.legend(loc="lower right", fontsize=9)
    ax_r.grid(alpha=0.3, which="both")

    alpha_cdf = _cdf_from_table("alphaCDF.dat", data)
    a_source = "alphaCDF.dat of bedStatistics"
    if alpha_cdf is None:
        values, a_source = _field_samples(data, f"alpha.{PHASE}")
        alpha_cdf = _empirical_cdf(values) if len(values) else None
    if alpha_cdf is not None and len(alpha_cdf[0]):
        x, cdf = alpha_cdf
        ax_a.step(x, cdf, where="post", color="tab:green", lw=2, label="CDF")
        below = x < EMULSION_ALPHA
        share = float(cdf[below][-1]) if below.any() else 0.0
        ax_a.axvline(
            EMULSION_ALPHA,
            color="k",
            ls="--",
            lw=1,
            label=rf"emulsion $\varepsilon_s \geq$ {EMULSION_ALPHA:g}: {1 - share:.0%}",
        )
    else:
        ax_a.text(0.5, 0.5, "no eps_s data", transform=ax_a.transAxes, ha="center")
    ax_a.set_xlim(0, 0.7)
    ax_a.set_ylim(0, 1.02)
    ax_a.set_xlabel(r"solids volume fraction $\varepsilon_s$ [-]")
    ax_a.set_title(f"solids volume fraction\n({a_source})", fontsize=9)
    ax_a.legend(loc="upper left", fontsize=9)
    ax_a.grid(alpha=0.3)
    _title(fig, "cumulative distributions", data.case, data.params)
    return _save(fig, path)


def lateral_profile(
    grid: Grid, values: FloatArray, n_bins: int
) -> tuple[FloatArray, FloatArray]:
    """Mean of values over the cells of each height (rows of a structured grid,
    else n_bins equal bins)."""
    if grid.image_index is not None and grid.y_edges is not None:
        image = np.full(grid.shape[0] * grid.shape[1], np.nan)
        image[grid.image_index] = values
        heights = 0.5 * (grid.y_edges[1:] + grid.y_edges[:-1])
        return heights, np.nanmean(image.reshape(grid.shape), axis=1)
    edges = np.linspace(grid.y.min(), grid.y.max(), n_bins + 1)
    which = np.clip(np.digitize(grid.y, edges) - 1, 0, n_bins - 1)
    sums = np.bincount(which, values, n_bins)
    counts = np.bincount(which, None, n_bins)
    with np.errstate(invalid="ignore", divide="ignore"):
        return 0.5 * (edges[1:] + edges[:-1]), sums / counts


def profile_picture(data: CaseData, path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(5, 6), layout="constrained")
    table = outputs.read_latest(data.case, "alphaProfile.dat")
    if table is not None and len(table):
        h = table.column(table.columns[0])
        a = table.column(table.columns[1])
        ax.plot(
            a, h * 1e3, color="tab:blue", lw=2.2, label="time average (bedStatistics)"
        )
    alpha = f"alpha.{PHASE}"
    found = data.with_field(alpha)
    if found:
        t, directory = found[-1]
        h, a = lateral_profile(data.grid, data.field(directory, alpha), 50)
        ax.plot(a, h * 1e3, color="tab:orange", lw=1.3, ls="--", label=f"t = {t:g} s")
    if table is None and not found:
        raise PicturesError(f"{data.case}: neither alphaProfile.dat nor {alpha}")
    if "H0" in data.params:
        ax.axhline(
            data.params["H0"] * 1e3,
            color="grey",
            lw=1,
            ls=":",
            label="static bed height",
        )
    ax.set_xlim(0, 0.7)
    ax.set_ylim(data.grid.extent[2] * 1e3, data.grid.extent[3] * 1e3)
    ax.set_xlabel(r"laterally averaged $\varepsilon_s$ [-]")
    ax.set_ylabel("height [mm]")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=9)
    _title(fig, "solids fraction profile", data.case, data.params)
    return _save(fig, path)


# ---------------------------------------------------------------------------
# Agglomerates

AGGLOMERATE_SERIES = "agglomerates.dat"


def agglomerates_picture(data: CaseData, path: Path) -> Path:
    """Count and held solids fraction over time; size distributions."""
    series = outputs.read_series(data.case, AGGLOMERATE_SERIES)
    if series is None or not len(series):
        raise PicturesError(
            f"{data.case}: no {AGGLOMERATE_SERIES} (agglomerates function object)"
        )
    fig, (ax_n, ax_d) = plt.subplots(1, 2, figsize=(10, 4.4), layout="constrained")
    t = series.column("time")
    ax_n.plot(t, series.column("count"), color="tab:red", lw=1.2, label="count")
    ax_n.set_xlabel("t [s]")
    ax_n.set_ylabel("number of agglomerates [-]", color="tab:red")
    ax_f = ax_n.twinx()
    ax_f.plot(t, series.column("solidsFraction"), color="tab:blue", lw=1.0)
    ax_f.set_ylabel("solids fraction held [-]", color="tab:blue")
    last = series.last()
    ax_n.set_title(
        f"mean lifetime {float(last['meanLifetime']):.3g} s"
        f" ({float(last['nEndedTotal']):.0f} ended)",
        fontsize=9,
    )
    ax_n.grid(alpha=0.3)

    pooled = outputs.read_latest(data.case, "sizeCDF.dat")
    if pooled is not None and len(pooled):
        x = pooled.column(pooled.columns[0])
        keep = np.isfinite(x)
        ax_d.step(
            x[keep],
            pooled.column("CDF")[keep],
            where="post",
            color="tab:red",
            lw=2,
            label=f"all {len(series)} samples"
            f" ({pooled.column('count').sum():.0f} regions)",
        )
    per_sample = outputs.read_series(data.case, "sizeDistribution.dat")
    if per_sample is not None and len(per_sample):
        edges = np.array([float(c) for c in per_sample.columns[1:]])
        row = np.array([float(v) for v in per_sample.rows[-1][1:]])
        keep = np.isfinite(edges)
        ax_d.step(
            edges[keep],
            row[keep],
            where="post",
            color="k",
            lw=1,
            ls="--",
            label=f"t = {float(per_sample.rows[-1][0]):g} s",
        )
    ax_d.set_xscale("log")
    ax_d.set_ylim(0, 1.02)
    ax_d.set_xlabel(r"equivalent diameter $d/d_p$ [-]")
    ax_d.set_ylabel("cumulative fraction of agglomerates [-]")
    ax_d.grid(alpha=0.3, which="both")
    if ax_d.get_legend_handles_labels()[0]:
        ax_d.legend(loc="lower right", fontsize=9)
    ax_d.set_title("size distribution (number)", fontsize=9)
    _title(fig, "agglomerates", data.case, data.params)
    return _save(fig, path)


# ---------------------------------------------------------------------------


def make_pictures(case: Path, out_dir: Path | None = None) -> list[Path]:
    """Draw every picture of a case; returns the files written."""
    data = load_case(case)
    out = out_dir if out_dir is not None else case / "pictures"
    written = [
        voidage_picture(data, out / "voidage.png"),
        snapshots_picture(data, out / "snapshots.png"),
    ]
    if data.with_field(f"ps.{PHASE}"):
        written.append(tensile_picture(data, out / "tensile.png"))
    written += [
        mean_voidage_picture(data, out / "voidageMean.png"),
        cdf_picture(data, out / "cdf.png"),
        profile_picture(data, out / "profile.png"),
    ]
    if outputs.output_files(case, AGGLOMERATE_SERIES):
        written.append(agglomerates_picture(data, out / "agglomerates.png"))
    return written
