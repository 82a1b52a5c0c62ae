"""hevcool.annual grid and method on analytic case functions (tests/annual_cases.py): the
interpolation reproduces multilinear functions, the annual totals match the exact sum over the
trips, and the interpolation check passes on a fine grid and fails on a coarse one."""

import itertools
import json

import numpy as np
import pytest
from annual_cases import CURVATURE, STRONG_CURVATURE, exact_baseline, exact_discomfort, exact_penalty

from hevcool.annual import GridSpec, TripPattern, read_weather, default_weather_file, run_annual, trip_table
from hevcool.annual.grid import STEP_SLACK, Grid, levels
from hevcool.annual.method import annual_comfort, build_grids, check_sample, node_climate, penalty_points
from hevcool.annual.report import summary_text, write_outputs


def test_levels_span_the_range_at_most_a_step_apart():
    a = levels(5.0, 35.0, 2.5)
    assert a[0] == 5.0 and a[-1] == 35.0 and np.allclose(np.diff(a), 2.5)
    b = levels(0.0, 601.0, 300.0)                    # within the slack: two cells, not three
    assert len(b) == 3 and np.diff(b).max() <= 300.0 * (1 + STEP_SLACK)
    assert list(levels(3.0, 3.0, 1.0)) == [3.0]
    with pytest.raises(ValueError, match="step"):
        levels(0.0, 1.0, 0.0)


def test_multilinear_functions_are_interpolated_exactly():
    grid = Grid(("T", "S", "R"), (levels(5, 35, 2.5), levels(0, 600, 300), levels(20, 100, 40)))
    f = lambda t, s, r: 1.0 + 0.3 * t - 0.002 * s + 0.01 * r + 1e-4 * t * s - 2e-5 * s * r + 3e-6 * t * s * r
    values = {node: f(*grid.node_values(node).values()) for node in itertools.product(*map(range, grid.shape))}
    rng = np.random.default_rng(1)
    points = np.column_stack([rng.uniform(5, 35, 200), rng.uniform(0, 600, 200), rng.uniform(20, 100, 200)])
    assert np.allclose(grid.interpolate(values, points), [f(*p) for p in points], rtol=1e-12)


def test_only_the_corners_of_occupied_cells_are_needed():
    grid = Grid(("T", "S"), (levels(0, 30, 10), levels(0, 600, 300)))
    points = np.array([[5.0, 100.0], [25.0, 500.0]])
    nodes = grid.nodes_for(points)
    assert nodes == [(0, 0), (0, 1), (1, 0), (1, 1), (2, 1), (2, 2), (3, 1), (3, 2)]
    values = {n: 1.0 for n in nodes}
    assert list(grid.interpolate(values, points)) == [1.0, 1.0]
    del values[(3, 2)]                               # a failed run: only its cells' points are lost
    out = grid.interpolate(values, points)
    assert out[0] == 1.0 and np.isnan(out[1])


@pytest.fixture(scope="module")
def greensboro_trips():
    return trip_table(read_weather(default_weather_file()), TripPattern())


def test_grids_cover_the_trips_and_the_penalty_nodes(greensboro_trips):
    spec, rise = GridSpec(), 0.016
    on, off = build_grids(greensboro_trips, spec, rise)
    warm = greensboro_trips[greensboro_trips["ambient_C"] >= spec.ac_min_C()]
    points = penalty_points(warm, rise)
    assert np.allclose(points[:, 0], warm["ambient_C"] + rise * warm["solar_W_m2"])
    for d, axis in enumerate(on.axes):                # the observed range, no more
        assert axis[0] == points[:, d].min() and axis[-1] == points[:, d].max()
    for d, name in enumerate(off.names):
        assert off.axes[d][0] <= greensboro_trips[name].min() and off.axes[d][-1] >= greensboro_trips[name].max()
    for node in on.nodes_for(points):                 # every penalty node's climate lies in the baseline grid
        c = node_climate(on, node, rise)
        assert off.axes[0][0] <= c["ambient_C"] <= off.axes[0][-1]
        assert c["ambient_C"] + rise * c["solar_W_m2"] == pytest.approx(on.node_values(node)["soak_C"])


def test_check_sample_is_proportional_to_the_cooling_fuel():
    import pandas as pd

    cooling = np.r_[np.zeros(50), np.linspace(0.01, 1.0, 100)]
    trips = pd.DataFrame({"ac": ["on"] * 150, "cooling_fuel_l": cooling}).sample(frac=1.0, random_state=3)
    sample = check_sample(trips, 5)
    assert len(sample) == 5
    picked = sorted(trips.loc[sample, "cooling_fuel_l"])
    total, cumulative = cooling.sum(), np.cumsum(cooling)
    for k, value in enumerate(picked):               # at the middles of five equal parts
        target = (k + 0.5) / 5 * total
        assert cumulative[np.searchsorted(cumulative, target)] == pytest.approx(
            cumulative[list(cooling).index(value)])
    assert min(picked) > 0.0
    assert check_sample(trips, 0) == []


