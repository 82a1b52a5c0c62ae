"""Vehicle parameters: read and validate ``vehicle.toml`` into immutable SI dataclasses.

The file (default: ``hevcool/data/vehicle.toml``) has one table per subsystem. Each value's key
ends in its unit (``_kg``, ``_W``, ``_kmh``, ``_rpm``, ``_bar``, ``_mohm``, ...); km/h, rpm, bar
and mΩ exist only in the file and are converted to m/s, rad/s, Pa and Ω here. Every value must
have a provenance string under the same key in the table's ``source`` sub-table
(``[vehicle.source]`` for ``[vehicle]``); a missing or empty one is an error, and so is an unknown
key (a typo would otherwise be silently ignored).

Errors raise :class:`VehicleFileError` naming the file, the ``[table] key`` and the value.
Overrides (:func:`with_value`, :func:`with_values`, e.g. the ``vehicle.<table.key>`` axes of a
sweep) go through the same validation as the file, so an unphysical value (a negative mass or
coefficient, an efficiency outside (0, 1]) is refused with its key and value however it arrives.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..tomlfile import read_toml
from .interp import interp1

__all__ = [
    "BatteryParams", "BodyParams", "CalibrationSpec", "DriverParams", "DrivelineParams",
    "ElectricalParams", "EmachineParams", "EmsParams", "EngineParams", "FuelParams",
    "ShiftSchedule", "SocCorrectionParams", "VehicleFileError", "VehicleParams",
    "default_vehicle_path", "get_value", "load_vehicle", "parse_vehicle", "with_value", "with_values",
]

RPM = 2.0 * math.pi / 60.0   # rad/s per rpm
KMH = 1.0 / 3.6              # m/s per km/h
BAR = 1.0e5                  # Pa per bar


class VehicleFileError(ValueError):
    """The vehicle file is missing, unreadable or has an invalid value (message names it)."""


def default_vehicle_path() -> Path:
    """``hevcool/data/vehicle.toml`` inside the installed package."""
    return Path(__file__).resolve().parents[1] / "data" / "vehicle.toml"


# --------------------------------------------------------------------------------------------
# Parameter dataclasses (SI units; field names carry the unit)
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class FuelParams:
    """Diesel fuel properties."""
    density_kg_m3: float                 #: liquid density, kg/m³ (for litres)
    lower_heating_value_J_kg: float      #: lower heating value, J/kg


@dataclass(frozen=True)
class BodyParams:
    """Longitudinal dynamics of eq. 13: mass, inertia, wheels, road load."""
    test_mass_kg: float                  #: M in eq. 13, kg
    equivalent_inertia_kg_m2: float      #: I_eq in eq. 13 (rotating parts, at the wheels), kg m²
    wheel_radius_m: float                #: R in eq. 13 (dynamic rolling radius), m
    rolling_resistance_coefficient: float  #: F_RR = c_rr M g (while moving), -
    drag_area_m2: float                  #: C_d A, m²; F_A = ½ ρ C_d A v² (ρ from the ambient)
    gravity_m_s2: float                  #: g, m/s²

    @property
    def equivalent_mass_kg(self) -> float:
        """M + I_eq / R², kg (right-hand side of eq. 13)."""
        return self.test_mass_kg + self.equivalent_inertia_kg_m2 / self.wheel_radius_m ** 2

    @property
    def rolling_resistance_N(self) -> float:
        """F_RR = c_rr M g, N."""
        return self.rolling_resistance_coefficient * self.test_mass_kg * self.gravity_m_s2

    def aero_coefficient_N_s2_m2(self, air_density_kg_m3: float) -> float:
        """k in F_A = k v², N s²/m²: ½ ρ C_d A at the air density ``air_density_kg_m3``."""
        return 0.5 * air_density_kg_m3 * self.drag_area_m2


@dataclass(frozen=True)
class DrivelineParams:
    """Automatic transmission, transfer case and the front and rear drive units."""
    gear_ratios: tuple[float, ...]       #: transmission ratio per gear (1st first), -
    gear_efficiency: tuple[float, ...]   #: transmission efficiency per gear, -
    final_drive_ratio: float             #: front and rear drive unit ratio, -
    final_drive_efficiency: float        #: drive unit efficiency, -
    transfer_case_efficiency: float      #: transfer case efficiency, -
    gearbox_drag_torque_Nm: float        #: load-independent drag at the gearbox input, N m
    gearbox_drag_slope_Nm_s_rad: float   #: its rise with the input speed, N m per rad/s
    front_torque_fraction: float         #: share of the wheel torque on the front axle, -


@dataclass(frozen=True)
class ShiftSchedule:
    """Vehicle-speed thresholds, interpolated linearly in the demand fraction (0 light, 1 full).

    ``upshift_*_mps[i]`` is the speed above which gear i+1 shifts up to i+2 (7 values for 8
    gears); ``downshift_*_mps[i]`` the speed below which gear i+2 shifts down to i+1.
    """
    upshift_light_mps: tuple[float, ...]
    upshift_full_mps: tuple[float, ...]
    downshift_light_mps: tuple[float, ...]
    downshift_full_mps: tuple[float, ...]


@dataclass(frozen=True)
class EngineParams:
    """Hot diesel engine: full-load curve and extended Willans fuel map (see :mod:`.engine`),
    in mean-effective-pressure form, scaled to the rated power through the displacement."""
    rated_power_W: float
    rated_speed_rad_s: float
    idle_speed_rad_s: float
    max_speed_rad_s: float
    full_load_speed_rad_s: tuple[float, ...]
    full_load_bmep_Pa: tuple[float, ...]
    stroke_m: float                      #: piston stroke (sets the mean piston speed c_m), m
    #: e0(c_m) = k0 + k1 c_m + k2 c_m² (c_m in m/s): units -, s/m, s²/m²
    willans_efficiency_coeffs: tuple[float, float, float]
    willans_efficiency_load_coeff_per_Pa: float  #: e = e0(c_m) + k_p p_mf, k_p <= 0, 1/Pa
    #: friction + pumping p_me0(c_m) = f0 + f1 c_m + f2 c_m²: units Pa, Pa s/m, Pa s²/m²
    friction_mep_coeffs_Pa: tuple[float, float, float]
    standstill_charge_speed_rad_s: float

    @property
    def displacement_m3(self) -> float:
        """Swept volume that makes the full-load curve give rated power at rated speed, m³."""
        bmep = interp1(self.full_load_speed_rad_s, self.full_load_bmep_Pa, self.rated_speed_rad_s)
        return 4.0 * math.pi * self.rated_power_W / (self.rated_speed_rad_s * bmep)


@dataclass(frozen=True)
class EmachineParams:
    """Pre-gearbox permanent-magnet e-machine with inverter; loss model of Larminie & Lowry."""
    max_power_W: float
    max_torque_Nm: float
    max_speed_rad_s: float
    loss_copper_W_per_Nm2: float         #: k_c, W/(N m)²
    loss_iron_W_s_rad: float             #: k_i, W/(rad/s)
    loss_windage_W_s3_rad3: float        #: k_w, W/(rad/s)³
    loss_constant_W: float               #: C, W (inverter and electronics while active)


@dataclass(frozen=True)
class BatteryParams:
    """Traction battery as an equivalent circuit: OCV(SoC) and R(T, SoC) per cell."""
    cells_in_series: int
    cells_in_parallel: int
    cell_capacity_As: float              #: A s (= 3600 × A h)
    cell_nominal_voltage_V: float
    ocv_soc: tuple[float, ...]
    ocv_V: tuple[float, ...]             #: cell open-circuit voltage at ocv_soc, V
    resistance_temperature_K: tuple[float, ...]
    resistance_soc: tuple[float, ...]
    resistance_ohm: tuple[tuple[float, ...], ...]  #: [temperature][soc], cell, Ω
    cell_voltage_min_V: float
    cell_voltage_max_V: float
    cell_current_max_discharge_A: float
    cell_current_max_charge_A: float
    soc_min: float                       #: hard lower SoC bound, -
    soc_max: float                       #: hard upper SoC bound, -
    initial_soc: float

    @property
    def capacity_As(self) -> float:
        """Pack charge capacity, A s."""
        return self.cell_capacity_As * self.cells_in_parallel

    @property
    def nominal_voltage_V(self) -> float:
        """Pack nominal voltage, V."""
        return self.cell_nominal_voltage_V * self.cells_in_series

    @property
    def nominal_energy_J(self) -> float:
        """Nominal voltage × capacity, J."""
        return self.nominal_voltage_V * self.capacity_As


@dataclass(frozen=True)
class ElectricalParams:
    """Low-voltage network fed from the traction battery through the DC-DC converter."""
    dcdc_efficiency: float
    lv_base_load_W: float                #: 12 V base load always on (ECUs, pumps, lights), W


@dataclass(frozen=True)
class EmsParams:
    """Rule-based energy management."""
    hybrid_speed_threshold_mps: float    #: engine runs above this speed (paper: 24 km/h)
    hybrid_speed_hysteresis_mps: float   #: a running engine stops below threshold - this
    engine_min_dwell_s: float            #: in traction the engine holds its on/off state this long, s
    ev_max_power_W: float                #: EV mode only up to this e-machine shaft power
    soc_window_low: float                #: a charge event starts below this SoC (paper: 0.50)
    soc_charge_end: float                #: the charge event ends at this SoC
    soc_ev_min: float                    #: EV mode and engine-off standstill need SoC >= this
    charge_power_W: float                #: load-point shift during a charge event, W
    soc_target: float                    #: hybrid-mode SoC feedback holds the SoC here, -
    soc_feedback_band: float             #: SoC deviation of full assist / full load shift, -
    assist_power_W: float                #: largest e-machine DC power of the feedback (assist), W
    load_shift_power_W: float            #: largest generating DC power of the feedback, W
    assist_max_share: float              #: assist torque at most this share of the request
    standstill_charge_power_W: float     #: generator power when charging at standstill, W
    regen_min_speed_mps: float           #: below this speed only friction brakes act


@dataclass(frozen=True)
class DriverParams:
    """PI + feed-forward driver; gains are per unit of equivalent mass."""
    kp_per_s: float
    ki_per_s2: float


@dataclass(frozen=True)
class SocCorrectionParams:
    """Charge-sustaining correction of fuel consumption (see :mod:`.correction`)."""
    charging_path_efficiency: float      #: mechanical (engine shaft) -> battery, -


@dataclass(frozen=True)
class CalibrationSpec:
    """What ``python -m hevcool.powertrain.calibrate`` fits, to which target, and its result.

    ``ranges`` maps each calibrated ``"table.key"`` of the vehicle file to its documented
    ``(low-loss end, high-loss end)``, scalars or per-gear lists in the key's file unit; the one
    calibration variable ``position`` (0..1) places every key at
    ``low + position * (high - low)``.
    """
    method: str                          #: description of the scheme
    position: float                      #: the calibrated position in the ranges, -
    cycle: str
    target_l_per_100km: float
    quantity: str                        #: summary key that is fitted (charge-balanced figure)
    battery_temperature_K: float
    ambient_temperature_K: float
    hv_aux_electric_W: float
    lv_aux_electric_W: float
    initial_soc: float                   #: start guess of the charge balance, -
    acceptable_miss: float               #: largest accepted |achieved/target - 1| at a bound, -
    achieved_l_per_100km: float
    date: str
    ranges: dict[str, tuple[Any, Any]]

    def values_at(self, position: float) -> dict[str, Any]:
        """``{"table.key": value}`` of every calibrated key at ``position`` (0..1), rounded to
        the 6 significant digits the calibration command writes."""
        def at(lo: float, hi: float) -> float:
            return float(f"{lo + position * (hi - lo):.6g}")

        return {key: [at(a, b) for a, b in zip(lo, hi)] if isinstance(lo, list) else at(lo, hi)
                for key, (lo, hi) in self.ranges.items()}


@dataclass(frozen=True)
class VehicleParams:
    """All parameters of the vehicle, in SI units."""
    name: str
    source_file: str
    fuel: FuelParams
    body: BodyParams
    driveline: DrivelineParams
    shift: ShiftSchedule
    engine: EngineParams
    emachine: EmachineParams
    battery: BatteryParams
    electrical: ElectricalParams
    ems: EmsParams
    driver: DriverParams
    soc_correction: SocCorrectionParams
    calibration: CalibrationSpec
    sources: dict[str, str]              #: "table.key" -> provenance string
    raw: dict[str, Any] = field(repr=False, compare=False)  #: the file's tables as read


#: Tables whose keys are vehicle parameters (get_value / with_value); the rest is bookkeeping.
PARAMETER_TABLES = ("fuel", "vehicle", "driveline", "shift_schedule", "engine", "emachine",
                    "battery", "electrical", "ems", "driver", "soc_correction")


def _raw_entry(params: VehicleParams, dotted_key: str) -> tuple[str, str]:
    table, _, key = dotted_key.partition(".")
    if table not in PARAMETER_TABLES or key in ("", "source") or \
            key not in params.raw.get(table, {}):
        raise KeyError(f"no vehicle parameter {dotted_key!r} (give 'table.key' of the vehicle "
                       f"file with the key as written there, e.g. 'vehicle.test_mass_kg'; "
                       f"tables: {', '.join(PARAMETER_TABLES)})")
    return table, key


def get_value(params: VehicleParams, dotted_key: str) -> Any:
    """The value of ``"table.key"`` as written in the vehicle file (file unit; lists as tuples).

    Raises:
        KeyError: no such parameter.
    """
    table, key = _raw_entry(params, dotted_key)
    value = params.raw[table][key]
    return tuple(value) if isinstance(value, list) else value


def with_values(params: VehicleParams, overrides: Mapping[str, Any]) -> VehicleParams:
    """A copy of ``params`` with the vehicle-file values ``{"table.key": value}`` replaced (file
    units, lists where the file has lists), validated exactly as the file is.

    Raises:
        KeyError: an unknown key.
        VehicleFileError: a value the file would not accept (names the key and the value).
    """
    raw = copy.deepcopy(params.raw)
    for dotted_key, value in overrides.items():
        table, key = _raw_entry(params, dotted_key)
        if isinstance(value, (str, bytes)) or not isinstance(value, (int, float, Sequence)):
            raise VehicleFileError(f"vehicle override {dotted_key} = {value!r}: must be a "
                                   f"number or a list of numbers")
        raw[table][key] = list(value) if isinstance(value, Sequence) else value
    out = _parse(raw, f"{params.source_file} with override(s) {', '.join(overrides)}",
                 params.source_file)
    out.sources.update({key: f"override of {params.source_file}" for key in overrides})
    return out


def with_value(params: VehicleParams, dotted_key: str, value: Any) -> VehicleParams:
    """A copy of ``params`` with one vehicle-file value replaced (see :func:`with_values`)."""
    return with_values(params, {dotted_key: value})


# --------------------------------------------------------------------------------------------
# Reading and validation
# --------------------------------------------------------------------------------------------

class _Table:
    """One TOML table with typed, range-checked access and bookkeeping of used keys."""

    def __init__(self, path: str, name: str, data: dict[str, Any], sources: dict[str, str]):
        self.path, self.name, self.data, self.used = path, name, data, {"source"}
        self.sources = sources
        if not isinstance(data, dict):
            raise self.error("", data, "must be a table")

    def error(self, key: str, value: Any, problem: str) -> VehicleFileError:
        where = f"[{self.name}] {key}" if key else f"[{self.name}]"
        return VehicleFileError(f"{self.path}: {where} = {value!r}: {problem}")

    def _get(self, key: str) -> Any:
        if key not in self.data:
            raise VehicleFileError(f"{self.path}: [{self.name}] {key} is missing")
        self.used.add(key)
        return self.data[key]

    def _check(self, key: str, x: float, lo: float | None, hi: float | None,
               lo_open: bool, hi_open: bool, shown: Any) -> None:
        if not math.isfinite(x):
            raise self.error(key, shown, "must be a finite number")
        if lo is not None and (x < lo or (lo_open and x == lo)):
            raise self.error(key, shown, f"must be {'>' if lo_open else '>='} {lo:g}")
        if hi is not None and (x > hi or (hi_open and x == hi)):
            raise self.error(key, shown, f"must be {'<' if hi_open else '<='} {hi:g}")

    def num(self, key: str, lo: float | None = None, hi: float | None = None, *,
            lo_open: bool = False, hi_open: bool = False, scale: float = 1.0) -> float:
        value = self._get(key)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.error(key, value, "must be a number")
        self._check(key, float(value), lo, hi, lo_open, hi_open, value)
        return float(value) * scale

    def integer(self, key: str, lo: int = 1) -> int:
        value = self._get(key)
        if isinstance(value, bool) or not isinstance(value, int) or value < lo:
            raise self.error(key, value, f"must be an integer >= {lo}")
        return value

    def string(self, key: str, choices: tuple[str, ...] | None = None) -> str:
        value = self._get(key)
        if not isinstance(value, str) or not value.strip():
            raise self.error(key, value, "must be a non-empty string")
        if choices is not None and value not in choices:
            raise self.error(key, value, f"must be one of {choices}")
        return value

    def nums(self, key: str, lo: float | None = None, hi: float | None = None, *,
             n: int | None = None, increasing: bool = False, lo_open: bool = False,
             scale: float = 1.0) -> tuple[float, ...]:
        value = self._get(key)
        if not isinstance(value, list) or not value:
            raise self.error(key, value, "must be a non-empty list of numbers")
        if n is not None and len(value) != n:
            raise self.error(key, value, f"must have {n} values, has {len(value)}")
        out = []
        for i, x in enumerate(value):
            if isinstance(x, bool) or not isinstance(x, (int, float)):
                raise self.error(f"{key}[{i}]", x, "must be a number")
            self._check(f"{key}[{i}]", float(x), lo, None if hi is None else hi, lo_open,
                        False, x)
            out.append(float(x) * scale)
        if increasing and any(b <= a for a, b in zip(out, out[1:])):
            raise self.error(key, value, "must be strictly increasing")
        return tuple(out)

    def finish(self) -> None:
        unknown = sorted(set(self.data) - self.used)
        if unknown:
            raise VehicleFileError(f"{self.path}: [{self.name}] unknown key(s) {unknown}")
        src = self.data.get("source")
        if not isinstance(src, dict):
            raise VehicleFileError(f"{self.path}: [{self.name}.source] is missing: every value "
                                   f"needs its provenance")
        for key in sorted(self.used - {"source"}):
            text = src.get(key)
            if not isinstance(text, str) or not text.strip():
                raise VehicleFileError(f"{self.path}: [{self.name}.source] {key} is missing or "
                                       f"empty: every value needs its provenance")
            self.sources[f"{self.name}.{key}"] = text
        extra = sorted(set(src) - self.used)
        if extra:
            raise VehicleFileError(f"{self.path}: [{self.name}.source] has provenance for "
                                   f"unknown key(s) {extra}")


def load_vehicle(path: str | Path | None = None) -> VehicleParams:
    """Read and validate a vehicle file (default :func:`default_vehicle_path`).

    Raises:
        VehicleFileError: missing file, TOML syntax error, missing/unknown key, value of the
            wrong type or out of range, or a value without provenance.
    """
    path = Path(path) if path is not None else default_vehicle_path()
    raw = read_toml(path, "vehicle file", VehicleFileError)
    return _parse(raw, str(path), str(path))


_TABLES = ("meta",) + PARAMETER_TABLES + ("calibration", "calibration_ranges")


def parse_vehicle(raw: dict[str, Any], path: str) -> VehicleParams:
    """Validate the tables ``raw`` of a vehicle file as :func:`load_vehicle` does; ``path``
    names the file in errors and in ``source_file``."""
    return _parse(raw, path, path)


def _parse(raw: dict[str, Any], path: str, source_file: str) -> VehicleParams:
    """Validate the tables ``raw`` of the vehicle file ``source_file``; ``path`` (the file, or
    the file with the overrides applied) starts every error message."""
    sources: dict[str, str] = {}
    unknown = sorted(set(raw) - set(_TABLES))
    if unknown:
        raise VehicleFileError(f"{path}: unknown table(s) {unknown}")

    def table(name: str) -> _Table:
        if name not in raw:
            raise VehicleFileError(f"{path}: table [{name}] is missing")
        return _Table(path, name, raw[name], sources)

    t = table("meta")
    name = t.string("name")
    t.string("description")
    t.finish()

    t = table("fuel")
    fuel = FuelParams(
        density_kg_m3=t.num("density_kg_per_l", 0.6, 1.0) * 1000.0,
        lower_heating_value_J_kg=t.num("lower_heating_value_MJ_per_kg", 30.0, 50.0) * 1e6,
    )
    t.finish()

    t = table("vehicle")
    body = BodyParams(
        test_mass_kg=t.num("test_mass_kg", 500.0, 5000.0),
        equivalent_inertia_kg_m2=t.num("equivalent_inertia_kg_m2", 0.0, 100.0),
        wheel_radius_m=t.num("wheel_radius_m", 0.2, 0.6),
        rolling_resistance_coefficient=t.num("rolling_resistance_coefficient", 0.0, 0.05),
        drag_area_m2=t.num("drag_area_m2", 0.0, 3.0),
        gravity_m_s2=t.num("gravity_m_s2", 9.7, 9.9),
    )
    t.finish()

    t = table("driveline")
    ratios = t.nums("gear_ratios", 0.3, 8.0, lo_open=True)
    if any(b >= a for a, b in zip(ratios, ratios[1:])):
        raise t.error("gear_ratios", list(ratios), "must decrease from 1st to top gear")
    driveline = DrivelineParams(
        gear_ratios=ratios,
        gear_efficiency=t.nums("gear_efficiency", 0.5, 1.0, n=len(ratios)),
        final_drive_ratio=t.num("final_drive_ratio", 1.0, 8.0),
        final_drive_efficiency=t.num("final_drive_efficiency", 0.5, 1.0),
        transfer_case_efficiency=t.num("transfer_case_efficiency", 0.5, 1.0),
        gearbox_drag_torque_Nm=t.num("gearbox_drag_torque_Nm", 0.0, 50.0),
        gearbox_drag_slope_Nm_s_rad=t.num("gearbox_drag_slope_Nm_per_krpm", 0.0, 50.0)
        / (1000.0 * RPM),
        front_torque_fraction=t.num("front_torque_fraction", 0.0, 1.0),
    )
    t.finish()
    n_shift = len(ratios) - 1

    t = table("shift_schedule")
    kw = dict(lo=0.0, n=n_shift, increasing=True, scale=KMH)
    shift = ShiftSchedule(
        upshift_light_mps=t.nums("upshift_light_kmh", **kw),
        upshift_full_mps=t.nums("upshift_full_kmh", **kw),
        downshift_light_mps=t.nums("downshift_light_kmh", **kw),
        downshift_full_mps=t.nums("downshift_full_kmh", **kw),
    )
    for kind in ("light", "full"):
        up = getattr(shift, f"upshift_{kind}_mps")
        down = getattr(shift, f"downshift_{kind}_mps")
        if any(d >= u for u, d in zip(up, down)):
            raise t.error(f"downshift_{kind}_kmh", [round(d / KMH, 3) for d in down],
                          f"each downshift speed must be below the upshift speed of the gear "
                          f"below (upshift_{kind}_kmh = {[round(u / KMH, 3) for u in up]}), "
                          f"or the schedule hunts")
    t.finish()

    t = table("engine")
    fl_speed = t.nums("full_load_speed_rpm", 0.0, 10000.0, increasing=True, scale=RPM)
    e_coeffs = t.nums("willans_efficiency_coeffs", n=3)
    engine = EngineParams(
        rated_power_W=t.num("rated_power_kW", 1.0, 1000.0) * 1e3,
        rated_speed_rad_s=t.num("rated_speed_rpm", 1000.0, 8000.0, scale=RPM),
        idle_speed_rad_s=t.num("idle_speed_rpm", 300.0, 1500.0, scale=RPM),
        max_speed_rad_s=t.num("max_speed_rpm", 2000.0, 10000.0, scale=RPM),
        full_load_speed_rad_s=fl_speed,
        full_load_bmep_Pa=t.nums("full_load_bmep_bar", 0.0, 40.0, n=len(fl_speed), scale=BAR),
        stroke_m=t.num("stroke_mm", 30.0, 200.0) * 1e-3,
        willans_efficiency_coeffs=e_coeffs,  # type: ignore[arg-type]
        willans_efficiency_load_coeff_per_Pa=t.num("willans_efficiency_load_coeff_per_bar",
                                                   -0.05, 0.0) / BAR,
        friction_mep_coeffs_Pa=t.nums("friction_mep_coeffs_bar", 0.0, 10.0, n=3,  # type: ignore
                                      scale=BAR),
        standstill_charge_speed_rad_s=t.num("standstill_charge_speed_rpm", 600.0, 3000.0,
                                            scale=RPM),
    )
    if not fl_speed[0] <= engine.idle_speed_rad_s < engine.rated_speed_rad_s <= \
            engine.max_speed_rad_s <= fl_speed[-1]:
        raise t.error("full_load_speed_rpm", [round(w / RPM) for w in fl_speed],
                      "must span idle_speed_rpm <= rated_speed_rpm <= max_speed_rpm")
    _check_fuel_map(t, engine)
    t.finish()

    t = table("emachine")
    emachine = EmachineParams(
        max_power_W=t.num("max_power_kW", 1.0, 500.0) * 1e3,
        max_torque_Nm=t.num("max_torque_Nm", 1.0, 2000.0),
        max_speed_rad_s=t.num("max_speed_rpm", 1000.0, 20000.0, scale=RPM),
        loss_copper_W_per_Nm2=t.num("loss_copper_W_per_Nm2", 0.0, 10.0, lo_open=True),
        loss_iron_W_s_rad=t.num("loss_iron_W_s_per_rad", 0.0, 100.0),
        loss_windage_W_s3_rad3=t.num("loss_windage_W_s3_per_rad3", 0.0, 1e-3),
        loss_constant_W=t.num("loss_constant_W", 0.0, 5000.0),
    )
    if engine.max_speed_rad_s > emachine.max_speed_rad_s:
        raise t.error("max_speed_rpm", round(emachine.max_speed_rad_s / RPM),
                      "the pre-gearbox e-machine turns with the engine: it must reach the "
                      "engine's max_speed_rpm")
    t.finish()

    t = table("battery")
    ocv_soc = t.nums("ocv_soc", 0.0, 1.0, increasing=True)
    r_T = t.nums("resistance_temperature_K", 200.0, 400.0, increasing=True)
    r_soc = t.nums("resistance_soc", 0.0, 1.0, increasing=True)
    r_raw = t._get("resistance_mohm")
    if not isinstance(r_raw, list) or len(r_raw) != len(r_T):
        raise t.error("resistance_mohm", r_raw, f"must be a list of {len(r_T)} rows (one per "
                      f"resistance_temperature_K)")
    rows = []
    for i, row in enumerate(r_raw):
        if not isinstance(row, list) or len(row) != len(r_soc):
            raise t.error(f"resistance_mohm[{i}]", row, f"must have {len(r_soc)} values (one "
                          f"per resistance_soc)")
        for j, x in enumerate(row):
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not \
                    (math.isfinite(x) and 0.0 < x < 1000.0):
                raise t.error(f"resistance_mohm[{i}][{j}]", x, "must be a number in (0, 1000)")
        rows.append(tuple(float(x) * 1e-3 for x in row))
    battery = BatteryParams(
        cells_in_series=t.integer("cells_in_series"),
        cells_in_parallel=t.integer("cells_in_parallel"),
        cell_capacity_As=t.num("cell_capacity_Ah", 0.1, 500.0) * 3600.0,
        cell_nominal_voltage_V=t.num("cell_nominal_voltage_V", 1.0, 5.0),
        ocv_soc=ocv_soc,
        ocv_V=t.nums("ocv_V", 1.0, 5.0, n=len(ocv_soc), increasing=True),
        resistance_temperature_K=r_T,
        resistance_soc=r_soc,
        resistance_ohm=tuple(rows),
        cell_voltage_min_V=t.num("cell_voltage_min_V", 1.0, 5.0),
        cell_voltage_max_V=t.num("cell_voltage_max_V", 1.0, 5.0),
        cell_current_max_discharge_A=t.num("cell_current_max_discharge_A", 0.0, 2000.0,
                                           lo_open=True),
        cell_current_max_charge_A=t.num("cell_current_max_charge_A", 0.0, 2000.0, lo_open=True),
        soc_min=t.num("soc_min", 0.0, 1.0),
        soc_max=t.num("soc_max", 0.0, 1.0),
        initial_soc=t.num("initial_soc", 0.0, 1.0),
    )
    if not battery.soc_min < battery.initial_soc < battery.soc_max:
        raise t.error("initial_soc", battery.initial_soc,
                      f"must lie between soc_min = {battery.soc_min} and soc_max = "
                      f"{battery.soc_max}")
    if ocv_soc[0] > battery.soc_min or ocv_soc[-1] < battery.soc_max:
        raise t.error("ocv_soc", list(ocv_soc), "must cover soc_min..soc_max")
    t.finish()

    t = table("electrical")
    electrical = ElectricalParams(
        dcdc_efficiency=t.num("dcdc_efficiency", 0.5, 1.0, lo_open=True),
        lv_base_load_W=t.num("lv_base_load_W", 0.0, 5000.0),
    )
    t.finish()

    t = table("ems")
    ems = EmsParams(
        hybrid_speed_threshold_mps=t.num("hybrid_speed_threshold_kmh", 0.0, 200.0, scale=KMH),
        hybrid_speed_hysteresis_mps=t.num("hybrid_speed_hysteresis_kmh", 0.0, 50.0, scale=KMH),
        engine_min_dwell_s=t.num("engine_min_dwell_s", 0.0, 600.0),
        ev_max_power_W=t.num("ev_max_power_kW", 0.0, 500.0) * 1e3,
        soc_window_low=t.num("soc_window_low", battery.soc_min, battery.soc_max),
        soc_charge_end=t.num("soc_charge_end", battery.soc_min, battery.soc_max),
        soc_ev_min=t.num("soc_ev_min", battery.soc_min, battery.soc_max),
        charge_power_W=t.num("charge_power_kW", 0.0, 200.0) * 1e3,
        soc_target=t.num("soc_target", battery.soc_min, battery.soc_max),
        soc_feedback_band=t.num("soc_feedback_band", 0.0, 0.5, lo_open=True),
        assist_power_W=t.num("assist_power_kW", 0.0, 500.0) * 1e3,
        load_shift_power_W=t.num("load_shift_power_kW", 0.0, 500.0) * 1e3,
        assist_max_share=t.num("assist_max_share", 0.0, 1.0),
        standstill_charge_power_W=t.num("standstill_charge_power_kW", 0.0, 200.0) * 1e3,
        regen_min_speed_mps=t.num("regen_min_speed_kmh", 0.0, 50.0, scale=KMH),
    )
    if not ems.soc_ev_min <= ems.soc_window_low < ems.soc_charge_end <= ems.soc_target:
        raise t.error("soc_charge_end", ems.soc_charge_end,
                      "need soc_ev_min <= soc_window_low < soc_charge_end <= soc_target")
    if not battery.soc_min <= ems.soc_target - ems.soc_feedback_band < \
            ems.soc_target + ems.soc_feedback_band <= battery.soc_max:
        raise t.error("soc_feedback_band", ems.soc_feedback_band,
                      f"soc_target +- soc_feedback_band must lie within the battery's SoC bounds "
                      f"[{battery.soc_min}, {battery.soc_max}]")
    t.finish()

    t = table("driver")
    driver = DriverParams(kp_per_s=t.num("kp_per_s", 0.0, 10.0),
                          ki_per_s2=t.num("ki_per_s2", 0.0, 10.0))
    t.finish()

    t = table("soc_correction")
    soc_corr = SocCorrectionParams(
        charging_path_efficiency=t.num("charging_path_efficiency", 0.3, 1.0, lo_open=True))
    t.finish()

    t = table("calibration")
    spec_ranges = _calibration_ranges(table("calibration_ranges"), raw)
    calibration = CalibrationSpec(
        method=t.string("method"),
        position=t.num("position", 0.0, 1.0),
        cycle=t.string("cycle"),
        target_l_per_100km=t.num("target_l_per_100km", 0.0, 100.0, lo_open=True),
        quantity=t.string("quantity", ("fuel_l_per_100km", "fuel_l_per_100km_soc_corrected")),
        battery_temperature_K=t.num("battery_temperature_K", 200.0, 400.0),
        ambient_temperature_K=t.num("ambient_temperature_K", 200.0, 350.0),
        hv_aux_electric_W=t.num("hv_aux_electric_W", 0.0),
        lv_aux_electric_W=t.num("lv_aux_electric_W", 0.0),
        initial_soc=t.num("initial_soc", battery.soc_min, battery.soc_max),
        acceptable_miss=t.num("acceptable_miss", 0.0, 0.5),
        achieved_l_per_100km=t.num("achieved_l_per_100km", 0.0, 100.0),
        date=t.string("date"),
        ranges=spec_ranges,
    )
    t.finish()

    return VehicleParams(name=name, source_file=source_file, fuel=fuel, body=body,
                         driveline=driveline, shift=shift, engine=engine, emachine=emachine,
                         battery=battery, electrical=electrical, ems=ems, driver=driver,
                         soc_correction=soc_corr, calibration=calibration, sources=sources,
                         raw=raw)


def _check_fuel_map(t: _Table, engine: EngineParams) -> None:
    """The Willans map must be invertible up to the full-load curve with a brake efficiency in
    (0, 1) (checked on the full-load grid)."""
    k0, k1, k2 = engine.willans_efficiency_coeffs
    f0, f1, f2 = engine.friction_mep_coeffs_Pa
    kp = engine.willans_efficiency_load_coeff_per_Pa
    for w, bmep in zip(engine.full_load_speed_rad_s, engine.full_load_bmep_Pa):
        cm = engine.stroke_m * w / math.pi
        e0 = k0 + cm * (k1 + k2 * cm)
        need = bmep + f0 + cm * (f1 + f2 * cm)
        if not 0.0 < e0 < 1.0 or e0 * e0 + 4.0 * kp * need < 0.0:
            raise t.error("willans_efficiency_coeffs", list(engine.willans_efficiency_coeffs),
                          f"the map gives no fuel flow for the full-load curve at "
                          f"{w / RPM:.0f} rpm (efficiency e0 = {e0:.3f} must be in (0, 1) and "
                          f"the full-load bmep reachable)")


def _calibration_ranges(t: _Table, raw: dict[str, Any]) -> dict[str, tuple[Any, Any]]:
    """``[calibration_ranges]``: ``"table.key" = [low-loss end, high-loss end]``, each end of the
    key's shape (a number, or a list as long as the key's list)."""
    out: dict[str, tuple[Any, Any]] = {}
    for dotted in [k for k in t.data if k != "source"]:
        ends = t._get(dotted)
        table, _, key = dotted.partition(".")
        if table not in PARAMETER_TABLES or key not in raw.get(table, {}) or key == "source":
            raise t.error(dotted, ends, "is not a vehicle parameter 'table.key' of this file")
        current = raw[table][key]
        if not isinstance(ends, list) or len(ends) != 2:
            raise t.error(dotted, ends, "must be [low-loss end, high-loss end]")
        for end in ends:
            if isinstance(current, list):
                ok = isinstance(end, list) and len(end) == len(current) and all(
                    isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)
                    for x in end)
            else:
                ok = isinstance(end, (int, float)) and not isinstance(end, bool) and \
                    math.isfinite(end)
            if not ok:
                raise t.error(dotted, ends, f"each end must have the shape of {dotted} = "
                              f"{current!r}")
        if ends[0] == ends[1]:
            raise t.error(dotted, ends, "the two ends must differ")
        out[dotted] = (ends[0], ends[1])
    if not out:
        raise t.error("", t.data, "must name at least one calibrated 'table.key'")
    t.finish()
    return out
