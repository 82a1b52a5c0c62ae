"""hevcool calibrate: the data reader's one-line errors, and recovery of known parameters from
synthetic measurements (tests/data/calibration, made by make_synthetic.py with known values)."""

import json
import shutil
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

from hevcool.calibration.measured import MeasuredDataError, load_data
from hevcool.calibration.measured.simulate import lag

DATA = Path(__file__).parent / "data" / "calibration"
sys.path.insert(0, str(DATA))
from make_synthetic import TRUTH  # noqa: E402


@pytest.fixture
def folder(tmp_path):
    """A writable copy of the synthetic vehicle data set."""
    out = tmp_path / "data"
    shutil.copytree(DATA / "vehicle", out)
    return out


def _edit(path: Path, row: int, column: str, value: str) -> None:
    """Set data row ``row`` (1 = first after the header) of ``column`` to ``value``."""
    lines = path.read_text().splitlines()
    h = next(i for i, line in enumerate(lines) if not line.startswith("#"))
    header = lines[h].split(",")
    fields = lines[h + row].split(",")
    fields[header.index(column)] = value
    lines[h + row] = ",".join(fields)
    path.write_text("\n".join(lines) + "\n")


def _error(folder) -> str:
    with pytest.raises(MeasuredDataError) as info:
        load_data(folder)
    message = str(info.value)
    assert "\n" not in message
    return message


def test_the_synthetic_data_sets_are_valid():
    data = load_data(DATA / "vehicle")
    assert [t.name for t in data.validation()] == ["drive_nedc.csv"]
    soak = next(t for t in data.traces if t.kind == "hot_soak")
    assert soak.measured["cabin_K"][0] == pytest.approx(313.15, abs=1.5)   # °C -> K
    drive = next(t for t in data.traces if t.name == "drive_wltc.csv")
    assert drive.speed_mps.max() == pytest.approx(76.6 / 3.6, abs=0.1)   # km/h -> m/s
    assert drive.measured["fuel_kg"][-1] < 1.0                             # g -> kg


def test_missing_column(folder):
    path = folder / "pulldown.csv"
    lines = path.read_text().splitlines()
    h = next(i for i, line in enumerate(lines) if not line.startswith("#"))
    cols = lines[h].split(",")
    k = cols.index("rh_percent")
    path.write_text("\n".join(",".join(f for j, f in enumerate(line.split(",")) if j != k) if i >= h else line
                              for i, line in enumerate(lines)) + "\n")
    msg = _error(folder)
    assert "pulldown.csv" in msg and "missing column 'rh_percent'" in msg


def test_non_monotonic_time(folder):
    _edit(folder / "hot_soak.csv", 5, "time_s", "120")
    msg = _error(folder)
    assert "hot_soak.csv: row 5, column time_s" in msg and "increase" in msg


def test_gap(folder):
    path = folder / "hot_soak.csv"
    lines = path.read_text().splitlines()
    path.write_text("\n".join(lines[:12] + lines[20:]) + "\n")   # 8 rows (8 min) missing
    msg = _error(folder)
    assert "hot_soak.csv: row 11, column time_s: gap of 540 s after 540 s" in msg


def test_nan(folder):
    _edit(folder / "drive_wltc.csv", 7, "battery_C", "nan")
    msg = _error(folder)
    assert "drive_wltc.csv: row 7, column battery_C" in msg and "NaN" in msg


def test_fahrenheit(folder):
    _edit(folder / "drive_nedc.csv", 3, "ambient_C", "86")
    msg = _error(folder)
    assert "drive_nedc.csv: row 3, column ambient_C" in msg and "°F" in msg and "30.0 °C" in msg


@pytest.mark.parametrize("column, value, expected", [
    ("battery_C", "308.15", "308.15 °C is outside -40..65 °C; it looks like kelvin (35.0 °C)"),
    ("soc", "62", "62 is outside 0..1; it looks like percent, give a fraction 0..1"),
    ("solar_W_m2", "-20", "-20 W/m² is outside 0..1500 W/m²"),
])
def test_value_outside_its_range(folder, column, value, expected):
    _edit(folder / "drive_wltc.csv", 4, column, value)
    msg = _error(folder)
    assert f"drive_wltc.csv: row 4, column {column}: {expected}" in msg


def test_speed_in_mps_where_kmh_expected(folder):
    path = folder / "drive_wltc.csv"
    lines = path.read_text().splitlines()
    h = next(i for i, line in enumerate(lines) if not line.startswith("#"))
    k = lines[h].split(",").index("speed_kmh")
    for i in range(h + 1, len(lines)):
        f = lines[i].split(",")
        f[k] = f"{float(f[k]) / 3.6:.4g}"
        lines[i] = ",".join(f)
    path.write_text("\n".join(lines) + "\n")
    msg = _error(folder)
    assert "drive_wltc.csv" in msg and "column speed_kmh" in msg and "looks like m/s" in msg


