"""Time-domain response to y0(t) = Y0 sin(2 pi f t) from rest, by numerical integration.

The paper integrated its eq. 13 with Mathcad's Odesolve; here the first-order form
x = (q, q') of M q'' + B q' + C q = b0 y0' + c0 y0 is integrated with
``scipy.integrate.solve_ivp``. Accelerations come from the equations of motion at each
output time (not from differentiating a numerical solution).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from .floor import Floor
from .model import chain_matrices


@dataclass(frozen=True)
class TimeResponse:
    """Time histories: ``t`` [s] (nt,), base ``y0`` [m] (nt,), and per mass (nt, n):
    displacement ``y`` [m], velocity ``v`` [m/s], acceleration ``a`` [m/s^2]."""

    t: np.ndarray
    y0: np.ndarray
    y: np.ndarray
    v: np.ndarray
    a: np.ndarray
    f: float
    Y0: float


def output_times(floor: Floor, f, Y0, t_end, points_per_period: int) -> np.ndarray:
    """Check the arguments of a from-rest run and return its output times [s].

    One design, ``f`` [Hz] and ``Y0`` [m] positive and finite; ``t_end`` [s] defaults to 2 s or
    20 periods, whichever is longer; ``points_per_period`` samples per excitation period.
    """
    if floor.shape != ():
        raise ValueError(f"floor: need one design, got a grid of shape {floor.shape}")
    for name, value in (("f", f), ("Y0", Y0)):
        if not (np.isfinite(value) and value > 0):
            raise ValueError(f"{name}: {value!r} must be a positive finite number")
    t_end = max(2.0, 20.0 / f) if t_end is None else float(t_end)
    if not t_end > 0:
        raise ValueError(f"t_end: {t_end!r} must be a positive duration in s")
    return np.linspace(0.0, t_end, int(np.ceil(t_end * f * points_per_period)) + 1)


def simulate(
    floor: Floor,
    f: float,
    Y0: float = 1e-3,
    t_end: float | None = None,
    points_per_period: int = 40,
    rtol: float = 1e-9,
    method: str = "DOP853",
) -> TimeResponse:
    """Integrate the chain from rest under base motion ``y0 = Y0 sin(2 pi f t)``.

    Parameters
    ----------
    floor : Floor
        A single design (``floor.shape == ()``).
    f : float
        Excitation frequency [Hz], > 0.
    Y0 : float
        Base displacement amplitude [m], > 0 (the paper: 1 mm).
    t_end : float, optional
        Duration [s]; default 2 s or 20 periods, whichever is longer.
    points_per_period : int
        Output samples per excitation period.
    """
    t_eval = output_times(floor, f, Y0, t_end, points_per_period)
    t_end = t_eval[-1]
    M, B, C, b0, c0 = chain_matrices(floor)
    n = floor.n
    minv = 1.0 / floor.masses
    w = 2 * np.pi * f

    def base(t):
        return Y0 * np.sin(w * t), Y0 * w * np.cos(w * t)

    def accel(t, q, v):
        y0, v0 = base(t)
        force = -(B @ v) - (C @ q) + np.multiply.outer(b0, v0) + np.multiply.outer(c0, y0)
        return minv[:, None] * force if force.ndim == 2 else minv * force

    def rhs(t, x):
        q, v = x[:n], x[n:]
        return np.concatenate([v, accel(t, q, v)])

    w_max = np.sqrt(np.max(np.linalg.eigvalsh(C * np.sqrt(minv)[:, None] * np.sqrt(minv)[None, :])))
    sol = solve_ivp(
        rhs,
        (0.0, t_end),
        np.zeros(2 * n),
        method=method,
        t_eval=t_eval,
        rtol=rtol,
        atol=1e-12 * Y0,
        max_step=min(1.0 / (8 * f), 2 * np.pi / w_max),
    )
    if not sol.success:
        raise RuntimeError(f"simulate: integration failed at f = {f} Hz: {sol.message}")
    q, v = sol.y[:n], sol.y[n:]
    a = accel(sol.t, q, v)
    return TimeResponse(sol.t, base(sol.t)[0], q.T, v.T, a.T, float(f), float(Y0))


def steady_amplitude(t, x, f, periods: int = 5) -> np.ndarray:
    """Amplitude of the harmonic at ``f`` [Hz] over the last ``periods`` periods.

    A least-squares fit of ``A sin + B cos + c`` to each column of ``x``; returns sqrt(A^2 + B^2).
    """
    t = np.asarray(t)
    x = np.asarray(x)
    keep = t >= t[-1] - periods / f
    if keep.sum() < 8:
        raise ValueError(
            f"steady_amplitude: only {keep.sum()} samples in the last {periods} periods"
        )
    w = 2 * np.pi * f
    tt = t[keep]
    basis = np.column_stack([np.sin(w * tt), np.cos(w * tt), np.ones_like(tt)])
    coef, *_ = np.linalg.lstsq(basis, x[keep], rcond=None)
    return np.hypot(coef[0], coef[1])
