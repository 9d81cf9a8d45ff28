"""Compiled kernels (numba) for the chain response and the first resonance.

The recursion is the one of :mod:`floorlib.response`, written without divisions. For a unit
motion of the top mass, march down the chain carrying the mass's amplitude ``Y`` and the force
``G`` its link passes down (``G_{n-1} = w^2 m_{n-1} Y_{n-1}``)::

    Y_{i-1} = Y_i - G_i / z_i            G_{i-1} = G_i + w^2 m_{i-1} Y_{i-1}

until ``Y_{-1}``, the base. Scaling the pair (Y, G) by ``z_i / k_i = 1 + j w b_i / k_i`` at every
link (it cancels) turns this into products and sums only::

    Y' = zt_i Y - G / k_i                G' = zt_i G + w^2 m_{i-1} Y'      (zt_i = 1 + j w b_i/k_i)

The scaled amplitude of mass i carries the factors of the links above it, so
``Y_i / Y_0 = Yt_i * prod(zt_0 .. zt_i) / Yt_{-1}``: one complex reciprocal per frequency, the
rest multiply-adds that the compiler vectorises over a block of frequencies. The floor
surface's magnitude needs no complex product at all:
``|H|^2 = |(j w)^p|^2 prod(1 + (w b_i / k_i)^2) / |Yt_{-1}|^2`` (real products, one square root).

**At the machine's limit.** :func:`response` is one compiled version for every output (complex
or magnitude, every mass or the surface, any quantity): it writes float64 (a complex output
through its float64 view) and takes the mode as a number. Per block of frequencies, each role
of the state (real and imaginary ``Yt`` of each mass, ``G``, ...) is one row of one work array,
so every loop over the block's frequencies is branch-free and LLVM's overlap checks let it
vectorise; divisions follow numpy's error model (no zero-division branch in the loop). Each
pass over a block takes two links of the chain, so the state of a frequency stays in registers
between them and the rows are read and written half as often (an odd chain starts with a link
that changes nothing: ``k = b = m = 0`` is exactly the identity). The block is written to the
output contiguously, one frequency's values after the other. Into a large reused ``out=`` with
non-temporal stores (``movntpd`` per complex value, ``movnti`` per real one; whole lines in
order): one memory write per cache line, not a
read for ownership and a write, as ``np.copyto`` writes. A fresh output is written through the
cache: its page faults have just zeroed those lines there (non-temporal stores measured slower).

**Any chain length.** For long chains or high frequencies ``Yt`` grows like the product of the
links' ``w^2 m / k`` and overflows double precision (n = 100 at 1 kHz: 10³⁰⁰), although the answer
``|H|`` (down to 10⁻³⁰⁰) is representable. Every block checks the pair at the base and the
product at the top (an overflow anywhere shows there as inf or NaN); a design with a frequency
that leaves ``[2^-SHIFT, 2^SHIFT]`` is flagged and recomputed by :func:`response_scaled`
which carries the pair as mantissa times ``2^e``, rescaling by exact powers of two, and forms
``H`` with ``ldexp``. That kernel compiles only when first needed; where nothing rescales it is
bitwise equal to the unscaled recursion (complex output).

**Threads.** The kernels are serial, compiled with ``nogil=True`` and ``cache=True``, and take a
range of designs ``d0:d1``; :func:`run` splits the designs over threads (one call, so one set
of work arrays, per thread). One compiled kernel serves the serial and the parallel case and
every output mode, which keeps the first use of a fresh process (compile) short; the summaries
of :mod:`floorlib.summaries` call the same kernel.
"""

from __future__ import annotations

import math
import threading
from concurrent.futures import ThreadPoolExecutor

import numba as nb
import numpy as np
from llvmlite import ir
from numba.core import cgutils, types
from numba.extending import intrinsic

