"""Stages of ``hevcool calibrate``: weighted least squares over whole measured traces.

Each stage fits its unknowns (:data:`STAGES`) to the channels it owns in the calibration files:

=============  ===================================================  ==========================
stage          unknowns                                             data (channels)
=============  ===================================================  ==========================
cabin          ``cabin.k_sol_glass, k_sol_wall, k_sol_int,          hot soak and pull-down
               f_int_up, C_int`` (priors of data/cabin.toml)        (cabin air, vent air)
battery        ``battery_thermal.R_amb_0, R_amb_50, R_cabin,        drives (battery)
               c_cell``
powertrain     the scalar ``[calibration_ranges]`` of vehicle.toml  drives (fuel, SoC)
=============  ===================================================  ==========================

``joint:cabin+battery+powertrain`` fits the unknowns of several stages together to all their
channels (in a drive also its cabin air): the covariance then holds the stages' cross terms.

The residual of a sample is (simulated sensor reading - measurement) / sensor noise (tests.toml);
the simulated reading passes the sensor's lag and is interpolated to the measurement time. Weak
priors add ``(theta - prior) / sigma`` (Tikhonov, as calibration/cabin.py) unless ``priors=False``.
The sensor noise of a sample is widened by its timing uncertainty (:func:`sample_sigma`).
``scipy.optimize.least_squares`` (trust region, bounded) works on ``x = (theta - prior)/sigma``;
the Jacobian is forward differences of :data:`DIFF_STEP_SIGMA`, whose simulations run in
parallel (:class:`Evaluator`, a process pool).

Statistics at the optimum, with ``J_d`` the Jacobian of the data rows (for traces the secant one
of :func:`secant_jacobian`, across the intervals) and ``s^2 = sum(r_d^2)/(m - n)`` floored at 1
(:func:`residual_scale`): ``C = (J_d^T J_d / s^2 + I)^-1`` (without priors ``s^2 (J_d^T J_d)^-1``);
``stderr = sqrt(diag C)``, ``ci95 = value -+ t_{0.975, m-n} stderr``. A parameter is flagged *not
identified* when the data alone leave it nearly free: its direction carries an eigenvalue of
``J_d^T J_d / s^2`` below 1 (the data say less than the prior does), it correlates with another
beyond |0.95|, its stderr exceeds its value or 0.7 prior sigma, or it ends on a bound.
"""

from __future__ import annotations

import dataclasses
import math
import multiprocessing
import sys
import time
import tomllib
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from .data import DataSet, Trace
from .simulate import Base, predict, simulate

__all__ = ["Unknown", "STAGES", "STAGE_CHANNELS", "Evaluator", "fit_stage", "trace_errors", "CalibrationError"]


class CalibrationError(RuntimeError):
    """A stage cannot run (no data for it, a simulation that fails); one line."""


@dataclasses.dataclass(frozen=True)
class Unknown:
    key: str
    prior: float
    sigma: float
    lower: float
    upper: float
    unit: str
    meaning: str = ""


def _cabin_unknowns() -> list[Unknown]:
    from ...chamber import CABIN_DATA

    with open(CABIN_DATA, "rb") as f:
        priors = tomllib.load(f)["calibration"]["priors"]
    units = {"C_int": "J/K"}
    return [Unknown(f"cabin.{k}", float(p["value"]), float(p["sigma"]), float(p["lower"]), float(p["upper"]),
                    units.get(k, "1"), p.get("meaning", "")) for k, p in priors.items()]


def _battery_unknowns() -> list[Unknown]:
    # priors: the ThermalSystem defaults (data/battery.toml) with the uncertainty stated there or
    # estimated (resistances about +-35 %, the cell heat capacity +-15 %)
    return [Unknown("battery_thermal.R_amb_0", 0.9, 0.3, 0.2, 3.0, "K/W", "battery-ambient resistance at standstill"),
            Unknown("battery_thermal.R_amb_50", 0.47, 0.15, 0.1, 2.0, "K/W", "battery-ambient resistance at 50 km/h"),
            Unknown("battery_thermal.R_cabin", 0.06, 0.02, 0.01, 0.3, "K/W", "battery-cabin interior resistance"),
            Unknown("battery_thermal.c_cell", 1000.0, 150.0, 600.0, 1500.0, "J/(kg.K)", "cell specific heat (the pack's heat capacity)")]


