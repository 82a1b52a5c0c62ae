"""Modelica front end: library sources -> flat model with CasADi SX equations.

pymoca 0.12 parses and flattens the library. Its gaps are handled here and in
:mod:`hevcool.fmu_builder.pymoca_patches`, not in the ``.mo`` files:

* ``noEvent(e)`` and ``smooth(n, e)`` are not built in; they are removed textually (every ``if``
  already acts like ``noEvent`` in the generated code, which has no events).
* a package redeclared in an ``extends`` clause (``extends RefrigerationFMU(redeclare package
  Medium = HEVCooling.Media.R1234yf)``) reaches the base class's own equations but not its chained
  ``redeclare package Medium = Medium`` of the components; in the parsed tree (per build) the
  clause gets a copy of the base class whose package default is the redeclared package, and a
  class that only extends becomes that copy.
* declarations with a derived type (``input Units.Temperature T``) at the top level of the model
  and in functions lose their ``input``/``output`` prefix and description in flattening; both
  are restored from the AST, and so are the descriptions of the components' declarations
  (``air.V`` takes the comment of ``V`` in the class of ``air``, found by Modelica name lookup).
"""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import casadi as ca

from . import pymoca_patches

__all__ = ["FlatModel", "FlatVariable", "class_interface", "flatten_model", "library_sources", "preprocess"]


@dataclasses.dataclass
class FlatVariable:
    """One scalar variable of the flat model.

    ``kind`` is one of ``state``, ``input``, ``parameter``, ``algebraic``; ``output`` marks the
    algebraic variables (or states) the FMU exposes as outputs. ``type`` is the Modelica type:
    ``Real``, ``Boolean`` or ``Integer`` (the equations see every type as a real number).
    """

    name: str
    kind: str
    symbol: ca.SX
    type: str = "Real"
    unit: str = ""
    display_unit: str = ""
    description: str = ""
    output: bool = False
    #: start value or parameter expression (SX in the parameter symbols), or None
    start: object = None
    #: parameter binding: a float or an SX expression of other parameters
    value: object = None
    nominal: float = 1.0
    min: float | None = None
    max: float | None = None


@dataclasses.dataclass
class FlatModel:
    name: str
    states: list[FlatVariable]
    derivatives: list[ca.SX]
    inputs: list[FlatVariable]
    parameters: list[FlatVariable]
    algebraics: list[FlatVariable]
    #: residuals ``0 = e`` in derivatives, states, inputs, parameters, algebraics and time
    equations: list[ca.SX]
    description: str = ""
    #: the symbol of Modelica's ``time`` if the model uses it, else None
    time: ca.SX | None = None
    #: the model's ``experiment`` annotation: StartTime, StopTime, Tolerance, Interval (as given)
    experiment: dict[str, float] = dataclasses.field(default_factory=dict)


_NOEVENT = re.compile(r"\bnoEvent\s*\(")
_SMOOTH = re.compile(r"\bsmooth\s*\(\s*\d+\s*,")


def preprocess(text: str) -> str:
    """Map ``noEvent(e)`` to ``(e)`` and ``smooth(n, e)`` to ``(e)``."""
    return _SMOOTH.sub("(", _NOEVENT.sub("(", text))


def library_sources(library: Path) -> list[Path]:
    """All ``.mo`` files of a library folder, in a stable order."""
    return sorted(Path(library).rglob("*.mo"))


def _parse_library(library: Path):
    from pymoca import parser

    tree = None
    for path in library_sources(library):
        parsed = parser.parse(preprocess(path.read_text(encoding="utf-8")))
        if parsed is None:
            raise SyntaxError(f"pymoca could not parse {path}")
        if tree is None:
            tree = parsed
        else:
            tree.extend(parsed)
    if tree is None:
        raise FileNotFoundError(f"no .mo files under {library}")
    _extend_copies_for_package_redeclarations(tree)
    return tree