BLOCK = 256  # frequencies per block (at most): the work rows stay in L1 cache
WORK_BYTES = 1 << 15  # the all-masses state of a block, 2 (n + 1) rows of float64, fits in this
PARALLEL_MIN_WORK = 1 << 16  # below this many design-frequency-mass values run in one thread
SCAN_CHUNK = 16  # resonance scan frequencies evaluated together (vectorised)
SHIFT = 280  # rescale by 2^-SHIFT when a value passes 2^SHIFT (and up below 2^-SHIFT)
BIG = 2.0**SHIFT
TINY = 2.0**-SHIFT

_pool: ThreadPoolExecutor | None = None
_pool_lock = threading.Lock()


def threads() -> int:
    """Threads the kernels use: numba's ``NUMBA_NUM_THREADS`` (default: the CPU count)."""
    return max(1, int(nb.config.NUMBA_NUM_THREADS))


def run(kernel, designs: int, work: int, *args) -> None:
    """Call ``kernel(*args, d0, d1)`` over the designs, split into one range per thread.

    ``work`` (design-frequency-mass values) below ``PARALLEL_MIN_WORK`` runs in the calling
    thread: waking threads costs more than it saves.
    """
    global _pool
    nt = min(threads(), designs)
    if nt <= 1 or work < PARALLEL_MIN_WORK:
        kernel(*args, 0, designs)
        return
    with _pool_lock:
        if _pool is None:
            _pool = ThreadPoolExecutor(max_workers=threads() - 1, thread_name_prefix="floorlib")
    edges = [designs * t // nt for t in range(nt + 1)]
    futures = [_pool.submit(kernel, *args, edges[t], edges[t + 1]) for t in range(1, nt)]
    kernel(*args, edges[0], edges[1])
    for fut in futures:
        fut.result()


# --- streaming stores --------------------------------------------------------------------------


@intrinsic
def _stream(typingctx, arr, index, value):
    """``arr[index] = value`` (1-D float64) as a non-temporal store: it bypasses the cache, so
    writing a large output costs one memory write per line instead of a read and a write."""
    sig = types.void(arr, index, value)

    def codegen(context, builder, signature, args):
        a, i, v = args
        data = context.make_array(signature.args[0])(context, builder, a).data
        i64 = ir.IntType(64)  # as an integer: x86 has a non-temporal store for those (movnti)
        ptr = builder.bitcast(builder.gep(data, [i]), i64.as_pointer())
        store = builder.store(builder.bitcast(v, i64), ptr)
        one = ir.Constant(ir.IntType(32), 1)
        store.set_metadata("nontemporal", builder.module.add_metadata([one]))
        return context.get_dummy_value()

    return sig, codegen


@intrinsic
def _stream2(typingctx, arr, index, re, im):
    """``arr[index:index + 2] = re, im`` as one non-temporal 16-byte store (``movntpd``); the
    address must be 16-byte aligned."""
    sig = types.void(arr, index, re, im)

    def codegen(context, builder, signature, args):
        a, i, x, y = args
        data = context.make_array(signature.args[0])(context, builder, a).data
        vt = ir.VectorType(ir.DoubleType(), 2)
        v = builder.insert_element(ir.Constant(vt, None), x, ir.Constant(ir.IntType(32), 0))
        v = builder.insert_element(v, y, ir.Constant(ir.IntType(32), 1))
        store = builder.store(v, builder.bitcast(builder.gep(data, [i]), vt.as_pointer()), 16)
        one = ir.Constant(ir.IntType(32), 1)
        store.set_metadata("nontemporal", builder.module.add_metadata([one]))
        return context.get_dummy_value()

    return sig, codegen


@intrinsic
def _put2(typingctx, arr, index, re, im):
    """``arr[index:index + 2] = re, im`` as one 16-byte store, without the wrap-around."""
    sig = types.void(arr, index, re, im)

    def codegen(context, builder, signature, args):
        a, i, x, y = args
        data = context.make_array(signature.args[0])(context, builder, a).data
        vt = ir.VectorType(ir.DoubleType(), 2)
        v = builder.insert_element(ir.Constant(vt, None), x, ir.Constant(ir.IntType(32), 0))
        v = builder.insert_element(v, y, ir.Constant(ir.IntType(32), 1))
        builder.store(v, builder.bitcast(builder.gep(data, [i]), vt.as_pointer()), 8)
        return context.get_dummy_value()

    return sig, codegen


@intrinsic
def _put(typingctx, arr, index, value):
    """``arr[index] = value`` (1-D float64), without the negative-index wrap-around."""
    sig = types.void(arr, index, value)

    def codegen(context, builder, signature, args):
        a, i, v = args
        data = context.make_array(signature.args[0])(context, builder, a).data
        builder.store(v, builder.gep(data, [i]))
        return context.get_dummy_value()

    return sig, codegen


@intrinsic
def _get(typingctx, arr, index):
    """``arr[index]`` (1-D), without the negative-index wrap-around."""
    sig = arr.dtype(arr, index)

    def codegen(context, builder, signature, args):
        a, i = args
        data = context.make_array(signature.args[0])(context, builder, a).data
        return builder.load(builder.gep(data, [i]))

    return sig, codegen


@intrinsic
def _fence(typingctx):
    """``sfence``: the streaming stores are visible to every thread before the kernel returns."""
    sig = types.void()

    def codegen(context, builder, signature, args):
        fnty = ir.FunctionType(ir.VoidType(), [])
        fn = cgutils.get_or_insert_function(builder.module, fnty, "llvm.x86.sse.sfence")
        builder.call(fn, [])
        return context.get_dummy_value()

    return sig, codegen


# --- the response -------------------------------------------------------------------------------


@nb.njit(cache=True, nogil=True, error_model="numpy")
def response(m, kinv, tau, w, power, mode, out, flags, stream, d0, d1):
    """Fill ``out[d0:d1]`` with ``(j w)^power Y_i / Y_0`` of designs ``d0:d1``, or its magnitude.

    ``m``, ``kinv = 1/k``, ``tau = b/k`` have shape (designs, n); ``w`` (nf,) [rad/s].
    ``out`` is float64 (designs, nf, columns) whatever is stored, so one compiled version
    serves every output: ``mode`` 0 every mass, complex (``columns = 2 n``: the complex128
    output viewed as float64), 1 every mass, magnitude (``n``), 2 the surface, complex (2),
    3 the surface, magnitude (1). ``stream``: non-temporal stores, for a large ``out`` the
    caller reuses (then a complex ``out`` must be 16-byte aligned, as numpy allocates it:
    one aligned 16-byte store per value); else through the cache (a fresh output's pages
    were just zeroed there by the page faults).
    ``flags[d] = 1`` where a frequency left the safe range: :func:`response_scaled` redoes it.

    Per design, per block of frequencies, the state of every frequency lives in work rows
    (one allocation per call, in L1 cache); every loop over the block's frequencies is
    branch-free and vectorised and takes two links per pass (the state stays in registers
    between them); the block is written to ``out`` contiguously.
    """
    n = m.shape[1]
    nf = w.shape[0]
    magnitude = (mode & 1) != 0
    surface = (mode & 2) != 0
    cols = out.shape[2]  # 2 n, n, 2 or 1
    # rows of Y (real part; the imaginary part ``rows`` further): row i + 1 mass i, row 0 the
    # base, row n + 1 the start above the top; the surface needs only three, in turn
    rows = 3 if surface else n + 2
    blk = BLOCK if surface else max(16, min(BLOCK, WORK_BYTES // (16 * rows)))
    work = np.empty((2 * rows + 4, blk))
    wf = work.reshape(work.size)
    g = 2 * rows  # rows g, g + 1: G; g + 2: |prod zt|^2; g + 3: |H| of the surface
    pairs = not magnitude  # complex values
    src = np.empty(cols, np.int64)  # column c of out comes from work row src[c] / blk
    for c in range(cols):
        r = c // 2 + 1 + (c % 2) * rows  # every mass, complex
        if surface and magnitude:
            r = g + 3
        elif surface:
            r = c * rows
        elif magnitude:
            r = c + 1
        src[c] = r * blk
    c0 = 1.0 if power == 0 else 0.0  # (j w)^power = c0 - c2 w^2 + j c1 w, without branches
    c1 = 1.0 if power == 1 else 0.0
    c2 = 1.0 if power == 2 else 0.0
    odd = n % 2  # then the descent starts with a link that changes nothing (k = b = m = 0)
    top = n - 1 + odd
    for d in range(d0, d1):
        md, kd, td = m[d], kinv[d], tau[d]
        o = out[d].reshape(nf * cols)
        bad = 0
        for j0 in range(0, nf, blk):
            nb_ = min(blk, nf - j0)
            wb = w[j0 : j0 + nb_]
            u = (top + 1) % 3 if surface else top + 1
            mtop = md[n - 1]
            for jj in range(nb_):
                work[u, jj] = 1.0
                work[rows + u, jj] = 0.0
                work[g, jj] = wb[jj] * wb[jj] * mtop
                work[g + 1, jj] = 0.0
                work[g + 2, jj] = 1.0
            for i in range(top, 0, -2):  # links i, i - 1 (masses i - 1, i - 2 below them)
                ka = kd[i] if i < n else 0.0
                ta = td[i] if i < n else 0.0
                ma = md[i - 1] if i < n else 0.0
                kb = kd[i - 1]
                tb = td[i - 1]
                mb = md[i - 2] if i > 1 else 0.0
                ru, ra, rb = (i + 1) % 3, i % 3, (i - 1) % 3  # the surface: three rows in turn
                if not surface:
                    ru, ra, rb = i + 1, i, i - 1
                for jj in range(nb_):
                    wj = wb[jj]
                    w2j = wj * wj
                    yr = work[ru, jj]
                    yi = work[rows + ru, jj]
                    gr = work[g, jj]
                    gi = work[g + 1, jj]
                    z = wj * ta
                    nyr = yr - z * yi - ka * gr
                    nyi = yi + z * yr - ka * gi
                    s = w2j * ma
                    gr, gi = gr - z * gi + s * nyr, gi + z * gr + s * nyi
                    sp = work[g + 2, jj] * (1.0 + z * z)
                    work[ra, jj] = nyr
                    work[rows + ra, jj] = nyi
                    z = wj * tb
                    yr = nyr - z * nyi - kb * gr
                    yi = nyi + z * nyr - kb * gi
                    s = w2j * mb
                    work[g, jj] = gr - z * gi + s * yr
                    work[g + 1, jj] = gi + z * gr + s * yi
                    work[g + 2, jj] = sp * (1.0 + z * z)  # |prod zt_i|^2, real
                    work[rb, jj] = yr
                    work[rows + rb, jj] = yi
            if surface and magnitude:  # |H|^2 = |(j w)^p|^2 prod(1 + zi^2) / |Yt_base|^2
                for jj in range(nb_):
                    yr = work[0, jj]
                    yi = work[rows, jj]
                    wj = wb[jj]
                    w2j = wj * wj
                    q = yr * yr + yi * yi
                    a = abs(yr) + abs(yi) + abs(work[g, jj]) + abs(work[g + 1, jj])
                    sp = work[g + 2, jj]
                    h2 = (c0 + c1 * w2j + c2 * (w2j * w2j)) * sp / q
                    work[g + 3, jj] = math.sqrt(h2)
                    bad += not ((a < BIG) & (q > TINY) & (sp < BIG) & (h2 < BIG))
            else:
                for jj in range(nb_):  # P = (j w)^power / Yt_base, in place of the base's row
                    wj = wb[jj]
                    yr = work[0, jj]
                    yi = work[rows, jj]
                    q = yr * yr + yi * yi
                    a = abs(yr) + abs(yi) + abs(work[g, jj]) + abs(work[g + 1, jj])
                    bad += not ((a < BIG) & (q > TINY))  # the base in range (False for inf, NaN)
                    inv = 1.0 / q
                    cr = c0 - c2 * (wj * wj)
                    ci = c1 * wj
                    work[0, jj] = (cr * yr + ci * yi) * inv
                    work[rows, jj] = (ci * yr - cr * yi) * inv
                # P times zt_0 .. zt_i, two links per pass (odd n: first a link that changes
                # nothing, its H into the spare row n + 1); row i + 1 becomes H_i = P Yt_i
                for i in range(-odd, n, 2):
                    ta = td[i] if i >= 0 else 0.0
                    tb = td[i + 1]
                    if surface:
                        for jj in range(nb_):
                            wj = wb[jj]
                            pr = work[0, jj]
                            pi = work[rows, jj]
                            z = wj * ta
                            pr, pi = pr - pi * z, pi + pr * z
                            z = wj * tb
                            pr, pi = pr - pi * z, pi + pr * z
                            work[0, jj] = pr
                            work[rows, jj] = pi
                            bad += not (abs(pr) + abs(pi) < BIG)
                        continue
                    ra = i + 1 if i >= 0 else n + 1
                    rb = i + 2
                    for jj in range(nb_):
                        wj = wb[jj]
                        pr = work[0, jj]
                        pi = work[rows, jj]
                        z = wj * ta
                        pr, pi = pr - pi * z, pi + pr * z
                        qr = work[ra, jj]
                        qi = work[rows + ra, jj]
                        work[ra, jj] = pr * qr - pi * qi
                        work[rows + ra, jj] = pr * qi + pi * qr
                        z = wj * tb
                        pr, pi = pr - pi * z, pi + pr * z
                        qr = work[rb, jj]
                        qi = work[rows + rb, jj]
                        work[rb, jj] = pr * qr - pi * qi
                        work[rows + rb, jj] = pr * qi + pi * qr
                        work[0, jj] = pr
                        work[rows, jj] = pi
                        bad += not (abs(pr) + abs(pi) < BIG)  # the product in range
                if magnitude:
                    for r in range(1, n + 1):
                        for jj in range(nb_):
                            hr = work[r, jj]
                            hi = work[rows + r, jj]
                            work[r, jj] = math.sqrt(hr * hr + hi * hi)
            # contiguous writes: out[d, j, :] for j in the block (the state is transposed here)
            if pairs:  # complex: one 16-byte store per value (aligned when streamed: movntpd)
                for jj in range(nb_):
                    k = cols * (j0 + jj)
                    for c in range(0, cols, 2):
                        x = _get(wf, _get(src, c) + jj)
                        y = _get(wf, _get(src, c + 1) + jj)
                        if stream:
                            _stream2(o, k + c, x, y)
                        else:
                            _put2(o, k + c, x, y)
            elif cols == 1:  # the surface's magnitude: a plain copy (vectorised unless streamed)
                s0 = src[0]
                for jj in range(nb_):
                    v = _get(wf, s0 + jj)
                    if stream:
                        _stream(o, j0 + jj, v)
                    else:
                        _put(o, j0 + jj, v)
            else:
                for jj in range(nb_):
                    k = cols * (j0 + jj)
                    for c in range(cols):
                        v = _get(wf, _get(src, c) + jj)
                        if stream:
                            _stream(o, k + c, v)
                        else:
                            _put(o, k + c, v)
        if bad:  # rare: the caller recomputes this design with response_scaled
            flags[d] = 1
    if stream:
        _fence()


# --- the scaled path (any chain length) ----------------------------------------------------------


@nb.njit(cache=True)
def _rescale(e, a, xr, xi, yr, yi):
    """Bring the pair (x, y), largest part ``a``, into [2^-SHIFT, 2^SHIFT]: new values, exponent."""
    if a > BIG:
        return e + SHIFT, xr * TINY, xi * TINY, yr * TINY, yi * TINY
    if a < TINY and a > 0.0:
        return e - SHIFT, xr * BIG, xi * BIG, yr * BIG, yi * BIG
    return e, xr, xi, yr, yi


@nb.njit(cache=True)
def _put_scaled(o, k, hr, hi, e, magnitude):
    """``o[k:k + 2] = (hr, hi) 2^e``, or ``o[k] = |hr + j hi| 2^e`` (without squaring: no overflow)."""
    if not magnitude:
        o[k] = math.ldexp(hr, e)
        o[k + 1] = math.ldexp(hi, e)
    elif e == 0 and abs(hr) < BIG and abs(hi) < BIG:  # as the unscaled path
        o[k] = math.sqrt(hr * hr + hi * hi)
    else:
        o[k] = math.ldexp(math.hypot(hr, hi), e)


@nb.njit(cache=True, nogil=True, error_model="numpy")
def response_scaled(m, kinv, tau, w, power, mode, out, designs):
    """:func:`response` of the listed ``designs`` with exponent tracking at every frequency.

    The pair (Y, G) is carried as mantissa times ``2^e``, rescaled by exact powers of two,
    and ``H`` formed with ``ldexp``: any chain length, any frequency. A separate kernel,
    compiled the first time a chain needs it (long chains, extreme frequencies), so the
    common first use does not pay for it. Equal to :func:`response` bit for bit where no
    value leaves the safe range (complex output).
    """
    n = m.shape[1]
    nf = w.shape[0]
    cols = out.shape[2]
    magnitude = (mode & 1) != 0
    surface = (mode & 2) != 0
    step = 1 if magnitude else 2
    Wr = np.empty(n)
    Wi = np.empty(n)
    We = np.empty(n, np.int64)
    for d in designs:
        md, kd, td = m[d], kinv[d], tau[d]
        o = out[d].reshape(nf * cols)
        for j in range(nf):
            wj = w[j]
            yr, yi = 1.0, 0.0
            gr, gi = wj * wj * md[n - 1], 0.0
            e = 0
            for i in range(n - 1, -1, -1):
                Wr[i], Wi[i], We[i] = yr, yi, e
                zi = wj * td[i]
                ki = kd[i]
                nyr = yr - zi * yi - ki * gr
                nyi = yi + zi * yr - ki * gi
                s = wj * wj * md[i - 1] if i > 0 else 0.0
                gr, gi = gr - zi * gi + s * nyr, gi + zi * gr + s * nyi
                yr, yi = nyr, nyi
                a = max(max(abs(yr), abs(yi)), max(abs(gr), abs(gi)))
                e, yr, yi, gr, gi = _rescale(e, a, yr, yi, gr, gi)
            # the base: normalise Yt_{-1} alone so its squared modulus is a normal number
            a = max(abs(yr), abs(yi))
            if a > 0.0 and (a > 2.0**200 or a < 2.0**-200):
                fe = math.frexp(a)[1]
                yr, yi, e = math.ldexp(yr, -fe), math.ldexp(yi, -fe), e + fe
            inv = 1.0 / (yr * yr + yi * yi)
            cr = (1.0 if power == 0 else 0.0) - (wj * wj if power == 2 else 0.0)
            ci = wj if power == 1 else 0.0
            pr = (cr * yr + ci * yi) * inv
            pi = (ci * yr - cr * yi) * inv
            ep = -e
            for i in range(n):
                zi = wj * td[i]
                pr, pi = pr - pi * zi, pi + pr * zi
                a = max(abs(pr), abs(pi))
                ep, pr, pi, _, _ = _rescale(ep, a, pr, pi, 0.0, 0.0)
                if not surface:
                    qr, qi = Wr[i], Wi[i]
                    hr, hi = pr * qr - pi * qi, pr * qi + pi * qr
                    _put_scaled(o, j * cols + step * i, hr, hi, ep + We[i], magnitude)
            if surface:
                _put_scaled(o, j * cols, pr, pi, ep, magnitude)


# --- the first resonance --------------------------------------------------------------------


@nb.njit(cache=True)
def first_natural_frequency(md, kd):
    """Lowest undamped natural frequency [Hz] of one chain (masses ``md``, ``kd = 1/k``).

    Newton's method on the characteristic polynomial of ``M^-1/2 C M^-1/2`` (symmetric
    tridiagonal), evaluated through its Sturm pivots ``q_i`` (no overflow at any length),
    started below the lowest eigenvalue at ``1 / trace(C^-1 M)`` (``trace`` of the inverse >= 1 /
    lowest eigenvalue; ``(C^-1)_ii = sum_{l <= i} 1/k_l`` for a chain on its base). From below,
    Newton's steps on a polynomial with real roots never overshoot the lowest root, so the
    iteration rises monotonically to it.
    """
    n = md.shape[0]
    flex = 0.0
    tr = 0.0
    for i in range(n):
        flex += kd[i]
        tr += md[i] * flex
    x = 1.0 / tr
    for _ in range(100):
        # q_i = a_i - x - e_{i-1}^2 / q_{i-1};  a_i = (k_i + k_{i+1}) / m_i, e_i^2 = k_{i+1}^2 / (m_i m_{i+1})
        q = 0.0
        dq = 0.0
        s = 0.0  # sum of q_i' / q_i = p'(x) / p(x)
        for i in range(n):
            ki = 1.0 / kd[i]
            kup = 1.0 / kd[i + 1] if i + 1 < n else 0.0
            a = (ki + kup) / md[i]
            if i == 0:
                nq = a - x
                ndq = -1.0
            else:
                e2 = ki * ki / (md[i] * md[i - 1])
                nq = a - x - e2 / q
                ndq = -1.0 + e2 * dq / (q * q)
            if not nq > 0.0:  # x reached the lowest eigenvalue (rounding): done
                return math.sqrt(x) / (2.0 * math.pi)
            q, dq = nq, ndq
            s += dq / q
        step = -1.0 / s  # Newton: x - p / p' (> 0 below the lowest eigenvalue)
        x += step
        if not step > 1e-15 * x:
            break
    return math.sqrt(x) / (2.0 * math.pi)


@nb.njit(cache=True)
def _surface_gain2(md, kd, td, f):
    """|Y_top / Y_0|^2 of one design at ``f`` [Hz], unscaled (the caller checks the range)."""
    n = md.shape[0]
    w = 2.0 * math.pi * f
    s = w * w
    yr, yi = 1.0, 0.0
    gr, gi = s * md[n - 1], 0.0
    p = 1.0  # |prod zt|^2
    for i in range(n - 1, -1, -1):
        zi = w * td[i]
        nyr = yr - zi * yi - kd[i] * gr
        nyi = yi + zi * yr - kd[i] * gi
        if i > 0:
            sm = s * md[i - 1]
            gr, gi = gr - zi * gi + sm * nyr, gi + zi * gr + sm * nyi
        yr, yi = nyr, nyi
        p *= 1.0 + zi * zi
    return p / (yr * yr + yi * yi)


@nb.njit(cache=True)
def _chunk_gains2(md, kd, td, f1, scan, p, count, work):
    """Unscaled :func:`_surface_gain2` at ``f1 * scan[p:p + count]`` into ``work[6]``, vectorised
    over the frequencies (rows 0-5: the state)."""
    n = md.shape[0]
    for c in range(count):
        w = 2.0 * math.pi * (f1 * scan[p + c])
        work[0, c] = w
        work[1, c] = 1.0  # Y
        work[2, c] = 0.0
        work[3, c] = w * w * md[n - 1]  # G
        work[4, c] = 0.0
        work[5, c] = 1.0  # |prod zt|^2
    for i in range(n - 1, -1, -1):
        ti = td[i]
        ki = kd[i]
        mb = md[i - 1] if i > 0 else 0.0
        for c in range(count):
            w = work[0, c]
            zi = w * ti
            yr = work[1, c]
            yi = work[2, c]
            gr = work[3, c]
            gi = work[4, c]
            nyr = yr - zi * yi - ki * gr
            nyi = yi + zi * yr - ki * gi
            sm = w * w * mb
            work[1, c] = nyr
            work[2, c] = nyi
            work[3, c] = gr - zi * gi + sm * nyr
            work[4, c] = gi + zi * gr + sm * nyi
            work[5, c] *= 1.0 + zi * zi
    for c in range(count):
        work[6, c] = work[5, c] / (work[1, c] * work[1, c] + work[2, c] * work[2, c])


@nb.njit(cache=True)
def _safe(g):
    """Whether an unscaled gain is trustworthy (False for 0, inf, NaN and the extremes)."""
    return g > TINY and g < BIG


@nb.njit(cache=True)
def _first_peak_design(md, kd, td, f1, scan, tol, work):
    """(frequency [Hz], gain, all gains safe) of the first peak of one design.

    Bracket: the scan runs up ``f1 * scan`` (the caller's window). If the gain already falls
    at the window's start, it first steps down by the scan's ratio (the gain rises from 1 at
    0 Hz, so a peak lies below); if it still rises at the window's end, it goes on up by the
    same ratio (the gain tends to 0). So every chain with positive parameters has a bracket.
    Then a golden-section search shrinks it below ``tol``.
    """
    points = scan.shape[0]
    fa = f1 * scan[0]
    fb = f1 * scan[1]
    ga = _surface_gain2(md, kd, td, fa)
    gb = _surface_gain2(md, kd, td, fb)
    safe = _safe(ga) and _safe(gb)
    if not gb > ga:  # falling at the start: step down until the gain below is lower
        down = scan[0] / scan[1]
        lo, hi = fa, fb
        for _ in range(100000):
            lo = fa * down
            gl = _surface_gain2(md, kd, td, lo)
            safe = safe and _safe(gl)
            if not (gl > ga and lo > 0.0):
                break
            fb, fa, ga = fa, lo, gl
        hi = fb
    else:
        up = scan[points - 1] / scan[points - 2]
        lo, hi = fa, fb
        p = 2
        found = False
        while p < points:  # the window, SCAN_CHUNK frequencies at a time
            count = min(SCAN_CHUNK, points - p)
            _chunk_gains2(md, kd, td, f1, scan, p, count, work)
            for c in range(count):
                hi = f1 * scan[p + c]
                gc = work[6, c]
                safe = safe and _safe(gc)
                if not gc > gb:
                    found = True
                    break
                fa, fb, gb = fb, hi, gc
            if found:
                break
            p += count
        for q in range(p, points + 100000):
            if found:
                break
            hi = f1 * scan[q] if q < points else fb * up
            gc = _surface_gain2(md, kd, td, hi)
            safe = safe and _safe(gc)
            if not gc > gb:
                break
            fa, fb, gb = fb, hi, gc
        lo = fa
    golden = (math.sqrt(5.0) - 1.0) / 2.0
    x1 = hi - golden * (hi - lo)
    x2 = lo + golden * (hi - lo)
    ga = _surface_gain2(md, kd, td, x1)
    gb = _surface_gain2(md, kd, td, x2)
    for _ in range(400):
        if not (hi - lo >= tol and x1 < x2):
            break
        left = ga > gb
        if left:  # the maximum lies in [lo, x2]
            hi, x2, gb = x2, x1, ga
            x1 = hi - golden * (hi - lo)
            x = x1
        else:  # it lies in [x1, hi]
            lo, x1, ga = x1, x2, gb
            x2 = lo + golden * (hi - lo)
            x = x2
        g = _surface_gain2(md, kd, td, x)
        if left:
            ga = g
        else:
            gb = g
    fr = 0.5 * (lo + hi)
    g = _surface_gain2(md, kd, td, fr)
    return fr, math.sqrt(g), safe and _safe(g)


@nb.njit(cache=True, nogil=True)
def first_peak(m, kinv, tau, scan, tol, fr, peak, f1, d0, d1):
    """First local maximum of :math:`|Y_{top}/Y_0|` per design ``d0:d1``: scan, then golden section.

    The scan is ``f1 * scan`` (extended beyond it where needed, see ``_first_peak_design``)
    with ``f1`` the first natural frequency computed here; writes the peak frequency [Hz]
    (bracket midpoint, bracket narrower than ``tol``), the gain there and ``f1`` into ``fr``,
    ``peak``, ``f1``.
    """
    work = np.empty((7, SCAN_CHUNK))
    for d in range(d0, d1):
        md, kd, td = m[d], kinv[d], tau[d]
        f1[d] = first_natural_frequency(md, kd)
        a, g, safe = _first_peak_design(md, kd, td, f1[d], scan, tol, work)
        fr[d] = a if safe else np.nan  # NaN: the caller redoes the design (numpy engine)
        peak[d] = g
