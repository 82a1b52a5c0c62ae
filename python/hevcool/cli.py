"""The ``hevcool`` command line (also ``python -m hevcool``).

Exit status: 0 done, 1 an error (one line on stderr; ``--debug`` shows the traceback), 2 a usage
error, 130/143 stopped by SIGINT (Ctrl-C)/SIGTERM. A run that is stopped or fails writes what it
had computed, marked ``complete: false``. Results are written atomically (:mod:`hevcool.outputs`).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
import warnings
from pathlib import Path

from . import __version__
from .interrupts import Interrupted, Signals

__all__ = ["main"]


class UserError(Exception):
    """An error the user can fix; printed without a traceback (``--debug`` shows it)."""


class RunInterrupted(ValueError):
    """Raised by the progress callback when a signal asked a run to stop: a ValueError, so that
    :meth:`hevcool.cosim.CoSimulation.run` ends the loop and raises RunError with the rows so far."""


_SIGNALS = Signals()


def _fmu(name: str) -> Path:
    from . import fmu_builder

    try:
        return fmu_builder.build_fmu(name)[0]
    except Exception as exc:
        raise UserError(f"the {name} FMU could not be built: {exc}") from exc


def _vehicle(args):
    """The vehicle of ``--vehicle FILE`` (the paper's without it) with the controller file of
    ``--controller FILE`` over it, if given, checked before any run."""
    from .vehicle import VehicleFileError, apply_controller_file, load_vehicle_file

    try:
        vehicle = load_vehicle_file(getattr(args, "vehicle", None))
    except VehicleFileError as exc:
        raise UserError(f"--vehicle: {exc}") from None
    if getattr(args, "controller", None) is None:
        return vehicle
    try:
        return apply_controller_file(vehicle, args.controller)
    except VehicleFileError as exc:
        raise UserError(f"--controller: {exc}") from None


def _fmus(vehicle) -> dict:
    """The vehicle's FMUs by role, built if needed (UserError naming the FMU if one cannot be)."""
    return {"Cabin": _fmu("Cabin"), "ThermalSystem": _fmu(vehicle.thermal_fmu)}


def _out(folder) -> Path:
    """The output folder, created and checked before any computation (UserError if unusable)."""
    from .outputs import OutputError, check_folder

    try:
        return check_folder(folder)
    except OutputError as exc:
        raise UserError(str(exc)) from None


def _write(folder: Path, writers: dict, last: str | None = "summary.json") -> None:
    """Write result files atomically, the signals held back meanwhile (UserError if impossible)."""
    from .outputs import OutputError, write_files

    with _SIGNALS.deferred():
        try:
            write_files(folder, writers, last=last if last in writers else None)
        except OutputError as exc:
            raise UserError(str(exc)) from None


def _json_writer(data):
    from .outputs import json_text

    text = json_text(data)
    return lambda path: path.write_text(text, encoding="utf-8")


def cmd_cabin(args) -> int:
    """The parked vehicle in the climatic chamber of Table 2 (43 °C, 850 W/m², 60 % RH, A/C off):
    the hot soak of the cabin, with the battery under its floor, to saturation."""
    import pandas

    from .calibration.cabin import chamber_climate
    from .chamber import HOT_SOAK_MARGIN_K, load_cabin_data
    from .cosim import SOAK_TRACE, CoSimulation, RunOptions
    from .fmu import FMUInstances
    from .report import plot_hot_soak

    vehicle = _vehicle(args)
    out = _out(args.out)
    data = load_cabin_data()
    sim = CoSimulation("PULLDOWN", chamber_climate(data), RunOptions(soak="sun"), fmus=_fmus(vehicle),
                       vehicle=vehicle)
    trace: list = []
    t0 = time.perf_counter()
    with FMUInstances() as instances:
        start = sim.soak(instances, None, HOT_SOAK_MARGIN_K, trace=trace)
    wall = time.perf_counter() - t0
    df = pandas.DataFrame(trace, columns=list(SOAK_TRACE)).set_index("time_s")
    target = data["calibration"]["targets"]["T_air_hot_soak"]
    summary = {
        "hot_soak_saturation_C": start.cabin["T_air_start"] - 273.15,
        "hot_soak_saturation_target_C": float(target["value"]) - 273.15,
        "upper_interior_C": start.cabin["T_int_up_start"] - 273.15,
        "battery_C": start.battery_K - 273.15,
        "soak_hours": start.soak_s / 3600.0,
        "saturation_margin_K": HOT_SOAK_MARGIN_K,
        "vehicle": vehicle.name,
        "vehicle_file": vehicle.source_file,
        "vehicle_sha256": vehicle.sha256,
        "wall_time_s": wall,
    }
    _write(out, {"hot_soak.csv": df.to_csv, "cabin.png": lambda path: plot_hot_soak(df, path),
                 "summary.json": _json_writer(summary)})
    print(f"hot soak in the Table 2 chamber: cabin air saturates at {summary['hot_soak_saturation_C']:.2f} °C "
          f"(paper: about {summary['hot_soak_saturation_target_C']:.0f} °C) after {summary['soak_hours']:.1f} h; "
          f"upper interior {summary['upper_interior_C']:.1f} °C, battery {summary['battery_C']:.1f} °C")
    print(f"wrote {out / 'summary.json'}, {out / 'hot_soak.csv'} and {out / 'cabin.png'} ({wall:.2f} s)")
    return 0


#: the scenario options of run and compare: setting -> option
_SCENARIO_OPTIONS = {"ambient_C": "--ambient", "solar_W_m2": "--solar", "rh_percent": "--rh", "ac": "--ac",
                     "soak": "--soak", "soak_hours": "--soak-hours", "fresh_air": "--fresh-air",
                     "occupants": "--occupants", "climate_control": "--climate-control"}


def _scenario(args):
    """The scenario ``--scenario`` (default: the default one) with the options given on the
    command line in place of its own settings."""
    from .scenarios import ScenarioError, get_scenario

    given = {key: getattr(args, option[2:].replace("-", "_"), None) for key, option in _SCENARIO_OPTIONS.items()}
    try:
        scenario = get_scenario(args.scenario)
    except ScenarioError as exc:
        raise UserError(f"--scenario: {exc}" if args.scenario else str(exc)) from exc
    try:
        return scenario.with_settings(given, _SCENARIO_OPTIONS)
    except ScenarioError as exc:
        raise UserError(str(exc)) from exc


def _climate(args, scenario):
    from .cosim import Climate

    try:
        return Climate(**scenario.climate_kwargs())
    except ValueError as exc:
        from_file = all(getattr(args, name, None) is None for name in ("ambient", "solar", "rh"))
        raise UserError(f"{exc} ({scenario.origin()})" if from_file else str(exc)) from exc


def _progress(label: str):
    """The run's progress callback: a bar on stderr (tqdm) when it is a terminal; it stops the run
    (RunInterrupted) once SIGINT or SIGTERM was received."""
    bar = None
    if sys.stderr.isatty():
        from tqdm import tqdm

        bar = tqdm(total=1, desc=label, unit="step", leave=False)

    def update(done: int, total: int) -> None:
        if _SIGNALS.received is not None:
            raise RunInterrupted(f"interrupted by {_SIGNALS.name}")
        if bar is not None:
            bar.total = total
            bar.n = done
            bar.refresh()

    return update, (bar.close if bar is not None else lambda: None)


def _write_run(result, out: Path) -> None:
    from .report import plot_run

    df, summary = result.timeseries, result.summary
    writers = {"timeseries.csv": lambda path: df.to_csv(path, index=False)}
    if len(df):
        writers["report.png"] = lambda path: plot_run(df, summary, path)
    writers["summary.json"] = _json_writer(summary)
    _write(out, writers)


def _warn_if_not_following(summary: dict) -> None:
    if summary.get("follows_cycle") is False:
        from .cosim import TRACE_TOLERANCE_KMH, TRACE_TOLERANCE_S

        print(f"hevcool: warning: the vehicle did not follow cycle {summary['cycle']}: its speed is up to "
              f"{summary['speed_error_max_kmh']:.1f} km/h off the cycle (at t = {summary['speed_error_max_at_s']:g} s; "
              f"tolerance ±{TRACE_TOLERANCE_KMH:g} km/h, ±{TRACE_TOLERANCE_S:g} s), so the fuel is that of another, "
              f"slower drive (follows_cycle: false in summary.json)", file=sys.stderr)


#: a run expected to take longer than this is announced before it starts, s
LONG_RUN_S = 600.0


def _warn_if_long(simulation) -> None:
    from .cosim import estimated_wall_s

    wall = estimated_wall_s(simulation.cycle, simulation.options)
    if wall > LONG_RUN_S:
        print(f"hevcool: warning: {simulation.cycle.duration_s:g} s of cycle {simulation.cycle.name} at "
              f"--dt {simulation.options.dt_s:g} s will take about {wall / 60:.0f} min", file=sys.stderr)


def _simulate(cycle, climate, options, out: Path, label: str, scenario=None, vehicle=None):
    """Run one case of ``vehicle`` (default: the paper's) and write its outputs (the summary
    names the ``scenario``, if given); a failed or stopped run writes what it had (marked
    ``complete: false``) and raises UserError or Interrupted."""
    from .cosim import CoSimulation, RunError

    try:
        simulation = CoSimulation(cycle, climate, options, vehicle=vehicle)  # checks, then builds the FMUs
    except (ValueError, TypeError) as exc:
        raise UserError(str(exc)) from exc
    named = {} if scenario is None else {"scenario": scenario.name}
    _warn_if_long(simulation)
    update, close = _progress(label)
    # a signal that comes after the run finished but before its result is written only stops
    # the command after the writing: a finished result is always kept
    with _SIGNALS.deferred():
        try:
            result = simulation.run(progress=update)
        except RunError as exc:
            close()
            exc.partial.summary = {**named, **exc.partial.summary}
            _write_run(exc.partial, out)
            if isinstance(exc.__cause__, RunInterrupted):
                raise Interrupted(_SIGNALS.received, f"{exc}; the results up to then are in {out} "
                                                     f"(complete: false)") from exc
            raise UserError(f"{exc} (results up to then are in {out})") from exc
        close()
        result.summary = {**named, **result.summary}
        _write_run(result, out)
    _warn_if_not_following(result.summary)
    for warning in result.summary.get("warnings", []):
        print(f"hevcool: warning: {warning} (within_validated_range: false in summary.json)", file=sys.stderr)
    _SIGNALS.check(f"interrupted after the run; its results are in {out}")
    return result


def _options(args, scenario):
    from .cosim import RunOptions

    try:
        return RunOptions(**scenario.options_kwargs(), dt_s=args.dt, tolerance=args.tolerance)
    except (ValueError, TypeError) as exc:
        raise UserError(f"{exc} ({scenario.origin()})") from exc


def _case(args, scenario):
    """(climate, options) of a scenario with the command-line overrides, checked before any run."""
    return _climate(args, scenario), _options(args, scenario)


def _l_per_100km(value) -> str:
    return "no" if value is None or not math.isfinite(value) else f"{value:.2f}"


def _start_text(s: dict) -> str:
    soak = f"after a {s['soak_hours']:.1f} h sun soak" if s["soak"] == "sun" else "soaked in the shade"
    return f"start: cabin {s['cabin_start_C']:.1f} °C, battery {s['battery_start_C']:.1f} °C ({soak})"


def _comfort_text(s: dict) -> str:
    c = s.get("comfort", {})
    if "pmv_end" not in c:
        return "comfort: no steps"
    ttc = "never" if c["time_to_comfort_s"] is None else f"after {c['time_to_comfort_s']:.0f} s"
    return (f"comfort ({c['clothing_clo']:g} clo, {c['metabolic_met']:g} met): PMV {c['pmv_end']:+.2f} and PPD "
            f"{c['ppd_end_percent']:.1f} % at the end, comfortable (|PMV| <= 0.5 for 60 s) {ttc}, discomfort "
            f"{c['ppd_minutes']:.0f} PPD-min above 10 %")


def cmd_run(args) -> int:
    """Drive one cycle in one scenario (default: the default hot scenario of scenarios.toml),
    with or without air conditioning."""
    scenario = _scenario(args)
    climate, options = _case(args, scenario)
    vehicle = _vehicle(args)
    out = _out(args.out)
    result = _simulate(args.cycle, climate, options, out, args.cycle, scenario, vehicle)
    s = result.summary
    print(f"{s['cycle']} ({scenario.name}): {s['distance_km']:.2f} km, {_l_per_100km(s['fuel_l_per_100km_soc_corrected'])} l/100 km "
          f"charge-balanced (initial SoC {s['initial_soc']:.3f}), compressor "
          f"{s['compressor_electric_kWh']:.3f} kWh, cabin {s['cabin_final_C']:.1f} °C at the end, battery "
          f"at most {s['battery_max_C']:.1f} °C ({s['wall_time_s']:.2f} s)")
    print(_start_text(s))
    print(_comfort_text(s))
    print(f"wrote {out / 'summary.json'}, {out / 'timeseries.csv'} and {out / 'report.png'}")
    return 0


def cmd_compare(args) -> int:
    """The paper's 25 °C baseline with A/C off against its hot case, 35 °C and 800 W/m² with
    cooling (paper, Figure 17; the hot case is --scenario, default the default hot scenario), and
    the hot case with the A/C off: the cost of cooling in both metrics (consumption rise and
    fuel-economy loss) against both references."""
    from .report import comparison_table, penalties
    from .scenarios import BASELINE_SCENARIO, get_scenario

    hot = _scenario(args)
    scenarios = {"baseline": get_scenario(BASELINE_SCENARIO), "hot": hot,
                 "hot_ac_off": hot.with_settings({"ac": "off"})}
    cases = {name: _case(args, scenario) for name, scenario in scenarios.items()}
    vehicle = _vehicle(args)
    out = _out(args.out)
    folders = {name: _out(out / name) for name in scenarios}
    runs = {name: _simulate(args.cycle, *cases[name], folders[name], f"{args.cycle} {name}", scenarios[name],
                            vehicle).summary for name in scenarios}
    baseline, hot_run, hot_off = runs["baseline"], runs["hot"], runs["hot_ac_off"]
    _write(out, {"comparison.json": _json_writer({**runs, "penalty": penalties(baseline, hot_run, hot_off)})},
           last=None)
    print(comparison_table(baseline, hot_run, hot_off))
    print(f"hot case: scenario {hot.name}, {_start_text(hot_run)}")
    print(f"wrote {out / 'comparison.json'} and the runs in {', '.join(str(out / name) for name in runs)}")
    return 0


def cmd_pulldown(args) -> int:
    """Climatic-chamber pull-down with the full thermal system at maximum A/C: 43 °C, 850 W/m²,
    60 % RH, from the saturated hot-soak state."""
    from .calibration.cabin import chamber_climate
    from .chamber import HOT_SOAK_MARGIN_K, crossing_time, load_cabin_data
    from .cosim import RunOptions

    vehicle = _vehicle(args)
    # the pull-down is about the cabin, not the fuel: one pass, without the charge balance
    try:
        options = RunOptions(ac=True, max_ac=True, soak="sun", soak_margin_K=HOT_SOAK_MARGIN_K, charge_balance=False,
                             dt_s=args.dt, tolerance=args.tolerance)
    except (ValueError, TypeError) as exc:
        raise UserError(str(exc)) from exc
    out = _out(args.out)
    data = load_cabin_data()
    climate = chamber_climate(data)
    result = _simulate("PULLDOWN", climate, options, out, "pull-down", vehicle=vehicle)
    end = float(data["calibration"]["targets"]["T_air_pull_down_end"]["value"])
    df = result.timeseries.set_index("time_s")
    result.summary["pulldown_time_s"] = crossing_time(df, "cabin.T_air", end)
    _write(out, {"summary.json": _json_writer(result.summary)})
    print(f"pull-down from {result.summary['cabin_start_C']:.1f} °C (after a {result.summary['soak_hours']:.1f} h "
          f"hot soak) to {end - 273.15:.0f} °C: {result.summary['pulldown_time_s']:.0f} s (paper: about 4300 s)")
    return 0


def cmd_sensitivity(args) -> int:
    """One-at-a-time variations of the hot case's unstated assumptions (soak, fresh air, occupants,
    blower, evaporator set point, initial SoC, duct gain) with a tornado chart against the paper."""
    from .outputs import OutputError
    from .scenarios import ScenarioError
    from .sensitivity import SensitivityError, main
    from .sweep import GridError, SweepError
    from .vehicle import VehicleFileError

    try:
        return main(args)
    except (ScenarioError, SensitivityError, SweepError, GridError, OutputError, VehicleFileError) as exc:
        raise UserError(str(exc)) from exc


def cmd_calibrate(args) -> int:
    """Fit the vehicle's documented unknowns to whole measured traces (docs/calibration.md): the
    cabin from hot soak and pull-down, the battery loop from battery temperatures, the powertrain
    losses from fuel and SoC; writes the calibrated vehicle file, calibration.json and plots, and
    the hot-WLTC cooling penalty with its ± from the fitted covariance."""
    from .calibration.measured import CalibrationError, MeasuredDataError, calibrate, load_base, load_data
    from .calibration.measured.run import ORDER, plot_trace, summary_lines, vehicle_toml

    stages = [s.strip() for s in args.stages.split(",") if s.strip()]
    unknown = [s for s in stages if s not in ORDER]
    if unknown or not stages:
        raise UserError(f"--stages {args.stages}: unknown stage(s) {', '.join(unknown) or '(none)'} "
                        f"(known: {', '.join(ORDER)})")
    if args.workers < 1 or args.passes < 1:
        raise UserError("--workers and --passes must be at least 1")
    try:
        data = load_data(args.data)
        base = load_base(args.vehicle, _fmus(_vehicle(args)))
    except (MeasuredDataError, ValueError, KeyError) as exc:
        raise UserError(str(exc).strip('"')) from None
    out = _out(args.out)
    t0 = time.perf_counter()
    try:
        result = calibrate(base, data, stages, workers=args.workers, priors=not args.no_priors,
                           passes=args.passes, joint=not args.no_joint, with_penalty=not args.no_penalty,
                           intervals=args.intervals,
                           log=lambda text: print(text, file=sys.stderr, flush=True))
    except CalibrationError as exc:
        raise UserError(str(exc)) from None
    result["wall_time_s"] = time.perf_counter() - t0
    predicted = {name: p for stage in result.pop("_predicted").values() for name, p in stage.items()}
    traces = {t.name: t for t in data.traces}
    writers = {f"{Path(name).stem}.png": (lambda path, t=traces[name], p=p: plot_trace(t, p, path))
               for name, p in predicted.items() if p and traces[name].kind != "chamber"}
    writers["vehicle.toml"] = lambda path: path.write_text(vehicle_toml(result, args.vehicle), encoding="utf-8")
    writers["calibration.json"] = _json_writer(result)
    _write(out, writers, last="calibration.json")
    print("\n".join(summary_lines(result)))
    for warning in result["warnings"]:
        print(f"hevcool: warning: {warning}", file=sys.stderr)
    if "penalty" in result:
        p = result["penalty"]
        print(f"hot-WLTC cooling penalty ({p['hot_scenario']} against {p['baseline_scenario']}): "
              f"{p['penalty_l_per_100km']:.3f} ± {p['penalty_stderr_l_per_100km']:.3f} l/100 km "
              f"({p['penalty_percent']:.1f} ± {p['penalty_percent_stderr']:.1f} %); hot fuel "
              f"{p['hot_l_per_100km']:.2f} ± {p['hot_stderr_l_per_100km']:.2f} l/100 km")
    print(f"wrote {out / 'vehicle.toml'}, {out / 'calibration.json'} and {len(writers) - 2} plot(s) "
          f"({result['wall_time_s']:.0f} s, {result['simulations']} simulations)")
    return 0


def cmd_vehicle(args) -> int:
    """Print the complete resolved vehicle as a vehicle file (show), or check a vehicle file (check)."""
    vehicle = _vehicle(args)
    if args.action == "show":
        sys.stdout.write(vehicle.to_markdown() if args.markdown else vehicle.to_toml())
    else:
        print(f"{args.vehicle}: a valid vehicle file ({vehicle.name}, refrigerant {vehicle.refrigerant}, "
              f"sha256 {vehicle.sha256[:12]})")
    return 0


def cmd_optimize(args) -> int:
    """Search the thermal-management strategy (set point and its schedule, blower, evaporator target,
    compressor limit, battery threshold, energy-aware rule) for the cooling fuel against the comfort
    loss (Optuna, multi-objective, on the sweep engine; resumable): optimize.json, best.toml (a
    controller file for run --controller) and front.png."""
    from .optimize import OptimizeError, main
    from .outputs import OutputError
    from .sweep import SweepError

    try:
        return main(args, _write, _out)
    except (OptimizeError, SweepError, OutputError) as exc:
        raise UserError(str(exc)) from None


def _doc(command) -> str:
    return command.__doc__.replace("%", "%%")  # argparse formats help strings with %


def build_parser() -> argparse.ArgumentParser:
    from .numerics import RUN_TOLERANCE

    parser = argparse.ArgumentParser(prog="hevcool", description="Fuel cost of cabin and battery cooling in a hybrid electric vehicle.")
    parser.add_argument("--version", action="version", version=f"hevcool {__version__}")
    parser.add_argument("--debug", action="store_true", help="show tracebacks of errors")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def add_vehicle(p):
        p.add_argument("--vehicle", metavar="FILE", help="vehicle file (docs/vehicle-file.md) over the paper's "
                       "vehicle; `hevcool vehicle show` prints a complete one to start from")

    def add_controller(p):
        p.add_argument("--controller", metavar="FILE", help="controller file: a [controller] table with the keys "
                       "of a vehicle file's [controller] (strategy settings, docs/strategies.md), applied over "
                       "the vehicle's; `hevcool optimize` writes one (best.toml)")

    cabin = commands.add_parser("cabin", help=_doc(cmd_cabin), description=_doc(cmd_cabin))
    cabin.add_argument("--out", default="out/cabin", help="output folder (default: out/cabin)")
    add_vehicle(cabin)
    cabin.set_defaults(func=cmd_cabin)

    def add_scenario(p):
        p.add_argument("--scenario", metavar="NAME", help="named scenario of hevcool/data/scenarios.toml "
                       "(paper-hot, paper-hot-shade, sc03, ...; default: the file's default hot scenario, "
                       "paper-hot); the other options override its settings")
        p.add_argument("--soak", choices=("shade", "sun"), help="start state: shade (cabin and battery at "
                       "the ambient temperature) or sun (parked in the scenario's sun first; without "
                       "--soak-hours until saturation); default: the scenario's")
        p.add_argument("--soak-hours", metavar="H", help="hours of the sun soak, or 'saturation' (cabin "
                       "air and battery within 0.5 K of saturation); default: the scenario's")
        p.add_argument("--fresh-air", metavar="auto|FRACTION", help="intake: auto (recirculation with a "
                       "CO2-driven fresh-air share) or a fixed fresh-air share 0..1; default: the scenario's")
        p.add_argument("--occupants", metavar="N", help="people in the cabin (heat, moisture, CO2); "
                       "default: the scenario's")
        p.add_argument("--climate-control", metavar="automatic|cool_only", help="automatic (the "
                       "compressor also dries the air above 2 °C outside, the heater core reheats) or "
                       "cool_only (the paper's state machine alone); default: the scenario's, else the "
                       "vehicle's")

    def add_numerics(p):
        p.add_argument("--dt", type=float, default=1.0, help="communication step in s (default 1)")
        p.add_argument("--tolerance", type=float, default=RUN_TOLERANCE,
                       help=f"relative tolerance of the FMUs' CVODE (default {RUN_TOLERANCE:g})")

    run = commands.add_parser("run", help=_doc(cmd_run), description=_doc(cmd_run))
    run.add_argument("--cycle", default="WLTC", help="NEDC, WLTC, PULLDOWN or a CSV file (time in s, speed in km/h)")
    run.add_argument("--ambient", type=float, help="ambient temperature in °C (default: the scenario's, 35)")
    run.add_argument("--solar", type=float, help="solar irradiance in W/m² (default: the scenario's, 800)")
    run.add_argument("--rh", type=float, help="relative humidity in %% (default: the scenario's, 40)")
    run.add_argument("--ac", choices=("on", "off"), help="air conditioning (default: the scenario's, on)")
    add_scenario(run)
    add_vehicle(run)
    add_controller(run)
    run.add_argument("--out", default="out/run", help="output folder (default out/run)")
    add_numerics(run)
    run.set_defaults(func=cmd_run)

    compare = commands.add_parser("compare", help=_doc(cmd_compare), description=_doc(cmd_compare))
    compare.add_argument("--cycle", default="WLTC", help="NEDC, WLTC or a CSV file (default WLTC)")
    compare.add_argument("--out", default="out/compare", help="output folder (default out/compare)")
    add_scenario(compare)
    add_vehicle(compare)
    add_controller(compare)
    add_numerics(compare)
    compare.set_defaults(func=cmd_compare)

    pulldown = commands.add_parser("pulldown", help=_doc(cmd_pulldown), description=_doc(cmd_pulldown))
    pulldown.add_argument("--out", default="out/pulldown", help="output folder (default out/pulldown)")
    add_vehicle(pulldown)
    add_numerics(pulldown)
    pulldown.set_defaults(func=cmd_pulldown)

    vehicle = commands.add_parser("vehicle", help=_doc(cmd_vehicle), description=_doc(cmd_vehicle))
    actions = vehicle.add_subparsers(dest="action", required=True, metavar="ACTION")
    show = actions.add_parser("show", help="print the resolved vehicle (every key, units in comments) as a "
                              "vehicle file: `hevcool vehicle show > my.toml`")
    add_vehicle(show)
    show.add_argument("--markdown", action="store_true", help="print every key as Markdown tables (key, value, "
                      "unit, source) instead, as in docs/vehicle-file.md")
    check = actions.add_parser("check", help="validate a vehicle file (exit 1 with the first problem)")
    check.add_argument("vehicle", metavar="FILE", help="the vehicle file")
    vehicle.set_defaults(func=cmd_vehicle)

    sensitivity = commands.add_parser("sensitivity", help=_doc(cmd_sensitivity), description=_doc(cmd_sensitivity))
    from .sensitivity import add_arguments

    add_arguments(sensitivity)
    sensitivity.set_defaults(func=cmd_sensitivity)

    optimize = commands.add_parser("optimize", help=_doc(cmd_optimize), description=_doc(cmd_optimize))
    from .optimize import add_arguments as add_optimize_arguments

    add_optimize_arguments(optimize)
    optimize.set_defaults(func=cmd_optimize)
    calibrate = commands.add_parser("calibrate", help=_doc(cmd_calibrate), description=_doc(cmd_calibrate))
    calibrate.add_argument("--vehicle", metavar="FILE", help="the vehicle file to start from (docs/vehicle-file.md; "
                           "default: the paper's vehicle)")
    calibrate.add_argument("--data", required=True, metavar="DIR", help="folder of measured traces and tests.toml")
    calibrate.add_argument("--out", default="out/calibrate", help="output folder (default out/calibrate)")
    calibrate.add_argument("--stages", default="cabin,battery,powertrain", help="stages to fit, in this order "
                           "(default cabin,battery,powertrain; those without data are skipped)")
    calibrate.add_argument("--workers", type=int, default=2, help="simulation processes (default 2)")
    calibrate.add_argument("--passes", type=int, default=2, help="passes over the thermal and powertrain fits "
                           "(default 2)")
    calibrate.add_argument("--no-joint", action="store_true", help="fit cabin and battery one after the other "
                           "instead of jointly")
    calibrate.add_argument("--no-priors", action="store_true", help="fit without the weak priors")
    calibrate.add_argument("--no-penalty", action="store_true", help="skip the hot-WLTC penalty and its ±")
    calibrate.add_argument("--intervals", choices=("auto", "secant", "linear"), default="auto",
                           help="the Jacobian of the intervals: secant (central differences across the intervals, "
                                "which the jumps of the traces at controller events do not dominate), linear (the "
                                "solver's own), auto (default: secant for traces, linear for scalar targets alone)")
    calibrate.set_defaults(func=cmd_calibrate)

    sweep = commands.add_parser("sweep", add_help=False, help="Run a grid of climates, cycles and vehicle variants "
                                "(serially, in local processes or on Dask); see `hevcool sweep --help`.")
    sweep.set_defaults(func=None)  # dispatched in main(): the sweep command parses its own options
    annual = commands.add_parser("annual", add_help=False, help="The year's cooling fuel for a place from a "
                                 "TMY3 or EPW weather file; see `hevcool annual --help`.")
    annual.set_defaults(func=None)  # dispatched in main(), as sweep
    return parser


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """hevcool's own warnings as one line, ``hevcool: warning: ...``."""
    from .cycles import CycleWarning

    if issubclass(category, CycleWarning):
        print(f"hevcool: warning: {message}", file=sys.stderr)
    else:
        sys.stderr.write(warnings.formatwarning(message, category, filename, lineno, line))


def _closed_stdout() -> int:
    """Standard output went into a pipe that was closed (``hevcool ... | head -1``): one line on
    stderr, and stdout pointed at /dev/null so that Python's final flush does not fail again."""
    import os

    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (OSError, ValueError):
        pass
    try:
        print("hevcool: standard output was closed before all was printed (broken pipe)", file=sys.stderr)
    except OSError:
        pass
    return 141                                      # 128 + SIGPIPE, as a shell reports it


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    debug = "--debug" in argv
    try:
        with _SIGNALS.installed():                  # SIGTERM and Ctrl-C from the start on
            try:
                return _main(argv)
            finally:
                sys.stdout.flush()                  # a closed pipe shows here at the latest
    except BrokenPipeError:
        if debug:
            raise
        return _closed_stdout()
    except Interrupted as exc:                      # before a command took over, e.g. importing
        if debug:
            raise
        print(f"hevcool: interrupted by {exc.name}", file=sys.stderr)
        return exc.exit_code


def _main(argv: list) -> int:
    if argv[:1] == ["sweep"]:
        from .sweep import main as sweep_main

        _SIGNALS.check()  # a signal whose raise was swallowed during the imports
        return sweep_main(argv[1:])
    if argv[:1] == ["annual"]:
        from .annual.cli import main as annual_main

        _SIGNALS.check()
        return annual_main(argv[1:])
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        with _SIGNALS.installed(), warnings.catch_warnings():
            warnings.showwarning = _show_warning
            _SIGNALS.check()  # a signal whose raise was swallowed during the imports
            return args.func(args)
    except Interrupted as exc:
        if args.debug:
            raise
        print(f"hevcool: {exc.where or 'interrupted by ' + exc.name}", file=sys.stderr)
        return exc.exit_code
    except Exception as exc:
        from .fmu_builder import BuildError
        from .cycles import CycleError
        from .fmu import FMUError

        if args.debug or not isinstance(exc, (UserError, BuildError, FMUError, CycleError, KeyError,
                                              FileNotFoundError)):
            raise
        print(f"hevcool: error: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
