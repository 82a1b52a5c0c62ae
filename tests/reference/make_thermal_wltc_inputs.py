"""Write ``thermal_system_wltc_hot_inputs.csv``: the ThermalSystem FMU's inputs in a hot WLTC run.

``python tests/reference/make_thermal_wltc_inputs.py`` (from the repository root, with the venv).

The inputs are recorded from one co-simulation (``hevcool.cosim.CoSimulation``: WLTC, 35 C,
800 W/m2, 40 % relative humidity, A/C on, one pass without charge balancing, soaked in the shade)
of the default (pymoca-built) FMUs: the compressor speed, valve flags, pump, blower and fan that
the controller commanded, the evaporator air and the battery's Joule heat. They are the boundary
conditions of the ThermalSystem's standard scenario (``omc_scenarios.py``), replayed open loop;
the reference outputs come from the OpenModelica-built FMU, not from this run.
"""

from __future__ import annotations

import datetime
import sys

import numpy as np

from hevcool.cosim import Climate, CoSimulation, RunOptions
from hevcool.fmu import FMUInstances

from omc_scenarios import WLTC_INPUTS

CLIMATE = Climate(308.15, 800.0, 0.4)
OPTIONS = RunOptions(ac=True, charge_balance=False)
NAMES = ("n_comp", "txv1_open", "txv2_open", "m_flow_blower", "T_evap_in", "X_evap_in", "v_veh", "T_amb",
         "Q_gen", "T_cabin_int", "pump_on", "fan_speed")


def thermal_inputs(sim: CoSimulation) -> tuple[dict[str, float], np.ndarray]:
    """The ThermalSystem's parameters and its inputs at every step of one run of ``sim``, from the
    run's time series: the controller's commands and evaporator air of the step, and what the
    master passes on from the step before (vehicle speed, Joule heat, cabin interior)."""
    with FMUInstances() as instances:
        start = sim.start_state(instances)
        parameters = sim.thermal_parameters(start.battery_K, sim.climate.ambient_K)
        df = sim.run(start=start).timeseries
    before = {"v_veh": np.concatenate([[sim.cycle.speed_mps[0]], df["vehicle_speed_mps"].to_numpy()[:-1]]),
              "Q_gen": np.concatenate([[0.0], df["battery_joule_heat_W"].to_numpy()[:-1]]),
              "T_cabin_int": np.concatenate([[start.cabin["T_int_low_start"]], df["cabin.T_int_low"].to_numpy()[:-1]])}
    step = {"n_comp": "control.compressor_speed_rad_s", "txv1_open": "control.txv1_open",
            "txv2_open": "control.txv2_open", "m_flow_blower": "control.blower_mass_flow_kg_s",
            "T_evap_in": "control.T_evap_in_K", "X_evap_in": "control.X_evap_in", "pump_on": "control.pump_on",
            "fan_speed": "control.fan_speed"}
    columns = {**{name: df[col].to_numpy() for name, col in step.items()}, **before,
               "T_amb": np.full(len(df), sim.climate.ambient_K)}
    return parameters, np.column_stack([columns[name] for name in NAMES])


def main() -> int:
    starts, rows = thermal_inputs(CoSimulation("WLTC", CLIMATE, OPTIONS))
    head = [
        "# ThermalSystem inputs of a hot WLTC co-simulation, held over each 1 s step from the time given",
        f"# made by: python tests/reference/make_thermal_wltc_inputs.py ({datetime.date.today()})",
        f"# run: hevcool.cosim.CoSimulation('WLTC', {CLIMATE}, {OPTIONS})",
        "# units SI (rad/s, kg/s, K, kg/kg, m/s, W; flags 0/1)",
        *(f"# start {k} = {v!r}" for k, v in starts.items() if k.endswith("_start") and "." not in k),
        "time_s," + ",".join(NAMES),
    ]
    body = [f"{t}," + ",".join(f"{x:.10g}" for x in row) for t, row in enumerate(rows)]
    WLTC_INPUTS.write_text("\n".join(head + body) + "\n")
    print(f"wrote {WLTC_INPUTS} ({len(rows)} steps)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
