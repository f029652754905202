"""Closures of cohesionModels::Gu (src/cohesiveKineticTheoryModels) against an
independent Python restatement of docs/model.md, the
analytic pressure derivative against central differences, the jamming limit,
finiteness at the limits, and every input check.

Test-cohesionModels evaluates the model cell by cell on a 1D mesh.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import mpmath as mp
import numpy as np
import pytest

from conftest import Runner

RHO, D, G = 1500.0, 148e-6, 9.81
ALPHA_MAX = 0.63
COLUMNS = "alpha Theta gammaDot sigmaC tauY WbyX muCoh pT pFC pCoh pPrime K".split()
F_PHI = (5e-4, 4.8e-3, -2.15e-2, 2.49e-2)


def write_case(case: Path, n: int) -> None:
    (case / "system").mkdir(parents=True, exist_ok=True)
    (case / "constant").mkdir(exist_ok=True)
    header = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"
    (case / "system/controlDict").write_text(
        header
        % "controlDict"
        + "application none;\nstartFrom startTime;\nstartTime 0;\n"
        "stopAt endTime;\nendTime 1;\ndeltaT 1;\nwriteControl timeStep;\n"
        "writeInterval 1;\n"
    )
    (case / "system/fvSchemes").write_text(
        header
        % "fvSchemes"
        + "ddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\n"
        "divSchemes { default none; }\nlaplacianSchemes { default none; }\n"
        "interpolationSchemes { default linear; }\n"
        "snGradSchemes { default corrected; }\n"
    )
    (case / "system/fvSolution").write_text(header % "fvSolution")
    (case / "system/blockMeshDict").write_text(
        header % "blockMeshDict" + "vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0)"
        " (0 0 1) (1 0 1) (1 1 1) (0 1 1));\n"
        f"blocks (hex (0 1 2 3 4 5 6 7) ({n} 1 1) simpleGrading (1 1 1));\n"
        "boundary ( walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4)"
        " (3 7 6 2) (0 3 2 1) (4 5 6 7)); } );\n"
    )


def fmt(values: Sequence[float]) -> str:
    return "(" + " ".join(repr(float(v)) for v in values) + ")"


def evaluate(
    foam: Runner,
    case: Path,
    alpha: Sequence[float],
    theta: Sequence[float] | None = None,
    gamma_dot: Sequence[float] | None = None,
    coeffs: str = "N_Bo 960; alphaCoh1 5e-2;",
    model: str = "Gu",
    alpha_max: float = ALPHA_MAX,
    check: bool = True,
    model_body: str | None = None,
) -> dict[str, np.ndarray] | str:
    n = len(alpha)
    theta = [1e-3] * n if theta is None else theta
    gamma_dot = [1.0] * n if gamma_dot is None else gamma_dot
    if (
        not (case / "constant/polyMesh").is_dir()
        or getattr(evaluate, "_n", {}).get(case) != n
    ):
        write_case(case, n)
        foam(["blockMesh"], cwd=case, log="log.blockMesh")
        evaluate._n = {**getattr(evaluate, "_n", {}), case: n}  # type: ignore[attr-defined]
    (case / "system/cohesionTestDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary;"
        " object cohesionTestDict; }\n"
        f"alphaMax {alpha_max};\nrho {RHO};\nd {D};\ng {G};\n"
        + (
            f"model {{ {model_body} }}\n"
            if model_body is not None
            else f"model {{ cohesionModel {model}; GuCoeffs {{ {coeffs} }} }}\n"
        )
        + f"alpha {fmt(alpha)};\nTheta {fmt(theta)};\ngammaDot {fmt(gamma_dot)};\n"
    )
    proc = foam(["Test-cohesionModels"], cwd=case, check=check)
    if not check:
        assert proc.returncode != 0, "expected a fatal error"
        return proc.stdout + proc.stderr
    rows = np.array(
        [
            [float(v) for v in line.split()[1:]]
            for line in proc.stdout.splitlines()
            if line.startswith("row ")
        ]
    )
    return {name: rows[:, i] for i, name in enumerate(COLUMNS)}


# -- Independent restatement of docs/model.md --------------------------------


def sigma_c(n_bo: float) -> float:
    return math.pi / 6 * n_bo * RHO * G * D


def f_phi(e: float) -> float:
    return sum(c * e ** (k + 1) for k, c in enumerate(F_PHI))


def tau_y(e: float, n_bo: float, e_c: float = 0.6, delta: float = 1e-6) -> float:
    return sigma_c(n_bo) * max(f_phi(e), 0.0) / max(e_c - e, delta)


def w_by_x(x: float, method: str) -> float:
    if x == 0:
        return 1.0
    if method == "exact":
        return float(mp.lambertw(mp.mpf(x)).real / x)
    lg = math.log1p(x)
    return lg * (1 - math.log1p(lg) / (2 + lg)) / x


def p_coh(
    e: float,
    n_bo: float,
    a1: float,
    a2: float = 3e-3,
    e_a: float = 0.5,
    e_c: float = 0.6,
    delta: float = 1e-6,
    capped: bool = True,
) -> float:
    if capped and e >= e_c:
        return 0.0
    s = sigma_c(n_bo)
    fc = a2 * s * max(e - e_a, 0.0) ** 2 / max(e_c - e, delta)
    return -a1 * s * e**2 + fc


@pytest.fixture(scope="module")
def case(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("cohesionModels")


STATES = [
    (0.05, 1e-2, 5.0),
    (0.30, 1e-4, 1.0),
    (0.45, 1e-3, 0.0),
    (0.52, 1e-5, 10.0),
    (0.58, 0.0, 1e-3),
    (0.595, 1e-1, 100.0),
]


@pytest.mark.parametrize("method", ["winitzki", "exact"])
def test_closures_against_hand_values(foam: Runner, case: Path, method: str) -> None:
    alpha, theta, gd = (list(v) for v in zip(*STATES, strict=True))
    out = evaluate(
        foam,
        case,
        alpha,
        theta,
        gd,
        coeffs=f"N_Bo 960; alphaCoh1 5e-2; alphaCoh3 0.7; aW 2; lambertW {method};",
    )
    assert isinstance(out, dict)
    s = sigma_c(960)
    for i, (e, th, g) in enumerate(STATES):
        ty = tau_y(e, 960)
        x = 2 * RHO * th / ty
        wx = w_by_x(x, method)
        expected = {
            "sigmaC": s,
            "tauY": ty,
            "WbyX": wx,
            "muCoh": ty * wx / max(g, 1e-6),
            "pT": -5e-2 * s * e**2,
            "pFC": 3e-3 * s * max(e - 0.5, 0) ** 2 / (0.6 - e),
            "pCoh": p_coh(e, 960, 5e-2),
            "K": 0.7 * ty * wx / D,
        }
        for name, value in expected.items():
            assert out[name][i] == pytest.approx(value, rel=1e-12, abs=1e-300), (
                name,
                e,
                th,
                g,
            )
    # sanity of the scale itself: sigma_c = F_coh,max/d^2, F = N_Bo m_p g
    m_p = RHO * math.pi * D**3 / 6
    assert out["sigmaC"][0] == pytest.approx(960 * m_p * G / D**2, rel=1e-14)


def fd_check(
    foam: Runner, case: Path, points: list[float], coeffs: str, capped: bool
) -> None:
    h = 1e-7
    alpha = points + [p + h for p in points] + [p - h for p in points]
    out = evaluate(foam, case, alpha, coeffs=coeffs)
    assert isinstance(out, dict)
    n = len(points)
    fd = (out["pCoh"][n : 2 * n] - out["pCoh"][2 * n :]) / (2 * h)
    analytic = out["pPrime"][:n]
    scale = np.maximum(np.abs(analytic), 1e-8 * sigma_c(960))
    assert np.max(np.abs(fd - analytic) / scale) < 1e-6, list(
        zip(points, fd, analytic, strict=True)
    )
    # and the derivative really changes sign: tension below, force chains above
    assert analytic.min() < 0 < analytic.max() or not capped


def test_pressure_derivative_capped(foam: Runner, case: Path) -> None:
    points = [0.01, 0.1, 0.3, 0.49, 0.4999, 0.5001, 0.51, 0.55, 0.58, 0.595, 0.599]
    fd_check(foam, case, points, "N_Bo 960; alphaCoh1 5e-2; jammingLimit capped;", True)


def test_pressure_derivative_unlimited(foam: Runner, case: Path) -> None:
    points = [0.01, 0.3, 0.4999, 0.5001, 0.55, 0.599, 0.6005, 0.61, 0.62]
    fd_check(
        foam,
        case,
        points,
        "N_Bo 960; alphaCoh1 5e-2; alphaCoh2 1e-2; jammingLimit unlimited;",
        False,
    )


def test_capped_versus_unlimited(foam: Runner, case: Path) -> None:
    alpha = [0.3, 0.55, 0.6, 0.61, 0.62]
    capped = evaluate(foam, case, alpha, coeffs="N_Bo 960; jammingLimit capped;")
    unlimited = evaluate(foam, case, alpha, coeffs="N_Bo 960; jammingLimit unlimited;")
    assert isinstance(capped, dict) and isinstance(unlimited, dict)
    # identical below eps_c
    for name in ("pT", "pFC", "pCoh", "pPrime"):
        np.testing.assert_array_equal(capped[name][:2], unlimited[name][:2])
    # capped: nothing at and above eps_c
    for name in ("pT", "pFC", "pCoh", "pPrime"):
        assert np.all(capped[name][2:] == 0), name
    # unlimited: the formula with eps_c - eps_s held at delta
    for i, e in enumerate(alpha[2:], start=2):
        assert unlimited["pCoh"][i] == pytest.approx(
            p_coh(e, 960, 3e-3, capped=False), rel=1e-12
        )
        assert unlimited["pCoh"][i] > 1e3 * sigma_c(960) * 3e-3 * 0.01
    # the yield stress keeps growing with eps_s in both
    assert np.all(np.diff(capped["tauY"]) > 0)


def test_yield_stress_limit_held_versus_capped(foam: Runner, case: Path) -> None:
    """yieldStressLimit: held keeps tau_y = sigma_c f/max(eps_c - eps, delta)
    above eps_c; capped zeroes tau_y (and so mu_coh and the dissipation) at
    and above eps_c, like the capped pressure; both equal below eps_c."""
    alpha = [0.3, 0.55, 0.6, 0.61, 0.62]
    theta = [1e-4] * len(alpha)
    gd = [1.0] * len(alpha)
    base = "N_Bo 960; alphaCoh1 5e-2;"
    held = evaluate(foam, case, alpha, theta, gd, coeffs=base)
    explicit = evaluate(
        foam, case, alpha, theta, gd, coeffs=base + " yieldStressLimit held;"
    )
    capped = evaluate(
        foam, case, alpha, theta, gd, coeffs=base + " yieldStressLimit capped;"
    )
    assert isinstance(held, dict) and isinstance(explicit, dict)
    assert isinstance(capped, dict)
    for name in COLUMNS:
        np.testing.assert_array_equal(held[name], explicit[name])  # the default
    for i, e in enumerate(alpha):
        assert held["tauY"][i] == pytest.approx(tau_y(e, 960), rel=1e-12)
    # the held value at eps_c and above is sigma_c f/delta: huge, not zero
    assert held["tauY"][2] > 1e3 * held["tauY"][1]
    for name in ("tauY", "muCoh", "K"):
        np.testing.assert_array_equal(capped[name][:2], held[name][:2])
        assert np.all(capped[name][2:] == 0), name
        assert np.all(held[name][2:] > 0), name
    # the pressure does not depend on this switch
    for name in ("pT", "pFC", "pCoh", "pPrime"):
        np.testing.assert_array_equal(capped[name], held[name])


def test_finite_at_the_limits(foam: Runner, case: Path) -> None:
    alpha = [0.0, 0.0, 0.3, 0.6, ALPHA_MAX, 1e-300]
    theta = [0.0, 1.0, 0.0, 0.0, 0.0, 0.0]
    gd = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    for coeffs in (
        "N_Bo 960; alphaCoh1 10;",
        "N_Bo 0;",
        "Fmax 0;",
        "N_Bo 3840; jammingLimit unlimited; lambertW exact;",
    ):
        out = evaluate(foam, case, alpha, theta, gd, coeffs=coeffs)
        assert isinstance(out, dict)
        for name, values in out.items():
            assert np.all(np.isfinite(values)), (coeffs, name, values)
    # W(x)/x is 1 at Theta = 0 (cohesion dominates) ...
    out = evaluate(foam, case, alpha, theta, gd)
    assert isinstance(out, dict)
    assert out["WbyX"][2] == 1.0
    # ... and N_Bo = 0 adds exactly nothing
    zero = evaluate(foam, case, alpha, theta, gd, coeffs="N_Bo 0;")
    assert isinstance(zero, dict)
    for name in ("sigmaC", "tauY", "muCoh", "pT", "pFC", "pCoh", "pPrime", "K"):
        assert np.all(zero[name] == 0), name


BAD_INPUTS = [
    ("N_Bo -1;", "N_Bo", ">= 0"),
    ("N_Bo 960; Fmax 1e-6;", "Fmax", "both"),
    ("alphaCoh1 3e-3;", "N_Bo", "neither"),
    ("N_Bo 960; alphaCoh1 -1;", "alphaCoh1", ">= 0"),
    ("N_Bo 960; alphaCoh2 -1e-3;", "alphaCoh2", ">= 0"),
    ("N_Bo 960; alphaCoh3 -1;", "alphaCoh3", ">= 0"),
    ("N_Bo 960; aW 0;", "aW", "> 0"),
    ("N_Bo 960; alphaA 0;", "alphaA", "> 0"),
    ("N_Bo 960; alphaA 0.6; alphaC 0.6;", "alphaA", "alphaA < alphaC"),
    ("N_Bo 960; alphaC 0.64;", "alphaC", "<= 0.63"),
    ("N_Bo 960; delta 0;", "delta", "> 0"),
    ("N_Bo 960; gammaDotSmall -1;", "gammaDotSmall", "> 0"),
    ("N_Bo 960; lambertW newton;", "newton", "winitzki"),
    ("N_Bo 960; jammingLimit soft;", "soft", "unlimited"),
    ("N_Bo 960; yieldStressLimit hold;", "hold", "capped"),
    ("N_Bo 960; shearStress viscous;", "viscous", "kinetic"),
]


@pytest.mark.parametrize(("coeffs", "entry", "valid"), BAD_INPUTS)
def test_input_check(
    foam: Runner, case: Path, coeffs: str, entry: str, valid: str
) -> None:
    message = evaluate(foam, case, [0.3], coeffs=coeffs, check=False)
    assert isinstance(message, str)
    assert "FOAM FATAL IO ERROR" in message
    assert entry in message and valid in message, message
    assert "cohesionTestDict" in message  # the dictionary is named


def test_unknown_cohesion_model(foam: Runner, case: Path) -> None:
    message = evaluate(foam, case, [0.3], model="Gus", check=False)
    assert isinstance(message, str)
    assert "Unknown cohesionModel type Gus" in message
    assert "Gu" in message and "none" in message


def test_annotated_dictionary_is_valid(foam: Runner, case: Path) -> None:
    """etc/caseDicts/cohesiveKineticTheory: its GuCoeffs construct the model
    and give the documented defaults' values (alpha_coh,1 = 3e-3)."""
    from conftest import TOP

    annotated = TOP / "etc/caseDicts/cohesiveKineticTheory"
    body = foam(
        [
            "foamDictionary",
            "-entry",
            "RAS/kineticTheoryCoeffs/GuCoeffs",
            "-value",
            annotated,
        ]
    ).stdout
    coeffs = body.strip().strip("{}").strip()
    out = evaluate(foam, case, [0.3, 0.55], coeffs=coeffs)
    assert isinstance(out, dict)
    assert out["pT"][0] == pytest.approx(-3e-3 * sigma_c(960) * 0.09, rel=1e-12)


