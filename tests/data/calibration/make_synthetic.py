"""Make the synthetic measurements of tests/data/calibration (see README.md there).

    PYTHONPATH=python python tests/data/calibration/make_synthetic.py

The model (hevcool.calibration.measured.simulate, the adapter the calibration itself uses) runs
with the known parameter set TRUTH; each channel passes the first-order sensor lag of tests.toml
(TAU_S), is sampled at the file's times, gets white Gaussian noise of NOISE (seed SEED) and is
rounded to the resolution of a logger (0.01 K, 0.1 g, 1e-4 SoC); a fuel reading below 0 is 0.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from hevcool.calibration.measured.data import Trace
from hevcool.calibration.measured.simulate import Base, predict, simulate
from hevcool.cycles import load_cycle
from hevcool.fmu import FMUInstances

HERE = Path(__file__).resolve().parent
SEED = 20261222
#: the known, non-default parameter set (priors: k_sol_glass 0.39, k_sol_wall 0.53, k_sol_int 0.8,
#: f_int_up 0.4, C_int 200 kJ/K; R_amb_0 0.9 K/W, R_cabin 0.06 K/W, c_cell 1000 J/(kg.K);
#: test mass 2430 kg, drag area 1.02 m2, ...)
TRUTH = {
    "cabin.k_sol_glass": 0.46, "cabin.k_sol_wall": 0.62, "cabin.k_sol_int": 0.72, "cabin.f_int_up": 0.33,
    "cabin.C_int": 235000.0,
    "battery_thermal.R_amb_0": 1.15, "battery_thermal.R_amb_50": 0.55, "battery_thermal.R_cabin": 0.05,
    "battery_thermal.c_cell": 1120.0,
    "vehicle.test_mass_kg": 2480.0, "vehicle.rolling_resistance_coefficient": 0.0100,
    "vehicle.drag_area_m2": 1.05, "driveline.gearbox_drag_torque_Nm": 3.2, "electrical.lv_base_load_W": 280.0,
}
NOISE = {"cabin_K": 0.3, "vent_K": 0.5, "battery_K": 0.2, "soc": 0.005, "fuel_kg": 0.002}
TAU_S = {"cabin_K": 20.0, "vent_K": 5.0, "battery_K": 30.0}
ROUND = {"cabin_K": 2, "vent_K": 2, "battery_K": 2, "soc": 4, "fuel_kg": 4}


def template(name, kind, t, ambient_C, solar, rh, speed_kmh, ac, channels, start):
    n = len(t)
    full = lambda v: np.broadcast_to(np.asarray(v, float), (n,)).copy()  # noqa: E731
    return Trace(name, kind, HERE / name, "", np.asarray(t, float), full(ambient_C) + 273.15, full(solar), full(rh) / 100,
                 full(speed_kmh) / 3.6, ac, {c: np.zeros(n) for c in channels}, start,
                 NOISE, {c: TAU_S.get(c, 0.0) for c in channels})


def tests():
    t_soak = np.arange(0.0, 7200.0 + 1, 60.0)
    solar_soak = 500.0 + 350.0 * np.clip(t_soak / 3600.0, 0, 1)  # the sun rises over the first hour
    t_pd = np.arange(0.0, 1500.0 + 1, 10.0)
    wltc = load_cycle("WLTC")
    t1 = np.arange(0.0, 1020.0 + 1, 1.0)  # WLTC low + medium phases
    v1 = np.interp(t1, wltc.time_s, wltc.speed_kmh)
    nedc = load_cycle("NEDC")
    t2 = np.arange(0.0, 780.0 + 1, 1.0)   # NEDC urban part
    v2 = np.interp(t2, nedc.time_s, nedc.speed_kmh)
    drive_ch = ("cabin_K", "battery_K", "soc", "fuel_kg")
    return {
        "hot_soak.csv": (template("hot_soak.csv", "hot_soak", t_soak, 40.0 + 2.0 * t_soak / 7200, solar_soak, 40.0,
                                  0.0, False, ("cabin_K",), {"cabin_K": 313.15, "battery_K": 313.15}),
                         {"cabin_C": 40.0, "battery_C": 40.0, "rh_percent": 40.0}),
        "pulldown.csv": (template("pulldown.csv", "pulldown", t_pd, 42.0, 850.0, 40.0, 0.0, True,
                                  ("cabin_K", "vent_K"), {"cabin_K": 333.15, "battery_K": 318.15, "interior_K": 343.15}),
                         {"cabin_C": 60.0, "battery_C": 45.0, "interior_C": 70.0}),
        "drive_wltc.csv": (template("drive_wltc.csv", "drive", t1, 33.0, 750.0, 40.0, v1, True, drive_ch,
                                    {"cabin_K": 318.15, "battery_K": 313.15, "soc": 0.55}),
                           {"cabin_C": 45.0, "battery_C": 40.0, "soc": 0.55}),
        "drive_nedc.csv": (template("drive_nedc.csv", "drive", t2, 30.0, 600.0, 50.0, v2, True, drive_ch,
                                    {"cabin_K": 313.15, "battery_K": 310.15, "soc": 0.55}),
                           {"cabin_C": 40.0, "battery_C": 37.0, "soc": 0.55, "validation": True}),
    }


#: the data sets: folder -> (files, the parameters at their TRUTH values; the others at the defaults)
SETS = {
    "cabin": (("hot_soak.csv", "pulldown.csv"), [k for k in TRUTH if k.startswith("cabin.")]),
    "vehicle": (("hot_soak.csv", "pulldown.csv", "drive_wltc.csv", "drive_nedc.csv"), list(TRUTH)),
}


def main() -> int:
    for folder, (files, keys) in SETS.items():
        (HERE / folder).mkdir(exist_ok=True)
        make(HERE / folder, files, {k: TRUTH[k] for k in keys})
    return 0


def make(out: Path, files, truth: dict) -> None:
    from hevcool import fmu_builder

    fmus = {n: str(fmu_builder.build_fmu(n)[0]) for n in ("Cabin", "ThermalSystem")}
    base = Base(fmus=tuple(sorted(fmus.items())))
    rng = np.random.default_rng(SEED)  # the same seed for each set
    lines = ["# synthetic measurements: made by make_synthetic.py (see README.md); do not edit", ""]
    for channel, noise in NOISE.items():
        name = {"cabin_K": "cabin_C", "vent_K": "vent_C", "battery_K": "battery_C", "soc": "soc", "fuel_kg": "fuel_g"}[channel]
        lines += [f"[sensors.{name}]", f"noise = {noise * (1000 if channel == 'fuel_kg' else 1):g}",
                  f"tau_s = {TAU_S.get(channel, 0.0):g}", ""]
    with FMUInstances() as instances:
        for name, (trace, entry) in tests().items():
            if name not in files:
                continue
            pred = predict(trace, simulate(base, truth, trace, instances))
            cols = {"time_s": trace.time_s, "ambient_C": trace.ambient_K - 273.15, "solar_W_m2": trace.solar_W_m2}
            if trace.kind == "drive":
                cols = {"time_s": trace.time_s, "speed_kmh": trace.speed_mps * 3.6, **cols}
            if trace.kind != "hot_soak":
                cols["rh_percent"] = trace.relative_humidity * 100
            if trace.kind == "drive":
                cols["ac"] = np.full(len(trace.time_s), int(trace.ac))
            for channel in trace.measured:
                v = pred[channel] + rng.normal(0.0, NOISE[channel], len(trace.time_s))
                if channel == "fuel_kg":
                    v = np.maximum(v, 0.0)  # white noise on the cumulative reading, which is never negative
                v = np.round(v, ROUND[channel])
                file_col = {"cabin_K": "cabin_C", "vent_K": "vent_C", "battery_K": "battery_C", "soc": "soc",
                            "fuel_kg": "fuel_g"}[channel]
                cols[file_col] = v - 273.15 if channel.endswith("_K") else (v * 1000 if channel == "fuel_kg" else v)
            header = ",".join(cols)
            rows = [",".join(f"{float(cols[c][i]):.6g}" for c in cols) for i in range(len(trace.time_s))]
            (out / name).write_text(f"# {name}: synthetic (make_synthetic.py, seed {SEED})\n{header}\n"
                                    + "\n".join(rows) + "\n", encoding="utf-8")
            lines += [f'[files."{name}"]'] + [f"{k} = {str(v).lower() if isinstance(v, bool) else v}"
                                              for k, v in entry.items()] + [""]
            print("wrote", out / name, file=sys.stderr)
    (out / "tests.toml").write_text("\n".join(lines), encoding="utf-8")


if __name__ == "__main__":
    sys.exit(main())
