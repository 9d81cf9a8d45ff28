"""Independent reference peaks for the time-response tests: ``solve_ivp`` with dense output.

The chain's equations of motion are assembled here from its masses and links (not from
floorlib's model), integrated at ``rtol = 1e-12`` with DOP853, and the dense output is read on
a 2 us grid over the first 0.25 s (where the upper modes ring) and a 20 us grid after.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from floorlib.timedomain import base_motion


def dense_peaks(masses, stiffness, damping, f, Y0, t_end, ramp=0.0):
    """Peaks [m, m/s^2] of |y| and |y''| of every mass, and of the base's |y0|, |y0''|.

    Returns ``(y_peak (n,), a_peak (n,), y0_peak, a0_peak)``.
    """
    m = np.asarray(masses, float)
    k = np.asarray(stiffness, float)
    b = np.asarray(damping, float)
    n = m.size

    def accel(q, v, y0, v0):
        """Accelerations at displacements ``q`` and velocities ``v``, (n,) at one time or (n, m)
        at m times, with the base at ``y0``, ``v0``."""
        shape = (n,) + (1,) * (q.ndim - 1)
        kc, bc, mc = (a.reshape(shape) for a in (k, b, m))
        below_q, below_v = np.empty_like(q), np.empty_like(v)  # what link i pulls mass i toward
        below_q[0], below_q[1:] = y0, q[:-1]  # link 0 joins the base, link i mass i - 1
        below_v[0], below_v[1:] = v0, v[:-1]
        force = kc * (below_q - q) + bc * (below_v - v)  # link i below mass i
        force[:-1] -= kc[1:] * (q[:-1] - q[1:]) + bc[1:] * (v[:-1] - v[1:])  # link i + 1 above
        return force / mc

    def rhs(t, x):
        y0, v0, _ = base_motion(t, f, Y0, ramp)
        return np.concatenate([x[n:], accel(x[:n], x[n:], y0, v0)])

    sol = solve_ivp(
        rhs,
        (0, t_end),
        np.zeros(2 * n),
        method="DOP853",
        rtol=1e-12,
        atol=1e-16 * Y0 * 1e3,
        dense_output=True,
    )
    split = min(0.25, t_end)
    t = np.concatenate(
        [
            np.linspace(0, split, int(split / 2e-6) + 1),
            np.linspace(split, t_end, int((t_end - split) / 2e-5) + 2)[1:],
        ]
    )
    peaks_y, peaks_a = np.zeros(n), np.zeros(n)
    y0_peak = a0_peak = 0.0
    for chunk in np.array_split(t, max(1, t.size // 200_000)):
        x = sol.sol(chunk)
        peaks_y = np.maximum(peaks_y, np.max(np.abs(x[:n]), axis=1))
        y0, v0, a0 = base_motion(chunk, f, Y0, ramp)
        peaks_a = np.maximum(peaks_a, np.max(np.abs(accel(x[:n], x[n:], y0, v0)), axis=1))
        y0_peak = max(y0_peak, float(np.max(np.abs(y0))))
        a0_peak = max(a0_peak, float(np.max(np.abs(a0))))
    return peaks_y, peaks_a, y0_peak, a0_peak
