"""The annual method: a year's trips, their cooling penalty interpolated from a grid of runs,
checked against direct runs.

For each trip (:mod:`.trips`) the **cooling penalty** is the SoC-corrected fuel of the trip with
the A/C, after a soak in that hour's sun and ambient, minus the fuel of the same trip with the A/C
off (the *baseline*, same soak). Trips colder than ``GridSpec.ac_min_ambient_C`` cost the baseline
only (the compressor's ambient lock-out: the A/C is not run near freezing; by default the
vehicle's climate control's, ``T_ambient_lockout``, 2 °C: above it the automatic climate control
runs the compressor to dry the air, so mild trips carry that cost too).

1. The grids (:mod:`.grid`), over the observed range of the trips' weather. The **penalty grid**
   spans the warm trips; its axes are the *soak temperature* ``ambient + k x irradiance``, the
   irradiance and the humidity, where ``k`` is how much the sun soak warms the battery per W/m²
   (:func:`soak_rise_K_m2_W`, from one soak): the cooling of cabin and battery sets in where
   their soaked temperatures pass the controller's thresholds, along lines of about constant soak
   temperature, which this axis keeps parallel to the grid's cells (on an ambient axis they cut
   across the cells, and linear interpolation across such an onset overestimated the Greensboro
   penalty by about 5 %). The **baseline grid** (A/C off) spans ambient x irradiance for all trips
   and the penalty nodes' climates (the A/C-off run does not depend on the humidity). One sweep
   (:func:`hevcool.sweep.run_sweep`: serial, local processes or Dask) runs the needed nodes;
   then the penalty grid gets levels halfway where its estimated interpolation error is largest
   (:func:`refine_grid`: where the onsets of cabin and battery cooling bend the penalty) and a
   second sweep runs the new nodes.
2. Each trip's baseline and penalty are interpolated multilinearly; a penalty node's penalty is its
   A/C run minus the baseline interpolated at its climate.
3. The check: ``check_trips`` trips, sampled with a probability proportional to their
   interpolated cooling fuel (ordered by it, the trips at the middles of equal parts of its
   cumulative sum), are run directly with and without A/C. The mean of their relative penalty
   errors estimates the relative error of the year's cooling fuel (the ratio estimator of a sum
   under such sampling; its standard error is given); the check passes when it is within
   ``check_limit`` (3 %), or, where the cooling fuel is tiny (a cool place), when the error is
   within ``check_floor_of_fuel`` (0.03 %, 3 % of a 1 % penalty) of the annual fuel.
4. Comfort (:func:`annual_comfort`): each trip with the A/C gets the discomfort of its run
   (``ppd_minutes``, ``t_eq_degree_minutes`` of the summary's comfort section) interpolated on the
   penalty grid from the A/C nodes' runs; the year's is the sum over those trips, each counted once
   as the fuel counts them, with the check's trips compared with their direct runs.

Charge balance: every run is a single pass from the initial SoC at which the powertrain alone is
charge-balanced over the cycle at that ambient (:func:`balanced_soc`, milliseconds), corrected for
its remaining ΔSoC as GTR 15 does. The A/C-off co-simulation is balanced from that SoC within
0.001; the A/C run ends 0.01-0.04 lower, which the correction handles. Against full charge-balanced
runs (two passes each) this moved the penalty by -0.3 % to +1.2 % at 25-35 °C (measured, see
``docs/annual.md``) and halves the cost.
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
from collections.abc import Callable
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..sweep import case_id, run_sweep
from .case import COMFORT_KEYS, CONTROLLER_FILE, CYCLE_FILE, VEHICLE_FILE, fmu_file
from .grid import Grid, levels
from .trips import TripPattern, trip_table
from .weather import Weather

__all__ = ["CASE_FUNCTION", "AnnualError", "AnnualResult", "GridSpec", "Scenario", "annual_comfort", "balanced_soc",
           "run_annual"]

CASE_FUNCTION = "hevcool.annual.case:run_trip"
#: the A/C-off run does not depend on the humidity; its cases carry this one
BASELINE_RH_PERCENT = 50.0
_FUEL = "fuel_l_per_100km_soc_corrected"
_AXES_ON = ("soak_C", "solar_W_m2", "rh_percent")
_AXES_OFF = ("ambient_C", "solar_W_m2")

Progress = Callable[[str, int, int], None]


class AnnualError(RuntimeError):
    """The annual method cannot go on (e.g. the FMUs or the cycle are missing)."""


@dataclasses.dataclass(frozen=True)
class Scenario:
    """What every run of the year shares: the cycle, the soak (``"sun"``: parked in the hour's
    climate for ``soak_hours`` or until saturation; ``"shade"``: at the ambient temperature),
    occupants, fresh-air share (None: automatic), communication step (s), solver tolerance, the
    vehicle file (None: the paper's vehicle) and the controller file over its controller settings
    (None: the vehicle's own)."""

    cycle: str = "WLTC"
    soak: str = "sun"
    soak_hours: float | None = None
    occupants: float = 1.0
    fresh_air: float | None = None
    dt_s: float = 1.0
    tolerance: float = 1e-4
    vehicle_file: str | None = None
    controller_file: str | None = None

    def __post_init__(self):
        from ..cosim import RunOptions

        self.vehicle()                                   # the files' checks, before anything runs

        if not isinstance(self.cycle, (str, Path)):
            raise TypeError(f"Scenario: cycle = {self.cycle!r} is a {type(self.cycle).__name__}, not a cycle "
                            f"name or CSV path")
        for name in ("soak_hours", "fresh_air"):
            value = getattr(self, name)
            if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float))):
                raise TypeError(f"Scenario: {name} = {value!r} is a {type(value).__name__}, not a number or None")
        # every check a run makes, now rather than in each run of the year
        options = RunOptions(soak=self.soak, soak_hours=self.soak_hours, fresh_air=self.fresh_air,
                             dt_s=self.dt_s, tolerance=self.tolerance, n_passengers=self.occupants,
                             charge_balance=False)
        from ..cosim import _check_cost
        from ..cycles import load_cycle

        _check_cost(load_cycle(self.cycle), options)     # a step that would take days per run


    def vehicle(self):
        """The vehicle of the vehicle file with the controller file over it
        (:func:`hevcool.cases.checked_vehicle`)."""
        from ..cases import checked_vehicle

        return checked_vehicle(self.vehicle_file, self.controller_file)

    def files(self) -> dict[str, str]:
        """The paths and SHA-256s of the vehicle and controller files (None where not given), for
        ``annual.json``."""
        vehicle = self.vehicle()
        return {"vehicle_file": self.vehicle_file, "vehicle_sha256": vehicle.sha256 if self.vehicle_file else None,
                "controller_file": self.controller_file, "controller_sha256": vehicle.controller_sha256}


