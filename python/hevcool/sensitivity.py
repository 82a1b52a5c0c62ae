"""``hevcool sensitivity``: how far each assumption the paper leaves unstated moves the hot case.

Around a scenario (default: the default hot scenario of ``scenarios.toml``) on one cycle, every
parameter of ``python/hevcool/data/sensitivity.toml`` (start state, sun-soak duration, fresh-air
share, occupants, blower maximum, evaporator set point, initial SoC, dashboard duct gain) is
varied one at a time over its documented range; a few combinations of plausible values run
besides. The paper's 25 °C A/C-off baseline (scenario ``paper-baseline``) on the same cycle is the
*reference* every cooling penalty is measured against. All runs are cases of the sweep engine
(:func:`hevcool.sweep.run_sweep` with :func:`hevcool.cosim.run_case`), in parallel worker
processes that keep their FMU instances.

Outputs in ``DIR``:

* ``sensitivity.json``: ``reference``, ``baseline`` (the scenario itself), ``cases`` (one per
  parameter value: ``parameter``, ``value``, ``fuel_l_per_100km_soc_corrected``, the change
  against the baseline and the penalty against the reference, in l/100 km and %),
  ``combinations``, the ``parameters`` with their ranges and sources, and the ``paper``'s figure;
* ``sensitivity.csv`` (the same rows as a table) and ``sensitivity.md`` (the table in Markdown);
* ``tornado.png``: one bar per parameter from its lowest to its highest fuel consumption, the
  baseline and the paper's figure marked, the combinations as points;
* ``runs/``: the sweep's records and table of every run.

The initial-SoC cases are single passes from that SoC without charge balancing, GTR 15
corrected (the scenario's own run is charge-balanced), because that is how a single test from a
given SoC would be evaluated.
"""

from __future__ import annotations

import dataclasses
import math
import sys
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from .outputs import json_text, write_files
from .tomlfile import read_toml

__all__ = ["DEFAULT_PLAN_PATH", "Combination", "SensitivityError", "SensitivityPlan", "Variation",
           "add_arguments", "format_table", "load_plan", "main", "plot_tornado", "run_sensitivity",
           "write_outputs"]

#: The packaged parameter ranges.
DEFAULT_PLAN_PATH = Path(__file__).resolve().parent / "data" / "sensitivity.toml"
FUEL = "fuel_l_per_100km_soc_corrected"
#: summary values kept for every run in sensitivity.json
SUMMARY_KEYS = ("fuel_l_per_100km", FUEL, "fuel_l_per_100km_gtr15_single_pass", "initial_soc", "delta_soc",
                "compressor_electric_kWh", "blower_electric_kWh", "condenser_fan_electric_kWh",
                "cabin_start_C", "battery_start_C", "soak_hours", "fresh_air_share_mean",
                "cabin_CO2_max_ppm", "cabin_final_C", "battery_max_C", "wall_time_s")


class SensitivityError(ValueError):
    """The sensitivity file or an option is invalid; the message names which and the value."""


@dataclasses.dataclass(frozen=True)
class Variation:
    """One parameter varied one at a time: the case ``key`` takes each of ``values`` (in
    ``unit``), together with the case keys ``with_keys``."""

    parameter: str
    label: str
    key: str
    values: tuple
    unit: str
    source: str
    with_keys: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    note: str = ""


@dataclasses.dataclass(frozen=True)
class Combination:
    """Several case settings at once."""

    name: str
    settings: Mapping[str, Any]


@dataclasses.dataclass(frozen=True)
class SensitivityPlan:
    """What a sensitivity runs: the variations, the combinations, and the paper's figures by
    cycle (``fuel_l_per_100km`` or ``penalty_percent``, with ``source``)."""

    variations: tuple[Variation, ...]
    combinations: tuple[Combination, ...]
    paper: Mapping[str, Mapping[str, Any]]


# --- the plan ------------------------------------------------------------------------------------

