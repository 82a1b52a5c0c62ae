"""Sort the flat equations into explicit assignments and a small torn nonlinear system.

The unknowns are the state derivatives and the algebraic variables. A greedy matching solves every
equation that has one unknown left and is linear in it with a safe coefficient (a number or a
parameter expression; for a state derivative also a known variable, such as a heat capacity that
depends on a state) and substitutes the result forward. When no such equation is left, the unknown
that occurs in most remaining equations becomes a *tear variable*: the C code solves for the tear
variables by Newton's method, warm-started from the last solution, and computes everything else
explicitly. The result depends on the tear variables only through CasADi expressions, which the
code generator expands to SX with common-subexpression elimination.
"""

from __future__ import annotations

import dataclasses
from collections import Counter

import casadi as ca

from .flatten import FlatModel

__all__ = ["CausalModel", "causalize"]


@dataclasses.dataclass
class CausalModel:
    """Explicit form: every unknown as an expression of states, inputs, parameters and tears."""

    flat: FlatModel
    #: indices into ``flat.algebraics`` of the tear variables
    tears: list[int]
    #: residuals that vanish at the solution, in terms of states, inputs, parameters and tears
    residuals: list[ca.SX]
    #: state derivatives, in the same terms
    derivatives: list[ca.SX]
    #: every algebraic variable, in the same terms (tears map to themselves)
    algebraics: list[ca.SX]


def _solve_linear(equation: ca.SX, unknown: ca.SX, known_ok) -> ca.SX | None:
    """``unknown`` from ``equation == 0`` if the equation is linear in it with a safe coefficient."""
    coefficient = ca.jacobian(equation, unknown)
    if ca.depends_on(coefficient, unknown):
        return None
    if coefficient.is_constant():
        value = float(ca.DM(coefficient))
        if value == 0.0:
            return None
        rest = ca.substitute(equation, unknown, ca.SX(0))
        if value == 1.0:
            return -rest
        if value == -1.0:
            return rest
        return -rest / value
    if not known_ok(coefficient):
        return None
    return -ca.substitute(equation, unknown, ca.SX(0)) / coefficient


def _starts_from_aliases(flat: FlatModel, tears: list[int]) -> None:
    """Give a tear variable without a start value (0) the start of a variable it is an alias of.

    Connections and modifications such as ``Sub a(p = p)`` make aliases ``a.p = p``; the start
    value is usually declared on one of them only, and Newton must not start at 0 (log(0), 0/0).
    """
    index = {v.name: i for i, v in enumerate(flat.algebraics)}
    neighbours: dict[int, list[tuple[int, float]]] = {}
    for e in flat.equations:
        names = [s.name() for s in ca.symvar(e)]
        if len(names) != 2 or not all(n in index for n in names):
            continue
        a, b = (flat.algebraics[index[n]].symbol for n in names)
        ca_, cb = ca.jacobian(e, a), ca.jacobian(e, b)
        if not (ca_.is_constant() and cb.is_constant()):
            continue
        ka, kb = float(ca.DM(ca_)), float(ca.DM(cb))
        if ka == 0.0 or kb == 0.0 or not ca.DM(ca.substitute(e, ca.vertcat(a, b), ca.DM.zeros(2))).is_zero():
            continue  # not of the form ka a + kb b = 0
        neighbours.setdefault(index[names[0]], []).append((index[names[1]], -kb / ka))
        neighbours.setdefault(index[names[1]], []).append((index[names[0]], -ka / kb))
    def has_start(i):
        start = flat.algebraics[i].start
        return start is not None and not (isinstance(start, float) and start == 0.0)

    for t in tears:
        if has_start(t):
            continue
        seen, frontier = {t}, [(t, 1.0)]  # breadth-first through the alias graph: a = factor * member
        while frontier:
            member, factor = frontier.pop(0)
            if member != t and has_start(member):
                flat.algebraics[t].start = factor * flat.algebraics[member].start
                break
            for other, k in neighbours.get(member, ()):
                if other not in seen:
                    seen.add(other)
                    frontier.append((other, factor * k))


def causalize(flat: FlatModel) -> CausalModel:
    unknowns = list(flat.derivatives) + [v.symbol for v in flat.algebraics]
    n_der = len(flat.derivatives)
    if len(flat.equations) != len(unknowns):
        raise ValueError(
            f"{flat.name}: {len(flat.equations)} equations for {len(unknowns)} unknowns"
        )
    index_of = {u.name(): i for i, u in enumerate(unknowns)}
    parameter_names = {v.name for v in flat.parameters}

    def occurrences(eq):
        return {index_of[s.name()] for s in ca.symvar(eq) if s.name() in index_of}

    remaining = [occurrences(e) for e in flat.equations]
    users: dict[int, set[int]] = {i: set() for i in range(len(unknowns))}
    for k, occ in enumerate(remaining):
        for i in occ:
            users[i].add(k)

    solved = [False] * len(unknowns)
    used = [False] * len(flat.equations)
    assignments: list[tuple[int, ca.SX]] = []
    tears: list[int] = []

    def parameters_only(expr):
        return all(s.name() in parameter_names for s in ca.symvar(expr))

    def known(expr):
        return all(s.name() not in index_of or solved[index_of[s.name()]] for s in ca.symvar(expr))

    def mark_known(i):
        solved[i] = True
        for k in users[i]:
            remaining[k].discard(i)

    while not all(solved):
        progress = False
        for k, occ in enumerate(remaining):
            if used[k] or len(occ) != 1:
                continue
            (i,) = occ
            safe = known if i < n_der else parameters_only
            expr = _solve_linear(flat.equations[k], unknowns[i], safe)
            if expr is None:
                continue
            used[k] = True
            assignments.append((i, expr))
            mark_known(i)
            progress = True
        if progress:
            continue
        # Stuck: tear the unknown that occurs in most unused equations.
        counts = Counter(i for k, occ in enumerate(remaining) if not used[k] for i in occ)
        candidates = [i for i in counts if i >= n_der] or list(counts)
        if not candidates:
            missing = [unknowns[i].name() for i, s in enumerate(solved) if not s]
            raise ValueError(f"{flat.name}: no equation determines {', '.join(missing)}")
        tear = max(candidates, key=lambda i: (counts[i], -i))
        if tear < n_der:
            raise ValueError(
                f"{flat.name}: state derivative {unknowns[tear].name()} sits in an algebraic loop"
            )
        tears.append(tear - n_der)
        mark_known(tear)

    _starts_from_aliases(flat, tears)
    residual_eqs = [e for k, e in enumerate(flat.equations) if not used[k]]
    if len(residual_eqs) != len(tears):
        raise ValueError(
            f"{flat.name}: {len(residual_eqs)} residual equations for {len(tears)} tear variables"
        )

    # Substitute the assignments forward, in the order they were found.
    order_vars = [unknowns[i] for i, _ in assignments]
    order_exprs = [e for _, e in assignments]
    _, results = ca.substitute_inplace(
        order_vars, order_exprs, residual_eqs + list(unknowns), False
    )
    residuals, explicit = results[: len(residual_eqs)], results[len(residual_eqs) :]
    return CausalModel(
        flat=flat,
        tears=tears,
        residuals=residuals,
        derivatives=explicit[:n_der],
        algebraics=explicit[n_der:],
    )