@dataclasses.dataclass(frozen=True)
class GridSpec:
    """Grid steps (K, W/m², %), the A/C's lowest ambient (°C), and the check: number of directly
    run trips and the accepted error as a share of the annual cooling fuel."""

    ambient_step_K: float = 2.5
    solar_step_W_m2: float = 300.0
    rh_step_percent: float = 45.0
    ac_min_ambient_C: float | None = None
    #: steps of the baseline grid (the A/C-off fuel is smooth in ambient, about linear in the
    #: irradiance, which warms the battery), and its ambient step below the penalty nodes
    baseline_ambient_step_K: float = 5.0
    baseline_solar_step_W_m2: float = 1000.0
    cold_ambient_step_K: float = 10.0
    check_trips: int = 40
    #: refine the penalty grid where the penalty bends (see :func:`refine_grid`) until the
    #: estimated interpolation error is within this share of the annual cooling fuel (or within
    #: ``check_floor_of_fuel`` of the annual fuel, as the check accepts)
    refine: bool = True
    refine_target: float = 0.015
    check_limit: float = 0.03
    #: ... or, where the cooling fuel is tiny, this share of the annual fuel (3 % of a 1 % penalty)
    check_floor_of_fuel: float = 0.0003

    def __post_init__(self):
        for name in ("ambient_step_K", "solar_step_W_m2", "rh_step_percent", "baseline_ambient_step_K",
                     "baseline_solar_step_W_m2", "cold_ambient_step_K", "check_limit", "check_floor_of_fuel",
                     "refine_target"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"{name} {value!r} must be a positive number")
        if self.ac_min_ambient_C is not None and not (
                isinstance(self.ac_min_ambient_C, (int, float)) and not isinstance(self.ac_min_ambient_C, bool)
                and math.isfinite(self.ac_min_ambient_C)):
            raise ValueError(f"ac_min_ambient_C {self.ac_min_ambient_C!r} must be a finite temperature in °C")
        if not isinstance(self.refine, bool):
            raise ValueError(f"refine {self.refine!r} must be True or False")
        if isinstance(self.check_trips, bool) or not isinstance(self.check_trips, int) or self.check_trips < 0:
            raise ValueError(f"check trips {self.check_trips!r} must be a whole number >= 0")

    def ac_min_C(self, vehicle=None) -> float:
        """The lowest ambient of the A/C, °C: ``ac_min_ambient_C``, or if None the lock-out of the
        climate control of ``vehicle`` (a :class:`hevcool.vehicle.Vehicle`; None: the paper's)."""
        if self.ac_min_ambient_C is not None:
            return float(self.ac_min_ambient_C)
        from ..vehicle import default_vehicle

        vehicle = vehicle if vehicle is not None else default_vehicle()
        return round(vehicle.controller_params.T_ambient_lockout - 273.15, 6)


@dataclasses.dataclass
class AnnualResult:
    """``trips``: one row per trip with its weather, baseline, penalty and fuel; ``summary``: what
    ``annual.json`` holds; ``grid`` and ``check``: the sweep tables."""

    trips: pd.DataFrame
    summary: dict
    grid: pd.DataFrame
    check: pd.DataFrame | None

    @property
    def ok(self) -> bool:
        """Complete, and the interpolation check passed or was not run (``passed`` None: no trip
        to check, e.g. ``check_trips`` 0)."""
        return bool(self.summary["complete"]) and self.summary["interpolation_check"].get("passed") is not False