def _check_key(where: str, key: Any) -> None:
    from .cases import CASE_KEYS, PREFIXES

    if not isinstance(key, str) or not (key in CASE_KEYS or key.startswith(PREFIXES)):
        raise SensitivityError(f"{where}: key {key!r} is not a case key ({', '.join(CASE_KEYS)} "
                               f"or {', '.join(p + '<name>' for p in PREFIXES)})")
    if key.startswith("cabin."):
        from .chamber import load_cabin_data

        if key[len("cabin."):] not in load_cabin_data()["parameters"]:
            raise SensitivityError(f"{where}: key {key!r}: the cabin has no parameter "
                                   f"{key[len('cabin.'):]!r} (cabin.toml [parameters])")


def load_plan(path: str | Path | None = None) -> SensitivityPlan:
    """Read the parameter ranges (default: the packaged ``sensitivity.toml``).

    Raises:
        SensitivityError: a missing or malformed entry (names the file, the entry and the value).
    """
    path = Path(path) if path is not None else DEFAULT_PLAN_PATH
    data = read_toml(path, "sensitivity file", SensitivityError)
    for key in data:
        if key not in ("meta", "paper", "parameters", "combinations"):
            raise SensitivityError(f"{path}: unknown top-level key or table {key!r}")
    variations = []
    tables = data.get("parameters")
    if not isinstance(tables, dict) or not tables:
        raise SensitivityError(f"{path}: no [parameters.NAME] tables")
    for name, table in tables.items():
        where = f"{path}: [parameters.{name}]"
        if not isinstance(table, dict):
            raise SensitivityError(f"{where} = {table!r}: must be a table")
        for field in ("label", "key", "values", "unit", "source"):
            if field not in table:
                raise SensitivityError(f"{where} {field} is missing")
        unknown = set(table) - {"label", "key", "values", "unit", "source", "with", "note"}
        if unknown:
            raise SensitivityError(f"{where}: unknown key(s) {', '.join(sorted(unknown))}")
        _check_key(where, table["key"])
        values, with_keys = table["values"], table.get("with", {})
        if not isinstance(values, list) or not values:
            raise SensitivityError(f"{where} values = {values!r}: must be a non-empty list")
        if not isinstance(with_keys, dict):
            raise SensitivityError(f"{where} with = {with_keys!r}: must be a table of case keys")
        for key in with_keys:
            _check_key(f"{where} with", key)
        variations.append(Variation(name, str(table["label"]), table["key"], tuple(values),
                                    str(table["unit"]), str(table["source"]), dict(with_keys),
                                    str(table.get("note", ""))))
    combinations = []
    for i, entry in enumerate(data.get("combinations", [])):
        where = f"{path}: [[combinations]] {i + 1}"
        if not isinstance(entry, dict) or set(entry) != {"name", "settings"} \
                or not isinstance(entry["settings"], dict) or not entry["settings"]:
            raise SensitivityError(f"{where} = {entry!r}: needs 'name' and a table 'settings'")
        for key in entry["settings"]:
            _check_key(where, key)
        combinations.append(Combination(str(entry["name"]), dict(entry["settings"])))
    paper = data.get("paper", {})
    for cycle, figure in paper.items():
        if not isinstance(figure, dict) or not ({"fuel_l_per_100km", "penalty_percent"} & set(figure)):
            raise SensitivityError(f"{path}: [paper.{cycle}] = {figure!r}: needs fuel_l_per_100km "
                                   f"or penalty_percent")
    return SensitivityPlan(tuple(variations), tuple(combinations), paper)


# --- the cases -----------------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class _Run:
    role: str                      # "reference", "baseline", "case" or "combination"
    case: dict[str, Any]
    variation: Variation | None = None
    value: Any = None
    combination: Combination | None = None

    def label(self) -> str:
        if self.variation is not None:
            return f"{self.variation.parameter} = {value_text(self.value, self.variation.unit)}"
        if self.combination is not None:
            return self.combination.name
        return self.role