#: powertrain unknowns: the scalar [calibration_ranges] of data/vehicle.toml (prior: the middle of
#: the range, sigma: half of it, bounds: the range widened by half of it on each side)
_POWERTRAIN_KEYS = {"vehicle.test_mass_kg": "kg", "vehicle.rolling_resistance_coefficient": "1",
                    "vehicle.drag_area_m2": "m2", "driveline.gearbox_drag_torque_Nm": "N.m",
                    "electrical.lv_base_load_W": "W"}


def _powertrain_unknowns() -> list[Unknown]:
    from ...powertrain import load_vehicle

    ranges = load_vehicle().calibration.ranges
    out = []
    for key, unit in _POWERTRAIN_KEYS.items():
        lo, hi = sorted(map(float, ranges[key]))
        half = 0.5 * (hi - lo)
        out.append(Unknown(key, lo + half, half, max(lo - half, 1e-9), hi + half, unit, "[calibration_ranges]"))
    return out


STAGES = {"cabin": _cabin_unknowns, "battery": _battery_unknowns, "powertrain": _powertrain_unknowns}
#: the files and channels of each stage
STAGE_CHANNELS = {"cabin": ("cabin_K", "vent_K", "saturation_K", "pulldown_time_s"), "battery": ("battery_K",),
                  "powertrain": ("fuel_kg", "soc")}
STAGE_KINDS = {"cabin": ("hot_soak", "pulldown", "chamber"), "battery": ("drive",), "powertrain": ("drive",)}
#: forward-difference step of the Jacobian, in prior sigmas: the solver's noise needs a finite step
#: (0.01 sigma is within it, docs/calibration.md); fuel and SoC jump with engine starts and EMS
#: thresholds, which a wider step of the powertrain stage averages over
DIFF_STEP_SIGMA = 0.1
DIFF_STEP_SIGMA_STAGE = {"powertrain": 0.3}


#: the intervals' Jacobian (``intervals="secant"``): central differences reaching this many
#: standard errors either side (the ci95's half-width), in SECANT_ROUNDS rounds (each with the
#: previous round's standard errors), at least DIFF_STEP_SIGMA and at most SECANT_MAX_STEP prior
#: sigmas. The traces jump with the controller's discrete events (docs/calibration.md, Statistics):
#: a difference over the interval measures the trend across it, one of 0.1 sigma the jumps
SECANT_REACH = 2.0
SECANT_ROUNDS = 2
SECANT_MAX_STEP = 1.0


def secant_jacobian(x: np.ndarray, h: np.ndarray, lo: np.ndarray, hi: np.ndarray, residuals) -> np.ndarray:
    """Central differences of the data residuals over ``x -+ h`` (scaled variables; clipped to
    the bounds, the difference then over what is left); ``residuals(points)`` gives their vectors."""
    plus = [np.minimum(x + h[j] * np.eye(len(x))[j], hi) for j in range(len(x))]
    minus = [np.maximum(x - h[j] * np.eye(len(x))[j], lo) for j in range(len(x))]
    rs = residuals(plus + minus)
    n = len(x)
    return np.column_stack([(rs[j] - rs[n + j]) / (plus[j][j] - minus[j][j]) for j in range(n)])


def stage_spec(stage: str) -> tuple[list[Unknown], tuple[str, ...], tuple[str, ...]]:
    """(unknowns, channels, kinds of file) of a stage; ``joint:cabin+battery`` joins stages."""
    if stage.startswith("joint:"):
        parts = stage[len("joint:"):].split("+")
        specs = [stage_spec(p) for p in parts]
        return ([u for sp in specs for u in sp[0]], tuple(dict.fromkeys(c for sp in specs for c in sp[1])),
                tuple(dict.fromkeys(k for sp in specs for k in sp[2])))
    return STAGES[stage](), STAGE_CHANNELS[stage], STAGE_KINDS[stage]


