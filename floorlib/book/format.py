"""The book's number glue: :func:`glue_number` over the one formatter :mod:`floorlib.format`.

:func:`glue_number` is the notebooks' one way to glue a number for the prose: the formatted
text, so the prose shows ``{glue:text}`notebooks/x.ipynb::key:s``` with no numeric format spec.
"""

from __future__ import annotations

from ..format import format_number, format_unit, formatter

__all__ = ["format_number", "format_unit", "formatter", "glue_number"]


def glue_number(key: str, value, unit: str = "", sig: int = 3, **options) -> str:
    """Glue ``value`` formatted by :func:`format_number` as text under ``key`` (myst-nb).

    The prose shows it with ``{glue:text}`notebooks/x.ipynb::key``` (no format spec: the text
    is already formatted). Refuses NaN and infinity with an error naming ``key``.

    Parameters
    ----------
    key : str
        The glue key.
    value : float
    unit, sig, **options
        As for :func:`format_number`.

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
