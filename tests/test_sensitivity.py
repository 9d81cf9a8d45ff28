"""Normalised sensitivities against closed forms, exact scaling laws and a second method."""

import numpy as np
import pytest

import floorlib as fl
from floorlib.paper import sensitivity as sn

STIFF = ("Cra", "Cam", "Ccov")
DAMP = ("bra", "bam", "bcov")


@pytest.fixture(
    scope="module", params=[(1, "as_printed"), (2, "as_printed"), (2, "bench_corrected")]
)
def sens(request):
    variant, preset = request.param
    return sn.normalised_sensitivity(variant=variant, preset=preset, Era=6.0, mp=250.0)


def test_time_scaling_law(sens):
    """Stiffness x l^2 and damping x l scale every frequency by l and leave the peak alone."""
    s_fr, s_pk = sens.as_dict("fr"), sens.as_dict("peak")
    assert 2 * sum(s_fr[p] for p in STIFF) + sum(s_fr[p] for p in DAMP) == pytest.approx(
        1.0, abs=2e-4
    )
    assert 2 * sum(s_pk[p] for p in STIFF) + sum(s_pk[p] for p in DAMP) == pytest.approx(
        0.0, abs=2e-4
    )


def test_mass_scaling_law(sens):
    """Masses, stiffnesses and damping all x l: the equations of motion are unchanged."""
    every = ("rho_w", "rho_p", "mp") + STIFF + DAMP
    for out in ("fr", "peak"):
        s = sens.as_dict(out)
        assert sum(s[p] for p in every) == pytest.approx(0.0, abs=2e-4)


def test_area_and_product_identities(sens):
    s = sens.as_dict("fr")
    assert s["S"] == pytest.approx(0.0, abs=1e-5)  # every lumped value is proportional to S
    assert s["rho_w"] == pytest.approx(s["F"], abs=1e-5)  # eq. 2: only rho_w F enters
    assert s["rho_p"] == pytest.approx(s["d"], abs=1e-5)  # eq. 4: only d rho_p enters
    assert s["Era"] == pytest.approx(s["Cra"] + s["bra"], abs=1e-5)  # eq. 19-20
    # eq. 2-3: the beam mass goes as 1/sp, the strip membrane as a/sp
    assert s["sp"] == pytest.approx(-s["rho_w"] - s["a"], abs=1e-5)


def test_one_mass_closed_form():
    """A single mass on a spring-damper: fr = fn r_peak(zeta), zeta ~ b / sqrt(k m)."""
    m, k, zeta, h = 150.0, 6.0e5, 0.2, 1e-3

    def fr_of(k_, b_):
        return fl.resonance(fl.chain([m], [k_], [b_]), tol=1e-9)[0]

    b = 2 * zeta * np.sqrt(k * m)
    s_k = (np.log(fr_of(k * np.exp(h), b)) - np.log(fr_of(k * np.exp(-h), b))) / (2 * h)
    # analytic: fr = sqrt(k/m)/2pi * r(zeta), zeta = b / 2 sqrt(k m), d ln r / d ln zeta below
    r2 = (np.sqrt(1 + 8 * zeta**2) - 1) / (4 * zeta**2)
    dz = 1e-6
    r2p = (np.sqrt(1 + 8 * (zeta + dz) ** 2) - 1) / (4 * (zeta + dz) ** 2)
    dlnr_dlnz = 0.5 * (np.log(r2p) - np.log(r2)) / np.log((zeta + dz) / zeta)
    assert s_k == pytest.approx(0.5 - 0.5 * dlnr_dlnz, rel=1e-4)


@pytest.mark.parametrize("variant", [1, 2])
def test_energy_shares_equal_rayleigh_sensitivities(variant):
    """d ln w^2 / d ln k_i is the strain-energy share of link i (a second, independent method)."""
    floor = fl.paper_floor(variant=variant, Era=12.0, mp=300.0)
    strain, kinetic = sn.energy_shares(floor)
    assert strain.sum() == pytest.approx(1.0) and kinetic.sum() == pytest.approx(1.0)
    h = 1e-5
    w2 = lambda f: (2 * np.pi * fl.modes(f).natural_frequencies[0]) ** 2  # noqa: E731
    for i in range(floor.n):
        up, dn = floor.stiffness.copy(), floor.stiffness.copy()
        up[i] *= np.exp(h)
        dn[i] *= np.exp(-h)
        fd = (
            np.log(w2(fl.chain(floor.masses, up, floor.damping)))
            - np.log(w2(fl.chain(floor.masses, dn, floor.damping)))
        ) / (2 * h)
        assert fd == pytest.approx(strain[i], abs=1e-6)
        up, dn = floor.masses.copy(), floor.masses.copy()
        up[i] *= np.exp(h)
        dn[i] *= np.exp(-h)
        fd = (
            np.log(w2(fl.chain(up, floor.stiffness, floor.damping)))
            - np.log(w2(fl.chain(dn, floor.stiffness, floor.damping)))
        ) / (2 * h)
        assert fd == pytest.approx(-kinetic[i], abs=1e-6)


def test_sdof_frequency_is_the_one_mass_formula():
    floor = fl.paper_floor(variant=2, Era=4.0, mp=150.0)
    total = floor.masses.sum()
    k0 = 4.8e4 * 4.0 * 1.0
    assert sn.sdof_frequency(floor) == pytest.approx(np.sqrt(k0 / total) / (2 * np.pi), rel=1e-12)


def test_grid_sensitivity_matches_pointwise():
    mp = np.array([120.0, 400.0])
    grid = sn.normalised_sensitivity(variant=1, parameters=["mp", "Cra"], mp=mp)
    assert grid.fr.shape == (2, 2)
    for j, m in enumerate(mp):
        one = sn.normalised_sensitivity(variant=1, parameters=["mp", "Cra"], mp=m)
        np.testing.assert_allclose(grid.fr[:, j], one.fr, atol=1e-5)


def test_solve_parameter_hits_target():
    cra = sn.solve_parameter("Cra", 9.0, variant=2, Era=5.0, mp=200.0)
    fr, _ = fl.resonance(fl.paper_floor(variant=2, Cra=cra, Era=5.0, mp=200.0))
    assert fr == pytest.approx(9.0, abs=1e-3)
    assert np.isnan(sn.solve_parameter("Cra", 1e4, variant=2, bracket=(0.5, 2.0)))


def test_assumption_swings_bracket_nominal():
    out = sn.assumption_swings({"rho_p": (650.0, 750.0)}, variant=2)
    lo, hi = out["rho_p"]["fr"]
    assert lo > out["nominal"]["fr"] > hi  # heavier plywood, lower resonance


def test_bad_inputs():
    with pytest.raises(ValueError, match="parameters"):
        sn.normalised_sensitivity(parameters=["nope"])
    with pytest.raises(ValueError, match="step"):
        sn.normalised_sensitivity(step=0.0)
    with pytest.raises(ValueError, match="rho_w"):
        sn.assumption_swings({"rho_w": (600.0, 400.0)})
    with pytest.raises(ValueError, match="target"):
        sn.solve_parameter("Cra", -1.0)
    with pytest.raises(ValueError, match="mode"):
        sn.energy_shares(fl.paper_floor(variant=1), mode=3)
