"""The model of one measured test: the adapter between calibration parameters and the co-simulation.

Parameters are dotted keys of the vehicle file (file units):

* ``cabin.<name>``: a Cabin FMU parameter (``cabin.k_sol_glass``, ``cabin.C_int`` in J/K);
* ``battery_thermal.<name>``: a battery-loop parameter of the ThermalSystem FMU, ``cooling.<name>``
  there (``battery_thermal.R_amb_0`` in K/W, ``battery_thermal.m_cell`` in kg);
* ``controller.<name>``: a :class:`hevcool.control.ControllerParams` field (SI);
* any other ``table.key``: a powertrain value of ``data/vehicle.toml``
  (``vehicle.test_mass_kg``, ``electrical.lv_base_load_W``).

:func:`resolve` is the one place that maps them onto the model: a
:class:`hevcool.vehicle.Vehicle` (``load_vehicle_file(FILE).with_values(overrides)``), whose
tables and keys these are, given to ``CoSimulation(vehicle=...)``.

The test's climate (ambient temperature, irradiance, humidity) follows the measured trace: the
co-simulation's ``weather`` (:class:`hevcool.cosim.CoSimulation`). The hot soak
(parked, A/C off, blower and pump off) is stepped as :meth:`hevcool.cosim.CoSimulation.soak`,
at :data:`SOAK_STEP_S`, from the start state of tests.toml. The simulated channels pass the
first-order sensor lag of tests.toml (:func:`lag`) and are interpolated to the measurement times.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from ...chamber import uniform_start
from ...cosim import Climate, CoSimulation, RunOptions
from ...cycles import DriveCycle
from ...fmu import FMUInstances
from .data import Trace

__all__ = ["Base", "resolve", "simulate", "predict", "lag", "SOAK_STEP_S", "PREFIX_CABIN", "PREFIX_BATTERY",
           "PREFIX_CONTROLLER", "load_base", "Resolved"]

PREFIX_CABIN, PREFIX_BATTERY, PREFIX_CONTROLLER = "cabin.", "battery_thermal.", "controller."
#: communication step of the simulated hot soak, s (as hevcool.cosim.SOAK_STEP_S)
SOAK_STEP_S = 60.0
#: communication step of pull-downs and drives, s
DRIVE_STEP_S = 1.0
#: relative tolerance of the FMUs' CVODE in calibration runs: tighter than a run's (1e-5), so that
#: the solver's error, which jumps with the step sequence as a parameter changes, stays well below
#: the response to a Jacobian step
TOLERANCE = 1e-6


@dataclasses.dataclass(frozen=True)
class Base:
    """The vehicle the calibration starts from: a vehicle file (None: the paper's vehicle) and the
    FMUs by role (``Cabin``, ``ThermalSystem``; empty: the vehicle's own)."""

    vehicle_file: str | None = None
    fmus: tuple = ()


def load_base(path: str | Path | None, fmus: dict[str, Path] | None = None) -> Base:
    """``--vehicle FILE``, checked here (a :class:`hevcool.vehicle.VehicleFileError`, a
    ValueError, before any simulation)."""
    from ...vehicle import load_vehicle_file

    load_vehicle_file(path)
    return Base(None if path is None else str(path), tuple(sorted((k, str(v)) for k, v in (fmus or {}).items())))


@dataclasses.dataclass
class Resolved:
    vehicle: object
    cabin: dict
    thermal: dict
    controller: object
    fmus: dict


def resolve(base: Base, overrides: dict):
    """The co-simulation arguments of ``base`` with ``overrides``: the
    :class:`hevcool.vehicle.Vehicle` and, for the parked soak that steps the FMUs itself, its
    Cabin and ThermalSystem parameters and controller."""
    from ...cosim import vehicle_fmus
    from ...vehicle import load_vehicle_file

    vehicle = load_vehicle_file(base.vehicle_file)
    if overrides:
        vehicle = vehicle.with_values(overrides, where="calibration")
    fmus = dict(base.fmus) or vehicle_fmus(vehicle)
    return Resolved(vehicle, vehicle.cabin_parameters, vehicle.thermal_parameters, vehicle.controller_params,
                    {k: Path(v) for k, v in fmus.items()})


# --- the climate of the trace --------------------------------------------------------------------


def _climate_at(trace: Trace, t: float) -> Climate:
    return Climate(float(np.interp(t, trace.time_s, trace.ambient_K)),
                   float(np.interp(t, trace.time_s, trace.solar_W_m2)),
                   float(np.interp(t, trace.time_s, trace.relative_humidity)))


def _cabin_climate(climate: Climate) -> dict[str, float]:
    return {"T_amb": climate.ambient_K, "SI": climate.solar_W_m2, "phi_amb": climate.relative_humidity}


def _soak(trace: Trace, r: Resolved, instances: FMUInstances) -> dict[str, np.ndarray]:
    """The parked vehicle (A/C, blower, pump off) under the trace's climate, from its start state."""
    cabin_fmu, thermal_fmu = r.fmus["Cabin"], r.fmus["ThermalSystem"]
    c0 = _climate_at(trace, 0.0)
    T0, Tb = trace.start["cabin_K"], trace.start["battery_K"]
    inputs = {**_cabin_climate(c0), "v_veh": 0.0, "m_flow_vent": 0.0, "T_vent": T0, "W_vent": 0.0, "n_pas": 0.0,
              "Q_flow_batt": 0.0, "f_fresh": 1.0}
    starts = uniform_start(cabin_fmu, inputs, T0, instances)
    if "interior_K" in trace.start:
        starts.update({"T_int_up_start": trace.start["interior_K"], "T_int_low_start": trace.start["interior_K"]})
    cabin = instances.acquire(cabin_fmu, {**r.cabin, **starts}, TOLERANCE)
    thermal = instances.acquire(thermal_fmu, {"T_batt_start": Tb, "T_supply_start": Tb, "T_return_start": Tb,
                                              "T_tank_start": Tb, "T_wall_start": c0.ambient_K, **r.thermal}, TOLERANCE)
    cabin.initialize(inputs)
    T_int_low, W_amb = cabin.get(["T_int_low", "W_amb"])
    parked = {"n_comp": 0.0, "txv1_open": 0.0, "txv2_open": 0.0, "m_flow_blower": 0.0, "T_evap_in": c0.ambient_K,
              "X_evap_in": float(W_amb), "v_veh": 0.0, "T_amb": c0.ambient_K, "Q_gen": 0.0, "pump_on": 0.0,
              "fan_speed": 0.0}
    thermal.initialize({**parked, "T_cabin_int": float(T_int_low)})
    E_cabin, = thermal.get(["E_batt_cabin"])
    n = max(1, int(math.ceil(trace.duration_s / SOAK_STEP_S - 1e-9)))
    t, air, batt = [0.0], [T0], [Tb]
    for k in range(n):
        climate = _climate_at(trace, (k + 0.5) * SOAK_STEP_S)
        thermal.set({"T_cabin_int": float(T_int_low), "T_amb": climate.ambient_K, "T_evap_in": climate.ambient_K},
                    allowed=("input",))
        thermal.step(SOAK_STEP_S)
        T_batt, E_now = thermal.get(["T_batt", "E_batt_cabin"])
        cabin.set({"Q_flow_batt": -(E_now - E_cabin) / SOAK_STEP_S, **_cabin_climate(climate)}, allowed=("input",))
        E_cabin = E_now
        cabin.step(SOAK_STEP_S)
        T_air, T_int_low = cabin.get(["T_air", "T_int_low"])
        t.append((k + 1) * SOAK_STEP_S)
        air.append(float(T_air))
        batt.append(float(T_batt))
    return {"time_s": np.array(t), "cabin_K": np.array(air), "battery_K": np.array(batt)}


def _drive(trace: Trace, r: Resolved, instances: FMUInstances) -> dict[str, np.ndarray]:
    """A drive or a pull-down in the trace's climate, from the start state of tests.toml, with
    the ThermalSystem parameters of ``r``."""
    start = trace.start
    options = RunOptions(ac=trace.ac, max_ac=trace.kind == "pulldown", charge_balance=False,
                         initial_soc=start.get("soc"), cabin_start_K=start["cabin_K"],
                         battery_start_K=start["battery_K"], interior_start_K=start.get("interior_K"),
                         dt_s=DRIVE_STEP_S, tolerance=TOLERANCE)
    sim = CoSimulation(DriveCycle(trace.name, trace.time_s, trace.speed_mps), _climate_at(trace, 0.0), options,
                       fmus=r.fmus, vehicle=r.vehicle, instances=instances,
                       weather=lambda t: _climate_at(trace, t))
    result = sim.run()
    df = result.timeseries
    first = {"time_s": 0.0, "cabin_K": trace.start["cabin_K"], "battery_K": trace.start["battery_K"],
             "soc": result.summary["initial_soc"], "fuel_kg": 0.0}
    cols = {"time_s": "time_s", "cabin_K": "cabin.T_air", "battery_K": "thermal.T_batt", "soc": "battery_soc",
            "fuel_kg": "fuel_mass_kg", "vent_K": "cabin.T_vent_out", "compressor_W": "thermal.P_comp_el"}
    out = {}
    for name, col in cols.items():
        v = df[col].to_numpy(dtype=float)
        out[name] = np.concatenate([[first.get(name, v[0])], v])
    return out


def _chamber(trace: Trace, r: Resolved, instances: FMUInstances) -> dict[str, np.ndarray]:
    """The scalar targets of targets.toml (the paper's Table-2 tests, as calibration/cabin.py runs
    them): the hot soak in the chamber until saturation (parked, A/C off, empty, everything
    starting at the chamber air; :data:`hevcool.chamber.HOT_SOAK_MARGIN_K`), then from that state
    the system pull-down at maximum A/C over the PULLDOWN cycle; the cabin air at saturation and
    the first time the pull-down brings it to the level (beyond the cycle: its end plus
    :data:`hevcool.calibration.cabin.LATE_S_PER_K` per kelvin still to go, a smooth residual)."""
    from ...chamber import HOT_SOAK_MARGIN_K, crossing_time
    from ..cabin import LATE_S_PER_K

    sim = CoSimulation("PULLDOWN", _climate_at(trace, 0.0),
                       RunOptions(max_ac=True, soak="sun", soak_margin_K=HOT_SOAK_MARGIN_K, charge_balance=False,
                                  tolerance=TOLERANCE),
                       fmus=r.fmus, vehicle=r.vehicle, instances=instances)
    start = sim.start_state(instances)
    out = {"time_s": np.zeros(1), "saturation_K": np.array([start.cabin["T_air_start"]])}
    if "pulldown_time_s" in trace.measured:
        df = sim.run(start=start).timeseries.set_index("time_s")
        level = trace.start["pulldown_level_K"]
        t = crossing_time(df, "cabin.T_air", level)
        if math.isnan(t):
            t = float(df.index[-1]) + LATE_S_PER_K * (float(df["cabin.T_air"].iloc[-1]) - level)
        out["pulldown_time_s"] = np.array([t])
    return out


def simulate(base: Base, overrides: dict, trace: Trace, instances: FMUInstances) -> dict[str, np.ndarray]:
    """The simulated channels (SI) of ``trace`` with parameters ``overrides``, on the simulator's
    time grid (``time_s`` from 0); for the scalar targets (kind ``chamber``) one value each."""
    r = resolve(base, overrides)
    run = {"hot_soak": _soak, "chamber": _chamber}.get(trace.kind, _drive)
    return run(trace, r, instances)


def lag(time_s: np.ndarray, values: np.ndarray, tau_s: float) -> np.ndarray:
    """A first-order sensor of time constant ``tau_s`` reading ``values`` (exact for a signal
    held over each step), in equilibrium with the signal at the first sample."""
    if tau_s <= 0.0:
        return np.asarray(values, dtype=float)
    out = np.empty(len(values))
    out[0] = values[0]
    a = np.exp(-np.diff(time_s) / tau_s)
    for k in range(1, len(values)):
        out[k] = a[k - 1] * out[k - 1] + (1.0 - a[k - 1]) * values[k]
    return out


def predict(trace: Trace, sim: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The simulated channels that ``trace`` measured, as its sensors would read them, at its times."""
    out = {}
    for channel in trace.measured:
        if channel not in sim:
            continue
        read = lag(sim["time_s"], sim[channel], trace.tau_s.get(channel, 0.0))
        out[channel] = np.interp(trace.time_s, sim["time_s"], read)
    return out
