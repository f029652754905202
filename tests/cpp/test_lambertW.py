"""Lambert W (src/lambertW) against stored mpmath references.

reference.dat was written by tests/fixtures/lambertW/make_reference.py with mpmath at
50 digits, independently of the C++ code.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import TOP, Runner

REFERENCE = TOP / "tests/fixtures/lambertW/reference.dat"


def _reference() -> np.ndarray:
    return np.loadtxt(REFERENCE, comments="#")


def _evaluate(foam: Runner, xs: list[str]) -> np.ndarray:
    out = foam(["Test-lambertW"], stdin="\n".join(xs) + "\n").stdout
    return np.array([[float(v) for v in line.split()] for line in out.splitlines()])


@pytest.fixture(scope="module")
def table(foam: Runner) -> tuple[np.ndarray, np.ndarray]:
    ref = _reference()
    xs = [
        line.split()[0]
        for line in (REFERENCE).read_text().splitlines()
        if not line.startswith("#")
    ]
    return ref, _evaluate(foam, xs)


def _relerr(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.abs(a / b - 1)


def test_exact_to_1e14(table: tuple[np.ndarray, np.ndarray]) -> None:
    ref, got = table
    assert np.max(_relerr(got[:, 1], ref[:, 1])) < 1e-14
    assert np.max(_relerr(got[:, 3], ref[:, 2])) < 1e-14


def test_winitzki_within_its_bound(table: tuple[np.ndarray, np.ndarray]) -> None:
    """Winitzki's form is within 2 % everywhere, worst (1.97 %) near x = 2."""
    ref, got = table
    in_range = (ref[:, 0] >= 1e-12) & (ref[:, 0] <= 1e12)
    err = _relerr(got[in_range, 2], ref[in_range, 1])
    assert err.max() < 0.02
    # It really is Winitzki's formula: its known worst case is reproduced
    assert err.max() > 0.0195
    assert 1.0 < ref[in_range, 0][np.argmax(err)] < 4.0
    # and it is exact in both limits
    assert _relerr(got[0, 2], ref[0, 1]) < 1e-12
    assert np.max(_relerr(got[:, 4], ref[:, 2])[~in_range]) < 2e-4


def test_w_over_x_tends_to_one_without_cancellation(foam: Runner) -> None:
    xs = ["1e-300", "1e-200", "1e-100", "1e-30", "1e-16", "5e-324", "0"]
    got = _evaluate(foam, xs)
    for row in got:
        x = row[0]
        exact_limit = 1 - x  # W(x)/x = 1 - x + O(x^2)
        assert abs(row[3] - exact_limit) <= 2.3e-16, row  # one ulp of 1
        assert abs(row[4] - exact_limit) <= 2.3e-16, row  # one ulp of 1


def test_finite_at_zero_and_huge(foam: Runner) -> None:
    got = _evaluate(foam, ["0", "1.7976931348623157e308", "1e308", "inf"])
    zero, biggest, big, inf = got
    assert list(zero[1:]) == [0.0, 0.0, 1.0, 1.0, 1.0]
    for row in (biggest, big):
        assert all(math.isfinite(v) for v in row)
        assert 702 < row[1] < 704
    assert inf[1] == math.inf and inf[3] == 0.0 and inf[4] == 0.0
    assert not np.isnan(got).any()


def test_derivative_against_central_difference(foam: Runner) -> None:
    xs = np.logspace(-6, 6, 13)
    h = 1e-5 * xs
    rows = _evaluate(
        foam, [repr(float(v)) for v in np.concatenate([xs, xs + h, xs - h])]
    )
    n = len(xs)
    d_analytic = rows[:n, 5]
    d_fd = (rows[n : 2 * n, 1] - rows[2 * n :, 1]) / (2 * h)
    assert np.max(_relerr(d_analytic, d_fd)) < 1e-8
