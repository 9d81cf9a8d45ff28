"""The parameter checks name the parameter, the value and what was expected, and let good values through."""

import doctest
import math
import re

import numpy as np
import pytest

import floorlib as fl
from floorlib.book import checks


def message(call, *args, **kwargs) -> str:
    with pytest.raises(ValueError) as info:
        call(*args, **kwargs)
    return str(info.value)


# --- numbers -----------------------------------------------------------------------------------


@pytest.mark.parametrize("value", [150, 150.0, np.float64(150.0), np.int64(150)])
def test_positive_accepts_numbers_and_returns_nothing(value):
    assert checks.check_positive("mp", value, "kg/m^2") is None  # a validation cell shows no output


@pytest.mark.parametrize("value", [0, -10.0, math.nan, math.inf, "150", None, True, [1.0]])
def test_positive_rejects(value):
    text = message(checks.check_positive, "mp", value, "kg/m^2")
    assert text.startswith(f"mp = {value!r}: expected a positive number [kg/m^2]")


def test_nonnegative_allows_zero_only_from_above():
    assert checks.check_nonnegative("band_halfwidth", 0, "Hz") is None
    text = message(checks.check_nonnegative, "band_halfwidth", -1.0, "Hz")
    assert text == "band_halfwidth = -1.0: expected a number >= 0 [Hz]"


def test_number_bounds_open_and_closed():
    assert checks.check_number("noise", 0.0, low=0.0, high=0.1, high_open=True) is None
    text = message(checks.check_number, "noise", 0.1, low=0.0, high=0.1, high_open=True)
    assert text == "noise = 0.1: expected a number in [0, 0.1)"
    text = message(
        checks.check_number, "step", 0.0, low=0.0, high=0.2, low_open=True, high_open=True
    )
    assert text == "step = 0.0: expected a number in (0, 0.2)"
    assert "expected a number > 0" in message(checks.check_number, "x", 0, low=0, low_open=True)
    assert "expected a number <= 1" in message(checks.check_number, "x", 2, high=1)
    assert "expected a finite number" in message(checks.check_number, "x", math.nan)


def test_integer_rejects_floats_and_bools():
    assert checks.check_integer("n_grid", np.int64(61), low=5, high=401) is None
    for bad in (61.0, True, "61"):
        assert "n_grid" in message(checks.check_integer, "n_grid", bad, low=5, high=401)
    assert message(checks.check_integer, "n_grid", 3, low=5, high=401) == (
        "n_grid = 3: expected an integer in [5, 401]"
    )
    assert message(checks.check_integer, "points", 10, low=50) == (
        "points = 10: expected an integer >= 50"
    )


# --- choices, ranges, lists --------------------------------------------------------------------


def test_choice():
    assert checks.check_choice("scale", "semilogx", ("loglog", "semilogx")) is None
    text = message(checks.check_choice, "scale", "polar", ("loglog", "semilogx"))
    assert text == "scale = 'polar': expected one of 'loglog', 'semilogx'"
    # True == 1 in Python, but a bool is not the option 1; an array is no option at all
    assert "variant" in message(checks.check_choice, "variant", True, [1, 2])
    assert "x" in message(checks.check_choice, "x", np.array([1, 2]), [1, 2])


def test_range_names_both_ends():
    assert checks.check_range("mp_min", 100, "mp_max", 450.0, "kg/m^2") is None
    text = message(checks.check_range, "Era_min", 30.0, "Era_max", 20.0, "1/m^2")
    assert text == "Era_min = 30.0: expected a value below Era_max = 20.0 [1/m^2]"
    assert "f_min = 5.0" in message(checks.check_range, "f_min", 5.0, "f_max", 5.0)
    assert checks.check_range("hot", 1.0, "cold", 1.0, strict=False) is None
    assert "at most cold" in message(checks.check_range, "hot", 2.0, "cold", 1.0, strict=False)
    # each end is checked as a number first, and that message names the end at fault
    assert message(checks.check_range, "mp_min", -100.0, "mp_max", 450.0).startswith(
        "mp_min = -100.0"
    )
    assert message(checks.check_range, "mp_min", 100.0, "mp_max", "x").startswith("mp_max = 'x'")
    assert checks.check_range("lo", -1.0, "hi", 1.0, positive=False) is None
    assert "lo = 'x'" in message(checks.check_range, "lo", "x", "hi", 1.0, positive=False)


