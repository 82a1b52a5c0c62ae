"""Calibrate the cabin model against the climatic-chamber tests of the paper, with the full system.

Run ``python -m hevcool.calibration.cabin`` (from the repository root's venv). The command

1. reads ``python/hevcool/data/cabin.toml`` (parameters with provenance, targets, priors),
2. fits the paper's four unknowns, the interior split ``f_int_up`` and the shape factors
   ``k_sol_glass``, ``k_sol_wall`` and ``k_sol_int``, and the interior heat capacity ``C_int`` (an
   estimate the paper does not give), with ``scipy.optimize.least_squares`` on the co-simulation
   of the vehicle (:class:`hevcool.cosim.CoSimulation`, the FMUs the drive cycles use), so that

   * the hot soak (Table 2: 43 C, 850 W/m2, 60 % RH, windows closed; parked, A/C off, the cabin
     exchanging heat with the battery under its floor) saturates at the target cabin-air
     temperature (60 C), and
   * the pull-down at maximum A/C with the thermal system and its controller in the loop (the
     evaporator air-off, warmed by the blower ahead of the evaporator and by the dashboard duct,
     reaches the cabin; ``hevcool pulldown``), started from that saturated state, brings the
     cabin air to 24 C in the target time (4300 s);

   two targets fix two combinations of the five unknowns, so the residual vector also holds weak
   prior terms ``(theta - theta_prior) / sigma`` (Tikhonov regularisation): among the sets that
   meet the targets it picks the one nearest to the estimates of the priors,
3. rounds the unknowns, re-evaluates the targets with the rounded values, prints targets and
   results and writes them, with their provenance, into the TOML file: their only home. The FMU
   build makes the file's values the Cabin FMU's defaults (:mod:`hevcool.fmu_builder.defaults`;
   the file is part of the FMU's rebuild hash), so the next run rebuilds the FMU with them.

``--check`` only evaluates the current values, prints the same table and checks that the built
Cabin FMU carries the TOML file's values as its defaults (exit status 1 on a mismatch or a missed
target).
"""

from __future__ import annotations

import argparse
import datetime
import json
import math
import sys
import tomllib
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[3]
TOML_PATH = REPO / "python" / "hevcool" / "data" / "cabin.toml"

#: the calibrated unknowns and the number of decimals they are rounded to
UNKNOWNS = {"k_sol_glass": 4, "k_sol_wall": 4, "k_sol_int": 4, "f_int_up": 4, "C_int": -2}
#: pull-down time assigned beyond the end of the cycle (the cabin never reached the target):
#: the cycle's end plus this many seconds per kelvin still to go, which keeps the residual smooth
LATE_S_PER_K = 1000.0


def chamber_climate(toml: dict):
    """The Table 2 chamber: air temperature, irradiance and relative humidity of [scenarios.hot_soak]."""
    from ..cosim import Climate

    sc = toml["scenarios"]["hot_soak"]
    return Climate(float(sc["T_amb"]), float(sc["SI"]), float(sc["phi_amb"]))


def evaluate(values: dict[str, float], toml: dict, instances) -> dict[str, float]:
    """Hot-soak saturation and system pull-down time with the cabin parameters ``values``."""
    from ..chamber import HOT_SOAK_MARGIN_K, crossing_time
    from ..cosim import CoSimulation, RunOptions

    sim = CoSimulation("PULLDOWN", chamber_climate(toml),
                       RunOptions(max_ac=True, soak="sun", soak_margin_K=HOT_SOAK_MARGIN_K, charge_balance=False),
                       instances=instances, cabin_parameters=values)
    start = sim.start_state(instances)
    df = sim.run(start=start).timeseries.set_index("time_s")
    T_end = float(toml["calibration"]["targets"]["T_air_pull_down_end"]["value"])
    t_pd = crossing_time(df, "cabin.T_air", T_end)
    if math.isnan(t_pd):
        t_pd = float(df.index[-1]) + LATE_S_PER_K * (float(df["cabin.T_air"].iloc[-1]) - T_end)
    return {
        "T_air_hot_soak": start.cabin["T_air_start"],
        "t_pull_down": t_pd,
        "soak_duration_s": start.soak_s,
        "T_int_up_hot_soak": start.cabin["T_int_up_start"],
        "T_glass_hot_soak": start.cabin["T_glass_start"],
        "T_wall_hot_soak": start.cabin["T_wall_start"],
        "T_batt_hot_soak": start.battery_K,
        "T_vent_out_mean_pull_down": float(df["cabin.T_vent_out"].mean()),
    }


