"""``hevcool optimize``: thermal-management strategies at equal comfort (Optuna, multi-objective).

Searches the strategy settings of the thermal controller (:data:`SPACE`: the cabin set point and
its schedule over the trip, the blower's maximum flow, the evaporator target, the compressor
speed limit, the battery-cooling threshold and the energy-aware rule) for two objectives, both
minimised:

* **cooling fuel**: the run's charge-balanced fuel (``fuel_l_per_100km_soc_corrected``) less that
  of the same cycle, scenario and vehicle with the A/C off (one reference run), l/100 km;
* **comfort loss**: the run's ``comfort.ppd_minutes``, the time integral of the PPD above 10 %
  (ISO 7730 category B), %·min (:mod:`hevcool.comfort`); or, with ``--comfort
  t_eq_degree_minutes``, the equivalent temperature's K·min outside its neutral band.

Trials run on the sweep engine (:func:`hevcool.sweep.run_sweep`, local processes), a batch of
``--batch`` trials at a time (``study.ask`` ... ``study.tell``). The study lives in an Optuna
journal in the output folder (``optuna.journal``) and every finished case in the sweep's records
(``DIR/trials/cases``), so a run of the same command after an interruption resumes: trials that
were asked but not told are evaluated again (from their records if they had finished). The first
trial is the default strategy (the vehicle's own controller settings), the next ones the named
strategies (:data:`NAMED_STRATEGIES`, the controller files of ``strategies/``); the sampler takes
over from there.

Outputs (written atomically): ``optimize.json`` (settings, every trial with its parameters and
both objectives, the Pareto front, the default and the best), ``best.toml`` (the trial with the
least cooling fuel at no more comfort loss than the default, as a controller file for
``hevcool run --controller``) and ``front.png`` (the trials, the front, the default marked).
"""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

__all__ = ["OptimizeError", "SPACE", "Dimension", "add_arguments", "controller_values", "main", "pareto_front"]

STUDY_NAME = "hevcool-optimize"
CASE_FUNCTION = "hevcool.cosim:run_case"
FUEL = "fuel_l_per_100km_soc_corrected"
#: the comfort-loss objectives a user may choose (--comfort): summary key -> what it is
COMFORT_METRICS = {
    "ppd_minutes": "comfort.ppd_minutes: time integral of the PPD above 10 % (ISO 7730 category B), %-min",
    "t_eq_degree_minutes": "comfort.t_eq_degree_minutes: time integral of the equivalent temperature's distance "
                           "from its neutral band (|PMV| <= 0.5 in still air), K-min",
}
_UNIT = {"ppd_minutes": "PPD-min above 10 %", "t_eq_degree_minutes": "K-min outside the t_eq band"}
#: decimals the controller values are rounded to (the exact values are written to best.toml)
_DECIMALS = 6


class OptimizeError(ValueError):
    """A bad option or output folder (one line naming which)."""


@dataclass(frozen=True)
class Dimension:
    """One searched setting: its name in the study, range (file units of the vehicle file's
    ``[controller]``) and the default strategy's value."""

    name: str
    low: float
    high: float
    step: float
    default: float
    unit: str
    what: str


#: the searched strategy settings (file units) on a grid of ``step``, so that the sampler can reach the
#: ends of each range, where the default's blower, compressor and rule limits sit (a continuous
#: sampler never draws them exactly); controller_values maps them to [controller] keys
SPACE = (
    Dimension("T_cabin_set", 294.65, 298.65, 0.25, 295.65, "K", "cabin set point (21.5-25.5 C); the band "
              "T_cabin_low/T_cabin_high is 0.5 K either side, as the default 22-23 C"),
    Dimension("setpoint_start_offset", -2.0, 4.0, 0.5, 0.0, "K", "set-point schedule: T_cabin_set_start - T_cabin_set"),
    Dimension("setpoint_ramp_s", 120.0, 1800.0, 60.0, 600.0, "s", "set-point schedule: relaxation time"),
    Dimension("blower_mass_flow_max", 0.06, 0.14, 0.01, 0.14, "kg/s", "blower policy: maximum blower flow"),
    Dimension("T_evaporator_min", 276.15, 283.15, 0.5, 278.15, "K", "evaporator target (3-10 C)"),
    Dimension("compressor_speed_max", 4000.0, 8600.0, 200.0, 8600.0, "rpm", "compressor speed limit"),
    Dimension("T_battery_high", 305.15, 311.15, 0.5, 308.15, "K", "battery cooling on above (the off "
              "threshold T_battery_low is 5 K lower, as the default 30-35 C)"),
    Dimension("energy_shift_cheap", 0.0, 2.0, 0.25, 0.0, "K", "energy-aware rule: band lowered while electricity is cheap"),
    Dimension("energy_shift_dear", 0.0, 2.0, 0.25, 0.0, "K", "energy-aware rule: band raised while it is dear"),
    Dimension("energy_dear_speed_fraction", 0.3, 1.0, 0.1, 1.0, "1", "energy-aware rule: speed limit while dear"),
)
_SPACE = {d.name: d for d in SPACE}
_DEFAULTS = {d.name: d.default for d in SPACE}

