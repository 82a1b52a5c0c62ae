"""Modelica unit strings -> FMI 2.0 ``<BaseUnit>`` (exponents of the SI base units, factor, offset).

A unit string follows the Modelica grammar (MLS 19.1): factors joined by ``.``, one ``/`` per
level (``J/(kg.K)``, and left to right in ``kg/kg/s``), integer exponents (``m2``, ``s-1``) and
SI prefixes (``kW``, ``mm``). FMI 2.0 (section 2.2.2) states a unit as
``value_in_SI = factor * value + offset`` with the exponents of kg, m, s, A, K, mol, cd, rad.
"""

from __future__ import annotations

import math
import re

__all__ = ["BASE_UNITS", "DISPLAY_UNITS", "base_unit"]

#: the exponent attributes of <BaseUnit>, in the schema's order
BASE_UNITS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")

#: FMI display units: display value = factor * value + offset (FMI 2.0, section 2.2.2).
DISPLAY_UNITS = {
    ("K", "degC"): (1.0, -273.15),
    ("Pa", "bar"): (1e-5, 0.0),
    ("m/s", "km/h"): (3.6, 0.0),
    ("J/kg", "kJ/kg"): (1e-3, 0.0),
    ("W", "kW"): (1e-3, 0.0),
    ("J", "kJ"): (1e-3, 0.0),
    ("J", "kWh"): (1.0 / 3.6e6, 0.0),
    ("J/K", "kJ/K"): (1e-3, 0.0),
    ("J/(kg.K)", "kJ/(kg.K)"): (1e-3, 0.0),
    ("kg/kg", "g/kg"): (1e3, 0.0),
    ("1", "%"): (100.0, 0.0),
    ("rad/s", "rpm"): (60.0 / (2.0 * math.pi), 0.0),
    ("1/s", "rpm"): (60.0, 0.0),
    ("m3/s", "l/min"): (6e4, 0.0),
    ("kg/s", "g/s"): (1e3, 0.0),
    ("kg/s", "kg/h"): (3600.0, 0.0),
    ("m3/s", "m3/h"): (3600.0, 0.0),
    ("s", "min"): (1.0 / 60.0, 0.0),
    ("s", "h"): (1.0 / 3600.0, 0.0),
}


def _unit(factor=1.0, offset=0.0, **exponents) -> tuple[float, float, dict[str, int]]:
    return factor, offset, exponents


_J = dict(kg=1, m=2, s=-2)
#: symbols without prefix: (factor, offset, exponents)
_SYMBOLS = {
    "1": _unit(),
    "kg": _unit(kg=1),  # "kg" before the prefix rule, so that it is not k + g
    "g": _unit(1e-3, kg=1),
    "m": _unit(m=1),
    "s": _unit(s=1),
    "A": _unit(A=1),
    "K": _unit(K=1),
    "mol": _unit(mol=1),
    "cd": _unit(cd=1),
    "rad": _unit(rad=1),
    "sr": _unit(rad=2),
    "Hz": _unit(s=-1),
    "N": _unit(kg=1, m=1, s=-2),
    "Pa": _unit(kg=1, m=-1, s=-2),
    "J": _unit(**_J),
    "W": _unit(kg=1, m=2, s=-3),
    "C": _unit(A=1, s=1),
    "V": _unit(kg=1, m=2, s=-3, A=-1),
    "Ohm": _unit(kg=1, m=2, s=-3, A=-2),
    "F": _unit(kg=-1, m=-2, s=4, A=2),
    "S": _unit(kg=-1, m=-2, s=3, A=2),
    "Wh": _unit(3600.0, **_J),
    "Ah": _unit(3600.0, A=1, s=1),
    "l": _unit(1e-3, m=3),
    "L": _unit(1e-3, m=3),
    "bar": _unit(1e5, kg=1, m=-1, s=-2),
    "min": _unit(60.0, s=1),
    "h": _unit(3600.0, s=1),
    "d": _unit(86400.0, s=1),
    "deg": _unit(math.pi / 180.0, rad=1),
    "rpm": _unit(2.0 * math.pi / 60.0, rad=1, s=-1),
    "degC": _unit(1.0, 273.15, K=1),
    "%": _unit(0.01),
}
_PREFIXES = {"G": 1e9, "M": 1e6, "k": 1e3, "h": 1e2, "d": 1e-1, "c": 1e-2, "m": 1e-3, "u": 1e-6,
             "n": 1e-9, "p": 1e-12}
_FACTOR = re.compile(r"([A-Za-z%]+|1)([+-]?\d+)?$")


def _symbol(text: str):
    if text in _SYMBOLS:
        return _SYMBOLS[text]
    if len(text) > 1 and text[0] in _PREFIXES and text[1:] in _SYMBOLS and text[1:] not in ("1", "kg", "%", "degC"):
        factor, offset, exponents = _SYMBOLS[text[1:]]
        if offset:
            return None
        return _PREFIXES[text[0]] * factor, 0.0, exponents
    return None


def _split_top(text: str, separator: str) -> list[str]:
    """Split at ``separator`` outside parentheses."""
    parts, depth, start = [], 0, 0
    for i, char in enumerate(text):
        depth += {"(": 1, ")": -1}.get(char, 0)
        if char == separator and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return parts


def _parse(text: str):
    """(factor, offset, exponents) of a unit expression, or None if it is not understood."""
    text = text.strip()
    if not text:
        return None
    quotients = _split_top(text, "/")
    total_factor, total_offset, total = 1.0, 0.0, {}
    for position, quotient in enumerate(quotients):
        sign = 1 if position == 0 else -1
        for factor_text in _split_top(quotient, "."):
            if factor_text.startswith("(") and factor_text.endswith(")"):
                parsed = _parse(factor_text[1:-1])
                power = 1
            else:
                match = _FACTOR.match(factor_text)
                if not match:
                    return None
                parsed = _symbol(match.group(1))
                power = int(match.group(2) or 1)
            if parsed is None:
                return None
            factor, offset, exponents = parsed
            if offset and (len(quotients) > 1 or power != 1 or total):
                return None  # an offset unit (degC) only stands alone
            total_offset = offset
            total_factor *= factor ** (sign * power)
            for name, exponent in exponents.items():
                total[name] = total.get(name, 0) + sign * power * exponent
    return total_factor, total_offset, {k: v for k, v in total.items() if v}


def base_unit(unit: str) -> dict[str, float] | None:
    """The <BaseUnit> attributes of a Modelica unit string (the nonzero exponents, ``factor``,
    ``offset``), or None where the string is not understood.

    >>> base_unit("J/(kg.K)")
    {'m': 2, 's': -2, 'K': -1, 'factor': 1.0, 'offset': 0.0}
    """
    parsed = _parse(unit)
    if parsed is None:
        return None
    factor, offset, exponents = parsed
    result: dict[str, float] = {name: exponents[name] for name in BASE_UNITS if name in exponents}
    result["factor"], result["offset"] = factor, offset
    return result
