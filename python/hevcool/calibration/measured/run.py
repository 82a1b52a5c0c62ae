"""``hevcool calibrate``: the stages in order, the outputs, and the uncertainty of the penalty.

The thermal stages, cabin and battery, are coupled (the battery under the cabin floor and the
chiller on the shared compressor move the cabin's pull-down; the cabin's interior warms the
battery), so with ``joint`` (default) they are one fit, ``joint:cabin+battery``, of all their
unknowns to all their channels (soak, pull-down and the drives' cabin and battery temperatures),
whose covariance holds their cross terms. The powertrain follows, with the thermal values fixed;
the sequence runs ``passes`` times (default 2: the powertrain's loads move the battery's heat and
the A/C load moves fuel and SoC), the statistics are those of the last pass. Fuel and SoC respond
to the thermal parameters in steps (engine starts, EMS thresholds), which is why they are not
joined to the thermal fit: the covariance is block-diagonal between the thermal and the
powertrain parameters.

Outputs (written atomically by :func:`hevcool.outputs.write_files`): ``vehicle.toml`` (the
calibrated values as ``table.key`` overrides, with a [source] table: data files, their sha256,
fit quality), ``calibration.json`` (the statistics), ``<file>.png`` per trace (measured against
simulated).
"""

from __future__ import annotations

import datetime
import multiprocessing
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from .data import DataSet
from .fit import CalibrationError, Evaluator, fit_stage, progress_printer, stage_spec, stage_traces
from .simulate import Base

__all__ = ["calibrate", "vehicle_toml", "plot_trace", "ORDER"]

ORDER = ("cabin", "battery", "powertrain")
#: the stages fitted jointly (their channels respond smoothly to each other's parameters)
THERMAL = ("cabin", "battery")


def calibrate(base: Base, data: DataSet, stages=ORDER, workers: int = 2, priors: bool = True, passes: int = 2,
              joint: bool = True, with_penalty: bool = True, intervals: str = "auto", log=print, progress=None) -> dict:
    """Run the stages and (optionally) the penalty; returns the result of calibration.json (with
    the predicted traces under ``_predicted`` for the plots). ``intervals`` (auto, secant,
    linear; :func:`.fit.fit_stage`) applies to the last pass, the earlier ones are linearised."""
    stages = [s for s in ORDER if s in stages]
    usable = [s for s in stages if stage_traces(s, data.calibration())]
    for s in stages:
        if s not in usable:
            log(f"stage {s}: skipped (no calibration file measures what it needs)")
    if not usable:
        raise CalibrationError("no stage has data: see docs/calibration.md for which file feeds which stage")
    values: dict[str, float] = {}
    results: dict[str, dict] = {}
    thermal = [s for s in usable if s in THERMAL]
    plan = (["joint:" + "+".join(thermal)] if joint and len(thermal) > 1 else thermal) + \
        [s for s in usable if s not in THERMAL]
    with Evaluator(base, workers, progress or progress_printer()) as ev:
        count = passes if len(plan) > 1 else 1
        for k in range(count):
            for s in plan:
                log(f"stage {s} (pass {k + 1}):")
                own = {u.key for u in stage_spec(s)[0]}
                fixed = {key: v for key, v in values.items() if key not in own}
                results[s] = fit_stage(s, data, ev, fixed, priors=priors, start=values, log=log,
                                       intervals=intervals if k == count - 1 else "linear")
                values.update(results[s]["values"])
        simulations = ev.simulations
    out = {"date": datetime.date.today().isoformat(), "data": str(data.folder),
           "files": {t.name: {"sha256": t.sha256, "kind": t.kind, "validation": t.validation} for t in data.traces},
           "tests_toml_sha256": data.tests_sha256, "stages": {}, "values": values, "simulations": simulations,
           "passes": passes if len(plan) > 1 else 1, "priors": priors, "plan": plan}
    for s, r in results.items():
        out["stages"][s] = {k: v for k, v in r.items() if k != "_predicted"}
    out["_predicted"] = {s: r["_predicted"] for s, r in results.items()}
    warnings = [f"stage {s}: {r['fit_warning']}" for s, r in results.items() if r.get("fit_warning")]
    warnings += [f"{key}: {w}" for r in results.values() for key, p in r["parameters"].items() for w in p["warnings"]]
    out["warnings"] = warnings
    if with_penalty:
        from .penalty import penalty_uncertainty

        keys = [k for r in results.values() for k in r["parameters"]]
        cov = np.zeros((len(keys), len(keys)))
        i = 0
        for r in results.values():
            c = np.asarray(r["covariance"])
            cov[i:i + len(c), i:i + len(c)] = c
            i += len(c)
        fitted = {"keys": keys, "cov": cov, "parameters": {k: p for r in results.values() for k, p in r["parameters"].items()}}
        if workers > 1:
            with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
                out["penalty"] = penalty_uncertainty(base, values, fitted, pool, log)
        else:
            out["penalty"] = penalty_uncertainty(base, values, fitted, None, log)
    return out


