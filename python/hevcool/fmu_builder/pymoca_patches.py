"""Fixes for gaps of pymoca 0.12 found while building the HEVCooling library.

They are applied by :func:`apply` before each flattening, so the ``.mo`` files stay plain Modelica:

* CasADi rejects dotted function names (``HEVCooling.Media.R134a.T_ph``): pymoca's generator gets
  a ``casadi`` stand-in whose ``Function`` sanitizes the name.
* A modification whose value names a declaration of the modified component, like
  ``air(h_fg = h_fg)``, is resolved in the right scope but then re-prefixed with the component's
  name (``air.h_fg = air.h_fg``); values that are already flat are marked so that the
  re-prefixing skips them.
* Within one component, only the first call through a redeclared package
  (``Medium.f(...)`` with ``redeclare package Medium = HEVCooling.Media.R1234yf``) reaches the
  redeclared package; later calls fall back to the declared default. The function-call resolver
  remembers the package found by the first call of a prefix and looks later calls up there.

Not fixed (written down in ``docs/modelica-conventions.md``): a chained
``redeclare package Medium = Medium`` under an ``extends``/component modifier of the outer model
reaches only the outer model's declared default, and a function call in a declaration binding is
resolved once per class.
"""

from __future__ import annotations

import re

import casadi as ca

__all__ = ["apply"]

_CALLS_PATCHED = False
#: (id(scope instance), package prefix) -> (scope instance, package found by the first call)
_PACKAGE_CACHE: dict = {}


class SanitizedCasadi:
    """Stand-in for the ``casadi`` module inside pymoca's generator: dotted names -> underscores."""

    def __init__(self, module):
        self._module = module

    def __getattr__(self, name):
        return getattr(self._module, name)

    def Function(self, name, *args, **kwargs):  # noqa: N802 (CasADi's name)
        return self._module.Function(re.sub(r"[^A-Za-z0-9_]", "_", name), *args, **kwargs)


_FLAT_MARK = "_hevcool_flat"


def patch_modifier_scope():
    """Keep modification values that pymoca already resolved to flat names from being re-prefixed."""
    from pymoca import ast
    from pymoca.tree import _flattening as F

    if getattr(F, _FLAT_MARK, False):
        return

    def mark(node):
        if isinstance(node, ast.ComponentRef):
            setattr(node, _FLAT_MARK, True)
        elif isinstance(node, ast.Expression):
            for operand in node.operands:
                mark(operand)
        elif isinstance(node, ast.Array):
            for value in node.values:
                mark(value)
        return node

    to_ast_value, flatten_crefs = F._to_ast_value, F._flatten_expression_crefs

    def _to_ast_value(val):
        out = to_ast_value(val)
        return mark(out) if isinstance(val, F.InstanceSymbol) else out

    def _flatten_expression_crefs(*args, **kwargs):
        return mark(flatten_crefs(*args, **kwargs))

    def skip_prefix_for_flat(listener_class, attribute):
        enter = listener_class.enterComponentRef

        def enterComponentRef(self, tree):  # noqa: N802 (pymoca's listener API)
            if not getattr(tree, _FLAT_MARK, False):
                return enter(self, tree)
            saved = getattr(self, attribute)
            setattr(self, attribute, "")
            try:
                return enter(self, tree)
            finally:
                setattr(self, attribute, saved)

        listener_class.enterComponentRef = enterComponentRef

    F._to_ast_value = _to_ast_value
    F._flatten_expression_crefs = _flatten_expression_crefs
    skip_prefix_for_flat(F.ComponentRefFlattener, "instance_prefix")
    skip_prefix_for_flat(F._EquationRefResolver, "prefix")
    setattr(F, _FLAT_MARK, True)


def patch_redeclared_function_calls() -> None:
    """Resolve every ``Medium.f(...)`` call of a component in the package its first call found."""
    global _CALLS_PATCHED
    if _CALLS_PATCHED:
        return
    import pymoca.tree._flattening as fl
    from pymoca import ast
    from pymoca.tree import LookupOptions, RecursionGuard
    from pymoca.tree._name_lookup import _find_name

    original = fl._FunctionCallResolver.exitExpression

    def exit_expression(self, tree):
        if not isinstance(tree.operator, ast.ComponentRef):
            return
        parts = tree.operator.to_tuple()
        if len(parts) < 2:
            original(self, tree)
            return
        # keyed by the scope instance (kept alive, so its id is not reused): pymoca creates a
        # new resolver for every binding expression of the same component
        key = (id(self.instance), parts[:-1])
        if key in _PACKAGE_CACHE:
            try:
                found = _find_name(_PACKAGE_CACHE[key][1], parts[-1], RecursionGuard(),
                                   LookupOptions())
            except Exception:  # noqa: BLE001 - fall back to pymoca's own lookup
                found = None
            if isinstance(found, ast.Class):
                tree.operator = found.full_name
                self.functions[found.full_name] = found
                return
        original(self, tree)
        if isinstance(tree.operator, str):
            found = self.functions.get(tree.operator)
            if found is not None and found.parent is not None:
                _PACKAGE_CACHE[key] = (self.instance, found.parent)

    fl._FunctionCallResolver.exitExpression = exit_expression
    _CALLS_PATCHED = True


def apply() -> None:
    """Install every fix (idempotent); call before each flattening."""
    from pymoca.backends.casadi import generator

    _PACKAGE_CACHE.clear()  # the remembered packages belong to one flattening
    if not isinstance(generator.ca, SanitizedCasadi):
        generator.ca = SanitizedCasadi(ca)
    patch_modifier_scope()
    patch_redeclared_function_calls()