def _exact_totals(trips, spec, curvature):
    warm = trips["ambient_C"] >= spec.ac_min_C()
    km = trips["distance_km"] / 100.0
    base = sum(exact_baseline(t, s) * k for t, s, k in zip(trips["ambient_C"], trips["solar_W_m2"], km))
    cooling = sum(exact_penalty(t, s, r, curvature) * k for t, s, r, k, w in
                  zip(trips["ambient_C"], trips["solar_W_m2"], trips["rh_percent"], km, warm) if w)
    return base, cooling


def test_annual_totals_match_the_exact_sum_and_the_check_passes(tmp_path, greensboro_trips):
    spec = GridSpec()
    result = run_annual(read_weather(default_weather_file()), spec=spec, out_dir=tmp_path, executor="serial",
                        case_function="annual_cases:analytic_trip")
    s = result.summary
    base, cooling = _exact_totals(greensboro_trips, spec, CURVATURE)
    assert s["complete"] and s["annual_distance_km"] == pytest.approx(15000.0)
    assert s["annual_baseline_fuel_l"] == pytest.approx(base, rel=1e-4)
    true_error = s["annual_cooling_fuel_l"] / cooling - 1.0
    check = s["interpolation_check"]
    assert check["passed"] and check["trips_run"] == spec.check_trips
    # linear interpolation of a convex penalty overestimates it: the true and the estimated error
    assert 0.0 < true_error < 0.03 and 0.0 < check["estimated_annual_error_percent"] < 3.0
    assert s["annual_fuel_l"] == pytest.approx(s["annual_baseline_fuel_l"] + s["annual_cooling_fuel_l"])
    assert s["cooling_penalty_percent"] == pytest.approx(100 * s["annual_cooling_fuel_l"] / s["annual_baseline_fuel_l"])
    monthly = s["monthly"]
    assert [m["month"] for m in monthly] == list(range(1, 13))
    assert sum(m["cooling_fuel_l"] for m in monthly) == pytest.approx(s["annual_cooling_fuel_l"])
    assert monthly[6]["cooling_fuel_l"] > 100 * monthly[0]["cooling_fuel_l"]   # July against January
    cold = result.trips[result.trips["ac"] != "on"]
    assert len(cold) > 0 and (cold["cooling_fuel_l"] == 0.0).all()


def test_the_year_s_comfort_is_the_sum_over_the_trips_with_the_a_c(tmp_path, greensboro_trips):
    """The discomfort of each trip with the A/C, interpolated on the penalty grid, summed over the
    trips as the fuel is: the analytic discomfort is linear in the grid's axes, so exactly."""
    spec = GridSpec()
    result = run_annual(read_weather(default_weather_file()), spec=spec, out_dir=tmp_path, executor="serial",
                        case_function="annual_cases:analytic_trip")
    warm = greensboro_trips[greensboro_trips["ambient_C"] >= spec.ac_min_C()]
    exact = [exact_discomfort(t, s, r) for t, s, r in zip(warm["ambient_C"], warm["solar_W_m2"], warm["rh_percent"])]
    comfort = result.summary["comfort"]
    assert comfort["trips"] == result.summary["trips_with_ac"] == len(warm) and comfort["trips_missing"] == 0
    c = comfort["ppd_minutes"]
    assert c["annual_sum"] == pytest.approx(sum(exact), rel=1e-9)
    assert c["mean_per_trip"] == pytest.approx(sum(exact) / len(exact), rel=1e-9)
    assert c["check_trips"] == result.summary["interpolation_check"]["trips_run"] > 0
    assert c["check_error_percent"] == pytest.approx(0.0, abs=1e-9)
    bands = c["by_ambient"]                                     # 5 K bands of the trips' ambient
    assert sum(b["trips"] for b in bands) == len(warm) and sum(b["sum"] for b in bands) == pytest.approx(sum(exact))
    assert all(b["ambient_to_C"] - b["ambient_from_C"] == 5.0 for b in bands)
    hottest = max(bands, key=lambda b: b["ambient_from_C"])
    in_hottest = warm[warm["ambient_C"] >= hottest["ambient_from_C"]]
    assert hottest["trips"] == len(in_hottest)
    assert sum(b["cooling_fuel_l"] for b in bands) == pytest.approx(result.summary["annual_cooling_fuel_l"])
    assert "t_eq_degree_minutes" not in comfort                  # the case function does not give it
    cold = result.trips[result.trips["ac"] != "on"]
    assert cold["comfort_ppd_minutes"].isna().all() and result.trips.loc[warm.index, "comfort_ppd_minutes"].notna().all()
    write_outputs(result, tmp_path)
    assert "comfort_ppd_minutes" in (tmp_path / "trips.csv").read_text().splitlines()[0]
    assert "PPD-min over the" in summary_text(result)
    assert annual_comfort(greensboro_trips.assign(ac="on"), {}) is None      # runs without comfort indices


