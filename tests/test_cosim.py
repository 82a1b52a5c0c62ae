"""Drive-cycle co-simulation through all FMUs: energy booking, closure, sane ranges, failures."""

import json
import subprocess
import sys

import numpy as np
import pytest

from hevcool import cosim
from hevcool.control import load_controller_params
from hevcool.cosim import Climate, CoSimulation, RunError, RunOptions
from hevcool.cycles import load_cycle
from hevcool.fmu import FMUError, FMUModel
from hevcool.powertrain import load_vehicle


@pytest.fixture(scope="module")
def fmus(project_fmus):
    return {name: project_fmus[name] for name in cosim.FMU_NAMES}


@pytest.fixture(scope="module")
def hot_start(fmus):
    """The first 300 s of the WLTC at 35 °C and 800 W/m² with cooling."""
    cycle = load_cycle("WLTC").head(300.0)
    return CoSimulation(cycle, Climate(308.15, 800.0, 0.4), RunOptions(ac=True), fmus=fmus).run()


def test_cooling_loads_are_booked_exactly_to_the_powertrain(hot_start):
    df = hot_start.timeseries
    dt = df["dt_s"].to_numpy()
    booked_hv = np.sum(df["hv_aux_electric_W"].to_numpy() * dt)
    assert booked_hv == pytest.approx(df["thermal.E_comp_el"].iloc[-1], rel=1e-9)
    assert hot_start.summary["compressor_electric_kWh"] > 0.05


def test_energy_closure_of_the_fuel_and_the_battery(hot_start):
    df = hot_start.timeseries
    dt = df["dt_s"].to_numpy()
    lhv = 43e6
    assert np.sum(df["fuel_power_W"] * dt) / lhv == pytest.approx(df["fuel_mass_kg"].iloc[-1], rel=1e-9)
    # electric balance of the HV bus: battery = e-machine + compressor + DC-DC input
    bus = df["em_electric_power_W"] + df["hv_aux_electric_W"] + df["dcdc_input_W"] - df["electric_deficit_W"]
    assert np.max(np.abs(df["battery_power_W"] - bus)) < 1e-6 * np.max(np.abs(bus)) + 1e-6


def test_battery_and_cabin_exchange_the_same_heat(hot_start):
    """Eq. 6 both ways: what the battery takes from the cabin's lower interior (the integral the
    thermal FMU keeps) the cabin gives, step by step."""
    df = hot_start.timeseries
    given_by_cabin = -np.sum(df["cabin.Q_flow_batt"].to_numpy() * df["dt_s"].to_numpy())
    taken_by_battery = df["thermal.E_batt_cabin"].iloc[-1]  # the FMU's integral starts at 0
    assert np.sum(np.abs(df["cabin.Q_flow_batt"])) > 1e3  # a real exchange
    assert given_by_cabin == pytest.approx(taken_by_battery, rel=1e-9)


def test_every_electric_load_of_the_thermal_system_is_booked(hot_start):
    """Compressor on the HV bus; blower, coolant pump and condenser fan on the 12 V net: the
    powertrain books exactly what the thermal FMU integrates."""
    df = hot_start.timeseries
    dt = df["dt_s"].to_numpy()
    base = load_vehicle().electrical.lv_base_load_W
    booked_lv = np.sum((df["lv_electric_W"].to_numpy() - base) * dt)
    drawn = sum(df[f"thermal.{n}"].iloc[-1] for n in ("E_blower_el", "E_pump_el", "E_fan_el"))
    assert booked_lv == pytest.approx(drawn, rel=1e-9)
    s = hot_start.summary
    assert s["condenser_fan_electric_kWh"] > 0.005 and s["blower_electric_kWh"] > 0.005
    assert s["condenser_fan_electric_kWh"] * 3.6e6 == pytest.approx(df["thermal.E_fan_el"].iloc[-1], rel=1e-9)


