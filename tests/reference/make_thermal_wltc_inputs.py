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

from omc_scenarios import WLTC_INPUTS

CLIMATE = Climate(308.15, 800.0, 0.4)
OPTIONS = RunOptions(ac=True, charge_balance=False)
NAMES = ("n_comp", "txv1_open", "txv2_open", "m_flow_blower", "T_evap_in", "X_evap_in", "v_veh", "T_amb",
         "Q_gen", "T_cabin_int", "pump_on", "fan_speed")


class _Recording(CoSimulation):
    """Keeps the ThermalSystem's start parameters and the inputs of every step."""

    def _thermal_starts(self, battery_K, walls_K):
        self.starts = super()._thermal_starts(battery_K, walls_K)
        return self.starts

    def _thermal_inputs(self, controller, command, *args):
        u = super()._thermal_inputs(controller, command, *args)
        if command is None:  # initialisation: a new drive starts
            self.inputs = []
        else:
            self.inputs.append([getattr(u, n) for n in NAMES])
        return u


def main() -> int:
    sim = _Recording("WLTC", CLIMATE, OPTIONS)
    sim.run()
    rows = np.array(sim.inputs)
    head = [
        "# ThermalSystem inputs of a hot WLTC co-simulation, held over each 1 s step from the time given",
        f"# made by: python tests/reference/make_thermal_wltc_inputs.py ({datetime.date.today()})",
        f"# run: hevcool.cosim.CoSimulation('WLTC', {CLIMATE}, {OPTIONS})",
        "# units SI (rad/s, kg/s, K, kg/kg, m/s, W; flags 0/1)",
        *(f"# start {k} = {v!r}" for k, v in sim.starts.items()),
        "time_s," + ",".join(NAMES),
    ]
    body = [f"{t}," + ",".join(f"{x:.10g}" for x in row) for t, row in enumerate(rows)]
    WLTC_INPUTS.write_text("\n".join(head + body) + "\n")
    print(f"wrote {WLTC_INPUTS} ({len(rows)} steps)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