@lru_cache(maxsize=256)
def balanced_soc(cycle: str, ambient_C: float, vehicle_file: str | None = None) -> float:
    """The initial SoC at which the powertrain alone (battery at the ambient temperature, no A/C)
    of the vehicle of ``vehicle_file`` (None: the paper's) ends the cycle where it started, at
    ``ambient_C`` (°C)."""
    from ..powertrain.simulate import run_charge_balanced
    from ..vehicle import load_vehicle_file

    T = ambient_C + 273.15
    df = run_charge_balanced(cycle, load_vehicle_file(vehicle_file).powertrain, battery_temperature_K=T,
                             ambient_temperature_K=T)
    return float(df.attrs["summary"]["initial_soc"])


def _files(scenario: Scenario) -> dict[str, Path]:
    """The FMUs of the vehicle by role (built if out of date), the cycle file and the vehicle
    and controller files, for the workers."""
    from ..fmu_builder import build_fmu
    from ..cycles import CycleError, load_cycle

    cycle = scenario.cycle

    try:
        source = Path(load_cycle(cycle).source)
    except CycleError as exc:
        raise AnnualError(str(exc)) from None
    files = {}
    roles = {"Cabin": "Cabin", "ThermalSystem": scenario.vehicle().thermal_fmu}
    for role, name in roles.items():
        try:
            files[fmu_file(role)] = build_fmu(name)[0]
        except Exception as exc:          # a build error of any kind: name it, stop
            raise AnnualError(f"the {name} FMU could not be built: {exc}") from exc
    files[CYCLE_FILE] = source
    for name, path in ((VEHICLE_FILE, scenario.vehicle_file), (CONTROLLER_FILE, scenario.controller_file)):
        if path is not None:
            files[name] = Path(path)
    return files


def soak_rise_K_m2_W(scenario: Scenario, files: dict[str, Path], warm: pd.DataFrame) -> float:
    """How much the soak warms the battery per W/m² (K m²/W): one soak, in this process, at the
    warm trips' mean ambient and their highest irradiance (0 for a shade soak or no sun)."""
    from ..cosim import FMU_NAMES, Climate, CoSimulation, RunOptions
    from ..fmu import FMUInstances

    if scenario.soak != "sun" or warm.empty or warm["solar_W_m2"].max() <= 0.0:
        return 0.0
    T, S = float(warm["ambient_C"].mean()), float(warm["solar_W_m2"].max())
    options = RunOptions(soak="sun", soak_hours=scenario.soak_hours, tolerance=1e-6)
    simulation = CoSimulation(files[CYCLE_FILE], Climate(T + 273.15, S, 0.5), options,
                              fmus={name: files[fmu_file(name)] for name in FMU_NAMES},
                              vehicle=scenario.vehicle())
    with FMUInstances() as instances:
        start = simulation.start_state(instances)
    return max(0.0, (start.battery_K - 273.15 - T) / S)


def _files_id(files: dict[str, Path]) -> str:
    digest = hashlib.sha256()
    for name in sorted(files):
        digest.update(name.encode())
        digest.update(files[name].read_bytes())
    return digest.hexdigest()[:16]


def _case(scenario: Scenario, files_id: str, ac: str, ambient_C: float, solar_W_m2: float,
          rh_percent: float) -> dict[str, Any]:
    return {"cycle": scenario.cycle, "ac": ac, "ambient_C": float(ambient_C),
            "solar_W_m2": float(solar_W_m2), "rh_percent": float(rh_percent),
            "soak": scenario.soak, "occupants": scenario.occupants,
            "soak_hours": "saturation" if scenario.soak_hours is None else scenario.soak_hours,
            "fresh_air": "auto" if scenario.fresh_air is None else scenario.fresh_air,
            "dt_s": scenario.dt_s, "tolerance": scenario.tolerance, "charge_balance": False,
            "initial_soc": balanced_soc(scenario.cycle, round(float(ambient_C), 6), scenario.vehicle_file),
            "fmus": files_id}


def penalty_points(trips: pd.DataFrame, soak_rise_K_m2_W: float) -> np.ndarray:
    """The trips' coordinates on the penalty grid: (soak temperature °C, irradiance, humidity)."""
    soak = trips["ambient_C"].to_numpy() + soak_rise_K_m2_W * trips["solar_W_m2"].to_numpy()
    return np.column_stack([soak, trips["solar_W_m2"].to_numpy(), trips["rh_percent"].to_numpy()])


def node_climate(on: Grid, node: tuple[int, ...], soak_rise_K_m2_W: float) -> dict[str, float]:
    """Ambient (°C), irradiance and humidity of a penalty-grid node."""
    v = on.node_values(node)
    return {"ambient_C": v["soak_C"] - soak_rise_K_m2_W * v["solar_W_m2"], "solar_W_m2": v["solar_W_m2"],
            "rh_percent": v["rh_percent"]}