def stage_traces(stage: str, traces) -> list[Trace]:
    _, channels, kinds = stage_spec(stage)
    return [t for t in traces if t.kind in kinds and any(c in t.measured for c in channels)]


# --- parallel simulations ------------------------------------------------------------------------

_WORKER_INSTANCES = None


def _job(args):
    base, overrides, trace = args
    global _WORKER_INSTANCES
    from ...fmu import FMUInstances

    if _WORKER_INSTANCES is None:
        _WORKER_INSTANCES = FMUInstances()
    try:
        return predict(trace, simulate(base, overrides, trace, _WORKER_INSTANCES)), None
    except Exception as exc:  # noqa: BLE001 - reported as one line by the caller
        return None, f"{type(exc).__name__}: {exc}".splitlines()[0]


class Evaluator:
    """Simulations of (parameters, trace) pairs, on ``workers`` processes (1: in this process)."""

    def __init__(self, base: Base, workers: int = 2, progress=None):
        self.base, self.workers, self.progress = base, max(1, int(workers)), progress
        self._pool = None
        self.simulations = 0

    def __enter__(self):
        if self.workers > 1:
            self._pool = ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context("spawn"))
        return self

    def __exit__(self, *exc):
        if self._pool is not None:
            self._pool.shutdown(cancel_futures=True)

    def run(self, points: list[dict], traces: list[Trace], label: str = "") -> list[list[dict]]:
        """For each parameter point, the predicted channels of each trace."""
        jobs = [(self.base, p, t) for p in points for t in traces]
        results = []
        mapped = self._pool.map(_job, jobs) if self._pool is not None else map(_job, jobs)
        for k, (out, error) in enumerate(mapped, start=1):
            if error is not None:
                p, t = jobs[k - 1][1], jobs[k - 1][2]
                raise CalibrationError(f"the simulation of {t.name} with {_fmt(p)} failed: {error}")
            results.append(out)
            if self.progress is not None:
                self.progress(label, k, len(jobs))
        self.simulations += len(jobs)
        n = len(traces)
        return [results[i * n:(i + 1) * n] for i in range(len(points))]


def _fmt(p: dict) -> str:
    return ", ".join(f"{k} = {v:.5g}" for k, v in p.items()) or "the start values"


# --- residuals and statistics --------------------------------------------------------------------


#: timing uncertainty of a sample, as a share of the trace's median sampling step: a reading
#: stands for the signal within half a step either side (docs/calibration.md, Statistics)
TIMING_SHARE = 0.5


def sample_sigma(trace: Trace, channel: str, predicted: np.ndarray) -> np.ndarray:
    """One standard deviation of each sample's residual, file units: the sensor noise and the
    timing uncertainty, ``sqrt(noise² + (dy/dt · TIMING_SHARE · step)²)`` with dy/dt the simulated
    reading's rate. Where a channel jumps (the chiller valve, a compressor limit, an engine start)
    a shift of the event by a second or two moves the reading by much more than the noise; without
    this term those few samples dominate the fit and make its objective jump with the parameters."""
    if len(trace.time_s) < 2:
        return np.full(len(trace.time_s), trace.noise[channel])
    step = float(np.median(np.diff(trace.time_s)))
    rate = np.gradient(predicted, trace.time_s)
    return np.sqrt(trace.noise[channel] ** 2 + (rate * TIMING_SHARE * step) ** 2)


def _residuals(traces: list[Trace], predicted: list[dict], channels) -> np.ndarray:
    parts = []
    for t, pred in zip(traces, predicted):
        for c in channels:
            if c in t.measured and c in pred:
                parts.append((pred[c] - t.measured[c]) / sample_sigma(t, c, pred[c]))
    return np.concatenate(parts) if parts else np.zeros(0)