def _fmt(value: float) -> float:
    """Rounded to the 6 significant digits a vehicle file needs."""
    return float(f"{value:.6g}")


def vehicle_toml(result: dict, base_file: str | None) -> str:
    """The complete calibrated vehicle file: the base vehicle (``--vehicle``, or the paper's) with
    the calibrated values, each with its provenance (value ± stderr, ci95, data) in its table's
    ``source``, and a header of comments naming the data files, their sha256 and the fit quality."""
    from ...vehicle import load_vehicle_file

    vehicle = load_vehicle_file(base_file)
    params = {k: p for s in result["stages"].values() for k, p in s["parameters"].items()}
    for key, value in result["values"].items():
        p = params[key]
        where = (f"calibrated by hevcool calibrate ({result['date']}) on {result['data']}: {_fmt(value)} "
                 f"± {p['stderr']:.3g} {p['unit']}, ci95 [{p['ci95'][0]:.5g}, {p['ci95'][1]:.5g}]"
                 + ("" if p["identified"] else "; NOT identified by the data (see calibration.json)"))
        vehicle = vehicle.with_values({key: _fmt(value)}, where=where)
    lines = [f"# calibrated by hevcool calibrate ({result['date']}) over {base_file or 'the paper vehicle'}",
             f"# data: {result['data']}" + (f" (tests.toml sha256 {result['tests_toml_sha256']})"
                                            if result["tests_toml_sha256"] else "")]
    lines += [f"#   {name} sha256 {info['sha256']}{' (validation)' if info['validation'] else ''}"
              for name, info in result["files"].items()]
    for s, r in result["stages"].items():
        for kind in ("calibration_files", "validation_files"):
            for f, chans in r[kind].items():
                text = ", ".join(f"{c} RMSE {v['rmse']:.3g} {v['unit']} (max {v['max_error']:.3g})" for c, v in chans.items())
                lines.append(f"# fit {s}, {kind.split('_')[0]} {f}: {text}")
    if "penalty" in result:
        p = result["penalty"]
        lines.append(f"# hot-WLTC cooling penalty: {p['penalty_l_per_100km']:.3f} ± {p['penalty_stderr_l_per_100km']:.3f} l/100 km")
    return "\n".join(lines) + "\n" + vehicle.to_toml().rstrip() + "\n"


_LABELS = {"cabin_K": ("cabin air", "°C"), "vent_K": ("vent air", "°C"), "battery_K": ("battery", "°C"),
           "soc": ("SoC", "1"), "fuel_kg": ("fuel", "g"), "compressor_W": ("compressor", "W")}


def plot_trace(trace, predicted: dict, path: Path) -> None:
    """Measured against simulated channels of one trace (matplotlib, Agg)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    channels = [c for c in trace.measured if c in predicted]
    fig, axes = plt.subplots(len(channels), 1, figsize=(8, 2.4 * len(channels) + 0.6), sharex=True, squeeze=False)
    t = trace.time_s / 60.0
    for ax, c in zip(axes[:, 0], channels):
        name, unit = _LABELS[c]
        conv = (lambda v: v - 273.15) if c.endswith("_K") else ((lambda v: 1000 * v) if c == "fuel_kg" else (lambda v: v))
        ax.plot(t, conv(trace.measured[c]), ".", ms=2, color="0.4", label="measured")
        ax.plot(t, conv(predicted[c]), "-", color="C3", lw=1.2, label="simulated (calibrated)")
        ax.set_ylabel(f"{name} [{unit}]")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(loc="best", fontsize=8)
    axes[0, 0].set_title(f"{trace.name} ({'validation' if trace.validation else 'calibration'})")
    axes[-1, 0].set_xlabel("time [min]")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def summary_lines(result: dict) -> list[str]:
    lines = []
    for s, r in result["stages"].items():
        s2 = "undefined (scalar targets)" if r["residual_variance"] is None else f"{r['residual_variance']:.3g}"
        method = r["intervals"]["method"]
        if method == "secant":
            method += " differences across the intervals"
        lines.append(f"stage {s}: {r['solver']['evaluations']} evaluations, s² = {s2}, intervals {method}")
        for key, p in r["parameters"].items():
            mark = "" if p["identified"] else "  (not identified)"
            lines.append(f"  {key:42s} {p['value']:.5g} ± {p['stderr']:.2g} {p['unit']}  "
                         f"ci95 [{p['ci95'][0]:.5g}, {p['ci95'][1]:.5g}]{mark}")
        for kind in ("calibration_files", "validation_files"):
            for f, chans in r[kind].items():
                text = ", ".join(f"{c} RMSE {v['rmse']:.3g} {v['unit']} (max {v['max_error']:.3g})" for c, v in chans.items())
                lines.append(f"  {kind.split('_')[0]} {f}: {text}")
    return lines