def test_speed_column_in_mps_is_named(folder):
    path = folder / "drive_wltc.csv"
    path.write_text(path.read_text().replace("speed_kmh", "speed_mps"))
    msg = _error(folder)
    assert "drive_wltc.csv: column 'speed_mps'" in msg and "speed_kmh" in msg


def test_percent_against_fraction(folder):
    _edit(folder / "drive_wltc.csv", 4, "soc", "55")
    msg = _error(folder)
    assert "row 4, column soc" in msg and "percent" in msg
    shutil.copy(DATA / "vehicle" / "drive_wltc.csv", folder / "drive_wltc.csv")
    path = folder / "pulldown.csv"
    lines = path.read_text().splitlines()
    h = next(i for i, line in enumerate(lines) if not line.startswith("#"))
    path.write_text("\n".join(lines[:h + 1] + [line.replace(",40,", ",0.4,") for line in lines[h + 1:]]) + "\n")
    msg = _error(folder)
    assert "pulldown.csv: row 1, column rh_percent" in msg and "fraction" in msg


def test_tests_toml_problems(folder):
    text = (folder / "tests.toml").read_text()
    (folder / "tests.toml").write_text(text.replace("battery_C = 45.0\n", ""))
    assert "missing start state battery_C" in _error(folder)
    (folder / "tests.toml").write_text(text.replace("validation = true", "validation = true\nsoak_h = 1"))
    assert "unknown key(s) soak_h" in _error(folder)
    (folder / "tests.toml").write_text(text)
    (folder / "drive_extra.csv").write_text((folder / "drive_nedc.csv").read_text())
    assert 'no [files."drive_extra.csv"] entry' in _error(folder)


def test_lag_is_a_first_order_sensor():
    t = np.arange(0.0, 200.0, 1.0)
    step = np.where(t > 0, 1.0, 0.0)
    y = lag(t, step, 20.0)
    assert y[20] == pytest.approx(1 - np.exp(-1.0), rel=1e-9)
    assert np.array_equal(lag(t, step, 0.0), step)


def test_cli_bad_data_is_one_line(folder, capsys):
    from hevcool.cli import main

    _edit(folder / "hot_soak.csv", 2, "cabin_C", "")
    assert main(["calibrate", "--data", str(folder), "--out", str(folder.parent / "out"), "--no-penalty"]) == 1
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "hot_soak.csv: row 2, column cabin_C" in err and "Traceback" not in err


@pytest.mark.slow
def test_cabin_recovery_from_synthetic_traces(tmp_path, capsys):
    """The cabin stage, on a 2 h soak and a 25 min pull-down made with known cabin parameters
    (noise and sensor lag), recovers every parameter it reports as identified within its ci95
    (the secant intervals; the solver's linearised ones missed k_sol_glass, docs/calibration.md),
    and writes a vehicle file that calibrate itself accepts as --vehicle. 142 simulations: 6-7 min
    on two workers of the shared two-core machine at a load of 10-13."""
    from hevcool.cli import main
    from hevcool.vehicle import load_vehicle_file

    out = tmp_path / "out"
    assert main(["calibrate", "--data", str(DATA / "cabin"), "--out", str(out), "--no-penalty",
                 "--stages", "cabin"]) == 0
    result = json.loads((out / "calibration.json").read_text())
    params = result["stages"]["cabin"]["parameters"]
    assert result["stages"]["cabin"]["intervals"]["method"] == "secant"
    identified = [k for k, p in params.items() if p["identified"]]
    assert len(identified) >= 3, params
    for key in identified:
        lo, hi = params[key]["ci95"]
        assert lo <= TRUTH[key] <= hi, (key, TRUTH[key], params[key])
    fits = result["stages"]["cabin"]["calibration_files"]
    assert fits["hot_soak.csv"]["cabin_C"]["rmse"] < 0.4      # the sensor noise is 0.3 K
    text = (out / "vehicle.toml").read_text()
    vehicle = tomllib.loads(text)
    assert vehicle["cabin"]["C_int"] == pytest.approx(params["cabin.C_int"]["value"], rel=1e-5)
    assert f"hot_soak.csv sha256 {result['files']['hot_soak.csv']['sha256']}" in text
    assert "calibrated by hevcool calibrate" in vehicle["cabin"]["source"]["k_sol_glass"]
    resolved = load_vehicle_file(out / "vehicle.toml")      # what run --vehicle reads
    assert resolved.cabin_parameters["k_sol_glass"] == vehicle["cabin"]["k_sol_glass"]
    assert (out / "pulldown.png").stat().st_size > 0


