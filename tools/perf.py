"""Performance comparisons of the response computation (used by ``tools/benchmark.py`` and the
book's "Computing it fast" section).

Each comparison computes the same thing -- ``Y_i / Y_0`` of every mass of a grid of designs at
many frequencies -- three ways: floorlib (:func:`floorlib.transmissibility`), python-control
(``frequency_response`` of a state-space model, one design at a time), and a batched dense
``numpy.linalg.solve`` (:func:`floorlib.transmissibility_dense`). The slow ones run on a subset
of the designs and are extrapolated per design; every figure is the median of ``repeats`` runs.
Timings, not results, are what this module returns: the equality of the three is checked by
:func:`check_same_system` and by the tests.
"""

from __future__ import annotations

import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import time
import tracemalloc

import numpy as np

from floorlib.floor import Floor, paper_floor
from floorlib.model import chain_matrices
from floorlib.response import resonance, transmissibility, transmissibility_dense


def design_grid(n_era: int = 100, n_mp: int = 100, variant: int = 2) -> Floor:
    """The benchmark's grid of variant-2 designs: Era 4..20 absorbers/m^2 x mp 100..450 kg."""
    era = np.linspace(4.0, 20.0, n_era)
    mp = np.linspace(100.0, 450.0, n_mp)
    return paper_floor(variant=variant, Era=era[:, None], mp=mp[None, :])


def frequencies(nf: int = 2000) -> np.ndarray:
    """``nf`` frequencies from 1 to 100 Hz."""
    return np.linspace(1.0, 100.0, nf)


def state_space(floor: Floor):
    """python-control state-space model of one design: input y0, outputs the n displacements.

    With ``v = q' - M^-1 b0 y0`` as state (it removes the input derivative ``b0 y0'``):
    ``q' = v + M^-1 b0 y0``, ``v' = M^-1 (c0 y0 - C q - B (v + M^-1 b0 y0))``.
    """
    import control

    M, B, C, b0, c0 = chain_matrices(floor)
    n = floor.n
    Minv = np.diag(1.0 / np.diag(M))
    g = Minv @ b0
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ C, -Minv @ B]])
    Bu = np.concatenate([g, Minv @ (c0 - B @ g)])[:, None]
    Cy = np.hstack([np.eye(n), np.zeros((n, n))])
    return control.ss(A, Bu, Cy, np.zeros((n, 1)))


def control_response(floor: Floor, f: np.ndarray) -> np.ndarray:
    """``Y_i / Y_0`` of one design by python-control, shape ``(nf, n)``."""
    import control

    resp = control.frequency_response(state_space(floor), 2 * np.pi * f)
    return np.asarray(resp.complex)[:, 0, :].T


def check_same_system(floor: Floor, f: np.ndarray) -> dict:
    """Largest relative differences of python-control and the dense solve from floorlib."""
    one = floor[(0,) * len(floor.shape)]
    H = transmissibility(one, f)
    rel = lambda X: float(np.max(np.abs(X - H) / np.abs(H)))  # noqa: E731
    return {
        "control_vs_floorlib": rel(control_response(one, f)),
        "dense_vs_floorlib": rel(transmissibility_dense(one, f)),
    }


def _median_time(fn, repeats: int) -> tuple[float, list[tuple[float, float]]]:
    """Median wall time of ``repeats`` calls, and every (wall, CPU of this process) pair.

    CPU over wall tells how much of the machine the run had (2.0: both cores of two).
    """
    runs = []
    for _ in range(repeats):
        t, c = time.perf_counter(), time.process_time()
        fn()
        runs.append((time.perf_counter() - t, time.process_time() - c))
    return statistics.median(w for w, _ in runs), runs


def _subset(floor: Floor, count: int) -> Floor:
    """The first ``count`` designs of a grid, as a flat grid."""
    m, k, b = (
        np.reshape(a, (-1, floor.n))[:count] for a in (floor.masses, floor.stiffness, floor.damping)
    )
    return Floor(m, k, b, floor.mass_names, floor.link_names)


