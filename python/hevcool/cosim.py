"""Drive-cycle co-simulation: the Python master of the vehicle model (paper, "Model integration").

Four submodels are stepped at a fixed communication step ``dt_s`` (1 s by default):

* the **thermal controller** (:mod:`hevcool.control`),
* the **thermal system FMU** ``ThermalSystem``: refrigeration circuit, chiller and battery cooling
  loop in one FMU, so the stiff refrigerant–coolant coupling stays inside one CVODE integration,
* the **cabin FMU** ``Cabin``,
* the **powertrain** (:mod:`hevcool.powertrain`, discrete, fixed step).

Ordering (Gauss–Seidel) within the step from t_k to t_k+1, and the one-step delays it implies:

1. controller: measurements at t_k (cabin air, battery, evaporator, chiller temperatures) give
   the commands held over the step; the air source mixes cabin air (t_k) with ambient air;
2. thermal system: vehicle speed at t_k and the battery Joule heat of the previous powertrain step
   (one-step delay; the battery's time constant is about 2000 s), cabin interior temperature at t_k;
3. cabin: vent air = evaporator air-off at t_k+1 (the new value), vehicle speed at t_k;
4. powertrain: target speed at t_k+1, battery temperature at t_k+1, and the mean electric power of
   the compressor, blower and pump over this step (from the energies integrated inside the FMU),
   so the fuel for the cooling loads is booked in the step in which they are drawn.

The result is a :class:`RunResult`: a time series (pandas DataFrame, one row per communication
point, units in ``df.attrs["units"]``) and a summary with the energy accounting.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
import time
from collections import namedtuple
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd

from .cases import case_arguments
from .chamber import STATE_STARTS, uniform_start
from .comfort import COMFORT_COLUMNS, check_occupant, comfort_summary, comfort_timeseries
from .control import CP_DRY_AIR, CP_VAPOUR, H_FG_0, NO_REHEAT_K, ThermalController, evaporator_inlet_air
from .cycles import DriveCycle, load_cycle
from .fmu import FMUError, FMUInstances
from .powertrain import Powertrain
from .powertrain.balance import balance_initial_soc
from .powertrain.energy import energy_balance
from .powertrain.model import STEP_FIELDS
from .powertrain.params import VehicleParams
from .powertrain.simulate import run_powertrain, summarize
from .numerics import RUN_TOLERANCE
from .scenarios import DEFAULT_CLOTHING_CLO, DEFAULT_METABOLIC_MET
from .vehicle import Vehicle, default_vehicle

__all__ = ["RUN_TOLERANCE", "Climate", "RunOptions", "RunResult", "RunError", "CoSimulation", "StartState", "cycle_following", "run_case",
           "flat_summary", "FMU_NAMES", "PARKED_INPUTS", "SOAKS", "as_vehicle", "vehicle_fmus"]

#: the FMUs the master steps, by their role (the thermal system is the FMU of the vehicle's refrigerant)
FMU_NAMES = ("Cabin", "ThermalSystem")

#: outputs of the thermal system FMU recorded in the time series
THERMAL_OUTPUTS = (
    "T_air_off", "X_air_off", "Q_flow_evap_sens", "Q_flow_evap_lat", "Q_flow_chiller", "Q_flow_cond",
    "Q_flow_reheat", "E_reheat",
    "P_comp_shaft", "P_comp_el", "E_comp_el", "P_blower_el", "E_blower_el", "P_pump_el", "E_pump_el",
    "P_fan_el", "E_fan_el", "fan_speed_applied", "m_flow_vent", "p_suction", "p_discharge", "T_discharge", "superheat_evap", "superheat_chiller",
    "T_evap", "T_evap_fin", "T_evap_blower_out", "T_chiller", "T_batt", "T_clnt_in", "T_clnt_out",
    "Q_flow_batt_amb", "Q_flow_batt_cabin", "E_batt_cabin", "Q_flow_batt_clnt", "m_flow_comp", "charge",
)
#: outputs of the cabin FMU recorded in the time series
CABIN_OUTPUTS = (
    "T_air", "W_air", "phi_air", "x_CO2", "T_int", "T_int_up", "T_int_low", "T_glass", "T_wall", "W_amb",
    "T_vent_out", "Q_flow_sol_glass", "Q_flow_sol_wall", "Q_flow_sol_int", "Q_flow_amb_glass",
    "Q_flow_amb_wall", "Q_flow_vent_sen", "Q_flow_vent_lat", "Q_flow_duct", "Q_flow_leak_sen",
    "Q_flow_leak_lat", "Q_flow_pas_sen", "Q_flow_pas_lat", "m_flow_cond", "Q_flow_cond",
)
#: the outputs of one step, by name (read by value references prepared once, :meth:`FMUModel.prepare`)
ThermalOutputs = namedtuple("ThermalOutputs", THERMAL_OUTPUTS)
CabinOutputs = namedtuple("CabinOutputs", CABIN_OUTPUTS)
#: the thermal system FMU's inputs at each step
ThermalInputs = namedtuple("ThermalInputs", (
    "n_comp", "txv1_open", "txv2_open", "m_flow_blower", "T_evap_in", "X_evap_in", "v_veh", "T_amb", "Q_gen",
    "T_cabin_int", "pump_on", "fan_speed", "m_flow_air_engine", "T_vent_set"))
#: the cabin FMU's inputs that change during a drive
CabinStepInputs = namedtuple("CabinStepInputs", ("T_amb", "phi_amb", "SI", "v_veh", "m_flow_vent", "T_vent", "W_vent",
                                                 "Q_flow_batt", "f_fresh"))
_SPEED = STEP_FIELDS.index("vehicle_speed_mps")
_JOULE = STEP_FIELDS.index("battery_joule_heat_W")
_FUEL_POWER = STEP_FIELDS.index("fuel_power_W")
_POWERTRAIN_STATE = tuple(STEP_FIELDS.index(name) for name in (
    "engine_power_W", "fuel_power_W", "powertrain_wheel_power_W", "em_electric_power_W"))


def _step_means(before: ThermalOutputs, after: ThermalOutputs, dt: float) -> tuple[float, ...]:
    """The mean electric powers of the compressor, blower, pump and condenser fan and the mean heat
    flow from the cabin interior into the battery over a step of ``dt`` s, W, from the energies the
    thermal system integrates (its outputs before and after the step)."""
    return ((after.E_comp_el - before.E_comp_el) / dt, (after.E_blower_el - before.E_blower_el) / dt,
            (after.E_pump_el - before.E_pump_el) / dt, (after.E_fan_el - before.E_fan_el) / dt,
            (after.E_batt_cabin - before.E_batt_cabin) / dt)


def powertrain_state(step: tuple) -> dict:
    """What the energy-aware rule of the controller needs of a powertrain step: the engine's brake
    efficiency (None with the engine off) and whether the step recovered braking energy."""
    engine, fuel, wheel, em = (step[i] for i in _POWERTRAIN_STATE)
    return {"engine_efficiency": engine / fuel if fuel > 0.0 else None, "regenerating": wheel < 0.0 and em < 0.0}
#: start parameters of the thermal system FMU's coolant loop, set to the battery's start temperature
_COOLANT_STARTS = ("T_batt_start", "T_supply_start", "T_return_start", "T_tank_start")

#: start states of a run: the vehicle soaked in the shade (at the ambient temperature) or parked in
#: the run's sun (the parked vehicle simulated under the run's climate)
SOAKS = ("shade", "sun")
#: communication step of the parked-vehicle soak, s (the fastest parked dynamics, the battery-cabin
#: exchange and the cabin air, are tens of minutes slow)
SOAK_STEP_S = 60.0
#: a sun soak without a duration ends once the cabin air and the battery are this close to saturation, K
SOAK_SATURATION_MARGIN_K = 0.5
#: the longest sun soak, s (a margin is reached within a day in every climate of the envelope)
SOAK_MAX_S = 3 * 86400.0
#: the thermal-system FMU's inputs in a parked vehicle, besides the climate's (compressor, valves,
#: blower, pump and fans off, no reheat, engine off)
PARKED_INPUTS = {"n_comp": 0.0, "txv1_open": 0.0, "txv2_open": 0.0, "m_flow_blower": 0.0, "v_veh": 0.0,
                 "Q_gen": 0.0, "pump_on": 0.0, "fan_speed": 0.0, "m_flow_air_engine": 0.0, "T_vent_set": NO_REHEAT_K}
#: the columns of a soak trace (:meth:`CoSimulation.soak`): time in s, cabin and battery temperatures in K
SOAK_TRACE = ("time_s", "T_air", "T_int_up", "T_int_low", "T_glass", "T_wall", "T_batt")


#: round-off allowed at the ends of a documented range: -40 °C arrives as 233.14999999999998 K
_RANGE_ROUND_OFF = 1e-9


def _number(owner: str, name: str, value, unit: str) -> float:
    """``value`` as a float; TypeError naming ``owner.name`` if it is not a real number."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{owner}: {name} = {value!r} is a {type(value).__name__}, not a number ({unit})")
    return float(value)