def build_grids(trips: pd.DataFrame, spec: GridSpec, soak_rise_K_m2_W: float) -> tuple[Grid | None, Grid]:
    """The penalty grid (None when no trip is warm enough for the A/C) and the baseline grid,
    which covers the trips and the climates of the penalty nodes."""
    warm = trips[trips["ambient_C"] >= spec.ac_min_C()]
    steps = (spec.ambient_step_K, spec.solar_step_W_m2, spec.rh_step_percent)
    lo, hi = trips[list(_AXES_OFF)].min().to_numpy(), trips[list(_AXES_OFF)].max().to_numpy()
    if warm.empty:
        return None, Grid(_AXES_OFF, (levels(lo[0], hi[0], spec.baseline_ambient_step_K),
                                      levels(lo[1], hi[1], spec.baseline_solar_step_W_m2)))
    points = penalty_points(warm, soak_rise_K_m2_W)
    on = Grid(_AXES_ON, tuple(levels(points[:, d].min(), points[:, d].max(), steps[d]) for d in range(3)))
    corners = [node_climate(on, node, soak_rise_K_m2_W) for node in on.nodes_for(points)]
    split = min(c["ambient_C"] for c in corners)          # the penalty nodes' lowest ambient
    hi = np.maximum(hi, [max(c[a] for c in corners) for a in _AXES_OFF])
    ambient = levels(split, hi[0], spec.baseline_ambient_step_K)
    if lo[0] < split:                                     # below the penalty nodes: coarser
        ambient = np.concatenate([levels(lo[0], split, spec.cold_ambient_step_K)[:-1], ambient])
    solar = levels(min(lo[1], min(c["solar_W_m2"] for c in corners)), hi[1], spec.baseline_solar_step_W_m2)
    return on, Grid(_AXES_OFF, (ambient, solar))


def _grid_cases(trips, spec, scenario, files_id, soak_rise):
    """The cases of the grid sweep and, for each, which grid and node it is."""
    on, off = build_grids(trips, spec, soak_rise)
    return (on, off, *_cases_for(on, off, trips, spec, scenario, files_id, soak_rise))


def _node_penalties(on: Grid, off: Grid, off_values: dict, on_values: dict, soak_rise_K_m2_W: float) -> dict:
    """A penalty node's penalty: its A/C run minus the baseline interpolated at its climate."""
    nodes = list(on_values)
    climates = np.array([[c["ambient_C"], c["solar_W_m2"]] for c in
                         (node_climate(on, n, soak_rise_K_m2_W) for n in nodes)]).reshape(-1, 2)
    base = off.interpolate(off_values, climates)
    return {n: on_values[n] - b for n, b in zip(nodes, base) if np.isfinite(b)}


def interpolation_error(on: Grid, node_penalty: dict, points: np.ndarray, km: np.ndarray) -> list[tuple]:
    """The estimated error of interpolating the penalty linearly, in l, per axis interval:
    ``(litres, axis, interval, runs)`` (``runs``: the nodes a level halfway would add), the most
    litres per run first. Along each axis, the penalty's second derivative
    at a node is its second divided difference with the neighbours on that axis; a point at
    ``t`` (0..1) in an interval of length ``h`` is off by about ``f'' h² t (1 - t) / 2`` (exact for
    a quadratic), with ``f''`` the largest at the nodes of its cell's edges along the axis (an
    onset of cooling inside a cell shows at both ends). Nodes without both neighbours add nothing."""
    index, frac = on.cells(points)
    out = []
    for d, a in enumerate(on.axes):
        if len(a) < 3:
            continue
        curvature = {}
        for node, f in node_penalty.items():
            i = node[d]
            if 0 < i < len(a) - 1:
                lo, hi = (node[:d] + (i + s,) + node[d + 1:] for s in (-1, 1))
                if lo in node_penalty and hi in node_penalty:
                    h1, h2 = a[i] - a[i - 1], a[i + 1] - a[i]
                    curvature[node] = abs(2.0 * ((node_penalty[hi] - f) / h2 - (f - node_penalty[lo]) / h1) / (h1 + h2))
        if not curvature:
            continue
        others = [c for c in on.corners() if c[d] == 0]
        errors = np.zeros(len(a) - 1)
        for row, t, k in zip(index, frac[:, d], km):
            c = max((curvature.get(tuple(r + o for r, o in zip(row, corner[:d] + (e,) + corner[d + 1:])), 0.0)
                     for corner in others for e in (0, 1)), default=0.0)
            h = a[row[d] + 1] - a[row[d]]
            errors[row[d]] += k / 100.0 * 0.5 * c * h * h * t * (1.0 - t)
        for i, e in enumerate(errors):
            if e > 0.0:           # the cost of a level halfway: the nodes it adds for these points
                slab = {tuple(np.delete(row, d)) for row in index[index[:, d] == i]}
                faces = {tuple(r + o for r, o in zip(row, np.delete(corner, d))) for row in slab for corner in others}
                out.append((float(e), d, i, len(faces)))
    return sorted(out, key=lambda c: c[0] / c[3], reverse=True)


