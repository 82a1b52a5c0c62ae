"""Measure the accuracy of both compilers' FMUs on the standard scenarios (the numbers in
``tests/test_omc_reference.py`` and ``docs/openmodelica.md``).

``python tests/reference/omc_accuracy.py NAME [NAME ...]`` (from the repository root, with the
venv; ``omc`` is needed only if a circuit's charge drift is to be measured on the omc FMU).

Per output variable it prints the largest error over the scenario of
* pymoca as tested (tolerance 1e-10, 1 s communication step) and
* the committed omc trace (``omc_<NAME>.csv``),
both against pymoca at 1e-10 and a 0.1 s step, and the variable's range. For an FMU with a
refrigerant charge (a circuit's ``m_charge``, ThermalSystem's ``charge``) it also prints how far
each compiler's FMU lets it drift.
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np
from fmpy import read_model_description

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import make_omc_reference  # noqa: E402
import omc_scenarios  # noqa: E402

from hevcool import fmu_builder  # noqa: E402
from hevcool.fmu_builder.omc import omc_available  # noqa: E402

TOLERANCE = omc_scenarios.PYMOCA_TOLERANCE
#: communication step of the converged pymoca solution both are measured against (s)
CONVERGED_STEP_S = 0.1


def errors(name: str, fmu: Path) -> None:
    scenario = omc_scenarios.scenarios()[name]
    converged = omc_scenarios.run(fmu, scenario, CONVERGED_STEP_S, TOLERANCE)
    tested = omc_scenarios.run(fmu, scenario, omc_scenarios.PYMOCA_STEP_S, TOLERANCE)
    omc = omc_scenarios.load_reference(make_omc_reference.reference_path(name))
    print(f"{name}: largest error against pymoca at {TOLERANCE:g}, {CONVERGED_STEP_S:g} s")
    print(f"  {'variable':16s} {'pymoca':>9s} {'omc':>9s} {'range':>9s}  time of omc's largest (s)")
    for var in scenario.outputs:
        e_omc = (omc[var] - converged[var]).abs()
        print(f"  {var:16s} {(tested[var] - converged[var]).abs().max():9.2e} {e_omc.max():9.2e} "
              f"{np.ptp(converged[var].to_numpy()):9.3g}  {e_omc.idxmax()}")


#: the refrigerant charge: of a circuit FMU, of the thermal system
CHARGE_VARIABLES = ("m_charge", "charge")


def charge_drift(name: str, fmu: Path) -> None:
    names = {v.name for v in read_model_description(str(fmu)).modelVariables}
    charge = next((var for var in CHARGE_VARIABLES if var in names), None)
    if charge is None:
        return
    scenario = dataclasses.replace(omc_scenarios.scenarios()[name], outputs=(charge,), record_s=10)
    runs = [("pymoca", fmu, omc_scenarios.PYMOCA_STEP_S, {"tolerance": TOLERANCE})]
    if omc_available():  # run as make_omc_reference.py runs it
        runs.append(("omc", fmu_builder.build_fmu(name, tool="omc")[0], make_omc_reference.STEP_S, {}))
    for label, path, step_s, options in runs:
        m = omc_scenarios.run(path, scenario, step_s, **options)[charge].to_numpy()
        print(f"  charge ({label}): {m[0]:.6f} kg at the start, largest drift {np.abs(m - m[0]).max():.2e} kg")


def main(argv: list[str]) -> int:
    known = omc_scenarios.scenarios()
    unknown = sorted(set(argv) - set(known))
    if not argv or unknown:
        print(f"usage: omc_accuracy.py NAME [NAME ...]; known: {', '.join(known)}", file=sys.stderr)
        return 2
    for name in argv:
        fmu = fmu_builder.build_fmu(name)[0]
        errors(name, fmu)
        charge_drift(name, fmu)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