def _within(value: float, lo: float, hi: float) -> bool:
    """lo <= value <= hi up to round-off (False for NaN)."""
    tol = _RANGE_ROUND_OFF * max(1.0, abs(lo), abs(hi))
    return lo - tol <= value <= hi + tol


@dataclasses.dataclass(frozen=True)
class Climate:
    """Ambient conditions: temperature in K, solar irradiance in W/m², relative humidity 0..1.

    The documented envelope, -40..60 °C, 0..1500 W/m², 0..100 %, is checked on construction."""

    ambient_K: float = 298.15
    solar_W_m2: float = 0.0
    relative_humidity: float = 0.4

    def __post_init__(self):
        for field, unit in (("ambient_K", "K"), ("solar_W_m2", "W/m²"), ("relative_humidity", "0..1")):
            object.__setattr__(self, field, _number("Climate", field, getattr(self, field), unit))
        if not _within(self.ambient_K - 273.15, -40.0, 60.0):
            raise ValueError(f"ambient temperature {self.ambient_K - 273.15:g} °C is outside -40..60 °C")
        if not _within(self.solar_W_m2, 0.0, 1500.0):
            raise ValueError(f"solar irradiance {self.solar_W_m2:g} W/m² is outside 0..1500 W/m²")
        if not _within(self.relative_humidity, 0.0, 1.0):
            raise ValueError(f"relative humidity {100 * self.relative_humidity:g} % is outside 0..100 %")


@dataclasses.dataclass(frozen=True)
class RunOptions:
    """Options of one run (SI units).

    ``ac`` False switches the whole refrigeration circuit off (compressor never runs: neither
    cabin nor battery cooling), as in the paper's 25 °C baseline. ``charge_balance`` repeats the
    drive from the initial SoC at which it ends within ``soc_tolerance`` of where it started
    (:func:`hevcool.powertrain.balance.balance_initial_soc`; the first pass starts from
    ``initial_soc``, default the vehicle file's, and gives the single-pass GTR 15 figure). ``max_ac`` runs the A/C at its
    maximum (the climatic-chamber pull-down). ``soak``: ``"shade"`` starts cabin and battery at the
    ambient temperature (or at ``cabin_start_K``/``battery_start_K``, the cabin interior at
    ``interior_start_K``, default the cabin air's), the cabin air at the ambient humidity;
    ``"sun"`` first parks the vehicle (A/C, engine and pump off, empty) under the run's
    climate for ``soak_hours`` h, or until cabin air and battery are within ``soak_margin_K`` of
    saturation when ``soak_hours`` is None, and starts the drive from that state. ``fresh_air``:
    None lets the climate control choose the intake (recirculation while it saves cooling, with a
    fresh-air share that holds the cabin CO2 at its limit, see :mod:`hevcool.control`); a
    number fixes the fresh-air share of the vent stream (0 full recirculation, 1 fresh air only).
    ``climate_control``: None runs the vehicle's climate-control mode (its controller's
    ``climate_mode``), ``"automatic"`` or ``"cool_only"`` that one (:mod:`hevcool.control`).
    """

    ac: bool = True
    charge_balance: bool = True
    soc_tolerance: float = 0.005
    dt_s: float = 1.0
    tolerance: float = RUN_TOLERANCE
    n_passengers: float = 1.0
    initial_soc: float | None = None
    battery_start_K: float | None = None
    cabin_start_K: float | None = None
    interior_start_K: float | None = None
    soak: str = "shade"
    soak_hours: float | None = None
    soak_margin_K: float = SOAK_SATURATION_MARGIN_K
    max_ac: bool = False
    fresh_air: float | None = None
    climate_control: str | None = None
    #: the occupants' clothing insulation (clo) and metabolic rate (met) of the comfort indices
    clothing_clo: float = DEFAULT_CLOTHING_CLO
    metabolic_met: float = DEFAULT_METABOLIC_MET

    #: ranges of the start temperatures, K: the refrigerant circuit is soaked at the battery's
    #: start temperature, and its start state is fitted for -40..65 °C
    BATTERY_START_RANGE_K = (233.15, 338.15)
    CABIN_START_RANGE_K = (233.15, 363.15)
    #: an M1 passenger car seats at most nine (eight besides the driver)
    MAX_PASSENGERS = 9

    def __post_init__(self):
        for name in ("ac", "charge_balance", "max_ac"):
            if not isinstance(getattr(self, name), (bool, np.bool_)):
                raise TypeError(f"RunOptions: {name} = {getattr(self, name)!r} must be True or False")
        checks = (("dt_s", "s", lambda v: math.isfinite(v) and v > 0.0, "must be > 0 s"),
                  ("tolerance", "1", lambda v: 0.0 < v < 1.0, None),
                  ("n_passengers", "1", lambda v: 0.0 <= v <= self.MAX_PASSENGERS,
                   f"is outside 0..{self.MAX_PASSENGERS}"),
                  ("initial_soc", "1", lambda v: 0.0 <= v <= 1.0, "is outside 0..1"),
                  ("battery_start_K", "K", lambda v: _within(v, *self.BATTERY_START_RANGE_K),
                   "is outside {:g}..{:g} K (-40..65 °C)".format(*self.BATTERY_START_RANGE_K)),
                  ("cabin_start_K", "K", lambda v: _within(v, *self.CABIN_START_RANGE_K),
                   "is outside {:g}..{:g} K (-40..90 °C)".format(*self.CABIN_START_RANGE_K)),
                  ("interior_start_K", "K", lambda v: _within(v, *self.CABIN_START_RANGE_K),
                   "is outside {:g}..{:g} K (-40..90 °C)".format(*self.CABIN_START_RANGE_K)))
        for name, unit, ok, problem in checks:
            value = getattr(self, name)
            if value is None and name in ("initial_soc", "battery_start_K", "cabin_start_K", "interior_start_K"):
                continue
            value = _number("RunOptions", name, value, unit)
            if not ok(value):
                if name == "tolerance":  # the FMUs' own wording
                    raise ValueError(f"tolerance {value:g} is not in (0, 1)")
                raise ValueError(f"RunOptions: {name} = {value!r} {problem}")
            object.__setattr__(self, name, value)
        for name in ("soak_hours", "fresh_air", "soak_margin_K"):
            value = getattr(self, name)
            if value is not None or name == "soak_margin_K":
                object.__setattr__(self, name, _number("RunOptions", name, value,
                                                       {"soak_hours": "h", "fresh_air": "1"}.get(name, "K")))
        if not isinstance(self.soak, str) or self.soak not in SOAKS:
            raise ValueError(f"soak {self.soak!r} is not one of {', '.join(SOAKS)}")
        if self.soak_hours is not None and not (0.0 <= self.soak_hours <= SOAK_MAX_S / 3600.0):
            raise ValueError(f"soak hours {self.soak_hours!r} is outside 0..{SOAK_MAX_S / 3600:g} h")
        if not self.soak_margin_K > 0.0:
            raise ValueError(f"soak margin {self.soak_margin_K!r} K must be > 0")
        if self.fresh_air is not None and not (0.0 <= self.fresh_air <= 1.0):
            raise ValueError(f"fresh-air share {self.fresh_air!r} is outside 0..1")
        if self.climate_control not in (None, "automatic", "cool_only"):
            raise ValueError(f"RunOptions: climate_control = {self.climate_control!r} is not None, "
                             f"'automatic' or 'cool_only'")
        check_occupant(self.clothing_clo, self.metabolic_met)
        if self.soak == "sun" and any(v is not None for v in (self.cabin_start_K, self.battery_start_K,
                                                             self.interior_start_K)):
            raise ValueError("a sun soak sets the start temperatures itself: give cabin_start_K, "
                             "battery_start_K and interior_start_K only with soak='shade'")


