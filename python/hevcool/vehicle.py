"""The vehicle definition: one vehicle file from which every submodel takes its parameters.

A vehicle file (TOML, ``docs/vehicle-file.md``) has the powertrain tables of
:mod:`hevcool.powertrain.params` (``[vehicle]``, ``[engine]``, ``[battery]``, ...) and four
thermal tables whose keys are the parameters of the thermal models:

=====================  ==============================================================  ==============
table                  what                                                            goes to
=====================  ==============================================================  ==============
``[cabin]``            cabin geometry, glazing, shell, interior, solar factors, vents  Cabin FMU
``[hvac]``             ``refrigerant``; compressor, condenser and its fan, evaporator,  ThermalSystem
                       chiller, IHX, valves, charge                                    FMU
``[battery_thermal]``  pack heat capacity, heat paths, coolant loop                    ThermalSystem
                                                                                       FMU
``[controller]``       the thermal controller's settings                               controller
=====================  ==============================================================  ==============

Each table may have a ``source`` sub-table (the provenance of its values) and a ``unit``
sub-table (a stated unit must be the one the key is given in). The thermal values are in the
units of the component data files (``data/cabin.toml``, ``refrigeration.toml``, ``battery.toml``,
``controller.toml``: SI, and rpm, bar or ppm where the controller file uses them); the paper
vehicle's values there are the defaults, with their sources.

The paper's vehicle is the default (:func:`default_vehicle`); a vehicle file overrides it key by
key, so a partial file is enough. The FMUs receive the vehicle's values as parameters at
instantiation (no rebuild per vehicle), and ``[hvac] refrigerant`` selects the thermal-system FMU
of that refrigerant. An unknown table or key, a value of the wrong type or unit, or a value outside
its physical range raises :class:`VehicleFileError` naming the file, the key and the value.
"""

from __future__ import annotations

import dataclasses
import difflib
import functools
import hashlib
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .control import ControllerParams, controller_value_si, load_controller_params
from .powertrain.params import (PARAMETER_TABLES, VehicleFileError, VehicleParams, get_value, load_vehicle,
                                parse_vehicle, with_values as powertrain_with_values)
from .tomlfile import read_toml

__all__ = ["REFRIGERANTS", "THERMAL_TABLES", "Vehicle", "VehicleFileError", "apply_controller_file",
           "controller_file_text", "default_vehicle", "load_vehicle_file", "thermal_fmu_name"]

_DATA = Path(__file__).resolve().parent / "data"

#: refrigerant -> the thermal-system FMU built with it
REFRIGERANTS = {"R134a": "ThermalSystem", "R1234yf": "ThermalSystem_R1234yf"}


@dataclasses.dataclass(frozen=True)
class ThermalTable:
    """A thermal table of the vehicle file: its keys are the ``[parameters]`` of ``data_file``
    less ``excluded`` (fluid properties, numerical settings, start values the master sets, run
    options); ``prefix`` makes a key the FMU parameter (None: controller settings)."""

    data_file: str
    prefix: str | None
    excluded: frozenset[str]
    what: str


THERMAL_TABLES = {
    "cabin": ThermalTable("cabin.toml", "", frozenset({
        "rho_air", "cp_air", "cp_vapour", "h_fg", "p_atm",          # moist-air properties
        "x_CO2_amb", "n_flow_CO2_occ", "Q_flow_sen_occ", "Q_flow_lat_occ",  # ambient, occupants
        "T_rad_ref", "constantCoefficients", "v_eps", "m_flow_eps", "tau_cond",  # numerics, tests
        "x_CO2_start", "T_air_start", "W_air_start", "T_glass_start", "T_wall_start",
        "T_int_up_start", "T_int_low_start"}), "the Cabin FMU"),
    "hvac": ThermalTable("refrigeration.toml", "refrigeration.", frozenset({
        "n_small", "m_flow_air_small", "m_flow_clnt_small", "A_leak_txv",  # numerics
        "cp_clnt_ref", "dcp_dT_clnt", "A_mu_clnt", "B_mu_clnt", "lambda_clnt",  # coolant properties
        "T_wall_start", "I_txv_start"}), "the refrigeration circuit of the ThermalSystem FMU"),
    "battery_thermal": ThermalTable("battery.toml", "cooling.", frozenset({
        "n_cells",                                  # from [battery] cells_in_series x cells_in_parallel
        "v_eps", "cp_clnt", "dcp_dT_clnt", "rho_clnt", "T_ref",
        "V_chiller", "C_wall_chiller", "T_chiller_min", "dT_chiller_fade",  # Battery FMU's own chiller
        "T_batt_start", "T_supply_start", "T_return_start", "T_tank_start", "T_chiller_start"}),
        "the battery and its cooling loop in the ThermalSystem FMU"),
    "controller": ThermalTable("controller.toml", None, frozenset({
        "ac_enabled", "battery_cooling_enabled", "max_ac"}), "the thermal controller"),
}

