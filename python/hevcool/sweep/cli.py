"""``hevcool sweep``: the command line of the sweep engine (``main(argv)`` returns the exit code).

Exit status: 0 when every case succeeded, 1 when any case failed (its row says why), 2 for
invalid input (nothing was run), 130/143 when stopped by SIGINT (Ctrl-C)/SIGTERM (what finished
is kept, the workers are stopped).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ..interrupts import Signals
from .engine import DEFAULT_CASE_FUNCTION, SweepResult, run_sweep
from .errors import SweepError
from .executors import EXECUTORS
from .grid import GridError, define_grid, merge_ranges, read_grid_ranges
from .worker import CaseFunctionError

__all__ = ["build_parser", "main"]

_MAX_FAILED_SHOWN = 10


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="hevcool sweep",
        description="Run a grid of climates, cycles and vehicle variants and collect one table "
                    "(Parquet and CSV) with a row per case, plus fuel-penalty plots. Lists are "
                    "comma-separated; an option replaces the same axis of --grid. A re-run with "
                    "the same --out skips the cases already done.",
        epilog="Negative values need '=': --ambient=-10,0,10. Exit status: 0 all cases ok, "
               "1 some case failed, 2 invalid input, 130/143 stopped by SIGINT/SIGTERM.")
    g = p.add_argument_group("grid")
    g.add_argument("--grid", metavar="FILE", help="TOML file with a [grid] table")
    g.add_argument("--ambient", metavar="LIST", help="ambient temperatures in °C, e.g. 25,35,45 "
                                                     "(default 35)")
    g.add_argument("--solar", metavar="LIST", help="solar irradiance in W/m², e.g. 0,800 "
                                                   "(default 800)")
    g.add_argument("--rh", metavar="LIST", help="relative humidity in %%, e.g. 40 (default 40)")
    g.add_argument("--cycle", metavar="LIST", help="NEDC, WLTC or cycle CSV paths (default WLTC)")
    g.add_argument("--ac", metavar="LIST", help="on, off or on,off (default on)")
    g.add_argument("--scenario", metavar="LIST", help="named scenarios (hevcool/data/scenarios.toml), "
                   "e.g. paper-hot,sc03; their climate applies where no climate option is given")
    g.add_argument("--soak", metavar="LIST", help="start state: shade, sun or shade,sun")
    g.add_argument("--soak-hours", metavar="LIST", help="hours of the sun soak, or 'saturation'")
    g.add_argument("--fresh-air", metavar="LIST", help="'auto' or fresh-air shares 0..1, e.g. auto,0.3,1")
    g.add_argument("--occupants", metavar="LIST", help="number of occupants, e.g. 1,4")
    g.add_argument("--vehicle", metavar="FILE|KEY=LIST", action="append", default=[],
                   help="a vehicle file (docs/vehicle-file.md) that every case runs, or a "
                        "vehicle-file parameter 'table.key' and values to sweep, e.g. "
                        "vehicle.test_mass_kg=2300,2500 or cabin.UA_duct=0,5 (repeatable)")
    g.add_argument("--controller", metavar="FILE",
                   help="a controller file (docs/strategies.md) that every case runs over the vehicle's "
                        "controller settings")
    r = p.add_argument_group("running")
    r.add_argument("--out", metavar="DIR", default="out/sweep",
                   help="output folder (default: out/sweep)")
    r.add_argument("--executor", choices=EXECUTORS, default=None,
                   help="processes (default), serial, or dask (default with --scheduler)")
    r.add_argument("--scheduler", metavar="ADDRESS",
                   help="Dask: 'local' for a LocalCluster, or a scheduler address "
                        "such as tcp://host:8786")
    r.add_argument("--workers", metavar="N", type=int,
                   help="local processes or LocalCluster workers (default: CPU count)")
    r.add_argument("--case-function", metavar="MODULE:FUNCTION", default=DEFAULT_CASE_FUNCTION,
                   help=f"function run for each case (default: {DEFAULT_CASE_FUNCTION})")
    r.add_argument("--no-resume", action="store_true",
                   help="run every case again, even those already done in --out")
    r.add_argument("--keep-failed", action="store_true",
                   help="when resuming, keep earlier failures instead of running them again")
    o = p.add_argument_group("output")
    o.add_argument("--baseline", metavar="KEY=VALUE", action="append", default=[],
                   help="fuel-penalty baseline, e.g. --baseline ac=off --baseline ambient_C=25 "
                        "(default: the minimum-load case of each cycle and vehicle)")
    o.add_argument("--no-plots", action="store_true", help="write no fuel-penalty plots")
    o.add_argument("--quiet", action="store_true", help="no line per finished case")
    o.add_argument("--debug", action="store_true", help="show tracebacks of errors")
    return p


def _items(option: str, text: str) -> list[str]:
    items = [s.strip() for s in text.split(",")]
    if not all(items):
        raise GridError(f"{option} {text!r}: an empty value in the list")
    return items


def _numbers(option: str, text: str | None) -> list[float] | None:
    if text is None:
        return None
    out = []
    for item in _items(option, text):
        try:
            out.append(float(item))
        except ValueError:
            raise GridError(f"{option}: value {item!r} is not a number") from None
    return out


def _pairs(option: str, given: Sequence[str]) -> list[tuple[str, str]]:
    out = []
    for text in given:
        key, sep, value = text.partition("=")
        if not sep or not key.strip() or not value.strip():
            raise GridError(f"{option} {text!r}: give KEY=VALUE")
        out.append((key.strip(), value.strip()))
    return out


def _ranges(args: argparse.Namespace) -> dict[str, Any]:
    axes = [text for text in args.vehicle if "=" in text]
    vehicle = {k: _numbers(f"--vehicle {k}", v) for k, v in _pairs("--vehicle", axes)}
    return {
        "ambient_C": _numbers("--ambient", args.ambient),
        "solar_W_m2": _numbers("--solar", args.solar),
        "rh_percent": _numbers("--rh", args.rh),
        "cycle": None if args.cycle is None else _items("--cycle", args.cycle),
        "ac": None if args.ac is None else _items("--ac", args.ac),
        "vehicle": vehicle or None,
        **{key: None if text is None else _items(option, text) for key, option, text in (
            ("scenario", "--scenario", args.scenario), ("soak", "--soak", args.soak),
            ("soak_hours", "--soak-hours", args.soak_hours),
            ("fresh_air", "--fresh-air", args.fresh_air),
            ("occupants", "--occupants", args.occupants))},
    }


def _file_keys(args: argparse.Namespace) -> dict[str, str]:
    """The case keys of the ``--vehicle FILE`` (at most one) and the ``--controller FILE``, checked
    before any case runs."""
    from ..cases import vehicle_case_keys
    from ..powertrain.params import VehicleFileError

    files = [text for text in args.vehicle if "=" not in text]
    if len(files) > 1:
        raise GridError(f"--vehicle: give one vehicle file, not {len(files)} ({', '.join(files)})")
    if files and not Path(files[0]).is_file():
        raise GridError(f"--vehicle {files[0]!r}: no such vehicle file (to sweep a vehicle parameter, give "
                        f"KEY=VALUE, e.g. vehicle.test_mass_kg=2300,2500)")
    try:
        return vehicle_case_keys(files[0] if files else None, args.controller)
    except VehicleFileError as exc:
        raise GridError(str(exc)) from None


def _baseline(args: argparse.Namespace) -> dict[str, Any] | None:
    out: dict[str, Any] = {}
    for key, value in _pairs("--baseline", args.baseline):
        try:
            out[key] = float(value) if key != "ac" else value
        except ValueError:
            raise GridError(f"--baseline {key}: value {value!r} is not a number") from None
    return out or None


def _progress(done: int, total: int, record) -> None:
    status = record["status"]
    tail = f"{record['wall_time_s']:.2f} s" if status == "ok" else record["error"]
    print(f"[{done}/{total}] {record['case_id']} {status}: {tail}", file=sys.stderr, flush=True)


def _report(result: SweepResult) -> None:
    n = len(result.table)
    print(f"sweep: {n} cases: {result.n_run} run, {result.n_skipped} skipped (already done), "
          f"{result.n_failed} failed")
    failed = result.table[result.table["status"] == "failed"]
    for _, row in failed.head(_MAX_FAILED_SHOWN).iterrows():
        print(f"  failed {row['case_id']}: {row['error']}")
    if len(failed) > _MAX_FAILED_SHOWN:
        print(f"  ... and {len(failed) - _MAX_FAILED_SHOWN} more (see the 'error' column)")
    for note in result.notes:
        print(f"note: {note}")
    print("wrote " + ", ".join(str(p) for p in result.files.values()))


def _check_runs(cases: list[dict[str, Any]]) -> None:
    """For the co-simulation case function: every check a case's run makes on its arguments
    (vehicle-file values, scenario settings, climate, options), before any case runs, as a
    GridError naming the option values (before, each case failed on its own, "case 0: ...")."""
    from ..cases import CaseError, case_arguments
    from ..cosim import Climate, RunOptions
    from ..scenarios import ScenarioError

    seen = set()
    for case in cases:
        key = tuple(sorted((k, repr(v)) for k, v in case.items()))
        if key in seen:
            continue
        seen.add(key)
        try:
            args = case_arguments(case)
            Climate(**args.scenario.climate_kwargs())
            RunOptions(**args.scenario.options_kwargs(), **args.options)
        except (CaseError, ScenarioError, ValueError, TypeError) as exc:
            given = [f"{k.removeprefix('vehicle.')}={v:g}" if isinstance(v, float) else
                     f"{k.removeprefix('vehicle.')}={v}" for k, v in case.items() if k.startswith("vehicle.")]
            where = f"--vehicle {', '.join(given)}: " if given and "override" in str(exc) else ""
            raise GridError(f"{where}{exc}") from None


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``hevcool sweep`` with ``argv`` (default: ``sys.argv[1:]``); returns the exit code."""
    args = build_parser().parse_args(argv)
    try:
        with Signals().installed():
            ranges = read_grid_ranges(args.grid) if args.grid else {}
            cases = define_grid(**merge_ranges(ranges, _ranges(args)))
            files = _file_keys(args)
            cases = [{**case, **files} for case in cases]
            if args.case_function == DEFAULT_CASE_FUNCTION:
                _check_runs(cases)
            result = run_sweep(cases, args.out, executor=args.executor, scheduler=args.scheduler,
                               workers=args.workers, case_function=args.case_function,
                               resume=not args.no_resume, rerun_failed=not args.keep_failed,
                               plots=not args.no_plots, baseline=_baseline(args),
                               progress=None if args.quiet else _progress)
    except KeyboardInterrupt as exc:  # SIGINT or SIGTERM (Interrupted)
        name, code = (exc.name, exc.exit_code) if hasattr(exc, "exit_code") else ("SIGINT", 130)
        print(f"hevcool sweep: interrupted by {name}; the finished cases are in {args.out} "
              f"(run again to resume)", file=sys.stderr)
        return code
    except (GridError, SweepError, CaseFunctionError, OSError) as exc:
        if args.debug:
            raise
        print(f"hevcool sweep: error: {exc}", file=sys.stderr)
        return 2
    _report(result)
    return result.exit_code
