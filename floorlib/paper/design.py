"""Design search on the paper's floor: :func:`floor_resonance_fn` for :func:`floorlib.design.admissible_range`.

The generic search lives in :mod:`floorlib.design`; this module binds it to the paper's
variants and their parameters (absorber density ``Era``, specific load ``mp``, absorber
stiffness ``Cra``).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..response import resonance
from .floor import paper_floor

__all__ = ["floor_resonance_fn"]


def floor_resonance_fn(
    variant: int = 2,
    mp=(100.0, 450.0),
    cra_scale=(1.0,),
    preset: str = "as_printed",
    **overrides,
) -> Callable[[np.ndarray], np.ndarray]:
    """``Era -> first resonance`` of the paper's floor for every load and rubber stiffness.

    Parameters
    ----------
    variant : {1, 2}
        The paper's floor variant.
    mp : array_like
        Specific loads [kg/m^2] to check (the conditions); a fine grid over the load range.
    cra_scale : array_like
        Factors on the absorber stiffness ``Cra`` (rubber over temperature: 0.8-1.5
        for -20 % to +50 %, the paper's ref. [3]).
    preset : str
        ``"as_printed"`` or ``"bench_corrected"`` (see :func:`paper_floor`).
    **overrides
        Further parameters of :func:`paper_floor`.

    Returns
    -------
    callable
        ``f(Era)`` with ``Era`` [1/m^2] of shape ``(k,)`` -> first resonance [Hz] of the
        floor surface, shape ``(k, len(mp), len(cra_scale))``.
    """
    loads = np.atleast_1d(np.asarray(mp, dtype=float))
    scale = np.atleast_1d(np.asarray(cra_scale, dtype=float))
    for name, arr in (("mp", loads), ("cra_scale", scale)):
        if arr.ndim != 1 or not np.all(np.isfinite(arr)) or np.any(arr <= 0):
            raise ValueError(f"{name}: got {arr!r}, expected a 1-D array of positive values")
    base = paper_floor(variant=variant, preset=preset, **overrides)
    cra = np.asarray(base.params["Cra"], dtype=float)
    if cra.ndim:
        raise ValueError("Cra: expected one absorber stiffness (a scalar), not an array")

    def fn(era):
        era = np.asarray(era, dtype=float)
        floor = paper_floor(
            variant=variant,
            preset=preset,
            **{
                **overrides,
                "Era": era[:, None, None],
                "mp": loads[None, :, None],
                "Cra": float(cra) * scale[None, None, :],
            },
        )
        return resonance(floor)[0]

    return fn