def _classes(node):
    for child in list(node.classes.values()):
        yield child
        yield from _classes(child)


def _lookup(tree, scope, name: tuple[str, ...]):
    """The class ``name`` seen from class ``scope``: looked up from its enclosing package outwards."""
    package = scope.full_reference().to_tuple()[:-1]
    for depth in range(len(package), -1, -1):
        try:
            return _find_class(tree, ".".join(package[:depth] + tuple(name)))
        except KeyError:
            continue
    raise KeyError(f"class {'.'.join(name)!r} (used in {scope.full_name}) not found in the Modelica library")


def _rescope(node, copies: dict, seen=None) -> None:
    """Point the ``parent`` and ``scope`` references inside a copied class at the copies
    (pymoca's deepcopy keeps them on the originals): ``copies`` maps id(original) -> copy."""
    from pymoca import ast

    seen = set() if seen is None else seen
    if id(node) in seen:
        return
    seen.add(id(node))
    stack = list(vars(node).items())
    while stack:
        key, value = stack.pop()
        if key in ("parent", "scope"):
            if id(value) in copies:
                setattr(node, key, copies[id(value)])
        elif isinstance(value, ast.Node):
            _rescope(value, copies, seen)
        elif isinstance(value, dict):
            stack += [(None, v) for v in value.values()]
        elif isinstance(value, (list, tuple)):
            stack += [(None, v) for v in value]


def _extend_copies_for_package_redeclarations(tree) -> None:
    """Give each ``extends Base(redeclare package P = Q, ...)`` a copy of ``Base`` whose ``P`` is
    ``Q`` (pymoca 0.12 passes such a redeclaration on to ``Base``'s own uses of ``P`` only, not
    to its components' ``redeclare package Medium = Medium``). A short class that only extends
    (``RefrigerationFMU_R1234yf``) becomes that copy, its value modifiers the copy's bindings:
    pymoca takes minutes for an inherited class with many component modifiers and seconds for the
    same class flattened directly. Otherwise the clause extends the copy, other modifiers kept."""
    import copy

    from pymoca import ast

    for cls in list(_classes(tree)):
        for clause in cls.extends:
            arguments = clause.class_modification.arguments
            packages = [a for a in arguments if getattr(a, "redeclare", False)
                        and isinstance(a.value, ast.ShortClassDefinition) and a.value.type == "package"]
            if not packages:
                continue
            base = _lookup(tree, cls, clause.component.to_tuple())
            variant = copy.deepcopy(base)
            _rescope(variant, {id(old): new for old, new in zip([base, *_classes(base)],
                                                                [variant, *_classes(variant)])})
            for argument in packages:
                package = variant.classes.get(argument.value.name)
                if package is None or not package.extends:
                    raise KeyError(f"{cls.full_name}: {base.full_name} has no replaceable package "
                                   f"{argument.value.name} to redeclare")
                target = _lookup(tree, cls, argument.value.component.to_tuple())
                package.extends[0].component = target.full_reference()
                arguments.remove(argument)
            only_extends = len(cls.extends) == 1 and not cls.symbols and not cls.classes and cls.parent is base.parent
            if only_extends and _bind_in_copy(variant, arguments):
                variant.name, variant.comment, variant.annotation = cls.name, cls.comment, cls.annotation
                cls.parent.add_class(variant)
                break
            variant.name = f"{base.name}__{cls.name}"
            base.parent.add_class(variant)
            clause.component = variant.full_reference()


def _bind_in_copy(variant, arguments) -> bool:
    """Move the value modifiers ``p = expr`` of ``arguments`` into the bindings of the copy's
    declarations of ``p`` (for a class that declares nothing and sits in the base's package the
    expressions mean the same there); True if no argument is left."""
    from pymoca import ast

    for argument in list(arguments):
        value = argument.value
        if (isinstance(value, ast.ElementModification) and not value.component.child
                and len(value.modifications) == 1 and not isinstance(value.modifications[0], ast.ClassModification)
                and value.component.name in variant.symbols):
            binding = variant.symbols[value.component.name].class_modification.arguments
            for declared in binding:  # the parser keeps a declaration's binding as its "value" modifier
                if isinstance(declared.value, ast.ElementModification) and declared.value.component.name == "value":
                    declared.value.modifications = list(value.modifications)
                    arguments.remove(argument)
                    break
    return not arguments


