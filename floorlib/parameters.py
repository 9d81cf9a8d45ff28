"""Load and validate the floor parameter file: every value with its unit (pint) and source.

The file (``data/floor_parameters.yml``) maps each parameter name to ``value``, ``unit``,
``source`` (and ``assumed: true`` for values the paper does not print). Values are converted
to SI on load; a unit of the wrong dimension (a stiffness in N/m where N/m^3 is meant), a
missing field, a non-finite or non-positive value, or an unknown name is a ``ValueError``
that names the field, the value and what was expected.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pint
import yaml

#: the parameter file shipped with the repository
DEFAULT_PATH = Path(__file__).resolve().parents[1] / "data" / "floor_parameters.yml"

#: expected SI unit of every parameter of the paper's floor
EXPECTED_UNITS = {
    "Cra": "N/m",
    "bra": "N*s/m",
    "Era": "1/m^2",
    "Cam": "N/m^3",
    "bam": "N*s/m^3",
    "a": "m",
    "Ccov": "N/m^3",
    "bcov": "N*s/m^3",
    "rho_w": "kg/m^3",
    "F": "m^2",
    "sp": "m",
    "d": "m",
    "rho_p": "kg/m^3",
    "mp": "kg/m^2",
    "S": "m^2",
}

ureg = pint.UnitRegistry()


@dataclass(frozen=True)
class Parameter:
    """One floor parameter: SI value, its unit, where it comes from, and whether it is assumed."""

    name: str
    value: float
    unit: str
    source: str
    description: str = ""
    assumed: bool = False


@dataclass(frozen=True)
class ParameterFile:
    """The parsed parameter file: parameters, variant definitions and named override sets."""

    parameters: dict[str, Parameter]
    variants: dict[int, dict]
    presets: dict[str, dict[str, Parameter]]
    path: Path

    def values(self) -> dict[str, float]:
        """The SI values by name."""
        return {name: p.value for name, p in self.parameters.items()}


def to_si(name: str, value, unit: str | None = None) -> float | np.ndarray:
    """Convert ``value`` (a number, an array or a pint Quantity) to the SI unit expected for ``name``.

    A plain number or array is taken to be in ``unit`` if given, else already in the expected
    SI unit. Raises ``ValueError`` for an unknown name, a unit of the wrong dimension, or a value
    that is not finite and positive.
    """
    if name not in EXPECTED_UNITS:
        raise ValueError(
            f"unknown floor parameter {name!r}; expected one of {', '.join(sorted(EXPECTED_UNITS))}"
        )
    expected = EXPECTED_UNITS[name]
    if isinstance(value, pint.Quantity):
        quantity = value
    else:
        if unit is None:
            unit = expected
        parsed = _parse_unit(name, unit)
        try:
            quantity = ureg.Quantity(value, parsed)
        except (TypeError, ValueError) as exc:
            raise ValueError(
                f"{name}: value {value!r} is not a number (expected a number in {expected})"
            ) from exc
    if not quantity.check(ureg.Unit(expected)):
        raise ValueError(
            f"{name}: unit {quantity.units:~} has dimension {quantity.dimensionality}, "
            f"expected {expected} ({ureg.Unit(expected).dimensionality})"
        )
    try:
        magnitude = np.asarray(quantity.to(expected).magnitude, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}: value {value!r} is not a number (expected {expected})") from exc
    if not np.all(np.isfinite(magnitude)):
        raise ValueError(f"{name}: value {value!r} is not finite (expected a finite {expected})")
    if not np.all(magnitude > 0):
        raise ValueError(f"{name}: value {value!r} must be positive (in {expected})")
    return float(magnitude) if magnitude.ndim == 0 else magnitude


def _parse_unit(name: str, unit: str) -> pint.Unit:
    try:
        return ureg.Unit(unit)
    except Exception as exc:  # pint raises several error types for bad unit strings
        raise ValueError(f"{name}: unit {unit!r} is not a unit pint understands") from exc


def _parse_parameter(name: str, entry, where: str) -> Parameter:
    if not isinstance(entry, dict):
        raise ValueError(
            f"{where}{name}: expected a mapping with value, unit, source; got {entry!r}"
        )
    for field in ("value", "unit", "source"):
        if field not in entry:
            raise ValueError(f"{where}{name}: missing field {field!r} (needs value, unit, source)")
    value = entry["value"]
    if isinstance(value, str):  # PyYAML reads 4.8e4 (no sign in the exponent) as a string
        try:
            value = float(value)
        except ValueError:
            raise ValueError(f"{where}{name}: value {value!r} is not a number") from None
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"{where}{name}: value {value!r} is not a number")
    if isinstance(value, float) and math.isnan(value):
        raise ValueError(f"{where}{name}: value is NaN (expected a number in {entry['unit']})")
    unknown = set(entry) - {"value", "unit", "source", "description", "assumed"}
    if unknown:
        raise ValueError(f"{where}{name}: unknown field(s) {sorted(unknown)}")
    si = to_si(name, value, str(entry["unit"]))
    return Parameter(
        name=name,
        value=si,
        unit=EXPECTED_UNITS[name],
        source=str(entry["source"]),
        description=str(entry.get("description", "")),
        assumed=bool(entry.get("assumed", False)),
    )


def load_parameters(path: str | Path | None = None) -> ParameterFile:
    """Read and validate a floor parameter file (default: ``data/floor_parameters.yml``)."""
    path = Path(path) if path is not None else DEFAULT_PATH
    return _load_cached(path.resolve(), path.stat().st_mtime_ns)


@functools.lru_cache(maxsize=8)
def _load_cached(path: Path, _mtime: int) -> ParameterFile:
    try:
        raw = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise ValueError(f"{path}: not valid YAML ({exc})") from exc
    if not isinstance(raw, dict) or "parameters" not in raw or "variants" not in raw:
        raise ValueError(f"{path}: expected top-level keys 'parameters' and 'variants'")
    entries = raw["parameters"] or {}
    missing = set(EXPECTED_UNITS) - set(entries)
    if missing:
        raise ValueError(f"{path}: missing parameter(s) {sorted(missing)}")
    parameters = {name: _parse_parameter(name, e, "") for name, e in entries.items()}
    presets = {}
    for preset, overrides in (raw.get("presets") or {}).items():
        presets[preset] = {
            name: _parse_parameter(name, e, f"preset {preset}: ")
            for name, e in (overrides or {}).items()
        }
    variants = {}
    for k, v in (raw["variants"] or {}).items():
        if isinstance(k, bool) or not (isinstance(k, int) or str(k).strip().isdigit()):
            raise ValueError(f"{path}: variants: key {k!r}; expected a variant number (1, 2, ...)")
        variants[int(k)] = v
    return ParameterFile(parameters=parameters, variants=variants, presets=presets, path=path)
