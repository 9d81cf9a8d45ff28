"""The book's number glue: :func:`glue_number` over the one formatter :mod:`floorlib.format`.

:func:`glue_number` is the notebooks' one way to glue a number for the prose: the formatted
text, so the prose shows ``{glue:text}`notebooks/x.ipynb::key:s``` with no numeric format spec.
"""

from __future__ import annotations

import re

from ..format import _SUPERSCRIPT, format_number, format_unit, formatter

__all__ = ["format_number", "format_unit", "formatter", "glue_number", "printed_text", "table"]


def glue_number(key: str, value, unit: str = "", sig: int = 3, **options) -> str:
    """Glue ``value`` formatted by :func:`~floorlib.format.format_number` as text under ``key`` (myst-nb).

    The prose shows it with ``{glue:text}`notebooks/x.ipynb::key``` (no format spec: the text
    is already formatted). Refuses NaN and infinity with an error naming ``key``.

    Parameters
    ----------
    key : str
        The glue key.
    value : float
    unit, sig, **options
        As for :func:`~floorlib.format.format_number`.

    Returns
    -------
    str
        The glued text.
    """
    text = format_number(value, unit, sig, name=key, **options)
    from myst_nb import glue  # the book's dependency, imported only when glueing

    glue(key, _Text(text), display=False)
    return text


class _Text(str):
    """A string whose plain-text representation is itself (no quotes in ``{glue:text}``)."""

    def __repr__(self) -> str:
        return str(self)


_UNIT_IN_HEADER = re.compile(r"\[([^\]]+)\]")
_E_TEXT = re.compile(r"([-+]?\d+(?:\.\d*)?)[eE]([-+]?\d+)")


def printed_text(text: str) -> str:
    """A number kept as printed in a data file's e-notation (``"4.7e4"``), as the paper writes it.

    The digits stay exactly as printed (``"0.4e3"`` -> ``0.4·10³``, not ``400``): this is for
    showing a printed value, not for formatting a computed one (that is :func:`~floorlib.format.format_number`).
    Text that is not one number in e-notation is returned unchanged.

    Examples
    --------
    >>> printed_text("4.7e4"), printed_text("0.4e3"), printed_text("1.5e-3"), printed_text("406")
    ('4.7·10⁴', '0.4·10³', '1.5·10⁻³', '406')
    """
    m = _E_TEXT.fullmatch(str(text).strip())
    if not m:
        return text
    mantissa, exponent = m.groups()
    return f"{mantissa}·10{str(int(exponent)).translate(_SUPERSCRIPT)}"


def table(frame, units: dict | None = None, sig: int = 3, na: str = "–", **options):
    """``frame`` as the computation pages show a table: no index column, numbers as people write them.

    An integer index (pandas' row numbers) is dropped; any other index (a named quantity, a
    status) becomes an ordinary first column. Every float goes through
    :func:`~floorlib.format.format_number` (``sig`` figures, no e-notation), a missing value
    shows as ``na`` (never ``NaN``), and ``units`` adds each column's unit to its header
    (``{"fr": "Hz"}`` -> ``fr [Hz]``); a unit already in brackets in a header is typeset
    (``Era [1/m^2]`` -> ``Era [1/m²]``), and so is a column named ``unit``; a boolean reads
    ``yes`` or ``no``.

    Parameters
    ----------
    frame : pandas.DataFrame
        The table.
    units : dict, optional
        Column name -> unit (pint notation, written through :func:`~floorlib.format.format_unit`).
    sig : int
        Significant figures of the float cells.
    na : str
        Shown for a missing value.
    **options
        Further keywords of :func:`~floorlib.format.format_number` (``trim``, ``plain_range``).

    Returns
    -------
    pandas.io.formats.style.Styler
    """
    import numbers

    import numpy as np
    import pandas as pd  # the book's dependency

    df = frame.copy()
    if not (pd.api.types.is_integer_dtype(df.index) and df.index.nlevels == 1):
        df = df.reset_index()
    df = df.reset_index(drop=True)
    if units:
        df = df.rename(columns={c: f"{c} [{format_unit(u)}]" for c, u in units.items()})
    # a unit already in a header ("Era [1/m^2]") is typeset like every other: [1/m²]
    df = df.rename(columns=lambda c: _UNIT_IN_HEADER.sub(lambda m: f"[{format_unit(m[1])}]", c))

    def cell(value):
        if isinstance(value, bool | np.bool_):
            return "yes" if value else "no"
        if isinstance(value, str) or not isinstance(value, numbers.Real):
            return str(value)
        return format_number(value, sig=sig, **options)

    styler = df.style.hide(axis="index").format(cell, na_rep=na)
    unit_columns = [c for c in df.columns if str(c).split(" [")[0].strip() == "unit"]
    if unit_columns:  # a column of units ("N*s/m") is typeset like a unit after a number
        styler = styler.format(
            lambda u: format_unit(u) if isinstance(u, str) else cell(u),
            subset=unit_columns,
            na_rep=na,
        )
    return styler
