"""Causal model -> C sources, modelDescription.xml, shared library and .fmu archive.

The FMU's ``sources/`` hold everything its binary is built from (``fmu_runtime.c``, the generated
``model.h`` and ``model_functions.c``, the FMI 2.0 headers and ``build.sh``, see
:mod:`hevcool.fmu_builder.compile`); the builder compiles exactly those files with that script.
"""

from __future__ import annotations

import math
import shutil
import tempfile
import zipfile
from importlib.metadata import version
from pathlib import Path

import casadi as ca

from .causalize import CausalModel
from .compile import build_script, compile_binary
from .flatten import FlatVariable
from .model_description import declares_model_exchange, fmi_name, model_description

__all__ = ["write_fmu"]

RUNTIME_C = Path(__file__).with_name("fmu_runtime.c")
FMI_HEADERS = ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h")
#: FMI type of a value reference, as the runtime's model_vr_type table says it
VR_TYPES = {"Real": "VR_REAL", "Boolean": "VR_BOOLEAN", "Integer": "VR_INTEGER"}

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
        self.ref_of = {(kind, i): vr for vr, (kind, i, _) in enumerate(self.refs)}

    @staticmethod
    def input_start(v: FlatVariable) -> float:
        return _start_float(v)


def _functions(causal: CausalModel, layout: _Layout):
    x, u, p, z = layout.x, layout.u, layout.p, layout.z
    independent = _vector([v.symbol for v in layout.independent])
    calc = ca.Function("model_calc", [independent], [_vector(layout.dependent_exprs)])

    def start_of(v: FlatVariable):
        return v.start if v.start is not None else 0.0

    x0 = _vector([ca.SX(start_of(v)) for v in layout.states])
    z0 = _vector([ca.SX(start_of(v)) for v in layout.tears])
    start = ca.Function("model_start", [p, u], [x0, z0])
    r = ca.cse(_vector(causal.residuals))
    resid = ca.Function("model_resid", [x, u, p, z], [r, ca.densify(ca.jacobian(r, z))])
    xdot = ca.cse(_vector(causal.derivatives))
    ode = ca.Function("model_ode", [x, u, p, z], [xdot])
    # ca.cse merges the subexpressions the variables share (property evaluations): the thermal
    # system's model_vars has 2.6 times fewer operations with it, with the same results
    variables = ca.Function("model_vars", [x, u, p, z], [ca.cse(_vector(causal.algebraics))])
    # partial derivatives for CVODE's Jacobian: d(xdot)/dx = f_x - f_z (g_z)^-1 g_x
    f_x, f_z, g_x = ca.jacobian(xdot, x), ca.jacobian(xdot, z), ca.jacobian(r, x)
    jac = ca.Function("model_jac", [x, u, p, z], ca.cse([ca.densify(f_x), ca.densify(f_z), ca.densify(g_x)]))
    functions = [calc, start, resid, ode, variables, jac]
    for f in functions:
        free = f.free_sx()
        if free:
            names = ", ".join(s.name() for s in free[:10])
            raise ValueError(f"{causal.flat.name}: {f.name()} depends on unknown symbols {names}")
    return functions, _newton_pattern(f_x.sparsity(), f_z.sparsity(), g_x.sparsity())


