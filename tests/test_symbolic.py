"""floorlib's numeric chain against the independent SymPy derivation (derivation/lagrange_chain.py).

The SymPy side starts from the energies (paper eq. 10-12), applies Lagrange's equation (eq. 8)
and gets the matrices and the transfer functions by algebra (Cramer's rule on general
determinants, or the chain's continuant recursion, which is checked against Cramer). floorlib
assembles the matrices directly and computes the response with its own recursion. They must
agree to 1e-10 relative at many seeded random parameter points; and the comparison must fail
when floorlib's assembly is perturbed.
"""

import numpy as np
import pytest

import floorlib as fl
from derivation import lagrange_chain as lc

RTOL = 1e-10
N_POINTS = 25
FREQS = np.concatenate([[0.0], np.logspace(-1, 3, 41)])  # Hz


def random_chain(rng, n):
    """Masses 1-500 kg, stiffness 1e4-1e8 N/m, damping 1e2-1e4 N s/m, log-uniform."""
    m = 10 ** rng.uniform(0, np.log10(500), n)
    k = 10 ** rng.uniform(4, 8, n)
    b = 10 ** rng.uniform(2, 4, n)
    return m, k, b


def rel_err(a, b):
    """Largest elementwise |a - b| / |b| (with |b| = 0 compared absolutely)."""
    a, b = np.asarray(a), np.asarray(b)
    scale = np.where(np.abs(b) > 0, np.abs(b), 1.0)
    return float(np.max(np.abs(a - b) / scale))


@pytest.fixture(scope="module")
def symbolic():
    """Lambdified SymPy matrices and transfer functions for chains of 3, 4 and 6 masses.

    The transfer functions come from the chain's continuant recursion (milliseconds), which
    ``test_continuant_equals_cramer_*`` proves equal to Cramer's rule on the general
    determinants: exactly (symbolic difference zero) at n = 3, numerically at n = 4. (Before,
    this fixture built Cramer's forms for n = 3 and 4 itself, and the n = 4 test built them
    again: 2.4 s of SymPy each on this machine.)
    """
    out = {}
    for n in (3, 4, 6):
        ch = lc.build_chain(n)
        out[n] = (lc.numeric_matrices(ch), lc.numeric_transfer(ch, method="continuant"))
    return out


def mismatch(floor, mats_fn, tf_fn):
    """Largest relative difference floorlib vs SymPy over matrices and transmissibility."""
    m, k, b = floor.masses, floor.stiffness, floor.damping
    sym_mats = mats_fn(m, k, b)
    num_mats = fl.model.chain_matrices(floor)
    err = max(rel_err(x, y) for x, y in zip(num_mats, sym_mats, strict=True))
    H_sym = tf_fn(2j * np.pi * FREQS, m, k, b)
    for engine in ("numpy", "auto"):
        err = max(err, rel_err(fl.transmissibility(floor, FREQS, engine=engine), H_sym))
    err = max(err, rel_err(fl.transmissibility_dense(floor, FREQS), H_sym))
    return err


@pytest.mark.parametrize("n", [3, 4, 6])
def test_random_chains_match_sympy(symbolic, n):
    rng = np.random.default_rng(20250226 + n)
    mats_fn, tf_fn = symbolic[n]
    worst = 0.0
    for _ in range(N_POINTS):
        floor = fl.chain(*random_chain(rng, n))
        worst = max(worst, mismatch(floor, mats_fn, tf_fn))
    assert worst < RTOL, f"n = {n}: floorlib differs from the SymPy derivation by {worst:.2e}"


@pytest.mark.parametrize("variant", [1, 2])
def test_paper_floor_matches_sympy_in_paper_names(variant):
    """The paper's variants, in the paper's own symbols (m_3, m_5, m_p; C_2, C_4, C_6, C_7)."""
    ch = lc.paper_chain(variant)  # variant 2: both plywood layers share m_5 (eq. 10)
    mats_fn, tf_fn = lc.numeric_matrices(ch), lc.numeric_transfer(ch)
    rng = np.random.default_rng(13 + variant)
    worst = 0.0
    for _ in range(10):
        floor = fl.paper_floor(
            variant=variant,
            Era=rng.uniform(4, 20),
            mp=rng.uniform(100, 450),
            Cam=10 ** rng.uniform(7, 9),
            Cra=10 ** rng.uniform(4, 5),
        )
        if variant == 2:  # eq. 10: one m_5 for both sheets (else _as_params raises)
            assert floor.masses[1] == floor.masses[2]
        worst = max(worst, mismatch(floor, mats_fn, tf_fn))
    assert worst < RTOL, f"variant {variant}: floorlib differs from SymPy by {worst:.2e}"


def test_continuant_equals_cramer_exactly():
    """At n = 3 the continuant's transfer functions are Cramer's, term for term (no simplify:
    the numerator of the difference, brought over one denominator and expanded, is 0)."""
    ch = lc.build_chain(3)
    cramer = lc.transfer_functions(ch, method="cramer")
    continuant = lc.transfer_functions(ch, method="continuant")
    for a, b in zip(cramer, continuant, strict=True):
        assert lc.sp.expand(lc.sp.numer(lc.sp.together(a - b))) == 0