#: the powertrain tables and their bookkeeping tables, as in data/vehicle.toml
_POWERTRAIN_TABLES = ("meta", *PARAMETER_TABLES, "calibration", "calibration_ranges")

#: powertrain tables that a file gives whole (its calibration's record and ranges replace the
#: paper's rather than merging with them)
_WHOLE_TABLES = ("calibration", "calibration_ranges")
#: units in which a value must be > 0 (sizes, masses, capacities, resistances)
_POSITIVE_UNITS = frozenset({"m", "m2", "m3", "kg", "J/K", "J/(m2.K)", "m2.K/W", "K/W", "kg/m3",
                             "J/(kg.K)"})
#: dimensionless keys that are shares or efficiencies, 0..1, by their first letters
_FRACTION_PREFIXES = ("eta_", "alpha_", "tau_", "eps_", "f_", "F_", "k_sol_int")
#: a positive value more than this factor away from the paper vehicle's is taken as a unit slip
_PLAUSIBLE_FACTOR = 100.0


@dataclasses.dataclass(frozen=True)
class _Entry:
    value: Any
    unit: str
    source: str


@functools.lru_cache(maxsize=None)
def _defaults(table: str) -> dict[str, _Entry]:
    """The paper vehicle's entries of a thermal table, from its component data file."""
    spec = THERMAL_TABLES[table]
    data = read_toml(_DATA / spec.data_file, "data file", VehicleFileError)["parameters"]
    out = {name: _Entry(entry["value"], str(entry.get("unit", "")), str(entry["source"]))
           for name, entry in data.items() if name not in spec.excluded}
    if table == "hvac":
        out = {"refrigerant": _Entry("R134a", "", "paper, Table 1: R134a"), **out}
    return out


def _r1234yf_charge() -> _Entry:
    """The R1234yf circuit's default charge (data/refrigeration.toml ``[start]``)."""
    start = read_toml(_DATA / "refrigeration.toml", "data file", VehicleFileError)["start"]
    return _Entry(start["charge_R1234yf"], "kg", "data/refrigeration.toml [start]: R1234yf systems "
                  "are charged with about 90 % of the R134a mass (lower liquid density)")


def thermal_fmu_name(refrigerant: str) -> str:
    """The thermal-system FMU built with ``refrigerant``."""
    return REFRIGERANTS[refrigerant]


