"""Model switches as a dimension of a study (issue 13).

``cohesivefoam regime-map --switch NAME=V1,V2`` runs every point once per
value; several ``--switch`` options give their product.  A switch is one
dictionary entry of the template case:

- the readings the study leaves open, known by name, with their valid
  values checked before anything is written (``KNOWN``): the cohesion
  model's (``cohesiveHeating``, ``dissipationTerm``, ``yieldStressLimit``,
  ...) in ``constant/turbulenceProperties.particles`` and the case's
  (``specularity``, ``dragModel``) in the parameters file;
- any other entry, given as ``FILE:KEY/KEY/...=V1,V2`` (the file relative
  to the template, the keys as foamDictionary's ``-entry`` spells them); it
  must exist in the template, and its values are the case's to check (the
  solver's fatal error fails the point, with its message).

A point's switches are part of its name (``..._u5_dissipationTerm-source``)
and of its record (the ``switches`` column of ``regime-map.csv``).
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from foamlib import FoamFile

TURBULENCE_FILE = "constant/turbulenceProperties.particles"
GU_COEFFS = ("RAS", "kineticTheoryCoeffs", "GuCoeffs")
#: Placeholder for the study's parameters file (``--parameters-file``)
PARAMETERS = "<parameters>"

#: The drag laws of the tutorials' ``-drag`` (tutorials/cohesiveFluidisedBed/
#: common/RunFunctions, ``dragLaws``; a test keeps the two lists equal)
DRAG_LAWS = ("SyamlalOBrien", "GidaspowErgunWenYu", "WenYu", "Ergun", "Gibilaro")

_TRUE = ("on", "yes", "true", "y")
_FALSE = ("off", "no", "false", "n", "none")

#: What a switch value may look like: it becomes part of a directory name
_VALUE = re.compile(r"[A-Za-z0-9.+-]+")


class SwitchError(ValueError):
    """A bad --switch specification (the message names it)."""


@dataclass(frozen=True)
class Switch:
    """One dictionary entry a study may vary."""

    name: str
    file: str  # relative to the case, or PARAMETERS
    keys: tuple[str, ...]
    #: valid values (None: not checked here)
    choices: tuple[str, ...] | None = None
    #: a number in [low, high] instead of a word
    bounds: tuple[float, float] | None = None
    #: known switches may be added when the template leaves them out (the
    #: model's default applies there); others must exist
    may_add: bool = False

    def check(self, value: str) -> str | float:
        """The value as written to the dictionary, or SwitchError."""
        if not _VALUE.fullmatch(value):
            raise SwitchError(
                f"--switch {self.name}: value {value!r} may hold only letters, "
                "digits and . + -"
            )
        if self.bounds is not None:
            low, high = self.bounds
            try:
                number = float(value)
            except ValueError:
                number = math.nan
            if not (math.isfinite(number) and low <= number <= high):
                raise SwitchError(
                    f"--switch {self.name}: {value!r} is not a number in "
                    f"[{low:g}, {high:g}]"
                )
            return number
        if self.choices is not None and value not in self.choices:
            raise SwitchError(
                f"--switch {self.name}: {value!r} is not one of "
                + ", ".join(self.choices)
            )
        if self.choices is None:
            # any entry: a value that reads as a number is written as one
            # (foamlib refuses a string that would read back as a number)
            try:
                number = float(value)
            except ValueError:
                return value
            if math.isfinite(number):
                return number
        return value


def _gu(name: str, *choices: str) -> Switch:
    return Switch(name, TURBULENCE_FILE, (*GU_COEFFS, name), choices, may_add=True)


#: The readings the study leaves open, by name (defaults first)
KNOWN: dict[str, Switch] = {
    s.name: s
    for s in (
        _gu("cohesiveHeating", "off", "on"),
        _gu("dissipationTerm", "sink", "source", "boundedSource", "off"),
        _gu("yieldStressLimit", "held", "capped"),
        _gu("jammingLimit", "capped", "unlimited"),
        _gu("scaleBulkViscosity", "off", "on"),
        _gu("shearStress", "kinetic", "total"),
        _gu("lambertW", "winitzki", "exact"),
        Switch("specularity", PARAMETERS, ("specularity",), bounds=(0.0, 1.0)),
        Switch("dragModel", PARAMETERS, ("dragModel",), DRAG_LAWS),
    )
}


@dataclass(frozen=True)
class Setting:
    """A switch at one value: what a point runs."""

    name: str
    file: str
    keys: tuple[str, ...]
    value: str | float
    may_add: bool = False

    @property
    def label(self) -> str:
        value = self.value
        text = f"{value:.12g}" if isinstance(value, float) else value
        return f"{self.name}={text}"

    def as_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "file": self.file,
            "keys": list(self.keys),
            "value": self.value,
            "may_add": self.may_add,
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Setting:
        value = data["value"]
        return cls(
            str(data["name"]),
            str(data["file"]),
            tuple(str(k) for k in data["keys"]),
            float(value) if isinstance(value, int | float) else str(value),
            bool(data.get("may_add", False)),
        )


def parse_switch(spec: str) -> list[Setting]:
    """``NAME=V1,V2`` (a known switch) or ``FILE:KEY/KEY=V1,V2``: one Setting
    per value, in the order given (duplicates dropped)."""
    where, sep, values_text = spec.partition("=")
    values = [v.strip() for v in values_text.split(",") if v.strip()]
    if not sep or not where.strip() or not values:
        raise SwitchError(
            f"--switch {spec!r}: use NAME=V1,V2 (known: {', '.join(KNOWN)}) "
            "or FILE:KEY/KEY=V1,V2"
        )
    where = where.strip()
    if ":" in where:
        file, _, path = where.partition(":")
        keys = tuple(k for k in path.split("/") if k)
        if not file or not keys or Path(file).is_absolute() or ".." in Path(file).parts:
            raise SwitchError(
                f"--switch {spec!r}: FILE must be a path inside the template "
                "and KEY/KEY the entry (e.g. constant/phaseProperties:pMin)"
            )
        switch = Switch(keys[-1], file, keys)
    elif where in KNOWN:
        switch = KNOWN[where]
    else:
        raise SwitchError(
            f"--switch {spec!r}: unknown switch {where!r}; known: "
            f"{', '.join(KNOWN)} (or give FILE:KEY/KEY=V1,V2)"
        )
    out: list[Setting] = []
    for text in values:
        setting = Setting(
            switch.name, switch.file, switch.keys, switch.check(text), switch.may_add
        )
        if setting not in out:
            out.append(setting)
    return out


def combinations(specs: Sequence[str]) -> list[tuple[Setting, ...]]:
    """The product of the --switch options: one tuple per variant (a single
    empty tuple without any)."""
    variants: list[tuple[Setting, ...]] = [()]
    seen: set[str] = set()
    for spec in specs:
        settings = parse_switch(spec)
        name = settings[0].name
        if name in seen:
            raise SwitchError(f"--switch {name} is given twice: list its values once")
        seen.add(name)
        variants = [(*v, s) for v in variants for s in settings]
    return variants


def label(settings: Sequence[Setting]) -> str:
    """``a=x; b=y`` (empty: the template as it is)."""
    return "; ".join(s.label for s in settings)


def name_suffix(settings: Sequence[Setting]) -> str:
    return "".join(f"_{s.label.replace('=', '-')}" for s in settings)


def resolve_file(setting: Setting, parameters_file: str) -> str:
    return parameters_file if setting.file == PARAMETERS else setting.file


def check_template(
    template: Path, variants: Sequence[tuple[Setting, ...]], parameters_file: str
) -> None:
    """Every switched entry is in the template (or, for a known switch, its
    dictionary is): checked before the study writes anything."""
    checked: set[tuple[str, tuple[str, ...]]] = set()
    for variant in variants:
        for s in variant:
            rel = resolve_file(s, parameters_file)
            if (rel, s.keys) in checked:
                continue
            checked.add((rel, s.keys))
            path = template / rel
            if not path.is_file():
                raise SwitchError(
                    f"--switch {s.name}: the template has no {rel} ({path})"
                )
            f = FoamFile(path)
            wanted = s.keys[:-1] if s.may_add else s.keys
            if wanted and wanted not in f:
                raise SwitchError(
                    f"--switch {s.name}: {path} has no entry {'/'.join(wanted)}"
                    " (the study only changes entries the case has)"
                )


def apply(case_file: Path, setting: Setting) -> None:
    """Set the entry in the case's (private) copy and read it back."""
    f = FoamFile(case_file)
    with f:
        f[setting.keys] = setting.value
    got = FoamFile(case_file).get(setting.keys)
    try:
        wanted: float | None = float(setting.value)
    except ValueError:
        wanted = None
    if isinstance(got, bool):
        # foamlib reads on/off, yes/no, true/false as booleans
        ok = str(setting.value) in (_TRUE if got else _FALSE)
    elif wanted is not None and isinstance(got, int | float):
        ok = math.isclose(float(got), wanted, rel_tol=1e-12, abs_tol=0.0)
    else:
        ok = str(got) == str(setting.value)
    if not ok:
        raise SwitchError(
            f"{case_file}: {'/'.join(setting.keys)} is {got!r} after setting it "
            f"to {setting.value!r}"
        )
