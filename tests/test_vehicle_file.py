"""Vehicle files (issue 18): one definition from a file to the FMUs' parameters.

What is checked: the complete resolved vehicle that ``hevcool vehicle show`` prints is a valid
vehicle file that resolves to the same vehicle; every thermal key is a parameter of its FMU with
the unit and the default of the data file it comes from; a partial file overrides the paper's
vehicle key by key; bad files get one-line errors naming the file, the key and the value; the
values reach the FMUs (a bigger compressor moves more refrigerant, more glass soaks the cabin
hotter, a heavier vehicle burns more fuel), and the R1234yf choice runs the R1234yf FMU.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
from pathlib import Path

import fmpy
import pytest

from hevcool.fmu_builder import build_fmu
from hevcool.cases import CaseError, case_arguments, vehicle_case_keys
from hevcool.cosim import Climate, CoSimulation, RunOptions
from hevcool.cycles import load_cycle
from hevcool.vehicle import (REFRIGERANTS, THERMAL_TABLES, VehicleFileError, default_vehicle,
                             load_vehicle_file)

REPO = Path(__file__).resolve().parents[1]
SONATA = REPO / "vehicles" / "hyundai-sonata-hybrid-2021.toml"


def hevcool(*args: str, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "hevcool", *args], capture_output=True, text=True,
                          timeout=600, **kwargs)


def write(tmp_path: Path, text: str, name: str = "vehicle.toml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_show_prints_a_complete_vehicle_file_that_resolves_to_the_same_vehicle(tmp_path):
    shown = hevcool("vehicle", "show")
    assert shown.returncode == 0, shown.stderr
    path = write(tmp_path, shown.stdout)
    again = load_vehicle_file(path)
    default = default_vehicle()
    assert again.thermal == default.thermal
    assert again.controller_params == default.controller_params
    for field in ("fuel", "body", "driveline", "shift", "engine", "emachine", "battery", "electrical", "ems",
                  "driver", "soc_correction", "calibration"):
        assert getattr(again.powertrain, field) == getattr(default.powertrain, field), field
    assert again.sha256 == hashlib.sha256(path.read_bytes()).hexdigest()
    # every key with its unit in a comment and its source
    assert "V_air = 4.0  # m3" in shown.stdout
    for table in THERMAL_TABLES:
        assert f"[{table}]" in shown.stdout and f"[{table}.source]" in shown.stdout
    assert load_vehicle_file(path).to_toml() == shown.stdout


def test_check_accepts_the_shipped_vehicles_and_names_the_file():
    for path in (SONATA,):
        done = hevcool("vehicle", "check", str(path))
        assert done.returncode == 0, done.stderr
        assert str(path) in done.stdout and "valid vehicle file" in done.stdout


def _fmu_parameters(name: str) -> dict:
    md = fmpy.read_model_description(str(build_fmu(name)[0]))
    return {v.name: v for v in md.modelVariables if v.causality == "parameter"}


@pytest.mark.parametrize("fmu", sorted(set(REFRIGERANTS.values())))
def test_every_thermal_key_is_a_parameter_of_its_fmu_with_the_data_files_unit_and_default(fmu):
    """The data files are the source of the defaults; the Modelica defaults must agree with them, so
    that a vehicle file and the FMU used on its own describe the same paper vehicle."""
    vehicle = default_vehicle()
    cabin = _fmu_parameters("Cabin")
    thermal = _fmu_parameters(fmu)
    for key, value in vehicle.cabin_parameters.items():
        assert key in cabin, key
        assert float(cabin[key].start) == pytest.approx(value, rel=1e-12), key
    r1234yf = load_vehicle_file(None).with_values({"hvac.refrigerant": "R1234yf"})
    expected = (r1234yf if fmu.endswith("R1234yf") else vehicle).thermal_parameters
    for key, value in expected.items():
        assert key in thermal, key
        assert float(thermal[key].start) == pytest.approx(value, rel=1e-12), key


def test_a_partial_file_overrides_key_by_key_with_its_sources(tmp_path):
    path = write(tmp_path, '[vehicle]\ntest_mass_kg = 2700.0\n[vehicle.source]\ntest_mass_kg = "my scale"\n'
                           '[cabin]\nUA_duct = 7.5\n[controller]\ncompressor_speed_max = 6000.0\n')
    v = load_vehicle_file(path)
    d = default_vehicle()
    assert v.powertrain.body.test_mass_kg == 2700.0
    assert v.powertrain.body.drag_area_m2 == d.powertrain.body.drag_area_m2
    assert v.cabin_parameters["UA_duct"] == 7.5
    assert v.cabin_parameters["A_glass"] == d.cabin_parameters["A_glass"]
    assert v.controller_params.compressor_speed_max == pytest.approx(6000.0 * 3.141592653589793 / 30.0)
    assert v.sources["vehicle.test_mass_kg"] == "my scale"
    assert v.sources["cabin.UA_duct"] == f"set in {path} (no source given)"
    assert v.sources["cabin.A_glass"] == d.sources["cabin.A_glass"]


def test_the_refrigerant_choice_brings_its_own_charge_unless_the_file_gives_one(tmp_path):
    yf = load_vehicle_file(write(tmp_path, '[hvac]\nrefrigerant = "R1234yf"\n'))
    assert yf.thermal_fmu == "ThermalSystem_R1234yf"
    assert yf.thermal_parameters["refrigeration.m_charge_start"] == 0.77
    own = load_vehicle_file(write(tmp_path, '[hvac]\nrefrigerant = "R1234yf"\nm_charge_start = 0.6\n', "b.toml"))
    assert own.thermal_parameters["refrigeration.m_charge_start"] == 0.6
    assert default_vehicle().thermal_parameters["refrigeration.m_charge_start"] == 0.85


def test_the_battery_models_cell_count_follows_the_pack(tmp_path):
    v = load_vehicle_file(write(tmp_path, "[battery]\ncells_in_series = 80\ncells_in_parallel = 2\n"))
    assert v.thermal_parameters["cooling.n_cells"] == 160.0
    assert default_vehicle().thermal_parameters["cooling.n_cells"] == 72.0


@pytest.mark.parametrize("text, words", [
    ("[foo]\na = 1\n", ["unknown table", "'foo'"]),
    ("[cabin]\nV_ar = 3.0\n", ["[cabin]", "'V_ar'", "did you mean 'V_air'"]),
    ("[cabin]\ncp_air = 1000.0\n", ["[cabin]", "'cp_air'", "not a vehicle property"]),
    ("[cabin]\nV_air = \"4\"\n", ["[cabin] V_air = '4'", "must be a number (m3)"]),
    ("[cabin]\nV_air = -1.0\n", ["[cabin] V_air = -1.0", "> 0 m3"]),
    ("[cabin]\nV_air = 4000.0\n", ["[cabin] V_air = 4000.0", "100 times", "m3"]),
    ("[cabin]\nV_air = nan\n", ["[cabin] V_air = nan", "finite"]),
    ("[cabin]\ntau_glass = 1.5\n", ["[cabin] tau_glass = 1.5", "fraction"]),
    ("[cabin]\nV_air = 4.0\n[cabin.unit]\nV_air = \"l\"\n", ["[cabin.unit] V_air = 'l'", "in m3"]),
    ("[cabin.unit]\nA_glass = \"m2\"\n[cabin]\nV_air = 4.0\n", ["[cabin.unit]", "A_glass", "does not set"]),
    ("[hvac]\nrefrigerant = \"R12\"\n", ["[hvac] refrigerant = 'R12'", "R134a, R1234yf"]),
    ("[battery_thermal]\nm_cell = true\n", ["[battery_thermal] m_cell = True", "number"]),
    ("[controller]\nT_cabin_low = 300.0\n", ["[controller]", "T_cabin_low < T_cabin_high"]),
    ("[controller]\nT_cabin_set = 5000.0\n", ["[controller] T_cabin_set = 5000.0", "K"]),
    ("[controller]\nair_source_mode = 3\n", ["[controller] air_source_mode = 3", "string"]),
    ("[vehicle]\ntest_mass_kg = -4\n", ["[vehicle] test_mass_kg = -4", ">= 500"]),
    ("[vehicle]\ntest_mass_lb = 4000\n", ["[vehicle]", "test_mass_lb"]),
    ("[cabin]\nV_air = [\n", ["not a valid TOML file"]),
])
def test_a_bad_vehicle_file_gets_one_line_naming_file_key_and_value(tmp_path, text, words):
    path = write(tmp_path, text)
    with pytest.raises(VehicleFileError) as info:
        load_vehicle_file(path)
    message = str(info.value)
    assert "\n" not in message and str(path) in message
    for word in words:
        assert word in message, (word, message)


def test_the_cli_refuses_a_bad_vehicle_file_before_it_runs(tmp_path):
    path = write(tmp_path, "[cabin]\nV_air = -1.0\n")
    out = tmp_path / "out"
    for command in (["run", "--cycle", "NEDC"], ["compare"], ["pulldown"], ["cabin"], ["vehicle", "show"]):
        done = hevcool(*command, "--vehicle", str(path), *(["--out", str(out)] if command[0] != "vehicle" else []))
        assert done.returncode == 1, (command, done.stderr)
        assert done.stderr.count("\n") == 1 and "V_air = -1.0" in done.stderr and "Traceback" not in done.stderr
        assert not out.exists()
    done = hevcool("vehicle", "check", str(tmp_path / "missing.toml"))
    assert done.returncode == 1 and "vehicle file not found" in done.stderr
    for command in (["sweep", "--executor", "serial"], ["annual"], ["sensitivity"]):
        done = hevcool(*command, "--vehicle", str(path), "--out", str(out))
        assert done.returncode != 0 and "V_air = -1.0" in done.stderr and "Traceback" not in done.stderr, command


def _short_cycle(tmp_path: Path) -> Path:
    cycle = load_cycle("NEDC")
    path = tmp_path / "nedc_part.csv"
    rows = [f"{t:g},{3.6 * v:.3f}" for t, v in zip(cycle.time_s, cycle.speed_mps) if 780.0 <= t <= 1180.0]
    path.write_text("time_s,speed_kmh\n" + "\n".join(f"{float(r.split(',')[0]) - 780:g},{r.split(',')[1]}"
                                                     for r in rows) + "\n")
    return path


def test_show_edit_run_end_to_end_and_a_heavier_vehicle_costs_more_fuel(tmp_path):
    shown = hevcool("vehicle", "show").stdout
    light, heavy = write(tmp_path, shown, "light.toml"), write(
        tmp_path, shown.replace("test_mass_kg = 2530.0", "test_mass_kg = 3000.0"), "heavy.toml")
    assert shown.count("test_mass_kg = 2530.0") == 1
    cycle = _short_cycle(tmp_path)
    fuel = {}
    for path in (light, heavy):
        out = tmp_path / path.stem
        done = hevcool("run", "--cycle", str(cycle), "--scenario", "paper-hot-shade", "--vehicle", str(path),
                       "--out", str(out))
        assert done.returncode == 0, done.stderr
        summary = json.loads((out / "summary.json").read_text())
        assert summary["vehicle_file"] == str(path)
        assert summary["vehicle_sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
        assert summary["refrigerant"] == "R134a"
        fuel[path.stem] = summary["fuel_l_per_100km_soc_corrected"]
    assert fuel["heavy"] > fuel["light"] * 1.03


def _run(vehicle, cycle, **options):
    return CoSimulation(cycle, Climate(308.15, 800.0, 0.4), RunOptions(charge_balance=False, **options),
                        vehicle=vehicle).run()


def test_the_values_reach_the_fmus_and_r1234yf_runs_its_own_circuit(tmp_path):
    cycle = _short_cycle(tmp_path)
    base = default_vehicle()
    runs = {
        "base": _run(base, cycle),
        "big compressor": _run(base.with_values({"hvac.V_d": 4.5e-5}), cycle),
        "R1234yf": _run(base.with_values({"hvac.refrigerant": "R1234yf"}), cycle),
    }
    def flow_per_speed(result):  # kg/rad: the displacement times the suction density and efficiency
        df = result.timeseries
        running = df["control.compressor_speed_rad_s"] > 200.0
        return (df["thermal.m_flow_comp"][running] / df["control.compressor_speed_rad_s"][running]).median()

    # 45/33 cm3 of displacement: more flow per revolution (the suction density moves a little too)
    assert flow_per_speed(runs["big compressor"]) > 1.2 * flow_per_speed(runs["base"])
    assert runs["R1234yf"].summary["refrigerant"] == "R1234yf"
    # the R1234yf circuit: its own charge (0.77 kg) and its own medium (other pressures)
    assert runs["R1234yf"].timeseries["thermal.charge"].iloc[-1] == pytest.approx(0.77, rel=1e-6)
    assert runs["base"].timeseries["thermal.charge"].iloc[-1] == pytest.approx(0.85, rel=1e-6)
    p_yf, p_134a = (runs[n].timeseries["thermal.p_suction"].mean() for n in ("R1234yf", "base"))
    assert abs(p_yf / p_134a - 1.0) > 0.02


def test_cabin_values_reach_the_cabin_fmu_in_a_soak():
    base = default_vehicle()
    options = dict(soak="sun", soak_hours=1.0)
    temps = {}
    for name, vehicle in (("base", base), ("more glass", base.with_values({"cabin.A_glass": 6.0}))):
        sim = CoSimulation("NEDC", Climate(308.15, 800.0, 0.4), RunOptions(**options), vehicle=vehicle)
        from hevcool.fmu import FMUInstances

        with FMUInstances() as instances:
            temps[name] = sim.start_state(instances).cabin["T_air_start"]
    assert temps["more glass"] > temps["base"] + 0.5


def test_a_sweep_case_names_its_vehicle_file_and_refuses_a_changed_one(tmp_path):
    path = write(tmp_path, "[vehicle]\ntest_mass_kg = 2600.0\n")
    keys = vehicle_case_keys(path)
    args = case_arguments({"cycle": "NEDC", **keys, "vehicle.cabin.UA_duct": 3.0})
    assert args.vehicle.powertrain.body.test_mass_kg == 2600.0
    assert args.vehicle.cabin_parameters["UA_duct"] == 3.0
    path.write_text("[vehicle]\ntest_mass_kg = 2650.0\n")
    with pytest.raises(CaseError, match="content changed"):
        case_arguments({"cycle": "NEDC", **keys})


def test_the_vehicle_file_documentation_lists_every_key_as_it_is():
    doc = (REPO / "docs" / "vehicle-file.md").read_text(encoding="utf-8")
    marker = "section is current).\n\n"
    assert marker in doc
    assert doc.split(marker, 1)[1] == default_vehicle().to_markdown(), \
        "docs/vehicle-file.md is out of date: regenerate its last section with `hevcool vehicle show --markdown`"


def test_with_values_records_the_origin_of_every_key():
    v = default_vehicle().with_values({"vehicle.test_mass_kg": 2600.0, "cabin.UA_duct": 3.0}, where="my test")
    assert v.sources["vehicle.test_mass_kg"] == "my test" and v.sources["cabin.UA_duct"] == "my test"
    assert v.sources["vehicle.drag_area_m2"] == default_vehicle().sources["vehicle.drag_area_m2"]


def test_a_file_gives_its_calibration_record_and_ranges_whole():
    """The Sonata's [calibration_ranges] replace the paper's (a front-wheel drive has no transfer
    case range to inherit)."""
    sonata = load_vehicle_file(SONATA).powertrain
    assert "driveline.transfer_case_efficiency" not in sonata.calibration.ranges
    assert "driveline.transfer_case_efficiency" in default_vehicle().powertrain.calibration.ranges
