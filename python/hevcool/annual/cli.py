"""``hevcool annual``: the command line of the annual method (``main(argv)`` returns the exit code).

Exit status: 0 done and the interpolation check passed, 1 done but the check failed or a run
failed (the outputs say which, ``complete`` false), 2 invalid input (nothing was run), 130
interrupted (the finished runs are kept; a re-run with the same ``--out`` resumes).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from ..sweep import CaseFunctionError, GridError, SweepError
from ..sweep.executors import EXECUTORS

__all__ = ["build_parser", "main"]


def _hours(text: str) -> tuple[int, ...]:
    try:
        return tuple(int(h) for h in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: give whole hours 0..23, e.g. 8,17") from None


def _fresh_air(text: str) -> float | None:
    if text == "auto":
        return None
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: give 'auto' or a share 0..1") from None


def build_parser() -> argparse.ArgumentParser:
    from .method import GridSpec
    from .trips import DEFAULT_START_HOURS

    d = GridSpec()
    p = argparse.ArgumentParser(
        prog="hevcool annual",
        description="The year's cooling fuel for a place: trips on a daily routine through the "
                    "hours of a TMY3 or EPW weather file, each trip's cooling penalty (A/C after a "
                    "sun soak minus the A/C-off baseline) interpolated from a grid of co-simulations "
                    "and checked against direct runs. Writes annual.json, trips.csv and annual.png.",
        epilog="Exit status: 0 done, 1 the interpolation check failed or a run failed, 2 invalid "
               "input, 130 interrupted (a re-run with the same --out resumes).")
    w = p.add_argument_group("weather and trips")
    w.add_argument("--weather", metavar="FILE",
                   help="TMY3 (.csv) or EPW file (default: pvlib's TMY3 of Greensboro, NC)")
    w.add_argument("--vehicle", metavar="FILE", help="vehicle file (docs/vehicle-file.md) over the paper's "
                   "vehicle")
    w.add_argument("--controller", metavar="FILE", help="controller file (docs/strategies.md) over the "
                   "vehicle's controller settings, e.g. a named strategy of strategies/")
    w.add_argument("--cycle", default="WLTC", help="trip cycle: NEDC, WLTC or a CSV file (default WLTC)")
    w.add_argument("--km-per-year", type=float, default=15000.0, help="annual distance in km (default 15000)")
    w.add_argument("--trip-hours", type=_hours, default=DEFAULT_START_HOURS, metavar="LIST",
                   help="trip start hours, local standard time (default "
                        f"{','.join(str(h) for h in DEFAULT_START_HOURS)}: a morning and an evening commute)")
    s = p.add_argument_group("scenario")
    s.add_argument("--soak", choices=("sun", "shade"), default="sun",
                   help="before a trip the car stood in the hour's sun (default) or in the shade")
    s.add_argument("--soak-hours", type=float, metavar="H",
                   help="parked time before a trip, h (default: until cabin and battery saturate)")
    s.add_argument("--occupants", type=float, default=1.0, help="people in the car (default 1)")
    s.add_argument("--fresh-air", type=_fresh_air, default=None, metavar="auto|SHARE",
                   help="fresh-air share of the vent air, 0..1 (default auto)")
    s.add_argument("--dt", type=float, default=1.0, help="communication step in s (default 1)")
    s.add_argument("--tolerance", type=float, default=1e-4,
                   help="relative tolerance of the FMUs' CVODE (default 1e-4)")
    g = p.add_argument_group("grid and check")
    g.add_argument("--ac-min-ambient", type=float, default=d.ac_min_ambient_C, metavar="C",
                   help="below this ambient (°C) the A/C is locked out: the trip costs the baseline only "
                        "(default: the lock-out of the vehicle's climate control, 2 °C)")
    g.add_argument("--ambient-step", type=float, default=d.ambient_step_K, metavar="K",
                   help=f"ambient grid step, K (default {d.ambient_step_K:g})")
    g.add_argument("--solar-step", type=float, default=d.solar_step_W_m2, metavar="W_M2",
                   help=f"irradiance grid step, W/m² (default {d.solar_step_W_m2:g})")
    g.add_argument("--rh-step", type=float, default=d.rh_step_percent, metavar="PERCENT",
                   help=f"humidity grid step, %% (default {d.rh_step_percent:g})")
    g.add_argument("--check-trips", type=int, default=d.check_trips, metavar="N",
                   help=f"trips run directly to check the interpolation (default {d.check_trips})")
    r = p.add_argument_group("running")
    r.add_argument("--out", metavar="DIR", default="out/annual", help="output folder (default out/annual)")
    r.add_argument("--executor", choices=EXECUTORS, default=None,
                   help="processes (default), serial, or dask (default with --scheduler)")
    r.add_argument("--scheduler", metavar="ADDRESS",
                   help="Dask: 'local' for a LocalCluster, or a scheduler address such as tcp://host:8786")
    r.add_argument("--workers", metavar="N", type=int, help="local processes or LocalCluster workers")
    r.add_argument("--no-resume", action="store_true", help="run every case again")
    r.add_argument("--debug", action="store_true", help="show tracebacks of errors")
    return p


class _Bar:
    """A tqdm progress bar per phase on stderr (tqdm leaves it out when stderr is no terminal)."""

    def __init__(self):
        self.bar, self.phase = None, None

    def __call__(self, phase: str, done: int, total: int) -> None:
        from tqdm import tqdm

        if phase != self.phase:
            self.close()
            self.phase = phase
            self.bar = tqdm(total=total, desc=f"annual {phase}", unit="run", disable=None, file=sys.stderr)
        if self.bar is not None:
            self.bar.update(done - self.bar.n)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None


def _inputs(args):
    from .method import GridSpec, Scenario

    if args.workers is not None and args.workers < 1:
        raise ValueError(f"--workers {args.workers} must be a whole number of at least 1")
    from .trips import TripPattern
    from .weather import default_weather_file, read_weather

    pattern = TripPattern(args.km_per_year, args.trip_hours, args.cycle)
    scenario = Scenario(cycle=args.cycle, soak=args.soak, soak_hours=args.soak_hours,
                        occupants=args.occupants, fresh_air=args.fresh_air, dt_s=args.dt,
                        tolerance=args.tolerance, vehicle_file=args.vehicle, controller_file=args.controller)
    spec = GridSpec(ambient_step_K=args.ambient_step, solar_step_W_m2=args.solar_step,
                    rh_step_percent=args.rh_step, ac_min_ambient_C=args.ac_min_ambient,
                    check_trips=args.check_trips)
    weather = read_weather(args.weather if args.weather else default_weather_file())
    return weather, pattern, scenario, spec


def _warn_if_long(scenario) -> None:
    """A step so fine that the year's few hundred runs take hours: said before they start."""
    from ..cosim import RunOptions, estimated_wall_s
    from ..cycles import load_cycle

    run_s = estimated_wall_s(load_cycle(scenario.cycle), RunOptions(dt_s=scenario.dt_s, charge_balance=False))
    if run_s > 30.0:
        print(f"hevcool annual: warning: at --dt {scenario.dt_s:g} s each of the year's runs (a few hundred) "
              f"takes about {run_s:.0f} s", file=sys.stderr)


