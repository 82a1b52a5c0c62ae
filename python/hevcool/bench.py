"""``make bench``: wall times of the simulation scenarios, with ratios to the paper's Table 5.

Each scenario runs ``repeat`` times after one warm-up run; the minimum is reported (the least
disturbed measurement). The default annual run (``hevcool annual``: Greensboro, the grid and the
check) takes minutes, so it runs once with 1 and once with 2 local worker processes, into fresh
folders (``--no-annual`` leaves it out). Results go to ``out/bench.json`` with a description of the
machine.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

__all__ = ["PAPER_TIMES_S", "TARGETS_S", "scenarios", "run_benchmarks", "run_batch_benchmark",
           "run_command_benchmark", "profile", "main"]

#: Table 5 of the paper (Core i7-2600, 16 GB): simulation times in s
PAPER_TIMES_S = {
    "powertrain NEDC": 19.0,
    "powertrain WLTC": 26.0,
    "full model NEDC mild": 286.0,
    "full model NEDC hot": 314.0,
    "full model WLTC mild": 346.0,
    "full model WLTC hot": 431.0,
}

#: Targets on the project's 2-core machine (issues 5, 9, 13 and 20): wall time in s at most
TARGETS_S = {
    "powertrain WLTC": 0.05,
    "full model WLTC hot": 0.3,
    "full model WLTC hot, charge-balanced": 0.7,
    "annual default, 2 workers": 120.0,
}
#: SoC-corrected fuel (l/100 km) of the full-model scenarios with today's physics and none of issue
#: 20's speed levers adopted (main c114a2a, 2026-12-22; measured before at 7912bf8, before the
#: suction line at rest of issue 19): a lever must keep the results within 0.05 % of these
FUEL_REFERENCE_L_PER_100KM = {
    "full model NEDC mild": 6.133038,
    "full model NEDC hot": 7.604769,
    "full model WLTC mild": 6.670646,
    "full model WLTC hot": 7.517936,
    "full model WLTC hot, charge-balanced": 7.527849,
}
FUEL_TOLERANCE = 5e-4
#: Issue 20: the whole ``hevcool run`` command at most this multiple of its own simulation time
COMMAND_RATIO_TARGET = 1.5
#: Issue 20: WLTC hot cases per second through the batch API (the sweep engine) on 2 workers
BATCH_TARGET_CASES_PER_S = 4.0
BATCH_CASES = 64


def _cabin_pull_down():
    from .fmu_builder import build_fmu
    from .chamber import load_cabin_data, pull_down

    fmu = build_fmu("Cabin")[0]
    data = load_cabin_data()
    data["scenarios"]["pull_down"]["duration"] = 1800.0
    initial = {"T_air_start": 333.15, "W_air_start": 0.0336, "T_glass_start": 327.8,
               "T_wall_start": 334.7, "T_int_up_start": 339.0, "T_int_low_start": 330.0}
    return lambda: pull_down(fmu, initial, data)


def _powertrain(cycle):
    from .cycles import load_cycle
    from .powertrain import load_vehicle, run_powertrain

    c, params = load_cycle(cycle), load_vehicle()
    return lambda: run_powertrain(c, params)


def _refrigeration_switching():
    """1800 x 1 s of the refrigeration FMU at 43 °C with compressor-speed steps and TXV2 switching."""
    from .fmu_builder import build_fmu
    from .fmu import simulate

    fmu = build_fmu("Refrigeration")[0]
    rpm = 2 * 3.141592653589793 / 60
    inputs = {
        "n_comp": lambda t: (2000 if t < 600 else 5000 if t < 1200 else 1200) * rpm,
        "txv1_open": 1.0,
        "txv2_open": lambda t: 1.0 if (t // 300) % 2 else 0.0,
        "m_flow_blower": 0.12, "T_air_in": 316.15, "X_air_in": 0.015, "v_veh": 8.0, "T_amb": 316.15,
        "T_clnt_in": 308.15, "m_flow_clnt": 0.1,
    }
    return lambda: simulate(fmu, 1800.0, inputs=inputs, outputs=["T_air_off", "P_elec"])


def _full_model(cycle, hot, balanced=False):
    """One pass of the co-simulation, as the paper's Table 5 times it, or the charge-balanced run
    that ``hevcool run`` makes (about two passes)."""
    from .fmu_builder import build_fmu
    from .cosim import FMU_NAMES, Climate, CoSimulation, RunOptions

    fmus = {name: build_fmu(name)[0] for name in FMU_NAMES}
    climate = Climate(308.15, 800.0, 0.4) if hot else Climate(298.15, 0.0, 0.4)
    return lambda: CoSimulation(cycle, climate, RunOptions(ac=hot, charge_balance=balanced), fmus=fmus).run()


def _sweep(workers):
    """Four full-model NEDC cases (25/35 °C x 0/800 W/m², shade start) in ``workers`` local
    processes."""
    import tempfile

    from .fmu_builder import build_fmu
    from .cosim import FMU_NAMES
    from .sweep import define_grid, run_sweep

    for name in FMU_NAMES:
        build_fmu(name)
    cases = define_grid(cycle=["NEDC"], ambient_C=[25.0, 35.0], solar_W_m2=[0.0, 800.0], rh_percent=[40.0],
                        soak=["shade"])

    def run():
        with tempfile.TemporaryDirectory() as out:
            run_sweep(cases, out, executor="processes", workers=workers, resume=False, plots=False)

    return run


def scenarios() -> dict:
    """Name -> zero-argument callable; set-up (FMU builds, file reads) happens here, not in the timing."""
    return {
        "cabin FMU 1800 x 1 s": _cabin_pull_down(),
        "refrigeration FMU 1800 x 1 s, switching": _refrigeration_switching(),
        "powertrain NEDC": _powertrain("NEDC"),
        "powertrain WLTC": _powertrain("WLTC"),
        "full model NEDC mild": _full_model("NEDC", hot=False),
        "full model NEDC hot": _full_model("NEDC", hot=True),
        "full model WLTC mild": _full_model("WLTC", hot=False),
        "full model WLTC hot": _full_model("WLTC", hot=True),
        "full model WLTC hot, charge-balanced": _full_model("WLTC", hot=True, balanced=True),
        "sweep 4 x NEDC, 1 worker": _sweep(1),
        "sweep 4 x NEDC, 2 workers": _sweep(2),
    }


def _annual(workers: int):
    """The default ``hevcool annual`` run (Greensboro) in ``workers`` local processes."""
    import tempfile

    from .annual import default_weather_file, read_weather, run_annual

    def run():
        with tempfile.TemporaryDirectory() as out:
            result = run_annual(read_weather(default_weather_file()), out_dir=out, executor="processes",
                                workers=workers, resume=False)
        return result.summary

    return run


def run_annual_benchmarks() -> dict:
    """The default annual run once with 1 and once with 2 workers (wall time, runs, result)."""
    results = {}
    for workers in (1, 2):
        name = f"annual default, {workers} worker{'s' if workers > 1 else ''}"
        t0 = time.perf_counter()
        summary = _annual(workers)()
        wall = time.perf_counter() - t0
        results[name] = {"wall_time_s": wall, "runs": 1, "grid_runs": summary["grid"]["runs"],
                         "check_runs": 2 * summary["interpolation_check"]["trips_run"],
                         "cooling_penalty_percent": summary["cooling_penalty_percent"]}
        if name in TARGETS_S:
            results[name]["target_s"] = TARGETS_S[name]
            results[name]["target_met"] = wall <= TARGETS_S[name]
    return results


def batch_cases(n: int = BATCH_CASES) -> list[dict]:
    """``n`` WLTC hot cases (35 °C, 800 W/m², 40 %, one pass from SoC 0.633) that differ in the
    vehicle's test mass (2300-2760 kg), as a calibration or an optimisation sends them."""
    masses = [2300.0 + 460.0 * i / max(n - 1, 1) for i in range(n)]
    return [{"cycle": "WLTC", "ambient_C": 35.0, "solar_W_m2": 800.0, "rh_percent": 40.0,
             "charge_balance": False, "initial_soc": 0.633, "vehicle.vehicle.test_mass_kg": m}
            for m in masses]