def _scenario_case(cycle: str, scenario) -> dict[str, Any]:
    """The case of a scenario with all its settings written out, so that the case (and its id)
    changes whenever the scenario's definition does."""
    return {"cycle": cycle, **{k: v for k, v in scenario.settings().items() if v is not None}}


def _with(base: Mapping[str, Any], changes: Mapping[str, Any]) -> dict[str, Any]:
    case = {**base, **changes}
    if case.get("soak") == "shade":
        case.pop("soak_hours", None)      # a shade start has no soak
    return case


def _runs(cycle: str, scenario, plan: SensitivityPlan) -> list[_Run]:
    from .cases import case_arguments
    from .scenarios import BASELINE_SCENARIO, get_scenario

    base = _scenario_case(cycle, scenario)
    runs = [_Run("reference", _scenario_case(cycle, get_scenario(BASELINE_SCENARIO))),
            _Run("baseline", base)]
    for variation in plan.variations:
        for value in variation.values:
            runs.append(_Run("case", _with(base, {**variation.with_keys, variation.key: value}),
                             variation, value))
    runs += [_Run("combination", _with(base, c.settings), combination=c) for c in plan.combinations]
    for run in runs:              # a bad value fails here, before anything runs
        try:
            case_arguments(run.case)
        except ValueError as exc:
            raise SensitivityError(f"{run.label()}: {exc}") from None
    return runs


def _baseline_value(variation: Variation, scenario, baseline: Mapping[str, Any], vehicle) -> Any:
    """The scenario's own value of a varied parameter (the centre of its tornado bar), with the
    controller and cabin values of the run's ``vehicle`` (its vehicle and controller files)."""
    key = variation.key
    if key in scenario.settings():
        return scenario.settings()[key]
    if key.startswith("controller."):
        return getattr(vehicle.controller_params, key[len("controller."):])
    if key.startswith("cabin."):
        return vehicle.cabin_parameters[key[len("cabin."):]]
    if key == "initial_soc":
        return "charge-balanced"
    return baseline.get(key)


def value_text(value: Any, unit: str) -> str:
    """A value for tables and the chart (K shown in °C)."""
    if isinstance(value, bool) or isinstance(value, str) or value is None:
        return str(value)
    if unit == "K":
        return f"{value - 273.15:g} °C"
    return f"{value:g} {unit}".strip() if unit not in ("", "1") else f"{value:g}"


# --- running -------------------------------------------------------------------------------------

def _finite(value: Any) -> Any:
    return None if isinstance(value, float) and not math.isfinite(value) else value


def _result(run: _Run, row: Mapping[str, Any] | None, reference_fuel: float | None,
            baseline_fuel: float | None) -> dict[str, Any]:
    out: dict[str, Any] = {}
    status = "missing" if row is None else row["status"]
    summary = {} if row is None or status != "ok" else {k: _finite(row.get(k)) for k in SUMMARY_KEYS}
    fuel = summary.get(FUEL)
    out[FUEL] = fuel
    if fuel is not None and baseline_fuel is not None and run.role in ("case", "combination"):
        out["delta_l_per_100km"] = fuel - baseline_fuel
    if fuel is not None and reference_fuel is not None and run.role != "reference":
        out["penalty_l_per_100km"] = fuel - reference_fuel
        out["penalty_percent"] = 100.0 * (fuel - reference_fuel) / reference_fuel
    out.update({k: v for k, v in summary.items() if k != FUEL})
    out["status"] = status
    if status != "ok":
        out["error"] = None if row is None else row.get("error")
    out["case"] = run.case
    return out