def _write_interrupted(out: Path, signal_name: str) -> str:
    """``annual.json`` of a year that was stopped: ``complete`` false, what stopped it, where the
    finished runs are; '' if it cannot be written (and then says so)."""
    from ..outputs import OutputError, json_text, write_files

    doc = {"complete": False, "interrupted_by": signal_name,
           "note": "stopped before the year was computed; the finished runs are in grid/ and check/, "
                   "a re-run with the same --out resumes them"}
    try:
        write_files(out, {"annual.json": lambda p: p.write_text(json_text(doc), encoding="utf-8")})
    except (OutputError, OSError):
        return " (annual.json could not be written)"
    return ", annual.json says complete: false"


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``hevcool annual`` with ``argv`` (default: ``sys.argv[1:]``); returns the exit code."""
    from .method import AnnualError, run_annual
    from .report import summary_text, write_outputs
    from .weather import WeatherError

    from ..interrupts import Signals
    from ..outputs import check_folder

    args = build_parser().parse_args(argv)
    bar = _Bar()
    signals = Signals()
    try:
        with signals.installed():               # SIGTERM as Ctrl-C: the sweep stops its workers
            weather, pattern, scenario, spec = _inputs(args)
            check_folder(args.out)
            _warn_if_long(scenario)
            result = run_annual(weather, pattern, scenario, spec, Path(args.out), executor=args.executor,
                                scheduler=args.scheduler, workers=args.workers, resume=not args.no_resume,
                                progress=bar)
            bar.close()
            with signals.deferred():            # the finished year is written whatever comes
                files = write_outputs(result, Path(args.out))
            signals.check()
    except KeyboardInterrupt as exc:            # SIGINT or SIGTERM (Interrupted)
        bar.close()
        name, code = (exc.name, exc.exit_code) if hasattr(exc, "exit_code") else ("SIGINT", 130)
        if signals.received is not None and "files" in locals():
            print(f"hevcool annual: interrupted by {name} after the year was written to {args.out}",
                  file=sys.stderr)
            return code
        kept = _write_interrupted(Path(args.out), name)
        print(f"hevcool annual: interrupted by {name}; the finished runs are in {args.out}"
              f"{kept} (run again to resume)", file=sys.stderr)
        return code
    except (WeatherError, AnnualError, GridError, SweepError, CaseFunctionError, ValueError, OSError) as exc:
        bar.close()
        if args.debug:
            raise
        print(f"hevcool annual: error: {exc}", file=sys.stderr)
        return 2
    print(summary_text(result))
    print("wrote " + ", ".join(str(p) for p in files.values()) + f" (runs in {Path(args.out) / 'grid'}, "
          f"{Path(args.out) / 'check'})")
    return 0 if result.ok else 1