def test_the_check_fails_on_a_coarse_grid_of_a_curved_penalty(tmp_path, greensboro_trips):
    spec = GridSpec(ambient_step_K=15.0, solar_step_W_m2=600.0, rh_step_percent=82.0, refine=False)
    result = run_annual(read_weather(default_weather_file()), spec=spec, out_dir=tmp_path, executor="serial",
                        case_function="annual_cases:curved_trip")
    _, cooling = _exact_totals(greensboro_trips, spec, STRONG_CURVATURE)
    assert result.summary["annual_cooling_fuel_l"] / cooling - 1.0 > 0.03     # linear over a convex penalty
    check = result.summary["interpolation_check"]
    assert check["passed"] is False and check["estimated_annual_error_percent"] > 3.0
    assert not result.ok


def test_the_grid_is_refined_where_the_penalty_bends():
    """An onset of cooling at a soak temperature of 21 °C: the levels added are the ones around
    it, none where the penalty is straight (zero below, linear above), and the interpolation
    error left is within the target."""
    from hevcool.annual.method import interpolation_error, refine_grid

    grid = Grid(("soak_C", "solar_W_m2", "rh_percent"), (levels(5, 40, 5), levels(0, 600, 600), levels(20, 100, 80)))
    penalty = lambda t: 0.05 * max(0.0, t - 21.0)
    values = {node: penalty(grid.node_values(node)["soak_C"]) for node in itertools.product(*map(range, grid.shape))}
    rng = np.random.default_rng(2)
    points = np.column_stack([rng.uniform(5, 40, 500), rng.uniform(0, 600, 500), rng.uniform(20, 100, 500)])
    km = np.full(len(points), 20.0)
    errors = interpolation_error(grid, values, points, km)
    bends = {(d, i) for e, d, i, _ in errors if e > 1e-9}     # the rest is round-off of straight parts
    assert bends == {(0, 2), (0, 3), (0, 4)}                     # 15-30 °C: the nodes at 20 and 25 see it
    exact = sum(k / 100 * penalty(p[0]) for p, k in zip(points, km))
    refined, report = refine_grid(grid, values, points, km, target_l=0.002 * exact)
    added = report["added_levels"]
    assert added["solar_W_m2"] == [] and added["rh_percent"] == []
    assert 22.5 in added["soak_C"] and set(added["soak_C"]) <= {17.5, 22.5, 27.5}
    assert list(refined.axes[0]) == sorted([5, 10, 15, 20, 25, 30, 35, 40] + added["soak_C"])
    assert report["estimated_error_after_l"] < report["estimated_error_before_l"]
    linear = {node: penalty(refined.node_values(node)["soak_C"]) for node in itertools.product(*map(range, refined.shape))}
    before = sum(k / 100 * v for k, v in zip(km, grid.interpolate(values, points))) - exact
    after = sum(k / 100 * v for k, v in zip(km, refined.interpolate(linear, points))) - exact
    assert 0 < after < before / 2                    # the refined grid interpolates the onset better


def test_no_check_is_not_a_failed_check(tmp_path):
    """``check_trips=0``: "not checked", and the result is ok (before: reported as failed, exit 1)."""
    result = run_annual(read_weather(default_weather_file()), spec=GridSpec(check_trips=0), out_dir=tmp_path,
                        executor="serial", case_function="annual_cases:analytic_trip")
    check = result.summary["interpolation_check"]
    assert check["passed"] is None and check["note"].startswith("not checked")
    assert result.ok
    assert "interpolation check: not checked (check trips 0)" in summary_text(result)


def test_a_year_whose_runs_all_failed_is_reported(tmp_path):
    """Every grid run failed (e.g. a tolerance the FMUs refuse): the summary prints and the files are
    written, incomplete (before: ZeroDivisionError while printing the summary)."""
    result = run_annual(read_weather(default_weather_file()), spec=GridSpec(check_trips=2), out_dir=tmp_path,
                        executor="serial", case_function="annual_cases:failing_trip")
    assert not result.ok and result.summary["complete"] is False
    text = summary_text(result)
    assert "no trip with a result" in text and "INCOMPLETE: 730 trips have no result" in text
    files = write_outputs(result, tmp_path)
    assert json.loads(files["json"].read_text())["complete"] is False


def test_a_cool_place_is_not_refined_for_a_tiny_cooling_fuel(tmp_path):
    """Sand Point, AK: the check accepts an error within 0.03 % of the fuel, which the first grid
    already meets; refining for 3 % of its 0.1 l of cooling ran 280 nodes instead of 82."""
    import pvlib
    from pathlib import Path

    year = read_weather(Path(pvlib.__file__).parent / "data" / "703165TY.csv")
    result = run_annual(year, spec=GridSpec(check_trips=2), out_dir=tmp_path, executor="serial",
                        case_function="annual_cases:analytic_trip")
    refinement = result.summary["grid"]["refinement"]
    assert refinement["target_l"] == pytest.approx(0.0003 * result.summary["annual_fuel_l"], rel=0.01)
    assert not any(refinement["added_levels"].values())
