"""Independent physics for the tests (scorecard, inverse fit, kernels) and the benchmark: the
chain's equations of motion assembled by hand from Newton's law and solved densely, a 40-digit
elimination, and the first resonance found by brute force. Nothing here calls floorlib."""

from __future__ import annotations

import numpy as np
from scipy.optimize import minimize_scalar


def matrices(m, k, b):
    """M, B, C of a chain whose link i joins mass i-1 (the base for i = 0) to mass i."""
    n = len(m)
    M, B, C = np.diag(np.asarray(m, float)), np.zeros((n, n)), np.zeros((n, n))
    for i in range(n):
        for K, x in ((C, k[i]), (B, b[i])):
            K[i, i] += x
            if i > 0:
                K[i - 1, i - 1] += x
                K[i, i - 1] -= x
                K[i - 1, i] -= x
    return M, B, C


def gains(m, k, b, f):
    """|Y_i/Y_0| of every mass at the frequencies f [Hz]: (C + j w B - w^2 M) Y = e0 (k0 + j w b0)."""
    M, B, C = matrices(m, k, b)
    w = 2 * np.pi * np.asarray(f, float)
    A = C[None] + 1j * w[:, None, None] * B[None] - (w**2)[:, None, None] * M[None]
    rhs = np.zeros((w.size, len(m)), complex)
    rhs[:, 0] = k[0] + 1j * w * b[0]
    return np.abs(np.linalg.solve(A, rhs[..., None])[..., 0])


def first_peak(m, k, b, f_lo=0.5, f_hi=200.0, points=4000):
    """First local maximum of the top mass's |Y/Y_0|: a dense log scan, then a bounded scalar
    search between the scan's neighbours. Returns (frequency [Hz], peak)."""
    f = np.geomspace(f_lo, f_hi, points)
    g = gains(m, k, b, f)[:, -1]
    i = int(np.argmax((g[1:-1] > g[:-2]) & (g[1:-1] >= g[2:]))) + 1
    r = minimize_scalar(
        lambda x: -gains(m, k, b, [x])[0, -1],
        bounds=(f[i - 1], f[i + 1]),
        method="bounded",
        options={"xatol": 1e-9},
    )
    return float(r.x), float(-r.fun)


def paper_chain(Cra, bra, Cam, bam, Ccov, bcov, m_beams, m_plywood, mp, Era, a, sp, S=1.0):
    """Variant 2 lumped by hand from eq. 1-7 (masses [kg], stiffness [N/m], damping [N s/m])."""
    m = [m_beams * S, m_plywood * S, m_plywood * S, mp * S]
    share = S * a / sp
    k = [Cra * Era * S, Cam * share, Cam * S, Ccov * S]
    b = [bra * Era * S, bam * share, bam * S, bcov * S]
    return m, k, b


def thomas_mpmath(m, k, b, f, dps=40):
    """``Y_i / Y_0`` of one chain at ``f`` [Hz] in mpmath (``dps`` digits): Gaussian elimination
    of the tridiagonal dynamic stiffness (C + j w B - w^2 M) Y = (k_0 + j w b_0) Y_0 from the base
    up, then back substitution (the Thomas algorithm, the other direction from the kernels)."""
    import mpmath as mp

    mp.mp.dps = dps
    n = len(m)
    w = 2 * mp.pi * mp.mpf(f)
    z = [mp.mpf(k[i]) + 1j * w * mp.mpf(b[i]) for i in range(n)]
    diag = [z[i] + (z[i + 1] if i + 1 < n else 0) - w * w * mp.mpf(m[i]) for i in range(n)]
    c, d = [mp.mpc(0)] * n, [mp.mpc(0)] * n
    for i in range(n):
        den = diag[i] + (z[i] * c[i - 1] if i else 0)
        c[i] = -z[i + 1] / den if i + 1 < n else 0
        d[i] = ((z[0] if i == 0 else 0) + (z[i] * d[i - 1] if i else 0)) / den
    y = [mp.mpc(0)] * n
    y[-1] = d[-1]
    for i in range(n - 2, -1, -1):
        y[i] = d[i] - c[i] * y[i + 1]
    return y