def run_sensitivity(cycle: str = "WLTC", scenario: str | None = None, out_dir: str | Path = "out/sensitivity",
                    *, executor: str | None = None, workers: int | None = None,
                    scheduler: str | None = None, plan: SensitivityPlan | None = None,
                    progress: Callable[[int, int, str, Mapping[str, Any]], None] | None = None,
                    vehicle: str | Path | None = None, controller: str | Path | None = None) -> dict[str, Any]:
    """Run the sensitivity of ``scenario`` (default: the default one) on ``cycle`` and return
    the document written as ``sensitivity.json`` (see the module docs) for the vehicle of the
    vehicle file ``vehicle`` (default: the paper's) with the controller file ``controller`` over its
    controller settings (default: none); the runs' records go to
    ``out_dir/runs``. ``progress(done, total, label, record)`` is called as each run finishes.

    Raises:
        SensitivityError, ScenarioError, SweepError: invalid input (before anything runs).
    """
    from .scenarios import get_scenario
    from .sweep import case_id, run_sweep

    t0 = time.perf_counter()
    chosen = get_scenario(scenario)
    plan = plan if plan is not None else load_plan()
    from .cases import FILE_KINDS, checked_vehicle, vehicle_case_keys

    keys = vehicle_case_keys(vehicle, controller)      # checked before the plan's cases
    files = {f"{kind}_{what}": keys.get(f"{kind}_{what}") for kind in FILE_KINDS for what in ("file", "sha256")}
    run_vehicle = checked_vehicle(vehicle, controller)
    runs = [dataclasses.replace(run, case={**run.case, **keys}) for run in _runs(cycle, chosen, plan)]
    unique: dict[str, dict] = {}
    for run in runs:                    # a value equal to the scenario's own is the baseline run
        unique.setdefault(case_id(run.case), run.case)
    labels = {}
    for run in reversed(runs):
        labels[case_id(run.case)] = run.label()

    def report(done, total, record):
        if progress is not None:
            progress(done, total, labels[record["case_id"]], record)

    result = run_sweep(list(unique.values()), Path(out_dir) / "runs", executor=executor,
                       scheduler=scheduler, workers=workers, resume=False, plots=False,
                       progress=report)
    rows = {row["case_id"]: row for row in result.table.to_dict("records")}

    def row_of(run: _Run):
        return rows.get(case_id(run.case))

    reference_row, baseline_row = row_of(runs[0]), row_of(runs[1])
    reference = _result(runs[0], reference_row, None, None)
    ref_fuel = reference[FUEL]
    baseline = _result(runs[1], baseline_row, ref_fuel, None)
    base_fuel = baseline[FUEL]
    cases = []
    for run in runs:
        if run.role == "case":
            v = run.variation
            cases.append({"parameter": v.parameter, "label": v.label, "key": v.key, "value": run.value,
                          "value_text": value_text(run.value, v.unit), "unit": v.unit,
                          **({"note": v.note} if v.note else {}),
                          **_result(run, row_of(run), ref_fuel, base_fuel)})
    combinations = [{"name": run.combination.name, "settings": dict(run.combination.settings),
                     **_result(run, row_of(run), ref_fuel, base_fuel)}
                    for run in runs if run.role == "combination"]
    paper = _paper_fuel(plan.paper.get(cycle.upper()), ref_fuel)
    if paper is not None:
        for entry in [baseline, *cases, *combinations]:
            if entry[FUEL] is not None:
                entry["reaches_paper"] = entry[FUEL] >= paper["fuel_l_per_100km"]
    statuses = [reference["status"], baseline["status"], *(c["status"] for c in cases),
                *(c["status"] for c in combinations)]
    return {
        "cycle": cycle,
        "scenario": {**chosen.settings(), "description": chosen.description},
        **files,
        "complete": all(s == "ok" for s in statuses),
        "n_runs": len(unique),
        "paper": paper,
        "reference": {"scenario": runs[0].case["scenario"], **reference},
        "baseline": baseline,
        "cases": cases,
        "combinations": combinations,
        "parameters": [{"parameter": v.parameter, "label": v.label, "key": v.key, "unit": v.unit,
                        "values": list(v.values),
                        "baseline_value": _baseline_value(v, chosen, baseline, run_vehicle),
                        "with": dict(v.with_keys), "note": v.note, "source": v.source}
                       for v in plan.variations],
        "wall_time_s": time.perf_counter() - t0,
    }