def run_batch_benchmark(workers: int = 2, n: int = BATCH_CASES) -> dict:
    """Throughput of the batch API: :func:`~hevcool.sweep.run_sweep` of :func:`batch_cases` in
    ``workers`` local processes (each worker reuses its FMU instances), into a fresh folder."""
    import tempfile

    from .sweep import run_sweep

    cases = batch_cases(n)
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        result = run_sweep(cases, out, executor="processes", workers=workers, resume=False, plots=False)
        wall = time.perf_counter() - t0
    if result.n_failed:
        raise RuntimeError(f"batch benchmark: {result.n_failed} of {n} cases failed")
    rate = n / wall
    return {f"batch {n} x WLTC hot, {workers} workers": {
        "wall_time_s": wall, "runs": 1, "cases": n, "cases_per_s": rate, "cases_per_s_per_worker": rate / workers,
        "target_cases_per_s": BATCH_TARGET_CASES_PER_S, "target_met": rate >= BATCH_TARGET_CASES_PER_S}}


def run_command_benchmark(repeat: int = 3) -> dict:
    """The whole ``hevcool run --cycle WLTC`` command (a new process: imports, FMU check, the
    charge-balanced simulation, CSV, summary and plot) against the simulation time it reports."""
    import statistics
    import subprocess
    import sys
    import tempfile

    walls, sims = [], []
    for _ in range(repeat + 1):  # the first run builds or checks the FMUs and warms the caches
        with tempfile.TemporaryDirectory() as out:
            t0 = time.perf_counter()
            subprocess.run([sys.executable, "-m", "hevcool", "run", "--cycle", "WLTC", "--out", out],
                           check=True, capture_output=True)
            walls.append(time.perf_counter() - t0)
            sims.append(json.loads((Path(out) / "summary.json").read_text())["wall_time_s"])
    wall, sim = statistics.median(walls[1:]), statistics.median(sims[1:])
    return {"hevcool run --cycle WLTC (command)": {
        "wall_time_s": wall, "runs": repeat, "simulation_s": sim, "command_to_simulation": wall / sim,
        "target_ratio": COMMAND_RATIO_TARGET, "target_met": wall / sim <= COMMAND_RATIO_TARGET}}