@dataclasses.dataclass(frozen=True)
class Vehicle:
    """A resolved vehicle: the powertrain parameters and the thermal tables (file units).

    Use :func:`default_vehicle` or :func:`load_vehicle_file`, and :meth:`with_values` for
    variants; the attributes below give each submodel its parameters in SI units."""

    powertrain: VehicleParams
    thermal: dict[str, dict[str, Any]]                     #: table -> key -> value (file units)
    sources: dict[str, str]                                #: "table.key" -> provenance
    source_file: str | None = None                         #: the vehicle file (None: the default)
    sha256: str | None = None                              #: hash of that file's bytes
    controller_file: str | None = None                     #: a controller file applied over it
    controller_sha256: str | None = None                   #: hash of that file's bytes

    @property
    def name(self) -> str:
        return self.powertrain.name

    @property
    def refrigerant(self) -> str:
        return self.thermal["hvac"]["refrigerant"]

    @property
    def thermal_fmu(self) -> str:
        """Name of the thermal-system FMU of this vehicle's refrigerant."""
        return thermal_fmu_name(self.refrigerant)

    @functools.cached_property
    def cabin_parameters(self) -> dict[str, float]:
        """Parameters of the Cabin FMU, SI."""
        return {key: float(value) for key, value in self.thermal["cabin"].items()}

    @functools.cached_property
    def thermal_parameters(self) -> dict[str, float]:
        """Parameters of the thermal-system FMU (refrigeration circuit and battery loop), SI."""
        hvac = {k: v for k, v in self.thermal["hvac"].items() if k != "refrigerant"}
        b = self.powertrain.battery
        circuit, loop = THERMAL_TABLES["hvac"].prefix, THERMAL_TABLES["battery_thermal"].prefix
        return {**{f"{circuit}{k}": float(v) for k, v in hvac.items()},
                **{f"{loop}{k}": float(v) for k, v in self.thermal["battery_thermal"].items()},
                f"{loop}n_cells": float(b.cells_in_series * b.cells_in_parallel)}

    @functools.cached_property
    def controller_params(self) -> ControllerParams:
        """The thermal controller's parameters, SI."""
        return _controller_params(self.thermal["controller"])

    def value(self, dotted_key: str) -> Any:
        """The value of ``"table.key"`` as the vehicle file gives it (file unit; lists as tuples).

        Raises:
            KeyError: no such key.
        """
        table, _, key = dotted_key.partition(".")
        if table in THERMAL_TABLES:
            if key not in self.thermal[table]:
                raise KeyError(f"no vehicle parameter {dotted_key!r}")
            return self.thermal[table][key]
        return get_value(self.powertrain, dotted_key)

    def with_values(self, overrides: Mapping[str, Any], where: str = "override") -> "Vehicle":
        """A copy with the values ``{"table.key": value}`` replaced (file units), validated as a
        vehicle file's are; ``where`` names their origin in errors and sources."""
        powertrain = {k: v for k, v in overrides.items() if k.partition(".")[0] not in THERMAL_TABLES}
        thermal = {k: v for k, v in overrides.items() if k.partition(".")[0] in THERMAL_TABLES}
        try:
            pt = powertrain_with_values(self.powertrain, powertrain) if powertrain else self.powertrain
        except KeyError as exc:
            raise VehicleFileError(f"{where}: {exc.args[0]}") from None
        tables = {name: dict(values) for name, values in self.thermal.items()}
        sources = {**self.sources, **{key: where for key in powertrain}}
        for dotted, value in thermal.items():
            table, _, key = dotted.partition(".")
            tables[table][key] = _thermal_value(where, table, key, value)
            sources[dotted] = f"{where}"
        _charge_follows_refrigerant(tables, sources, set(thermal), self.refrigerant)
        _check_controller(where, tables["controller"])
        return dataclasses.replace(self, powertrain=pt, thermal=tables, sources=sources)

    def to_toml(self) -> str:
        """The complete vehicle as a vehicle file (every key, units in comments)."""
        return _dump(self)

    def to_markdown(self) -> str:
        """Every key of the vehicle file as Markdown tables: key, value, unit, provenance."""
        return _markdown(self)


@functools.lru_cache(maxsize=1)
def default_vehicle() -> Vehicle:
    """The paper's vehicle: ``data/vehicle.toml`` and the thermal data files."""
    pt = load_vehicle()
    thermal = {t: {k: e.value for k, e in _defaults(t).items()} for t in THERMAL_TABLES}
    sources = {f"{t}.{k}": e.source for t in THERMAL_TABLES for k, e in _defaults(t).items()}
    return Vehicle(pt, thermal, {**pt.sources, **sources})