def test_cumulative_fuel_that_falls(folder):
    _edit(folder / "drive_wltc.csv", 900, "fuel_g", "0")
    msg = _error(folder)
    assert "drive_wltc.csv: row 900, column fuel_g: 0 g after" in msg and "cumulative" in msg


def test_statistics_of_a_linear_problem():
    """On a linear model y = J x + noise the covariance is s² (JᵀJ)⁻¹; a duplicated column is
    flagged as correlated, residuals twice the stated noise get the fit warning."""
    from hevcool.calibration.measured.fit import Unknown, statistics

    rng = np.random.default_rng(1)
    m = 400
    J = rng.normal(size=(m, 3))
    r = rng.normal(size=m)
    units = [Unknown(f"t.p{i}", 1.0, 0.5, -10.0, 10.0, "1") for i in range(3)]
    st = statistics(units, np.array([2.0, 2.0, 2.0]), J, r, priors=False)
    s2 = r @ r / (m - 3)
    assert st["residual_variance"] == pytest.approx(s2)
    expected = np.sqrt(np.diag(max(s2, 1.0) * np.linalg.inv(J.T @ J))) * 0.5   # the stated noise is a floor
    got = [st["parameters"][u.key]["stderr"] for u in units]
    assert np.allclose(got, expected, rtol=1e-9)
    assert all(st["parameters"][u.key]["identified"] for u in units) and st["fit_warning"] is None
    J2 = J.copy()
    J2[:, 2] = J2[:, 1] + 1e-3 * rng.normal(size=m)
    st2 = statistics(units, np.array([2.0, 2.0, 2.0]), J2, 2.0 * r, priors=True)
    assert not st2["parameters"]["t.p1"]["identified"] and not st2["parameters"]["t.p2"]["identified"]
    assert any("correlated with t.p2" in w for w in st2["parameters"]["t.p1"]["warnings"])
    assert st2["parameters"]["t.p0"]["identified"]
    assert "larger than the stated sensor noise" in st2["fit_warning"]


@pytest.mark.slow
def test_vehicle_calibration_and_the_uncertainty_of_the_penalty(tmp_path):
    """All stages on the synthetic vehicle set (6-9 min on two workers): the fits reach the
    sensor noise, the held-out drive is predicted to its noise, and the hot-WLTC penalty of the
    true parameters lies within 2.5 sigma of the calibrated penalty. (The thermal parameters
    themselves are not all inside their linearised intervals: docs/calibration.md, Limits.)"""
    from hevcool import fmu_builder
    from hevcool.calibration.measured.penalty import penalty
    from hevcool.calibration.measured.simulate import Base
    from hevcool.cli import main

    out = tmp_path / "out"
    assert main(["calibrate", "--data", str(DATA / "vehicle"), "--out", str(out)]) == 0
    result = json.loads((out / "calibration.json").read_text())
    for stage in result["stages"].values():
        assert stage["residual_variance"] < 1.2, stage["residual_variance"]
    val = result["stages"]["powertrain"]["validation_files"]["drive_nedc.csv"]
    assert val["fuel_g"]["rmse"] < 3.0 and val["soc"]["rmse"] < 0.0075     # noise 2 g, 0.005
    p = result["penalty"]
    fmus = {n: str(fmu_builder.build_fmu(n)[0]) for n in ("Cabin", "ThermalSystem")}
    true_penalty = penalty((Base(fmus=tuple(sorted(fmus.items()))), TRUTH))[2]
    assert abs(p["penalty_l_per_100km"] - true_penalty) < 2.5 * p["penalty_stderr_l_per_100km"]


def test_statistics_of_scalar_targets():
    """Two targets and three unknowns: no residual variance (the stated sigmas as given, the normal
    quantile), and the direction the targets leave to the prior is flagged for its parameters."""
    from hevcool.calibration.measured.fit import Unknown, statistics

    units = [Unknown(f"t.p{i}", 0.0, 1.0, -10.0, 10.0, "1") for i in range(3)]
    J = np.array([[10.0, 0.0, 0.0], [0.0, 10.0, 10.0]])
    st = statistics(units, np.array([1.0, 1.0, 1.0]), J, np.array([0.3, -0.2]), priors=True)
    assert st["residual_variance"] is None and st["t_975"] == pytest.approx(1.959964, rel=1e-6)
    expected = np.sqrt(np.diag(np.linalg.inv(J.T @ J + np.eye(3))))
    assert np.allclose([st["parameters"][u.key]["stderr"] for u in units], expected)
    assert st["parameters"]["t.p0"]["identified"]
    for key in ("t.p1", "t.p2"):     # their difference is free: only the prior holds it
        assert any("hardly constrain" in w for w in st["parameters"][key]["warnings"])