def run_benchmarks(repeat: int = 5) -> dict:
    results = {}
    for name, run in scenarios().items():
        run()  # warm-up: imports, extraction, caches
        times = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            result = run()
            times.append(time.perf_counter() - t0)
        entry = {"wall_time_s": min(times), "runs": repeat}
        if name in FUEL_REFERENCE_L_PER_100KM:
            fuel, reference = result.summary["fuel_l_per_100km_soc_corrected"], FUEL_REFERENCE_L_PER_100KM[name]
            entry.update(fuel_l_per_100km=fuel, fuel_reference_l_per_100km=reference,
                         fuel_change=fuel / reference - 1.0,
                         fuel_unchanged=abs(fuel / reference - 1.0) <= FUEL_TOLERANCE)
        if name in PAPER_TIMES_S:
            entry["paper_s"] = PAPER_TIMES_S[name]
            entry["speed_up_vs_paper"] = PAPER_TIMES_S[name] / min(times)
        if name in TARGETS_S:
            entry["target_s"] = TARGETS_S[name]
            entry["target_met"] = min(times) <= TARGETS_S[name]
        results[name] = entry
    return results


def profile(name: str, out: Path) -> str:
    """Profile one scenario (after a warm-up run) with pyinstrument: writes an HTML report to
    ``out`` and returns the call tree as text. FMU time shows as the fmpy calls (``doStep``)."""
    try:
        from pyinstrument import Profiler
    except ImportError:
        raise SystemExit("profiling needs pyinstrument: pip install 'hevcool[test]' (make setup does)") from None
    available = scenarios()
    if name not in available:
        raise SystemExit(f"unknown scenario {name!r}; known: {', '.join(available)}")
    run = available[name]
    run()
    profiler = Profiler(interval=0.0005)
    profiler.start()
    run()
    profiler.stop()
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(profiler.output_html())
    return profiler.output_text(color=False, unicode=True)


