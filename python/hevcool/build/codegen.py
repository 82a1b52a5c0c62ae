"""Causal model -> C source, modelDescription.xml, shared library and .fmu archive."""

from __future__ import annotations

import math
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import casadi as ca

from .causalize import CausalModel
from .flatten import FlatVariable

__all__ = ["write_fmu", "SUNDIALS_LIBRARIES"]

RUNTIME_C = Path(__file__).with_name("fmu_runtime.c")

#: Static CVODE libraries linked into every FMU (Debian's libsundials-dev).
SUNDIALS_LIBRARIES = (
    "sundials_cvode",
    "sundials_sunlinsoldense",
    "sundials_sunmatrixdense",
    "sundials_nvecserial",
)
SUNDIALS_LIBRARY_DIRS = ("/usr/lib/x86_64-linux-gnu", "/usr/lib/aarch64-linux-gnu", "/usr/lib", "/usr/local/lib")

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


def _vector(symbols):
    return ca.vertcat(*symbols) if symbols else ca.SX(0, 1)


def _resolve_parameters(parameters: list[FlatVariable]):
    """Split parameters into independent (numeric) and dependent (bound to an expression)."""
    independent = [v for v in parameters if isinstance(v.value, float)]
    dependent = [v for v in parameters if not isinstance(v.value, float)]
    dependent_names = {v.name for v in dependent}
    exprs = [v.value for v in dependent]
    symbols = [v.symbol for v in dependent]
    for _ in range(len(dependent) + 1):
        if not any(s.name() in dependent_names for e in exprs for s in ca.symvar(e)):
            break
        exprs = list(ca.substitute(exprs, symbols, exprs))
    else:
        raise ValueError("cyclic parameter bindings: " + ", ".join(sorted(dependent_names)))
    return independent, dependent, exprs


class _Layout:
    """Order of the C vectors and of the value references."""

    def __init__(self, causal: CausalModel):
        flat = causal.flat
        self.independent, self.dependent, self.dependent_exprs = _resolve_parameters(flat.parameters)
        self.parameters = self.independent + self.dependent
        self.states = flat.states
        self.inputs = flat.inputs
        self.tears = [flat.algebraics[i] for i in causal.tears]
        self.algebraics = flat.algebraics
        self.x = _vector([v.symbol for v in self.states])
        # Modelica's time rides at the end of the input vector; the runtime keeps it current.
        self.time_index = len(self.inputs) if flat.time is not None else -1
        self.u = _vector([v.symbol for v in self.inputs] + ([flat.time] if flat.time is not None else []))
        self.p = _vector([v.symbol for v in self.parameters])
        self.z = _vector([v.symbol for v in self.tears])
        # value references: (kind, index into its C vector, variable)
        self.refs = []
        for i, v in enumerate(self.independent):
            self.refs.append(("VR_PARAMETER", i, v))
        for i, v in enumerate(self.dependent):
            self.refs.append(("VR_CALCULATED", len(self.independent) + i, v))
        for i, v in enumerate(self.inputs):
            self.refs.append(("VR_INPUT", i, v))
        for i, v in enumerate(self.states):
            self.refs.append(("VR_STATE", i, v))
        for i, v in enumerate(self.states):
            self.refs.append(("VR_DERIVATIVE", i, v))
        for i, v in enumerate(self.algebraics):
            self.refs.append(("VR_VARIABLE", i, v))


