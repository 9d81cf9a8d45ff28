"""Scorecard machinery: status rules, claims-file validation, and computations against hand physics."""

import csv
import sys
from pathlib import Path

import numpy as np
import pytest

import floorlib as fl
from floorlib import bench
from floorlib.paper import scorecard as sc

ROOT = Path(__file__).resolve().parents[1]


# ----------------------------------------------------------------------------- status rules
@pytest.mark.parametrize(
    "paper, book, tol, status",
    [
        (2.25, 2.236, {"rel": 0.03}, "reproduced"),
        (2.25, 2.15, {"rel": 0.03}, "differs"),
        (406.0, 406.0, {"abs": 0.0}, "reproduced"),
        ((8.0, 22.0), (7.2, 22.9), {"abs": 1.0}, "reproduced"),
        ((8.0, 22.0), (3.1, 12.3), {"abs": 1.0}, "differs"),
        ((8.0, 22.0), (8.0, 23.5), {"abs": 1.0}, "differs"),  # one end out is enough
        ((1.0, None), 0.25, {"abs": 0.0}, "differs"),
        ((1.0, None), 1e6, {"abs": 0.0}, "reproduced"),
        ((None, 0.0), -0.02, {"abs": 0.05}, "reproduced"),
        ((None, 0.0), 0.04, {"abs": 0.05}, "reproduced"),
        ((None, 0.0), 0.06, {"abs": 0.05}, "differs"),
        ((5.0, 6.0), 5.5, {"abs": 0.0}, "reproduced"),
        (4.0, float("nan"), {"abs": 1.0}, "cannot be checked"),
        (4.0, None, {"abs": 1.0}, "cannot be checked"),
        # "up to 10" as a round figure: 7.5-12.5 rounds to 10 among 5, 10, 15
        (10.0, 12.14, {"rel": 0.25}, "reproduced"),
        (10.0, 6.2, {"rel": 0.25}, "differs"),
        (10.0, 12.6, {"rel": 0.25}, "differs"),
    ],
)
def test_compare_rules(paper, book, tol, status):
    assert sc.compare(paper, book, tol)[0] == status


def test_relative_tolerance_is_relative_to_each_end():
    # 10 % of 100 is 10, of 1000 is 100: the upper end may miss by more
    assert sc.compare((100.0, 1000.0), (109.0, 1090.0), {"rel": 0.1})[0] == "reproduced"
    assert sc.compare((100.0, 1000.0), (111.0, 1000.0), {"rel": 0.1})[0] == "differs"


def test_number_against_interval_is_an_error():
    with pytest.raises(ValueError, match="interval"):
        sc.compare(2.0, (1.0, 3.0), {"abs": 0.1})


def test_formatting():
    assert sc.format_value((8.0, 22.0), "Hz") == "8–22\u00a0Hz"
    assert sc.format_value(102715100.0, "N/m") == "1.027·10⁸\u00a0N/m"
    assert sc.format_value(190835.0, "N*s/m") == "190\u202f835\u00a0N·s/m"
    assert sc.format_value((None, 0.0), "-") == "≤ 0"
    assert sc.format_value(0.0005, "s") == "0.0005\u00a0s"
    assert sc.tolerance_text({"rel": 0.005}) == "± 0.5 %"
    assert sc.tolerance_text({"abs": 0.0}) == "exact"
    assert sc.tolerance_text({"abs": 5.0}, "% of the peak", paper=0.0) == "≤ 5 %"


# ----------------------------------------------------------------------------- claims file
def test_claims_file_is_complete():
    claims = sc.load_claims()
    ids = [c.id for c in claims]
    assert len(ids) == len(set(ids)) >= 35
    where = " ".join(c.where for c in claims).lower()
    for place in ("abstract", "section 6", "conclusion", "table 1", "table 2", "fig. 6", "eq. 13"):
        assert place in where
    for c in claims:
        assert c.claim and c.quote
        assert c.compute == sc.CANNOT or c.compute in sc.COMPUTE
        assert c.compute != sc.CANNOT or c.reason
        assert c.compute == sc.CANNOT or c.why, f"{c.id}: a tolerance needs its reason"


