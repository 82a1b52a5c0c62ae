"""Write ``omc_<FMU>.csv``: the standard scenarios of ``omc_scenarios.py`` run with OpenModelica's FMUs.

``python tests/reference/make_omc_reference.py [NAME ...]`` (from the repository root, with the
venv and OpenModelica's ``omc`` on PATH; default: every FMU).

The FMUs are built by ``omc`` from the project's Modelica sources (``hevcool.fmu_builder``, tool
``omc``, into ``fmus/omc/``) and run at a 0.1 s communication step: OpenModelica's Co-Simulation
runtime integrates with its own CVODE settings (it ignores the tolerance given to
``fmi2SetupExperiment``) and does not restart CVODE when an input changes (OpenModelica issues
#11662, #11549), so its error shrinks with the step. ``tests/test_omc_reference.py`` compares the
pymoca-built FMUs against these traces.
"""

from __future__ import annotations

import datetime
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))

import omc_scenarios  # noqa: E402

from hevcool import fmu_builder  # noqa: E402
from hevcool.fmu_builder.omc import OMC_FLAGS, omc_version  # noqa: E402

STEP_S = 0.1


def reference_path(name: str) -> Path:
    return HERE / f"omc_{name}.csv"


def _commit() -> str:
    run = subprocess.run(["git", "-C", str(ROOT), "describe", "--always", "--dirty"], capture_output=True, text=True)
    return run.stdout.strip() or "unknown"


def write(name: str, scenario: omc_scenarios.Scenario, out_dir: Path) -> Path:
    t0 = time.perf_counter()
    fmu, _ = fmu_builder.build_fmu(name, out_dir=out_dir, tool="omc")
    t_build = time.perf_counter() - t0
    t0 = time.perf_counter()
    df = omc_scenarios.run(fmu, scenario, STEP_S)
    t_run = time.perf_counter() - t0
    head = [
        f"# reference trace from the second compiler: {name} ({fmu_builder.FMUS[name]}) built by OpenModelica",
        f"# scenario: {scenario.description}; {scenario.duration_s} s",
        f"# omc: {omc_version()}; flags {OMC_FLAGS}; buildModelFMU(version=\"2.0\", fmuType=\"cs\")",
        f"# run: omc_scenarios.run, communication step {STEP_S} s, inputs held over each second, "
        f"output every {scenario.record_s} s; FMU's own CVODE settings",
        f"# made by: python tests/reference/make_omc_reference.py {name} ({datetime.date.today()}, "
        f"sources {_commit()}; {t_run:.0f} s to run)",
        "# units SI (K, kg/kg, Pa, W, J, kg/s, kg)",
    ]
    path = reference_path(name)
    path.write_text("\n".join(head) + "\n" + df.to_csv(float_format="%.10g"))
    print(f"{path.name}: omc build {t_build:.1f} s, run {t_run:.1f} s")
    return path


def main(argv: list[str]) -> int:
    scenarios = omc_scenarios.scenarios()
    names = argv or list(scenarios)
    unknown = sorted(set(names) - set(scenarios))
    if unknown:
        print(f"error: unknown FMU {', '.join(unknown)}; known: {', '.join(scenarios)}", file=sys.stderr)
        return 2
    for name in names:
        write(name, scenarios[name], fmu_builder.default_out_dir("omc"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
