"""Today's kernels (before issue 14), kept verbatim as the benchmark's baseline.

``tools/perf.py`` times them side by side with :mod:`floorlib.kernels` in one run, so every
ratio of ``make bench`` compares the two on the same machine at the same load. Not used by
floorlib. The original module docstring follows.

Compiled kernels (numba) for the chain response: transmissibility and first resonance.

The recursion is the one of :mod:`floorlib.response`, written without divisions. For a unit
motion of the top mass, march down the chain carrying the mass's amplitude ``Y`` and the force
``G`` its link passes down (``G_{n-1} = w^2 m_{n-1} Y_{n-1}``)::

    Y_{i-1} = Y_i - G_i / z_i            G_{i-1} = G_i + w^2 m_{i-1} Y_{i-1}

until ``Y_{-1}``, the base. Scaling the pair (Y, G) by ``z_i / k_i = 1 + j w b_i / k_i`` at every
link (it cancels, see below) turns this into products and sums only::

    Y' = zt_i Y - G / k_i                G' = zt_i G + w^2 m_{i-1} Y'      (zt_i = 1 + j w b_i/k_i)

The scaled amplitude of mass i carries the factors of the links above it, so
``Y_i / Y_0 = Yt_i * prod(zt_0 .. zt_i) / Yt_{-1}``: one complex reciprocal per frequency, the
rest multiply-adds on real and imaginary parts that the compiler vectorises over a block of
frequencies. Dividing by k_i keeps the scaled values near the physical ones (no overflow for
long chains). Designs run in parallel (``prange``); every thread works on ``BLOCK`` frequencies
at a time in small work arrays, so memory beyond the output stays bounded.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np
from numba.extending import overload

BLOCK = 256  # frequencies per block: work arrays of 2 (n + 1) x 256 float64 stay in L1/L2 cache
PARALLEL_MIN_WORK = 1 << 16  # below this many design-frequency-mass values run in one thread


@nb.njit(cache=True, inline="always")
def _block_state(m, kinv, tau, w, j0, nb_, Yr, Yi, Gr, Gi):
    """Scaled amplitudes ``Yt_i`` (rows 1..n for masses 0..n-1, row 0 the base) for one block."""
    n = m.shape[0]
    for jj in range(nb_):
        wj = w[j0 + jj]
        Yr[n, jj] = 1.0
        Yi[n, jj] = 0.0
        Gr[jj] = wj * wj * m[n - 1]
        Gi[jj] = 0.0
    for i in range(n - 1, -1, -1):
        ki = kinv[i]
        ti = tau[i]
        mb = m[i - 1] if i > 0 else 0.0
        for jj in range(nb_):
            wj = w[j0 + jj]
            zi = wj * ti  # zt = 1 + j zi
            yr = Yr[i + 1, jj]
            yi = Yi[i + 1, jj]
            gr = Gr[jj]
            gi = Gi[jj]
            nyr = yr - zi * yi - ki * gr
            nyi = yi + zi * yr - ki * gi
            Yr[i, jj] = nyr
            Yi[i, jj] = nyi
            s = wj * wj * mb
            Gr[jj] = gr - zi * gi + s * nyr
            Gi[jj] = gi + zi * gr + s * nyi


@nb.njit(cache=True, inline="always")
def _power_factor(wj, power):
    """``(j w)^power`` as (real, imag)."""
    if power == 0:
        return 1.0, 0.0
    if power == 1:
        return 0.0, wj
    return -wj * wj, 0.0


def _store(out, d, j, col, hr, hi):
    """``out[d, j, col] = hr + j hi``, or ``|hr + j hi|`` when ``out`` is real (compiled below)."""


@overload(_store, inline="always")
def _store_by_dtype(out, d, j, col, hr, hi):
    if isinstance(out.dtype, nb.types.Complex):

        def store_complex(out, d, j, col, hr, hi):
            out[d, j, col] = complex(hr, hi)

        return store_complex

    def store_magnitude(out, d, j, col, hr, hi):
        out[d, j, col] = math.sqrt(hr * hr + hi * hi)

    return store_magnitude


@nb.njit(cache=True)
def _response_design(d, m, kinv, tau, w, power, surface, out):
    """One design ``d`` of :func:`response`, block by block.

    Every inner loop runs over the frequencies of a block: that is what the compiler vectorises.
    """
    n = m.shape[1]
    nf = w.shape[0]
    Yr = np.empty((n + 1, BLOCK))
    Yi = np.empty((n + 1, BLOCK))
    Gr = np.empty(BLOCK)
    Gi = np.empty(BLOCK)
    Pr = np.empty(BLOCK)
    Pi = np.empty(BLOCK)
    for j0 in range(0, nf, BLOCK):
        nb_ = min(BLOCK, nf - j0)
        _block_state(m[d], kinv[d], tau[d], w, j0, nb_, Yr, Yi, Gr, Gi)
        for jj in range(nb_):  # P = (j w)^power / Yt_base
            yr = Yr[0, jj]
            yi = Yi[0, jj]
            inv = 1.0 / (yr * yr + yi * yi)
            cr, ci = _power_factor(w[j0 + jj], power)
            Pr[jj] = (cr * yr + ci * yi) * inv
            Pi[jj] = (ci * yr - cr * yi) * inv
        for i in range(n):  # P times zt_0 .. zt_i, then H_i = P Yt_i
            ti = tau[d, i]
            col = 0 if surface else i
            for jj in range(nb_):
                zi = w[j0 + jj] * ti
                pr = Pr[jj] - Pi[jj] * zi
                pi = Pi[jj] + Pr[jj] * zi
                Pr[jj] = pr
                Pi[jj] = pi
                if not surface or i == n - 1:
                    qr = Yr[i + 1, jj]
                    qi = Yi[i + 1, jj]
                    _store(out, d, j0 + jj, col, pr * qr - pi * qi, pr * qi + pi * qr)


@nb.njit(cache=True, parallel=True)
def response(m, kinv, tau, w, power, surface, out):
    """Fill ``out`` (designs, nf, n or 1) with ``(j w)^power Y_i / Y_0``, or its magnitude.

    ``m``, ``kinv = 1/k``, ``tau = b/k`` have shape (designs, n); ``w`` (nf,) [rad/s].
    A complex ``out`` receives the response, a real one its magnitude (one compiled
    version per dtype). Designs run in parallel threads.
    """
    for d in nb.prange(m.shape[0]):
        _response_design(d, m, kinv, tau, w, power, surface, out)


@nb.njit(cache=True)
def response_serial(m, kinv, tau, w, power, surface, out):
    """:func:`response` in the calling thread (small problems: no thread wake-up latency)."""
    for d in range(m.shape[0]):
        _response_design(d, m, kinv, tau, w, power, surface, out)


@nb.njit(cache=True, inline="always")
def _surface_gain(m, kinv, tau, f):
    """|Y_top / Y_0| of one design at one frequency ``f`` [Hz]."""
    n = m.shape[0]
    w = 2.0 * math.pi * f
    s = w * w
    yr, yi = 1.0, 0.0
    gr, gi = s * m[n - 1], 0.0
    pr, pi = 1.0, 0.0
    for i in range(n - 1, -1, -1):
        zi = w * tau[i]
        nyr = yr - zi * yi - kinv[i] * gr
        nyi = yi + zi * yr - kinv[i] * gi
        if i > 0:
            sm = s * m[i - 1]
            gr, gi = gr - zi * gi + sm * nyr, gi + zi * gr + sm * nyi
        yr, yi = nyr, nyi
        pr, pi = pr - pi * zi, pi + pr * zi
    return math.sqrt((pr * pr + pi * pi) / (yr * yr + yi * yi))


@nb.njit(cache=True)
def _first_peak_design(d, m, kinv, tau, f1, scan, tol, fr, peak):
    """One design ``d`` of :func:`first_peak`."""
    ratio = (math.sqrt(5.0) - 1.0) / 2.0
    md, kd, td = m[d], kinv[d], tau[d]
    g0 = _surface_gain(md, kd, td, f1[d] * scan[0])
    g1 = _surface_gain(md, kd, td, f1[d] * scan[1])
    j = -1
    for p in range(2, scan.shape[0]):
        g2 = _surface_gain(md, kd, td, f1[d] * scan[p])
        if g1 > g0 and not g2 > g1:  # diff rises into p-1 and does not rise out of it
            j = p - 1
            break
        g0, g1 = g1, g2
    if j < 0:
        fr[d] = np.nan
        peak[d] = np.nan
        return
    lo = f1[d] * scan[j - 1]
    hi = f1[d] * scan[j + 1]
    n_iter = max(int(math.ceil(math.log(tol / (hi - lo)) / math.log(ratio))) + 1, 1)
    x1 = hi - ratio * (hi - lo)
    x2 = lo + ratio * (hi - lo)
    ga = _surface_gain(md, kd, td, x1)
    gb = _surface_gain(md, kd, td, x2)
    for _ in range(n_iter):
        if ga > gb:  # the maximum lies in [lo, x2]
            hi, x2, gb = x2, x1, ga
            x1 = hi - ratio * (hi - lo)
            ga = _surface_gain(md, kd, td, x1)
        else:  # it lies in [x1, hi]
            lo, x1, ga = x1, x2, gb
            x2 = lo + ratio * (hi - lo)
            gb = _surface_gain(md, kd, td, x2)
    fr[d] = 0.5 * (lo + hi)
    peak[d] = _surface_gain(md, kd, td, fr[d])


@nb.njit(cache=True, parallel=True)
def first_peak(m, kinv, tau, f1, scan, tol, fr, peak):
    """First local maximum of |Y_top / Y_0| per design: scan ``f1[d] * scan``, golden section.

    Writes the peak frequency [Hz] (bracket midpoint, bracket narrower than ``tol``) and the
    gain there into ``fr`` and ``peak``; NaN where the scan finds no interior maximum.
    """
    for d in nb.prange(m.shape[0]):
        _first_peak_design(d, m, kinv, tau, f1, scan, tol, fr, peak)


@nb.njit(cache=True)
def first_peak_serial(m, kinv, tau, f1, scan, tol, fr, peak):
    """:func:`first_peak` in the calling thread (few designs)."""
    for d in range(m.shape[0]):
        _first_peak_design(d, m, kinv, tau, f1, scan, tol, fr, peak)


def transmissibility(floor, f, output="all", magnitude=False, out=None):
    """Today's ``fl.transmissibility(floor, f, output=..., magnitude=...)`` (displacement)."""
    from floorlib.response import _check_out, _flat_chain

    f = np.asarray(f, dtype=float)
    w = 2 * np.pi * f
    surface = output == "surface"
    shape = floor.shape + ((f.size,) if surface else (f.size, floor.n))
    out = _check_out(out, shape, magnitude)
    view = out.reshape(int(np.prod(floor.shape)), f.size, 1 if surface else floor.n)
    m, kinv, tau = _flat_chain(floor)
    parallel = m.size * w.size >= PARALLEL_MIN_WORK
    (response if parallel else response_serial)(m, kinv, tau, w, 0, surface, view)
    return out


def first_frequency(floor):
    """Today's first undamped natural frequency [Hz]: ``eigvalsh`` outside the kernel."""
    from floorlib.model import chain_matrices

    M, _, C, _, _ = chain_matrices(floor)
    s = 1.0 / np.sqrt(floor.masses)
    lam = np.linalg.eigvalsh(C * s[..., :, None] * s[..., None, :])
    return np.sqrt(lam[..., 0]) / (2 * np.pi)


def resonance(floor, tol=1e-4, window=(0.01, 2.0), points=200):
    """Today's ``fl.resonance`` with the numba engine."""
    from floorlib.response import _flat_chain

    f1 = first_frequency(floor)
    scan = np.geomspace(window[0], window[1], int(points))
    m, kinv, tau = _flat_chain(floor)
    fr, peak = np.empty(m.shape[0]), np.empty(m.shape[0])
    parallel = m.size * scan.size >= PARALLEL_MIN_WORK
    run = first_peak if parallel else first_peak_serial
    run(m, kinv, tau, f1.reshape(-1), scan, float(tol), fr, peak)
    return fr.reshape(floor.shape), peak.reshape(floor.shape)
