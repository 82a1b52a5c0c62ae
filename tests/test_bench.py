"""``make bench`` reporting (the timings themselves are measured by ``make bench``, not tested)."""

import json
import time

import pytest

from hevcool import bench


def test_report_has_paper_ratios_targets_and_the_machine(monkeypatch, tmp_path, capsys):
    calls = []

    def scenario(name, seconds):
        def run():
            calls.append(name)
            time.sleep(seconds)
        return run

    def full_model():
        calls.append("full model WLTC hot")
        time.sleep(0.06)
        return type("Run", (), {"summary": {"fuel_l_per_100km_soc_corrected": 7.517936 * 1.001}})()

    fake = {"powertrain WLTC": scenario("powertrain WLTC", 0.0),
            "full model WLTC hot": full_model,
            "sweep 4 x NEDC, 1 worker": scenario("1 worker", 0.02),
            "sweep 4 x NEDC, 2 workers": scenario("2 workers", 0.01)}
    monkeypatch.setattr(bench, "scenarios", lambda: fake)
    monkeypatch.setitem(bench.TARGETS_S, "full model WLTC hot", 0.05)
    out = tmp_path / "bench.json"
    assert bench.main(["--repeat", "2", "--out", str(out), "--no-annual", "--no-batch"]) == 0
    assert calls.count("powertrain WLTC") == 3  # one warm-up and two timed runs
    report = json.loads(out.read_text())
    assert set(report["machine"]) >= {"platform", "processor", "cpus", "python"}
    r = report["results"]
    hot, powertrain = r["full model WLTC hot"], r["powertrain WLTC"]
    assert hot["wall_time_s"] >= 0.06 and hot["target_met"] is False and hot["target_s"] == 0.05
    assert hot["speed_up_vs_paper"] == 431.0 / hot["wall_time_s"]
    assert hot["fuel_change"] == pytest.approx(1e-3) and hot["fuel_unchanged"] is False
    assert powertrain["target_met"] is True and powertrain["paper_s"] == 26.0
    two = r["sweep 4 x NEDC, 2 workers"]
    assert two["speed_up_vs_1_worker"] == r["sweep 4 x NEDC, 1 worker"]["wall_time_s"] / two["wall_time_s"]
    printed = capsys.readouterr().out
    assert "full model WLTC hot" in printed and "target <= 0.05 s: NOT met" in printed
    assert "fuel 7.5255 l/100 km (+0.100 %: CHANGED)" in printed
    assert [line for line in printed.splitlines() if line.startswith("powertrain WLTC")][0].endswith("s: met")


def test_profile_writes_the_call_tree(monkeypatch, tmp_path):
    def busy_scenario():
        sum(i * i for i in range(200_000))

    monkeypatch.setattr(bench, "scenarios", lambda: {"busy": busy_scenario})
    out = tmp_path / "profile.html"
    text = bench.profile("busy", out)
    assert "busy_scenario" in text
    assert out.read_text().lstrip().lower().startswith("<!doctype html")
    with pytest.raises(SystemExit, match="unknown scenario 'idle'; known: busy"):
        bench.profile("idle", out)


def test_annual_runs_once_per_worker_count_with_its_speed_up(monkeypatch, tmp_path):
    def annual(workers):
        def run():
            time.sleep(0.04 / workers)
            return {"grid": {"runs": 10}, "interpolation_check": {"trips_run": 3}, "cooling_penalty_percent": 1.5}
        return run

    monkeypatch.setattr(bench, "scenarios", lambda: {})
    monkeypatch.setattr(bench, "_annual", annual)
    out = tmp_path / "bench.json"
    assert bench.main(["--repeat", "1", "--out", str(out), "--no-batch"]) == 0
    r = json.loads(out.read_text())["results"]
    one, two = r["annual default, 1 worker"], r["annual default, 2 workers"]
    assert one["runs"] == two["runs"] == 1 and one["grid_runs"] == 10 and one["check_runs"] == 6
    assert two["speed_up_vs_1_worker"] == one["wall_time_s"] / two["wall_time_s"] > 1.0
    assert two["target_s"] == 120.0 and two["target_met"] is True


def test_batch_throughput_runs_the_cases_through_the_sweep_engine(monkeypatch, tmp_path):
    seen = {}

    def fake_sweep(cases, out, **kwargs):
        seen.update(cases=cases, **kwargs)
        time.sleep(0.05)
        return type("Result", (), {"n_failed": 0})()

    monkeypatch.setattr("hevcool.sweep.run_sweep", fake_sweep)
    r = bench.run_batch_benchmark(workers=2, n=8)["batch 8 x WLTC hot, 2 workers"]
    masses = [c["vehicle.vehicle.test_mass_kg"] for c in seen["cases"]]
    assert len(set(masses)) == 8 and all(c["cycle"] == "WLTC" and c["ambient_C"] == 35.0 for c in seen["cases"])
    assert seen["workers"] == 2 and seen["executor"] == "processes" and seen["resume"] is False
    assert r["cases_per_s"] == 8 / r["wall_time_s"] and r["cases_per_s_per_worker"] == r["cases_per_s"] / 2
    assert r["target_met"] is (r["cases_per_s"] >= bench.BATCH_TARGET_CASES_PER_S)


def test_report_prints_throughput_and_command_ratio(monkeypatch, tmp_path, capsys):
    monkeypatch.setattr(bench, "scenarios", lambda: {})
    monkeypatch.setattr(bench, "run_batch_benchmark", lambda: {"batch 64 x WLTC hot, 2 workers": {
        "wall_time_s": 32.0, "runs": 1, "cases": 64, "cases_per_s": 2.0, "cases_per_s_per_worker": 1.0,
        "target_cases_per_s": 4.0, "target_met": False}})
    monkeypatch.setattr(bench, "run_command_benchmark", lambda: {"hevcool run --cycle WLTC (command)": {
        "wall_time_s": 4.0, "runs": 3, "simulation_s": 1.6, "command_to_simulation": 2.5,
        "target_ratio": 1.5, "target_met": False}})
    assert bench.main(["--repeat", "1", "--out", str(tmp_path / "b.json"), "--no-annual"]) == 0
    printed = capsys.readouterr().out
    assert "1.00 cases/s per worker; target >= 4 cases/s: NOT met" in printed
    assert "2.50x sim" in printed and "simulation 1.60 s; target <= 1.5x: NOT met" in printed