#: named strategies (the controller files of ``strategies/``, docs/strategies.md), the study's first
#: trials after the default: settings of :data:`SPACE` that differ from the default
NAMED_STRATEGIES = {
    "warm-24C": {"T_cabin_set": 297.15},
    "energy-aware": {"energy_shift_cheap": 1.0, "energy_shift_dear": 1.0},
    "soft-start": {"setpoint_start_offset": 3.0, "setpoint_ramp_s": 600.0},
    "eco-compressor": {"compressor_speed_max": 6000.0, "blower_mass_flow_max": 0.10},
}


def _r(x: float) -> float:
    return float(round(x, _DECIMALS))


def controller_values(params: dict[str, float]) -> dict[str, float]:
    """The ``[controller]`` values (file units) of a trial's parameters."""
    p = {d.name: float(params.get(d.name, d.default)) for d in SPACE}
    setp = _r(p["T_cabin_set"])
    high_b = _r(p["T_battery_high"])
    return {
        "T_cabin_low": _r(setp - 0.5), "T_cabin_high": _r(setp + 0.5), "T_cabin_set": setp,
        "T_cabin_set_start": _r(setp + p["setpoint_start_offset"]), "setpoint_ramp_s": _r(p["setpoint_ramp_s"]),
        "blower_mass_flow_max": _r(p["blower_mass_flow_max"]), "T_evaporator_min": _r(p["T_evaporator_min"]),
        "compressor_speed_max": _r(p["compressor_speed_max"]),
        "T_battery_low": _r(high_b - 5.0), "T_battery_high": high_b,
        "energy_shift_cheap": _r(p["energy_shift_cheap"]), "energy_shift_dear": _r(p["energy_shift_dear"]),
        "energy_dear_speed_fraction": _r(p["energy_dear_speed_fraction"]),
    }


def pareto_front(points: dict[int, tuple[float, float]]) -> list[int]:
    """The keys of the non-dominated points (both coordinates minimised), by the first coordinate."""
    front = [k for k, (a, b) in points.items()
             if not any((a2 <= a and b2 <= b) and (a2 < a or b2 < b) for k2, (a2, b2) in points.items() if k2 != k)]
    return sorted(front, key=lambda k: points[k])


# --- options ---------------------------------------------------------------------------------------

def add_arguments(p) -> None:
    p.add_argument("--cycle", required=True, help="NEDC, WLTC, UDDS, HWFET or a cycle CSV (time in s, speed in km/h)")
    p.add_argument("--scenario", metavar="NAME", help="scenario of scenarios.toml (default: the default hot one)")
    p.add_argument("--vehicle", metavar="FILE", help="vehicle file over the paper's vehicle")
    p.add_argument("--budget", required=True, metavar="N", help="number of trials in all (the first is the "
                   "default strategy); a resumed optimisation runs the trials still missing")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (the study, the trial records, "
                   "optimize.json, best.toml, front.png); run the same command again to resume")
    p.add_argument("--workers", default="2", metavar="N", help="local worker processes (default 2)")
    p.add_argument("--batch", metavar="N", help="trials asked per generation (default: twice the workers)")
    p.add_argument("--sampler", default="tpe", choices=("tpe", "nsga2"), help="Optuna sampler: tpe (multi-"
                   "objective TPE, the default: few trials) or nsga2 (NSGA-II)")
    p.add_argument("--seed", default="0", metavar="N", help="seed of the sampler (default 0)")
    p.add_argument("--comfort", default="ppd_minutes", choices=tuple(COMFORT_METRICS), help="the comfort loss: "
                   "ppd_minutes (PPD above 10 %%, %%-min; default) or t_eq_degree_minutes (equivalent temperature "
                   "outside its neutral band, K-min)")
    p.add_argument("--front", action="store_true", help="search the whole Pareto front: without it the sampler "
                   "treats a comfort loss above the default strategy's as infeasible (Optuna constraints), which "
                   "concentrates the trials where best.toml is chosen")
    p.add_argument("--quiet", action="store_true", help="no progress lines")


