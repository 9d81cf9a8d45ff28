"""The inverse fit: its residual function against an independent dense solve, its recovery of a
design whose numbers are known, its reproducibility, and its notebook."""

from pathlib import Path

import numpy as np
import papermill as pm
import pytest
from dense_chain import first_peak, paper_chain
from notebook_runner import ROOT, execute, first_error

import floorlib as fl
from floorlib.paper import inverse as inv

P = fl.load_parameters().values()
KNOWN = np.array([1.2e5, 450.0, 1.5e8, 6.0, 14.0])  # Cra, bra, Cam, m_beams, m_plywood


def corners_by_hand(x):
    """fr and peak at the map's corners [Era (4, 20)] x [mp (100, 450)] by dense solve."""
    cra, bra, cam, mb, mpl = x
    fr, peak = np.zeros((2, 2)), np.zeros((2, 2))
    for i, era in enumerate((4.0, 20.0)):
        for j, mp in enumerate((100.0, 450.0)):
            m, k, b = paper_chain(
                cra, bra, cam, P["bam"], P["Ccov"], P["bcov"], mb, mpl, mp, era, P["a"], P["sp"]
            )
            fr[i, j], peak[i, j] = first_peak(m, k, b)
    return fr, peak


def targets_by_hand(x):
    """The six claims' values of the design x, computed without floorlib."""
    fr, peak = corners_by_hand(x)
    ratio = max(fr[1, 0] / fr[0, 0], fr[1, 1] / fr[0, 1])
    values = [fr[0, 0], fr[1, 0], fr[0, 1], fr[1, 1], ratio, peak.max()]
    return tuple(
        inv.ClaimTarget(c.name, v, c.tol, c.unit, c.text)
        for c, v in zip(inv.CLAIMS, values, strict=True)
    )


def test_targets_are_the_papers_numbers():
    t = {c.name: c.target for c in inv.CLAIMS}
    assert t == {
        "fr_empty_sparse": 15.0,
        "fr_empty_dense": 22.0,
        "fr_full_sparse": 8.0,
        "fr_full_dense": 12.0,
        "era_ratio": 2.25,
        "peak_max": 10.0,
    }
    # the print rule: whole Hz -> 0.5 Hz, "2.25" -> 0.5 %, "10" -> 0.5
    assert [c.tol for c in inv.CLAIMS] == pytest.approx([0.5] * 4 + [0.01125, 0.5])


def test_bounds_are_ordered_and_justified():
    for b in inv.BOUNDS:
        assert 0 < b.lo < b.hi and len(b.why) > 40, b.name
    # the absorber range holds both values the paper's bench gives, the printed and eq. 16's
    cra = inv.BOUNDS[0]
    assert cra.lo < 47710 and cra.hi > 4 * np.pi**2 * 146.5 / 0.087**2 / 4


def test_unit_box_round_trip_and_bad_input():
    u = inv.to_unit(KNOWN)
    assert np.all((u > 0) & (u < 1))
    assert inv.from_unit(u) == pytest.approx(KNOWN, rel=1e-12)
    with pytest.raises(ValueError, match="x = "):
        inv.to_unit([1.0, 2.0])
    with pytest.raises(ValueError, match="n_starts = 0"):
        inv.fit(n_starts=0)


def test_floor_grid_is_the_papers_floor():
    g = inv.floor_grid(KNOWN)
    ref = fl.paper_floor(
        variant=2,
        Cra=KNOWN[0],
        bra=KNOWN[1],
        Cam=KNOWN[2],
        rho_w=KNOWN[3] * P["sp"] / P["F"],
        rho_p=KNOWN[4] / P["d"],
        Era=np.array([4.0, 20.0])[:, None],
        mp=np.array([100.0, 450.0])[None, :],
    )
    for name in ("masses", "stiffness", "damping"):
        assert getattr(g, name) == pytest.approx(getattr(ref, name), rel=1e-12), name


def test_residuals_vanish_on_a_design_whose_numbers_are_known():
    """Targets computed from KNOWN by a dense solve and a brute-force peak search give zero
    residual at KNOWN (to a thousandth of a tolerance), and a finite one elsewhere."""
    claims = targets_by_hand(KNOWN)
    assert np.max(np.abs(inv.residuals(KNOWN, claims))) < 1e-3
    other = KNOWN * np.array([1.1, 1.0, 1.0, 1.0, 1.0])
    assert np.max(np.abs(inv.residuals(other, claims))) > 1.0  # 10 % stiffer: ~5 % higher fr


def test_fit_recovers_a_known_design():
    """Fitted to the numbers of KNOWN, the fit reaches zero residual and finds the absorber
    stiffness and damping, which the claims identify (the masses they barely see)."""
    claims = targets_by_hand(KNOWN)
    r = inv.fit(claims, n_starts=2, seed=0)
    assert r.cost < 1e-6
    assert r.x[0] == pytest.approx(KNOWN[0], rel=0.01)
    assert r.x[1] == pytest.approx(KNOWN[1], rel=0.02)


