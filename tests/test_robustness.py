"""Robustness of the drive-cycle co-simulation (issue 5, "Robustness" and "Accuracy"):
determinism, numerical accuracy, FMU failures, bad input through the CLI, extreme but valid
conditions."""

import hashlib
import json
import math
import os
import shutil
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from hevcool import cosim, fmu_builder
from hevcool.cosim import Climate, CoSimulation, RunOptions
from hevcool.cycles import DriveCycle, load_cycle
from hevcool.fmu import FMUError, FMUInstances

HOT = Climate(308.15, 800.0, 0.4)


@pytest.fixture(scope="module")
def fmus(project_fmus):
    return {name: project_fmus[name] for name in cosim.FMU_NAMES}


def hevcool(*args, env=None, check_rc=None):
    run = subprocess.run([sys.executable, "-m", "hevcool", *map(str, args)], capture_output=True, text=True,
                         env=None if env is None else {**os.environ, **env})
    if check_rc is not None:
        assert run.returncode == check_rc, run.stderr
    return run


def assert_one_line_error(run, *fragments):
    """Non-zero exit, one ``hevcool: error:`` line on stderr naming ``fragments``, no traceback."""
    assert run.returncode != 0
    assert "Traceback" not in run.stderr, run.stderr
    lines = [line for line in run.stderr.splitlines() if line.strip()]
    errors = [line for line in lines if line.startswith("hevcool: error:")]
    assert len(errors) == 1, run.stderr
    for fragment in fragments:
        assert fragment in errors[0], errors[0]
    return errors[0]


# -- determinism ---------------------------------------------------------------------------------