@pytest.mark.parametrize("fresh_air", [0.0, 0.3], ids=["recirculation", "30 % fresh air"])
def test_the_vehicle_energy_balance_closes_across_all_fmus_and_the_master(fmus, fresh_air):
    """summary.json's ``energy_balance``: the powertrain's balance and the three balances across
    the FMU boundaries (electric loads, battery-cabin heat, the vent air from cabin through blower
    and evaporator back to the cabin) close within 0.5 % of what crosses each boundary."""
    cycle = load_cycle("WLTC").head(600.0)
    run = CoSimulation(cycle, Climate(308.15, 800.0, 0.4), RunOptions(ac=True, fresh_air=fresh_air,
                                                                     charge_balance=False), fmus=fmus).run()
    e = run.summary["energy_balance"]
    assert abs(e["residual_J"]) < 5e-3 * e["fuel_energy_J"]
    loads = e["compressor_electric_J"] + e["blower_electric_J"] + e["pump_electric_J"] + e["condenser_fan_electric_J"]
    assert abs(e["thermal_loads_residual_J"]) < 5e-3 * loads
    assert abs(e["battery_cabin_heat_residual_J"]) < 5e-3 * abs(e["battery_to_cabin_heat_J"])
    assert e["evaporator_heat_J"] > 1e6 and (fresh_air == 0.0) == (abs(e["fresh_air_enthalpy_J"]) < 1e-3 * e["evaporator_heat_J"])
    # 0.9 % over the hot WLTC while the cabin took the dry-air specific heat for the vent stream
    assert abs(e["vent_air_residual_J"]) < 5e-3 * e["evaporator_heat_J"]


def test_the_vent_air_balance_closes_with_the_heater_core_in_mild_weather(fmus):
    """The automatic climate control at 15 °C: the compressor dries the air, the heater core
    blends it back up; the vent air balance includes the heater core's heat and closes within
    0.5 % of the heat the air stream takes up and gives off."""
    cycle = load_cycle("WLTC").head(600.0)
    run = CoSimulation(cycle, Climate(288.15, 300.0, 0.7), RunOptions(charge_balance=False), fmus=fmus).run()
    e, s = run.summary["energy_balance"], run.summary
    assert s["dehumidifying_share"] > 0.5 and s["compressor_electric_kWh"] > 0.0 and e["heater_core_heat_J"] > 1e5
    crossing = e["evaporator_heat_J"] + e["heater_core_heat_J"] + e["blower_electric_J"] + abs(e["fresh_air_enthalpy_J"])
    assert e["vent_air_exchanged_J"] == pytest.approx(crossing)
    assert abs(e["vent_air_residual_J"]) < 5e-3 * crossing
    assert s["within_validated_range"], s["warnings"]


def test_refrigerant_charge_is_conserved(hot_start):
    charge = hot_start.timeseries["thermal.charge"].to_numpy()
    assert np.max(np.abs(charge / charge[0] - 1.0)) < 1e-3


def test_hot_start_stays_in_physical_ranges(hot_start):
    df = hot_start.timeseries
    T_cabin = df["cabin.T_air"] - 273.15
    assert T_cabin.iloc[-1] < T_cabin.iloc[0] - 5.0, "the A/C cools the cabin"
    assert T_cabin.between(10, 45).all()
    assert (df["thermal.T_batt"] - 273.15).between(15, 45).all()
    assert (df["thermal.p_suction"] / 1e5).between(0.8, 8).all()
    assert (df["thermal.p_discharge"] / 1e5).between(4, 30).all()
    assert df["thermal.P_comp_el"].between(-1, 8000).all()
    assert set(df["control.state"]) <= {"OFF", "CABIN", "BATTERY", "BOTH"}
    assert hot_start.timeseries.attrs["units"]["cabin.T_air"] == "K"
    assert hot_start.timeseries.attrs["units"]["engine_torque_Nm"] == "N.m"


def test_ac_off_runs_no_compressor(fmus):
    cycle = load_cycle("WLTC").head(120.0)
    result = CoSimulation(cycle, Climate(298.15, 0.0, 0.4), RunOptions(ac=False), fmus=fmus).run()
    df = result.timeseries
    assert (df["control.txv1_open"] == 0).all() and (df["control.txv2_open"] == 0).all()
    assert abs(result.summary["compressor_electric_kWh"]) < 1e-6
    assert result.summary["ac"] == "off"


def test_fmu_failure_keeps_the_computed_rows(fmus, monkeypatch):
    cycle = load_cycle("WLTC").head(60.0)
    step = FMUModel.step

    def failing_step(self, dt):
        if self.path.stem == "ThermalSystem" and self.time >= 20.0:
            raise FMUError(self.path.name, "doStep", self.time, {"n_comp": 0.0}, ["injected failure"])
        return step(self, dt)

    monkeypatch.setattr(FMUModel, "step", failing_step)
    with pytest.raises(RunError, match=r"stopped at t = 20 s: ThermalSystem.fmu: doStep failed at t = 20 s: injected") as info:
        CoSimulation(cycle, Climate(308.15, 800.0, 0.4), RunOptions(), fmus=fmus).run()
    partial = info.value.partial
    assert not partial.complete and len(partial.timeseries) == 20
    assert partial.summary["complete"] is False