def machine() -> dict:
    return {"platform": platform.platform(), "processor": platform.processor() or platform.machine(),
            "cpus": os.cpu_count(), "python": platform.python_version()}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m hevcool.bench", description=__doc__)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--out", default="out/bench.json")
    parser.add_argument("--no-annual", action="store_true", help="leave out the default annual run (minutes)")
    parser.add_argument("--no-batch", action="store_true",
                        help=f"leave out the batch throughput ({BATCH_CASES} WLTC hot cases) and the whole "
                             f"`hevcool run` command")
    parser.add_argument("--profile", metavar="SCENARIO",
                        help="profile this scenario instead (e.g. 'full model WLTC hot'): call tree on "
                             "stdout, HTML report in out/profile.html")
    args = parser.parse_args(argv)
    if args.profile:
        out = Path(args.out).with_name("profile.html")
        print(profile(args.profile, out))
        print(f"wrote {out}")
        return 0
    results = run_benchmarks(args.repeat)
    if not args.no_batch:
        results.update(run_batch_benchmark())
        results.update(run_command_benchmark())
    if not args.no_annual:
        results.update(run_annual_benchmarks())
    for base in ("sweep 4 x NEDC", "annual default"):
        one, two = results.get(f"{base}, 1 worker"), results.get(f"{base}, 2 workers")
        if one and two:
            two["speed_up_vs_1_worker"] = one["wall_time_s"] / two["wall_time_s"]
    print(f"{'scenario':42s} {'wall time':>10s} {'paper':>8s} {'speed-up':>9s}")
    for name, r in results.items():
        paper = f"{r['paper_s']:.0f} s" if "paper_s" in r else ""
        ratio = f"{r['speed_up_vs_paper']:.0f}x" if "speed_up_vs_paper" in r else ""
        if "speed_up_vs_1_worker" in r:
            ratio = f"{r['speed_up_vs_1_worker']:.2f}x vs 1"
        target = ""
        if "target_s" in r:
            target = f"  target <= {r['target_s']:g} s: {'met' if r['target_met'] else 'NOT met'}"
        if "cases_per_s" in r:
            ratio = f"{r['cases_per_s']:.2f}/s"
            target = (f"  {r['cases_per_s_per_worker']:.2f} cases/s per worker; target >= "
                      f"{r['target_cases_per_s']:g} cases/s: {'met' if r['target_met'] else 'NOT met'}")
        if "command_to_simulation" in r:
            ratio = f"{r['command_to_simulation']:.2f}x sim"
            target = (f"  simulation {r['simulation_s']:.2f} s; target <= {r['target_ratio']:g}x: "
                      f"{'met' if r['target_met'] else 'NOT met'}")
        if "fuel_change" in r:
            target += (f"; fuel {r['fuel_l_per_100km']:.4f} l/100 km ({100 * r['fuel_change']:+.3f} %: "
                       f"{'unchanged' if r['fuel_unchanged'] else 'CHANGED'})")
        print(f"{name:42s} {r['wall_time_s']:9.3f}s {paper:>8s} {ratio:>9s}{target}")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"machine": machine(), "results": results}, indent=2) + "\n")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
