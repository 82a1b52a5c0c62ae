"""``--controller FILE`` on sweep, sensitivity and annual (issue 21): the controller file travels to
the workers as the vehicle file does (sweep and sensitivity: its path and SHA-256 as case keys;
annual: shipped with the FMUs), a bad file is a one-line error before anything runs, and the
outputs record the file and its hash."""

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from hevcool.annual import GridSpec, Scenario, default_weather_file, read_weather, run_annual
from hevcool.annual.case import CONTROLLER_FILE, run_trip
from hevcool.annual.report import write_outputs
from hevcool.cases import CaseError, case_arguments, vehicle_case_keys
from hevcool.cosim import Climate, CoSimulation, RunOptions
from hevcool.scenarios import get_scenario
from hevcool.sweep.shipping import FILE_PREFIX
from hevcool.vehicle import VehicleFileError, apply_controller_file, default_vehicle

from test_comfort import nedc_cut

REPO = Path(__file__).resolve().parents[1]
ECO = REPO / "strategies" / "eco-compressor.toml"
NO_FMUS = {"HEVCOOL_FMU_DIR": "/proc/no-such-folder/fmus"}


def hevcool(*args):
    return subprocess.run([sys.executable, "-m", "hevcool", *map(str, args)], capture_output=True, text=True,
                          env={**os.environ, **NO_FMUS}, timeout=300)


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.fixture()
def bad_controller(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[controller]\nT_cabin_sett = 296.0\n")
    return path


# -- the case keys ---------------------------------------------------------------------------------------

def test_a_case_runs_the_controller_file_it_names_and_refuses_a_changed_one(tmp_path):
    path = tmp_path / "eco.toml"
    path.write_bytes(ECO.read_bytes())
    keys = vehicle_case_keys(None, path)
    assert keys == {"controller_file": str(path.resolve()), "controller_sha256": sha256(ECO)}
    args = case_arguments({"cycle": "NEDC", **keys})
    assert args.controller_params == apply_controller_file(default_vehicle(), ECO).controller_params
    assert args.controller_params.compressor_speed_max != default_vehicle().controller_params.compressor_speed_max
    assert args.vehicle.controller_sha256 == sha256(ECO)
    path.write_text(path.read_text().replace("6000.0", "6500.0"))
    with pytest.raises(CaseError, match=r"controller_file .*eco.toml: its content changed since the case was made"):
        case_arguments({"cycle": "NEDC", **keys})


def test_the_files_errors_name_their_option(bad_controller):
    with pytest.raises(VehicleFileError, match=r"^--controller: .*bad.toml: \[controller\] unknown key 'T_cabin_sett'"):
        vehicle_case_keys(None, bad_controller)
    with pytest.raises(VehicleFileError, match=r"^--vehicle: vehicle file not found"):
        vehicle_case_keys("/no/such/vehicle.toml", ECO)


# -- one-line errors before anything runs ------------------------------------------------------------------

def test_sweep_refuses_a_bad_controller_file_before_any_case(tmp_path, bad_controller):
    run = hevcool("sweep", "--cycle", "NEDC", "--controller", bad_controller, "--out", tmp_path / "s")
    assert run.returncode == 2 and "Traceback" not in run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("hevcool sweep: error: --controller: ")
    assert "unknown key 'T_cabin_sett'" in lines[0] and not (tmp_path / "s").exists()


def test_sensitivity_refuses_a_missing_controller_file_before_any_run(tmp_path):
    run = hevcool("sensitivity", "--controller", tmp_path / "none.toml", "--out", tmp_path / "o")
    assert run.returncode == 1 and "Traceback" not in run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("hevcool: error: --controller: controller file not found")
    assert not (tmp_path / "o" / "runs").exists()


def test_annual_refuses_a_bad_controller_file_before_any_run(tmp_path, bad_controller):
    run = hevcool("annual", "--controller", bad_controller, "--out", tmp_path / "a")
    assert run.returncode == 2 and "Traceback" not in run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("hevcool annual: error: --controller: ")
    assert "did you mean 'T_cabin_set'" in lines[0] and not (tmp_path / "a" / "grid").exists()


# -- the file reaches the workers and the outputs record it --------------------------------------------------

def test_a_sweep_in_worker_processes_runs_the_controller_file(tmp_path, project_fmus):
    from hevcool.sweep import main as sweep_main

    cycle = nedc_cut(tmp_path / "nedc300.csv", 300)
    out = tmp_path / "s"
    assert sweep_main(["--cycle", str(cycle), "--scenario", "paper-hot-shade", "--controller", str(ECO),
                       "--executor", "processes", "--workers", "1", "--no-plots", "--quiet", "--out", str(out)]) == 0
    row = pd.read_csv(out / "sweep.csv").iloc[0]
    assert row["controller_sha256"] == sha256(ECO) and Path(row["controller_file"]) == ECO.resolve()
    s = get_scenario("paper-hot-shade")
    direct = CoSimulation(str(cycle), Climate(**s.climate_kwargs()), RunOptions(**s.options_kwargs()),
                          vehicle=apply_controller_file(default_vehicle(), ECO)).run().summary
    default = CoSimulation(str(cycle), Climate(**s.climate_kwargs()), RunOptions(**s.options_kwargs())).run().summary
    fuel = "fuel_l_per_100km_soc_corrected"
    assert row[fuel] == pytest.approx(direct[fuel], rel=1e-12)
    assert row["compressor_electric_kWh"] < 0.99 * default["compressor_electric_kWh"]   # the 6000 rpm limit


def test_sensitivity_runs_and_records_the_controller_file(tmp_path, project_fmus):
    from hevcool.sensitivity import load_plan, run_sensitivity

    plan = tmp_path / "plan.toml"
    plan.write_text('[parameters.evaporator_set_point]\nlabel = "evaporator set point"\n'
                    'key = "controller.T_evaporator_min"\nvalues = [283.15]\nunit = "K"\nsource = "test"\n')
    controller = tmp_path / "cool-evaporator.toml"
    controller.write_text("[controller]\nT_evaporator_min = 276.15\n")
    cycle = nedc_cut(tmp_path / "nedc120.csv", 120)
    doc = run_sensitivity(str(cycle), "paper-hot-shade", tmp_path / "out", executor="serial",
                          plan=load_plan(plan), controller=controller)
    assert doc["complete"] and doc["controller_sha256"] == sha256(controller)
    assert doc["controller_file"] == str(controller.resolve()) and doc["vehicle_file"] is None
    # the centre of the bar is the controller file's value, not the vehicle's 5 °C
    assert doc["parameters"][0]["baseline_value"] == pytest.approx(276.15)
    assert doc["baseline"]["case"]["controller_sha256"] == sha256(controller)


def test_annual_ships_the_controller_file_and_records_it(tmp_path):
    """With the analytic case function: the year's cases name the controller file's content (a
    resumed year with another file runs again), annual.json records the file and its hash."""
    weather = read_weather(default_weather_file())
    spec = GridSpec(check_trips=2)
    with_file = run_annual(weather, scenario=Scenario(controller_file=str(ECO)), spec=spec, out_dir=tmp_path / "a",
                           executor="serial", case_function="annual_cases:analytic_trip")
    without = run_annual(weather, spec=spec, out_dir=tmp_path / "b", executor="serial",
                         case_function="annual_cases:analytic_trip")
    s = with_file.summary["scenario"]
    assert s["controller_file"] == str(ECO) and s["controller_sha256"] == sha256(ECO)
    assert without.summary["scenario"]["controller_sha256"] is None
    assert set(with_file.grid["fmus"]).isdisjoint(set(without.grid["fmus"]))
    write_outputs(with_file, tmp_path / "a")
    written = json.loads((tmp_path / "a" / "annual.json").read_text())["scenario"]
    assert written["controller_sha256"] == sha256(ECO) and written["controller_file"] == str(ECO)


def test_a_controller_file_s_lock_out_moves_the_year_s_a_c_trips(tmp_path):
    lockout = tmp_path / "lockout.toml"
    lockout.write_text("[controller]\nT_ambient_lockout = 283.15\n")
    assert GridSpec().ac_min_C(Scenario(controller_file=str(lockout)).vehicle()) == pytest.approx(10.0)
    assert GridSpec().ac_min_C(Scenario().vehicle()) == pytest.approx(2.0)


def test_the_annual_trip_runs_the_shipped_controller_file(tmp_path, project_fmus):
    cycle = nedc_cut(tmp_path / "nedc200.csv", 200)
    case = {"cycle": str(cycle), "ac": "on", "ambient_C": 35.0, "solar_W_m2": 800.0, "rh_percent": 40.0,
            "soak": "shade", "charge_balance": False, "initial_soc": 0.6}
    default = run_trip(case)
    eco = run_trip({**case, FILE_PREFIX + CONTROLLER_FILE: str(ECO)})
    assert eco["compressor_electric_kWh"] < 0.99 * default["compressor_electric_kWh"]
    assert eco["comfort.ppd_minutes"] > default["comfort.ppd_minutes"]