def test_secant_jacobian_of_a_linear_map_is_exact_within_bounds():
    from hevcool.calibration.measured.fit import secant_jacobian

    A = np.array([[1.0, 2.0], [3.0, -1.0], [0.5, 0.0]])
    x = np.array([0.2, 0.9])
    J = secant_jacobian(x, np.array([0.5, 0.5]), np.array([-1.0, -1.0]), np.array([1.0, 1.0]),
                        lambda xs: [A @ p for p in xs])     # the second step is clipped at its bound
    assert np.allclose(J, A)


def test_timing_uncertainty_weighs_down_a_jump():
    """A sample on a 4 K step of the simulated reading (10 s sampling) gets the timing term, a
    sample on a flat stretch keeps the sensor noise."""
    from hevcool.calibration.measured.fit import TIMING_SHARE, sample_sigma

    trace = load_data(DATA / "cabin").traces[1]          # pulldown.csv, 10 s steps, vent noise 0.5 K
    t = trace.time_s
    step = np.where(t >= 900.0, 4.0, 0.0) + 283.15
    sigma = sample_sigma(trace, "vent_K", step)
    k = int(np.searchsorted(t, 900.0))
    assert sigma[0] == pytest.approx(0.5) and sigma[-1] == pytest.approx(0.5)
    rate = 4.0 / 20.0     # the central difference spreads the step over the two intervals around it
    assert sigma[k] == pytest.approx(np.hypot(0.5, rate * TIMING_SHARE * 10.0))


PAPER = Path(__file__).parents[1] / "vehicles" / "paper-calibration"


def test_the_paper_targets_are_a_data_folder():
    data = load_data(PAPER)
    (targets,) = data.traces
    assert targets.kind == "chamber" and targets.ambient_K[0] == pytest.approx(316.15)
    assert targets.measured["saturation_K"][0] == pytest.approx(333.15) and targets.noise["saturation_K"] == 0.5
    assert targets.measured["pulldown_time_s"][0] == 4300.0 and targets.noise["pulldown_time_s"] == 50.0
    assert targets.start["pulldown_level_K"] == pytest.approx(297.15)


@pytest.mark.parametrize("edit, expected", [
    (("sigma_s = 50.0", "sigma_s = -5"), "[pulldown] sigma_s = -5 is not a number in"),
    (("sigma_s = 50.0", "sigma = 50.0"), "[pulldown]: unknown key(s) sigma"),
    (("[chamber]", "[chamber]\nwind_kmh = 3"), "[chamber]: unknown key(s) wind_kmh"),
    (("[hot_soak_saturation]", "[soak]"), "unknown table(s) soak"),
    (("time_s = 4300.0", "time_s = \"4300\""), "[pulldown] time_s = '4300' is not a number"),
])
def test_bad_targets_are_one_line(tmp_path, edit, expected):
    folder = tmp_path / "paper"
    shutil.copytree(PAPER, folder)
    path = folder / "targets.toml"
    path.write_text(path.read_text().replace(*edit))
    message = _error(folder)
    assert str(path) in message and expected in message


@pytest.mark.slow
def test_the_paper_calibration_is_a_case_of_calibrate(tmp_path):
    """calibrate on vehicles/paper-calibration (the paper's two Table-2 targets with their stated
    sigmas) meets both targets within two sigmas, finds the shipped cabin values (data/cabin.toml,
    fitted to the same targets by calibration/cabin.py) within its ci95, and warns that two
    targets leave directions of the five unknowns to the priors. About 70 simulations of 5 s CPU
    each: 9-19 min on two workers of the shared two-core machine (load 8-15)."""
    from hevcool.chamber import load_cabin_data
    from hevcool.cli import main

    out = tmp_path / "out"
    assert main(["calibrate", "--data", str(PAPER), "--out", str(out), "--no-penalty"]) == 0
    result = json.loads((out / "calibration.json").read_text())
    stage = result["stages"]["cabin"]
    assert stage["intervals"]["method"] == "linearised" and stage["residual_variance"] is None
    fits = stage["calibration_files"]["targets.toml"]
    assert fits["hot_soak_saturation.cabin_C"]["max_error"] < 2 * 0.5
    assert fits["pulldown.time_s"]["max_error"] < 2 * 50.0
    shipped = load_cabin_data()["parameters"]
    for key, p in stage["parameters"].items():
        lo, hi = p["ci95"]
        assert lo <= shipped[key.split(".", 1)[1]]["value"] <= hi, (key, p)
    assert sum(not p["identified"] for p in stage["parameters"].values()) >= 3
    assert any("hardly constrain" in w for w in result["warnings"])
