"""Write reference.dat: W(x) and W(x)/x of the principal Lambert W branch.

Computed independently of the C++ code with mpmath at 50 significant digits,
on 20 log-spaced points per decade over x in [1e-12, 1e12] plus a few
extreme values.  Rerun only to change the sample points:

    .venv/bin/python tests/lambertW/make_reference.py
"""

from pathlib import Path

import mpmath as mp

mp.mp.dps = 50


def main() -> None:
    xs = [mp.mpf(10) ** (mp.mpf(k) / 20) for k in range(-240, 241)]
    xs += [mp.mpf("1e-300"), mp.mpf("1e-100"), mp.mpf("1e100"), mp.mpf("1e300")]
    lines = ["# x  W(x)  W(x)/x   (mpmath, 50 digits; principal branch)"]
    for x in xs:
        w = mp.lambertw(x).real
        lines.append(f"{mp.nstr(x, 25)} {mp.nstr(w, 25)} {mp.nstr(w / x, 25)}")
    out = Path(__file__).with_name("reference.dat")
    out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