def load_vehicle_file(path: str | Path | None) -> Vehicle:
    """The vehicle of the file ``path`` over the paper's vehicle (None: the paper's vehicle).

    Raises:
        VehicleFileError: the file is missing or not TOML, or names an unknown table or key, or
            gives a value of the wrong type, unit or range (one line naming file, key and value).
    """
    if path is None:
        return default_vehicle()
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise VehicleFileError(f"vehicle file not found: {path}") from None
    except OSError as exc:
        raise VehicleFileError(f"{path}: cannot read the vehicle file: {exc.strerror or exc}") from None
    raw = read_toml(path, "vehicle file", VehicleFileError)
    unknown = sorted(set(raw) - set(_POWERTRAIN_TABLES) - set(THERMAL_TABLES))
    if unknown:
        raise VehicleFileError(f"{path}: unknown table(s) {unknown} (tables: "
                               f"{', '.join((*_POWERTRAIN_TABLES, *THERMAL_TABLES))})")
    base = default_vehicle()
    merged = {name: dict(table) for name, table in base.powertrain.raw.items()}
    given_sources: dict[str, str] = {}
    for name, table in _tables(raw, _POWERTRAIN_TABLES, path):
        if name in _WHOLE_TABLES:        # a record of the file's own calibration, not key by key
            merged[name] = {"source": {}}
        user_src = table.get("source", {})
        for key, value in table.items():
            if key == "source":
                continue
            merged[name][key] = value
            given_sources[f"{name}.{key}"] = _given_source(user_src, key, path)
        merged[name]["source"] = {**merged[name].get("source", {}),
                                  **{k.partition(".")[2]: v for k, v in given_sources.items()
                                     if k.startswith(name + ".")}}
    powertrain = parse_vehicle(merged, str(path))
    tables = {name: dict(values) for name, values in base.thermal.items()}
    sources = {**base.sources, **powertrain.sources, **given_sources}
    for name, table in _tables(raw, THERMAL_TABLES, path):
        units, src = _sub_tables(table, name, path)
        for key, value in table.items():
            if key in ("unit", "source"):
                continue
            tables[name][key] = _thermal_value(str(path), name, key, value, units.get(key))
            sources[f"{name}.{key}"] = _given_source(src, key, path)
    given = {f"{name}.{key}" for name in THERMAL_TABLES for key in raw.get(name, {})}
    _charge_follows_refrigerant(tables, sources, given, base.refrigerant)
    _check_controller(str(path), tables["controller"])
    return Vehicle(powertrain, tables, sources, str(path), hashlib.sha256(data).hexdigest())


def _tables(raw: dict, names, path: Path):
    """``(name, table)`` of the tables ``names`` that the file ``path`` has, each checked to be a table."""
    for name in names:
        if name in raw:
            if not isinstance(raw[name], dict):
                raise VehicleFileError(f"{path}: [{name}] = {raw[name]!r}: must be a table")
            yield name, raw[name]


def _sub_tables(table: dict, name: str, path: Path) -> tuple[dict, dict]:
    """The ``unit`` and ``source`` sub-tables of thermal table ``[name]``, checked to be tables
    that name only keys the table sets."""
    units, src = table.get("unit", {}), table.get("source", {})
    for sub, what in ((units, "unit"), (src, "source")):
        if not isinstance(sub, dict):
            raise VehicleFileError(f"{path}: [{name}.{what}] must be a table")
        stray = sorted(set(sub) - (set(table) - {"unit", "source"}))
        if stray:
            raise VehicleFileError(f"{path}: [{name}.{what}] names {stray}, which [{name}] does not set")
    return units, src


def _given_source(sources: Any, key: str, path: Path) -> str:
    """The provenance a file gives ``key`` in its table's ``source`` sub-table, or that it gives none."""
    text = sources.get(key) if isinstance(sources, dict) else None
    return text if isinstance(text, str) and text.strip() else f"set in {path} (no source given)"
#: the tables a controller file may have
_CONTROLLER_FILE_TABLES = ("meta", "controller")


def apply_controller_file(vehicle: Vehicle, path: str | Path) -> Vehicle:
    """``vehicle`` with the controller settings of the controller file ``path``: a vehicle-file
    fragment with a ``[controller]`` table (the keys of a vehicle file's ``[controller]``, in its
    units, with optional ``[controller.source]`` and ``[controller.unit]`` sub-tables) and an
    optional ``[meta]`` table, validated as a vehicle file's ``[controller]`` is.

    Raises:
        VehicleFileError: the file is missing or not TOML, has another table, an unknown key or a
            value of the wrong type, unit or range (one line naming the file, key and value).
    """
    path = Path(path)
    raw = read_toml(path, "controller file", VehicleFileError)
    digest = hashlib.sha256(path.read_bytes()).hexdigest()
    unknown = sorted(set(raw) - set(_CONTROLLER_FILE_TABLES))
    if unknown:
        raise VehicleFileError(f"{path}: unknown table(s) or key(s) {unknown}: a controller file has a "
                               f"[controller] table (and optionally [meta])")
    table = raw.get("controller")
    if not isinstance(table, dict) or not table:
        raise VehicleFileError(f"{path}: no [controller] table (the keys of a vehicle file's [controller], "
                               f"docs/vehicle-file.md)")
    units, src = _sub_tables(table, "controller", path)
    values = {}
    for key, value in table.items():
        if key in ("unit", "source"):
            continue
        values[f"controller.{key}"] = _thermal_value(str(path), "controller", key, value, units.get(key))
    out = vehicle.with_values(values, where=str(path))
    sources = dict(out.sources)
    for key in values:
        sources[key] = _given_source(src, key.partition(".")[2], path)
    return dataclasses.replace(out, sources=sources, controller_file=str(path), controller_sha256=digest)