def _paper_fuel(figure: Mapping[str, Any] | None, reference_fuel: float | None) -> dict | None:
    """The paper's figure for the cycle as a fuel consumption (a penalty in % over the
    reference run is turned into one), or None."""
    if figure is None:
        return None
    if "fuel_l_per_100km" in figure:
        return {"fuel_l_per_100km": float(figure["fuel_l_per_100km"]), "source": figure.get("source", "")}
    if reference_fuel is None:
        return None
    percent = float(figure["penalty_percent"])
    return {"fuel_l_per_100km": reference_fuel * (1.0 + percent / 100.0), "penalty_percent": percent,
            "source": figure.get("source", "") + " (applied to this run's reference)"}


# --- outputs ---------------------------------------------------------------------------------------

def _rows(doc: Mapping[str, Any]) -> list[dict[str, Any]]:
    """The table rows: reference, baseline, one per case, one per combination."""
    def row(parameter, value, entry, note=""):
        return {"parameter": parameter, "value": value, FUEL: entry[FUEL],
                "delta_l_per_100km": entry.get("delta_l_per_100km"),
                "penalty_l_per_100km": entry.get("penalty_l_per_100km"),
                "penalty_percent": entry.get("penalty_percent"),
                "compressor_electric_kWh": entry.get("compressor_electric_kWh"),
                "cabin_start_C": entry.get("cabin_start_C"), "battery_start_C": entry.get("battery_start_C"),
                "fresh_air_share_mean": entry.get("fresh_air_share_mean"),
                "status": entry["status"],
                "note": (entry.get("error") or "") if entry["status"] != "ok" else note}

    out = [row("reference", doc["reference"]["scenario"], doc["reference"],
               "25 °C, A/C off: the paper's baseline"),
           row("baseline", doc["scenario"]["scenario"], doc["baseline"], "the scenario itself")]
    out += [row(c["parameter"], c["value_text"], c, c.get("note", "")) for c in doc["cases"]]
    out += [row("combination", c["name"], c) for c in doc["combinations"]]
    return out


def _number(value: Any, fmt: str) -> str:
    return "—" if value is None else format(value, fmt)


def format_table(doc: Mapping[str, Any], markdown: bool = False) -> str:
    """The results as a text table (or Markdown), with a head line on the baseline."""
    base, ref, paper = doc["baseline"], doc["reference"], doc["paper"]
    head = (f"{doc['cycle']}, scenario {doc['scenario']['scenario']}: "
            f"{_number(base[FUEL], '.2f')} l/100 km SoC-corrected "
            f"({_number(base.get('penalty_percent'), '+.1f')} % over the {_number(ref[FUEL], '.2f')} l/100 km "
            f"of the 25 °C A/C-off reference)")
    if paper is not None:
        head += f"; paper: {paper['fuel_l_per_100km']:.2f} l/100 km"
    columns = ("parameter", "value", "l/100 km", "Δ l/100 km", "penalty %", "compressor kWh", "note")
    lines = []
    for r in _rows(doc):
        lines.append((r["parameter"], str(r["value"]), _number(r[FUEL], ".2f"),
                      _number(r["delta_l_per_100km"], "+.2f"), _number(r["penalty_percent"], "+.1f"),
                      _number(r["compressor_electric_kWh"], ".3f"),
                      r["note"] if r["status"] == "ok" else f"{r['status']}: {r['note']}"))
    if markdown:
        body = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
        body += ["| " + " | ".join(cells) + " |" for cells in lines]
        return head + "\n\n" + "\n".join(body) + "\n"
    widths = [max(len(c), *(len(cells[i]) for cells in lines)) for i, c in enumerate(columns[:-1])]
    fmt = "  ".join(f"{{:<{w}}}" for w in widths) + "  {}"
    return "\n".join([head, fmt.format(*columns), *(fmt.format(*cells) for cells in lines)])