def _find_class(tree, dotted: str):
    node = tree
    for part in dotted.split("."):
        try:
            node = node.classes[part]
        except KeyError:
            raise KeyError(f"class {dotted!r} not found in the Modelica library") from None
    return node


def _declared_symbols(tree, ast_class) -> dict:
    """The declarations of ``ast_class`` and of the classes it extends (an extending top level,
    such as ``ThermalSystemFMU_R1234yf``, declares its inputs and outputs in its base class);
    a base class name is looked up from the enclosing package outwards."""
    symbols = {}
    for clause in ast_class.extends:
        try:
            symbols.update(_declared_symbols(tree, _lookup(tree, ast_class, clause.component.to_tuple())))
        except KeyError:
            continue
    symbols.update(ast_class.symbols)
    return symbols


def _restore_top_level_declarations(ast_class, flat_class, tree=None) -> str:
    """Copy causality and descriptions of the top-level declarations (inherited ones included)
    onto the flat symbols."""
    declared = ast_class.symbols if tree is None else _declared_symbols(tree, ast_class)
    for name, symbol in declared.items():
        flat = flat_class.symbols.get(name)
        if flat is None:
            continue
        for prefix in ("input", "output"):
            if prefix in symbol.prefixes and prefix not in flat.prefixes:
                flat.prefixes.append(prefix)
        if symbol.comment and not flat.comment:
            flat.comment = symbol.comment
    return ast_class.comment or ""


def _experiment(ast_class) -> dict[str, float]:
    """The numbers of ``annotation(experiment(StopTime = ..., ...))``, by name."""
    from pymoca import ast

    found = {}
    for argument in getattr(ast_class.annotation, "arguments", None) or ():
        element = argument.value
        if not isinstance(element, ast.ElementModification) or str(element.component) != "experiment":
            continue
        for modification in element.modifications:
            for setting in getattr(modification, "arguments", ()):
                value = setting.value
                if isinstance(value, ast.ElementModification) and value.modifications:
                    number = getattr(value.modifications[0], "value", None)
                    if isinstance(number, (int, float)) and not isinstance(number, bool):
                        found[str(value.component)] = float(number)
    return found


def _short_class_target(tree, ast_class, type_name: str) -> str | None:
    """The class a short class ``type_name`` of ``ast_class`` (or of a class it extends) stands
    for, with the redeclarations of the extends clauses: ``Circuit`` -> the refrigeration model."""
    for clause in ast_class.extends:
        for arg in getattr(clause.class_modification, "arguments", []):
            value = getattr(arg, "value", None)
            if getattr(value, "name", None) == type_name and getattr(value, "component", None) is not None:
                return ".".join(value.component.to_tuple())
    local = ast_class.classes.get(type_name)
    if local is not None and local.extends:
        return ".".join(local.extends[0].component.to_tuple())
    for clause in ast_class.extends:
        try:
            found = _short_class_target(tree, _lookup(tree, ast_class, clause.component.to_tuple()), type_name)
        except KeyError:
            continue
        if found:
            return found
    return None


