"""Powertrain: eq. 13 energies, regeneration limits, SoC bounds, EV/hybrid threshold,
calibration, charge-sustaining correction, stepping API and vehicle-file validation.

Engine map, charge balance and energy balance have their own files (test_powertrain_*.py)."""

from __future__ import annotations

import datetime
import math
import time
import tomllib

import numpy as np
import pytest

from hevcool.cycles import DriveCycle, load_cycle
from hevcool.powertrain import (MODES, STEP_FIELDS, Powertrain, StepResult, VehicleFileError,
                                default_vehicle_path, delta_reess_energy_J, get_value,
                                load_vehicle, run_powertrain, soc_corrected_fuel, with_value,
                                with_values)
from hevcool.powertrain.calibrate import at_position, evaluate, main, write_value
from hevcool.powertrain.correction import vehicle_marginal_efficiency


@pytest.fixture(scope="module")
def params():
    return load_vehicle()


@pytest.fixture(scope="module")
def raw_toml():
    """The vehicle file read directly, independent of the loader's unit conversions."""
    return tomllib.loads(default_vehicle_path().read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def wltc_run(params):
    return run_powertrain("WLTC", params)


def trace(segments, name="test"):
    """Cycle from (duration s, end speed km/h) segments with linear ramps, 1 s samples."""
    t, v = [0.0], [0.0]
    for duration, v_end in segments:
        v0 = v[-1]
        for k in range(1, int(duration) + 1):
            t.append(t[-1] + 1.0)
            v.append(v0 + (v_end - v0) * k / duration)
    return DriveCycle(name, np.array(t), np.array(v) / 3.6)


# --------------------------------------------------------------------------------------------
# eq. 13: road-load energy against the analytic integral
# --------------------------------------------------------------------------------------------

@pytest.mark.parametrize("cycle_name", ["WLTC", "NEDC"])
def test_road_load_energy_matches_analytic_integral(raw_toml, params, cycle_name):
    cyc = load_cycle(cycle_name)
    df = run_powertrain(cyc, params)
    s = df.attrs["summary"]

    veh = raw_toml["vehicle"]
    m, g, c_rr = veh["test_mass_kg"], veh["gravity_m_s2"], veh["rolling_resistance_coefficient"]
    rho = 101325.0 / (287.05 * 298.15)           # dry air at the default 25 °C ambient
    k = 0.5 * rho * veh["drag_area_m2"]
    m_eq = m + veh["equivalent_inertia_kg_m2"] / veh["wheel_radius_m"] ** 2
    v0, v1 = cyc.speed_mps[:-1], cyc.speed_mps[1:]
    dt = np.diff(cyc.time_s)
    # exact integrals over a piecewise-linear speed trace
    e_roll = c_rr * m * g * np.sum((v0 + v1) / 2 * dt)
    e_aero = k * np.sum(dt * (v0 + v1) * (v0 ** 2 + v1 ** 2) / 4)        # ∫ k v³ dt
    de_kin = 0.5 * m_eq * (v1 ** 2 - v0 ** 2)
    e_accel = np.sum(np.maximum(de_kin, 0.0))
    # wheel work demanded in each interval (eq. 13 integrated); its positive part is what the
    # engine and e-machine must deliver at the wheels
    w_step = de_kin + c_rr * m * g * (v0 + v1) / 2 * dt * ((v0 + v1) > 0) \
        + k * dt * (v0 + v1) * (v0 ** 2 + v1 ** 2) / 4
    e_traction = np.sum(np.maximum(w_step, 0.0))

    assert s["rolling_resistance_work_J"] == pytest.approx(e_roll, rel=1e-3)
    assert s["aero_drag_work_J"] == pytest.approx(e_aero, rel=1e-3)
    inertia = df["inertia_power_W"].to_numpy() * df["dt_s"].to_numpy()
    assert np.sum(np.maximum(inertia, 0.0)) == pytest.approx(e_accel, rel=1e-3)
    assert s["powertrain_traction_work_J"] == pytest.approx(e_traction, rel=1e-3)
    # wheel energy balance: traction - regeneration - friction brakes = road load (ΔE_kin = 0)
    net = s["powertrain_traction_work_J"] - s["regenerated_wheel_work_J"] \
        - s["friction_brake_work_J"]
    assert net == pytest.approx(e_roll + e_aero, rel=1e-3)
    assert s["distance_m"] == pytest.approx(cyc.distance_m, rel=1e-4)
    assert s["speed_error_max_abs_mps"] < 0.05


def test_speed_trace_error_is_reported_and_recovers(params):
    # 0 -> 130 km/h in 8 s (4.5 m/s²) is beyond 175 kW on ~2.5 t: the driver falls behind
    df = run_powertrain(trace([(5, 0), (8, 130), (90, 130)]), params)
    s = df.attrs["summary"]
    assert s["speed_error_max_abs_mps"] > 3.0
    assert df["speed_error_mps"].to_numpy().max() == pytest.approx(s["speed_error_max_abs_mps"])
    # the PI driver catches up and settles on the trace during the hold
    assert abs(df["speed_error_mps"].iloc[-1]) < 0.05
    # traction-limited steps use about the full system power (engine + e-machine)
    shaft = (df["engine_power_W"] + df["em_mechanical_power_W"]).to_numpy()
    assert shaft.max() > 0.9 * (params.engine.rated_power_W + params.emachine.max_power_W)


# --------------------------------------------------------------------------------------------
# regenerative braking
# --------------------------------------------------------------------------------------------

def test_regeneration_limited_by_emachine(params):
    df = run_powertrain(trace([(5, 0), (40, 120), (20, 120), (11, 0), (5, 0)]), params)
    b = df[df["mode"] == "braking"]
    assert len(b) >= 10
    em = params.emachine
    w = b["em_speed_rad_s"].to_numpy()
    t_lim = np.minimum(em.max_torque_Nm, em.max_power_W / np.maximum(w, 1e-9))
    assert np.all(b["em_torque_Nm"].to_numpy() >= -t_lim - 1e-6)
    assert np.all(b["em_mechanical_power_W"].to_numpy() >= -em.max_power_W - 1e-6)
    # the hard stop (-3 m/s²) needs more than the e-machine can take: the limit binds and the
    # friction brakes take the rest
    active = b["em_torque_Nm"].to_numpy() <= -t_lim * (1 - 1e-6)
    assert active.sum() >= 5
    assert df.attrs["summary"]["friction_brake_work_J"] > 0.5 * \
        df.attrs["summary"]["regenerated_wheel_work_J"]


def test_regeneration_limited_by_cold_battery(params):
    # at -10 °C the cell resistance is ~3x: the charge-voltage limit caps the regen power
    df = run_powertrain(trace([(5, 0), (40, 100), (20, 100), (14, 0), (5, 0)]), params,
                        battery_temperature_K=263.15)
    b = df[df["mode"] == "braking"]
    p_batt, p_lim = b["battery_power_W"].to_numpy(), b["battery_charge_limit_W"].to_numpy()
    assert np.all(p_batt >= -p_lim - 1e-6)
    assert np.any(np.abs(p_batt + p_lim) < 1e-6 * p_lim)                  # limit binds
    assert p_lim.min() < 0.8 * params.emachine.max_power_W
    i_chg = params.battery.cell_current_max_charge_A * params.battery.cells_in_parallel
    assert df["battery_current_A"].min() >= -i_chg - 1e-9
    v_max = params.battery.cell_voltage_max_V * params.battery.cells_in_series
    assert df["battery_voltage_V"].max() <= v_max + 1e-6


def test_gentle_braking_is_fully_regenerative(params):
    # -0.5 m/s² from 60 km/h: within e-machine and battery limits, friction only below 5 km/h
    df = run_powertrain(trace([(5, 0), (30, 60), (10, 60), (33, 0), (5, 0)]), params)
    b = df[df["mode"] == "braking"]
    fast = b[b["vehicle_speed_mps"] > params.ems.regen_min_speed_mps + 0.5]
    assert len(fast) > 10
    assert np.all(np.abs(fast["friction_brake_power_W"].to_numpy()) < 1.0)
    assert np.all(fast["em_torque_Nm"].to_numpy() < 0.0)
    slow = b[(b["vehicle_speed_mps"] + b["vehicle_speed_target_mps"]) / 2
             < params.ems.regen_min_speed_mps - 1e-9]
    assert len(slow) > 0 and np.all(slow["em_torque_Nm"].to_numpy() == 0.0)


def test_no_regeneration_into_full_battery(params):
    soc_max = params.battery.soc_max
    t = np.arange(26.0)
    v = np.maximum(80.0 - 4.0 * t, 0.0) / 3.6                 # braking from 80 km/h at once
    df = run_powertrain(DriveCycle("stop", t, v), params, initial_soc=soc_max - 1e-4)
    assert df["battery_soc"].max() <= soc_max + 1e-12
    b = df[df["mode"] == "braking"]
    # regeneration only covers the electrical loads, the battery takes at most 1e-4 of SoC
    assert -np.sum(np.minimum(b["battery_power_W"], 0.0)) <= \
        1e-4 * params.battery.nominal_energy_J * 1.2
    assert df.attrs["summary"]["friction_brake_work_J"] > \
        5 * df.attrs["summary"]["regenerated_wheel_work_J"]


# --------------------------------------------------------------------------------------------
# SoC bounds and the charge event
# --------------------------------------------------------------------------------------------

def test_soc_within_bounds_on_wltc(params, wltc_run):
    soc = wltc_run["battery_soc"].to_numpy()
    assert soc.min() >= params.battery.soc_min and soc.max() <= params.battery.soc_max
    assert wltc_run.attrs["summary"]["electric_deficit_energy_J"] == 0.0


def test_soc_lower_limit_and_charge_event_with_heavy_load(params):
    # 5 kW on the HV bus (a hard-working e-compressor) over the pull-down cycle drains the
    # battery: charge events (hybrid and standstill) must hold the SoC above its bounds
    df = run_powertrain("PULLDOWN", params, hv_aux_electric_W=5000.0, lv_aux_electric_W=400.0,
                        battery_temperature_K=318.15)
    soc = df["battery_soc"].to_numpy()
    assert soc.min() >= params.battery.soc_min
    assert soc.min() >= params.ems.soc_ev_min - 0.02
    modes = set(df["mode"].astype(str))
    assert {"hybrid_charge", "standstill_charge"} <= modes
    # a charge event starts below the 50 % window limit and ends at soc_charge_end
    charging = (df["mode"] == "hybrid_charge").to_numpy()
    start = np.flatnonzero(charging[1:] & ~charging[:-1]) + 1
    assert len(start) > 0
    assert np.all(soc[start - 1] < params.ems.soc_window_low + 1e-3)
    assert df.attrs["summary"]["electric_deficit_energy_J"] == 0.0


def test_soc_upper_bound_on_long_downhill_like_braking(params):
    # many hard stops from a high SoC: regeneration must stop at soc_max
    seg = [(10, 90), (5, 90), (10, 0), (3, 0)] * 30
    df = run_powertrain(trace([(2, 0)] + seg), params, initial_soc=params.battery.soc_max - 0.05)
    assert df["battery_soc"].max() <= params.battery.soc_max + 1e-12


def test_battery_bookkeeping(params, wltc_run):
    df = wltc_run
    q = params.battery.capacity_As
    charge = np.sum(df["battery_current_A"] * df["dt_s"])
    assert df["battery_soc"].iloc[-1] == pytest.approx(params.battery.initial_soc - charge / q,
                                                       abs=1e-12)
    heat = df["battery_current_A"] ** 2 * df["battery_resistance_ohm"]
    np.testing.assert_allclose(df["battery_joule_heat_W"], heat, rtol=1e-12)
    np.testing.assert_allclose(df["battery_power_W"],
                               df["battery_voltage_V"] * df["battery_current_A"], rtol=1e-9,
                               atol=1e-6)


# --------------------------------------------------------------------------------------------
# EV / hybrid threshold at 24 km/h
# --------------------------------------------------------------------------------------------

@pytest.mark.parametrize("speed_kmh, mode", [(20.0, "ev"), (23.0, "ev"), (25.0, "hybrid"),
                                             (30.0, "hybrid")])
def test_ev_hybrid_threshold_cruise(params, speed_kmh, mode):
    df = run_powertrain(trace([(5, 0), (20, speed_kmh), (60, speed_kmh)]), params)
    hold = df.iloc[-55:]
    assert set(hold["mode"].astype(str)) == {mode}
    if mode == "ev":
        assert np.all(hold["fuel_mass_flow_kg_s"] == 0.0) and not hold["clutch_closed"].any()
    else:
        assert np.all(hold["fuel_mass_flow_kg_s"] > 0.0) and hold["clutch_closed"].all()


def test_engine_starts_when_crossing_24_kmh(params):
    threshold = params.ems.hybrid_speed_threshold_mps
    assert threshold * 3.6 == pytest.approx(24.0)
    df = run_powertrain(trace([(5, 0), (100, 36)]), params)            # 0.1 m/s²
    on = df["clutch_closed"].to_numpy()
    target = df["vehicle_speed_target_mps"].to_numpy()
    first = int(np.argmax(on))
    assert on[first] and not on[:first].any() and on[first:].all()
    assert target[first] > threshold >= target[first - 1]


@pytest.mark.parametrize("dt", [0.1, 0.25, 1.0])
def test_engine_holds_its_state_for_the_minimum_dwell(params, dt):
    """A load the battery cannot carry in EV drive starts the engine at 10 km/h; when the load
    goes, the engine runs on for the minimum dwell (1 s from the start of the step in which it
    started) and then stops, whatever the step: the EMS does not switch faster at a finer step."""
    dwell = params.ems.engine_min_dwell_s
    assert dwell == 1.0
    pt = Powertrain(params, initial_soc=0.6)
    v = 10.0 / 3.6
    for _ in range(int(round(20.0 / dt))):            # up to 10 km/h, then cruise in EV
        pt.step(min(v, pt.speed_mps + 0.5 * dt), dt, 303.15)
    assert pt.step(v, dt, 303.15).mode == "ev"
    start = pt.time_s
    heavy = pt.step(v, dt, 303.15, hv_aux_electric_W=60e3)  # more than the battery delivers
    assert heavy.clutch_closed
    on = []
    while pt.time_s < start + 3.0 - 1e-9:
        on.append((pt.time_s, pt.step(v, dt, 303.15).clutch_closed))
    assert [closed for _, closed in on] == [t < start + dwell - 1e-9 for t, _ in on]
    assert sum(closed for _, closed in on) == round(dwell / dt) - 1


# --------------------------------------------------------------------------------------------
# calibration and NEDC
# --------------------------------------------------------------------------------------------

def test_calibration_through_documented_unknowns(params, raw_toml):
    spec = params.calibration
    assert spec.target_l_per_100km == 6.75 and spec.cycle == "WLTC"
    assert spec.quantity == "fuel_l_per_100km_soc_corrected"
    assert spec.lv_aux_electric_W == 25.0 and spec.hv_aux_electric_W == 0.0
    # no factor on the engine map: the calibrated keys are the documented unknowns
    assert "fuel_map_scale" not in raw_toml["engine"]
    assert set(spec.ranges) >= {"vehicle.test_mass_kg", "vehicle.rolling_resistance_coefficient",
                                "vehicle.drag_area_m2", "electrical.lv_base_load_W",
                                "driveline.gearbox_drag_torque_Nm"}
    assert not any(key.startswith("engine.") for key in spec.ranges)
    for key, (lo, hi) in spec.ranges.items():
        assert len(params.sources[f"calibration_ranges.{key}"]) > 20, key
        assert params.sources[key].startswith("calibrated:"), key
        # every calibrated value sits at the recorded position of its range
        expected = np.asarray(lo) + spec.position * (np.asarray(hi) - np.asarray(lo))
        np.testing.assert_allclose(get_value(params, key), expected, rtol=1e-5, err_msg=key)
    assert 0.0 <= spec.position <= 1.0 and spec.date[:2] == "20"
    # the file's result is what the powertrain gives, within the accepted miss of the target
    s = evaluate(params)
    assert s[spec.quantity] == pytest.approx(spec.achieved_l_per_100km, abs=2e-4)
    assert abs(s[spec.quantity] / spec.target_l_per_100km - 1.0) <= spec.acceptable_miss
    assert s["soc_balance_converged"] and abs(s["delta_soc"]) <= 0.005


def test_fuel_rises_through_the_ranges(params):
    # the position moves every unknown from its low-loss to its high-loss end
    cyc = trace([(5, 0), (30, 60), (60, 60), (30, 0)])
    fuel = [run_powertrain(cyc, at_position(params, x)).attrs["summary"]["fuel_mass_kg"]
            for x in (0.0, 0.5, 1.0)]
    assert fuel[0] < fuel[1] < fuel[2]
    assert at_position(params, 0.0).body.test_mass_kg == params.calibration.ranges[
        "vehicle.test_mass_kg"][0]


def test_nedc_baseline_lower_than_wltc(params):
    nedc = evaluate(params, "NEDC")["fuel_l_per_100km_soc_corrected"]
    wltc = evaluate(params)["fuel_l_per_100km_soc_corrected"]
    assert 0.7 * wltc < nedc < wltc


def test_calibration_command_writes_file(tmp_path, params):
    path = tmp_path / "vehicle.toml"
    path.write_text(default_vehicle_path().read_text(encoding="utf-8"), encoding="utf-8")
    write_value(path, "vehicle.drag_area_m2", 1.111, 'calibrated: test "quoted"')
    write_value(path, "driveline.gear_efficiency", [0.95] * 8, "calibrated: test list")
    p2 = load_vehicle(path)
    assert p2.body.drag_area_m2 == 1.111
    assert p2.sources["vehicle.drag_area_m2"] == 'calibrated: test "quoted"'
    assert p2.driveline.gear_efficiency == (0.95,) * 8
    assert p2.battery == params.battery and p2.engine == params.engine
    # a value the file would refuse is not written
    with pytest.raises(VehicleFileError, match="test_mass_kg"):
        write_value(path, "vehicle.test_mass_kg", -1.0, "calibrated: nonsense")
    assert load_vehicle(path).body.test_mass_kg == params.body.test_mass_kg


def test_calibration_command_end_to_end(tmp_path, params, capsys):
    path = tmp_path / "vehicle.toml"
    text = default_vehicle_path().read_text(encoding="utf-8")
    # a reachable target inside the ranges: brentq lands on it and writes every unknown
    path.write_text(text.replace("target_l_per_100km = 6.75", "target_l_per_100km = 6.0"),
                    encoding="utf-8")
    assert main(["--vehicle", str(path)]) == 0
    out = capsys.readouterr().out
    assert "WLTC" in out and "NEDC" in out and "6.000" in out
    p2 = load_vehicle(path)
    assert 0.0 < p2.calibration.position < 1.0
    assert p2.calibration.achieved_l_per_100km == pytest.approx(6.0, abs=1e-3)
    assert evaluate(p2)["fuel_l_per_100km_soc_corrected"] == pytest.approx(6.0, abs=1e-3)
    lo, hi = p2.calibration.ranges["vehicle.test_mass_kg"]
    assert p2.body.test_mass_kg == pytest.approx(lo + p2.calibration.position * (hi - lo),
                                                 rel=1e-6)
    assert p2.calibration.date == datetime.date.today().isoformat()
    # an unreachable target is reported, not silently clipped, and nothing is written
    bad = path.read_text(encoding="utf-8").replace("target_l_per_100km = 6.0",
                                                    "target_l_per_100km = 20.0")
    path.write_text(bad, encoding="utf-8")
    assert main(["--vehicle", str(path)]) == 2
    assert "not reachable" in capsys.readouterr().err
    assert load_vehicle(path).calibration.position == p2.calibration.position


# --------------------------------------------------------------------------------------------
# charge-sustaining correction
# --------------------------------------------------------------------------------------------

def test_charge_sustaining_correction_hand_computed():
    # battery depleted by 0.1 kWh = 360 kJ; path 0.9 and engine 0.4 -> 1 MJ of fuel energy
    # = 1e6 / 43e6 kg = 0.0232558 kg = 0.0279517 l over 23.26628 km -> +0.120139 l/100 km
    d = 23266.28
    res = soc_corrected_fuel(1.2, d, -360e3, fuel_density_kg_m3=832.0,
                             lower_heating_value_J_kg=43e6, marginal_efficiency=0.4,
                             charging_path_efficiency=0.9)
    fc = 1.2 / 0.832 / (d / 1000) * 100
    assert res.fuel_l_per_100km == pytest.approx(fc, rel=1e-12)
    assert res.equivalent_fuel_kg == pytest.approx(1e6 / 43e6, rel=1e-12)
    assert res.correction_l_per_100km == pytest.approx(0.120139, rel=1e-5)
    assert res.fuel_l_per_100km_soc_corrected == pytest.approx(fc + 0.120139, rel=1e-6)
    assert res.energy_ratio == pytest.approx(360e3 / (1.2 * 43e6))
    charged = soc_corrected_fuel(1.2, d, +360e3, fuel_density_kg_m3=832.0,
                                 lower_heating_value_J_kg=43e6, marginal_efficiency=0.4,
                                 charging_path_efficiency=0.9)
    assert charged.correction_l_per_100km == pytest.approx(-0.120139, rel=1e-5)
    with pytest.raises(ValueError, match="distance_m"):
        soc_corrected_fuel(1.0, 0.0, 0.0, fuel_density_kg_m3=832.0,
                           lower_heating_value_J_kg=43e6, marginal_efficiency=0.4,
                           charging_path_efficiency=0.9)


def test_delta_reess_energy(params):
    # 72 cells x 3.6 V x 6.7 A h = 1736.6 Wh nominal; 10 % of it
    assert delta_reess_energy_J(0.1, params) == pytest.approx(0.1 * 72 * 3.6 * 6.7 * 3600)


def test_run_summary_applies_correction(params, wltc_run):
    s = wltc_run.attrs["summary"]
    assert s["delta_soc"] == pytest.approx(s["final_soc"] - params.battery.initial_soc)
    # the battery ends higher than it started on the baseline WLTC: correction lowers fuel
    assert (s["delta_soc"] > 0) == (s["fuel_l_per_100km_soc_corrected"] < s["fuel_l_per_100km"])
    e = vehicle_marginal_efficiency(params)
    assert 0.38 < e < 0.42                     # Willans slope at the map's best point
    expected = -s["delta_reess_energy_J"] / (params.soc_correction.charging_path_efficiency * e
                                             * params.fuel.lower_heating_value_J_kg)
    assert s["soc_correction_l_per_100km"] == pytest.approx(
        expected / params.fuel.density_kg_m3 * 1000 / (s["distance_m"] / 1e5), rel=1e-9)


# --------------------------------------------------------------------------------------------
# stepping API for the co-simulation master
# --------------------------------------------------------------------------------------------

def test_step_api_copy_and_state(params):
    pt = Powertrain(params)
    r = pt.step(2.0, 1.0, 303.15, hv_aux_electric_W=1500.0, lv_aux_electric_W=100.0)
    assert isinstance(r, StepResult) and r.mode == "ev" and isinstance(r.gear, int)
    assert r.vehicle_speed_mps == pytest.approx(2.0) and r.time_s == 1.0
    assert r.hv_aux_electric_W == 1500.0
    assert r.lv_electric_W == params.electrical.lv_base_load_W + 100.0
    assert r.dcdc_input_W == pytest.approx(r.lv_electric_W / params.electrical.dcdc_efficiency)
    assert r.battery_joule_heat_W > 0.0 and r.battery_current_A > 0.0

    twin = pt.copy()
    state = pt.get_state()
    a = [pt.step(v, 1.0, 303.15) for v in (4.0, 6.0, 8.0)]
    b = [twin.step(v, 1.0, 303.15) for v in (4.0, 6.0, 8.0)]
    assert a == b                                    # copies evolve identically ...
    twin.step(9.0, 1.0, 303.15)
    assert twin.time_s == 5.0 and pt.time_s == 4.0    # ... and independently
    pt.set_state(state)
    assert [pt.step(v, 1.0, 303.15) for v in (4.0, 6.0, 8.0)] == a
    pt.reset(initial_soc=0.6)
    assert pt.soc == 0.6 and pt.time_s == 0.0 and pt.speed_mps == 0.0


def test_public_step_tuple_matches_step(params):
    a, b = Powertrain(params), Powertrain(params)
    for v in (2.0, 5.0, 9.0, 12.0, 10.0, 4.0, 0.0):
        row = a.step_tuple(v, 1.0, 303.15, 800.0, 50.0)
        res = b.step(v, 1.0, 303.15, hv_aux_electric_W=800.0, lv_aux_electric_W=50.0)
        assert len(row) == len(STEP_FIELDS)
        for name, x in zip(STEP_FIELDS, row):
            y = getattr(res, name)
            assert (y == MODES[x] if name == "mode" else y == x), name


@pytest.mark.parametrize("kwargs, match", [
    (dict(v_target_mps=float("nan")), "v_target_mps"),
    (dict(v_target_mps=-1.0), "v_target_mps"),
    (dict(dt_s=0.0), "dt_s"),
    (dict(battery_temperature_K=30.0), "battery_temperature_K"),
    (dict(hv_aux_electric_W=-5.0), "hv_aux_electric_W"),
])
def test_step_rejects_bad_input(params, kwargs, match):
    args = dict(v_target_mps=1.0, dt_s=1.0, battery_temperature_K=303.15)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        Powertrain(params).step(**args)


def test_run_powertrain_columns_and_arrays(params):
    cyc = load_cycle("NEDC").head(200)
    n = cyc.time_s.size - 1
    temps = np.linspace(298.15, 318.15, n)
    df = run_powertrain(cyc, params, battery_temperature_K=temps,
                        hv_aux_electric_W=np.full(n, 2000.0))
    assert len(df) == n and df["time_s"].iloc[-1] == 200.0
    for col in ("fuel_mass_flow_kg_s", "engine_speed_rad_s", "engine_torque_Nm",
                "em_torque_Nm", "battery_current_A", "battery_voltage_V", "battery_soc",
                "battery_joule_heat_W", "vehicle_speed_mps", "gear", "mode"):
        assert col in df.columns
    assert df.attrs["summary"]["hv_aux_energy_J"] == pytest.approx(2000.0 * 200.0)
    with pytest.raises(ValueError, match="one value per step"):
        run_powertrain(cyc, params, battery_temperature_K=temps[:-1])


def test_wltc_runs_fast(params):
    cyc = load_cycle("WLTC")
    best = math.inf
    for _ in range(3):
        t0 = time.perf_counter()
        run_powertrain(cyc, params)
        best = min(best, time.perf_counter() - t0)
    assert best < 0.5            # measured ~0.03 s; generous bound for slow CI machines


# --------------------------------------------------------------------------------------------
# vehicle file validation
# --------------------------------------------------------------------------------------------

def _edited(tmp_path, old, new):
    text = default_vehicle_path().read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "vehicle.toml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return path


#: the calibrated mass as written in the packaged file
_MASS_LINE = next(line for line in default_vehicle_path().read_text(encoding="utf-8").splitlines()
                  if line.startswith("test_mass_kg = "))


@pytest.mark.parametrize("old, new, fragments", [
    (_MASS_LINE, "test_mass_kg = -5.0", ["[vehicle] test_mass_kg", "-5.0", ">="]),
    (_MASS_LINE, 'test_mass_kg = "heavy"', ["[vehicle] test_mass_kg", "'heavy'", "number"]),
    ("cell_capacity_Ah = 6.7\n", "", ["[battery] cell_capacity_Ah is missing"]),
    ('idle_speed_rpm = "assumption: hot idle of a passenger-car diesel"\n', "",
     ["[engine.source] idle_speed_rpm", "provenance"]),
    ("gravity_m_s2 = 9.81\n", "gravity_m_s2 = 9.81\ngravty = 9.8\n", ["unknown key", "gravty"]),
    ("gear_ratios = [4.714, 3.143,", "gear_ratios = [3.0, 3.143,", ["[driveline] gear_ratios",
                                                                    "decrease"]),
    ("initial_soc = 0.547\n", "initial_soc = 0.95\n", ["[battery] initial_soc", "0.95"]),
])
def test_vehicle_file_errors(tmp_path, old, new, fragments):
    path = _edited(tmp_path, old, new)
    with pytest.raises(VehicleFileError) as exc:
        load_vehicle(path)
    msg = str(exc.value)
    assert str(path) in msg
    for frag in fragments:
        assert frag in msg, f"{frag!r} missing from {msg!r}"


@pytest.mark.parametrize("content, fragment", [
    (None, "vehicle file not found"),
    ("[vehicle\n", "not a valid TOML file"),
    (b"\xff\xfe[vehicle]", "cannot read the vehicle file"),
])
def test_unreadable_vehicle_file_is_named(tmp_path, content, fragment):
    path = tmp_path / "vehicle.toml"
    if isinstance(content, bytes):
        path.write_bytes(content)
    elif content is not None:
        path.write_text(content)
    with pytest.raises(VehicleFileError, match=fragment) as exc:
        load_vehicle(path)
    assert str(path) in str(exc.value)


def test_every_value_has_provenance(params, raw_toml):
    n_values = sum(len([k for k in table if k != "source"]) for table in raw_toml.values())
    assert len(params.sources) == n_values
    assert all(len(text.strip()) >= 5 for text in params.sources.values())
    # the values the paper gives are attributed to it
    for key in ("engine.rated_power_kW", "emachine.max_power_kW", "battery.cells_in_series",
                "battery.cell_capacity_Ah", "battery.initial_soc",
                "ems.hybrid_speed_threshold_kmh", "ems.soc_window_low"):
        assert params.sources[key].startswith("paper"), key
    assert params.engine.rated_power_W == 140e3 and params.emachine.max_power_W == 35e3
    assert params.battery.cells_in_series * params.battery.cells_in_parallel == 72
    assert params.ems.soc_window_low == 0.50