def trace_errors(traces: list[Trace], predicted: list[dict], channels) -> dict:
    """Per trace and channel: RMSE and largest |error|, in file units (K, g, SoC, W)."""
    out = {}
    for t, pred in zip(traces, predicted):
        row = {}
        for c in channels:
            if c in t.measured and c in pred:
                e = pred[c] - t.measured[c]
                scale, unit = (1000.0, "g") if c == "fuel_kg" else \
                    (1.0, {"soc": "1", "compressor_W": "W", "pulldown_time_s": "s"}.get(c, "K"))
                row[_file_name(c)] = {"rmse": float(np.sqrt(np.mean(e ** 2)) * scale),
                                      "max_error": float(np.max(np.abs(e)) * scale), "unit": unit,
                                      "samples": int(e.size)}
        out[t.name] = row
    return out


def _file_name(channel: str) -> str:
    from .data import CHANNELS, TARGET_CHANNELS

    return next(f for f, si in {**CHANNELS, **TARGET_CHANNELS}.items() if si == channel)


def residual_scale(rd: np.ndarray, n: int) -> tuple[float, float, int]:
    """(s² = Σ r²/(m - n), the scale of the intervals, degrees of freedom). The stated noise is a
    floor: the scale is ``max(s², 1)``; with no more samples than unknowns (scalar targets) s² is
    not defined (nan) and the scale is 1, the stated uncertainties as given."""
    m = rd.size
    if m <= n:
        return float("nan"), 1.0, 0
    s2 = float(rd @ rd) / (m - n)
    return s2, max(s2, 1.0), m - n


def statistics(unknowns: list[Unknown], theta: np.ndarray, Jd: np.ndarray, rd: np.ndarray, priors: bool) -> dict:
    """Covariance, intervals, correlation and identifiability warnings (see the module docs) from
    the data Jacobian ``Jd`` (scaled variables x = (theta - prior)/sigma) and residuals ``rd``."""
    from scipy import stats

    n = len(unknowns)
    s2, scale, dof = residual_scale(rd, n)
    lam, V = np.linalg.eigh(Jd.T @ Jd / scale)
    lam = np.maximum(lam, 0.0)
    cov_x = (V / (lam + (1.0 if priors else 1e-12))) @ V.T
    sig = np.array([u.sigma for u in unknowns])
    cov = cov_x * np.outer(sig, sig)
    stderr = np.sqrt(np.maximum(np.diag(cov), 0.0))
    with np.errstate(invalid="ignore", divide="ignore"):
        corr = cov / np.outer(stderr, stderr)
    corr = np.nan_to_num(corr)
    tq = float(stats.t.ppf(0.975, dof)) if dof > 0 else float(stats.norm.ppf(0.975))
    # what the data alone say: principal directions of the data information, in prior-sigma units
    sv = np.sqrt(lam)
    flags = {u.key: [] for u in unknowns}
    for value, v in zip(sv, V.T):
        if value < 1.0:
            main = [unknowns[j].key for j in np.argsort(-np.abs(v)) if abs(v[j]) > 0.3]
            for key in main:
                flags[key].append(f"the data hardly constrain the direction {_direction(v, unknowns)} "
                                  f"(singular value {value:.3g} < 1: less than the prior says)")
    for i in range(n):
        for j in range(i + 1, n):
            if abs(corr[i, j]) > 0.95:
                msg = f"correlated with {{}} (r = {corr[i, j]:+.3f}): the data fix only their combination"
                flags[unknowns[i].key].append(msg.format(unknowns[j].key))
                flags[unknowns[j].key].append(msg.format(unknowns[i].key))
    for i, u in enumerate(unknowns):
        if stderr[i] > abs(theta[i]):
            flags[u.key].append(f"stderr {stderr[i]:.3g} is larger than the value {theta[i]:.3g}")
        if stderr[i] > 0.7 * u.sigma:
            flags[u.key].append(f"stderr {stderr[i]:.3g} is not much below the prior sigma {u.sigma:.3g}: "
                                f"the value comes mostly from the prior")
        if theta[i] <= u.lower + 1e-6 * u.sigma or theta[i] >= u.upper - 1e-6 * u.sigma:
            flags[u.key].append(f"at its bound [{u.lower:g}, {u.upper:g}]: the interval is not valid")
    fit_warning = None
    if dof > 0 and s2 > 1.0 + 3.0 * math.sqrt(2.0 / dof):
        fit_warning = (f"the residuals are larger than the stated sensor noise (s² = {s2:.3g}, expected 1 ± "
                       f"{math.sqrt(2.0 / dof):.2g}): model error, a noise stated too small, or a fit stopped "
                       f"off its optimum; the intervals are scaled by s but may be too narrow")
    params = {}
    for i, u in enumerate(unknowns):
        params[u.key] = {"value": float(theta[i]), "stderr": float(stderr[i]),
                         "ci95": [float(theta[i] - tq * stderr[i]), float(theta[i] + tq * stderr[i])],
                         "unit": u.unit, "prior": u.prior, "prior_sigma": u.sigma, "bounds": [u.lower, u.upper],
                         "identified": not flags[u.key], "warnings": list(dict.fromkeys(flags[u.key]))}
    return {"parameters": params, "correlation": {"keys": [u.key for u in unknowns], "matrix": corr.tolist()},
            "covariance": cov.tolist(), "residual_variance": None if math.isnan(s2) else s2, "fit_warning": fit_warning, "samples": int(rd.size),
            "dof": dof, "t_975": tq, "singular_values": sorted(sv.tolist(), reverse=True)}