def refine_grid(on: Grid, node_penalty: dict, points: np.ndarray, km: np.ndarray, target_l: float) -> tuple[Grid, dict]:
    """The penalty grid with a level halfway in the intervals where the penalty bends most, the
    largest estimated errors (:func:`interpolation_error`) first, until the estimated error left
    is within ``target_l`` (halving an interval quarters its error), the most litres per run first;
    and a report."""
    errors = interpolation_error(on, node_penalty, points, km)
    before = sum(e for e, _, _, _ in errors)
    left, split = before, {d: [] for d in range(len(on.axes))}
    for e, d, i, _ in errors:
        if left <= target_l:
            break
        if e <= 1e-6 * before:             # round-off of a straight stretch: a level there gains nothing
            continue
        split[d].append(i)
        left -= 0.75 * e
    axes = tuple(np.sort(np.concatenate([a, [(a[i] + a[i + 1]) / 2.0 for i in split[d]]])) for d, a in enumerate(on.axes))
    report = {"estimated_error_before_l": before, "estimated_error_after_l": left, "target_l": target_l,
              "added_levels": {on.names[d]: sorted(float((on.axes[d][i] + on.axes[d][i + 1]) / 2.0) for i in split[d])
                               for d in split}}
    return Grid(on.names, axes), report


def _cases_for(on, off, trips, spec, scenario, files_id, soak_rise):
    """The cases of the grid sweep for given grids and, for each, which grid and node it is."""
    warm = trips[trips["ambient_C"] >= spec.ac_min_C()]
    on_nodes = on.nodes_for(penalty_points(warm, soak_rise)) if on is not None else []
    off_points = [trips[list(_AXES_OFF)].to_numpy()]
    off_points += [np.array([[c["ambient_C"], c["solar_W_m2"]] for c in (node_climate(on, n, soak_rise)
                                                                       for n in on_nodes)])] if on_nodes else []
    cases, where = [], []
    for node in off.nodes_for(np.vstack(off_points)):
        v = off.node_values(node)
        cases.append(_case(scenario, files_id, "off", v["ambient_C"], v["solar_W_m2"], BASELINE_RH_PERCENT))
        where.append(("off", node))
    for node in on_nodes:
        c = node_climate(on, node, soak_rise)
        cases.append(_case(scenario, files_id, "on", c["ambient_C"], c["solar_W_m2"], c["rh_percent"]))
        where.append(("on", node))
    return cases, where


def _sweep(cases, out_dir, files, label, progress, case_function, **run):
    callback = None if progress is None else (lambda done, total, record: progress(label, done, total))
    if progress is not None:
        progress(label, 0, len(cases))
    return run_sweep(cases, out_dir, case_function=case_function, plots=False, files=files,
                     progress=callback, **run).table


def _comfort_of(row) -> dict[str, float]:
    """The comfort indices (:data:`~.case.COMFORT_KEYS`) of a run's row, those it has."""
    return {key: float(row[f"comfort.{key}"]) for key in COMFORT_KEYS
            if f"comfort.{key}" in row and pd.notna(row[f"comfort.{key}"])}


def _node_values(table: pd.DataFrame, where) -> tuple[dict, dict, dict, list[str]]:
    """Fuel (l/100 km) of the successful baseline and A/C nodes, the comfort indices of the A/C
    nodes (``{key: {node: value}}``); the errors of the failed ones."""
    off, on, failed = {}, {}, []
    comfort: dict[str, dict] = {key: {} for key in COMFORT_KEYS}
    for (kind, node), (_, row) in zip(where, table.iterrows()):
        if row["status"] != "ok":
            failed.append(f"{kind} {row['ambient_C']:g} °C, {row['solar_W_m2']:g} W/m², "
                          f"{row['rh_percent']:g} %: {row['error']}")
            continue
        (off if kind == "off" else on)[node] = float(row[_FUEL])
        if kind == "on":
            for key, value in _comfort_of(row).items():
                comfort[key][node] = value
    return off, on, comfort, failed


def interpolate_trips(trips: pd.DataFrame, spec: GridSpec, on: Grid | None, off: Grid, off_values: dict,
                      on_values: dict, soak_rise_K_m2_W: float, on_comfort: dict | None = None) -> pd.DataFrame:
    """The trips with ``baseline_l_per_100km``, ``penalty_l_per_100km`` and their fuels in l. A
    penalty node's penalty is its A/C run minus the baseline interpolated at its climate (the
    baseline is smooth: its interpolation error is below 1e-3 l/100 km). With ``on_comfort``
    (``{key: {node: value}}`` of the A/C nodes' runs) the trips with the A/C get their comfort
    indices interpolated on the penalty grid as ``comfort_<key>`` (NaN for the others)."""
    out = trips.copy()
    out["baseline_l_per_100km"] = off.interpolate(off_values, trips[list(_AXES_OFF)].to_numpy())
    warm = (trips["ambient_C"] >= spec.ac_min_C()).to_numpy()
    penalty = np.zeros(len(trips))
    if on is not None and warm.any():
        node_penalty = _node_penalties(on, off, off_values, on_values, soak_rise_K_m2_W)
        penalty[warm] = on.interpolate(node_penalty, penalty_points(trips[warm], soak_rise_K_m2_W))
    for key, values in (on_comfort or {}).items():
        column = np.full(len(trips), np.nan)
        if on is not None and warm.any() and values:
            column[warm] = on.interpolate(values, penalty_points(trips[warm], soak_rise_K_m2_W))
        out[f"comfort_{key}"] = column
    out["ac"] = np.where(warm, "on", "off (too cold)")
    out["penalty_l_per_100km"] = penalty
    out["fuel_l_per_100km"] = out["baseline_l_per_100km"] + out["penalty_l_per_100km"]
    out["fuel_l"] = out["fuel_l_per_100km"] * out["distance_km"] / 100.0
    out["cooling_fuel_l"] = out["penalty_l_per_100km"] * out["distance_km"] / 100.0
    out["penalty_percent"] = 100.0 * out["penalty_l_per_100km"] / out["baseline_l_per_100km"]
    return out


