"""printed_text: a printed e-notation value shown as the paper writes it, its digits unchanged."""

import re

import pytest

from floorlib.book.format import printed_text

_SUP = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "0123456789-")


@pytest.mark.parametrize("text", ["4.7e4", "0.4e3", "2.6e7", "3.5e2", "1.03e8", "7.5e-3", "-2E+05"])
def test_the_shown_text_is_the_printed_value_with_the_printed_digits(text):
    shown = printed_text(text)
    assert "e" not in shown.lower()
    mantissa, power = re.fullmatch(r"(.+)·10(.+)", shown).groups()
    assert mantissa == re.split("[eE]", text)[0]  # the printed digits, not re-rounded
    assert float(mantissa) * 10 ** int(power.translate(_SUP)) == pytest.approx(float(text))


@pytest.mark.parametrize("text", ["406", "47710", "", "5-6 units/m^2", "a 4.7e4 b"])
def test_other_text_is_unchanged(text):
    assert printed_text(text) == text