def test_same_inputs_give_a_bit_identical_summary(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    for out in (a, b):
        hevcool("run", "--cycle", "WLTC", "--ambient", 35, "--solar", 800, "--rh", 40, "--ac", "on",
                "--out", out, check_rc=0)
    sa, sb = (json.loads((out / "summary.json").read_text()) for out in (a, b))
    assert sa.pop("wall_time_s") >= 0 and sb.pop("wall_time_s") >= 0
    assert sa == sb
    # bit-identical text of the file, too, once the wall time is removed
    strip = lambda out: [line for line in (out / "summary.json").read_text().splitlines() if "wall_time_s" not in line]
    assert strip(a) == strip(b)
    assert (a / "timeseries.csv").read_bytes() == (b / "timeseries.csv").read_bytes()


def test_two_runs_in_one_process_are_identical(fmus):
    cycle = load_cycle("WLTC").head(300.0)
    runs = [CoSimulation(cycle, HOT, RunOptions(), fmus=fmus).run() for _ in range(2)]
    for r in runs:
        r.summary.pop("wall_time_s")
    assert runs[0].summary == runs[1].summary
    assert runs[0].timeseries.equals(runs[1].timeseries)


def test_reused_fmu_instances_give_the_same_run(fmus):
    """Runs on FMU instances kept in a pool (fmi2Reset between runs, as a sweep worker does) equal a
    run on freshly loaded FMUs, also after another climate and after an FMU error."""
    cycle = load_cycle("WLTC").head(300.0)
    fresh = CoSimulation(cycle, HOT, RunOptions(), fmus=fmus).run()
    with FMUInstances() as pool:
        CoSimulation(cycle, Climate(318.15, 1200.0, 0.9), RunOptions(), fmus=fmus, instances=pool).run()
        thermal = pool.acquire(fmus["ThermalSystem"])
        thermal.initialize()
        with pytest.raises(FMUError, match="n_comp = -1 is outside its range"):
            thermal.set({"n_comp": -1.0}, allowed=("input",))
        reused = CoSimulation(cycle, HOT, RunOptions(), fmus=fmus, instances=pool).run()
        assert pool.acquire(fmus["ThermalSystem"]) is thermal, "the pool keeps one instance per FMU"
    for r in (fresh, reused):
        r.summary.pop("wall_time_s")
    assert reused.summary == fresh.summary
    assert reused.timeseries.equals(fresh.timeseries)


# -- accuracy ------------------------------------------------------------------------------------


@pytest.mark.slow
def test_wltc_hot_fuel_is_converged_in_step_and_tolerance(fmus):
    """Defaults (dt 1 s, rtol 1e-5) against dt 0.1 s, rtol 1e-8: the SoC-corrected fuel moves by
    less than 0.5 % (measured: 7.7076 against 7.7193 l/100 km, 0.15 %, mostly the step)."""
    default = CoSimulation("WLTC", HOT, RunOptions(ac=True), fmus=fmus).run().summary
    fine = CoSimulation("WLTC", HOT, RunOptions(ac=True, dt_s=0.1, tolerance=1e-8), fmus=fmus).run().summary
    key = "fuel_l_per_100km_soc_corrected"
    change = abs(default[key] / fine[key] - 1.0)
    assert change < 0.005, (default[key], fine[key])
    assert default["compressor_electric_kWh"] == pytest.approx(fine["compressor_electric_kWh"], rel=0.02)
    assert default["cabin_final_C"] == pytest.approx(fine["cabin_final_C"], abs=0.2)


# -- FMU failure ---------------------------------------------------------------------------------


def _with_cabin(fmus, path):
    return {**fmus, "Cabin": path}


def test_missing_fmu_names_the_file(fmus, tmp_path):
    missing = tmp_path / "nowhere" / "Cabin.fmu"
    with pytest.raises(FileNotFoundError, match=r"nowhere/Cabin\.fmu does not exist"):
        CoSimulation(load_cycle("WLTC").head(10.0), HOT, fmus=_with_cabin(fmus, missing)).run()


def test_garbage_fmu_names_the_file(fmus, tmp_path):
    corrupt = tmp_path / "Cabin.fmu"
    corrupt.write_bytes(b"this is not a zip archive\n" * 10)
    with pytest.raises(FMUError, match=r"Cabin\.fmu: the FMU is broken .*not a zip file.*run `make build-fmus`"):
        CoSimulation(load_cycle("WLTC").head(10.0), HOT, fmus=_with_cabin(fmus, corrupt)).run()


def test_truncated_fmu_names_the_file(fmus, tmp_path):
    data = fmus["Cabin"].read_bytes()
    corrupt = tmp_path / "Cabin.fmu"
    corrupt.write_bytes(data[: len(data) // 2])
    with pytest.raises(FMUError, match=r"Cabin\.fmu: the FMU is broken .*run `make build-fmus`"):
        CoSimulation(load_cycle("WLTC").head(10.0), HOT, fmus=_with_cabin(fmus, corrupt)).run()


def test_fmu_without_binary_names_the_file(fmus, tmp_path):
    corrupt = tmp_path / "Cabin.fmu"
    with zipfile.ZipFile(fmus["Cabin"]) as zin, zipfile.ZipFile(corrupt, "w") as zout:
        for name in zin.namelist():
            if not name.startswith("binaries/"):
                zout.writestr(name, zin.read(name))
    with pytest.raises(FMUError, match=r"Cabin\.fmu: the FMU is broken .*shared library.*run `make build-fmus`"):
        CoSimulation(load_cycle("WLTC").head(10.0), HOT, fmus=_with_cabin(fmus, corrupt)).run()


def current_stamp(folder, name):
    """Stamp FMU ``name`` in ``folder`` as built from the current sources into this very file (the
    hashes of the sources and of the file), so ``build_fmu`` keeps it."""
    guid = fmu_builder.source_guid(fmu_builder.FMUS[name], fmu_builder.paths.modelica_library())
    file_hash = hashlib.sha256((folder / f"{name}.fmu").read_bytes()).hexdigest()
    (folder / f"{name}.fmu.sha256").write_text(f"{guid}\n{file_hash}\n")


@pytest.fixture
def fmu_dir(fmus, tmp_path):
    """An ``HEVCOOL_FMU_DIR`` holding copies of the FMUs, stamped as up to date."""
    folder = tmp_path / "fmus"
    folder.mkdir()
    for name, path in fmus.items():
        shutil.copy(path, folder / path.name)
        current_stamp(folder, name)
    return folder


def test_cli_corrupt_fmu_with_a_current_stamp_is_a_one_line_error(fmu_dir, tmp_path):
    """An FMU broken although its stamp matches (the build itself wrote a broken file, so
    ``build_fmu`` does not rebuild it) is a one-line error naming the file; ``--debug`` shows the
    traceback."""
    (fmu_dir / "Cabin.fmu").write_bytes(b"\0" * 100)
    current_stamp(fmu_dir, "Cabin")
    env = {"HEVCOOL_FMU_DIR": str(fmu_dir)}
    args = ("run", "--cycle", "NEDC", "--out", tmp_path / "out")
    assert_one_line_error(hevcool(*args, env=env), "Cabin.fmu", "the FMU is broken", "make build-fmus")
    debug = hevcool("--debug", *args, env=env)
    assert debug.returncode != 0 and "Traceback" in debug.stderr and "FMUError" in debug.stderr


def test_cli_corrupt_fmu_with_a_stale_stamp_is_rebuilt(fmu_dir, tmp_path):
    """A stale stamp makes ``build_fmu`` rebuild the FMU (about 2 s for the cabin), so the run heals."""
    (fmu_dir / "Cabin.fmu").write_bytes(b"\0" * 100)
    (fmu_dir / "Cabin.fmu.sha256").write_text("{stale}\n")
    cycle = tmp_path / "short.csv"
    cycle.write_text("time_s,speed_kmh\n0,0\n20,30\n40,30\n60,0\n")
    hevcool("run", "--cycle", cycle, "--out", tmp_path / "out", env={"HEVCOOL_FMU_DIR": str(fmu_dir)}, check_rc=0)
    assert zipfile.is_zipfile(fmu_dir / "Cabin.fmu")
    assert (fmu_dir / "Cabin.fmu.sha256").read_text().strip() not in ("", "{stale}")
    assert json.loads((tmp_path / "out" / "summary.json").read_text())["complete"] is True


# -- bad input through the CLI -------------------------------------------------------------------

BAD_CYCLES = {
    "truncated": ("time_s,speed_kmh\n0,0\n1,10\n2,", "line 4 (data row 3): speed_kmh = '' is not a number"),
    "short_row": ("time_s,speed_kmh\n0,0\n1\n", "line 3 (data row 2): expected 2 columns"),
    "no_header": ("hello world\n1 2 3\n", "header must contain the columns 'time_s' and 'speed_kmh'"),
    "empty": ("", "no header line found"),
    "one_row": ("time_s,speed_kmh\n0,0\n", "a cycle needs at least 2 data rows"),
    "text_speed": ("time_s,speed_kmh\n0,0\n1,fast\n", "speed_kmh = 'fast' is not a number"),
    "negative": ("time_s,speed_kmh\n0,0\n1,-5\n2,0\n", "speed_kmh = -5 is negative"),
    "nan": ("time_s,speed_kmh\n0,0\n1,nan\n2,0\n", "speed_kmh = 'nan' is not a finite number"),
    "backwards": ("time_s,speed_kmh\n0,0\n2,10\n1,0\n", "time_s = 1 does not increase"),
    "repeated_time": ("time_s,speed_kmh\n0,0\n1,5\n1,5\n", "time_s = 1 does not increase"),
    "unit_error": ("time_s,speed_kmh\n0,0\n1,100\n", "acceleration of 27.8 m/s²"),
}


@pytest.mark.parametrize("case", sorted(BAD_CYCLES))
def test_cli_bad_cycle_file(case, tmp_path):
    text, message = BAD_CYCLES[case]
    path = tmp_path / f"{case}.csv"
    path.write_text(text)
    assert_one_line_error(hevcool("run", "--cycle", path, "--out", tmp_path / "out"), f"{case}.csv", message)


def test_cli_binary_cycle_file(tmp_path):
    path = tmp_path / "binary.csv"
    path.write_bytes(b"\x89PNG\r\n\x1a\n\x00\xff")
    assert_one_line_error(hevcool("run", "--cycle", path, "--out", tmp_path / "out"),
                          "cannot read cycle file", "binary.csv")


def test_cli_missing_cycle(tmp_path):
    assert_one_line_error(hevcool("run", "--cycle", "FTP99", "--out", tmp_path), "unknown cycle 'FTP99'")
    assert_one_line_error(hevcool("run", "--cycle", tmp_path / "gone.csv", "--out", tmp_path),
                          "cycle file not found", "gone.csv")


def test_cli_debug_shows_the_traceback(tmp_path):
    path = tmp_path / "backwards.csv"
    path.write_text(BAD_CYCLES["backwards"][0])
    run = hevcool("--debug", "run", "--cycle", path, "--out", tmp_path / "out")
    assert run.returncode != 0
    assert "Traceback" in run.stderr and "CycleError" in run.stderr and "does not increase" in run.stderr


@pytest.mark.parametrize("args, message", [
    (("--ambient", "-60"), "ambient temperature -60 °C is outside -40..60 °C"),
    (("--ambient", "80"), "ambient temperature 80 °C is outside -40..60 °C"),
    (("--ambient", "nan"), "ambient temperature nan °C is outside"),
    (("--rh", "150"), "relative humidity 150 % is outside 0..100 %"),
    (("--rh", "-5"), "relative humidity -5 % is outside 0..100 %"),
    (("--solar", "-1"), "solar irradiance -1 W/m² is outside 0..1500 W/m²"),
    (("--solar", "5000"), "solar irradiance 5000 W/m² is outside 0..1500 W/m²"),
    (("--dt", "0"), "dt_s = 0.0 must be > 0"),
    (("--dt", "5000"), "longer than the cycle"),
    (("--tolerance", "-1"), "tolerance -1 is not in (0, 1)"),
])
def test_cli_out_of_range_values(args, message, tmp_path):
    assert_one_line_error(hevcool("run", "--cycle", "NEDC", *args, "--out", tmp_path), message)


@pytest.mark.parametrize("args, message", [
    (("run", "--bogus", "1"), "unrecognized arguments: --bogus 1"),
    (("run", "--ac", "maybe"), "argument --ac: invalid choice: 'maybe'"),
    (("run", "--ambient", "hot"), "argument --ambient: invalid float value: 'hot'"),
    (("fly",), "argument COMMAND: invalid choice: 'fly'"),
])
def test_cli_unknown_or_malformed_options(args, message, tmp_path):
    run = hevcool(*args, "--out", tmp_path) if args[0] == "run" else hevcool(*args)
    assert run.returncode == 2  # argparse's usage error
    assert "Traceback" not in run.stderr
    assert run.stderr.strip().splitlines()[-1] == f"hevcool: error: {message}" or message in run.stderr.splitlines()[-1]


# -- extreme but valid conditions ----------------------------------------------------------------


def check_sensible(result, climate):
    """Physical sanity of a completed run."""
    s, df = result.summary, result.timeseries
    assert result.complete and s["complete"] is True
    T_amb = climate.ambient_K - 273.15
    T_cabin = df["cabin.T_air"].to_numpy() - 273.15
    T_batt = df["thermal.T_batt"].to_numpy() - 273.15
    assert np.isfinite(df.select_dtypes("number").to_numpy()).all()
    assert s["fuel_energy_MJ"] > 0 and math.isfinite(s["fuel_energy_MJ"])
    if s["distance_km"] > 0:
        assert 2.0 < s["fuel_l_per_100km"] < 40.0 and 2.0 < s["fuel_l_per_100km_soc_corrected"] < 40.0
    for key in ("compressor_electric_kWh", "blower_electric_kWh", "pump_electric_kWh"):
        assert s[key] >= -1e-9
    assert (df["thermal.P_comp_el"] > -1.0).all()
    assert (df["battery_soc"].between(0.3, 0.8)).all()
    # the heater core blends only to the set point: the cabin stays between the vent air and the sun-heated soak
    assert (T_cabin > min(T_amb, 15.0) - 2.0).all() and (T_cabin < max(T_amb, 45.0) + 25.0).all()
    if T_amb >= 30.0 and s["ac"] == "on":
        assert 15.0 < s["cabin_final_C"] < 45.0, "the A/C cools the cabin"
        assert s["compressor_electric_kWh"] > 0
    # the battery is cooled: never hotter than 45 °C or its soak temperature
    assert T_batt.max() < max(45.0, T_amb + 0.5)
    assert T_batt.min() > min(T_amb, 15.0) - 5.0
    return s


CORNERS = [(10, 0, 0.1), (10, 1200, 0.9), (50, 0, 0.1), (50, 1200, 0.9), (35, 1200, 0.1), (25, 0, 0.9)]


@pytest.mark.parametrize("ambient_C, solar, rh", CORNERS)
def test_climate_corners_on_the_wltc_head(ambient_C, solar, rh, fmus):
    climate = Climate(ambient_C + 273.15, solar, rh)
    result = CoSimulation(load_cycle("WLTC").head(600.0), climate, RunOptions(ac=True), fmus=fmus).run()
    s = check_sensible(result, climate)
    if ambient_C == 10:
        # no cooling at 10 °C: the automatic climate control only dries the air (issue 23)
        # (between drying spells the frost cut-out rests the evaporator at this ambient)
        assert s["dehumidifying_share"] > 0.1 and 0.0 < s["compressor_electric_kWh"] < 0.05, s["compressor_electric_kWh"]
    if ambient_C == 50:
        assert s["cabin_final_C"] < 40.0 and s["battery_max_C"] <= 50.0 + 1e-3
        assert result.timeseries["thermal.T_batt"].iloc[-1] < result.timeseries["thermal.T_batt"].iloc[0]


@pytest.mark.slow
@pytest.mark.parametrize("ambient_C", [15, 25, 35, 45])
def test_full_wltc_across_the_climate_range(ambient_C, fmus):
    """The whole WLTC with cooling at solar 0, 600 and 1200 W/m². Near 25 °C the compressor cycles
    at the edge of the cabin band; one of its restarts once sent the Newton iteration of the
    suction pressure below zero, where the residual is flat (fixed by bounded Newton steps)."""
    for solar in (0.0, 600.0, 1200.0):
        climate = Climate(ambient_C + 273.15, solar, 0.4)
        check_sensible(CoSimulation("WLTC", climate, RunOptions(ac=True), fmus=fmus).run(), climate)


def test_hotter_and_more_humid_costs_more_fuel(fmus):
    head = load_cycle("WLTC").head(600.0)
    fuel = {c: CoSimulation(head, Climate(c[0] + 273.15, c[1], c[2]), RunOptions(), fmus=fmus).run().summary
            ["fuel_l_per_100km_soc_corrected"] for c in [(35, 0, 0.1), (35, 1200, 0.1), (35, 1200, 0.9)]}
    assert fuel[(35, 0, 0.1)] < fuel[(35, 1200, 0.1)] < fuel[(35, 1200, 0.9)]


@pytest.mark.slow
def test_wltc_five_times(fmus):
    """WLTC repeated five times (9000 s, 2.5 h simulated) at 35 °C and 800 W/m² with cooling."""
    w = load_cycle("WLTC")
    times = [w.time_s] + [w.time_s[1:] + k * w.duration_s for k in range(1, 5)]
    speeds = [w.speed_mps] + [w.speed_mps[1:]] * 4
    cycle = DriveCycle("WLTCx5", np.concatenate(times), np.concatenate(speeds))
    assert cycle.duration_s == 9000.0
    result = CoSimulation(cycle, HOT, RunOptions(), fmus=fmus).run()
    s = check_sensible(result, HOT)
    assert s["distance_km"] == pytest.approx(5 * w.distance_m / 1000, rel=1e-3)
    df = result.timeseries
    # the cabin is held at its set point over the last four repeats
    late = df.loc[df["time_s"] > 1800, "cabin.T_air"] - 273.15
    assert late.between(18.0, 27.0).all()
    charge = df["thermal.charge"].to_numpy()
    assert np.max(np.abs(charge / charge[0] - 1.0)) < 1e-3


def aggressive_cycle() -> DriveCycle:
    """A synthetic aggressive cycle in the spirit of US06 (no PyPI package we could find ships the
    published US06 trace): accelerations and decelerations up to 3.7 m/s², top speed 130 km/h,
    motorway stretches, stop-and-go bursts; two laps, 729 s, 17.9 km."""
    legs = [(60, 3.7, 5), (0, 3.7, 5), (100, 3.0, 10), (130, 1.5, 60), (80, 3.0, 20), (130, 2.0, 40), (0, 3.7, 10),
            (50, 3.7, 5), (20, 3.5, 3), (70, 3.5, 5), (0, 3.7, 8), (120, 3.0, 30), (60, 3.7, 5), (125, 2.5, 45),
            (0, 3.5, 15)]  # (target km/h, |acceleration| m/s², hold s)
    t, v = [0.0, 5.0], [0.0, 0.0]
    for _ in range(2):
        for target, accel, hold in legs:
            t.append(t[-1] + abs(target - v[-1]) / 3.6 / accel)
            v.append(target)
            t.append(t[-1] + hold)
            v.append(target)
    return DriveCycle("AGGRESSIVE", np.array(t), np.array(v) / 3.6)


def test_aggressive_cycle(fmus):
    cycle = aggressive_cycle()
    assert np.max(np.abs(cycle.acceleration_mps2)) <= 3.7 + 1e-9 and cycle.max_speed_mps * 3.6 == 130.0
    result = CoSimulation(cycle, HOT, RunOptions(), fmus=fmus).run()
    s = check_sensible(result, HOT)
    assert s["speed_error_rms_kmh"] < 3.0
    # harder driving than the WLTC (7.4 l/100 km in this climate)
    assert s["fuel_l_per_100km_soc_corrected"] > 9.0


def test_long_idle_in_the_sun(fmus, tmp_path):
    """One hour at 0 km/h, 35 °C and 800 W/m², A/C on: the engine keeps the battery charged, the cabin
    is cooled; consumption per distance is undefined (NaN) and not an error."""
    idle = DriveCycle("IDLE", np.array([0.0, 3600.0]), np.zeros(2))
    result = CoSimulation(idle, HOT, RunOptions(), fmus=fmus).run()
    s = check_sensible(result, HOT)
    assert s["distance_km"] == 0.0
    assert math.isnan(s["fuel_l_per_100km"]) and math.isnan(s["fuel_l_per_100km_soc_corrected"])
    assert 0.1 < s["compressor_electric_kWh"] < 2.0
    late = result.timeseries.loc[result.timeseries["time_s"] > 1800, "cabin.T_air"] - 273.15
    assert late.between(18.0, 27.0).all()
    # and through the CLI
    path = tmp_path / "idle.csv"
    path.write_text("time_s,speed_kmh\n0,0\n3600,0\n")
    hevcool("run", "--cycle", path, "--out", tmp_path / "out", check_rc=0)
    assert json.loads((tmp_path / "out" / "summary.json").read_text())["distance_km"] == 0.0