def check_sample(trips: pd.DataFrame, n: int) -> list[int]:
    """The trips (rows) to run directly for the check: the warm trips with a known cooling fuel,
    ordered by it, sampled with a probability proportional to it: the trips at the middles of
    ``n`` equal parts of the cumulative cooling fuel (a trip with a larger share may be hit
    twice, it is then run once)."""
    warm = trips[(trips["ac"] == "on") & trips["cooling_fuel_l"].notna()]
    if n == 0 or warm.empty:
        return []
    order = warm.sort_values("cooling_fuel_l", kind="stable")
    cumulative = order["cooling_fuel_l"].clip(lower=0.0).cumsum().to_numpy()
    if cumulative[-1] <= 0.0:             # no cooling anywhere: equally spaced trips
        picks = ((np.arange(n) + 0.5) * len(order) / n).astype(int)
    else:
        picks = np.searchsorted(cumulative, (np.arange(n) + 0.5) / n * cumulative[-1], side="left")
    return [int(order.index[k]) for k in picks]


def _check(trips, sample, table, spec, annual_cooling_l, annual_fuel_l, scenario, files_id) -> dict:
    """The interpolation check (see the module docs) from the direct runs in ``table`` (by case id)."""
    rows, failed = [], []
    for row in sample:
        trip = trips.loc[row]
        on, off = (table.loc[case_id(_case(scenario, files_id, ac, trip["ambient_C"], trip["solar_W_m2"],
                                           trip["rh_percent"]))] for ac in ("on", "off"))
        if on["status"] != "ok" or off["status"] != "ok":
            failed.append(f"trip {_when(trip)}: {on['error'] if on['status'] != 'ok' else off['error']}")
            continue
        direct = float(on[_FUEL] - off[_FUEL])
        interpolated = float(trip["penalty_l_per_100km"])
        rows.append({"month": int(trip["month"]), "day": int(trip["day"]), "hour": int(trip["hour"]),
                     "ambient_C": float(trip["ambient_C"]), "solar_W_m2": float(trip["solar_W_m2"]),
                     "rh_percent": float(trip["rh_percent"]),
                     "penalty_direct_l_per_100km": direct, "penalty_interpolated_l_per_100km": interpolated,
                     "penalty_error_percent": 100.0 * (interpolated - direct) / interpolated if interpolated else
                     (0.0 if direct == 0.0 else -math.inf),
                     "baseline_direct_l_per_100km": float(off[_FUEL]),
                     "baseline_interpolated_l_per_100km": float(trip["baseline_l_per_100km"]),
                     **{f"comfort_{key}_direct": value for key, value in _comfort_of(on).items()},
                     **{f"comfort_{key}_interpolated": float(trip[f"comfort_{key}"]) for key in COMFORT_KEYS
                        if f"comfort_{key}" in trip}})
    result: dict[str, Any] = {
        "method": "trips sampled in proportion to their interpolated cooling fuel (the middles of equal "
                  "parts of its cumulative sum) and run directly with and without A/C; the error of the "
                  "annual cooling fuel is estimated as the mean relative penalty error of the sample "
                  "(the ratio estimator of the sum), with its standard error",
        "trips_run": len(rows), "limit_percent": 100.0 * spec.check_limit, "samples": rows}
    if failed:
        result["failed"] = failed
    if not rows:
        if sample:
            result.update({"passed": False, "note": "every check run failed"})
        else:
            result.update({"passed": None, "note": "not checked (check trips 0)" if spec.check_trips == 0 else
                           "not checked (no trip with a known cooling fuel to check)"})
        return result
    errors = np.array([r["penalty_error_percent"] for r in rows])
    mean = float(np.mean(errors))
    result.update({
        "estimated_annual_error_percent": mean,
        "estimated_annual_error_l": mean / 100.0 * annual_cooling_l,
        "standard_error_percent": float(np.std(errors, ddof=1) / np.sqrt(len(errors))) if len(errors) > 1 else math.nan,
        "mean_absolute_error_percent": float(np.mean(np.abs(errors))),
        "max_baseline_error_percent": max(100.0 * abs(r["baseline_interpolated_l_per_100km"] /
                                                      r["baseline_direct_l_per_100km"] - 1.0) for r in rows),
    })
    error_l = abs(result["estimated_annual_error_l"])
    result["estimated_annual_error_percent_of_fuel"] = 100.0 * error_l / annual_fuel_l if annual_fuel_l > 0 else math.nan
    result["floor_percent_of_fuel"] = 100.0 * spec.check_floor_of_fuel
    result["passed"] = bool(not failed and (abs(mean) <= 100.0 * spec.check_limit
                                            or error_l <= spec.check_floor_of_fuel * annual_fuel_l))
    return result