def _direction(v: np.ndarray, unknowns: list[Unknown]) -> str:
    terms = [f"{v[j]:+.2f} {unknowns[j].key}" for j in np.argsort(-np.abs(v)) if abs(v[j]) > 0.3]
    return "(" + " ".join(terms) + ")"


# --- one stage -----------------------------------------------------------------------------------


def fit_stage(stage: str, data: DataSet, evaluator: Evaluator, fixed: dict, priors: bool = True,
              start: dict | None = None, max_nfev: int = 30, intervals: str = "auto", log=print) -> dict:
    """Fit the unknowns of ``stage`` (with the earlier stages' values ``fixed``); returns the
    statistics (:func:`statistics`; with ``intervals`` "secant" from the Jacobian of
    :func:`secant_jacobian` across the intervals; "auto": secant when a calibration file is a
    trace, the solver's Jacobian for scalar targets alone), the per-trace errors and the solver's
    report."""
    from scipy.optimize import least_squares

    unknowns, channels, _ = stage_spec(stage)
    cal = stage_traces(stage, data.calibration())
    val = stage_traces(stage, data.validation())
    if not cal:
        raise CalibrationError(f"stage {stage}: no calibration file measures {', '.join(channels)}")
    prior = np.array([u.prior for u in unknowns])
    sig = np.array([u.sigma for u in unknowns])
    lo = (np.array([u.lower for u in unknowns]) - prior) / sig
    hi = (np.array([u.upper for u in unknowns]) - prior) / sig
    theta0 = np.array([(start or {}).get(u.key, u.prior) for u in unknowns])
    x0 = np.clip((theta0 - prior) / sig, lo + 1e-9, hi - 1e-9)
    keys = [u.key for u in unknowns]
    cache: dict[bytes, np.ndarray] = {}
    iteration = [0]

    def point(x):
        return {**fixed, **{k: float(v) for k, v in zip(keys, prior + sig * x)}}

    def data_residuals(xs: list[np.ndarray], label: str) -> list[np.ndarray]:
        todo = [x for x in xs if x.tobytes() not in cache]
        if todo:
            for x, pred in zip(todo, evaluator.run([point(x) for x in todo], cal, label)):
                cache[x.tobytes()] = _residuals(cal, pred, channels)
        return [cache[x.tobytes()] for x in xs]

    def full(x, rd):
        return np.concatenate([rd, x]) if priors else rd

    def fun(x):
        rd, = data_residuals([np.asarray(x, float)], f"{stage}: residuals")
        return full(x, rd)

    def steps(x):
        h = np.full(len(x), DIFF_STEP_SIGMA_STAGE.get(stage, DIFF_STEP_SIGMA))
        return np.where(x + h > hi, -h, h)  # step backwards at an upper bound

    def jac(x):
        x = np.asarray(x, float)
        iteration[0] += 1
        h = steps(x)
        pts = [x] + [x + h[j] * np.eye(len(x))[j] for j in range(len(x))]
        rs = data_residuals(pts, f"{stage}: Jacobian {iteration[0]}")
        J = np.column_stack([(rs[j + 1] - rs[0]) / h[j] for j in range(len(x))])
        log(f"  {stage} iteration {iteration[0]}: cost {0.5 * float(rs[0] @ rs[0]):.4g}; "
            + ", ".join(f"{k.split('.', 1)[1]} {v:.4g}" for k, v in zip(keys, prior + sig * x)))
        return np.vstack([J, np.eye(len(x))]) if priors else J

    t0 = time.perf_counter()
    sol = least_squares(fun, x0, jac=jac, bounds=(lo, hi), x_scale=1.0, xtol=1e-3, ftol=1e-6, gtol=1e-6,
                        max_nfev=max_nfev, method="trf")
    x = sol.x
    J = jac(x)
    Jd = J[:-len(x)] if priors else J
    rd = data_residuals([x], "")[0]
    stats = statistics(unknowns, prior + sig * x, Jd, rd, priors)
    if intervals == "secant" or (intervals == "auto" and any(t.kind != "chamber" for t in cal)):
        linear = {k: {"stderr": p["stderr"], "ci95": p["ci95"]} for k, p in stats["parameters"].items()}
        steps = []
        for round_ in range(1, SECANT_ROUNDS + 1):
            stderr_x = np.sqrt(np.diag(np.asarray(stats["covariance"]))) / sig
            h = np.clip(SECANT_REACH * stderr_x, DIFF_STEP_SIGMA, SECANT_MAX_STEP)
            Jd = secant_jacobian(x, h, lo, hi, lambda xs, r=round_: data_residuals(xs, f"{stage}: secants {r}"))
            stats = statistics(unknowns, prior + sig * x, Jd, rd, priors)
            steps.append((sig * h).tolist())
        stats["intervals"] = {"method": "secant", "rounds": SECANT_ROUNDS, "steps": steps, "linearised": linear}
    else:
        stats["intervals"] = {"method": "linearised"}
    theta = prior + sig * x
    values = {k: float(v) for k, v in zip(keys, theta)}
    final = {**fixed, **values}
    pred_cal = evaluator.run([final], cal, f"{stage}: final")[0]
    pred_val = evaluator.run([final], val, f"{stage}: validation")[0] if val else []
    return {"stage": stage, "values": values, **stats,
            "solver": {"message": sol.message, "status": int(sol.status), "evaluations": int(sol.nfev),
                       "jacobians": iteration[0], "cost": float(sol.cost), "wall_time_s": time.perf_counter() - t0,
                       "priors": priors},
            "calibration_files": trace_errors(cal, pred_cal, channels),
            "validation_files": trace_errors(val, pred_val, channels) if val else {},
            "_predicted": {t.name: p for t, p in zip(cal + val, pred_cal + pred_val)}}


def progress_printer(stream=sys.stderr):
    """A progress callback printing one line per batch (a bar on a terminal)."""
    bar = {}

    def update(label: str, done: int, total: int) -> None:
        if not label:
            return
        if stream.isatty():
            stream.write(f"\r{label}: {done}/{total} simulations")
            if done == total:
                stream.write("\n")
        elif done == total:
            stream.write(f"{label}: {total} simulations\n")
        stream.flush()
        bar[label] = done

    return update