def _whole(option: str, text: str, low: int) -> int:
    try:
        value = int(str(text))
    except ValueError:
        raise OptimizeError(f"{option}: value {text!r} is not a whole number") from None
    if value < low:
        raise OptimizeError(f"{option}: value {text!r} must be at least {low}")
    return value


@dataclass(frozen=True)
class Settings:
    cycle: str
    scenario: str
    vehicle_keys: dict
    budget: int
    workers: int
    batch: int
    sampler: str
    seed: int
    comfort: str = "ppd_minutes"
    constrained: bool = True

    @property
    def comfort_key(self) -> str:
        return f"comfort.{self.comfort}"

    def identity(self) -> dict:
        """What a resumed optimisation must share with the one in the folder."""
        return {"cycle": self.cycle, "scenario": self.scenario, **self.vehicle_keys, "sampler": self.sampler,
                "seed": self.seed, "comfort": self.comfort,
                "constrained": self.constrained, "space": {d.name: [d.low, d.high, d.step] for d in SPACE}}


def _settings(args) -> Settings:
    from .cycles import CycleError, load_cycle
    from .scenarios import ScenarioError, get_scenario
    from .cases import vehicle_case_keys
    from .vehicle import VehicleFileError

    budget = _whole("--budget", args.budget, 2)
    workers = _whole("--workers", args.workers, 1)
    batch = _whole("--batch", args.batch, 1) if args.batch is not None else 2 * workers
    seed = _whole("--seed", args.seed, 0)
    try:
        scenario = get_scenario(args.scenario)
    except ScenarioError as exc:
        raise OptimizeError(f"--scenario: {exc}") from None
    cycle = args.cycle
    try:
        load_cycle(cycle)
    except (CycleError, FileNotFoundError, ValueError) as exc:
        raise OptimizeError(f"--cycle: {exc}") from None
    if Path(cycle).suffix.lower() == ".csv" or Path(cycle).exists():
        cycle = str(Path(cycle).resolve())
    try:
        vehicle_keys = vehicle_case_keys(args.vehicle) if args.vehicle else {}
    except VehicleFileError as exc:
        raise OptimizeError(str(exc)) from None
    return Settings(cycle, scenario.name, vehicle_keys, budget, workers, batch, args.sampler, seed,
                    getattr(args, "comfort", "ppd_minutes"), not getattr(args, "front", False))


# --- the study ---------------------------------------------------------------------------------------