def controller_file_text(values: Mapping[str, Any], header: str, sources: Mapping[str, str] | None = None) -> str:
    """A controller file setting ``values`` (``{key: value}`` of ``[controller]`` in its file units,
    written exactly: a float as its repr), with the comment ``header`` and optional sources."""
    defaults = _defaults("controller")
    lines = [f"# {line}" if line else "#" for line in header.splitlines()] + ["", "[controller]"]
    for key, value in values.items():
        unit = defaults[key].unit
        lines.append(f"{key} = {_toml_value(value)}" + (f"  # {unit}" if unit and unit != "-" else ""))
    if sources:
        lines += ["", "[controller.source]"] + [f"{k} = {_toml_value(v)}" for k, v in sources.items()]
    return "\n".join(lines) + "\n"


def _controller_params(table: Mapping[str, Any]) -> ControllerParams:
    defaults = _defaults("controller")
    si = {key: controller_value_si(key, value, defaults[key].unit) for key, value in table.items()}
    return dataclasses.replace(_default_controller(), **si)


@functools.lru_cache(maxsize=1)
def _default_controller() -> ControllerParams:
    return load_controller_params()


def _check_controller(where: str, table: Mapping[str, Any]) -> None:
    """The controller settings together (their ranges depend on each other)."""
    try:
        _controller_params(table)
    except ValueError as exc:
        raise VehicleFileError(f"{where}: [controller] {exc}") from None


def _charge_follows_refrigerant(tables: dict, sources: dict, given: set[str], before: str) -> None:
    """A change of refrigerant without a charge of its own takes that refrigerant's default charge."""
    if "hvac.m_charge_start" in given or tables["hvac"]["refrigerant"] == before:
        return
    entry = _r1234yf_charge() if tables["hvac"]["refrigerant"] == "R1234yf" else _defaults("hvac")["m_charge_start"]
    tables["hvac"]["m_charge_start"] = float(entry.value)
    sources["hvac.m_charge_start"] = entry.source