def _when(trip) -> str:
    return f"{int(trip['day'])}.{int(trip['month'])}. {int(trip['hour']):02d}:00"


def _monthly(trips: pd.DataFrame) -> list[dict]:
    out = []
    for month, group in trips.groupby("month"):
        base = (group["baseline_l_per_100km"] * group["distance_km"] / 100.0).sum()
        out.append({"month": int(month), "trips": int(len(group)),
                    "distance_km": float(group["distance_km"].sum()),
                    "fuel_l": float(group["fuel_l"].sum()),
                    "cooling_fuel_l": float(group["cooling_fuel_l"].sum()),
                    "cooling_penalty_percent": float(100.0 * group["cooling_fuel_l"].sum() / base) if base > 0 else 0.0,
                    "trips_with_ac": int((group["ac"] == "on").sum())})
    return out


#: width of the ambient bands (K) of the year's comfort, which tell the trips that need cooling
#: from the mild and cool ones (whose discomfort is mostly cold: hevcool models no heating)
COMFORT_BAND_K = 5.0


def annual_comfort(trips: pd.DataFrame, check: dict) -> dict | None:
    """The year's discomfort (None if the runs gave no comfort indices): for each index
    (:data:`~.case.COMFORT_KEYS`) the sum and the mean over the trips with the A/C, each trip
    counted once, as the fuel sums the trips (each trip is one cycle), and the sums by ambient band
    (:data:`COMFORT_BAND_K`) with the band's cooling fuel; and how far the interpolated indices of
    the check's trips are from their direct runs."""
    warm = trips[trips["ac"] == "on"]
    keys = [key for key in COMFORT_KEYS if f"comfort_{key}" in trips and warm[f"comfort_{key}"].notna().any()]
    if not keys:
        return None
    out: dict[str, Any] = {
        "over": "the trips with the A/C (colder ones have it locked out: cooling does not change their "
                "comfort, and hevcool does not model heating); each trip counted once, as the fuel sums them",
        "trips": int(len(warm)), "trips_missing": int(warm[f"comfort_{keys[0]}"].isna().sum())}
    samples = check.get("samples", [])
    band = np.floor(warm["ambient_C"].to_numpy() / COMFORT_BAND_K) * COMFORT_BAND_K
    for key in keys:
        values = warm[f"comfort_{key}"]
        pairs = [(r[f"comfort_{key}_interpolated"], r[f"comfort_{key}_direct"]) for r in samples
                 if f"comfort_{key}_direct" in r and f"comfort_{key}_interpolated" in r]
        direct = sum(d for _, d in pairs)
        out[key] = {"annual_sum": float(values.sum()), "mean_per_trip": float(values.mean()),
                    "check_trips": len(pairs),
                    "check_error_percent": 100.0 * (sum(i for i, _ in pairs) - direct) / direct
                    if pairs and direct > 0 else None,
                    "by_ambient": [{"ambient_from_C": float(lo), "ambient_to_C": float(lo + COMFORT_BAND_K),
                                    "trips": int(group.notna().sum()), "sum": float(group.sum()),
                                    "cooling_fuel_l": float(warm.loc[group.index, "cooling_fuel_l"].sum())}
                                   for lo, group in values.groupby(band)]}
    return out