def _study(folder: Path, settings: Settings):
    import optuna
    from optuna.storages import JournalStorage
    from optuna.storages.journal import JournalFileBackend

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    marker = folder / "optimize-settings.json"
    identity = json.loads(json.dumps(settings.identity()))
    if marker.exists():
        try:
            before = json.loads(marker.read_text(encoding="utf-8"))
        except (OSError, ValueError) as exc:
            raise OptimizeError(f"--out {folder}: unreadable {marker.name} ({exc}); use another folder") from None
        if before != identity:
            changed = sorted(k for k in set(before) | set(identity) if before.get(k) != identity.get(k))
            raise OptimizeError(f"--out {folder} holds an optimisation with other settings ({', '.join(changed)} "
                                f"differ); use another folder or the same options to resume")
    else:
        from .outputs import write_files

        write_files(folder, {marker.name: lambda p: p.write_text(json.dumps(identity, indent=1), encoding="utf-8")})
    constraints = _comfort_constraint if settings.constrained else None
    if settings.sampler == "tpe":
        sampler = optuna.samplers.TPESampler(seed=settings.seed, multivariate=True, constant_liar=True,
                                             n_startup_trials=min(10, max(settings.budget // 3, 2)),
                                             constraints_func=constraints)
    else:
        sampler = optuna.samplers.NSGAIISampler(seed=settings.seed, population_size=max(settings.batch, 4),
                                                constraints_func=constraints)
    storage = JournalStorage(JournalFileBackend(str(folder / "optuna.journal")))
    study = optuna.create_study(study_name=STUDY_NAME, storage=storage, load_if_exists=True,
                                directions=["minimize", "minimize"], sampler=sampler)
    return study


#: user attribute of a trial: its comfort loss less the default strategy's (> 0: infeasible)
_EXCESS = "comfort_excess_over_default"


def _comfort_constraint(trial) -> list[float]:
    return [float(trial.user_attrs.get(_EXCESS, 0.0))]


def _distributions():
    from optuna.distributions import FloatDistribution

    return {d.name: FloatDistribution(d.low, d.high, step=d.step) for d in SPACE}


def _case(settings: Settings, values: dict | None, ac_off: bool = False) -> dict:
    case = {"cycle": settings.cycle, "scenario": settings.scenario, **settings.vehicle_keys}
    if ac_off:
        case["ac"] = "off"
    for key, value in (values or {}).items():
        case[f"vehicle.controller.{key}"] = value
    return case


def _evaluate(cases: list[dict], folder: Path, settings: Settings, progress: Callable | None):
    from .sweep import run_sweep

    result = run_sweep(cases, folder / "trials", executor="processes", workers=min(settings.workers, len(cases)),
                       case_function=CASE_FUNCTION, plots=False, progress=progress)
    return result.table.to_dict("records")


def _objectives(row: dict, reference_fuel: float, comfort_key: str) -> tuple[float, float] | None:
    if row.get("status") != "ok":
        return None
    fuel, comfort = row.get(FUEL), row.get(comfort_key)
    if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in (fuel, comfort)):
        return None
    return float(fuel) - reference_fuel, float(comfort)


def _number(value):
    return float(value) if isinstance(value, (int, float)) and math.isfinite(value) else None


def run(settings: Settings, folder: Path, log: Callable[[str], None]) -> dict:
    """Run (or resume) the optimisation; returns the content of optimize.json."""
    from optuna.trial import TrialState

    study = _study(folder, settings)
    distributions = _distributions()
    defaults = {d.name: d.default for d in SPACE}
    reference = None
    default_loss = None

    def finished() -> int:
        return sum(t.state in (TrialState.COMPLETE, TrialState.FAIL) for t in study.get_trials(deepcopy=False))

    n_done = finished()
    if n_done:
        log(f"resuming: {n_done} of {settings.budget} trials done in {folder}")
    if not study.get_trials(deepcopy=False):
        study.enqueue_trial(defaults)  # trial 0: the default strategy, then the named ones
        for named in NAMED_STRATEGIES.values():
            study.enqueue_trial({**defaults, **named})
    while True:
        # trials asked before an interruption and never told come first (their records may exist)
        running = [t for t in study.get_trials(deepcopy=False) if t.state == TrialState.RUNNING]
        batch: list[tuple[int, dict]] = [(t.number, dict(t.params)) for t in running]
        room = settings.budget - finished() - len(batch)
        while room > 0 and len(batch) < settings.batch:
            trial = study.ask(distributions)
            batch.append((trial.number, dict(trial.params)))
            room -= 1
        cases = ([_case(settings, None, ac_off=True)] if reference is None else []) + \
            [_case(settings, controller_values(p)) for _, p in batch]
        if not cases:
            break

        def progress(done, n, record):
            status = record["status"]
            tail = f"{record['wall_time_s']:.1f} s" if status == "ok" else record["error"]
            log(f"case {done}/{n} of this batch ({record['case_id']}) {status}: {tail}")

        table = _evaluate(cases, folder, settings, progress)
        if reference is None:
            ref_row = table.pop(0)
            if ref_row.get("status") != "ok" or _number(ref_row.get(FUEL)) is None:
                raise OptimizeError(f"the reference run with the A/C off failed: {ref_row.get('error')}")
            reference = float(ref_row[FUEL])
        results = {number: _objectives(row, reference, settings.comfort_key) for (number, _), row in zip(batch, table)}
        if default_loss is None:
            zero = [t for t in study.get_trials(deepcopy=False) if t.number == 0 and t.state == TrialState.COMPLETE]
            default_loss = zero[0].values[1] if zero else (results[0][1] if results.get(0) else None)
        for (number, params), row in zip(batch, table):
            values = results[number]
            if values is not None and default_loss is not None:
                study._storage.set_trial_user_attr(study.trials[number]._trial_id, _EXCESS, values[1] - default_loss)
            if values is None:
                study.tell(number, state=TrialState.FAIL, skip_if_finished=True)
                log(f"trial {number}: failed: {row.get('error')}")
            else:
                study.tell(number, list(values), skip_if_finished=True)
                log(f"trial {number} ({finished()}/{settings.budget}): cooling fuel {values[0]:+.3f} l/100 km, "
                    f"comfort loss {values[1]:.1f} ({settings.comfort})")
    return _report(study, settings, reference, folder, log)


def _report(study, settings: Settings, reference: float, folder: Path, log) -> dict:
    from optuna.trial import TrialState

    from .sweep.grid import case_id

    trials = []
    points = {}
    for t in study.get_trials(deepcopy=False):
        values = controller_values(t.params) if t.params else None
        named = [name for name, p in NAMED_STRATEGIES.items() if dict(t.params) == {**_DEFAULTS, **p}]
        entry = {"number": t.number, "state": t.state.name, "strategy": "default" if t.params == _DEFAULTS else
                 (named[0] if named else "searched"), "params": dict(t.params), "controller": values}
        if t.state == TrialState.COMPLETE:
            entry["objectives"] = {"cooling_fuel_l_per_100km": t.values[0], "comfort_loss": t.values[1]}
            points[t.number] = (t.values[0], t.values[1])
            entry["case_id"] = case_id(_case(settings, values))
        trials.append(entry)
    if 0 not in points:
        raise OptimizeError("the default strategy (trial 0) has no result; run again to retry it")
    front = pareto_front(points)
    default = points[0]
    eligible = [n for n, (fuel, comfort) in points.items() if comfort <= default[1]]
    best = min(eligible, key=lambda n: (points[n][0], points[n][1], n))
    by_number = {t["number"]: t for t in trials}
    best_entry = by_number[best]
    records = folder / "trials" / "cases"
    extra = {}
    for name, n in (("default", 0), ("best", best)):
        path = records / f"{by_number[n]['case_id']}.json"
        try:
            summary = json.loads(path.read_text(encoding="utf-8")).get("summary", {})
        except (OSError, ValueError):
            summary = {}
        extra[name] = {k: summary.get(k) for k in (FUEL, "comfort.ppd_minutes", "comfort.t_eq_degree_minutes",
                                                    "comfort.time_to_comfort_s", "comfort.pmv_end",
                                                    "compressor_electric_kWh", "cabin_final_C")}
    return {
        "settings": {"cycle": settings.cycle, "scenario": settings.scenario, **settings.vehicle_keys,
                     "budget": settings.budget, "workers": settings.workers, "batch": settings.batch,
                     "sampler": settings.sampler, "seed": settings.seed, "comfort": settings.comfort},
        "objectives": {
            "cooling_fuel_l_per_100km": f"{FUEL} of the trial less that of the same cycle, scenario and vehicle "
                                        f"with the A/C off ({reference:.4f} l/100 km)",
            "comfort_loss": COMFORT_METRICS[settings.comfort] + " (hevcool.comfort)"},
        "space": [{"name": d.name, "low": d.low, "high": d.high, "step": d.step, "default": d.default, "unit": d.unit,
                   "what": d.what} for d in SPACE],
        "reference_ac_off_fuel_l_per_100km": reference,
        "n_trials": len(trials),
        "n_complete": len(points),
        "default": {"trial": 0, "cooling_fuel_l_per_100km": default[0], "comfort_loss": default[1],
                    "summary": extra["default"]},
        "best": {"trial": best, "criterion": "least cooling fuel among the trials with a comfort loss no larger "
                                              "than the default's", "cooling_fuel_l_per_100km": points[best][0],
                 "comfort_loss": points[best][1], "cooling_fuel_saved_l_per_100km": default[0] - points[best][0],
                 "controller": best_entry["controller"], "case_id": best_entry["case_id"], "summary": extra["best"]},
        "pareto_front": [{"trial": n, "cooling_fuel_l_per_100km": points[n][0], "comfort_loss": points[n][1]}
                         for n in front],
        "trials": trials,
    }


def _best_toml(report: dict, command: str) -> str:
    from .vehicle import controller_file_text

    best = report["best"]
    s = report["settings"]
    header = (f"hevcool controller file: the best strategy of `hevcool optimize` (trial {best['trial']})\n"
              f"{best['criterion']}: cooling fuel {best['cooling_fuel_l_per_100km']:+.4f} l/100 km "
              f"(default {report['default']['cooling_fuel_l_per_100km']:+.4f}), comfort loss "
              f"{best['comfort_loss']:.1f} {_UNIT[s['comfort']]} (default {report['default']['comfort_loss']:.1f})\n"
              f"cycle {s['cycle']}, scenario {s['scenario']}, vehicle {s.get('vehicle_file') or 'the paper vehicle'}\n"
              f"{command}\nRun it with: hevcool run --cycle ... --scenario {s['scenario']} --controller best.toml")
    sources = {k: f"hevcool optimize trial {best['trial']} ({s['cycle']}, {s['scenario']})" for k in best["controller"]}
    return controller_file_text(best["controller"], header, sources)


def _plot(report: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    done = [t for t in report["trials"] if "objectives" in t]
    fig, ax = plt.subplots(figsize=(7, 5))
    ax.scatter([t["objectives"]["comfort_loss"] for t in done],
               [t["objectives"]["cooling_fuel_l_per_100km"] for t in done], s=18, c="0.6", label="trials")
    front = report["pareto_front"]
    ax.plot([p["comfort_loss"] for p in front], [p["cooling_fuel_l_per_100km"] for p in front], "o-",
            c="tab:blue", label="Pareto front")
    d, b = report["default"], report["best"]
    ax.scatter([d["comfort_loss"]], [d["cooling_fuel_l_per_100km"]], marker="*", s=220, c="tab:red",
               zorder=5, label="default strategy")
    ax.scatter([b["comfort_loss"]], [b["cooling_fuel_l_per_100km"]], marker="D", s=70, facecolors="none",
               edgecolors="k", zorder=6, label=f"best.toml (trial {b['trial']})")
    ax.set_xlabel(f"comfort loss, {report['settings']['comfort']} ({_UNIT[report['settings']['comfort']]})")
    ax.set_ylabel("cooling fuel, l/100 km (against the A/C off)")
    s = report["settings"]
    ax.set_title(f"hevcool optimize: {Path(s['cycle']).name}, {s['scenario']}, {report['n_complete']} trials")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(args, write: Callable[[Path, dict], None], check_folder: Callable[[Any], Path]) -> int:
    """``hevcool optimize`` (called by :mod:`hevcool.cli`, which passes its atomic writer)."""
    settings = _settings(args)
    folder = check_folder(args.out)
    log = (lambda text: None) if args.quiet else (lambda text: print(f"hevcool optimize: {text}", file=sys.stderr,
                                                                     flush=True))
    report = run(settings, folder, log)
    command = "hevcool optimize " + " ".join(sys.argv[2:]) if sys.argv[1:2] == ["optimize"] else "hevcool optimize"
    from .outputs import json_text

    text = json_text(report)
    toml = _best_toml(report, command)
    write(folder, {"best.toml": lambda p: p.write_text(toml, encoding="utf-8"),
                   "front.png": lambda p: _plot(report, p),
                   "optimize.json": lambda p: p.write_text(text, encoding="utf-8")})
    b, d = report["best"], report["default"]
    unit = _UNIT[settings.comfort]
    print(f"{report['n_complete']} trials: default cooling fuel {d['cooling_fuel_l_per_100km']:+.3f} l/100 km at "
          f"{d['comfort_loss']:.1f} {unit}; best at no worse comfort: trial {b['trial']}, "
          f"{b['cooling_fuel_l_per_100km']:+.3f} l/100 km ({b['cooling_fuel_saved_l_per_100km']:+.3f} saved) at "
          f"{b['comfort_loss']:.1f} {unit}; Pareto front of {len(report['pareto_front'])}")
    print(f"wrote {folder / 'optimize.json'}, {folder / 'best.toml'} and {folder / 'front.png'}")
    return 0