def _thermal_value(where: str, table: str, key: str, value: Any, unit: Any = None) -> Any:
    """``value`` of thermal ``[table] key`` checked against its type, unit and range."""
    defaults = _defaults(table)
    if key not in defaults:
        close = difflib.get_close_matches(key, list(defaults), n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        excluded = " (it is not a vehicle property: the model or the run sets it)" \
            if key in THERMAL_TABLES[table].excluded else ""
        raise VehicleFileError(f"{where}: [{table}] unknown key {key!r}{excluded or hint}")
    entry = defaults[key]

    def fail(problem: str) -> VehicleFileError:
        return VehicleFileError(f"{where}: [{table}] {key} = {value!r}: {problem}")

    if unit is not None and unit != entry.unit:
        raise VehicleFileError(f"{where}: [{table}.unit] {key} = {unit!r}: the vehicle file gives "
                               f"{key} in {entry.unit or 'no unit'}")
    if key == "refrigerant":
        if value not in REFRIGERANTS:
            raise fail(f"must be one of {', '.join(REFRIGERANTS)}")
        return value
    if isinstance(entry.value, bool) or isinstance(entry.value, str):
        if type(value) is not type(entry.value):
            raise fail(f"must be {'true or false' if isinstance(entry.value, bool) else 'a string'}")
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise fail(f"must be a number ({entry.unit or 'no unit'})")
    x = float(value)
    if not math.isfinite(x):
        raise fail("must be a finite number")
    if entry.unit == "K" and key.startswith("T_") and not 150.0 <= x <= 500.0:
        raise fail("must be a temperature in K (150..500 K)")
    if entry.unit in _POSITIVE_UNITS and x <= 0.0:
        raise fail(f"must be > 0 {entry.unit}")
    if entry.unit == "1" and key.startswith(_FRACTION_PREFIXES) and not 0.0 <= x <= 1.0:
        raise fail("must be a fraction in 0..1")
    if x < 0.0 <= float(entry.value):
        raise fail(f"must be >= 0 {entry.unit}".rstrip())
    default = abs(float(entry.value))
    if default > 0.0 and x != 0.0 and not default / _PLAUSIBLE_FACTOR <= abs(x) <= default * _PLAUSIBLE_FACTOR:
        raise fail(f"is more than {_PLAUSIBLE_FACTOR:g} times away from the paper vehicle's "
                   f"{entry.value!r} {entry.unit}: is the unit {entry.unit}?")
    return x


# ---- writing a vehicle file --------------------------------------------------------------------

def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _toml_key(key: str) -> str:
    return key if key.replace("_", "").replace("-", "").isalnum() else _toml_value(key)


def _dump(vehicle: Vehicle) -> str:
    lines = [
        f"# hevcool vehicle file: {vehicle.name}",
        "# Written by `hevcool vehicle show`; every key of the vehicle with its unit (in the key's name",
        "# for the powertrain tables, in a comment for the thermal ones) and its provenance in the",
        "# table's `source` sub-table. Format: docs/vehicle-file.md. Edit and run with --vehicle FILE;",
        "# a file with only the keys that differ from the paper's vehicle is enough.",
        "",
    ]
    raw = vehicle.powertrain.raw
    for name in _POWERTRAIN_TABLES:
        table = raw.get(name, {})
        lines.append(f"[{name}]")
        for key, value in table.items():
            if key != "source" and not isinstance(value, dict):
                lines.append(f"{_toml_key(key)} = {_toml_value(value)}")
        src = {k: v for k, v in table.get("source", {}).items()}
        for key in table:
            dotted = f"{name}.{key}"
            if key != "source" and dotted in vehicle.sources:
                src[key] = vehicle.sources[dotted]
        lines += ["", f"[{name}.source]"] + [f"{_toml_key(k)} = {_toml_value(v)}" for k, v in src.items()] + [""]
    for name, spec in THERMAL_TABLES.items():
        defaults = _defaults(name)
        lines += [f"# {spec.what}", f"[{name}]"]
        for key, value in vehicle.thermal[name].items():
            unit = defaults[key].unit
            comment = f"  # {unit}" if unit and unit != "-" else ""
            lines.append(f"{key} = {_toml_value(value)}{comment}")
        lines += ["", f"[{name}.source]"]
        lines += [f"{key} = {_toml_value(vehicle.sources[f'{name}.{key}'])}" for key in vehicle.thermal[name]]
        lines.append("")
    return "\n".join(lines)


def _cell(value: Any) -> str:
    text = _toml_value(value) if not isinstance(value, str) else value
    return text.replace("|", "\\|").replace("\n", " ")


def _markdown(vehicle: Vehicle) -> str:
    lines = []
    raw = vehicle.powertrain.raw
    for name in _POWERTRAIN_TABLES:
        table = raw.get(name, {})
        lines += [f"### `[{name}]`", "", "| key (unit in its name) | value | source |", "|---|---|---|"]
        for key, value in table.items():
            if key != "source":
                source = vehicle.sources.get(f"{name}.{key}", table.get("source", {}).get(key, ""))
                lines.append(f"| `{key}` | {_cell(value)} | {_cell(source)} |")
        lines.append("")
    for name, spec in THERMAL_TABLES.items():
        defaults = _defaults(name)
        lines += [f"### `[{name}]`: {spec.what}", "", "| key | value | unit | source |", "|---|---|---|---|"]
        for key, value in vehicle.thermal[name].items():
            lines.append(f"| `{key}` | {_cell(value)} | {defaults[key].unit} | "
                         f"{_cell(vehicle.sources[f'{name}.{key}'])} |")
        lines.append("")
    return "\n".join(lines)
