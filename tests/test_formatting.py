"""Printed numbers: four significant figures, written out between 1e-4 and 1e6, exact integers,
and no string or None printed as a number."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from wearlife.formatting import DIGITS, format_number

FINITE = st.floats(allow_nan=False, allow_infinity=False, min_value=-1e300, max_value=1e300)


def _significant(text: str) -> int:
    """Significant digits of a printed decimal (trailing zeros of an integer part excluded)."""
    mantissa = text.lstrip("-").split("e")[0]
    digits = mantissa.replace(".", "").lstrip("0")
    return len(digits.rstrip("0")) if "." not in mantissa else len(digits)


@given(FINITE)
def test_a_printed_float_is_the_value_to_four_significant_figures(value):
    text = format_number(value)
    back = float(text)
    # rounding to DIGITS figures moves a number by at most half a unit of its last figure
    assert math.isclose(back, value, rel_tol=0.5 * 10 ** (1 - DIGITS), abs_tol=0.0)
    assert _significant(text) <= DIGITS, text


def _signed(magnitudes):
    return st.tuples(magnitudes, st.booleans()).map(lambda m: -m[0] if m[1] else m[0])


@given(_signed(st.floats(min_value=1e-4, max_value=1e6, exclude_max=True)))
def test_no_exponent_in_the_range_a_table_reads_at_a_glance(value):
    assert "e" not in format_number(value)


# below 1e-4 by more than the rounding (9.9996e-5 prints as 0.0001)
@given(
    _signed(
        st.floats(min_value=1e6, max_value=1e300) | st.floats(min_value=1e-300, max_value=9.9994e-5)
    )
)
def test_an_exponent_outside_it(value):
    assert "e" in format_number(value)


@given(st.integers(min_value=-(10**12), max_value=10**12))
def test_integers_print_whole(value):
    assert format_number(value) == str(value)


def test_non_finite_values_print_as_they_are_and_non_numbers_are_refused():
    assert format_number(math.inf) == "inf"
    assert format_number(-math.inf) == "-inf"
    assert format_number(math.nan) == "nan"
    for value in ("long", None, True, "3.5"):
        with pytest.raises(TypeError):
            format_number(value)