BAD = {
    "missing quote": "claims:\n  - {id: a, claim: c, where: x, unit: Hz, paper: 1, tolerance: {abs: 1}, why: w, compute: peak_max}\n",
    "missing claim": "claims:\n  - {id: a, quote: q, where: x, unit: Hz, paper: 1, tolerance: {abs: 1}, why: w, compute: peak_max}\n",
    "missing why": "claims:\n  - {id: a, claim: c, quote: q, where: x, unit: Hz, paper: 1, tolerance: {abs: 1}, compute: peak_max}\n",
    "unknown function": "claims:\n  - {id: a, claim: c, quote: q, where: x, unit: Hz, paper: 1, tolerance: {abs: 1}, why: w, compute: nope}\n",
    "bad tolerance": "claims:\n  - {id: a, claim: c, quote: q, where: x, unit: Hz, paper: 1, tolerance: {pct: 1}, why: w, compute: peak_max}\n",
    "negative tolerance": "claims:\n  - {id: a, claim: c, quote: q, where: x, unit: Hz, paper: 1, tolerance: {abs: -1}, why: w, compute: peak_max}\n",
    "reversed interval": "claims:\n  - {id: a, claim: c, quote: q, where: x, unit: Hz, paper: [3, 1], tolerance: {abs: 1}, why: w, compute: peak_max}\n",
    "text value": "claims:\n  - {id: a, claim: c, quote: q, where: x, unit: Hz, paper: many, tolerance: {abs: 1}, why: w, compute: peak_max}\n",
    "no reason": "claims:\n  - {id: a, claim: c, quote: q, where: x, unit: Hz, compute: cannot be checked}\n",
    "duplicate": "claims:\n  - {id: a, claim: c, quote: q, where: x, unit: Hz, paper: 1, tolerance: {abs: 1}, why: w, compute: peak_max}\n"
    "  - {id: a, claim: c, quote: q, where: x, unit: Hz, paper: 1, tolerance: {abs: 1}, why: w, compute: peak_max}\n",
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_claims_file(tmp_path, case):
    p = tmp_path / "claims.yml"
    p.write_text(BAD[case])
    with pytest.raises(ValueError, match="claim a"):
        sc.load_claims(p)


def test_statuses_come_from_tolerances(tmp_path):
    """The same computed value is reproduced or not depending only on the tolerance."""
    p = tmp_path / "claims.yml"
    row = "  - {{id: {i}, claim: c, quote: q, where: x, unit: '-', paper: 2.25, tolerance: {{rel: {t}}}, why: w, compute: era_ratio}}\n"
    p.write_text("claims:\n" + row.format(i="tight", t=0.001) + row.format(i="loose", t=0.5))
    rows = sc.evaluate(sc.load_claims(p), presets=("as_printed",))
    assert [r["status (as_printed)"] for r in rows] == ["differs", "reproduced"]


# ----------------------------------------------------------------------------- bench
def value(name, preset="as_printed"):
    r = sc.COMPUTE[name](preset)
    return r.value if isinstance(r, sc.Computed) else r


def test_bench_table1_by_hand():
    m, T, n = 146.5, 0.087, 4  # Table 1 header and printed period
    assert value("t1_period") == pytest.approx((0.698 - 0.350) / 4, rel=1e-12)
    assert value("t1_stiffness_n") == pytest.approx(4 * np.pi**2 * m / T**2, rel=1e-9)
    assert value("t1_stiffness_one") == pytest.approx(4 * np.pi**2 * m / T**2 / n, rel=1e-9)
    assert value("t1_ratio1") == pytest.approx(7.50 / 5.65, rel=1e-12)
    # the paper's delta: ln of the mean of its four printed ratios
    delta_paper = np.log(np.mean([1.45, 1.61, 1.71, 1.71]))
    assert value("t1_log_decrement_ratios") == pytest.approx(delta_paper, rel=1e-12)
    assert value("t1_damping_n") == pytest.approx(2 * m * delta_paper / T, rel=1e-9)
    assert value("t1_damping_one") == pytest.approx(2 * m * delta_paper / (n * T), rel=1e-9)
    # the delta of the printed amplitudes: first and last amplitude, four intervals
    delta_amp = np.log(7.50 / 1.20) / 4
    assert value("t1_log_decrement_amplitudes") == pytest.approx(delta_amp, rel=1e-12)
    assert value("t1_damping_one_amplitudes") == pytest.approx(
        2 * m * delta_amp / (n * T), rel=1e-9
    )


def test_bench_table2_by_hand():
    m, T, delta, area = 146.7, 0.008, 0.072, 0.5 * 0.5  # printed summary values, sample area
    assert value("t2_stiffness") == pytest.approx(4 * np.pi**2 * m / T**2, rel=1e-9)
    assert value("t2_damping") == pytest.approx(2 * m * delta / T, rel=1e-9)
    assert value("membrane_specific_stiffness") == pytest.approx(
        4 * np.pi**2 * m / T**2 / area, rel=1e-9
    )
    assert value("membrane_specific_damping") == pytest.approx(2 * m * delta / T / area, rel=1e-9)
    assert value("t2_period_stamps") == pytest.approx((0.281 - 0.203) / 9, rel=1e-12)
    assert value("t2_period_row") == pytest.approx(0.081 / 10, rel=1e-12)


# which printed number of data/bench_printed.csv each bench claim checks
PRINTED_KEY = {
    "T1-delta": "t1_log_decrement",
    "T1-delta-amp": "t1_log_decrement",
    "T1-T": "t1_period",
    "T1-C4": "t1_stiffness_n",
    "T1-C1": "t1_stiffness_one",
    "T1-B4": "t1_damping_n",
    "T1-B1": "t1_damping_one",
    "T1-B1-amp": "t1_damping_one",
    "T2-delta": "t2_log_decrement",
    "T2-T": "t2_period",
    "T2-T-row": "t2_period",
    "T2-C": "t2_stiffness",
    "T2-B": "t2_damping",
    "C2-Cra": "concl_cra",
    "C2-bra": "concl_bra",
    "C2-Cam": "concl_cam",
    "C2-bam": "concl_bam",
    "F6-Cra": "fig6_cra",
    "F6-bra": "fig6_bra",
    "F6-Cam": "fig6_cam",
    "F6-bam": "fig6_bam",
}


def test_bench_claims_use_the_bench_chapters_rule():
    """Every bench number gets the status the bench chapter gives it (fl.bench.printed_agrees:
    half a unit of the last printed digit or 0.5 %), and the values the chapter glues."""
    printed = bench.load_printed(ROOT / "data" / "bench_printed.csv")
    rows = {r["id"]: r for r in sc.evaluate(presets=("as_printed",))}
    claims = {c.id: c for c in sc.load_claims()}
    for cid, key in PRINTED_KEY.items():
        v = rows[cid]["value (as_printed)"]
        agrees = bench.printed_agrees(printed[key]["text"], v)
        assert rows[cid]["status (as_printed)"] == ("reproduced" if agrees else "differs"), cid
        assert claims[cid].paper == pytest.approx(printed[key]["value"]), cid
    # the arithmetic from the printed delta agrees, the delta of the printed amplitudes does not
    assert rows["T1-B1"]["status (as_printed)"] == "reproduced"
    assert rows["T1-B1-amp"]["status (as_printed)"] == "differs"
    assert rows["C2-bra"]["status (as_printed)"] == "reproduced"


def test_bench_corrected_preset_is_the_scorecards_bench_values():
    """The bench-corrected parameter set holds the values the scorecard recomputes."""
    floor = fl.paper_floor(variant=2, preset="bench_corrected")
    for name, fn in (
        ("Cra", "t1_stiffness_one"),
        ("bra", "t1_damping_one"),
        ("Cam", "membrane_specific_stiffness"),
        ("bam", "membrane_specific_damping"),
    ):
        assert float(floor.params[name]) == pytest.approx(value(fn), rel=0.005), name


# ----------------------------------------------------------------------------- eq. 13
def eq13_rows():
    with open(ROOT / "data" / "eq13_printed.csv", newline="") as fh:
        return list(csv.DictReader(line for line in fh if not line.startswith("#")))


def test_eq13_transcription_matches_the_derivation_chapters():
    """Two independent transcriptions of the printed eq. 13 agree term by term."""
    sp = pytest.importorskip("sympy")
    sys.path.insert(0, str(ROOT / "derivation"))
    try:
        import lagrange_chain as lc
    finally:
        sys.path.pop(0)
    ch = lc.paper_chain(2)
    printed = lc.paper_eq13(ch)
    coords = dict(zip(["y3", "y51", "y52", "yp"], ch.coords, strict=True))
    coords["yo"] = ch.base
    names = {f"C{k}": C for k, C in zip("2467", ch.stiffness, strict=True)}
    names |= {f"b{k}": b for k, b in zip("2467", ch.damping, strict=True)}
    rows = eq13_rows()
    for i, key in enumerate(["y3", "y51", "y52", "yp"]):
        numerator = sp.expand(printed[i][1] * ch.masses[i])
        mine = [r for r in rows if r["row"] == key]
        total = 0
        for r in mine:
            var = coords[r["variable"].removeprefix("d")]
            var = sp.diff(var, lc.t) if r["variable"].startswith("d") else var
            coefficient = sp.sympify(r["coefficient"], locals=names)
            assert sp.expand(numerator.coeff(var) - coefficient) == 0, r
            total += coefficient * var
        assert sp.expand(numerator - total) == 0, key  # no printed term left out


def test_eq13_signs_against_newton(tmp_path):
    """Newton for the top mass: m_p y_p'' = -C7 (y_p - y_52) - b7 (y_p' - y_52'): the printed
    row has the opposite sign; every printed term does, and flipping them all makes them agree."""
    rows = eq13_rows()
    top = {r["variable"]: r["coefficient"] for r in rows if r["row"] == "yp"}
    assert top == {"dyp": "b7", "dy52": "-b7", "yp": "C7", "y52": "-C7"}
    rng = np.random.default_rng(5)
    floor = fl.chain(rng.uniform(1, 10, 4), rng.uniform(1e3, 1e5, 4), rng.uniform(1, 100, 4))
    # the paper's eq. 10 gives both sheets one mass m5
    floor = fl.chain(floor.masses[[0, 1, 1, 3]], floor.stiffness, floor.damping)
    r = sc.eq13_terms(floor)
    assert (r["terms"], r["agree"], r["opposite"], r["other"]) == (22, 0, 22, 0)
    assert r["divisors_agree"]
    flipped = tmp_path / "eq13.csv"
    with open(flipped, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=["row", "divisor", "variable", "coefficient"])
        w.writeheader()
        for row in rows:
            c = row["coefficient"]
            c = c[1:] if c.startswith("-") else "-" + c.replace("+", "-")
            w.writerow({**row, "coefficient": c.replace("--", "")})
    r = sc.eq13_terms(floor, flipped)
    assert (r["agree"], r["opposite"], r["other"]) == (22, 0, 0)


# ----------------------------------------------------------------------------- responses
def test_range_miss_by_hand():
    assert float(sc.range_miss(3.0, 2.7, 4.0)) == 0.0
    assert float(sc.range_miss(2.0, 2.7, 4.0)) == pytest.approx(0.7 / 2.7)
    assert float(sc.range_miss(5.0, 2.7, 4.0)) == pytest.approx(0.25)
    assert float(sc.joint_miss(3.0, 7.0)) == 0.0
    assert float(sc.joint_miss(3.0, 5.4)) == pytest.approx(0.1)


@pytest.mark.parametrize("preset", ["as_printed", "bench_corrected"])
def test_steady_reading_misses_both_ranges_by_a_fifth(preset):
    """In the steady state both reductions are one number R (a = -w^2 y at every mass). R within 4
    (1 + m) and above 6 (1 - m) needs m >= 1/5, reached at R = 4.8; R(f) rises continuously from
    below 1 at resonance to far above 9 at 100 Hz, so it passes 4.8: the nearest miss is 20 %."""
    r = sc.reductions_steady(preset)
    assert r.value == pytest.approx(20.0, abs=0.1)
    assert sc.status_of("R-reduce-steady", preset) == "differs"


def test_peak_reading_against_numerical_integration():
    """Integrated numerically from rest (solve_ivp, not the closed form the scorecard uses), the
    surface peaks at 20 Hz are reduced 2.7-4 times (displacement) and 6-9 times (acceleration);
    at 10 Hz the start-up transient makes the surface move more than the base."""
    floor = fl.paper_floor(variant=2, Era=4.0, mp=150.0)
    for f, both in ((20.0, True), (10.0, False)):
        r = fl.simulate(floor, f, Y0=1e-3, t_end=2.0)
        disp = 1e-3 / np.max(np.abs(r.y[:, -1]))
        acc = (2 * np.pi * f) ** 2 * 1e-3 / np.max(np.abs(r.a[:, -1]))
        assert bool(2.7 <= disp <= 4.0 and 6.0 <= acc <= 9.0) == both, (f, disp, acc)
    assert sc.reductions_peak("as_printed").value == 0.0
    assert sc.status_of("R-reduce-peak", "as_printed") == "reproduced"


def surface_and_plywood_by_dense_solve(floor, f):
    """|Y_i/Y_0| of every mass from Newton's law, (C + j w B - w^2 M) Y = c0 + j w b0, dense."""
    m, k, b = floor.masses, floor.stiffness, floor.damping
    n = m.size
    M, B, C = np.diag(m), np.zeros((n, n)), np.zeros((n, n))
    for i in range(n):  # link i joins mass i-1 (the base for i = 0) to mass i
        for K, x in ((C, k[i]), (B, b[i])):
            K[i, i] += x
            if i > 0:
                K[i - 1, i - 1] += x
                K[i, i - 1] -= x
                K[i - 1, i] -= x
    rhs = np.zeros(n, complex)
    out = []
    for w in 2 * np.pi * np.asarray(f):
        rhs[0] = k[0] + 1j * w * b[0]
        out.append(np.abs(np.linalg.solve(C + 1j * w * B - w**2 * M, rhs)))
    return np.array(out)


def test_plywood_metric_against_a_dense_solve():
    floor = fl.paper_floor(variant=2, Era=4.0, mp=150.0)
    f = np.geomspace(1.0, 100.0, 300)
    H = surface_and_plywood_by_dense_solve(floor, f)
    r = sc.plywood_metric(floor, f)
    assert r["of_peak"] == pytest.approx(np.max(np.abs(H[:, 2] - H[:, 1])) / H[:, 1].max(), 1e-9)
    # what the two metrics say: practically identical on the figure, not relative at 100 Hz
    assert r["of_peak"] < 0.01 and r["rel"] > 1 and r["f_rel"] == pytest.approx(100.0)
    assert max(r["gain_at_f_rel"], r["gain_j_at_f_rel"]) < 0.02


def test_plywood_metric_limits():
    """A rigid membrane layer glues the sheets together; a soft one lets them part."""
    base = fl.paper_floor(variant=2, Era=4.0, mp=150.0)
    f = np.geomspace(1.0, 100.0, 300)
    for scale, check in ((1e4, lambda x: x < 1e-5), (1e-4, lambda x: x > 0.5)):
        k = base.stiffness.copy()
        k[2] *= scale
        assert check(sc.plywood_metric(fl.chain(base.masses, k, base.damping), f)["of_peak"])


def test_peak_max_near_the_one_mass_peak():
    """The largest peak is at Era = 4, mp = 450: the floor bouncing on its absorbers, one mass
    with damping ratio zeta = beta_2 / (2 sqrt(C_2 M)) and peak sqrt(1 + 4 zeta^2) / (2 zeta)."""
    for preset in ("as_printed", "bench_corrected"):
        floor = fl.paper_floor(variant=2, preset=preset, Era=4.0, mp=450.0)
        zeta = floor.damping[0] / (2 * np.sqrt(floor.stiffness[0] * floor.masses.sum()))
        one_mass = np.sqrt(1 + 4 * zeta**2) / (2 * zeta)
        assert value("peak_max", preset) == pytest.approx(one_mass, rel=0.03), preset
    assert sc.status_of("R-peak-10", "as_printed") == "differs"
    assert sc.status_of("R-peak-10", "bench_corrected") == "reproduced"


def test_map_range_at_the_corners():
    """fr rises with Era and falls with mp: the extremes sit at the map's corners."""
    lo, hi = sc.fr_range_map("as_printed")
    fr_lo, _ = fl.resonance(fl.paper_floor(variant=2, Era=4.0, mp=450.0))
    fr_hi, _ = fl.resonance(fl.paper_floor(variant=2, Era=20.0, mp=100.0))
    assert lo == pytest.approx(fr_lo, abs=1e-3) and hi == pytest.approx(fr_hi, abs=1e-3)


def test_era_ratio_near_sqrt5_for_the_one_mass_picture():
    # the absorbers carry ~95-99 % of the first mode's strain energy: close to sqrt(5), below it
    # because the damping ratio grows as sqrt(Era) and pulls the damped peak down
    r = value("era_ratio")
    assert 1.9 < r < np.sqrt(5)


def test_evaluate_has_both_presets_and_notes():
    rows = sc.evaluate()
    assert {"status (as_printed)", "status (bench_corrected)", "note", "claim"} <= set(rows[0])
    statuses = {r["status (as_printed)"] for r in rows}
    assert statuses <= {"reproduced", "differs", "cannot be checked"}
    notes = {r["id"]: r["note"] for r in rows}
    assert notes["R-peak-10"] == "reproduced only with the bench-corrected absorber stiffness"
