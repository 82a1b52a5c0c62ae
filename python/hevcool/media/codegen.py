"""Modelica code emission for the fitted property functions.

The property functions must be self-contained Modelica functions that pymoca 0.12 accepts:
only assignments (no function calls, no ``if`` needed here), local variables, ``min``/``max``
and the elementary functions ``exp``/``log``/``sqrt``. The helpers here build such function
bodies from fitted polynomials and, where a function returns partial derivatives, propagate
them in forward mode at code-generation time (``E`` carries the value expression and its
derivatives with respect to the function inputs as Modelica expression strings).
"""

from __future__ import annotations

import dataclasses

import numpy as np

#: significant digits of emitted coefficients (relative rounding 1e-13, far below fit errors)
DIGITS = 13


def num(x: float) -> str:
    """A float literal; negative values in parentheses so they can follow any operator."""
    s = f"{float(x):.{DIGITS}g}"
    if "e" not in s and "." not in s and "inf" not in s and "nan" not in s:
        s += ".0"
    return f"({s})" if s.startswith("-") else s


def horner(coeffs, x: str) -> str:
    """``c0 + x*(c1 + x*(c2 + ...))`` for power-basis coefficients ``coeffs``."""
    coeffs = list(coeffs)
    while len(coeffs) > 1 and coeffs[-1] == 0.0:
        coeffs.pop()
    expr = num(coeffs[-1])
    for c in reversed(coeffs[:-1]):
        expr = f"{num(c)} + {x}*({expr})"
    return expr


def horner2(coeffs: np.ndarray, a: str, b: str) -> str:
    """2-D polynomial ``sum_ij c[i, j] a^i b^j`` as nested Horner (outer in ``b``)."""
    rows = []
    for j in range(coeffs.shape[1]):
        col = coeffs[:, j]
        if np.any(col != 0.0):
            rows.append((j, horner(col, a)))
        else:
            rows.append((j, "0.0"))
    # drop trailing zero columns
    while len(rows) > 1 and rows[-1][1] == "0.0":
        rows.pop()
    expr = f"({rows[-1][1]})"
    for _, q in reversed(rows[:-1]):
        expr = f"({q}) + {b}*({expr})"
    return expr


@dataclasses.dataclass
class E:
    """Expression with forward-mode derivatives (Modelica strings; missing key = 0)."""

    v: str
    d: dict

    # -- arithmetic ---------------------------------------------------------------------
    @staticmethod
    def c(x) -> "E":
        return x if isinstance(x, E) else E(num(x), {})

    def __add__(self, o):
        o = E.c(o)
        d = {k: _add(self.d.get(k), o.d.get(k)) for k in sorted(set(self.d) | set(o.d))}
        return E(f"({self.v} + {o.v})", _clean(d))

    __radd__ = __add__

    def __neg__(self):
        return E(f"(-{self.v})", {k: f"(-{v})" for k, v in self.d.items()})

    def __sub__(self, o):
        return self + (-E.c(o))

    def __rsub__(self, o):
        return E.c(o) + (-self)

    def __mul__(self, o):
        o = E.c(o)
        d = {}
        for k in sorted(set(self.d) | set(o.d)):
            d[k] = _add(_mul(self.d.get(k), o.v), _mul(self.v, o.d.get(k)))
        return E(f"{self.v}*{o.v}", _clean(d))

    __rmul__ = __mul__

    def __truediv__(self, o):
        o = E.c(o)
        if not o.d:
            return E(f"{self.v}/{o.v}", {k: f"{v}/{o.v}" for k, v in self.d.items()})
        return self * o.inv()

    def __rtruediv__(self, o):
        return E.c(o) * self.inv()

    def inv(self):
        """1/self; derivative -self'/self^2 (assumes self is a bound variable name)."""
        return E(f"1/{self.v}", {k: f"(-{v})/({self.v}*{self.v})" for k, v in self.d.items()})


def _add(a, b):
    if a is None:
        return b
    if b is None:
        return a
    return f"({a} + {b})"


def _mul(a, b):
    if a is None or b is None:
        return None
    return f"{a}*{b}"


def _clean(d):
    return {k: v for k, v in d.items() if v is not None}


