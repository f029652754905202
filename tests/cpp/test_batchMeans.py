"""The batch-means standard error of the statistics (src/functionObjects/
batchMeans), through its self-checking application Test-batchMeans: AR(1)
series with a known variance of the mean, the naive error shown too small,
the ratio estimator against the delta method, bit-identical restarts, and
the stationarity check (drift: about standard normal for a stationary
series, |z| > 3 for a trend over the window)."""

from __future__ import annotations

from conftest import Runner


def test_batch_means_self_checks(foam: Runner) -> None:
    out = foam(["Test-batchMeans"], check=False)
    lines = out.stdout.splitlines()
    checks = [ln for ln in lines if ln.startswith(("PASS", "FAIL"))]
    print("\n".join(ln for ln in lines if ln.startswith(("AR(1)", "trend"))))
    assert len(checks) == 10, out.stdout[-2000:]
    assert all(ln.startswith("PASS") for ln in checks), "\n".join(checks)
    assert out.returncode == 0