def run_annual(weather: Weather, pattern: TripPattern = TripPattern(), scenario: Scenario | None = None,
               spec: GridSpec = GridSpec(), out_dir: str | Path = "out/annual", *, executor: str | None = None,
               scheduler: str | None = None, workers: int | None = None, resume: bool = True,
               progress: Progress | None = None, case_function: str = CASE_FUNCTION) -> AnnualResult:
    """The annual method (module docs) for ``weather``; sweeps go to ``out_dir/grid`` and
    ``out_dir/check`` (a re-run resumes them). ``progress(phase, done, total)`` follows the runs;
    ``case_function`` is the sweep's (one trip, see :mod:`.case`)."""
    for name, value, kind in (("weather", weather, Weather), ("pattern", pattern, TripPattern),
                              ("scenario", scenario, (Scenario, type(None))), ("spec", spec, GridSpec)):
        if not isinstance(value, kind):
            raise TypeError(f"run_annual: {name} = {value!r} is a {type(value).__name__}, not a "
                            f"{kind.__name__ if isinstance(kind, type) else kind[0].__name__}")
    if not isinstance(out_dir, (str, Path)):
        raise TypeError(f"run_annual: out_dir = {out_dir!r} is a {type(out_dir).__name__}, not a folder path")
    scenario = scenario if scenario is not None else Scenario(cycle=pattern.cycle)
    if scenario.cycle != pattern.cycle:
        raise ValueError(f"scenario cycle {scenario.cycle!r} is not the trip cycle {pattern.cycle!r}")
    out_dir = Path(out_dir)
    spec = dataclasses.replace(spec, ac_min_ambient_C=spec.ac_min_C(scenario.vehicle()))
    trips = trip_table(weather, pattern)
    files = _files(scenario)
    files_id = _files_id(files)
    run = {"executor": executor, "scheduler": scheduler, "workers": workers, "resume": resume}

    soak_rise = soak_rise_K_m2_W(scenario, files, trips[trips["ambient_C"] >= spec.ac_min_C()])
    on, off, cases, where = _grid_cases(trips, spec, scenario, files_id, soak_rise)
    grid_table = _sweep(cases, out_dir / "grid", files, "grid", progress, case_function, **run)
    off_values, on_values, on_comfort, failed = _node_values(grid_table, where)
    refinement = None
    warm = trips[trips["ambient_C"] >= spec.ac_min_C()]
    if spec.refine and on is not None and not warm.empty:
        first = interpolate_trips(trips, spec, on, off, off_values, on_values, soak_rise)
        known = first["cooling_fuel_l"].notna() & (first["ac"] == "on")
        # what the check accepts: a share of the cooling fuel or, where that is tiny, of all fuel
        target = max(spec.refine_target * max(float(first.loc[known, "cooling_fuel_l"].sum()), 0.0),
                     spec.check_floor_of_fuel * float(first.loc[first["fuel_l"].notna(), "fuel_l"].sum()))
        on, refinement = refine_grid(on, _node_penalties(on, off, off_values, on_values, soak_rise),
                                     penalty_points(first[known], soak_rise), first.loc[known, "distance_km"].to_numpy(),
                                     target)
        if any(refinement["added_levels"].values()):
            cases, where = _cases_for(on, off, trips, spec, scenario, files_id, soak_rise)
            grid_table = _sweep(cases, out_dir / "grid", files, "refined grid", progress, case_function,
                                **{**run, "resume": True}, rerun_failed=False)
            off_values, on_values, on_comfort, failed = _node_values(grid_table, where)
    trips = interpolate_trips(trips, spec, on, off, off_values, on_values, soak_rise, on_comfort)

    known = trips["fuel_l"].notna()
    annual_cooling = float(trips.loc[known, "cooling_fuel_l"].sum())
    sample = check_sample(trips, spec.check_trips)
    check_table = None
    if sample:
        check_cases = {}                  # trips of the same weather share their runs
        for row in sample:
            t = trips.loc[row]
            for ac in ("on", "off"):
                case = _case(scenario, files_id, ac, t["ambient_C"], t["solar_W_m2"], t["rh_percent"])
                check_cases.setdefault(case_id(case), case)
        check_table = _sweep(list(check_cases.values()), out_dir / "check", files, "check", progress,
                             case_function, **run).set_index("case_id")
    annual_fuel = float(trips.loc[known, "fuel_l"].sum())
    check = _check(trips, sample, check_table, spec, annual_cooling, annual_fuel, scenario, files_id)

    baseline_l = float((trips.loc[known, "baseline_l_per_100km"] * trips.loc[known, "distance_km"] / 100.0).sum())
    summary = {
        "weather_file": str(weather.path),
        "weather_format": weather.format,
        "location": weather.location,
        "complete": bool(known.all()),
        "trips": int(len(trips)),
        "trips_with_ac": int((trips["ac"] == "on").sum()),
        "trips_missing": int((~known).sum()),
        "trip_start_hours": list(pattern.start_hours),
        "trip_cycle": pattern.cycle,
        "trip_distance_km": pattern.trip_km,
        "annual_distance_km": float(trips.loc[known, "distance_km"].sum()),
        "annual_fuel_l": annual_fuel,
        "annual_baseline_fuel_l": baseline_l,
        "annual_cooling_fuel_l": annual_cooling,
        "cooling_penalty_percent": 100.0 * annual_cooling / baseline_l if baseline_l > 0 else 0.0,
        "monthly": _monthly(trips[known]),
        "comfort": annual_comfort(trips, check),
        "interpolation_check": check,
        "missing_data": weather.missing,
        "weather_notes": list(weather.notes),
        "scenario": {**dataclasses.asdict(scenario), **scenario.files(), "charge_balance": "single pass from the powertrain's "
                     "charge-balanced SoC at the ambient, GTR 15 SoC correction"},
        "grid": {**dataclasses.asdict(spec),
                 "penalty_levels": None if on is None else {n: a.tolist() for n, a in zip(on.names, on.axes)},
                 "baseline_levels": {n: a.tolist() for n, a in zip(off.names, off.axes)},
                 "soak_rise_K_per_W_m2": soak_rise, "refinement": refinement,
                 "runs": len(cases), "runs_failed": failed},
    }
    return AnnualResult(trips, summary, grid_table, check_table)