@dataclasses.dataclass(frozen=True)
class StartState:
    """Where a drive starts: the cabin FMU's start parameters (``T_air_start``, ...), the battery
    temperature (K) and the duration of the soak that led there (s, 0 for a shade start)."""

    cabin: dict
    battery_K: float
    soak_s: float = 0.0


@dataclasses.dataclass
class RunResult:
    timeseries: pd.DataFrame
    summary: dict
    complete: bool = True


class RunError(RuntimeError):
    """A run stopped early; ``partial`` holds what had been computed (a :class:`RunResult`)."""

    def __init__(self, message: str, partial: RunResult):
        super().__init__(message)
        self.partial = partial


def _remaining_rise(history: list[float], lag: int) -> float:
    """Estimated rise (K) still to come of a temperature that approaches its saturation
    exponentially, from samples one soak step apart: the present rate times the time constant that
    the decay of the rate over ``lag`` steps gives. 0 once it no longer rises; inf while too few
    samples or no decay are seen yet."""
    if len(history) < lag + 2:
        return math.inf
    rate_now = history[-1] - history[-2]
    rate_then = history[-1 - lag] - history[-2 - lag]
    if rate_now <= 0.0:
        return 0.0
    if rate_then <= rate_now:
        return math.inf
    return rate_now * lag / math.log(rate_then / rate_now)


def _check_arguments(cycle, climate, options, fmus) -> None:
    """TypeError/ValueError naming the argument of :class:`CoSimulation` that is wrong."""
    if not isinstance(cycle, (DriveCycle, str, Path)):
        raise TypeError(f"CoSimulation: cycle is a {type(cycle).__name__}; give a DriveCycle, a standard "
                        f"cycle name or a CSV path")
    for name, value, kind in (("climate", climate, Climate), ("options", options, RunOptions)):
        if not isinstance(value, kind):
            raise TypeError(f"CoSimulation: {name} is a {type(value).__name__}, not a {kind.__name__}")
    if fmus is not None:
        if not isinstance(fmus, dict):
            raise TypeError(f"CoSimulation: fmus is a {type(fmus).__name__}; give a dict of FMU paths by name")
        missing = [name for name in FMU_NAMES if name not in fmus]
        if missing:
            raise ValueError(f"CoSimulation: fmus has no {' and no '.join(map(repr, missing))} "
                             f"(it needs the paths of {', '.join(FMU_NAMES)})")


def as_vehicle(vehicle: Vehicle | VehicleParams | None) -> Vehicle:
    """``vehicle`` as a :class:`~hevcool.vehicle.Vehicle`: None is the paper's vehicle, and
    powertrain parameters alone are the paper's vehicle with that powertrain."""
    if vehicle is None:
        return default_vehicle()
    if isinstance(vehicle, Vehicle):
        return vehicle
    if isinstance(vehicle, VehicleParams):
        return dataclasses.replace(default_vehicle(), powertrain=vehicle)
    raise TypeError(f"CoSimulation: vehicle is a {type(vehicle).__name__}; give a hevcool.vehicle.Vehicle "
                    f"(hevcool.vehicle.load_vehicle_file) or None for the paper's vehicle")


def vehicle_fmus(vehicle: Vehicle) -> dict[str, Path]:
    """The FMUs of ``vehicle`` by role (built if needed): the cabin, and the thermal system of its
    refrigerant."""
    from .fmu_builder import build_fmu

    return {"Cabin": build_fmu("Cabin")[0], "ThermalSystem": build_fmu(vehicle.thermal_fmu)[0]}


def _control_every(dt_s: float, sample_time_s: float) -> int:
    """Communication steps per controller decision: 1 at a step as long as the controller's
    sample time or longer, else their ratio, which must be a whole number."""
    if dt_s >= sample_time_s * (1.0 - 1e-9):
        return 1
    ratio = sample_time_s / dt_s
    if abs(ratio - round(ratio)) > 1e-6 * ratio:
        raise ValueError(f"dt_s = {dt_s:g} s must divide the controller's sample time of {sample_time_s:g} s "
                         f"(e.g. {sample_time_s / math.ceil(ratio):g} s)")
    return int(round(ratio))


#: largest change of the distance driven that a step coarser than the cycle's samples may cause
MAX_STEP_DISTANCE_CHANGE = 0.005