def test_interval_and_sequence():
    assert checks.check_interval("mp_range", (100, 450), "kg/m^2") is None
    for bad in ([300.0, 100.0], [100.0], [0.0, 1.0], "1,2", [1.0, math.nan], [True, 2]):
        text = message(checks.check_interval, "mp_range", bad, "kg/m^2")
        assert (
            text == f"mp_range = {bad!r}: expected a range [low, high] with 0 < low < high [kg/m^2]"
        )
    assert checks.check_sequence("sweep", (1.0, 100.0, 200), 3) is None
    assert message(checks.check_sequence, "sweep", [1.0], 3, "[f_min, f_max, points]") == (
        "sweep = [1.0]: expected 3 [f_min, f_max, points]"
    )
    assert "a non-empty list" in message(checks.check_sequence, "xs", [])


def test_frequencies():
    assert checks.check_frequencies("frequencies", [2, 5.0]) is None
    text = message(checks.check_frequencies, "frequencies", [5.0, -2.0])
    assert text.startswith("frequencies = [5.0, -2.0]: expected a non-empty list of positive")
    assert text.endswith("item 1 is -2.0")
    for bad in ([], 5.0, "5", [math.inf], [True]):
        assert message(checks.check_frequencies, "frequencies", bad).startswith("frequencies = ")


# --- the parameter file's variants and presets --------------------------------------------------


def test_variant_and_preset_follow_the_parameter_file():
    pf = fl.load_parameters()
    for v in pf.variants:
        assert checks.check_variant(v) is None
    assert checks.check_variant(np.int64(2), pf) is None
    for bad in (3, 0, True, 2.0, "2"):
        text = message(checks.check_variant, bad)
        assert text == f"variant = {bad!r}: expected a floor variant, one of {sorted(pf.variants)}"
    for p in pf.presets:
        assert checks.check_preset(p) is None
    text = message(checks.check_preset, "guess")
    assert re.fullmatch(r"preset = 'guess': expected a parameter preset, one of '.*'", text)
    assert all(p in text for p in pf.presets)


def test_variant_lists_and_preset_lists():
    assert checks.check_variants([2, 1]) is None
    assert "variants = [3]" in message(checks.check_variants, [3])
    assert "3 is not one" in message(checks.check_variants, [1, 3])
    for bad in ([], 2, "12"):
        assert message(checks.check_variants, bad).startswith(f"variants = {bad!r}")
    assert checks.check_presets("as_printed, bench_corrected") == ["as_printed", "bench_corrected"]
    assert checks.check_presets(["bench_corrected"]) == ["bench_corrected"]
    assert "'warm' is not one" in message(checks.check_presets, "as_printed,warm")
    assert message(checks.check_presets, " , ").startswith("presets = ' , '")
    assert "floor_variants" in message(checks.check_variant, 5, name="floor_variants")


def test_file(tmp_path):
    f = tmp_path / "t.csv"
    f.write_text("a\n")
    assert checks.check_file("table1", str(f)) is None
    assert checks.check_file("table1", f) is None
    assert message(checks.check_file, "table1", str(tmp_path)) == (
        f"table1 = {str(tmp_path)!r}: expected an existing file"
    )
    assert "a CSV in data/" in message(checks.check_file, "t", "nope.csv", "a CSV in data/")


def test_exported():
    assert checks.__name__ == "floorlib.book.checks"
    assert all(callable(getattr(checks, name)) for name in checks.__all__)


def test_the_examples_in_the_docstrings_hold():
    result = doctest.testmod(checks)
    assert result.attempted > 10 and result.failed == 0