def test_continuant_equals_cramer_numerically():
    """The fast closed form used for every chain in these tests equals general Cramer algebra."""
    ch = lc.build_chain(4)
    a = lc.numeric_transfer(ch, method="cramer")
    c = lc.numeric_transfer(ch, method="continuant")
    rng = np.random.default_rng(7)
    for _ in range(10):
        m, k, b = random_chain(rng, 4)
        s = 2j * np.pi * FREQS
        assert rel_err(c(s, m, k, b), a(s, m, k, b)) < 1e-12


def test_static_limit_and_roll_off_from_the_algebra():
    """H_i(0) = 1 and H_i ~ prod(beta_k) / prod(m_k) / s^i at high frequency (-20 i dB/dec)."""
    ch = lc.build_chain(4)
    H = lc.transfer_functions(ch, method="continuant")
    for i, h in enumerate(H):
        assert lc.sp.simplify(h.subs(lc.s, 0)) == 1
        lead = lc.sp.limit(h * lc.s ** (i + 1), lc.s, lc.sp.oo)
        expect = lc.sp.Mul(*ch.damping[: i + 1]) / lc.sp.Mul(*ch.masses[: i + 1])
        assert lc.sp.simplify(lead - expect) == 0


# --- the comparison can fail: perturb floorlib's assembly and it must be caught -------------


def _bad_tridiagonal_sign(links):
    """floorlib.model.tridiagonal with the off-diagonal sign flipped."""
    n = links.shape[-1]
    out = np.zeros(links.shape + (n,), dtype=links.dtype)
    idx = np.arange(n)
    above = np.zeros_like(links)
    above[..., :-1] = links[..., 1:]
    out[..., idx, idx] = links + above
    out[..., idx[:-1], idx[1:]] = +links[..., 1:]
    out[..., idx[1:], idx[:-1]] = +links[..., 1:]
    return out


def _bad_tridiagonal_diagonal(links):
    """floorlib.model.tridiagonal forgetting the link above each mass on the diagonal."""
    n = links.shape[-1]
    out = np.zeros(links.shape + (n,), dtype=links.dtype)
    idx = np.arange(n)
    out[..., idx, idx] = links
    out[..., idx[:-1], idx[1:]] = -links[..., 1:]
    out[..., idx[1:], idx[:-1]] = -links[..., 1:]
    return out


@pytest.mark.parametrize("bad", [_bad_tridiagonal_sign, _bad_tridiagonal_diagonal])
def test_perturbed_matrix_assembly_is_caught(symbolic, monkeypatch, bad):
    rng = np.random.default_rng(99)
    mats_fn, tf_fn = symbolic[4]
    floor = fl.chain(*random_chain(rng, 4))
    assert mismatch(floor, mats_fn, tf_fn) < RTOL
    monkeypatch.setattr(fl.model, "tridiagonal", bad)
    assert mismatch(floor, mats_fn, tf_fn) > 1e-3


def test_perturbed_response_kernels_are_caught(symbolic, monkeypatch):
    """A 1e-7 relative error in the stiffness the response kernels see is far above 1e-10."""
    rng = np.random.default_rng(5)
    mats_fn, tf_fn = symbolic[3]
    floor = fl.chain(*random_chain(rng, 3))
    H_sym = tf_fn(2j * np.pi * FREQS, floor.masses, floor.stiffness, floor.damping)
    good_ratios, good_flat = fl.response.chain_ratios, fl.response._flat_chain

    def bad_ratios(m, k, b, w):  # the damper of every link with the wrong sign
        return good_ratios(m, k, -b, w)

    def bad_flat(floor_):
        m, kinv, tau = good_flat(floor_)
        return m, kinv * (1 + 1e-7), tau

    monkeypatch.setattr(fl.response, "chain_ratios", bad_ratios)
    monkeypatch.setattr(fl.response, "_flat_chain", bad_flat)
    assert rel_err(fl.transmissibility(floor, FREQS, engine="numpy"), H_sym) > 1e-3
    assert rel_err(fl.transmissibility(floor, FREQS, engine="auto"), H_sym) > 1e-8


def test_paper_eq13_is_lagrange_with_every_sign_flipped():
    """The printed eq. 13 is the negative of Lagrange's accelerations, term by term."""
    ch = lc.paper_chain(2)
    derived = lc.cauchy_form(ch)
    printed = lc.paper_eq13(ch)
    for (qdd_d, rhs_d), (qdd_p, rhs_p) in zip(derived, printed, strict=True):
        assert qdd_d == qdd_p
        assert lc.sp.expand(rhs_d + rhs_p) == 0
        assert lc.sp.expand(rhs_d - rhs_p) != 0


def test_bad_chain_input_is_a_clear_error():
    with pytest.raises(ValueError, match="n: got 0"):
        lc.build_chain(0)
    with pytest.raises(ValueError, match="variant: got 3"):
        lc.paper_chain(3)
    f = lc.numeric_matrices(lc.paper_chain(2))
    with pytest.raises(ValueError, match="one symbol"):
        f([5.0, 14.0, 15.0, 150.0], [1.0] * 4, [1.0] * 4)
