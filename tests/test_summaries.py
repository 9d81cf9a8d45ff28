"""Summaries over frequency (floorlib.summaries) against the full array of a dense solve."""

import numpy as np
import pytest

import floorlib as fl
from floorlib.summaries import surface_summaries

try:
    from floorlib import kernels
except ImportError:  # numba not installed: the numpy engine is still tested
    kernels = None
ENGINES = ["numpy"] + (["numba"] if kernels is not None else [])


def mixed_grid():
    """A (3, 4) grid from broadcasting: masses vary along one axis, stiffness along the other."""
    rng = np.random.default_rng(3)
    m = 10 ** rng.uniform(1, 2.5, (3, 1, 3))
    k = 10 ** rng.uniform(5, 7, (1, 4, 3))
    b = 10 ** rng.uniform(1, 3, (3, 4, 3))
    return fl.chain(m, k, b)


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("quantity", ["displacement", "acceleration"])
def test_summaries_equal_reductions_of_the_dense_solve(engine, quantity):
    floor = mixed_grid()
    f = np.concatenate([[0.0], np.geomspace(0.5, 300.0, 700)])
    base = np.random.default_rng(1).uniform(0.0, 2.0, f.size)  # m/s^2 per line
    s = surface_summaries(floor, f, quantity, band=(8.0, 80.0), base_rms=base, engine=engine)
    H = np.abs(fl.transmissibility_dense(floor, f)[..., -1])  # (3, 4, nf)
    G = H * (2 * np.pi * f) ** {"displacement": 0, "acceleration": 2}[quantity]
    assert s.peak.shape == s.weighted_rms.shape == (3, 4)
    np.testing.assert_allclose(s.peak, G.max(axis=-1), rtol=1e-10)
    np.testing.assert_array_equal(s.peak_frequency, f[G.argmax(axis=-1)])
    inband = (f >= 8.0) & (f <= 80.0)
    np.testing.assert_allclose(s.band_max, G[..., inband].max(axis=-1), rtol=1e-10)
    # ISO 2631-1 (A.1) through floorlib.comfort on the full array (0 Hz carries no weight)
    want = fl.comfort.weighted_rms(base[1:] * H[..., 1:], f[1:], "Wk")
    np.testing.assert_allclose(s.weighted_rms, want, rtol=1e-10)


def test_engines_agree_on_a_large_grid_and_memory_stays_per_design():
    import tracemalloc

    floor = fl.paper_floor(
        variant=2, Era=np.linspace(4, 20, 60)[:, None], mp=np.linspace(100, 450, 50)
    )
    f = np.linspace(1.0, 100.0, 2000)
    a = surface_summaries(floor, f, band=(4.0, 8.0), engine=ENGINES[-1])
    b = surface_summaries(floor, f, band=(4.0, 8.0), engine="numpy")
    for x, y in zip(
        (a.peak, a.band_max, a.weighted_rms), (b.peak, b.band_max, b.weighted_rms), strict=True
    ):
        np.testing.assert_allclose(x, y, rtol=1e-12)
    tracemalloc.start()
    surface_summaries(floor, f, band=(4.0, 8.0), engine=ENGINES[-1])
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    full = 3000 * 2000 * 8  # the surface gain array alone
    assert peak < full / 10


def test_bad_input_is_a_clear_error():
    floor = fl.paper_floor(variant=2)
    with pytest.raises(ValueError, match="band = "):
        surface_summaries(floor, [1.0, 2.0], band=(5.0, 1.0))
    with pytest.raises(ValueError, match="base_rms = "):
        surface_summaries(floor, [1.0, 2.0], base_rms=-1.0)
    with pytest.raises(ValueError, match="quantity = 'jerk'"):
        surface_summaries(floor, [1.0, 2.0], "jerk")


@pytest.mark.parametrize("engine", ENGINES)
def test_long_chain_summaries_equal_reductions_of_the_safe_response(engine):
    # 100 masses up to 10 kHz: the kernel's unscaled values leave its range, the design is
    # redone on the overflow-safe path; reductions of fl.transmissibility (tested against a
    # 40-digit reference in test_fast_path) are the independent check
    rng = np.random.default_rng(4)
    n = 100
    floor = fl.chain(
        10 ** rng.uniform(0.5, 3, (2, n)),
        10 ** rng.uniform(4, 7.5, (2, n)),
        10 ** rng.uniform(0, 3.5, (2, n)),
    )
    f = np.geomspace(0.01, 1e4, 300)
    s = surface_summaries(floor, f, band=(100.0, 1e4), engine=engine)
    G = fl.transmissibility(floor, f, output="surface", magnitude=True)
    assert np.min(G) < 1e-200  # the range the unscaled kernel cannot hold
    np.testing.assert_allclose(s.peak, G.max(axis=-1), rtol=1e-12)
    np.testing.assert_allclose(s.band_max, G[:, f >= 100.0].max(axis=-1), rtol=1e-12)
    np.testing.assert_allclose(s.weighted_rms, fl.comfort.weighted_rms(G, f), rtol=1e-12)
