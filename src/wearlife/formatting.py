"""Numbers as printed in tables and messages: four significant figures, exponents only when long.

A computed life, pressure or frequency is known to a few per cent at best (the wear
coefficient alone spans a factor of several), so a table shows four significant figures:
``2597.02`` prints as ``2597``, ``0.30217`` as ``0.3022``. Between 1e-4 and 1e6 a number is
written out in full (``12350``, not ``1.235e+04``); beyond, in exponent form (``3.307e+09``).
Integers (counts) print whole.
"""

from __future__ import annotations

import math
import numbers

#: significant figures of a printed number
DIGITS = 4

#: a number of this magnitude or more is written in exponent form
_LARGE = 1e6


def format_number(value: float, digits: int = DIGITS) -> str:
    """``value`` with ``digits`` significant figures (see the module's rules).

    Parameters
    ----------
    value
        A real number (numpy's included); an integer prints whole.
    digits
        Significant figures of a float, >= 1.

    Returns
    -------
    str
        E.g. ``"2597"`` for 2597.02, ``"12350"`` for 12345.6, ``"0.0002"`` for 2e-4,
        ``"3.307e+09"`` for 3306878307.0, ``"inf"`` for infinity.

    Raises
    ------
    TypeError
        When ``value`` is no number (a string or None read from a file is not printed as one).
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"not a number: {value!r}")
    if isinstance(value, numbers.Integral):
        return str(int(value))
    value = float(value)
    text = f"{value:.{digits}g}"
    if "e" in text and math.isfinite(value) and abs(value) < _LARGE and abs(value) >= 1:
        # 'g' switches to an exponent at 10**digits; write the rounded number out instead
        decimals = digits - 1 - math.floor(math.log10(abs(value)))
        text = f"{round(value, decimals):.0f}"
    return text