def _check_step(cycle: DriveCycle, dt_s: float, vehicle: VehicleParams) -> None:
    """ValueError if a communication step coarser than the cycle's own samples changes the distance
    the vehicle drives by more than :data:`MAX_STEP_DISTANCE_CHANGE` (checked with the powertrain
    alone, a few hundredths of a second): at 7 s on the NEDC it drives 9.5 km instead of 11.0 km."""
    own_step = float(np.min(np.diff(cycle.time_s)))
    if dt_s <= own_step * (1.0 + 1e-9) or cycle.distance_m <= 0.0:
        return
    fine = float(run_powertrain(cycle, vehicle)["distance_m"].iloc[-1])
    coarse = float(run_powertrain(cycle, vehicle, dt_s=dt_s)["distance_m"].iloc[-1])
    if fine > 0.0 and abs(coarse / fine - 1.0) > MAX_STEP_DISTANCE_CHANGE:
        raise ValueError(f"dt_s = {dt_s:g} s is too coarse for cycle {cycle.name!r}: at that step the "
                         f"vehicle drives {coarse / 1000:.2f} km instead of {fine / 1000:.2f} km "
                         f"({100 * (coarse / fine - 1):+.1f} %, more than "
                         f"{100 * MAX_STEP_DISTANCE_CHANGE:g} %); the cycle's own step is {own_step:g} s")


#: wall time of one communication step of a drive with both thermal FMUs, s (WLTC hot at 1 s on
#: this project's 2-core machine: 0.78 s for 1800 steps); a charge-balanced run makes about two passes
STEP_COST_S = 0.45e-3
#: more communication steps in a run than this are refused: about 2 h with the charge balance, and
#: a time series of some 100 columns of 8 bytes a step (1.6 GB)
MAX_STEPS = 2_000_000


def estimated_wall_s(cycle: DriveCycle, options: RunOptions) -> float:
    """About how long the drive of ``cycle`` at ``options`` takes, s (the soak not counted: it
    runs in 60 s steps and at most :data:`SOAK_MAX_S`)."""
    return cycle.duration_s / options.dt_s * STEP_COST_S * (2.0 if options.charge_balance else 1.0)


def _check_cost(cycle: DriveCycle, options: RunOptions) -> None:
    """ValueError, before anything is allocated, if the drive has more than :data:`MAX_STEPS`
    communication steps (a --dt of 1e-5 s on the WLTC: 180 million steps, some days)."""
    steps = cycle.duration_s / options.dt_s
    if steps > MAX_STEPS:
        raise ValueError(f"dt_s = {options.dt_s:g} s on cycle {cycle.name!r} ({cycle.duration_s:g} s) makes "
                         f"{steps:.3g} communication steps, more than {MAX_STEPS:.3g} (about "
                         f"{estimated_wall_s(cycle, options) / 3600:.3g} h); use a coarser dt_s or a shorter cycle")


#: speed-trace tolerance of the WLTP test (Regulation (EU) 2017/1151, Annex XXI, Sub-Annex 6,
#: 1.2.6.6): the vehicle speed stays within 2 km/h of the highest and lowest target speed within
#: 1 s of each point in time
TRACE_TOLERANCE_KMH = 2.0
TRACE_TOLERANCE_S = 1.0


