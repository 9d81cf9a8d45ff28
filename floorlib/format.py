"""Numbers as people write them: one formatter for the book's prose, tables and figures.

:func:`format_number` turns ``25679000.0`` with unit ``"N/m"`` into ``2.57 × 10⁷ N/m``: a
chosen number of significant figures, a power of ten with a Unicode superscript exponent
(never ``2.5679e+07``), a true minus sign, and a no-break space between the number and its
unit so that a line never breaks inside a value.

Why Unicode superscripts and not MathJax: a glued text (``{glue:text}``) and a table cell are
plain text, where a MathJax string would show as raw TeX; Unicode needs no typesetting, reads
the same in the HTML book, in a downloaded CSV and in a notebook output, and is what the
browser check (``tools/check_html.py``) sees as text. Figures use matplotlib's mathtext
(``style="mathtext"``), where ``$^{7}$`` is typeset by matplotlib itself.

Rounding is decimal, half away from zero, on the number as Python prints it (its shortest
``repr``): ``9.995`` with 3 significant figures is ``10.0``, as a reader rounding by hand
would write, although the binary double nearest to 9.995 lies just below it.

:func:`floorlib.book.format.glue_number` is the notebooks' one way to glue a number for the
prose (the book layer: it needs myst-nb).
"""

from __future__ import annotations

import math
import numbers
import re
from decimal import ROUND_HALF_UP, Decimal

__all__ = ["format_number", "format_range", "format_unit", "formatter"]

_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")
_MINUS = "\u2212"  # the minus sign, not the hyphen
_NBSP = "\u00a0"  # no line break between a number, its power of ten and its unit

#: plain notation for ``low <= |value| < high`` (after rounding); a power of ten outside
PLAIN_RANGE = (1e-3, 1e4)

_STYLES = ("unicode", "mathtext")


def _check_finite(value, name: str) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise TypeError(f"{name} = {value!r}: expected a real number") from None
    if not math.isfinite(x):
        raise ValueError(f"{name} = {x}: expected a finite number (NaN and infinity are refused)")
    return x


def format_unit(unit: str) -> str:
    """A unit as text: ``*`` -> ``·``, ``^2`` -> ``²``, ``^-1`` -> ``⁻¹``; other text unchanged.

    Parameters
    ----------
    unit : str
        A unit as written in the data files (pint's notation, e.g. ``"N*s/m^3"``).

    Returns
    -------
    str

    Examples
    --------
    >>> format_unit("N*s/m"), format_unit("m/s^2"), format_unit("1/m^2"), format_unit("s^-1")
    ('N·s/m', 'm/s²', '1/m²', 's⁻¹')
    """
    text = unit.replace("*", "·")
    return re.sub(r"\^\{?(-?\d+)\}?", lambda m: m.group(1).translate(_SUPERSCRIPT), text)


def format_number(
    value,
    unit: str = "",
    sig: int = 3,
    *,
    style: str = "unicode",
    trim: bool = False,
    plain_range: tuple[float, float] = PLAIN_RANGE,
    name: str = "value",
) -> str:
    """``value`` rounded to ``sig`` significant figures, with its unit, as a reader writes it.

    Parameters
    ----------
    value : float
        A finite real number [in ``unit``] (a numpy scalar works); NaN and infinity raise
        ``ValueError``.
    unit : str
        Written after a no-break space, through :func:`format_unit` (``"N*s/m"`` -> ``N·s/m``);
        ``""`` for a pure number. ``"%"`` is written with a space too (``12 %``), as SI does.
    sig : int
        Significant figures (>= 1). Trailing zeros are kept (``10.0`` has 3) unless ``trim``.
        An integer ``value`` (a count) is written exactly, all its digits and no decimals.
    style : {"unicode", "mathtext"}
        ``"unicode"``: ``2.57 × 10⁷`` with a true minus sign (prose, tables).
        ``"mathtext"``: ``2.57×10$^{7}$`` with an ASCII ``-`` and a plain space before the unit
        (matplotlib labels).
    trim : bool
        Drop trailing zeros of the mantissa (``1.50`` -> ``1.5``).
    plain_range : (float, float)
        Magnitudes [in ``unit``]: numbers whose rounded magnitude lies in ``[low, high)`` are written without a power of
        ten; others (except zero) as ``m × 10ⁿ`` with ``1 <= |m| < 10``.
    name : str
        Named in the error message for a bad value.

    Returns
    -------
    str

    Examples
    --------
    >>> format_number(25679000.0, "N/m").replace("\\xa0", " ")
    '2.57 × 10⁷ N/m'
    >>> format_number(9.995), format_number(0.0, "m"), format_number(-3.19e-14, "%", sig=2)
    ('10.0', '0\\xa0m', '−3.2\\xa0×\\xa010⁻¹⁴\\xa0%')
    >>> format_number(1.92e5, "N/m", style="mathtext", trim=True)
    '1.92×10$^{5}$ N/m'
    """
    x = _check_finite(value, name)
    if isinstance(sig, bool) or not isinstance(sig, int) or sig < 1:
        raise ValueError(f"sig = {sig!r}: expected an integer >= 1")
    if isinstance(value, numbers.Integral) and not isinstance(value, bool):
        sig = len(str(abs(int(value))))  # a count is exact: 12 masses, never "10" or "12.0"
    if style not in _STYLES:
        raise ValueError(f"style = {style!r}: expected one of {', '.join(_STYLES)}")
    low, high = plain_range
    minus = "-" if style == "mathtext" else _MINUS
    sep = " " if style == "mathtext" else _NBSP
    u = unit if style == "mathtext" else format_unit(unit)

    if x == 0:  # no significant figures to show; -0.0 is 0
        text = "0"
    else:
        d = abs(Decimal(repr(x)))
        exponent = d.adjusted()  # the power of ten of the leading digit
        q = d.quantize(Decimal(1).scaleb(exponent - sig + 1), rounding=ROUND_HALF_UP)
        if q.adjusted() > exponent:  # 9.995 -> 10.0: one more digit before the point
            exponent += 1
            q = d.quantize(Decimal(1).scaleb(exponent - sig + 1), rounding=ROUND_HALF_UP)
        sign = minus if x < 0 else ""
        if Decimal(repr(float(low))) <= q < Decimal(repr(float(high))):  # exact, not binary
            digits = max(sig - 1 - exponent, 0)
            body = f"{q:.{digits}f}"
            text = sign + (_trim(body) if trim else body)
        else:
            mantissa = f"{q.scaleb(-exponent):.{sig - 1}f}"
            if trim:
                mantissa = _trim(mantissa)
            if style == "mathtext":
                text = f"{sign}{mantissa}×10$^{{{exponent}}}$"
            else:
                power = str(exponent).translate(_SUPERSCRIPT)
                text = f"{sign}{mantissa}{_NBSP}×{_NBSP}10{power}"
    return f"{text}{sep}{u}" if u else text


