"""Model switches as a dimension of a study (issue 13).

``cohesivefoam regime-map --switch NAME=V1,V2`` runs every point once per
value; several ``--switch`` options give their product.  A switch is one
dictionary entry of the template case:

- the readings the study leaves open, known by name, with their valid
  values checked before anything is written (``KNOWN``): the cohesion
  model's (``cohesiveHeating``, ``dissipationTerm``, ``yieldStressLimit``,
  ...) in ``constant/turbulenceProperties.particles`` and the case's
  (``specularity``, ``wallAdhesion``, ``frontAndBackWalls``, ``dragModel``)
  in the parameters file;
- any other entry, given as ``FILE:KEY/KEY/...=V1,V2`` (the file relative
  to the template, the keys as foamDictionary's ``-entry`` spells them); it
  must exist in the template, and its values are the case's to check (the
  solver's fatal error fails the point, with its message);
- the mesh (``resolution``, one of the template's ``resolutions`` in
  ``system/meshParameters``) and the bed's depth (``geometry``: ``2D``, one
  cell deep with empty front and back, or ``pseudo2D``, the study's: the
  resolution's ``nDepth`` cells deep between front and back walls, which
  take the side walls' conditions, as liBedPseudo2D builds it; issue 13,
  docs/model-identification.md, "The front and back walls hold the bed").
  That file is edited as text: foamlib cannot
  parse its ``${resolutions.${resolution}.nx}`` (nor can it any file with
  such nested variables; a FILE:KEY switch on one is refused with that
  reason, not a traceback).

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

from foamlib import FoamFile, FoamFileDecodeError

TURBULENCE_FILE = "constant/turbulenceProperties.particles"
GU_COEFFS = ("RAS", "kineticTheoryCoeffs", "GuCoeffs")
#: Placeholder for the study's parameters file (``--parameters-file``)
PARAMETERS = "<parameters>"
#: The cohesiveFluidisedBed tutorials' mesh choice (blockMeshDict reads it)
MESH_PARAMETERS = "system/meshParameters"

#: The drag laws of the tutorials' ``-drag`` (tutorials/cohesiveFluidisedBed/
#: common/RunFunctions, ``dragLaws``; a test keeps the two lists equal)
DRAG_LAWS = ("SyamlalOBrien", "GidaspowErgunWenYu", "WenYu", "Ergun", "Gibilaro")

_TRUE = ("on", "yes", "true", "y")
_FALSE = ("off", "no", "false", "n", "none")

#: The top-level meshParameters entries each ``geometry`` sets (blockMeshDict
#: reads them; liBedPseudo2D/system/meshParameters overrides the same two)
GEOMETRIES: dict[str, tuple[tuple[str, str], ...]] = {
    "2D": (("frontAndBackType", "empty"), ("nz", "1")),
    "pseudo2D": (
        ("frontAndBackType", "wall"),
        ("nz", "${resolutions.${resolution}.nDepth}"),
    ),
}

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
    #: a top-level ``KEY value;`` line edited as text (a file foamlib cannot
    #: parse); its valid values come from the template (check_template)
    text: bool = False
    #: for a text switch whose value stands for several lines: each value's
    #: (KEY, text) pairs (None: the value itself, in the line of keys[-1])
    entries: tuple[tuple[str, tuple[tuple[str, str], ...]], ...] | None = None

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
        Switch("wallAdhesion", PARAMETERS, ("wallAdhesion",), bounds=(0.0, math.inf)),
        Switch("frontAndBackWalls", PARAMETERS, ("frontAndBackWalls",), ("off", "on")),
        Switch("dragModel", PARAMETERS, ("dragModel",), DRAG_LAWS),
        Switch("resolution", MESH_PARAMETERS, ("resolution",), text=True),
        Switch(
            "geometry",
            MESH_PARAMETERS,
            tuple(key for key, _ in GEOMETRIES["2D"]),
            tuple(GEOMETRIES),
            text=True,
            entries=tuple(GEOMETRIES.items()),
        ),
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
    text: bool = False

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
            "text": self.text,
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
            bool(data.get("text", False)),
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
            switch.name,
            switch.file,
            switch.keys,
            switch.check(text),
            switch.may_add,
            switch.text,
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
    checked: set[tuple[str, tuple[str, ...], str | float]] = set()
    for variant in variants:
        values = {s.name: s.value for s in variant}
        if (
            values.get("geometry") == "pseudo2D"
            and values.get("frontAndBackWalls") == "on"
        ):
            raise SwitchError(
                "--switch frontAndBackWalls=on with geometry=pseudo2D: that bed "
                "resolves its front and back walls (the stress stands for them "
                "on the 2D bed)"
            )
        for s in variant:
            rel = resolve_file(s, parameters_file)
            if (rel, s.keys, s.value) in checked:
                continue
            checked.add((rel, s.keys, s.value))
            path = template / rel
            if not path.is_file():
                raise SwitchError(
                    f"--switch {s.name}: the template has no {rel} ({path})"
                )
            if s.text:
                _check_text_entry(path, s)
                continue
            f = FoamFile(path)
            wanted = s.keys[:-1] if s.may_add else s.keys
            try:
                found = not wanted or wanted in f
            except FoamFileDecodeError as err:
                raise SwitchError(
                    f"--switch {s.name}: foamlib cannot parse {path} "
                    f"({str(err).splitlines()[0]}), so the study cannot set "
                    "entries in it"
                ) from None
            if not found:
                raise SwitchError(
                    f"--switch {s.name}: {path} has no entry {'/'.join(wanted)}"
                    " (the study only changes entries the case has)"
                )


def mesh_parameters_text(path: Path, depth: int = 0) -> str:
    """The text of a meshParameters file without comments, its ``#include``
    files in place (read as text: see the module's docstring)."""
    text = re.sub(r"//.*", "", path.read_text(errors="replace"))
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.DOTALL)

    def include(m: re.Match[str]) -> str:
        inc = (path.parent / m.group(1)).resolve()
        return (
            mesh_parameters_text(inc, depth + 1) if depth < 3 and inc.is_file() else ""
        )

    return re.sub(r'^\s*#include\s+"([^"]+)"', include, text, flags=re.MULTILINE)