class Body:
    """Statements of one function body; ``let`` binds an expression (and its derivatives)."""

    def __init__(self, track=()):
        self.track = tuple(track)
        self.lines: list[str] = []
        self.locals: list[tuple[str, str]] = []

    def var(self, name: str, track: bool = True) -> E:
        """An input variable; seeds its own derivative when tracked."""
        return E(name, {name: "1.0"} if (track and name in self.track) else {})

    def let(self, name: str, e: E, comment: str = "") -> E:
        self.locals.append((name, comment))
        self.lines.append(f"  {name} := {e.v};")
        d = {}
        for k, dv in e.d.items():
            if k in self.track:
                dn = f"{name}_d{k}"
                self.locals.append((dn, f"d({name})/d({k})"))
                self.lines.append(f"  {dn} := {dv};")
                d[k] = dn
        return E(name, d)

    def out(self, name: str, e: E):
        self.lines.append(f"  {name} := {e.v};")

    # -- primitives with known derivatives ----------------------------------------------
    def exp(self, name, e: E, comment=""):
        r = self.let(name, E(f"exp({e.v})", {}), comment)
        return E(r.v, {k: self._bind(f"{name}_d{k}", f"{r.v}*{v}") for k, v in e.d.items()})

    def clamp(self, name, e: E, lo, hi, comment=""):
        """min(max(e, lo), hi) with the derivative of ``e`` passed through.

        Only used where every use of the clamped value is multiplied by a weight that vanishes
        (with its derivative) outside [lo, hi], so the pass-through is exact where it matters.
        """
        r = self.let(name, E(f"min(max({e.v}, {num(lo)}), {num(hi)})", {}), comment)
        return E(r.v, dict(e.d))

    def smoothstep(self, name, t: E, comment=""):
        """C1 step 3t^2 - 2t^3 of a clamped t (its derivative 6t(1-t) t' vanishes at 0 and 1)."""
        r = self.let(name, E(f"{t.v}*{t.v}*(3 - 2*{t.v})", {}), comment)
        return E(r.v, {k: self._bind(f"{name}_d{k}", f"6*{t.v}*(1 - {t.v})*{v}")
                       for k, v in t.d.items()})

    def smoothmax0(self, name, e: E, eps: float, comment=""):
        """0.5*(e + sqrt(e^2 + eps^2)): smooth, strictly positive lower guard."""
        r = self.let(name, E(f"0.5*({e.v} + sqrt({e.v}*{e.v} + {num(eps * eps)}))", {}), comment)
        return E(r.v, {k: self._bind(f"{name}_d{k}",
                                     f"0.5*(1 + {e.v}/sqrt({e.v}*{e.v} + {num(eps * eps)}))*{v}")
                       for k, v in e.d.items()})

    def poly1(self, name, coeffs, x: E, comment=""):
        """Polynomial in a scaled variable, C1 linear extension outside [-1, 1]."""
        dc = np.polynomial.polynomial.polyder(coeffs)
        xc = self.let(f"{name}_x", E(f"min(max({x.v}, -1.0), 1.0)", {}))
        slope = f"({horner(dc, xc.v)})"
        if x.d:
            s = self.let(f"{name}_s", E(slope, {}))
            slope = s.v
        r = self.let(name, E(f"{horner(coeffs, xc.v)} + {slope}*({x.v} - {xc.v})", {}), comment)
        return E(r.v, {k: self._bind(f"{name}_d{k}", f"{slope}*{v}") for k, v in x.d.items()})

    def poly2(self, name, coeffs, a: E, b: E, comment=""):
        """2-D polynomial of scaled variables clamped to the fitted box [-1, 1]^2.

        Derivatives are exact: the partials are masked to zero where an argument is clamped.
        """
        ac = self.let(f"{name}_a", E(f"min(max({a.v}, -1.0), 1.0)", {}))
        bc = self.let(f"{name}_b", E(f"min(max({b.v}, -1.0), 1.0)", {}))
        r = self.let(name, E(horner2(coeffs, ac.v, bc.v), {}), comment)
        d = {}
        keys = sorted(set(a.d) | set(b.d))
        if keys:
            pa = pb = None
            if a.d:
                ca_ = np.polynomial.polynomial.polyder(coeffs, axis=0)
                pa = self.let(f"{name}_pa", E(f"(if abs({a.v}) < 1 then "
                                              f"{horner2(ca_, ac.v, bc.v)} else 0.0)", {}))
            if b.d:
                cb_ = np.polynomial.polynomial.polyder(coeffs, axis=1)
                pb = self.let(f"{name}_pb", E(f"(if abs({b.v}) < 1 then "
                                              f"{horner2(cb_, ac.v, bc.v)} else 0.0)", {}))
            for k in keys:
                d[k] = self._bind(f"{name}_d{k}", _add(_mul(pa.v if pa else None, a.d.get(k)),
                                                       _mul(pb.v if pb else None, b.d.get(k))))
        return E(r.v, d)

    def _bind(self, name, expr):
        self.locals.append((name, ""))
        self.lines.append(f"  {name} := {expr};")
        return name


@dataclasses.dataclass
class Arg:
    name: str
    unit: str
    description: str


def function(within: str, name: str, description: str, inputs, outputs, body: Body,
             info: str) -> str:
    """Text of one Modelica function file."""
    lines = [f"within {within};", f'function {name} "{description}"']
    for a in inputs:
        lines.append(f'  input Real {a.name}(unit="{a.unit}") "{a.description}";')
    for a in outputs:
        lines.append(f'  output Real {a.name}(unit="{a.unit}") "{a.description}";')
    if body.locals:
        lines.append("protected")
        seen = set()
        for n, c in body.locals:
            if n in seen:
                continue
            seen.add(n)
            lines.append(f'  Real {n} "{c}";' if c else f"  Real {n};")
    lines.append("algorithm")
    lines.extend(body.lines)
    info = info.replace('"', "'")
    # Inline = false for bodies of several statements: inlined, their shared intermediates become
    # one expression tree, and omc builds and differentiates that tree for every equation that calls
    # them in its tearing (Refrigeration translated in 0.8 s instead of more than 25 min).
    inline = "Inline = false, " if body.locals else ""
    lines.append(f'  annotation({inline}smoothOrder = 1, Documentation(info = "<html>{info}</html>"));')
    lines.append(f"end {name};")
    return "\n".join(lines) + "\n"


def package(within: str, name: str, description: str, info: str, partial: bool = False) -> str:
    kw = "partial package" if partial else "package"
    info = info.replace('"', "'")
    return (f"within {within};\n{kw} {name} \"{description}\"\n"
            f"  annotation(Documentation(info = \"<html>{info}</html>\"));\n"
            f"end {name};\n")