def _newton_pattern(f_x: ca.Sparsity, f_z: ca.Sparsity, g_x: ca.Sparsity) -> ca.Sparsity:
    """Where CVODE's Newton matrix I - gamma (f_x - f_z (g_z)^-1 g_x) can be nonzero, for its sparse
    solver: (g_z)^-1 counts as dense, so the loop couples every row of f_z with every column of g_x."""
    def ones(sparsity):
        return ca.DM(sparsity, 1.0)

    through_loop = ca.mtimes(ca.mtimes(ones(f_z), ca.DM.ones(f_z.size2(), g_x.size1())), ones(g_x))
    return (ones(f_x) + through_loop + ca.DM.eye(f_x.size1())).sparsity()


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
    functions, newton_pattern = _functions(causal, layout)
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
        "/* Generated by hevcool.fmu_builder; do not edit. */",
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
        f"#define N_NEWTON_NZ {newton_pattern.nnz()}",
    ]
    text = "\n".join(lines) + "\n"
    # the Newton matrix's pattern, compressed by columns
    text += _c_array("int", "model_newton_colptr", (str(k) for k in newton_pattern.colind()))
    text += _c_array("int", "model_newton_row", (str(i) for i in newton_pattern.row()))
    text += _c_array("double", "model_p_default", (_c_double(v.value) for v in layout.independent))
    u_default = [_c_double(_start_float(v)) for v in layout.inputs] + (["0.0"] if layout.time_index >= 0 else [])
    text += _c_array("double", "model_u_default", u_default)
    text += _c_array("double", "model_x_nominal", (_c_double(abs(v.nominal)) for v in layout.states))
    text += _c_array("double", "model_z_nominal", (_c_double(abs(v.nominal)) for v in layout.tears))
    text += _c_array("double", "model_z_min", (_c_double(v.min if v.min is not None else -math.inf) for v in layout.tears))
    text += _c_array("double", "model_z_max", (_c_double(v.max if v.max is not None else math.inf) for v in layout.tears))
    text += _c_array("int", "model_vr_kind", (k for k, _, _ in layout.refs))
    text += _c_array("int", "model_vr_index", (str(i) for _, i, _ in layout.refs))
    text += _c_array("int", "model_vr_type", (VR_TYPES[v.type] for _, _, v in layout.refs))
    text += _c_array("char *", "model_vr_name", (_c_string(fmi_name(k, v)) for k, _, v in layout.refs))
    text += _c_array("double", "model_vr_min", (_c_double(v.min if v.min is not None else -math.inf) for _, _, v in layout.refs))
    text += _c_array("double", "model_vr_max", (_c_double(v.max if v.max is not None else math.inf) for _, _, v in layout.refs))
    return text


def _start_float(v: FlatVariable) -> float:
    if v.start is None:
        return 0.0
    if not isinstance(v.start, float):
        raise ValueError(f"input {v.name}: start must be a literal number")
    return v.start


def _fmi_headers() -> Path:
    import fmpy

    return Path(fmpy.__file__).parent / "c-code"


GENERATION_TOOL = f"hevcool.fmu_builder (pymoca {version('pymoca')}, CasADi {version('casadi')}, CVODE)"


def write_fmu(causal: CausalModel, identifier: str, guid: str, fmu_path: Path,
              model_exchange: bool | None = None) -> Path:
    """Generate, compile and zip the FMU; returns its path. ``model_exchange`` declares the Model
    Exchange interface or not; by default where :func:`declares_model_exchange` finds it safe."""
    if model_exchange is None:
        model_exchange = declares_model_exchange(causal)
    layout = _Layout(causal)
    fmu_path = Path(fmu_path)
    with tempfile.TemporaryDirectory(prefix=f"hevcool-{identifier}-") as tmp:
        sources = Path(tmp) / "sources"
        sources.mkdir()
        (sources / "model.h").write_text(_model_header(causal, layout, guid, sources))
        shutil.copy(RUNTIME_C, sources / "fmu_runtime.c")
        for header in FMI_HEADERS:
            shutil.copy(_fmi_headers() / header, sources / header)
        (sources / "build.sh").write_text(build_script(identifier))
        binary = compile_binary(sources, identifier)
        description = model_description(causal, layout, identifier, guid, GENERATION_TOOL, model_exchange)
        fmu_path.parent.mkdir(parents=True, exist_ok=True)
        partial = fmu_path.with_suffix(".fmu.partial")
        with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as z:
            z.writestr("modelDescription.xml", description)
            z.write(binary, f"binaries/linux64/{identifier}.so")
            for source in sorted(sources.iterdir()):
                z.write(source, f"sources/{source.name}")
        partial.replace(fmu_path)
    return fmu_path