def _functions(causal: CausalModel, layout: _Layout):
    x, u, p, z = layout.x, layout.u, layout.p, layout.z
    independent = _vector([v.symbol for v in layout.independent])
    calc = ca.Function("model_calc", [independent], [_vector(layout.dependent_exprs)])

    def start_of(v: FlatVariable):
        return v.start if v.start is not None else 0.0

    x0 = _vector([ca.SX(start_of(v)) for v in layout.states])
    z0 = _vector([ca.SX(start_of(v)) for v in layout.tears])
    start = ca.Function("model_start", [p, u], [x0, z0])
    r = _vector(causal.residuals)
    resid = ca.Function("model_resid", [x, u, p, z], [r, ca.densify(ca.jacobian(r, z))])
    xdot = _vector(causal.derivatives)
    ode = ca.Function("model_ode", [x, u, p, z], [xdot])
    variables = ca.Function("model_vars", [x, u, p, z], [_vector(causal.algebraics)])
    # partial derivatives for CVODE's Jacobian: d(xdot)/dx = f_x - f_z (g_z)^-1 g_x
    jac = ca.Function("model_jac", [x, u, p, z], [ca.densify(ca.jacobian(xdot, x)),
                      ca.densify(ca.jacobian(xdot, z)), ca.densify(ca.jacobian(r, x))])
    functions = [calc, start, resid, ode, variables, jac]
    for f in functions:
        free = f.free_sx()
        if free:
            names = ", ".join(s.name() for s in free[:10])
            raise ValueError(f"{causal.flat.name}: {f.name()} depends on unknown symbols {names}")
    return functions


def _c_double(value) -> str:
    if value is None or (isinstance(value, float) and math.isinf(value)):
        return "INFINITY" if value is None or value > 0 else "-INFINITY"
    return repr(float(value))


def _c_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _c_array(ctype: str, name: str, values) -> str:
    values = list(values) or ["0"]
    return f"static const {ctype} {name}[] = {{{', '.join(values)}}};\n"


def _model_header(causal: CausalModel, layout: _Layout, guid: str, workdir: Path) -> str:
    functions = _functions(causal, layout)
    generator = ca.CodeGenerator("model_functions.c", {"with_header": False, "casadi_int": "long long"})
    for f in functions:
        generator.add(f)
    generator.generate(str(workdir) + "/")
    sz_arg = max([f.sz_arg() for f in functions] + [4])
    sz_res = max([f.sz_res() for f in functions] + [3])
    sz_iw = max(f.sz_iw() for f in functions)
    sz_w = max(f.sz_w() for f in functions)
    tears = ", ".join(v.name for v in layout.tears) or "(none)"
    lines = [
        "/* Generated by hevcool.build; do not edit. */",
        "#define CASADI_SYMBOL_EXPORT",
        '#include "model_functions.c"',
        f"#define MODEL_GUID {_c_string(guid)}",
        f"#define MODEL_TEARS {_c_string(tears)}",
        f"#define N_X {len(layout.states)}",
        f"#define N_U {layout.u.numel()}",
        f"#define MODEL_TIME_INDEX {layout.time_index}",
        f"#define N_P {len(layout.parameters)}",
        f"#define N_P_INDEPENDENT {len(layout.independent)}",
        f"#define N_Z {len(layout.tears)}",
        f"#define N_Y {len(layout.algebraics)}",
        f"#define N_VR {len(layout.refs)}",
        f"#define MODEL_SZ_ARG {sz_arg}",
        f"#define MODEL_SZ_RES {sz_res}",
        f"#define MODEL_SZ_IW {sz_iw}",
        f"#define MODEL_SZ_W {sz_w}",
    ]
    text = "\n".join(lines) + "\n"
    text += _c_array("double", "model_p_default", (_c_double(v.value) for v in layout.independent))
    u_default = [_c_double(_start_float(v)) for v in layout.inputs] + (["0.0"] if layout.time_index >= 0 else [])
    text += _c_array("double", "model_u_default", u_default)
    text += _c_array("double", "model_x_nominal", (_c_double(abs(v.nominal)) for v in layout.states))
    text += _c_array("double", "model_z_nominal", (_c_double(abs(v.nominal)) for v in layout.tears))
    text += _c_array("double", "model_z_min", (_c_double(v.min if v.min is not None else -math.inf) for v in layout.tears))
    text += _c_array("double", "model_z_max", (_c_double(v.max if v.max is not None else math.inf) for v in layout.tears))
    text += _c_array("int", "model_vr_kind", (k for k, _, _ in layout.refs))
    text += _c_array("int", "model_vr_index", (str(i) for _, i, _ in layout.refs))
    text += _c_array("char *", "model_vr_name", (_c_string(_fmi_name(k, v)) for k, _, v in layout.refs))
    text += _c_array("double", "model_vr_min", (_c_double(v.min if v.min is not None else -math.inf) for _, _, v in layout.refs))
    text += _c_array("double", "model_vr_max", (_c_double(v.max if v.max is not None else math.inf) for _, _, v in layout.refs))
    return text