def write_outputs(doc: Mapping[str, Any], out_dir: str | Path) -> dict[str, Path]:
    """Write ``sensitivity.json``, ``sensitivity.csv``, ``sensitivity.md`` and ``tornado.png``."""
    import csv
    import io

    out = Path(out_dir)
    rows = _rows(doc)
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=list(rows[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    texts = {"sensitivity.csv": buffer.getvalue(), "sensitivity.md": format_table(doc, markdown=True),
             "sensitivity.json": json_text(doc)}
    writers = {name: (lambda p, text=text: p.write_text(text, encoding="utf-8")) for name, text in texts.items()}
    writers["tornado.png"] = lambda p: plot_tornado(doc, p)
    write_files(out, writers, last="sensitivity.json")
    return {"json": out / "sensitivity.json", "csv": out / "sensitivity.csv",
            "markdown": out / "sensitivity.md", "chart": out / "tornado.png"}


def plot_tornado(doc: Mapping[str, Any], path: str | Path) -> Path:
    """The tornado chart: per parameter a bar from its lowest to its highest fuel consumption
    (labelled with the values that give them), largest spread on top; the baseline and the
    paper's figure as vertical lines, the combinations as points below; the penalty over the
    reference on the upper axis."""
    import textwrap

    from matplotlib.figure import Figure

    path = Path(path)
    base_fuel, ref_fuel = doc["baseline"][FUEL], doc["reference"][FUEL]
    baseline_values = {p["parameter"]: p for p in doc["parameters"]}
    bars = []
    for parameter, info in baseline_values.items():
        points = [(c[FUEL], c["value_text"]) for c in doc["cases"]
                  if c["parameter"] == parameter and c[FUEL] is not None]
        if base_fuel is not None:
            points.append((base_fuel, value_text(info["baseline_value"], info["unit"])))
        if points:
            low, high = min(points), max(points)
            bars.append((high[0] - low[0], info["label"], low, high))
    bars.sort(key=lambda b: b[0])
    combos = [(c[FUEL], c["name"]) for c in doc["combinations"] if c[FUEL] is not None]
    n = len(bars) + len(combos)
    fig = Figure(figsize=(11.0, 1.6 + 0.45 * max(n, 1)), layout="constrained")
    ax = fig.subplots()
    y = 0
    labels = []
    for fuel, name in sorted(combos, reverse=True):
        ax.plot([fuel], [y], "D", color="tab:purple")
        labels.append(textwrap.fill(f"combination: {name}", 42))
        y += 1
    if combos:
        ax.axhline(y - 0.5, color="0.6", lw=0.8)
    for _, label, low, high in bars:
        centre = base_fuel if base_fuel is not None else low[0]
        ax.barh(y, centre - low[0], left=low[0], color="tab:blue", alpha=0.8)
        ax.barh(y, high[0] - centre, left=centre, color="tab:red", alpha=0.8)
        ax.text(low[0], y, f"{low[1]} ", ha="right", va="center", fontsize=8)
        ax.text(high[0], y, f" {high[1]}", ha="left", va="center", fontsize=8)
        labels.append(label)
        y += 1
    ax.set_yticks(range(len(labels)), labels, fontsize=8)
    if base_fuel is not None:
        ax.axvline(base_fuel, color="k", lw=1.0,
                   label=f"baseline {doc['scenario']['scenario']}: {base_fuel:.2f} l/100 km")
    if doc["paper"] is not None:
        ax.axvline(doc["paper"]["fuel_l_per_100km"], color="tab:green", ls="--", lw=1.5,
                   label=f"paper: {doc['paper']['fuel_l_per_100km']:.2f} l/100 km")
    ax.set_xlabel(f"fuel consumption over the {doc['cycle']}, l/100 km (SoC-corrected)")
    if ref_fuel:
        top = ax.secondary_xaxis("top", functions=(lambda f: 100.0 * (f / ref_fuel - 1.0),
                                                   lambda p: ref_fuel * (1.0 + p / 100.0)))
        top.set_xlabel(f"cooling penalty over the 25 °C A/C-off reference ({ref_fuel:.2f} l/100 km), %")
    lo, hi = ax.get_xlim()
    ax.set_xlim(lo - 0.12 * (hi - lo), hi + 0.12 * (hi - lo))     # room for the value labels
    ax.grid(axis="x", alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="best", fontsize=8)
    fig.suptitle(f"{doc['cycle']}, scenario {doc['scenario']['scenario']}: the unstated assumptions "
                 f"varied one at a time (bars) and combined (points)", fontsize=10)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)  # a plain Figure, not pyplot's: nothing to close
    return path


# --- command line --------------------------------------------------------------------------------

def add_arguments(parser) -> None:
    """The options of ``hevcool sensitivity``."""
    parser.add_argument("--cycle", default="WLTC", help="NEDC, WLTC or a cycle CSV (default WLTC)")
    parser.add_argument("--scenario", metavar="NAME", help="scenario to vary (default: the default hot "
                        "scenario of hevcool/data/scenarios.toml)")
    parser.add_argument("--out", default="out/sensitivity", help="output folder (default out/sensitivity)")
    parser.add_argument("--vehicle", metavar="FILE", help="vehicle file (docs/vehicle-file.md) over the "
                        "paper's vehicle")
    parser.add_argument("--controller", metavar="FILE", help="controller file (docs/strategies.md) over the "
                        "vehicle's controller settings")
    parser.add_argument("--plan", metavar="FILE", help="parameter ranges and combinations (default: the "
                        "packaged hevcool/data/sensitivity.toml)")
    parser.add_argument("--executor", help="processes (default), serial, or dask")
    parser.add_argument("--scheduler", metavar="ADDRESS", help="Dask scheduler ('local' or an address)")
    parser.add_argument("--workers", type=int, metavar="N", help="worker processes (default: CPU count)")


def _progress_printer() -> tuple[Callable, Callable[[], None]]:
    """A tqdm bar on a terminal, one line per finished run otherwise."""
    if sys.stderr.isatty():
        from tqdm import tqdm

        bar = tqdm(total=1, desc="sensitivity", unit="run", leave=False)

        def update(done, total, label, record):
            bar.total = total
            bar.n = done
            bar.set_postfix_str(label)
            bar.refresh()

        return update, bar.close

    def line(done, total, label, record):
        fuel = (record.get("summary") or {}).get(FUEL)
        tail = f"{fuel:.2f} l/100 km" if record["status"] == "ok" else record.get("error")
        print(f"[{done}/{total}] {label}: {tail}", file=sys.stderr, flush=True)

    return line, lambda: None


def main(args) -> int:
    """Run ``hevcool sensitivity`` with parsed ``args``; 0 if every run succeeded, else 1."""
    from .cycles import load_cycle
    from .scenarios import ScenarioError, get_scenario

    load_cycle(args.cycle)                          # a bad cycle fails before anything runs
    plan = load_plan(args.plan)
    try:
        get_scenario(args.scenario)
    except ScenarioError as exc:
        raise SensitivityError(f"--scenario: {exc}" if args.scenario else str(exc)) from None
    from .outputs import check_folder

    check_folder(args.out)                          # an unusable --out fails before the runs
    update, close = _progress_printer()
    try:
        doc = run_sensitivity(args.cycle, args.scenario, args.out, executor=args.executor,
                              workers=args.workers, scheduler=args.scheduler, plan=plan, progress=update,
                              vehicle=args.vehicle, controller=args.controller)
    finally:
        close()
    files = write_outputs(doc, args.out)
    print(format_table(doc))
    print(f"{doc['n_runs']} runs in {doc['wall_time_s']:.0f} s; wrote " + ", ".join(str(p) for p in files.values()))
    return 0 if doc["complete"] else 1
