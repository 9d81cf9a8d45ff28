"""Uncertainty propagation against closed forms and a brute-force loop of fl.resonance.

Tolerances are set from the Monte Carlo error of a sample quantile before any result is seen:
for a quantile q of n samples, the standard error is sqrt(q (1 - q) / n) / pdf(x_q); the tests
allow four of them.
"""

import numpy as np
import pytest
from scipy import stats

import floorlib as fl
from floorlib import uncertainty as un

M, K_LO, K_HI = 100.0, 4.0e5, 9.0e5  # kg, N/m: a mass on a spring of uniform stiffness


def fn_exact(k):
    return np.sqrt(k / M) / (2 * np.pi)


def quantile_tolerance(q, n, lo=K_LO, hi=K_HI):
    """Four standard errors of the q-quantile of fn for k ~ U(lo, hi), relative to fn_q."""
    k_q = lo + q * (hi - lo)
    se_k = (hi - lo) * np.sqrt(q * (1 - q) / n)  # the pdf of a uniform is 1 / (hi - lo)
    return 4 * 0.5 * se_k / k_q  # fn ~ sqrt(k): relative error halves


def test_sdof_interval_is_the_analytic_quantile():
    n = 40_000
    mc = un.propagate(
        lambda k: {"f": fn_exact(k)}, un.uniform_samples({"k": (K_LO, K_HI)}, n, seed=3)
    )
    for conf in (0.9, 0.95):
        q = 0.5 - conf / 2
        lo, hi = mc.interval("f", conf)
        assert lo == pytest.approx(fn_exact(K_LO + q * (K_HI - K_LO)), rel=quantile_tolerance(q, n))
        assert hi == pytest.approx(
            fn_exact(K_LO + (1 - q) * (K_HI - K_LO)), rel=quantile_tolerance(1 - q, n)
        )


def test_sdof_whole_distribution_against_analytic_cdf():
    """P(f <= x) = ((2 pi x)^2 m - k_lo) / (k_hi - k_lo): a Kolmogorov-Smirnov test."""
    mc = un.propagate(
        lambda k: {"f": fn_exact(k)}, un.uniform_samples({"k": (K_LO, K_HI)}, 5000, seed=4)
    )

    def cdf(x):
        return np.clip(((2 * np.pi * x) ** 2 * M - K_LO) / (K_HI - K_LO), 0, 1)

    assert stats.kstest(mc.outputs["f"], cdf).pvalue > 1e-3


def test_damped_sdof_through_fl_resonance():
    """The damped peak of base excitation: r^2 = (sqrt(1 + 8 zeta^2) - 1) / (4 zeta^2)."""
    b = 1500.0  # N s/m
    n = 20_000

    def closed(k):
        zeta = b / (2 * np.sqrt(k * M))
        return fn_exact(k) * np.sqrt((np.sqrt(1 + 8 * zeta**2) - 1) / (4 * zeta**2))

    def model(k):
        fr, peak = fl.resonance(fl.chain(np.full_like(k, M)[..., None], k[..., None], b))
        return {"fr": fr, "peak": peak}

    samples = un.uniform_samples({"k": (K_LO, K_HI)}, n, seed=5)
    mc = un.propagate(model, samples)
    # every sample: the peak search is converged to its 1e-4 Hz tolerance
    assert np.max(np.abs(mc.outputs["fr"] - closed(samples["k"]))) < 2e-4
    # the interval: fr is monotone in k, so its quantiles are those of k mapped through it
    lo, hi = mc.interval("fr", 0.95)
    assert lo == pytest.approx(
        closed(K_LO + 0.025 * (K_HI - K_LO)), rel=quantile_tolerance(0.025, n)
    )
    assert hi == pytest.approx(
        closed(K_LO + 0.975 * (K_HI - K_LO)), rel=quantile_tolerance(0.975, n)
    )


def two_mass(k1, k2, b1):
    return fl.chain(
        np.stack(np.broadcast_arrays(200.0, 150.0 + 0 * k1), -1),
        np.stack(np.broadcast_arrays(k1, k2), -1),
        np.stack(np.broadcast_arrays(b1, 300.0 + 0 * k1), -1),
    )


def test_two_mass_vectorised_equals_a_plain_loop():
    ranges = {"k1": (3.0e5, 6.0e5), "k2": (2.0e6, 4.0e6), "b1": (800.0, 2000.0)}
    samples = un.uniform_samples(ranges, 300, seed=6)

    def model(k1, k2, b1):
        fr, peak = fl.resonance(two_mass(k1, k2, b1))
        return {"fr": fr, "peak": peak}

    mc = un.propagate(model, samples)
    loop = np.array(
        [
            fl.resonance(two_mass(samples["k1"][j], samples["k2"][j], samples["b1"][j]))
            for j in range(300)
        ]
    )
    assert np.allclose(mc.outputs["fr"], loop[:, 0], rtol=0, atol=2e-4)  # search tolerance
    assert np.allclose(mc.outputs["peak"], loop[:, 1], rtol=1e-6)
    lo, hi = mc.interval("fr", 0.9)
    assert (lo, hi) == pytest.approx(tuple(np.percentile(loop[:, 0], [5, 95])), abs=2e-4)


