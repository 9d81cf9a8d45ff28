"""Units: the package's one pint registry (made on first use) and checked conversion to SI.

floorlib computes in SI floats. Values that come with a unit (a parameter file, a bench
table, a pint Quantity a user passes) are converted here, with the dimension checked, so a
stiffness in N/m where N/m^3 is meant is refused, not silently rescaled.
"""

from __future__ import annotations

import functools
import tokenize

import pint

from .validation import fail, real_array

__all__ = ["UNIT_ERRORS", "parse_unit", "registry", "to_unit"]

#: what pint raises for a string it cannot read as a unit (it is not one exception type:
#: ``"N/(m"`` is a TokenError, ``"N/m^"`` an AssertionError, ``"1/0"`` a ZeroDivisionError)
UNIT_ERRORS = (
    pint.errors.PintError,
    tokenize.TokenError,
    AssertionError,
    ArithmeticError,
    AttributeError,
    TypeError,
    ValueError,
)


@functools.cache
def registry() -> pint.UnitRegistry:
    """The package's one unit registry (building it costs ~0.3 s, so it is made on first use).

    Returns
    -------
    pint.UnitRegistry
        The same registry on every call: quantities from it combine with each other.
    """
    return pint.UnitRegistry()


def __getattr__(name: str):
    if name == "ureg":  # ``floorlib.units.ureg``: the registry, made on first access
        return registry()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


@functools.lru_cache(maxsize=512)
def _parsed(unit: str) -> pint.Unit:
    """``unit`` read by the registry, once per string: pint parses a unit string in ~0.1 ms,
    and a design study converts its overrides thousands of times (a Unit is immutable, so
    one object serves every caller). A string pint cannot read raises (nothing cached)."""
    return registry().Unit(unit)


def parse_unit(name: str, unit) -> pint.Unit:
    """The pint unit written as ``unit``, or a ValueError naming ``name``.

    Parameters
    ----------
    name : str
        The field the unit belongs to (for the message).
    unit : str
        A unit pint reads, e.g. ``"N*s/m^3"``.

    Returns
    -------
    pint.Unit

    Examples
    --------
    >>> str(parse_unit("Cam", "N/m^3"))
    'newton / meter ** 3'
    >>> parse_unit("Cam", "N/(m")
    Traceback (most recent call last):
    ...
    ValueError: Cam unit = 'N/(m': expected a unit pint understands, e.g. 'N/m^3'
    """
    if not isinstance(unit, str):
        fail(f"{name} unit", unit, "a unit written as a string, e.g. 'N/m^3'")
    try:
        return _parsed(unit)
    except UNIT_ERRORS:
        fail(f"{name} unit", unit, "a unit pint understands, e.g. 'N/m^3'")


def to_unit(name: str, value, expected: str, unit: str | None = None):
    """``value`` in the unit ``expected``, as a float or a float array; the dimension is checked.

    Parameters
    ----------
    name : str
        The quantity's name (for the messages).
    value : float, array_like or pint.Quantity
        The quantity [``unit``, or ``expected`` if no unit is given]. A plain number or array is taken to be in ``unit`` (default: already in ``expected``);
        a Quantity carries its own unit. Complex values and strings are refused.
    expected : str
        The unit to convert to, e.g. ``"N/m"``.
    unit : str, optional
        The unit of a plain ``value``.

    Returns
    -------
    float or numpy.ndarray
        The magnitude in ``expected`` (a float for a scalar).

    Examples
    --------
    >>> to_unit("mp", 15.0, "kg/m^2", unit="g/cm^2")
    150.0
    >>> to_unit("Cra", registry().Quantity(4.8e4, "N/m^3"), "N/m")
    Traceback (most recent call last):
    ...
    ValueError: Cra = 48000.0 N / m ** 3: expected a value in N/m ([mass] / [time] ** 2), got the dimension [mass] / [length] ** 2 / [time] ** 2
    """
    target = parse_unit(name, expected)
    if isinstance(value, pint.Quantity):
        quantity = value
    else:
        magnitude = real_array(name, value, expected)
        quantity = registry().Quantity(magnitude, parse_unit(name, unit or expected))
    if not quantity.check(target.dimensionality):
        fail(
            name,
            quantity,
            f"a value in {expected} ({target.dimensionality}), got the dimension "
            f"{quantity.dimensionality}",
        )
    out = real_array(name, quantity.to(target).magnitude, expected)
    return float(out) if out.ndim == 0 else out