def test_fit_is_reproducible():
    """Same seed: the same optimum, bit for bit. Other starts: the same best cost within 1e-3
    (squared tolerances; the cost is about 66, so a relative 2e-5)."""
    a = inv.fit(n_starts=2, seed=0)
    b = inv.fit(n_starts=2, seed=0)
    c = inv.fit(n_starts=2, seed=1)
    assert np.array_equal(a.x, b.x) and a.cost == b.cost
    assert abs(a.cost - c.cost) < 1e-3
    assert not np.array_equal(a.starts, c.starts)


def test_era_ratio_and_a_ranges_span_conflict_by_brute_force():
    """Over random plausible designs (dense solve, no floorlib), Era 4 -> 20 raises the
    empty car's resonance by far more than the 22/15 = 1.47 of the paper's empty range: the
    15-22 Hz range and the 2.25 ratio cannot both describe Era 4-20; the fit agrees."""
    rng = np.random.default_rng(7)
    for u in rng.uniform(0, 1, size=(6, 5)):
        fr, _ = corners_by_hand(inv.from_unit(u))
        assert fr[1, 0] / fr[0, 0] > 1.9
    pair = inv.fit(which=(0, 1), n_starts=2, seed=0)
    assert np.max(np.abs(pair.residuals)) > 1


def test_jacobian_converges_with_the_step():
    """The central-difference Jacobian of the fit changes by under 1 % of its norm when the
    step is refined tenfold (a discretisation check)."""
    u = inv.to_unit(KNOWN)
    j1, j2 = inv.jacobian(u, h=1e-3), inv.jacobian(u, h=1e-4)
    assert np.linalg.norm(j1 - j2) < 0.01 * np.linalg.norm(j2)


def test_identifiability_names_the_masses():
    claims = targets_by_hand(KNOWN)
    r = inv.fit(claims, n_starts=1, seed=0)
    ident = inv.identifiability(r)
    assert ident["sensitivity"]["Cra"] > 10 * ident["sensitivity"]["m_plywood"]
    assert ident["rank"] < len(inv.BOUNDS)
    s = np.linalg.svd(r.jacobian, compute_uv=False)
    assert ident["singular_values"][: s.size] == pytest.approx(s)


# ----------------------------------------------------------------------------- notebook
NB = ROOT / "notebooks" / "inverse_fit.ipynb"


def test_notebook_default_parameters(tmp_path):
    g = execute(NB, tmp_path / "out.ipynb", tables_dir=str(tmp_path / "tables"))
    best = np.array([g[f"inv_best_{b.name}"] for b in inv.BOUNDS])
    fr, peak = corners_by_hand(best)  # the glued model values, recomputed without floorlib
    assert g["inv_model_fr_empty_sparse"] == pytest.approx(fr[0, 0], abs=1e-4)
    assert g["inv_model_fr_full_dense"] == pytest.approx(fr[1, 1], abs=1e-4)
    assert g["inv_model_peak_max"] == pytest.approx(peak.max(), rel=1e-5)
    assert g["inv_res_fr_empty_sparse"] == pytest.approx((fr[0, 0] - 15.0) / 0.5, abs=1e-3)
    assert g["inv_n_met"] < g["inv_n_claims"] == 6
    assert g["inv_n_conflicts"] >= 1 and g["inv_cost_spread"] < 1e-3
    assert (tmp_path / "tables" / "inverse_conflicts.csv").is_file()


def test_notebook_other_parameters(tmp_path):
    g = execute(
        NB, tmp_path / "out.ipynb", n_starts=2, seed=3, pair_starts=1, tables_dir=str(tmp_path)
    )
    assert g["inv_n_starts"] == 2 and 1 <= g["inv_rank"] <= g["inv_n_params"]


def test_notebook_bad_parameters(tmp_path):
    """Through a papermill kernel."""
    with pytest.raises(pm.PapermillExecutionError, match="n_starts"):
        execute(NB, tmp_path / "out.ipynb", tables_dir=str(tmp_path), n_starts=0)


@pytest.mark.parametrize(
    "params, name", [({"variant": 3}, "variant"), ({"pair_starts": 1.5}, "pair_starts")]
)
def test_notebook_more_bad_parameters(tmp_path, params, name):
    """The same check on the notebook's first cells run in process (no kernel start): the
    validation cell (cell 2, or 3 with papermill's injected cell) rejects the parameter."""
    error = first_error(NB, 3, tables_dir=str(tmp_path), **params)
    assert error.ename == "ValueError" and name in error.evalue


def test_manifest_and_toc_list_the_notebook():
    text = (ROOT / "book" / "manifest.yml").read_text()
    assert "template: notebooks/inverse_fit.ipynb" in text
    assert "build/notebooks/inverse_fit" in Path(ROOT / "_toc.yml").read_text()