def _component_descriptions(ast_class, names, tree=None) -> dict[str, str]:
    """The Modelica comment of each flat name's declaration (``a.b.c``: ``c`` in the class of
    ``a.b``), found by pymoca's name lookup; names it cannot resolve are left out."""
    from pymoca.tree._name_lookup import find_name

    found, declared_symbols = {}, None
    for name in names:
        try:
            symbol = find_name(ast_class, name)
        except Exception:  # noqa: BLE001 - a description is optional; the lookup may not reach it
            # pymoca resolves a component of a replaceable (short) class in the wrong scope: look
            # the rest of the name up in the class the short class stands for
            head, _, rest = name.partition(".")
            if declared_symbols is None and tree is not None:
                declared_symbols = _declared_symbols(tree, ast_class)
            declared = declared_symbols.get(head) if declared_symbols is not None and rest else None
            target = None if declared is None else _short_class_target(tree, ast_class, str(declared.type))
            try:
                symbol = find_name(_find_class(tree, target), rest) if target else None
            except Exception:  # noqa: BLE001
                symbol = None
            if symbol is None:
                continue
        comment = getattr(symbol, "comment", "")
        if isinstance(comment, str) and comment:
            found[name] = comment
    return found


def _python_type_name(v) -> str:
    return {bool: "Boolean", int: "Integer"}.get(getattr(v, "python_type", float), "Real")


def _generate_casadi(tree, model_name: str):
    from pymoca import ast
    from pymoca.backends.casadi import generator

    pymoca_patches.apply()
    options = generator._merge_default_options({})
    flat_tree = generator.flatten(tree, ast.ComponentRef.from_string(model_name))
    flat_class = flat_tree.classes[model_name]
    description = _restore_top_level_declarations(_find_class(tree, model_name), flat_class, tree)
    for name, function in flat_tree.classes.items():
        if name != model_name:  # the functions the model calls, e.g. input Units.Temperature T
            _restore_top_level_declarations(_find_class(tree, name), function)
    casadi_gen = generator.Generator(flat_tree, model_name, options)
    generator.GeneratorWalker().walk(casadi_gen, flat_tree)
    model = casadi_gen.model
    comments = {n: s.comment for n, s in flat_class.symbols.items() if s.comment}
    ast_class = _find_class(tree, model_name)
    comments.update(_component_descriptions(ast_class, [n for n in flat_class.symbols if n not in comments], tree))
    return model, comments, description, _experiment(ast_class)


def class_interface(library: Path, model_name: str) -> tuple[str, dict[str, float], dict[str, frozenset[str]]]:
    """Description, ``experiment`` annotation and top-level declarations (name -> prefixes such
    as ``input``, inherited ones included) of ``model_name``, from the parsed library."""
    tree = _parse_library(Path(library))
    ast_class = _find_class(tree, model_name)
    declarations = {name: frozenset(symbol.prefixes) for name, symbol in _declared_symbols(tree, ast_class).items()}
    return ast_class.comment or "", _experiment(ast_class), declarations


def _as_float(value):
    """A float for numeric MX/number values, else None."""
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, (ca.MX, ca.DM)) and value.is_constant():
        return float(ca.DM(ca.evalf(value)) if isinstance(value, ca.MX) else value)
    return None