def _top_entry(key: str) -> re.Pattern[str]:
    """A top-level ``KEY value;`` line (at the start of a line)."""
    return re.compile(rf"^({key})([ \t]+)([^;\n]*);", re.MULTILINE)


def top_entries(text: str) -> dict[str, str]:
    """The top-level ``KEY value;`` entries of a meshParameters text (the
    last one of a key wins, as in OpenFOAM)."""
    return {m.group(1): m.group(3).strip() for m in _top_entry(r"\w+").finditer(text)}


def resolutions(text: str) -> dict[str, dict[str, str]]:
    """The ``resolutions`` block of a meshParameters text: each resolution's
    entries (``nx``, ``ny``, ``nDepth``); empty when there is none."""
    block = re.search(r"^resolutions\s*\{((?:[^{}]|\{[^{}]*\})*)\}", text, re.M)
    if block is None:
        return {}
    return {
        name: dict(re.findall(r"(\w+)\s+([^;\s]+)\s*;", body))
        for name, body in re.findall(r"(\w+)\s*\{([^{}]*)\}", block.group(1))
    }


def mesh_size(
    path: Path, resolution: str | None = None, geometry: str | None = None
) -> int | None:
    """nx * ny * nz of a meshParameters file at its own resolution, or at
    ``resolution``, and its own depth or ``geometry``'s; None when the file
    does not say (nz may name the resolution's nDepth, as liBedPseudo2D's
    does)."""
    text = mesh_parameters_text(path)
    top = top_entries(text)
    sizes = resolutions(text).get(resolution or top.get("resolution", ""))
    if sizes is None:
        return None
    nz_text = dict(GEOMETRIES[geometry])["nz"] if geometry else top.get("nz", "1")
    nz = sizes.get("nDepth", "1") if "nDepth" in nz_text else nz_text
    try:
        dims = (int(sizes["nx"]), int(sizes["ny"]), int(nz))
    except (KeyError, ValueError):
        return None
    return math.prod(dims) if min(dims) > 0 else None


def text_entries(setting: Setting) -> tuple[tuple[str, str], ...]:
    """The (KEY, text) lines a text setting writes: its switch's entries for
    its value, else the value in the line of its last key."""
    known = KNOWN.get(setting.name)
    if known is not None and known.entries is not None:
        return dict(known.entries)[str(setting.value)]
    return ((setting.keys[-1], str(setting.value)),)


def _check_text_entry(path: Path, s: Setting) -> None:
    text = mesh_parameters_text(path)
    per_resolution = resolutions(text)
    for key, value in text_entries(s):
        if len(_top_entry(re.escape(key)).findall(text)) != 1:
            raise SwitchError(
                f"--switch {s.name}: {path} has no single top-level entry {key}"
            )
        # a line that reads an entry of the resolution in use needs it in
        # every resolution (e.g. nDepth, the cells across the depth)
        for needed in re.findall(r"\$\{resolutions\.\$\{resolution\}\.(\w+)\}", value):
            missing = [n for n, r in per_resolution.items() if needed not in r]
            if missing:
                raise SwitchError(
                    f"--switch {s.name}: the resolutions {', '.join(missing)} "
                    f"of {path} have no {needed}"
                )
    if s.name == "resolution":
        names = tuple(resolutions(text))
        if str(s.value) not in names:
            raise SwitchError(
                f"--switch resolution: {s.value!r} is not one of the template's "
                f"resolutions ({', '.join(names) or 'none'}, in {path})"
            )


def apply(case_file: Path, setting: Setting) -> None:
    """Set the entry in the case's (private) copy and read it back."""
    if setting.text:
        _apply_text(case_file, setting)
        return
    f = FoamFile(case_file)
    value: str | float | bool = setting.value
    known = KNOWN.get(setting.name)
    if known is not None and known.choices == ("off", "on"):
        # an OpenFOAM Switch: written as a bool (foamlib warns on a string
        # that reads back as one)
        value = value == "on"
    with f:
        f[setting.keys] = value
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


def _apply_text(case_file: Path, setting: Setting) -> None:
    """Replace the value of each top-level ``KEY value;`` line the setting
    writes (text_entries), keeping the rest of the file (comments included)
    as it is."""
    entries = text_entries(setting)
    text = case_file.read_text()
    for key, value in entries:
        pattern = _top_entry(re.escape(key))
        text, n = pattern.subn(
            lambda m, v=value: f"{m.group(1)}{m.group(2)}{v};", text, count=2
        )
        if n != 1:
            raise SwitchError(f"{case_file}: {n} top-level entries {key}, expected 1")
    case_file.write_text(text)
    now = mesh_parameters_text(case_file)
    for key, value in entries:
        got = _top_entry(re.escape(key)).findall(now)
        if [g[2].strip() for g in got] != [value]:
            raise SwitchError(
                f"{case_file}: {key} is {got!r} after setting it to {value!r}"
            )
