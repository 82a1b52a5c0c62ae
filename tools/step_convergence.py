"""How the hot WLTC's fuel moves with the communication step (docs/cosimulation.md, "Step").

    .venv/bin/python tools/step_convergence.py [--tolerance 1e-5]

Runs scenario paper-hot on the WLTC, one pass from a fixed initial SoC (so that the charge
balance's tolerance does not blur the comparison), with the A/C and with the A/C off (same climate
and soak), at steps of 1, 0.5, 0.25, 0.125 and 0.0625 s, and prints the fuel of both, the cooling
fuel (their difference) and the compressor energy, each against the finest step.
"""

from __future__ import annotations

import argparse

from hevcool.cosim import Climate, CoSimulation, RunOptions
from hevcool.numerics import RUN_TOLERANCE
from hevcool.scenarios import get_scenario

STEPS_S = (1.0, 0.5, 0.25, 0.125, 0.0625)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tolerance", type=float, default=RUN_TOLERANCE)
    parser.add_argument("--initial-soc", type=float, default=0.633)
    args = parser.parse_args()
    scenario = get_scenario("paper-hot")
    rows = []
    for dt in STEPS_S:
        on, off = (CoSimulation("WLTC", Climate(**scenario.climate_kwargs()),
                                RunOptions(**{**scenario.options_kwargs(), "ac": ac}, dt_s=dt,
                                           tolerance=args.tolerance, charge_balance=False,
                                           initial_soc=args.initial_soc)).run().summary
                   for ac in (True, False))
        fuel_on, fuel_off = on["fuel_l_per_100km_soc_corrected"], off["fuel_l_per_100km_soc_corrected"]
        rows.append((dt, fuel_on, fuel_off, fuel_on - fuel_off, on["compressor_electric_kWh"]))
    fine = rows[-1][1:]
    print(f"{'step s':>7} {'A/C l/100km':>12} {'vs finest':>10} {'A/C off':>9} {'vs finest':>10} "
          f"{'cooling':>8} {'vs finest':>10} {'compr. kWh':>11} {'vs finest':>10}")
    for dt, *values in rows:
        cells = " ".join(f"{v:{w}.4f} {100 * (v / f - 1):+9.2f}%" for v, f, w in zip(values, fine, (12, 9, 8, 11)))
        print(f"{dt:7.4f} {cells}")

if __name__ == "__main__":
    main()