def flatten_model(library: Path, model_name: str) -> FlatModel:
    """Flatten ``model_name`` of the library folder into scalar SX equations."""
    tree = _parse_library(Path(library))
    model, comments, description, experiment = _generate_casadi(tree, model_name)

    groups = {
        "state": list(model.states),
        "input": list(model.inputs),
        "parameter": list(model.parameters),
        "algebraic": [],
    }
    for v in model.alg_states:
        # Inputs restored from the AST sit among pymoca's algebraic states.
        groups["input" if "input" in v.prefixes else "algebraic"].append(v)
    outputs = set(model.outputs) | {
        v.symbol.name() for v in model.alg_states + model.states if "output" in v.prefixes
    }
    for v in model.states + model.alg_states + model.inputs + model.parameters:
        if v.symbol.numel() != 1:
            raise NotImplementedError(f"{model_name}: non-scalar variable {v.symbol.name()}")

    mx_symbols = [v.symbol for v in model.der_states] + [v.symbol for g in groups.values() for v in g]
    time_mx = _free_time_symbol(model, mx_symbols + [c.symbol for c in model.constants])
    if time_mx is not None:
        mx_symbols.append(time_mx)
    mx_symbols += [c.symbol for c in model.constants]
    sx_of = {}
    flat: dict[str, list[FlatVariable]] = {k: [] for k in groups}
    derivatives = [ca.SX.sym("der(" + v.symbol.name() + ")") for v in model.states]
    for v, d in zip(model.der_states, derivatives):
        sx_of[v.symbol.name()] = d
    for kind, variables in groups.items():
        for v in variables:
            name = v.symbol.name()
            sx = ca.SX.sym(name)
            sx_of[name] = sx
            flat[kind].append(
                FlatVariable(
                    name=name,
                    kind=kind,
                    symbol=sx,
                    type=_python_type_name(v),
                    unit=getattr(v, "unit", None) or "",
                    display_unit=getattr(v, "displayUnit", None) or "",
                    description=comments.get(name, "") or "",
                    output=name in outputs,
                    nominal=_finite(_as_float(v.nominal), 1.0),
                    min=_as_float(v.min),
                    max=_as_float(v.max),
                )
            )
    time_sx = None
    if time_mx is not None:
        time_sx = sx_of["time"] = ca.SX.sym("time")
    constant_values = [_constant_value(c) for c in model.constants]
    sx_inputs = [sx_of[s.name()] for s in mx_symbols[: len(mx_symbols) - len(constant_values)]]
    sx_inputs += [ca.SX(c) for c in constant_values]

    def to_sx(expressions):
        expressions = [ca.MX(e) for e in expressions]
        if not expressions:
            return []
        f = ca.Function("f", mx_symbols, expressions).expand()
        return [ca.SX(e) for e in f.call(sx_inputs)]

    equations = [e for e in to_sx(model.equations)]
    equations = [ca.vertsplit(e) if e.numel() > 1 else [e] for e in equations]
    equations = [e for group in equations for e in group]

    pymoca_vars = model.states + groups["input"] + model.parameters + groups["algebraic"]
    flat_vars = flat["state"] + flat["input"] + flat["parameter"] + flat["algebraic"]
    attribute_exprs = []
    for v in pymoca_vars:
        attribute_exprs.append(v.start if v.start is not None else 0.0)
        attribute_exprs.append(v.value if v in model.parameters else 0.0)
    attribute_sx = to_sx(attribute_exprs)
    for i, fv in enumerate(flat_vars):
        start, value = attribute_sx[2 * i], attribute_sx[2 * i + 1]
        fv.start = _number_or_expr(start)
        if fv.kind == "parameter":
            fv.value = _number_or_expr(value)
            if isinstance(fv.value, float) and math.isnan(fv.value):
                raise ValueError(f"{model_name}: parameter {fv.name} has no value")
    return FlatModel(
        name=model_name,
        states=flat["state"],
        derivatives=derivatives,
        inputs=flat["input"],
        parameters=flat["parameter"],
        algebraics=flat["algebraic"],
        equations=equations,
        description=description,
        time=time_sx,
        experiment=experiment,
    )


def _free_time_symbol(model, known):
    """The MX symbol of ``time`` if the equations use it; any other free symbol is an error."""
    names = {s.name() for s in known}
    free = {}
    for e in model.equations:
        for s in ca.symvar(ca.MX(e)):
            if s.name() not in names:
                free[s.name()] = s
    unknown = sorted(set(free) - {"time"})
    if unknown:
        raise ValueError(f"undeclared symbols in the equations: {', '.join(unknown)}")
    return free.get("time")


def _finite(x, default):
    return x if x is not None and math.isfinite(x) and x != 0 else default


def _constant_value(constant):
    value = _as_float(constant.value)
    if value is None:
        raise NotImplementedError(f"constant {constant.symbol.name()} without a numeric value")
    return value


def _number_or_expr(sx: ca.SX):
    return float(ca.DM(sx)) if sx.is_constant() else sx
