"""The FMU's ``modelDescription.xml`` (FMI 2.0), from the causal model and the value-reference layout.

Besides variables, units and the model structure it states what an importer needs to use the FMU
without reading its sources: base units (:mod:`hevcool.fmu_builder.units`), the default experiment of
the model's ``experiment`` annotation, the source files, and for every output and state derivative
the inputs and states it depends on, read from the symbolic structure (see :func:`dependencies`).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import casadi as ca

from .causalize import CausalModel
from .flatten import FlatVariable
from .units import BASE_UNITS, DISPLAY_UNITS, base_unit

__all__ = ["SOURCE_FILES", "model_description", "dependencies", "declares_model_exchange"]

#: the compilation unit listed in <SourceFiles>; it includes the other sources
SOURCE_FILES = ("fmu_runtime.c",)

#: Modelica's defaults for what an ``experiment`` annotation leaves out (MLS 18.4)
DEFAULT_EXPERIMENT = {"StartTime": 0.0, "StopTime": 1.0, "Tolerance": 1e-6}


def declares_model_exchange(causal: CausalModel) -> bool:
    """Whether Model Exchange is safe to declare: the model has no torn system, or a linear one.

    With a nonlinear torn system the derivatives exist only where the Newton iteration converges,
    and an importer's integrator evaluates them at states far from the solution (its predictor
    after an input step). The FMU then returns fmi2Discard, which FMI 2.0 leaves to the importer
    and which common ones (fmpy's CVODE) treat as fatal: the refrigeration circuit stops so after
    a compressor step. Co-Simulation runs such models with its own CVODE, which retries a failed
    right-hand side with a smaller step. See docs/fmi.md.
    """
    if not causal.tears:
        return True
    z = ca.vertcat(*[causal.flat.algebraics[i].symbol for i in causal.tears])
    return not ca.depends_on(ca.jacobian(ca.vertcat(*causal.residuals), z), z)


def _format(value: float) -> str:
    return repr(float(value))


def fmi_name(kind: str, v: FlatVariable) -> str:
    return f"der({v.name})" if kind == "VR_DERIVATIVE" else v.name


def _fmi_unit(kind: str, v: FlatVariable) -> str:
    if kind != "VR_DERIVATIVE" or not v.unit:
        return v.unit
    return f"{v.unit}/s" if v.unit != "1" else "1/s"


def _description(kind: str, v: FlatVariable) -> str:
    if kind == "VR_DERIVATIVE":
        return f"Time derivative of {v.name}" + (f" ({v.description})" if v.description else "")
    return v.description


def _start(v: FlatVariable, value: float) -> str:
    if v.type == "Boolean":
        return "true" if value != 0.0 else "false"
    if v.type == "Integer":
        return str(int(value))
    return _format(value)


def _components(causal: CausalModel) -> list[int]:
    """Component number of each tear variable: tears that share a residual are in one component."""
    n = len(causal.tears)
    parent = list(range(n))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    if n:
        z = ca.vertcat(*[causal.flat.algebraics[i].symbol for i in causal.tears])
        pattern = ca.jacobian(ca.vertcat(*causal.residuals), z).sparsity()
        for k in range(pattern.size1()):
            row = [j for j in range(n) if pattern.has_nz(k, j)]
            for j in row[1:]:
                parent[root(j)] = root(row[0])
    return [root(i) for i in range(n)]


def dependencies(causal: CausalModel, layout) -> dict[int, list[int]]:
    """For each output and state derivative (by value reference), the value references of the
    inputs and states it depends on, directly or through the torn loop.

    A tear variable depends on every input and state of the residuals of its component (tears
    coupled through shared residuals), which may list more than the exact dependencies but never
    fewer; the FMI standard allows a superset (it only costs an importer some efficiency).
    """
    flat = causal.flat
    x = [v.symbol for v in layout.states]
    u = [v.symbol for v in layout.inputs]
    knowns = ca.vertcat(*(x + u)) if x + u else ca.SX(0, 1)
    known_refs = ([layout.ref_of[("VR_STATE", i)] for i in range(len(x))]
                  + [layout.ref_of[("VR_INPUT", i)] for i in range(len(u))])
    z = ca.vertcat(*[flat.algebraics[i].symbol for i in causal.tears]) if causal.tears else ca.SX(0, 1)

    def structure(expressions):
        e = ca.vertcat(*expressions) if expressions else ca.SX(0, 1)
        on_known = ca.jacobian(e, knowns).sparsity() if knowns.numel() else None
        on_tear = ca.jacobian(e, z).sparsity() if z.numel() else None
        rows = []
        for k in range(e.numel()):
            known = {j for j in range(knowns.numel()) if on_known.has_nz(k, j)} if on_known else set()
            tears = {j for j in range(z.numel()) if on_tear.has_nz(k, j)} if on_tear else set()
            rows.append((known, tears))
        return rows

    tear_known: dict[int, set[int]] = {}
    component = _components(causal)
    for known, tears in structure(causal.residuals):
        for j in tears:
            tear_known.setdefault(component[j], set()).update(known)

    unknowns = []  # (value reference, expression)
    for kind, i, v in layout.refs:
        if kind == "VR_DERIVATIVE":
            unknowns.append((layout.ref_of[(kind, i)], causal.derivatives[i]))
        elif v.output and kind == "VR_STATE":
            unknowns.append((layout.ref_of[(kind, i)], v.symbol))
        elif v.output and kind == "VR_VARIABLE":
            unknowns.append((layout.ref_of[(kind, i)], causal.algebraics[i]))
    result = {}
    for (vr, _), (known, tears) in zip(unknowns, structure([e for _, e in unknowns])):
        for j in tears:
            known |= tear_known.get(component[j], set())
        result[vr] = sorted(known_refs[j] for j in known)
    return result


def _unit_definitions(root, layout) -> None:
    units: dict[str, set[str]] = {}
    for kind, _, v in layout.refs:
        unit = _fmi_unit(kind, v)
        if unit:
            units.setdefault(unit, set())
            if kind != "VR_DERIVATIVE" and (v.unit, v.display_unit) in DISPLAY_UNITS:
                units[unit].add(v.display_unit)
    if not units:
        return
    definitions = ET.SubElement(root, "UnitDefinitions")
    for unit in sorted(units):
        element = ET.SubElement(definitions, "Unit", name=unit)
        base = base_unit(unit)
        if base is not None:
            attributes = {k: str(base[k]) for k in BASE_UNITS if k in base}
            if base["factor"] != 1.0:
                attributes["factor"] = _format(base["factor"])
            if base["offset"] != 0.0:
                attributes["offset"] = _format(base["offset"])
            ET.SubElement(element, "BaseUnit", **attributes)
        for display in sorted(units[unit]):
            factor, offset = DISPLAY_UNITS[(unit, display)]
            ET.SubElement(element, "DisplayUnit", name=display, factor=_format(factor), offset=_format(offset))


def _default_experiment(flat) -> dict[str, str]:
    experiment = {**DEFAULT_EXPERIMENT, **flat.experiment}
    attributes = dict(startTime=_format(experiment["StartTime"]), stopTime=_format(experiment["StopTime"]),
                      tolerance=_format(experiment["Tolerance"]))
    if "Interval" in experiment:
        attributes["stepSize"] = _format(experiment["Interval"])
    return attributes


def model_description(causal: CausalModel, layout, identifier: str, guid: str, generation_tool: str,
                      model_exchange: bool) -> bytes:
    flat = causal.flat
    root = ET.Element(
        "fmiModelDescription",
        fmiVersion="2.0",
        modelName=flat.name,
        guid=guid,
        description=flat.description,
        generationTool=generation_tool,
        variableNamingConvention="structured",
        numberOfEventIndicators="0",
    )
    common = dict(
        modelIdentifier=identifier,
        canNotUseMemoryManagementFunctions="true",
        canGetAndSetFMUstate="false",
        canSerializeFMUstate="false",
        providesDirectionalDerivative="false",
    )
    interfaces = []
    if model_exchange:
        interfaces.append(ET.SubElement(root, "ModelExchange", completedIntegratorStepNotNeeded="true", **common))
    interfaces.append(ET.SubElement(root, "CoSimulation", canHandleVariableCommunicationStepSize="true", **common))
    for interface in interfaces:
        files = ET.SubElement(interface, "SourceFiles")
        for name in SOURCE_FILES:
            ET.SubElement(files, "File", name=name)

    _unit_definitions(root, layout)
    logs = ET.SubElement(root, "LogCategories")
    ET.SubElement(logs, "Category", name="logStatusError", description="errors")
    ET.SubElement(logs, "Category", name="logSolver", description="CVODE messages")
    ET.SubElement(root, "DefaultExperiment", **_default_experiment(flat))

    variables = ET.SubElement(root, "ModelVariables")
    outputs, derivatives, initial_unknowns = [], [], []
    index_of_ref = {}
    for vr, (kind, i, v) in enumerate(layout.refs):
        index = vr + 1
        index_of_ref[vr] = index
        attrs = dict(name=fmi_name(kind, v), valueReference=str(vr))
        if _description(kind, v):
            attrs["description"] = _description(kind, v)
        typed = {}
        unit = _fmi_unit(kind, v)
        if unit and v.type == "Real":
            typed["unit"] = unit
            if kind != "VR_DERIVATIVE" and (v.unit, v.display_unit) in DISPLAY_UNITS:
                typed["displayUnit"] = v.display_unit
        continuous = "continuous" if v.type == "Real" else "discrete"
        if kind == "VR_PARAMETER":
            attrs.update(causality="parameter", variability="fixed", initial="exact")
            typed["start"] = _start(v, v.value)
        elif kind == "VR_CALCULATED":
            attrs.update(causality="calculatedParameter", variability="fixed", initial="calculated")
            initial_unknowns.append(index)
        elif kind == "VR_INPUT":
            attrs.update(causality="input", variability=continuous)
            typed["start"] = _start(v, layout.input_start(v))
        elif kind == "VR_STATE":
            attrs.update(causality="output" if v.output else "local", variability="continuous", initial="calculated")
            initial_unknowns.append(index)
            if v.output:
                outputs.append(vr)
        elif kind == "VR_DERIVATIVE":
            attrs.update(causality="local", variability="continuous", initial="calculated")
            typed["derivative"] = str(index_of_ref[layout.ref_of[("VR_STATE", i)]])
            derivatives.append(vr)
            initial_unknowns.append(index)
        else:
            attrs.update(causality="output" if v.output else "local", variability=continuous, initial="calculated")
            if v.output:
                outputs.append(vr)
                initial_unknowns.append(index)
        if v.type != "Boolean" and kind in ("VR_PARAMETER", "VR_INPUT"):
            convert = _format if v.type == "Real" else (lambda b: str(int(b)))
            if v.min is not None and math.isfinite(v.min):
                typed["min"] = convert(v.min)
            if v.max is not None and math.isfinite(v.max):
                typed["max"] = convert(v.max)
        if v.type == "Real" and kind in ("VR_STATE", "VR_INPUT") and v.nominal != 1.0:
            typed["nominal"] = _format(abs(v.nominal))
        sv = ET.SubElement(variables, "ScalarVariable", **attrs)
        ET.SubElement(sv, v.type, **typed)

    depends = dependencies(causal, layout)
    structure = ET.SubElement(root, "ModelStructure")
    for tag, refs in (("Outputs", outputs), ("Derivatives", derivatives)):
        if refs:
            element = ET.SubElement(structure, tag)
            for vr in refs:
                ET.SubElement(element, "Unknown", index=str(index_of_ref[vr]),
                              dependencies=" ".join(str(index_of_ref[k]) for k in depends[vr]))
    if initial_unknowns:
        element = ET.SubElement(structure, "InitialUnknowns")
        for index in sorted(initial_unknowns):
            ET.SubElement(element, "Unknown", index=str(index))
    ET.indent(root)
    return ET.tostring(root, encoding="UTF-8", xml_declaration=True)
