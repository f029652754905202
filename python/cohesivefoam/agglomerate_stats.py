"""``cohesivefoam agglomerates CASE``: the agglomerate figures of one case.

From ``agglomerates.dat`` of the ``agglomerates`` function object (merged
over restarts), over the samples at or after ``--from`` (default all):

- mean number of agglomerates per sample;
- mean equivalent diameter in d_p over all regions of all samples
  (sum(count meanD_dp) / sum(count));
- largest equivalent diameter in d_p;
- mean lifetime: of the identities ended up to the last sample, since the
  object's timeStart (the running ``meanLifetime``), and how many ended;
- mean solids fraction held in agglomerates.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cohesivefoam import outputs
from cohesivefoam.study import StudyError

SERIES = "agglomerates.dat"


@dataclass(frozen=True)
class AgglomerateFigures:
    samples: int
    window: tuple[float, float]
    mean_count: float
    mean_d_dp: float
    max_d_dp: float
    mean_lifetime: float
    n_ended: int
    solids_fraction: float

    def lines(self) -> list[tuple[str, str]]:
        return [
            ("samples", f"{self.samples} ({self.window[0]:g} to {self.window[1]:g} s)"),
            ("mean count", f"{self.mean_count:.3g}"),
            ("mean d_eq [d_p]", f"{self.mean_d_dp:.3g}"),
            ("largest d_eq [d_p]", f"{self.max_d_dp:.3g}"),
            ("mean lifetime [s]", f"{self.mean_lifetime:.3g} ({self.n_ended} ended)"),
            ("solids fraction held", f"{self.solids_fraction:.3g}"),
        ]


def figures(case: Path, start: float | None = None) -> AgglomerateFigures:
    table = outputs.read_series(case, SERIES)
    if table is None:
        raise StudyError(
            f"{case}: no {SERIES} (run the agglomerates function object: "
            "#includeFunc agglomerates)"
        )
    t = table.column("time")
    keep = np.ones(len(t), dtype=bool)
    if start is not None:
        keep = t >= start - 1e-12 * max(1.0, abs(start))
    if not keep.any():
        raise StudyError(f"{case}: no sample of {SERIES} at or after {start:g} s")
    count = table.column("count")[keep]
    mean_d = table.column("meanD_dp")[keep]
    total = float(count.sum())
    last = table.last()
    return AgglomerateFigures(
        samples=int(keep.sum()),
        window=(float(t[keep][0]), float(t[keep][-1])),
        mean_count=float(count.mean()),
        mean_d_dp=float((count * mean_d).sum() / total) if total else 0.0,
        max_d_dp=float(table.column("maxD_dp")[keep].max()),
        mean_lifetime=float(last["meanLifetime"]),
        n_ended=int(float(last["nEndedTotal"])),
        solids_fraction=float(np.mean(table.column("solidsFraction")[keep])),
    )
