"""The FMUs' parameter defaults from the project's data files (``python/hevcool/data/*.toml``).

A calibrated or derived value has one home, its data file, written by the calibration commands
(``python -m hevcool.calibration.cabin``, ``...heat_exchangers``, ``...compressor --write``). The
build makes it the FMU's default, so that an FMU run standalone (fmpy, OMSimulator, libcosimpy, an
SSP file) carries the calibrated value; hevcool itself also sets the vehicle's values at
instantiation (:mod:`hevcool.vehicle`). The ``.mo`` files keep a nominal value of each such
parameter (before calibration, or at the time of writing), documented as such.

* pymoca path: the values replace the bindings of the flat model's parameters (and the start
  values of inputs) after flattening (:func:`apply_to_flat`);
* omc path: the build writes a wrapper ``model NAME_defaults extends Model(p = v, ...)`` into its
  own output folder and builds that (:func:`wrapper_text`).

The values are part of the FMU's rebuild hash (:func:`hash_text`).
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path
from typing import Mapping

from ..tomlfile import read_toml
from . import BuildError

__all__ = ["DATA_DIR", "MODEL_DEFAULTS", "Table", "Value", "DefaultsError", "data_values", "resolve",
           "apply_to_flat", "wrapper_class_name", "wrapper_text", "hash_text", "fmu_mismatches"]

DATA_DIR = Path(__file__).resolve().parents[1] / "data"


class DefaultsError(BuildError):
    """A data-file value that does not fit the model (one-line message naming file and key)."""


@dataclasses.dataclass(frozen=True)
class Table:
    """Every entry of ``table`` (dotted) of ``data_file``, its ``value`` or the number itself,
    becomes the default of the model variable ``prefix + key``."""

    data_file: str
    table: str
    prefix: str = ""
    #: keys that the model binds itself (e.g. ThermalSystemFMU passes its own T_wall_start on)
    exclude: frozenset[str] = frozenset()
    #: only the keys the model declares at its top level (a rig that shares some parameters)
    declared_only: bool = False


@dataclasses.dataclass(frozen=True)
class Value:
    """One entry ``key`` (dotted) of ``data_file`` as the default of ``variable``."""

    data_file: str
    key: str
    variable: str


_REFRIGERATION = Table("refrigeration.toml", "parameters")
_CIRCUIT = Table("refrigeration.toml", "parameters", prefix="refrigeration.", exclude=frozenset({"T_wall_start"}))
_R1234YF_CHARGE = "start.charge_R1234yf"
_BATTERY = Table("battery.toml", "parameters")
#: the battery loop of the thermal-system FMUs: without the battery FMU's own ideal chiller (the
#: refrigeration circuit's chiller takes its place) and the start values the top level passes on
_LOOP = Table("battery.toml", "parameters", prefix="cooling.", exclude=frozenset({
    "V_chiller", "C_wall_chiller", "T_chiller_min", "dT_chiller_fade", "T_chiller_start",
    "T_batt_start", "T_supply_start", "T_return_start", "T_tank_start"}))

#: model class -> the data-file values that become its defaults, in order (later ones win)
MODEL_DEFAULTS: dict[str, tuple[Table | Value, ...]] = {
    "HEVCooling.Cabin.CabinFMU": (Table("cabin.toml", "parameters"),),
    "HEVCooling.Battery.BatteryFMU": (_BATTERY,),
    "HEVCooling.Refrigeration.RefrigerationFMU": (_REFRIGERATION,),
    "HEVCooling.Refrigeration.RefrigerationFMU_R1234yf": (
        _REFRIGERATION, Value("refrigeration.toml", _R1234YF_CHARGE, "m_charge_start")),
    "HEVCooling.Refrigeration.Validation.RatingPoints": (
        Table("refrigeration.toml", "parameters", declared_only=True),
        Table("refrigeration.toml", "calibration.rig")),
    "HEVCooling.Systems.ThermalSystemFMU": (_CIRCUIT, _LOOP),
    "HEVCooling.Systems.ThermalSystemFMU_R1234yf": (
        _CIRCUIT, Value("refrigeration.toml", _R1234YF_CHARGE, "refrigeration.m_charge_start"), _LOOP),
}


def _dotted(data: dict, key: str, where: str):
    node = data
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            raise DefaultsError(f"{where}: no [{key}]")
        node = node[part]
    return node


def _number(entry, where: str) -> float | bool:
    value = entry["value"] if isinstance(entry, dict) else entry
    if isinstance(value, bool):
        return value
    if not isinstance(value, (int, float)) or not math.isfinite(value):
        raise DefaultsError(f"{where}: {value!r} is not a finite number")
    return float(value)


def data_values(model_name: str, data_dir: Path | None = None) -> dict[str, tuple[Table | Value, float | bool]]:
    """{variable: (source, value)} of every data-file value of ``model_name`` (empty for a
    model without data files), before :func:`resolve` picks those the model declares."""
    out: dict[str, tuple[Table | Value, float | bool]] = {}
    files: dict[str, dict] = {}
    for source in MODEL_DEFAULTS.get(model_name, ()):
        path = Path(data_dir or DATA_DIR) / source.data_file
        if source.data_file not in files:
            files[source.data_file] = read_toml(path, "data file", DefaultsError)
        data = files[source.data_file]
        if isinstance(source, Value):
            out[source.variable] = (source, _number(_dotted(data, source.key, str(path)), f"{path} {source.key}"))
            continue
        for key, entry in _dotted(data, source.table, str(path)).items():
            if key not in source.exclude:
                out[source.prefix + key] = (source, _number(entry, f"{path} [{source.table}] {key}"))
    return out


def resolve(model_name: str, declarations: Mapping[str, frozenset[str]],
            data_dir: Path | None = None) -> dict[str, tuple[str, float | bool]]:
    """{variable: (kind, value)}: ``kind`` is ``"start"`` for a top-level input (its start value
    is set) and ``"parameter"`` otherwise. ``declarations``: the model's top-level names with
    their prefixes (inherited ones included)."""
    out = {}
    for variable, (source, value) in data_values(model_name, data_dir).items():
        head = variable.split(".")[0]
        if head not in declarations:
            if isinstance(source, Table) and source.declared_only:
                continue
            raise DefaultsError(f"{Path(data_dir or DATA_DIR) / source.data_file}: {variable} is not declared "
                                f"by {model_name}")
        out[variable] = ("start" if "input" in declarations[head] and head == variable else "parameter", value)
    return out


def apply_to_flat(flat, values: Mapping[str, tuple[str, float | bool]]) -> None:
    """Make ``values`` (of :func:`resolve`) the defaults of the flat model: a parameter's binding
    must be a literal (an independent parameter), so the FMU's interface stays the same."""
    parameters = {v.name: v for v in flat.parameters}
    inputs = {v.name: v for v in flat.inputs}
    for name, (kind, value) in values.items():
        target = (inputs if kind == "start" else parameters).get(name)
        if target is None:
            raise DefaultsError(f"{flat.name}: {name} is not {'an input' if kind == 'start' else 'a parameter'} "
                                f"of the flat model")
        if kind == "start":
            target.start = float(value)
        elif not isinstance(target.value, float):
            raise DefaultsError(f"{flat.name}: parameter {name} is bound to an expression "
                                f"({target.value}); a data file cannot set its default")
        else:
            target.value = float(value)