def run(
    n_era: int = 100,
    n_mp: int = 100,
    nf: int = 2000,
    repeats: int = 5,
    control_designs: int = 5,
    dense_designs: int = 200,
    numpy_designs: int = 500,
    resonance_tol: float = 0.01,
    memory: bool = True,
) -> dict:
    """Time the comparisons; returns a JSON-ready dict (seconds, points/s, bytes)."""
    grid = design_grid(n_era, n_mp)
    f = frequencies(nf)
    nd = int(np.prod(grid.shape))
    points = nd * nf
    out_bytes = points * grid.n * 16
    transmissibility(_subset(grid, 2), f[:3])  # load the compiled kernels
    resonance(_subset(grid, 2))
    res: dict = {"designs": nd, "frequencies": nf, "masses": grid.n, "repeats": repeats}
    res["output_bytes"] = out_bytes

    def entry(name, seconds, designs_timed, times):
        scale = nd / designs_timed
        res[name] = {
            "seconds": seconds * scale,
            "seconds_measured": seconds,
            "designs_timed": designs_timed,
            "extrapolated": designs_timed != nd,
            "runs": times,
            "points_per_second": points / (seconds * scale),
            "designs_per_second": nd / (seconds * scale),
        }

    # the floor under (a): a fresh array of the output's size, allocated and written once
    t, ts = _median_time(lambda: np.ones(grid.shape + (nf, grid.n), complex), repeats)
    entry("a_allocation_floor", t, nd, ts)
    # (a) floorlib, complex128, every mass, a fresh output array each call
    t, ts = _median_time(lambda: transmissibility(grid, f), repeats)
    entry("a_floorlib", t, nd, ts)
    buf = np.empty(grid.shape + (nf, grid.n), complex)
    t, ts = _median_time(lambda: transmissibility(grid, f, out=buf), repeats)
    entry("a_floorlib_reused_out", t, nd, ts)
    buf = None  # free it before the next runs
    t, ts = _median_time(
        lambda: transmissibility(grid, f, output="surface", magnitude=True), repeats
    )
    entry("a_floorlib_surface_gain", t, nd, ts)
    sub = _subset(grid, numpy_designs)
    t, ts = _median_time(lambda: transmissibility(sub, f, engine="numpy"), max(repeats // 2, 1))
    entry("a_floorlib_numpy_engine", t, sub.masses.shape[0], ts)
    # (b) python-control, one state-space model per design
    sub = _subset(grid, control_designs)
    designs = [sub[i] for i in range(sub.masses.shape[0])]
    t, ts = _median_time(lambda: [control_response(d, f) for d in designs], max(repeats // 2, 1))
    entry("b_control", t, len(designs), ts)
    # (c) batched dense solve
    sub = _subset(grid, dense_designs)
    t, ts = _median_time(lambda: transmissibility_dense(sub, f), max(repeats // 2, 1))
    entry("c_dense", t, sub.masses.shape[0], ts)
    # (d) resonance over the grid
    t, ts = _median_time(lambda: resonance(grid, tol=resonance_tol), repeats)
    entry("d_resonance", t, nd, ts)
    res["d_resonance"]["tol"] = resonance_tol
    t, ts = _median_time(lambda: resonance(grid), repeats)
    entry("d_resonance_default_tol", t, nd, ts)
    res["d_resonance_default_tol"]["tol"] = 1e-4
    t, ts = _median_time(
        lambda: resonance(grid, tol=resonance_tol, engine="numpy"), max(repeats // 2, 1)
    )
    entry("d_resonance_numpy_engine", t, nd, ts)
    a = res["a_floorlib"]["seconds"]
    res["ratios"] = {
        "control_over_floorlib": res["b_control"]["seconds"] / a,
        "dense_over_floorlib": res["c_dense"]["seconds"] / a,
        "numpy_engine_over_floorlib": res["a_floorlib_numpy_engine"]["seconds"] / a,
    }
    res["same_system"] = check_same_system(grid, f[:: max(nf // 200, 1)])
    if memory:
        res["memory"] = peak_memory(n_era, n_mp, nf)
    res["machine"] = machine()
    return res


def traced_peak(grid: Floor, f: np.ndarray) -> int:
    """Peak bytes numpy allocates during one ``transmissibility`` call (tracemalloc)."""
    tracemalloc.start()
    tracemalloc.reset_peak()
    H = transmissibility(grid, f)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    del H
    return peak


_CHILD = """
import json, resource, sys
import numpy as np, psutil, floorlib as fl
from floorlib import perf
grid, f = perf.design_grid({n_era}, {n_mp}), perf.frequencies({nf})
fl.transmissibility(grid[:20, :20], f)  # parallel kernel and threads up, before the baseline
before = psutil.Process().memory_info().rss
H = fl.transmissibility(grid, f)
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
json.dump({{"rss_before": before, "maxrss": peak, "output": H.nbytes}}, sys.stdout)
"""


def peak_memory(n_era: int, n_mp: int, nf: int) -> dict:
    """Peak memory of (a): tracemalloc here, and the peak resident size of a fresh process."""
    grid, f = design_grid(n_era, n_mp), frequencies(nf)
    traced = traced_peak(grid, f)
    child = subprocess.run(
        [sys.executable, "-c", _CHILD.format(n_era=n_era, n_mp=n_mp, nf=nf)],
        capture_output=True,
        text=True,
        check=True,
    )
    r = json.loads(child.stdout)
    out = r["output"]
    return {
        "output_bytes": out,
        "tracemalloc_peak_bytes": traced,
        "tracemalloc_peak_over_output": traced / out,
        "rss_peak_increase_bytes": r["maxrss"] - r["rss_before"],
        "rss_peak_increase_over_output": (r["maxrss"] - r["rss_before"]) / out,
    }


def compile_times() -> dict:
    """First-call cost in fresh processes: numba cache empty (compile) and warm (load)."""
    import tempfile

    code = (
        "import time; t = time.perf_counter(); import floorlib as fl; t1 = time.perf_counter();"
        "fl.transmissibility(fl.paper_floor(variant=2), [1.0]); t2 = time.perf_counter();"
        "fl.resonance(fl.paper_floor(variant=2)); t3 = time.perf_counter();"
        "print(t1 - t, t2 - t1, t3 - t2)"
    )
    out = {}
    with tempfile.TemporaryDirectory() as cache:
        for label in ("cold_cache", "warm_cache"):
            env = dict(os.environ, NUMBA_CACHE_DIR=cache)
            p = subprocess.run(
                [sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env
            )
            imp, tr, rs = map(float, p.stdout.split())
            out[label] = {"import": imp, "first_transmissibility": tr, "first_resonance": rs}
    return out


def machine() -> dict:
    """Where and when: CPU, cores, load, versions."""
    import numba

    try:
        import control

        control_version = control.__version__
    except ImportError:  # pragma: no cover
        control_version = None
    cpu = platform.processor()
    try:
        with open("/proc/cpuinfo") as fh:
            cpu = next(line.split(":", 1)[1].strip() for line in fh if "model name" in line)
    except (OSError, StopIteration):
        pass
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "load_average": os.getloadavg(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "numba": numba.__version__,
        "control": control_version,
        "max_rss_bytes": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024,
        "date_utc": time.strftime("%Y-%m-%d %H:%M", time.gmtime()),
    }