def current_values(toml: dict) -> dict[str, float]:
    return {k: float(toml["parameters"][k]["value"]) for k in UNKNOWNS}


# --- calibration --------------------------------------------------------------------------------


def calibrate(toml: dict, instances, verbose=True) -> dict[str, float]:
    from scipy.optimize import least_squares

    cal = toml["calibration"]
    targets = {name: t for name, t in cal["targets"].items() if "weight_scale" in t}
    priors = cal["priors"]
    names = list(UNKNOWNS)
    theta0 = np.array([float(priors[k]["value"]) for k in names])
    sigma = np.array([float(priors[k]["sigma"]) for k in names])
    lower = np.array([float(priors[k]["lower"]) for k in names])
    upper = np.array([float(priors[k]["upper"]) for k in names])
    start = np.clip(np.array([current_values(toml)[k] for k in names]), lower, upper)

    def residuals(theta):
        r = evaluate(dict(zip(names, map(float, theta))), toml, instances)
        if verbose:
            print("  " + ", ".join(f"{k} {v:.5g}" for k, v in zip(names, theta))
                  + f": hot soak {r['T_air_hot_soak'] - 273.15:.3f} C, pull-down {r['t_pull_down']:.0f} s",
                  flush=True)
        out = [(r[name] - float(t["value"])) / float(t["weight_scale"]) for name, t in targets.items()]
        return np.concatenate([out, (theta - theta0) / sigma])

    # the co-simulation's outputs carry the solver's noise: difference steps of 1 % of the prior widths
    sol = least_squares(residuals, start, bounds=(lower, upper), x_scale=sigma, diff_step=0.01 * sigma / np.abs(start),
                        xtol=1e-4, ftol=1e-6, gtol=1e-8, max_nfev=60)
    if verbose:
        print(f"least_squares: {sol.message} ({sol.nfev} evaluations, cost {sol.cost:.3g})")
    return {k: round(float(v), UNKNOWNS[k]) for k, v in zip(names, sol.x)}


def sensitivity(values: dict[str, float], toml: dict, instances) -> dict:
    """How hot soak and pull-down react to the cabin's less certain parameters (+10 %)."""
    out = {}
    defaults = {k: float(v["value"]) for k, v in toml["parameters"].items()
                if isinstance(v["value"], (int, float)) and not isinstance(v["value"], bool)}
    for key in ("C_int", "UA_duct", "h_in_1", "k_sol_glass"):
        r = evaluate({**values, key: 1.1 * {**defaults, **values}[key]}, toml, instances)
        out[f"t_pull_down_{key}_plus_10pc"] = round(r["t_pull_down"], 0)
        out[f"T_air_hot_soak_{key}_plus_10pc"] = round(r["T_air_hot_soak"], 2)
    return out


SENSITIVITY_NOTE = (
    "Hot soak and system pull-down with one parameter 10 % above its calibrated or estimated "
    "value (the other unknowns as calibrated), recomputed by each calibration run."
)


# --- files --------------------------------------------------------------------------------------


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")


def dump_toml(data: dict) -> str:
    """A small TOML writer for nested tables of scalars and flat lists."""
    lines: list[str] = []

    def table(prefix: str, d: dict):
        scalars = {k: v for k, v in d.items() if not isinstance(v, dict)}
        tables = {k: v for k, v in d.items() if isinstance(v, dict)}
        if prefix and scalars:
            lines.append(f"[{prefix}]")
        for k, v in scalars.items():
            lines.append(f"{k} = {_toml_value(v)}")
        if prefix and scalars:
            lines.append("")
        for k, v in tables.items():
            table(f"{prefix}.{k}" if prefix else k, v)

    table("", data)
    return "\n".join(lines).rstrip() + "\n"