# -- Strict dictionaries (issue 14) ------------------------------------------


def fatal(foam: Runner, case: Path, model_body: str) -> str:
    message = evaluate(foam, case, [0.3], model_body=model_body, check=False)
    assert isinstance(message, str)
    assert "FOAM FATAL IO ERROR" in message, message
    assert "cohesionTestDict" in message  # the dictionary is named
    return message


@pytest.mark.parametrize(
    "body",
    [
        "cohesionmodel Gu; GuCoeffs { N_Bo 960; }",  # misspelled
        "GuCoeffs { N_Bo 960; }",  # missing
    ],
)
def test_cohesion_model_is_required(foam: Runner, case: Path, body: str) -> None:
    """Before: exit 0 and 'Selecting cohesionModel none', a run without
    cohesion.  Now an error naming the entry and the valid types."""
    message = fatal(foam, case, body)
    assert "Entry 'cohesionModel' is missing" in message
    assert "(Gu none)" in message


@pytest.mark.parametrize(
    ("coeffs", "unknown", "hint"),
    [
        ("N_Bo 960; alphacoh1 0.5;", "'alphacoh1'", "did you mean 'alphaCoh1'?"),
        ("N_Bo 960; jamming capped;", "'jamming'", "jammingLimit"),
        ("N_Bo 960; note { a 1; }", "'note'", "'notes' (ignored"),
    ],
)
def test_unknown_gu_coefficient(
    foam: Runner, case: Path, coeffs: str, unknown: str, hint: str
) -> None:
    """Before: the misspelled coefficient was ignored and the default used."""
    message = fatal(foam, case, f"cohesionModel Gu; GuCoeffs {{ {coeffs} }}")
    assert f"Unknown entry {unknown}" in message, message
    assert hint in message
    # every valid entry is listed
    for key in ("N_Bo", "Fmax", "alphaCoh1", "alphaCoh2", "lambertW", "shearStress"):
        assert key in message