def test_linearised_matches_monte_carlo_for_small_spreads():
    """For +/- 2 % ranges the first-order spread of ln fr equals the sampled one (to ~2 %)."""
    nominal = {"k1": 4.5e5, "k2": 3.0e6, "b1": 1200.0}
    ranges = {p: (0.98 * v, 1.02 * v) for p, v in nominal.items()}
    samples = un.uniform_samples(ranges, 20_000, seed=7)

    def model(k1, k2, b1):
        fr, peak = fl.resonance(two_mass(k1, k2, b1), tol=1e-7)
        return {"fr": fr, "peak": peak}

    mc = un.propagate(model, samples)
    lin = un.linearised(model, nominal, un.log_sd(samples))
    # the sampled sd has a relative error of about 1 / sqrt(2 n) = 0.5 %; curvature adds O(h^2)
    for out in ("fr", "peak"):
        assert lin.sd[out] == pytest.approx(mc.std_log(out), rel=0.03)
    assert sum(lin.shares("fr").values()) == pytest.approx(1.0)
    # a pure one-mass fr ~ sqrt(k) is log-linear: the first-order spread is exact
    s = un.uniform_samples({"k": (K_LO, K_HI)}, 5000, seed=8)
    lin1 = un.linearised(lambda k: {"f": fn_exact(k)}, {"k": 6.0e5}, un.log_sd(s))
    assert lin1.sd["f"] == pytest.approx(0.5 * np.std(np.log(s["k"]), ddof=1), rel=1e-6)


def test_resample_keeps_rows_together_and_is_seeded():
    draws = {"a": np.arange(50.0), "b": 10 * np.arange(50.0)}
    r = un.resample(draws, 1000, seed=1)
    assert np.array_equal(r["b"], 10 * r["a"])
    assert set(r["a"]) <= set(draws["a"])
    assert np.array_equal(un.resample(draws, 1000, seed=1)["a"], r["a"])


def test_combine_and_sample_axes():
    a = un.uniform_samples({"x": (1.0, 2.0)}, 10, seed=0)
    b = {"x": np.full(10, 3.0), "y": np.ones(10)}
    c = un.combine(a, b, how={"x": "multiply"})
    assert np.allclose(c["x"], 3 * a["x"]) and np.all(c["y"] == 1)
    grid = np.linspace(0, 1, 7)
    mc = un.propagate(lambda x: {"z": x * grid}, a, sample_axes=1)
    assert mc.outputs["z"].shape == (10, 7)
    lo, hi = mc.interval("z")
    assert lo.shape == (7,) and np.all(lo <= hi)


def test_convergence_shrinks_with_samples():
    def make(n):
        return un.uniform_samples({"k": (K_LO, K_HI)}, n, seed=9)

    model = lambda k: {"f": fn_exact(k)}  # noqa: E731
    assert un.convergence(make, model, 20_000)["f"] < 2 * quantile_tolerance(0.025, 20_000)


@pytest.mark.parametrize(
    "call, field",
    [
        (lambda: un.uniform_samples({"k": (2.0, 1.0)}, 10), "ranges['k']"),
        (lambda: un.uniform_samples({"k": (1.0, 2.0)}, 0), "n"),
        (lambda: un.uniform_samples({"k": (1.0, 2.0)}, 5, seed=-1), "seed"),
        (lambda: un.resample({"a": [1.0], "b": [1.0, 2.0]}, 5), "draws"),
        (lambda: un.propagate(lambda k: {"f": k}, {"k": np.ones((2, 2))}), "samples"),
        (lambda: un.propagate(lambda k: k, {"k": np.ones(3)}), "model"),
        (lambda: un.linearised(lambda k: {"f": k}, {"k": 1.0}, {"m": 0.1}), "sd"),
        (lambda: un.linearised(lambda k: {"f": k}, {"k": 1.0}, {"k": 0.1}, step=1.0), "step"),
        (
            lambda: un.propagate(lambda k: {"f": k}, {"k": np.ones(3)}).interval("f", 1.5),
            "confidence",
        ),
        (lambda: un.propagate(lambda k: {"f": k}, {"k": np.ones(3)}).interval("g"), "output"),
        (lambda: un.combine({"x": np.ones(2)}, {"x": np.ones(2)}), "how"),
    ],
)
def test_bad_input_names_the_field(call, field):
    with pytest.raises(ValueError, match=field.replace("[", r"\[").replace("]", r"\]")):
        call()
