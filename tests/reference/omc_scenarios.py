"""The standard scenario of each FMU, run for the reference traces of the second compiler.

``make_omc_reference.py`` runs them with the OpenModelica-built FMUs and writes
``omc_<FMU>.csv``; ``tests/test_omc_reference.py`` runs them with the pymoca-built FMUs and
compares. Inputs change only at whole seconds (a run at a 0.1 s and one at a 1 s communication
step see the same inputs) and are held over each step, as the co-simulation master does.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from hevcool.calibration import heat_exchangers as hx
from hevcool.chamber import load_cabin_data
from hevcool.fmu import FMUModel

HERE = Path(__file__).resolve().parent
#: the ThermalSystem's inputs of a hot WLTC co-simulation (make_thermal_wltc_inputs.py)
WLTC_INPUTS = HERE / "thermal_system_wltc_hot_inputs.csv"
KMH = 1 / 3.6

#: how the pymoca-built FMUs are compared with the omc traces (test_omc_reference.py), and measured
#: for that comparison (omc_accuracy.py): relative tolerance and communication step (s)
PYMOCA_TOLERANCE = 1e-10
PYMOCA_STEP_S = 1.0


@dataclasses.dataclass(frozen=True)
class Scenario:
    description: str
    duration_s: int
    outputs: tuple[str, ...]
    inputs: Callable[[int], dict[str, float]]  # at whole seconds
    parameters: dict[str, float]
    record_s: int = 1


#: Model values that the calibrations have moved since the omc traces were made (the Modelica
#: defaults of their sources, e8bf831/8f065e4): each scenario sets them as parameters, so that both
#: compilers' FMUs run the model the traces were made of, whatever the present defaults are.
TRACE_CABIN = {"k_sol_glass": 0.2636, "k_sol_wall": 0.2047, "k_sol_int": 0.748, "f_int_up": 0.3518,
               "C_int": 227900.0}
TRACE_CHILLER = {"A_chil": 0.0686731, "k_ref_chil": 3.6756}
TRACE_COMPRESSOR = {"eta_vol_0": 0.95, "c_vol": 0.05, "eta_is_max": 0.7, "pi_opt": 3.0, "a_pi": 0.25,
                    "n_opt": 418.9, "a_n": 0.15}


def _cabin() -> Scenario:
    pull_down = load_cabin_data()["scenarios"]["pull_down"]
    names = ("T_amb", "phi_amb", "SI", "v_veh", "m_flow_vent", "T_vent", "W_vent", "Q_flow_batt",
             "f_fresh", "n_pas")
    u = {n: float(pull_down[n]) for n in names}
    hot = {"T_air_start": 333.15, "W_air_start": 0.0336, "T_glass_start": 327.8, "T_wall_start": 334.7,
           "T_int_up_start": 339.0, "T_int_low_start": 330.0}
    return Scenario("cabin pull-down at maximum A/C (cabin.toml [scenarios.pull_down]) from a hot soak",
                    1800, ("T_air", "W_air", "phi_air", "T_int_up", "T_int_low", "T_glass", "T_wall",
                           "T_vent_out", "Q_flow_vent_sen"),
                    lambda t: u, {**TRACE_CABIN, **hot}, record_s=10)


def _battery_inputs(t: int) -> dict[str, float]:
    phase = (t // 300) % 4
    pump = 1.0 if phase in (0, 2) else 0.0
    return {"Q_gen": 1500.0 if (t // 100) % 3 else 200.0,
            "T_amb": 306.15 + 4.0 * math.sin(2 * math.pi * t / 2400.0),
            "T_cabin_int": 301.15 - 3.0 * min(t / 3600.0, 1.0),
            "v_veh": (0.5 + 0.5 * math.sin(2 * math.pi * t / 900.0)) * 120 * KMH,
            "pump_on": pump, "Q_flow_chiller": 1800.0 if pump or phase == 3 else 0.0}


def _battery() -> Scenario:
    return Scenario("battery loop: pump on/off every 300 s, load steps every 100 s, chiller also on "
                    "once with the pump off, speed and ambient varying",
                    1800, ("T_batt", "T_clnt_in", "T_clnt_out", "T_chiller_in", "T_chiller_out", "m_flow",
                           "Q_flow_clnt", "Q_flow_amb", "Q_flow_cabin", "E_batt", "E_clnt"),
                    _battery_inputs,
                    {"T_batt_start": 303.15, "T_supply_start": 295.15, "T_return_start": 300.15,
                     "T_tank_start": 299.15, "T_chiller_start": 293.15})


def _refrigeration_inputs() -> Callable[[int], dict[str, float]]:
    u = hx.transient_inputs()
    return lambda t: {k: float(v(t)) if callable(v) else float(v) for k, v in u.items()}


REFRIGERATION_OUTPUTS = ("T_air_off", "T_clnt_out", "T_cond_air_off", "p_suc", "p_dis", "P_shaft",
                         "Q_evap", "Q_chiller", "Q_cond", "SH_evap", "SH_chiller", "SC", "T_evap",
                         "T_dis", "m_flow_comp", "fill_receiver")


def _refrigeration(medium: str) -> Scenario:
    return Scenario(f"refrigeration circuit ({medium}) in the 43 C chamber: compressor start-up and "
                    "speed steps, chiller branch (TXV2) switched on and off "
                    "(hevcool.calibration.heat_exchangers.transient_inputs)",
                    1800, REFRIGERATION_OUTPUTS, _refrigeration_inputs(), {**TRACE_COMPRESSOR, **TRACE_CHILLER})


def _rating() -> Scenario:
    return Scenario("the three rating rigs (Validation.RatingPoints) from their start values to steady state",
                    900, hx.RATING_OUTPUTS + ("T_air_off_evap", "T_clnt_out"), lambda t: {}, TRACE_CHILLER,
                    record_s=10)


def _thermal_system() -> Scenario:
    trace = pd.read_csv(WLTC_INPUTS, comment="#", index_col="time_s")
    rows = trace.to_dict("index")
    starts = dict(line[2:].split(" = ") for line in WLTC_INPUTS.read_text().splitlines()
                  if line.startswith("# start "))
    return Scenario("thermal system through the inputs of a hot WLTC co-simulation (35 C, 800 W/m2, A/C "
                    "and battery cooling controlled; thermal_system_wltc_hot_inputs.csv)",
                    int(trace.index[-1]),
                    ("T_air_off", "X_air_off", "Q_flow_evap_sens", "Q_flow_evap_lat", "Q_flow_chiller",
                     "Q_flow_cond", "P_comp_shaft", "E_comp_el", "p_suction", "p_discharge", "T_discharge",
                     "superheat_evap", "superheat_chiller", "T_evap", "T_chiller", "T_batt", "T_clnt_in",
                     "T_clnt_out", "m_flow_comp"),
                    lambda t: rows[float(t)],
                    {k.removeprefix("start "): float(v) for k, v in starts.items()})


def scenarios() -> dict[str, Scenario]:
    """FMU name -> its standard scenario."""
    return {"Cabin": _cabin(), "Battery": _battery(), "Refrigeration": _refrigeration("R134a"),
            "Refrigeration_R1234yf": _refrigeration("R1234yf"), "RefrigerationRating": _rating(),
            "ThermalSystem": _thermal_system()}


def run(path, scenario: Scenario, step_s: float, tolerance: float = 1e-6) -> pd.DataFrame:
    """The scenario's outputs every ``record_s`` s, at communication step ``step_s``."""
    per_second = round(1.0 / step_s)
    assert math.isclose(per_second * step_s, 1.0), "the step must divide 1 s"
    names = scenario.outputs
    rows = []
    with FMUModel(path, parameters=scenario.parameters, tolerance=tolerance) as model:
        model.initialize(scenario.inputs(0))
        rows.append(model.get(names))
        for t in range(scenario.duration_s):
            model.set(scenario.inputs(t), allowed=("input",))
            for _ in range(per_second):
                model.step(step_s)
            if (t + 1) % scenario.record_s == 0:
                rows.append(model.get(names))
    times = np.arange(len(rows)) * scenario.record_s
    return pd.DataFrame(np.array(rows), columns=list(names), index=pd.Index(times, name="time_s"))


def load_reference(path) -> pd.DataFrame:
    """An ``omc_<FMU>.csv`` written by make_omc_reference.py, indexed by time (s)."""
    return pd.read_csv(path, comment="#", index_col="time_s")