def test_notes_are_ignored(foam: Runner, case: Path) -> None:
    """The documented opt-out: a 'notes' entry, of any kind, is ignored (the
    alpha_coh,1 inside it does not replace the default 3e-3)."""
    out = evaluate(
        foam,
        case,
        [0.3],
        coeffs='N_Bo 960; notes { alphaCoh1 0.5; source "Table 5"; }',
    )
    assert isinstance(out, dict)
    assert out["pT"][0] == pytest.approx(-3e-3 * sigma_c(960) * 0.09, rel=1e-12)
    out = evaluate(foam, case, [0.3], coeffs='N_Bo 960; notes "tried 0.5 too";')
    assert isinstance(out, dict)


def test_misspelled_gu_coeffs(foam: Runner, case: Path) -> None:
    """Before: "Give exactly one of 'N_Bo' ... neither is given", although
    N_Bo was given (in the misspelled sub-dictionary)."""
    message = fatal(foam, case, "cohesionModel Gu; Gucoeffs { N_Bo 960; }")
    assert "needs the sub-dictionary GuCoeffs" in message
    assert "misspelled as 'Gucoeffs'" in message
    assert "neither" not in message


@pytest.mark.parametrize("key", ["N_Bo", "Fmax"])
def test_strength_bound_is_stated(foam: Runner, case: Path, key: str) -> None:
    """Before: N_Bo 1e300 was refused with "valid is N_Bo >= 0", which it
    satisfies.  The message states the bound that is enforced, and at the
    bound the closures are finite."""
    message = fatal(foam, case, f"cohesionModel Gu; GuCoeffs {{ {key} 1e300; }}")
    assert f"{key} >= 0 and {key} <= 1e+15" in message, message
    alpha = [0.0, 0.3, 0.55, 0.599999, 0.6, 0.62]
    for extra in ("", "alphaCoh1 10; jammingLimit unlimited; lambertW exact;"):
        out = evaluate(
            foam,
            case,
            alpha,
            [0.0, 1e-3, 1.0, 0.0, 0.0, 0.0],
            [0.0] * 6,
            coeffs=f"{key} 1e15; {extra}",
        )
        assert isinstance(out, dict)
        for name, values in out.items():
            assert np.all(np.isfinite(values)), (extra, name, values)
