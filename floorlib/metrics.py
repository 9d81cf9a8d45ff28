"""How much the floor reduces (or amplifies) the base motion on its way to the surface.

A *reduction* is base over mass: ``Y0 / Y_i`` for displacement and ``A0 / A_i`` for
acceleration, so a value above 1 means the floor isolates and below 1 means it amplifies.
Two kinds, both from a :class:`floorlib.TimeResponse`:

- steady state: amplitudes of the harmonic at the excitation frequency over the last periods.
  For a linear chain ``A_i = w^2 Y_i`` in the steady state, so the steady displacement and
  acceleration reductions are the same number, ``1 / |Y_i / Y0|``;
- peak: the largest ``|y0(t)|`` over the largest ``|y_i(t)|`` over the whole record, start-up
  transient included. The transient rings at the chain's own frequencies, not at the excitation
  frequency, so here the two reductions differ.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from .floor import Floor
from .response import resonance, transmissibility
from .timedomain import TimeResponse, steady_amplitude


@dataclass(frozen=True)
class Reduction:
    """Reductions from the base to every mass [-], arrays of shape (n,), bottom to top.

    ``displacement_steady`` and ``acceleration_steady`` are ratios of steady-state amplitudes;
    ``displacement_peak`` and ``acceleration_peak`` ratios of peaks over the whole record.
    """

    f: float
    displacement_steady: np.ndarray
    acceleration_steady: np.ndarray
    displacement_peak: np.ndarray
    acceleration_peak: np.ndarray


def base_acceleration(response: TimeResponse) -> np.ndarray:
    """Base acceleration ``y0''(t) = -w^2 Y0 sin(w t)`` [m/s^2] at the response's times.

    Parameters
    ----------
    response : TimeResponse
        A response to harmonic base motion (its ``f``, ``Y0`` and ``t``).
    """
    return -((2 * np.pi * response.f) ** 2) * response.y0


def reduction(response: TimeResponse, periods: int = 5) -> Reduction:
    """Steady-state and peak reductions of displacement and acceleration, base -> every mass.

    Parameters
    ----------
    response : TimeResponse
        From :func:`floorlib.simulate` or :func:`floorlib.transient.exact_response`, long enough
        for the transient to die out before the last ``periods`` periods.
    periods : int
        Periods at the end of the record used for the steady-state amplitudes.
    """
    f = response.f
    base = np.column_stack([response.y0, base_acceleration(response)])
    base_amp = steady_amplitude(response.t, base, f, periods)
    disp = steady_amplitude(response.t, response.y, f, periods)
    acc = steady_amplitude(response.t, response.a, f, periods)
    a0 = np.max(np.abs(base[:, 1]))
    return Reduction(
        f=f,
        displacement_steady=base_amp[0] / disp,
        acceleration_steady=base_amp[1] / acc,
        displacement_peak=np.max(np.abs(response.y0)) / np.max(np.abs(response.y), axis=0),
        acceleration_peak=a0 / np.max(np.abs(response.a), axis=0),
    )


def steady_reduction(floor: Floor, f) -> np.ndarray:
    """Steady-state reduction ``1 / |Y_top / Y0|`` [-] of the floor surface at frequencies ``f`` [Hz].

    Returns an array of shape ``floor.shape + (len(f),)``; it holds for displacement, velocity
    and acceleration alike.

    Parameters
    ----------
    floor : Floor
        A chain (or a grid of designs).
    f : array_like
        Frequencies [Hz].
    """
    return 1.0 / np.abs(transmissibility(floor, f, output="surface"))


def isolation_frequency(floor: Floor, f_max: float = 1e4) -> float:
    """Lowest frequency [Hz] above the first resonance at which ``|Y_top / Y0|`` falls to 1.

    Below it the floor amplifies the base motion, above it the floor isolates. For one mass on
    a spring and damper it is ``sqrt(2)`` times the undamped natural frequency, whatever the
    damping.

    Parameters
    ----------
    floor : Floor
        A single design.
    f_max : float
        Upper end of the search [Hz].
    """
    if floor.shape != ():
        raise ValueError(f"floor: need one design, got a grid of shape {floor.shape}")
    fr, _ = resonance(floor)

    def excess(f):
        return float(np.abs(transmissibility(floor, [f], output="surface"))[0]) - 1.0

    if excess(f_max) > 0:
        raise ValueError(f"f_max: {f_max!r} Hz is still below the isolation frequency")
    return brentq(excess, float(fr), f_max, xtol=1e-8)


def bands(f, inside) -> list[tuple[float, float]]:
    """Contiguous frequency intervals ``[(f_lo, f_hi), ...]`` where the mask ``inside`` is true.

    Parameters
    ----------
    f : array_like, shape (nf,)
        Increasing frequencies [Hz].
    inside : sequence of bool, shape (nf,)
        The mask: true inside a band.
    """
    f = np.asarray(f, dtype=float)
    inside = np.asarray(inside, dtype=bool)
    if f.shape != inside.shape or f.ndim != 1:
        raise ValueError(f"bands: f {f.shape} and inside {inside.shape} must be equal 1-D shapes")
    edges = np.diff(np.concatenate([[0], inside.astype(int), [0]]))
    starts, stops = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1
    return [(float(f[a]), float(f[b])) for a, b in zip(starts, stops, strict=True)]