def _modelica(value: float | bool) -> str:
    return ("true" if value else "false") if isinstance(value, bool) else repr(float(value))


def _modifiers(values: Mapping[str, tuple[str, float | bool]], indent: str) -> list[str]:
    """Modelica modifiers, nested by component: ``refrigeration(A_air_cond = 7.99, ...)``."""
    nested: dict[str, dict] = {}
    lines = []
    for name, (kind, value) in values.items():
        head, _, rest = name.partition(".")
        if rest:
            nested.setdefault(head, {})[rest] = (kind, value)
        elif kind == "start":
            lines.append(f"{indent}{name}(start = {_modelica(value)})")
        else:
            lines.append(f"{indent}{name} = {_modelica(value)}")
    for head, inner in nested.items():
        lines.append(f"{indent}{head}(\n" + ",\n".join(_modifiers(inner, indent + "  ")) + ")")
    return lines


def wrapper_class_name(identifier: str) -> str:
    return f"{identifier}_defaults"


def wrapper_text(identifier: str, model_name: str, values: Mapping[str, tuple[str, float | bool]],
                 description: str = "", experiment: Mapping[str, float] | None = None) -> str:
    """A top-level Modelica class that extends ``model_name`` with ``values`` as modifiers, with
    the model's description and experiment annotation (annotations are not inherited)."""
    comment = f" {json.dumps(description, ensure_ascii=False)}" if description else ""
    body = ",\n".join(_modifiers(values, "    "))
    text = [f"model {wrapper_class_name(identifier)}{comment}",
            f"  extends {model_name}" + (f"(\n{body})" if body else "") + ";"]
    if experiment:
        settings = ", ".join(f"{k}={_modelica(v)}" for k, v in experiment.items())
        text.append(f"  annotation(experiment({settings}));")
    text.append(f"end {wrapper_class_name(identifier)};")
    return "\n".join(text) + "\n"


def hash_text(model_name: str, data_dir: Path | None = None) -> str:
    """The data-file values of ``model_name`` as text for the rebuild hash."""
    values = {k: v for k, (_, v) in data_values(model_name, data_dir).items()}
    return json.dumps(values, sort_keys=True)


def fmu_mismatches(fmu: Path, model_name: str, data_dir: Path | None = None) -> list[str]:
    """Where the built ``fmu`` of ``model_name`` does not carry its data-file values as defaults
    (empty when it does): a stale or wrongly built FMU."""
    from fmpy import read_model_description

    start = {v.name: v.start for v in read_model_description(str(fmu)).modelVariables}
    problems = []
    for variable, (source, value) in data_values(model_name, data_dir).items():
        where = f"{source.data_file} {source.key if isinstance(source, Value) else source.table}"
        if variable not in start:
            if not (isinstance(source, Table) and source.declared_only):
                problems.append(f"{Path(fmu).name} has no variable {variable} ({where})")
            continue
        found = start[variable]
        same = (found == str(value).lower() if isinstance(value, bool)
                else found is not None and math.isclose(float(found), value, rel_tol=1e-12, abs_tol=0.0))
        if not same:
            problems.append(f"{Path(fmu).name}: {variable} defaults to {found}, {where} has {value!r}")
    return problems
