"""The paper's uncertainty samples: ranges from the data, bench factors by hand, and the
temperature interval of the first resonance against a brute-force loop at the exact quantiles."""

import numpy as np
import pytest

import floorlib as fl
from floorlib import uncertainty as un
from floorlib.paper import uncertainty as pu

T1_TIMES = np.array([0.350, 0.437, 0.524, 0.611, 0.698])  # Table 1 as printed
T1_AMPS = np.array([7.50, 5.65, 3.50, 2.05, 1.20])


def test_ranges_contain_the_nominal_values():
    r = pu.load_ranges()
    nominal = fl.paper_floor().params
    assert set(r.ranges) == {"rho_w", "F", "sp", "rho_p"}
    for name, (lo, hi) in r.ranges.items():
        assert lo <= nominal[name] <= hi
    assert r.factors["temperature"] == ("Cra", 0.8, 1.5)  # section 2, ref. [3]: -20 % / +50 %
    assert "inference" in r.sources["temperature"]


def test_bad_range_file_names_the_field(tmp_path):
    text = pu.DEFAULT_PATH.read_text().replace("low: 450.0", "low: 510.0", 1)
    (tmp_path / "r.yml").write_text(text.replace("high: 550.0", "high: 520.0", 1))
    with pytest.raises(ValueError, match="ranges.rho_w"):
        pu.load_ranges(tmp_path / "r.yml")
    (tmp_path / "u.yml").write_text(
        pu.DEFAULT_PATH.read_text().replace("unit: kg/m^3", "unit: m", 1)
    )
    with pytest.raises(ValueError, match="rho_w"):
        pu.load_ranges(tmp_path / "u.yml")


def test_bench_factors_by_hand():
    b = pu.bench_factors(n_boot=2000, seed=1)
    span = T1_TIMES[-1] - T1_TIMES[0]
    # eq. 16: Cra ~ 1/T^2, T = span / 4 with each stamp rounded to 1 ms
    assert b["Cra"].min() >= (span / (span + 0.001)) ** 2 - 1e-12
    assert b["Cra"].max() <= (span / (span - 0.001)) ** 2 + 1e-12
    # eq. 18: bra ~ mean decrement / T; a resampled mean lies between the smallest and largest
    logs = np.log(T1_AMPS[:-1] / T1_AMPS[1:])
    assert b["bra"].min() >= logs.min() / logs.mean() * span / (span + 0.001) - 1e-12
    assert b["bra"].max() <= logs.max() / logs.mean() * span / (span - 0.001) + 1e-12
    assert np.median(b["bra"]) == pytest.approx(1.0, abs=0.03)
    for k in ("Cam", "bam"):
        assert np.median(b[k]) == pytest.approx(1.0, abs=0.03)


def test_temperature_interval_against_brute_force_quantiles():
    """Cra x c with c ~ U(0.8, 1.5): fr is monotone in Cra, so the q-quantile of fr is
    fl.resonance at Cra x (0.8 + 0.7 q); four standard errors of the sampled quantile."""
    n = 4000
    for preset in ("as_printed", "bench_corrected"):
        s = pu.paper_samples(2, preset, n=n, seed=2, sources=("temperature",), Era=4.0, mp=150.0)
        mc = un.propagate(pu.resonance_model(2, preset, Era=4.0, mp=150.0), s)
        cra = fl.paper_floor(variant=2, preset=preset).params["Cra"]
        for q, end in ((0.025, 0), (0.975, 1)):
            c = 0.8 + 0.7 * q
            exact = float(fl.resonance(fl.paper_floor(variant=2, preset=preset, Cra=c * cra))[0])
            tol = 4 * 0.5 * 0.7 * np.sqrt(q * (1 - q) / n) / c
            assert mc.interval("fr")[end] == pytest.approx(exact, rel=tol)


def test_all_sources_sample_inside_their_ranges():
    s = pu.paper_samples(1, "as_printed", n=500, seed=3)
    r = pu.load_ranges()
    for name, (lo, hi) in r.ranges.items():
        assert lo <= s[name].min() and s[name].max() <= hi
    assert 0.8 * 0.99 * 4.8e4 < s["Cra"].min() and s["Cra"].max() < 1.5 * 1.01 * 4.8e4
    assert {"bra", "Cam", "bam"} <= set(s)


def test_bad_sources():
    with pytest.raises(ValueError, match="sources"):
        pu.paper_samples(sources=("weather",))