def format_range(low, high, unit: str = "", sig: int = 3, **options) -> str:
    """An interval ``low``–``high`` (or an open one, ``≥ low`` / ``≤ high``), unit written once.

    Both ends go through :func:`format_number`, so an interval reads like a number: ``8–22 Hz``,
    ``≥ 1``, ``1.2 × 10⁵ to 3.4 × 10⁵ N/m`` (``to`` where an end has a power of ten or a minus
    sign, which an en dash would run into).

    Parameters
    ----------
    low, high : float or None
        The ends [in ``unit``]; ``None`` for an open end (not both). NaN and infinity raise
        ``ValueError``.
    unit : str
        As for :func:`format_number`, written once after the upper end.
    sig : int
        Significant figures of each end.
    **options
        Further keywords of :func:`format_number` (``trim``, ``plain_range``, ``style``).

    Returns
    -------
    str

    Examples
    --------
    >>> format_range(8.0, 22.0, "Hz", sig=2).replace("\\xa0", " ")
    '8.0–22 Hz'
    >>> format_range(None, 0.0).replace("\\xa0", " "), format_range(1.0, None, sig=1)[0]
    ('≤ 0', '≥')
    """
    if low is None and high is None:
        raise ValueError("low = None, high = None: expected at least one end of the interval")
    sep = " " if options.get("style") == "mathtext" else _NBSP
    u = (unit if options.get("style") == "mathtext" else format_unit(unit)) if unit else ""
    tail = f"{sep}{u}" if u else ""
    if low is None:
        return f"≤{sep}{format_number(high, sig=sig, name='high', **options)}{tail}"
    if high is None:
        return f"≥{sep}{format_number(low, sig=sig, name='low', **options)}{tail}"
    a = format_number(low, sig=sig, name="low", **options)
    b = format_number(high, sig=sig, name="high", **options)
    if any(c in a + b for c in ("×", _MINUS, "-", "$")):
        return f"{a} to {b}{tail}"
    return f"{a}–{b}{tail}"


def _trim(digits: str) -> str:
    return digits.rstrip("0").rstrip(".") if "." in digits else digits


def formatter(unit: str = "", sig: int = 3, **options):
    """A one-argument function formatting like :func:`format_number` (for table columns).

    Parameters
    ----------
    unit : str
        The column's unit, as for :func:`format_number`.
    sig : int
        Significant figures.
    **options
        Further keywords of :func:`format_number` (``style``, ``trim``, ``plain_range``).

    Returns
    -------
    callable
        ``value -> str``.

    Examples
    --------
    >>> import pandas as pd
    >>> pd.Series([1.234e-5, 2.0]).map(formatter("m", sig=2)).str.replace("\\xa0", " ").tolist()
    ['1.2 × 10⁻⁵ m', '2.0 m']
    """
    return lambda value: format_number(value, unit, sig, **options)