def test_cli_bad_cycle_file_is_a_clear_error(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,speed_kmh\n0,0\n1,10\n0.5,20\n")
    run = subprocess.run([sys.executable, "-m", "hevcool", "run", "--cycle", str(bad), "--out", str(tmp_path / "o")],
                         capture_output=True, text=True)
    assert run.returncode == 1
    assert "bad.csv" in run.stderr and "Traceback" not in run.stderr


def test_cli_out_of_range_climate_is_a_clear_error(tmp_path):
    run = subprocess.run([sys.executable, "-m", "hevcool", "run", "--ambient", "80", "--out", str(tmp_path)],
                         capture_output=True, text=True)
    assert run.returncode == 1
    assert "ambient temperature 80 °C is outside -40..60 °C" in run.stderr and "Traceback" not in run.stderr


@pytest.mark.slow
def test_compare_wltc(tmp_path):
    run = subprocess.run([sys.executable, "-m", "hevcool", "compare", "--cycle", "WLTC", "--out", str(tmp_path)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    result = json.loads((tmp_path / "comparison.json").read_text())
    baseline, hot = result["baseline"], result["hot"]
    # the baseline is what the vehicle file is calibrated for (paper: 6.75 l/100 km, WLTP at 25 °C)
    assert baseline["fuel_l_per_100km_soc_corrected"] == pytest.approx(6.75, rel=0.02)
    # the cooling penalty comes out of the thermal models: positive, and not absurd
    penalty = hot["fuel_l_per_100km_soc_corrected"] / baseline["fuel_l_per_100km_soc_corrected"] - 1.0
    assert 0.03 < penalty < 0.5
    for name in ("summary.json", "timeseries.csv", "report.png"):
        assert (tmp_path / "hot" / name).is_file() and (tmp_path / "baseline" / name).is_file()


def test_battery_band_works_the_chiller_branch_reopens_above_35_C(fmus):
    """With the shut TXV2 passing no meaningful duty (issue 9: the old leak held the battery near
    29.5 °C, so TXV2 never reopened), a battery that starts inside its 30-35 °C band warms up in a
    hot climate and the chiller branch opens once it passes 35 °C."""
    cycle = load_cycle("WLTC").head(1500.0)
    result = CoSimulation(cycle, Climate(318.15, 1000.0, 0.4), RunOptions(battery_start_K=306.65),
                          fmus=fmus).run()
    df = result.timeseries
    opened = df.index[df["control.txv2_open"].diff() == 1]
    assert len(opened), "TXV2 never opened"
    first = opened[0]
    assert df["thermal.T_batt"].iloc[first - 1] > 308.15 - 0.1  # at the band's upper edge
    shut = df[(df["control.txv2_open"] == 0) & (df.index > 60) & (df.index < first)]
    assert shut["thermal.Q_flow_chiller"].abs().median() < 5.0


def test_sun_soak_starts_the_drive_from_the_parked_state(fmus):
    """--soak sun: the parked vehicle in the run's sun is hotter than the ambient; shade starts at
    the ambient."""
    cycle = load_cycle("WLTC").head(30.0)
    climate = Climate(308.15, 800.0, 0.4)
    shade = CoSimulation(cycle, climate, RunOptions(soak="shade"), fmus=fmus).run().summary
    two_hours = CoSimulation(cycle, climate, RunOptions(soak="sun", soak_hours=2.0), fmus=fmus).run().summary
    saturated = CoSimulation(cycle, climate, RunOptions(soak="sun"), fmus=fmus).run().summary
    assert shade["cabin_start_C"] == pytest.approx(35.0) and shade["battery_start_C"] == pytest.approx(35.0)
    assert two_hours["soak_hours"] == pytest.approx(2.0)
    assert 40.0 < two_hours["cabin_start_C"] < saturated["cabin_start_C"]
    assert two_hours["battery_start_C"] > 36.0
    assert 47.0 < saturated["cabin_start_C"] < 55.0  # the issue: "about 50 °C air"
    with pytest.raises(ValueError, match="soak 'moon'"):
        RunOptions(soak="moon")


def test_weather_moves_the_drive_through_a_changing_climate(fmus):
    """``weather`` (a measured trace's climate): a weather that holds the run's climate gives the
    same run, bit for bit; a sun that sets halfway changes nothing before and cools the cabin after."""
    import pandas as pd

    cycle = load_cycle("WLTC").head(300.0)
    climate, dusk = Climate(308.15, 800.0, 0.4), Climate(303.15, 0.0, 0.6)
    options = RunOptions(ac=False, charge_balance=False)
    plain = CoSimulation(cycle, climate, options, fmus=fmus).run().timeseries
    held = CoSimulation(cycle, climate, options, fmus=fmus, weather=lambda t: climate).run().timeseries
    pd.testing.assert_frame_equal(held, plain, check_exact=True)
    evening = CoSimulation(cycle, climate, options, fmus=fmus,
                           weather=lambda t: climate if t < 150.0 else dusk).run().timeseries
    before, after = evening["time_s"] <= 150.0, evening["time_s"] > 150.0
    assert evening.loc[before, "cabin.T_air"].equals(plain.loc[before, "cabin.T_air"])
    assert (evening.loc[after, "cabin.W_amb"] != plain.loc[after, "cabin.W_amb"]).all()
    assert plain["cabin.T_air"].iloc[-1] - evening["cabin.T_air"].iloc[-1] > 0.2
    with pytest.raises(TypeError, match="weather is a Climate; give a function"):
        CoSimulation(cycle, climate, options, fmus=fmus, weather=dusk)


def test_interior_start_temperature(fmus):
    """``interior_start_K``: the cabin interior starts apart from the air (a tests.toml start)."""
    cycle = load_cycle("WLTC").head(10.0)
    options = RunOptions(ac=False, charge_balance=False, interior_start_K=323.15)
    df = CoSimulation(cycle, Climate(308.15, 800.0, 0.4), options, fmus=fmus).run().timeseries
    assert df["cabin.T_int_low"].iloc[0] == pytest.approx(323.15, abs=0.5)
    assert df["cabin.T_air"].iloc[0] < 312.0
    with pytest.raises(ValueError, match="interior_start_K only with soak='shade'"):
        RunOptions(soak="sun", interior_start_K=323.15)
    with pytest.raises(ValueError, match="interior_start_K = 400.0 is outside"):
        RunOptions(interior_start_K=400.0)


@pytest.mark.slow
@pytest.mark.parametrize("ambient_C, solar, rh", [(60.0, 1500.0, 1.0), (60.0, 800.0, 0.4), (45.0, 1200.0, 0.9)])
def test_protections_keep_the_circuit_subcritical_at_the_hot_end_of_the_envelope(fmus, ambient_C, solar, rh):
    """Issue 9: without protection the discharge reached 44.9-56.8 bar (R134a is supercritical
    above 40.6 bar) and 149-157 °C. With the derating, the high-pressure and discharge-temperature
    cut-outs and the condenser fan, the circuit stays subcritical and within a step's overshoot of
    its sourced cut-outs (32.2 bar, 150 °C, data/controller.toml), and the fins stay frost-free,
    from a sun-soaked start."""
    cycle = load_cycle("WLTC").head(900.0)
    r = CoSimulation(cycle, Climate(ambient_C + 273.15, solar, rh),
                     RunOptions(charge_balance=False, soak="sun", soak_hours=1.0), fmus=fmus).run()
    df = r.timeseries
    limits = load_controller_params()
    assert r.summary["p_discharge_max_bar"] < min(limits.p_discharge_cutout / 1e5 + 1.0, 40.6)
    assert r.summary["T_discharge_max_C"] < limits.T_discharge_cutout - 273.15 + 3.0
    assert (df["thermal.T_evap_fin"] > 273.15 - 0.5).all()
    assert r.summary["condenser_fan_electric_kWh"] > 0.0


def test_the_controller_decides_once_per_sample_time_at_a_finer_step(fmus):
    """At dt 0.5 s the controller's 1 s sample time holds its commands over pairs of steps (the
    step refines the physics, not the controller); a step that does not divide it is refused."""
    cycle = load_cycle("WLTC").head(120.0)
    climate = Climate(308.15, 800.0, 0.4)
    df = CoSimulation(cycle, climate, RunOptions(dt_s=0.5, charge_balance=False), fmus=fmus).run().timeseries
    speed = df["control.compressor_speed_rad_s"].to_numpy()
    assert (speed[0::2] == speed[1::2]).all() and len(set(speed)) > 3
    assert not np.allclose(df["thermal.T_air_off"].to_numpy()[0::2], df["thermal.T_air_off"].to_numpy()[1::2])
    with pytest.raises(ValueError, match="must divide the controller's sample time of 1 s"):
        CoSimulation(cycle, climate, RunOptions(dt_s=0.3), fmus=fmus)
