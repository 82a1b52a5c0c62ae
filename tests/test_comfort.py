"""Comfort in every run (issue 21): the comfort indices of hevcool.comfort, the summary's comfort
section, and the set point's trade-off between fuel and comfort."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from hevcool.comfort import (COMFORT_COLUMNS, ComfortError, comfort_summary, comfort_timeseries,
                             equivalent_temperature, equivalent_temperature_band, mean_radiant_temperature)
from hevcool.cosim import Climate, CoSimulation, RunOptions, run_case
from hevcool.scenarios import ScenarioError, get_scenario
from hevcool.vehicle import default_vehicle

REPO = Path(__file__).resolve().parents[1]


def nedc_cut(path: Path, seconds: int) -> Path:
    """The first ``seconds`` of the NEDC as a cycle CSV."""
    lines = (REPO / "cycles" / "NEDC.csv").read_text().splitlines()
    header = [line for line in lines if line.startswith("#")]
    rows = [line for line in lines if not line.startswith("#")]
    path.write_text("\n".join(header + rows[:seconds + 2]) + "\n")
    return path


# -- the indices on their own -----------------------------------------------------------------------

def test_mean_radiant_temperature_is_the_area_weighted_fourth_power_mean():
    t = mean_radiant_temperature([np.array([300.0]), np.array([320.0])], [1.0, 3.0])
    assert t[0] == pytest.approx((0.25 * 300.0 ** 4 + 0.75 * 320.0 ** 4) ** 0.25)
    assert mean_radiant_temperature([np.array([310.0])] * 4, [4.2, 5.2, 3.5, 6.5])[0] == pytest.approx(310.0)


def test_equivalent_temperature_still_air_and_a_draught():
    assert equivalent_temperature(24.0, 30.0, 0.05, 0.5) == pytest.approx(27.0)
    # a draught of 0.8 m/s makes a 24 C cabin feel cooler than its operative temperature
    assert equivalent_temperature(24.0, 30.0, 0.8, 0.5) < 0.55 * 24.0 + 0.45 * 30.0


def synthetic_run(n=300, T_air=None):
    t = np.arange(1.0, n + 1.0)
    T_air = np.linspace(313.15, 296.15, n) if T_air is None else T_air
    return pd.DataFrame({"time_s": t, "dt_s": 1.0, "cabin.T_air": T_air, "cabin.phi_air": 0.4,
                         "cabin.T_glass": T_air + 3.0, "cabin.T_wall": T_air + 2.0, "cabin.T_int_up": T_air + 5.0,
                         "cabin.T_int_low": T_air + 1.0, "thermal.m_flow_vent": 0.05})


def test_pmv_ppd_are_pythermalcomfort_s_iso_7730_for_the_derived_inputs():
    from pythermalcomfort.environment import v_relative
    from pythermalcomfort.models import pmv_ppd_iso

    df = synthetic_run()
    cabin = default_vehicle().cabin_parameters
    out = comfort_timeseries(df, cabin, 0.5, 1.2)
    assert list(out.columns) == list(COMFORT_COLUMNS)
    i = 200
    ref = pmv_ppd_iso(tdb=df["cabin.T_air"][i] - 273.15, tr=out["comfort.T_mrt"][i] - 273.15,
                      vr=v_relative(out["comfort.v_air"][i], 1.2), rh=40.0, met=1.2, clo=0.5,
                      limit_inputs=False, round_output=False)
    assert out["comfort.PMV"][i] == pytest.approx(float(ref.pmv), abs=1e-9)
    assert out["comfort.PPD"][i] == pytest.approx(float(ref.ppd), abs=1e-9)
    # the air speed follows the vent flow: 0.05 kg/s through 0.02 m2 at 1.15 kg/m3, decayed by 0.12, + 0.1
    assert out["comfort.v_air"][0] == pytest.approx(0.1 + 0.12 * 0.05 / (1.15 * 0.02))


def test_time_to_comfort_needs_the_criterion_held_for_60_s():
    n = 400
    df = synthetic_run(n, T_air=np.full(n, 299.0))
    out = pd.concat([df, comfort_timeseries(df, default_vehicle().cabin_parameters, 0.5, 1.2)], axis=1)
    pmv = np.full(n, 1.5)
    pmv[100:130] = 0.0         # 30 s inside: not yet comfortable
    pmv[200:] = 0.2            # inside from t = 200 s on
    out["comfort.PMV"] = pmv
    out["comfort.PPD"] = 100.0 - 95.0 * np.exp(-0.03353 * pmv ** 4 - 0.2179 * pmv ** 2)
    s = comfort_summary(out, 0.5, 1.2)
    assert s["time_to_comfort_s"] == 200.0
    assert s["comfortable_at_end"] is True
    ppd_high = 100.0 - 95.0 * np.exp(-0.03353 * 1.5 ** 4 - 0.2179 * 1.5 ** 2)
    assert s["ppd_minutes"] == pytest.approx((ppd_high - 10.0) * 170 / 60.0)


def test_the_equivalent_temperature_band_is_where_pmv_is_within_half_a_point():
    lo, hi = equivalent_temperature_band(0.5, 1.2)
    assert 293.0 < lo < hi < 303.0
    warmer_clothes = equivalent_temperature_band(1.0, 1.2)
    assert warmer_clothes[0] < lo and warmer_clothes[1] < hi


def test_clothing_and_activity_are_checked():
    with pytest.raises(ComfortError, match="clothing_clo = 3"):
        RunOptions(clothing_clo=3.0)
    with pytest.raises(ScenarioError, match="metabolic_met: value 0.5 is outside"):
        get_scenario("paper-hot").with_settings({"metabolic_met": 0.5})
    assert get_scenario("paper-hot").clothing_clo == 0.5 and get_scenario("paper-hot").metabolic_met == 1.2


# -- every run has the comfort section -----------------------------------------------------------------

@pytest.fixture(scope="module")
def short_cycle(tmp_path_factory):
    path = tmp_path_factory.mktemp("cycle") / "short.csv"
    path.write_text("time_s,speed_kmh\n0,0\n20,30\n60,30\n90,50\n150,50\n170,0\n180,0\n")
    return path


def test_a_run_writes_the_comfort_indices_and_section(tmp_path, short_cycle, project_fmus):
    run = subprocess.run([sys.executable, "-m", "hevcool", "run", "--cycle", str(short_cycle), "--scenario",
                          "paper-hot-shade", "--out", str(tmp_path)], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    assert "comfort (0.5 clo, 1.2 met)" in run.stdout
    summary = json.loads((tmp_path / "summary.json").read_text())
    c = summary["comfort"]
    for key in ("pmv_end", "ppd_end_percent", "t_eq_end_C", "time_to_comfort_s", "ppd_minutes",
                "t_eq_degree_minutes", "criterion", "clothing_clo", "metabolic_met"):
        assert key in c, key
    df = pd.read_csv(tmp_path / "timeseries.csv")
    for column in COMFORT_COLUMNS:
        assert df[column].notna().all(), column
    assert c["pmv_end"] == pytest.approx(df["comfort.PMV"].iloc[-1])
    # a cabin starting at 35 C is hot for the occupant: PPD far above 10 % at first
    assert df["comfort.PPD"].iloc[0] > 50.0 and c["ppd_minutes"] > 0.0


def test_a_sweep_case_has_the_comfort_keys_flat(short_cycle, project_fmus):
    row = run_case({"cycle": str(short_cycle), "scenario": "paper-hot-shade", "clothing_clo": 0.7})
    assert row["comfort.clothing_clo"] == 0.7
    assert np.isfinite(row["comfort.ppd_minutes"]) and "comfort.time_to_comfort_s" in row


# -- the set point trades fuel against comfort -------------------------------------------------------------

def run_at(cycle, set_point_K):
    """Fuel (l/100 km), discomfort (PPD-min) and the PMV at the end with the cabin band 1 K wide around
    ``set_point_K`` from the start, on the shaded hot climate (35 °C, 800 W/m², 40 % RH)."""
    band = {"controller.T_cabin_low": round(set_point_K - 0.5, 6), "controller.T_cabin_high": round(set_point_K + 0.5, 6),
            "controller.T_cabin_set": set_point_K, "controller.T_cabin_set_start": set_point_K}
    s = get_scenario("paper-hot-shade")
    summary = CoSimulation(cycle, Climate(**s.climate_kwargs()), RunOptions(**s.options_kwargs()),
                           vehicle=default_vehicle().with_values(band)).run().summary
    return summary["fuel_l_per_100km_soc_corrected"], summary["comfort"]["ppd_minutes"], summary["comfort"]["pmv_end"]


def test_a_cooler_set_point_costs_fuel_and_buys_comfort_down_to_the_comfort_optimum(tmp_path, project_fmus):
    """Set points 22.5-26.5 °C over the first 600 s of the NEDC (docs/strategies.md, "The set point's
    trade-off"). The discomfort (PPD-minutes, two-sided: PPD is symmetric in PMV) has its least at
    a set point inside the range, the comfort optimum. Warmer than it, a cooler set point costs fuel
    and buys comfort, a warmer one the reverse; cooler than it, a cooler set point costs fuel and
    buys no comfort: the occupant (0.5 clo, 1.2 met) in the vent air at full blower is overcooled
    (PMV below 0 at the end) and the discomfort grows again."""
    cycle = nedc_cut(tmp_path / "nedc600.csv", 600)
    set_points_C = [22.5, 23.5, 24.5, 25.5, 26.5]
    runs = [run_at(cycle, round(t + 273.15, 6)) for t in set_points_C]
    fuel, discomfort, pmv_end = (np.array(column) for column in zip(*runs))
    best = int(np.argmin(discomfort))
    assert 0 < best < len(set_points_C) - 1, (set_points_C, discomfort)   # an optimum inside the range
    warm = slice(best, None)                       # the optimum and the warmer set points
    assert np.all(np.diff(fuel[warm]) < 0.0) and np.all(np.diff(discomfort[warm]) > 0.0)
    cool = slice(0, best)                          # cooler than the optimum
    assert np.all(fuel[cool] > fuel[best]) and np.all(discomfort[cool] > discomfort[best])
    assert np.all(pmv_end[cool] < 0.0) and pmv_end[-1] > 0.0   # overcooled below, warm at the top