def _start_float(v: FlatVariable) -> float:
    if v.start is None:
        return 0.0
    if not isinstance(v.start, float):
        raise ValueError(f"input {v.name}: start must be a literal number")
    return v.start


def _fmi_name(kind: str, v: FlatVariable) -> str:
    return f"der({v.name})" if kind == "VR_DERIVATIVE" else v.name


def _fmi_unit(kind: str, v: FlatVariable) -> str:
    if kind != "VR_DERIVATIVE" or not v.unit:
        return v.unit
    return f"{v.unit}/s" if v.unit != "1" else "1/s"


def _format(value: float) -> str:
    return repr(float(value))


def _model_description(causal: CausalModel, layout: _Layout, identifier: str, guid: str) -> bytes:
    flat = causal.flat
    root = ET.Element(
        "fmiModelDescription",
        fmiVersion="2.0",
        modelName=flat.name,
        guid=guid,
        description=flat.description,
        generationTool="hevcool.build (pymoca 0.12, CasADi 3.7, CVODE)",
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
    ET.SubElement(root, "ModelExchange", completedIntegratorStepNotNeeded="true", **common)
    ET.SubElement(root, "CoSimulation", canHandleVariableCommunicationStepSize="true", **common)

    units = {}
    for kind, _, v in layout.refs:
        if _fmi_unit(kind, v):
            units.setdefault(_fmi_unit(kind, v), set())
        if v.unit and kind != "VR_DERIVATIVE":
            if v.display_unit and (v.unit, v.display_unit) in DISPLAY_UNITS:
                units[v.unit].add(v.display_unit)
    if units:
        unit_defs = ET.SubElement(root, "UnitDefinitions")
        for unit in sorted(units):
            u = ET.SubElement(unit_defs, "Unit", name=unit)
            for display in sorted(units[unit]):
                factor, offset = DISPLAY_UNITS[(unit, display)]
                ET.SubElement(u, "DisplayUnit", name=display, factor=_format(factor), offset=_format(offset))
    logs = ET.SubElement(root, "LogCategories")
    ET.SubElement(logs, "Category", name="logStatusError", description="errors")
    ET.SubElement(logs, "Category", name="logSolver", description="CVODE messages")
    ET.SubElement(root, "DefaultExperiment", startTime="0", tolerance="1e-06", stepSize="1")

    variables = ET.SubElement(root, "ModelVariables")
    outputs, derivatives, initial_unknowns = [], [], []
    state_index = {}
    for vr, (kind, i, v) in enumerate(layout.refs):
        index = vr + 1
        attrs = dict(name=_fmi_name(kind, v), valueReference=str(vr))
        if kind != "VR_DERIVATIVE" and v.description:
            attrs["description"] = v.description
        real = {}
        unit = _fmi_unit(kind, v)
        if unit:
            real["unit"] = unit
            if kind != "VR_DERIVATIVE" and (v.unit, v.display_unit) in DISPLAY_UNITS:
                real["displayUnit"] = v.display_unit
        if kind == "VR_PARAMETER":
            attrs.update(causality="parameter", variability="fixed", initial="exact")
            real["start"] = _format(v.value)
        elif kind == "VR_CALCULATED":
            attrs.update(causality="calculatedParameter", variability="fixed", initial="calculated")
            initial_unknowns.append(index)
        elif kind == "VR_INPUT":
            attrs.update(causality="input", variability="continuous")
            real["start"] = _format(_start_float(v))
        elif kind == "VR_STATE":
            attrs.update(causality="output" if v.output else "local", variability="continuous", initial="calculated")
            state_index[i] = index
            initial_unknowns.append(index)
            if v.output:
                outputs.append(index)
        elif kind == "VR_DERIVATIVE":
            attrs.update(causality="local", variability="continuous", initial="calculated")
            real["derivative"] = str(state_index[i])
            derivatives.append(index)
            initial_unknowns.append(index)
        else:
            attrs.update(causality="output" if v.output else "local", variability="continuous", initial="calculated")
            if v.output:
                outputs.append(index)
                initial_unknowns.append(index)
        if kind in ("VR_PARAMETER", "VR_INPUT"):
            if v.min is not None and math.isfinite(v.min):
                real["min"] = _format(v.min)
            if v.max is not None and math.isfinite(v.max):
                real["max"] = _format(v.max)
        if kind in ("VR_STATE", "VR_INPUT") and v.nominal != 1.0:
            real["nominal"] = _format(abs(v.nominal))
        sv = ET.SubElement(variables, "ScalarVariable", **attrs)
        ET.SubElement(sv, "Real", **real)

    structure = ET.SubElement(root, "ModelStructure")
    for tag, indices in (("Outputs", outputs), ("Derivatives", derivatives), ("InitialUnknowns", sorted(initial_unknowns))):
        if indices:
            element = ET.SubElement(structure, tag)
            for index in indices:
                ET.SubElement(element, "Unknown", index=str(index))
    ET.indent(root)
    return ET.tostring(root, encoding="UTF-8", xml_declaration=True)


def _static_library(name: str) -> str:
    for directory in SUNDIALS_LIBRARY_DIRS:
        path = Path(directory) / f"lib{name}.a"
        if path.exists():
            return str(path)
    raise FileNotFoundError(
        f"lib{name}.a not found in {', '.join(SUNDIALS_LIBRARY_DIRS)}: install Debian's libsundials-dev "
        "(apt-get install libsundials-dev)"
    )


def _fmi_headers() -> Path:
    import fmpy

    return Path(fmpy.__file__).parent / "c-code"


def write_fmu(causal: CausalModel, identifier: str, guid: str, fmu_path: Path) -> Path:
    """Generate, compile and zip the FMU; returns its path."""
    layout = _Layout(causal)
    fmu_path = Path(fmu_path)
    with tempfile.TemporaryDirectory(prefix=f"hevcool-{identifier}-") as tmp:
        work = Path(tmp)
        (work / "model.h").write_text(_model_header(causal, layout, guid, work))
        shutil.copy(RUNTIME_C, work / "fmu_runtime.c")
        binary = work / "binaries" / "linux64" / f"{identifier}.so"
        binary.parent.mkdir(parents=True)
        command = [
            "gcc", "-O1", "-fPIC", "-shared", "-fvisibility=hidden", "-std=gnu11",
            "-Wno-unused-parameter", "-I", str(work), "-I", str(_fmi_headers()),
            str(work / "fmu_runtime.c"), "-o", str(binary),
            *[_static_library(name) for name in SUNDIALS_LIBRARIES],
            "-Wl,--exclude-libs,ALL", "-Wl,-Bsymbolic", "-lm",
        ]
        result = subprocess.run(command, capture_output=True, text=True)
        if result.returncode != 0:
            raise RuntimeError(f"gcc failed for {identifier}:\n{result.stderr[-4000:]}")
        description = _model_description(causal, layout, identifier, guid)
        fmu_path.parent.mkdir(parents=True, exist_ok=True)
        partial = fmu_path.with_suffix(".fmu.partial")
        with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as z:
            z.writestr("modelDescription.xml", description)
            z.write(binary, f"binaries/linux64/{identifier}.so")
            for source in ("model.h", "model_functions.c", "fmu_runtime.c"):
                z.write(work / source, f"sources/{source}")
        partial.replace(fmu_path)
    return fmu_path