def _over_windows(ufunc: np.ufunc, values: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """``ufunc.reduce(values[lo[i]:hi[i]])`` for every i, each window non-empty: one ``reduceat``
    over the index pairs (lo[i], hi[i]), whose every second result is a window's (the padding
    makes an end index of len(values) valid)."""
    padded = np.append(values, values[-1])
    return ufunc.reduceat(padded, np.column_stack((lo, hi)).ravel())[::2]


def cycle_following(df: pd.DataFrame) -> dict:
    """Whether the vehicle followed the cycle within the WLTP speed-trace tolerance
    (:data:`TRACE_TOLERANCE_KMH`, :data:`TRACE_TOLERANCE_S`), and its largest speed error (km/h)
    with the time it occurred, from a run's time series (``time_s``, ``vehicle_speed_mps``,
    ``vehicle_speed_target_mps``)."""
    t = df["time_s"].to_numpy()
    v = df["vehicle_speed_mps"].to_numpy() * 3.6
    target = df["vehicle_speed_target_mps"].to_numpy() * 3.6
    lo = np.searchsorted(t, t - TRACE_TOLERANCE_S - 1e-9, side="left")
    hi = np.searchsorted(t, t + TRACE_TOLERANCE_S + 1e-9, side="right")
    upper = _over_windows(np.maximum, target, lo, hi) + TRACE_TOLERANCE_KMH
    lower = _over_windows(np.minimum, target, lo, hi) - TRACE_TOLERANCE_KMH
    error = np.abs(v - target)
    worst = int(np.argmax(error))
    return {"follows_cycle": bool(np.all((v <= upper) & (v >= lower))),
            "speed_error_max_kmh": float(error[worst]), "speed_error_max_at_s": float(t[worst])}


class CoSimulation:
    """One vehicle over one cycle in one climate (see the module docs for the signal flow).

    ``weather``, if given, is the climate during the drive as a function of the time from its
    start (s; a measured trace): the cabin and the thermal system, the climate control and the
    radiator's air follow it step by step (at each step's middle); ``climate`` is then that of the
    soak, the start and the summary, and the powertrain's air density stays that of ``climate``.
    """

    def __init__(self, cycle: DriveCycle | str | Path, climate: Climate, options: RunOptions = RunOptions(),
                 fmus: dict[str, Path] | None = None, vehicle: Vehicle | VehicleParams | None = None,
                 controller_params=None, instances: FMUInstances | None = None,
                 cabin_parameters: dict[str, float] | None = None,
                 weather: Callable[[float], Climate] | None = None):
        _check_arguments(cycle, climate, options, fmus)
        cycle = cycle if isinstance(cycle, DriveCycle) else load_cycle(cycle)
        _check_cost(cycle, options)
        self.cycle = cycle.resample(options.dt_s)
        self.climate = climate
        if weather is not None and not callable(weather):
            raise TypeError(f"CoSimulation: weather is a {type(weather).__name__}; give a function of the "
                            f"time in s that returns a Climate, or None")
        self.weather = weather
        self.options = options
        #: the vehicle (:class:`~hevcool.vehicle.Vehicle`); its powertrain parameters are ``vehicle``
        self.definition = as_vehicle(vehicle)
        self.vehicle = self.definition.powertrain
        _check_step(cycle, options.dt_s, self.vehicle)
        params = controller_params if controller_params is not None else self.definition.controller_params
        params = dataclasses.replace(params, max_ac=options.max_ac)
        if options.climate_control is not None:
            params = dataclasses.replace(params, climate_mode=options.climate_control)
        if options.fresh_air is not None:
            params = dataclasses.replace(params, air_source_mode="fixed",
                                         recirculation_fraction=1.0 - options.fresh_air)
        if not options.ac:
            params = dataclasses.replace(params, ac_enabled=False, battery_cooling_enabled=False)
        self.controller_params = params
        #: communication steps per controller decision (1 at a step as long as its sample time)
        self._control_every = _control_every(options.dt_s, params.sample_time)
        self.fmus = fmus if fmus is not None else vehicle_fmus(self.definition)
        #: loaded FMU instances to reuse (None: load the FMUs for each run and close them after it)
        self.instances = instances
        #: parameters of the cabin FMU: the vehicle's, and ``cabin_parameters`` in their place
        self.cabin_parameters = {**self.definition.cabin_parameters, **(cabin_parameters or {})}

    def run(self, progress: Callable[[int, int], None] | None = None, start: StartState | None = None) -> RunResult:
        """Simulate the cycle from ``start`` (default: :meth:`start_state`); ``progress(k, n)`` is
        called after each of the n steps. Raises :class:`RunError` (with the results computed so
        far) when the run stops early."""
        instances = self.instances if self.instances is not None else FMUInstances()
        try:
            if start is None:
                start = self.start_state(instances)
            if not self.options.charge_balance:
                return self._run(instances, start, progress, self.options.initial_soc)
            return self._run_charge_balanced(instances, start, progress)
        finally:
            if self.instances is None:
                instances.close()

    # -- start state ------------------------------------------------------------------------------

    def _cabin_inputs(self, v_mps: float, n_passengers: float, T_vent_K: float) -> dict[str, float]:
        c = self.climate
        return {"T_amb": c.ambient_K, "phi_amb": c.relative_humidity, "SI": c.solar_W_m2, "v_veh": v_mps,
                "m_flow_vent": 0.0, "T_vent": T_vent_K, "W_vent": 0.0, "n_pas": n_passengers,
                "Q_flow_batt": 0.0, "f_fresh": 1.0}

    def start_state(self, instances: FMUInstances) -> StartState:
        """The state the drive starts from (see :class:`RunOptions` ``soak``)."""
        o, T_amb = self.options, self.climate.ambient_K
        if o.soak == "shade":
            cabin_K = o.cabin_start_K if o.cabin_start_K is not None else T_amb
            battery_K = o.battery_start_K if o.battery_start_K is not None else T_amb
            cabin = uniform_start(self.fmus["Cabin"], self._cabin_inputs(0.0, 0.0, cabin_K), cabin_K, instances)
            if o.interior_start_K is not None:
                cabin.update({"T_int_up_start": o.interior_start_K, "T_int_low_start": o.interior_start_K})
            return StartState(cabin, battery_K)
        return self.soak(instances, None if o.soak_hours is None else 3600.0 * o.soak_hours, o.soak_margin_K)

    def soak(self, instances: FMUInstances, duration_s: float | None = None,
             saturation_margin_K: float = SOAK_SATURATION_MARGIN_K, trace: list | None = None) -> StartState:
        """Park the vehicle under the run's climate (A/C, engine, pump, blower and fan off, nobody
        inside), from everything at the ambient temperature, for ``duration_s`` s or, if None,
        until the cabin air and the battery are within ``saturation_margin_K`` of saturation
        (at most :data:`SOAK_MAX_S`). The battery and the cabin's lower interior exchange heat
        through the floor (eq. 6), both ways. Returns the state reached; with ``trace``, appends
        ``(time_s, T_air, T_int_up, T_int_low, T_glass, T_wall, T_batt)`` (K) at every soak step."""
        T_amb = self.climate.ambient_K
        inputs = self._cabin_inputs(0.0, 0.0, T_amb)
        cabin = instances.acquire(self.fmus["Cabin"], {**self.cabin_parameters, **uniform_start(
            self.fmus["Cabin"], inputs, T_amb, instances)}, self.options.tolerance)
        thermal = instances.acquire(self.fmus["ThermalSystem"], self.thermal_parameters(T_amb, T_amb),
                                    self.options.tolerance)
        cabin.initialize(inputs)
        T_int_low, W_amb = cabin.get(["T_int_low", "W_amb"])
        parked = {**PARKED_INPUTS, "T_evap_in": T_amb, "X_evap_in": float(W_amb), "T_amb": T_amb}
        thermal.initialize({**parked, "T_cabin_int": float(T_int_low)})
        E_cabin, = thermal.get(["E_batt_cabin"])
        n_max = int(round((SOAK_MAX_S if duration_s is None else duration_s) / SOAK_STEP_S))
        lag = int(round(3600.0 / SOAK_STEP_S))
        air, battery = [], []
        for _ in range(n_max):
            thermal.set({"T_cabin_int": float(T_int_low)}, allowed=("input",))
            thermal.step(SOAK_STEP_S)
            T_batt, E_now = thermal.get(["T_batt", "E_batt_cabin"])
            cabin.set({"Q_flow_batt": -(E_now - E_cabin) / SOAK_STEP_S}, allowed=("input",))
            E_cabin = E_now
            cabin.step(SOAK_STEP_S)
            T_air, T_int_up, T_int_low, T_glass, T_wall = cabin.get(SOAK_TRACE[1:6])
            air.append(float(T_air))
            battery.append(float(T_batt))
            if trace is not None:
                trace.append((SOAK_STEP_S * len(air), float(T_air), float(T_int_up), float(T_int_low),
                              float(T_glass), float(T_wall), float(T_batt)))
            if duration_s is None and max(_remaining_rise(air, lag), _remaining_rise(battery, lag)) \
                    < saturation_margin_K:
                break
        states = dict(zip(STATE_STARTS.values(), cabin.get(list(STATE_STARTS))))
        return StartState({k: float(v) for k, v in states.items()}, battery[-1] if battery else T_amb,
                          SOAK_STEP_S * len(air))

    def thermal_parameters(self, battery_K: float, walls_K: float) -> dict[str, float]:
        """The thermal-system FMU's parameters for a drive or a soak: the vehicle's, the battery's
        and its coolant's start temperature ``battery_K`` and the circuit walls' ``walls_K`` (K)."""
        return {**self.definition.thermal_parameters, **{name: battery_K for name in _COOLANT_STARTS},
                "T_wall_start": walls_K}

    # -- the drive ---------------------------------------------------------------------------------

    def _run_charge_balanced(self, instances: FMUInstances, start: StartState, progress) -> RunResult:
        """The drive repeated from the initial SoC at which it is charge-balanced."""
        b = self.vehicle.battery
        passes: list[RunResult] = []

        def delta_soc(initial_soc: float):
            result = self._run(instances, start, progress, initial_soc)
            passes.append(result)
            return result.summary["delta_soc"], result

        guess = b.initial_soc if self.options.initial_soc is None else self.options.initial_soc
        found = balance_initial_soc(delta_soc, guess, tolerance=self.options.soc_tolerance,
                                    bounds=(b.soc_min, b.soc_max))
        result, first = found.result, passes[0].summary
        result.summary.update({
            "soc_balance_evaluations": found.evaluations,
            "soc_balance_converged": found.converged,
            "single_pass_initial_soc": first["initial_soc"],
            "single_pass_delta_soc": first["delta_soc"],
            "fuel_l_per_100km_gtr15_single_pass": first["fuel_l_per_100km_soc_corrected"],
            "wall_time_s": sum(p.summary["wall_time_s"] for p in passes),
        })
        return result

    def _run(self, instances: FMUInstances, start: StartState, progress, initial_soc: float | None) -> RunResult:
        t_wall = time.perf_counter()
        o, c = self.options, self.climate
        cycle = self.cycle
        n = cycle.time_s.size - 1
        dt = o.dt_s
        controller = ThermalController(self.controller_params)
        powertrain = Powertrain(self.vehicle, initial_soc=initial_soc, ambient_temperature_K=c.ambient_K)
        soc0 = powertrain.soc

        cabin_inputs = self._cabin_inputs(float(cycle.speed_mps[0]), o.n_passengers, start.cabin["T_air_start"])
        cabin = instances.acquire(self.fmus["Cabin"], {**self.cabin_parameters, **start.cabin}, o.tolerance)
        thermal = instances.acquire(self.fmus["ThermalSystem"], self.thermal_parameters(start.battery_K, c.ambient_K),
                                    o.tolerance)
        units = {**{f"cabin.{name}": cabin.units[name] for name in CABIN_OUTPUTS},
                 **{f"thermal.{name}": thermal.units[name] for name in THERMAL_OUTPUTS},
                 "cabin.Q_flow_batt": "W", "control.T_evap_in_K": "K", "control.X_evap_in": "kg/kg"}
        rows_thermal, rows_cabin, rows_pt, rows_ctl = [], [], [], []
        error = None
        try:
            set_thermal, read_thermal = thermal.prepare(ThermalInputs._fields, ("input",)).set, \
                thermal.prepare(THERMAL_OUTPUTS).get
            set_cabin, read_cabin = cabin.prepare(CabinStepInputs._fields, ("input",)).set, \
                cabin.prepare(CABIN_OUTPUTS).get
            target_mps, time_s = cycle.speed_mps.tolist(), cycle.time_s.tolist()
            cabin.initialize(cabin_inputs)
            cabin_out = CabinOutputs._make(read_cabin())
            thermal.initialize(self._thermal_inputs(controller, None, cabin_out, c, target_mps[0], 0.0, 0.0,
                                                    True)._asdict())
            thermal_out = ThermalOutputs._make(read_thermal())
            q_joule, radiator_air = 0.0, 0.0
            every = self._control_every
            energy_rule = controller.params.energy_rule  # the previous powertrain step at step k
            for k in range(n):
                w = self.climate_at(time_s[k] + 0.5 * dt)
                decide = k % every == 0
                if decide:  # the controller's sample instants; its commands are held in between
                    command = controller.step(
                        dt * every, cabin_out.T_air, thermal_out.T_batt, thermal_out.T_evap, thermal_out.T_chiller,
                        p_discharge_Pa=thermal_out.p_discharge, T_discharge_K=thermal_out.T_discharge,
                        T_fin_K=thermal_out.T_evap_fin, T_ambient_K=w.ambient_K,
                        **(powertrain_state(rows_pt[-1]) if energy_rule and rows_pt else {}))
                v_now = target_mps[0] if k == 0 else rows_pt[-1][_SPEED]
                inputs = self._thermal_inputs(controller, command, cabin_out, w, v_now, q_joule, radiator_air, decide)
                set_thermal(inputs)
                thermal.step(dt)
                before, thermal_out = thermal_out, ThermalOutputs._make(read_thermal())
                p_comp, p_blower, p_pump, p_fan, q_batt_cabin = _step_means(before, thermal_out, dt)
                set_cabin(CabinStepInputs(T_amb=w.ambient_K, phi_amb=w.relative_humidity, SI=w.solar_W_m2,
                                          v_veh=v_now, m_flow_vent=thermal_out.m_flow_vent,
                                          T_vent=thermal_out.T_air_off, W_vent=thermal_out.X_air_off,
                                          Q_flow_batt=-q_batt_cabin, f_fresh=self._fresh_share))
                cabin.step(dt)
                cabin_out = CabinOutputs._make(read_cabin())
                step = powertrain.step_tuple(target_mps[k + 1], dt, thermal_out.T_batt,
                                             max(p_comp, 0.0), max(p_blower + p_pump + p_fan, 0.0))
                q_joule = step[_JOULE]
                radiator_air = controller.engine_cooling_air(step[_FUEL_POWER], w.ambient_K, dt)
                rows_pt.append(step)
                rows_thermal.append(thermal_out)
                rows_cabin.append((*cabin_out, -q_batt_cabin))
                rows_ctl.append((command.compressor_speed_rad_s, float(command.txv1_open), float(command.txv2_open),
                                 float(command.pump_on), command.blower_mass_flow_kg_s, command.fan_speed,
                                 inputs.m_flow_air_engine, command.T_vent_set_K, float(command.dehumidifying),
                                 1.0 - self._fresh_share, command.state.value, command.compressor_limit,
                                 inputs.T_evap_in, inputs.X_evap_in))
                if progress is not None:
                    progress(k + 1, n)
        except (FMUError, ValueError) as exc:
            error = exc
        result = self._result(rows_pt, rows_thermal, rows_cabin, rows_ctl, soc0, start,
                              time.perf_counter() - t_wall, units, complete=error is None)
        if error is not None:
            t_fail = cycle.time_s[len(rows_pt)]
            raise RunError(f"the run stopped at t = {t_fail:g} s: {error}", result) from error
        return result

    def climate_at(self, t_s: float) -> Climate:
        """The climate ``t_s`` s into the drive: ``weather(t_s)``, or the run's climate."""
        return self.climate if self.weather is None else self.weather(t_s)

    def _thermal_inputs(self, controller: ThermalController, command, cabin_out: CabinOutputs, c: Climate,
                        v_mps: float, q_joule_W: float, radiator_air_kg_s: float, decide: bool) -> ThermalInputs:
        """The thermal-system FMU's inputs in climate ``c``; at a controller instant (``decide``)
        the climate control chooses the intake, in between the held intake mixes the present
        cabin air."""
        if decide:
            source = controller.air_source(cabin_out.T_air, cabin_out.W_air, c.ambient_K, cabin_out.W_amb,
                                           cabin_out.x_CO2, self.options.dt_s * self._control_every)
            #: fresh-air share of the vent stream (its CO2 is the ambient one), held between decisions
            self._fresh_share = 1.0 - source.recirculation_fraction
            T_in, W_in = source.T_K, source.W
        else:
            T_in, W_in = evaporator_inlet_air(cabin_out.T_air, cabin_out.W_air, c.ambient_K,
                                              cabin_out.W_amb, 1.0 - self._fresh_share)
        if command is None:  # initialisation: everything off
            speed, txv1, txv2, pump, blower, fan = self.controller_params.compressor_speed_off, 0.0, 0.0, 1.0, \
                self.controller_params.blower_mass_flow_min, 0.0
            vent = NO_REHEAT_K
        else:
            speed, txv1, txv2 = command.compressor_speed_rad_s, float(command.txv1_open), float(command.txv2_open)
            pump, blower, fan = float(command.pump_on), command.blower_mass_flow_kg_s, command.fan_speed
            vent = command.T_vent_set_K
        return ThermalInputs(n_comp=speed, txv1_open=txv1, txv2_open=txv2, m_flow_blower=blower,
                             T_evap_in=T_in, X_evap_in=W_in, v_veh=v_mps, T_amb=c.ambient_K,
                             Q_gen=q_joule_W, T_cabin_int=cabin_out.T_int_low, pump_on=pump, fan_speed=fan,
                             m_flow_air_engine=radiator_air_kg_s, T_vent_set=vent)

    def _result(self, rows_pt, rows_thermal, rows_cabin, rows_ctl, soc0, start, wall, units, complete) -> RunResult:
        m = len(rows_pt)
        t = self.cycle.time_s[1:m + 1]
        pt = pd.DataFrame(np.array(rows_pt, dtype=float).reshape(m, len(STEP_FIELDS)), columns=list(STEP_FIELDS))
        pt["time_s"] = t
        pt.insert(1, "dt_s", np.full(m, self.options.dt_s))
        th = pd.DataFrame(np.array(rows_thermal, dtype=float).reshape(m, len(THERMAL_OUTPUTS)),
                          columns=[f"thermal.{n}" for n in THERMAL_OUTPUTS])
        cb = pd.DataFrame(np.array(rows_cabin, dtype=float).reshape(m, len(CABIN_OUTPUTS) + 1),
                          columns=[f"cabin.{n}" for n in CABIN_OUTPUTS] + ["cabin.Q_flow_batt"])
        ctl = pd.DataFrame(rows_ctl, columns=["control.compressor_speed_rad_s", "control.txv1_open",
                                              "control.txv2_open", "control.pump_on",
                                              "control.blower_mass_flow_kg_s", "control.fan_speed",
                                              "control.radiator_air_kg_s", "control.T_vent_set_K",
                                              "control.dehumidifying",
                                              "control.recirculation", "control.state", "control.compressor_limit",
                                              "control.T_evap_in_K", "control.X_evap_in"])
        df = pd.concat([pt, th, cb, ctl], axis=1)
        o = self.options
        df = pd.concat([df, comfort_timeseries(df, self.cabin_parameters, o.clothing_clo, o.metabolic_met)], axis=1)
        summary = self._summary(df, soc0, start, wall) if m > 0 else {"complete": False}
        summary["complete"] = complete
        # the units last: pandas deep-copies attrs into every frame or column derived from df
        df.attrs["units"] = {col: units.get(col) or COMFORT_COLUMNS.get(col) or _unit_from_suffix(col)
                             for col in df.columns}
        return RunResult(df, summary, complete)

    def _summary(self, df: pd.DataFrame, soc0: float, start: StartState, wall: float) -> dict:
        summary = self._results(df, soc0, start, wall)
        summary["warnings"] = range_warnings(summary)
        summary["within_validated_range"] = not summary["warnings"]
        return summary

    def _results(self, df: pd.DataFrame, soc0: float, start: StartState, wall: float) -> dict:
        if float(df["distance_m"].iloc[-1]) > 0.0:
            pt = summarize(df, self.vehicle, initial_soc=soc0, cycle_distance_m=self.cycle.distance_m)
        else:  # the vehicle never moved (a long idle): consumption per distance is undefined (NaN)
            pt = {"distance_m": 0.0, "fuel_mass_kg": float(df["fuel_mass_kg"].iloc[-1]),
                  "fuel_l_per_100km": float("nan"), "fuel_l_per_100km_soc_corrected": float("nan")}
        c, o = self.climate, self.options

        def kwh(name: str) -> float:  # the FMU's integrals start at 0 with the drive
            return float(df[f"thermal.{name}"].iloc[-1]) / 3.6e6

        v = self.definition
        return {
            "cycle": self.cycle.name,
            "vehicle": v.name,
            "vehicle_file": v.source_file,
            "vehicle_sha256": v.sha256,
            "controller_file": v.controller_file,
            "controller_sha256": v.controller_sha256,
            "refrigerant": v.refrigerant,
            "ambient_C": c.ambient_K - 273.15,
            "solar_W_m2": c.solar_W_m2,
            "rh_percent": 100.0 * c.relative_humidity,
            "ac": ("max" if o.max_ac else "on") if o.ac else "off",
            "soak": o.soak,
            "soak_hours": start.soak_s / 3600.0,
            "occupants": o.n_passengers,
            "fresh_air": "auto" if o.fresh_air is None else o.fresh_air,
            "fresh_air_share_mean": float(1.0 - df["control.recirculation"].mean()),
            "dt_s": o.dt_s,
            "tolerance": o.tolerance,
            "distance_km": pt["distance_m"] / 1000.0,
            "fuel_l_per_100km": pt["fuel_l_per_100km"],
            "fuel_l_per_100km_soc_corrected": pt["fuel_l_per_100km_soc_corrected"],
            "initial_soc": soc0,
            "delta_soc": float(df["battery_soc"].iloc[-1]) - soc0,
            "fuel_energy_MJ": pt["fuel_mass_kg"] * self.vehicle.fuel.lower_heating_value_J_kg / 1e6,
            "compressor_electric_kWh": kwh("E_comp_el"),
            "blower_electric_kWh": kwh("E_blower_el"),
            "pump_electric_kWh": kwh("E_pump_el"),
            "condenser_fan_electric_kWh": kwh("E_fan_el"),
            "heater_core_heat_kWh": kwh("E_reheat"),
            "dehumidifying_share": float(df["control.dehumidifying"].mean()),
            "cabin_start_C": start.cabin["T_air_start"] - 273.15,
            "battery_start_C": start.battery_K - 273.15,
            "cabin_final_C": float(df["cabin.T_air"].iloc[-1]) - 273.15,
            "cabin_CO2_max_ppm": 1e6 * float(df["cabin.x_CO2"].max()),
            "battery_max_C": float(df["thermal.T_batt"].max()) - 273.15,
            "p_discharge_max_bar": float(df["thermal.p_discharge"].max()) / 1e5,
            "T_discharge_max_C": float(df["thermal.T_discharge"].max()) - 273.15,
            "speed_error_rms_kmh": 3.6 * float(np.sqrt(np.mean(df["speed_error_mps"] ** 2))),
            "energy_balance": vehicle_energy_balance(df, self.vehicle, c.ambient_K),
            **cycle_following(df),
            "comfort": comfort_summary(df, o.clothing_clo, o.metabolic_met),
            "wall_time_s": wall,
        }


#: the energy balances' residuals the README promises (0.5 %) and what each is a share of
MAX_RESIDUAL_SHARE = 0.005
_RESIDUALS = (("residual_J", "fuel_energy_J", "powertrain"),
              ("thermal_loads_residual_J", None, "thermal loads"),
              ("battery_cabin_heat_residual_J", "battery_to_cabin_heat_J", "battery-to-cabin heat"),
              ("vent_air_residual_J", "vent_air_exchanged_J", "vent air"))


def range_warnings(summary: dict) -> list[str]:
    """Where a run left the range in which the models were validated, one sentence each: a start
    temperature (after a sun soak) outside :class:`RunOptions`' start ranges, or an energy balance
    whose residual exceeds :data:`MAX_RESIDUAL_SHARE` (the models then disagree with each other)."""
    out = []
    for name, key, (lo, hi) in (("battery", "battery_start_C", RunOptions.BATTERY_START_RANGE_K),
                                ("cabin", "cabin_start_C", RunOptions.CABIN_START_RANGE_K)):
        value = summary.get(key)
        if value is not None and math.isfinite(value) and not _within(value + 273.15, lo, hi):
            out.append(f"the {name} starts at {value:.1f} °C, outside the {lo - 273.15:g}..{hi - 273.15:g} °C "
                       f"its models were validated for")
    e = summary.get("energy_balance") or {}
    for residual, reference, label in _RESIDUALS:
        if residual not in e:
            continue
        ref = abs(e["hv_aux_loads_J"] + e["lv_aux_loads_J"]) if reference is None else abs(e[reference])
        if ref > 0.0 and abs(e[residual]) > MAX_RESIDUAL_SHARE * ref:
            out.append(f"the {label} energy balance is off by {100 * abs(e[residual]) / ref:.2f} % "
                       f"(more than {100 * MAX_RESIDUAL_SHARE:g} %)")
    return out


def vehicle_energy_balance(df: pd.DataFrame, vehicle: VehicleParams, ambient_K: float) -> dict[str, float]:
    """Energy balance of a co-simulated run over all FMUs and the master, J.

    The powertrain's balance (:func:`hevcool.powertrain.energy.energy_balance`: fuel and battery
    against losses, loads, road and kinetic energy, with its ``residual_J``) and, across the FMU
    boundaries, three further balances with their residuals:

    * electric loads: what the thermal system draws (compressor on the HV bus; blower, coolant
      pump and condenser fan on the 12 V net) against what the powertrain booked;
    * battery-cabin heat (eq. 6): what the cabin's lower interior received against what the
      battery gave;
    * vent air: the air stream leaves the cabin (or, its fresh share, the ambient at
      ``ambient_K``), passes the blower (whose electric power it takes up as heat), the
      evaporator and the heater core, and enters the cabin again: the heat it brings into the
      cabin (sensible and latent) against the blower's heat, the evaporator's capacity, the
      heater core's heat and the enthalpy of the fresh share, all with the moist-air specific heat of the stream (``CP_DRY_AIR + W CP_VAPOUR``)
      and the latent heat at 0 °C, as the cabin and the evaporator take them. The residual, a
      few 0.1 % of the evaporator's heat, is the vapour's specific heat between the evaporator's
      inlet humidity and the cabin's vent humidity and the cabin's dry-air storage.
    """
    dt = df["dt_s"].to_numpy()

    def integral(column: str) -> float:
        return float(np.sum(df[column].to_numpy() * dt))

    def final(name: str) -> float:  # the FMU's integrals start at 0 with the drive
        return float(df[f"thermal.{name}"].iloc[-1])

    out = dict(energy_balance(df, vehicle))
    drawn = {"compressor_electric_J": final("E_comp_el"), "blower_electric_J": final("E_blower_el"),
             "pump_electric_J": final("E_pump_el"), "condenser_fan_electric_J": final("E_fan_el")}
    out.update(drawn)
    out["thermal_loads_residual_J"] = out["hv_aux_loads_J"] + out["lv_aux_loads_J"] - sum(drawn.values())
    out["battery_to_cabin_heat_J"] = integral("cabin.Q_flow_batt")
    out["battery_cabin_heat_residual_J"] = out["battery_to_cabin_heat_J"] + final("E_batt_cabin")
    fresh_enthalpy = ((CP_DRY_AIR + CP_VAPOUR * df["cabin.W_amb"].to_numpy()) * (ambient_K - df["cabin.T_air"].to_numpy())
                      + H_FG_0 * (df["cabin.W_amb"].to_numpy() - df["cabin.W_air"].to_numpy()))
    fresh_flow = df["thermal.m_flow_vent"].to_numpy() * (1.0 - df["control.recirculation"].to_numpy())
    out["vent_air_heat_J"] = integral("cabin.Q_flow_vent_sen") + integral("cabin.Q_flow_vent_lat")
    out["evaporator_heat_J"] = integral("thermal.Q_flow_evap_sens") + integral("thermal.Q_flow_evap_lat")
    out["heater_core_heat_J"] = final("E_reheat")
    out["fresh_air_enthalpy_J"] = float(np.sum(fresh_flow * fresh_enthalpy * dt))
    out["vent_air_residual_J"] = (out["vent_air_heat_J"] + out["evaporator_heat_J"] - out["blower_electric_J"]
                                  - out["heater_core_heat_J"] - out["fresh_air_enthalpy_J"])
    #: what the vent air stream exchanges on its way: the scale of its residual
    out["vent_air_exchanged_J"] = (abs(out["evaporator_heat_J"]) + out["heater_core_heat_J"] + out["blower_electric_J"]
                                   + abs(out["fresh_air_enthalpy_J"]))
    return out


_UNIT_SUFFIXES = (("_mps2", "m/s2"), ("_mps", "m/s"), ("_rad_s", "rad/s"), ("_Nm", "N.m"), ("_kg_s", "kg/s"),
                  ("_kg", "kg"), ("_W", "W"), ("_V", "V"), ("_A", "A"), ("_ohm", "Ohm"), ("_m", "m"),
                  ("_s", "s"), ("_N", "N"), ("_K", "K"))


def _unit_from_suffix(column: str) -> str:
    """Unit of a powertrain or controller column, from its name (``engine_speed_rad_s``)."""
    return next((unit for suffix, unit in _UNIT_SUFFIXES if column.endswith(suffix)), "")


#: FMU instances of this process for :func:`run_case`: a sweep worker loads each FMU once and
#: resets it for every further case (processes never share it, see hevcool.sweep.worker).
_CASE_INSTANCES = FMUInstances()


def run_case(case: dict) -> dict:
    """One sweep case -> its summary (with the ``scenario`` it ran; nested tables as dotted
    keys, :func:`flat_summary`). The case keys (``cycle``, a
    ``scenario`` name, the scenario settings such as ``ambient_C`` or ``soak``, ``initial_soc``,
    ``charge_balance``, and ``vehicle.``, ``controller.`` and ``cabin.`` overrides) are those of
    :mod:`hevcool.cases`."""
    args = case_arguments(case)
    simulation = CoSimulation(args.cycle, Climate(**args.scenario.climate_kwargs()),
                              RunOptions(**args.scenario.options_kwargs(), **args.options),
                              vehicle=args.vehicle, controller_params=args.controller_params,
                              cabin_parameters=args.cabin_parameters, instances=_CASE_INSTANCES)
    return flat_summary({"scenario": args.scenario.name, **simulation.run().summary})


def flat_summary(summary: dict) -> dict:
    """``summary`` with its nested tables (``energy_balance``) as ``"table.key"`` entries: one
    row of scalars, as sweep tables hold them."""
    flat = {}
    for key, value in summary.items():
        if isinstance(value, dict):
            flat.update({f"{key}.{k}": v for k, v in value.items()})
        elif isinstance(value, list):                # the warnings: one text
            flat[key] = "; ".join(map(str, value))
        else:
            flat[key] = value
    return flat