def check_fmu() -> list[str]:
    """Where the Cabin FMU (built or rebuilt now) does not carry cabin.toml's values as defaults."""
    from .. import fmu_builder
    from ..fmu_builder.defaults import fmu_mismatches

    fmu = fmu_builder.build_fmu("Cabin")[0]
    return fmu_mismatches(fmu, fmu_builder.FMUS["Cabin"])


# --- report -------------------------------------------------------------------------------------


def report(result: dict, toml: dict) -> tuple[str, bool]:
    targets = toml["calibration"]["targets"]
    rows = []
    ok = True
    for name, t in targets.items():
        value = result[name] if name in result else None
        target = float(t["value"])
        tol = float(t.get("tolerance", math.inf))
        if value is None:
            continue
        met = abs(value - target) <= tol
        ok &= met
        unit = t["unit"]
        if unit == "K":
            rows.append(f"  {name:22s} target {target - 273.15:8.2f} degC   result "
                        f"{value - 273.15:8.2f} degC   (tolerance {tol:g} K) "
                        f"{'ok' if met else 'MISSED'}")
        else:
            rows.append(f"  {name:22s} target {target:8.1f} {unit:4s}   result {value:8.1f} "
                        f"{unit:4s}   (tolerance {tol:g} {unit}) {'ok' if met else 'MISSED'}")
    for name in ("T_int_up_hot_soak", "T_glass_hot_soak", "T_wall_hot_soak", "T_batt_hot_soak",
                 "T_vent_out_mean_pull_down"):
        rows.append(f"  {name:26s} (not a target)    result {result[name] - 273.15:8.2f} degC")
    rows.append(f"  {'soak_duration_s':26s} (not a target)    result {result['soak_duration_s']:8.0f} s")
    return "\n".join(rows), ok


def main(argv=None) -> int:
    from ..fmu import FMUInstances

    parser = argparse.ArgumentParser(prog="python -m hevcool.calibration.cabin",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true",
                        help="only evaluate the current values and check the Cabin FMU's defaults")
    args = parser.parse_args(argv)
    with open(TOML_PATH, "rb") as f:
        toml = tomllib.load(f)

    with FMUInstances() as instances:
        if args.check:
            values = current_values(toml)
            result = evaluate(values, toml, instances)
            print("Cabin calibration (current values):")
            for k, v in values.items():
                print(f"  {k:12s} = {v:.6g}")
            text, ok = report(result, toml)
            print(text)
            problems = check_fmu()
            for msg in problems:
                print("  mismatch:", msg)
            if not problems:
                print("  the Cabin FMU's defaults are the values of cabin.toml")
            return 0 if ok and not problems else 1

        print("Calibrating", ", ".join(UNKNOWNS), "against", TOML_PATH.relative_to(REPO))
        values = calibrate(toml, instances)
        result = evaluate(values, toml, instances)
        text, ok = report(result, toml)
        print("Calibrated:")
        for k, v in values.items():
            print(f"  {k:12s} = {v:.6g}   (prior {toml['calibration']['priors'][k]['value']})")
        print("Targets:")
        print(text)
        print("Sensitivity:")
        sens = sensitivity(values, toml, instances)
        for k, v in sens.items():
            print(f"  {k:40s} {v}")

    stamp = datetime.date.today().isoformat()
    for k, v in values.items():
        toml["parameters"][k]["value"] = v
        toml["parameters"][k]["source"] = (
            f"calibrated by python -m hevcool.calibration.cabin ({stamp}); "
            + toml["calibration"]["priors"][k]["meaning"]
        )
    toml["calibration"].pop("result", None)
    toml["calibration"]["sensitivity"] = {"note": SENSITIVITY_NOTE, **sens}
    toml["calibration"]["result"] = {
        "date": stamp,
        "command": "python -m hevcool.calibration.cabin",
        **{k: round(v, 4) for k, v in result.items()},
        "targets_met": ok,
    }
    temporary = TOML_PATH.with_name(TOML_PATH.name + ".tmp")
    temporary.write_text(dump_toml(toml), encoding="utf-8")
    temporary.replace(TOML_PATH)
    print("wrote", TOML_PATH.relative_to(REPO), "(the FMUs that use it are rebuilt with these defaults: make build-fmus)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
