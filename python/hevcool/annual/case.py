"""The case function of the annual grid: one trip in one hour's weather, with or without A/C.

:func:`run_trip` is what the sweep workers call (``hevcool.annual.case:run_trip``). A case::

    {"cycle": "WLTC", "ac": "on", "ambient_C": 30.0, "solar_W_m2": 600.0, "rh_percent": 60.0,
     "soak": "sun", "soak_hours": "saturation", "initial_soc": 0.672, "charge_balance": False,
     "occupants": 1.0, "fresh_air": "auto", "dt_s": 1.0, "tolerance": 1e-5, "fmus": "<hash>"}

and, from the sweep (:mod:`hevcool.sweep.shipping`), the paths of the FMUs and the cycle file as
``file.Cabin.fmu``, ``file.ThermalSystem.fmu`` (the thermal system of the vehicle's refrigerant)
and ``file.cycle.csv`` (without them the FMUs are built from the checkout and the cycle is looked
up by name), of the vehicle file as ``file.vehicle.toml`` (without it: the paper's vehicle) and of
the controller file as ``file.controller.toml`` (without it: the vehicle's controller settings).
``fmus`` identifies the build of the FMUs and the content of these files (a hash of them all), so
that a re-run after a rebuild or with another file does not reuse old results. The FMU
instances are kept per worker process and reset for every case.

A run whose FMU fails at the case's tolerance is repeated once at a tenth of it (CVODE failed
now and then at 1e-5 in a cold parked soak, e.g. at -7.6 °C, and passed at 1e-6); the result says
so (``tolerance_used``).
"""

from __future__ import annotations

from pathlib import Path

import dataclasses

from ..cosim import FMU_NAMES, Climate, CoSimulation, RunError, RunOptions
from ..fmu import FMUError, FMUInstances
from ..scenarios import parse_fresh_air, parse_soak_hours
from ..sweep.shipping import FILE_PREFIX
from ..cases import checked_vehicle

__all__ = ["COMFORT_KEYS", "CONTROLLER_FILE", "CYCLE_FILE", "RESULT_KEYS", "VEHICLE_FILE", "fmu_file", "run_trip"]

#: name of the shipped drive-cycle file
CYCLE_FILE = "cycle.csv"
#: name of the shipped vehicle file
VEHICLE_FILE = "vehicle.toml"
#: name of the shipped controller file
CONTROLLER_FILE = "controller.toml"

#: what a case returns: the run summary's scalar results
RESULT_KEYS = (
    "distance_km", "fuel_l_per_100km", "fuel_l_per_100km_soc_corrected", "initial_soc",
    "delta_soc", "fuel_energy_MJ", "compressor_electric_kWh", "blower_electric_kWh",
    "pump_electric_kWh", "condenser_fan_electric_kWh", "cabin_start_C", "battery_start_C",
    "soak_hours", "cabin_final_C", "battery_max_C", "fresh_air_share_mean",
)
#: ... and the discomfort over the trip (its summary's comfort section), as ``comfort.<key>``
COMFORT_KEYS = ("ppd_minutes", "t_eq_degree_minutes")

_INSTANCES = FMUInstances()      # this worker process's FMU instances (see hevcool.sweep.worker)


def fmu_file(name: str) -> str:
    """The shipped-file name of FMU ``name``."""
    return f"{name}.fmu"


def _fmus(case: dict) -> dict[str, Path] | None:
    keys = {name: FILE_PREFIX + fmu_file(name) for name in FMU_NAMES}
    if all(key in case for key in keys.values()):
        return {name: Path(case[key]) for name, key in keys.items()}
    return None                  # CoSimulation builds them from the checkout


def run_trip(case: dict) -> dict:
    """One trip (see the module docs) -> the scalar results of its run summary."""
    climate = Climate(float(case["ambient_C"]) + 273.15, float(case["solar_W_m2"]),
                      float(case["rh_percent"]) / 100.0)
    initial_soc = case.get("initial_soc")
    options = RunOptions(
        ac=case["ac"] == "on", charge_balance=bool(case.get("charge_balance", False)),
        initial_soc=None if initial_soc is None else float(initial_soc),
        soak=case.get("soak", "sun"), soak_hours=parse_soak_hours("soak_hours", case.get("soak_hours", "saturation")),
        n_passengers=float(case.get("occupants", 1.0)),
        fresh_air=parse_fresh_air("fresh_air", case.get("fresh_air", "auto")),
        dt_s=float(case.get("dt_s", 1.0)), tolerance=float(case.get("tolerance", 1e-6)))
    cycle = case.get(FILE_PREFIX + CYCLE_FILE, case.get("cycle", "WLTC"))
    vehicle = checked_vehicle(case.get(FILE_PREFIX + VEHICLE_FILE), case.get(FILE_PREFIX + CONTROLLER_FILE))
    try:
        summary = CoSimulation(cycle, climate, options, fmus=_fmus(case), vehicle=vehicle,
                               instances=_INSTANCES).run().summary
    except (FMUError, RunError):
        options = dataclasses.replace(options, tolerance=options.tolerance / 10.0)
        summary = CoSimulation(cycle, climate, options, fmus=_fmus(case), vehicle=vehicle,
                               instances=_INSTANCES).run().summary
    return {**{key: summary[key] for key in RESULT_KEYS},
            **{f"comfort.{key}": summary["comfort"][key] for key in COMFORT_KEYS}, "tolerance_used": options.tolerance}
