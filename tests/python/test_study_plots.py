"""The plots of a study (cohesivefoam.study_plots, ``cohesivefoam plot``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fake_study import (
    plot_study,
)

from cohesivefoam import (
    study_plots,
)
from cohesivefoam.cli import main


def test_plots(tmp_path: Path) -> None:
    study_dir = plot_study(tmp_path)
    figures = study_plots.make_plots(study_dir)
    for name in ("regime-map", "cdfs", "granular-temperature", "velocity-variance"):
        for ext in ("png", "svg"):
            assert (study_dir / "plots" / f"{name}.{ext}").stat().st_size > 1000
    fig = figures["regime-map"]
    panels = [ax for ax in fig.axes if ax.get_title()]
    assert [ax.get_title() for ax in panels] == [
        r"$u/u_\mathrm{mf}$ = 2",
        r"$u/u_\mathrm{mf}$ = 5",
    ]
    for ax in panels:
        assert (ax.get_xscale(), ax.get_yscale()) == ("log", "log")
        assert "N_\\mathrm{Bo}" in ax.get_xlabel()
        assert "alpha_\\mathrm{coh,1}" in ax.get_ylabel()
        xlabels = [t.get_text() for t in ax.get_xticklabels()]
        ylabels = [t.get_text() for t in ax.get_yticklabels()]
        assert xlabels == ["0", "48", "960", "3840"]
        assert ylabels == ["0", "0.01", "0.05"]
        # zero sits one decade below the smallest positive value, past a break
        assert ax.get_xticks()[0] == pytest.approx(1.0)
        assert ax.get_yticks()[0] == pytest.approx(1e-3)
        assert any(t.get_text() == "//" for t in ax.texts)
    legend = panels[-1].get_legend()
    assert legend is not None
    assert [t.get_text() for t in legend.get_texts()] == [
        "bubbling",
        "bubbling-clustering",
        "bubble-less expansion",
        "stationary",
        "lifted plug (no regime)",
        "failed",
    ]
    # one marker per point
    assert sum(len(ax.collections) for ax in panels) == 8

    ax_r, ax_a = figures["cdfs"].axes
    assert ax_r.get_xscale() == "log" and "R_\\tau" in ax_r.get_xlabel()
    assert (
        len([ln for ln in ax_r.get_lines() if not ln.get_label().startswith("_")]) == 8
    )
    assert "varepsilon_s" in ax_a.get_xlabel()
    ax_n, _ax_alpha = figures["granular-temperature"].axes
    assert ax_n.get_xscale() == "log" and "Theta" in ax_n.get_ylabel()
    assert ax_n.get_legend() is not None
    # the failed point's value is not charted
    drawn = np.concatenate(
        [
            ln.get_ydata()
            for ln in ax_n.get_lines()
            if not ln.get_label().startswith("_")
        ]
    )
    assert len(drawn) == 7
    var_lines = figures["velocity-variance"].axes[0].get_lines()
    labels = [ln.get_label() for ln in var_lines]
    assert any(lbl.startswith("axial") for lbl in labels)
    assert any(lbl.startswith("lateral") for lbl in labels)


def test_plot_without_study_is_a_clear_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["plot", str(tmp_path)]) == 2
    assert "regime-map.json" in capsys.readouterr().err
