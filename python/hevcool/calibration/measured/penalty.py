"""The uncertainty of the answer: the calibrated covariance carried to the hot-WLTC cooling penalty.

The penalty is that of ``hevcool compare``: the charge-balanced WLTC fuel
(``fuel_l_per_100km_soc_corrected``) of scenario ``paper-hot`` minus that of ``paper-baseline``
(A/C off), both with the calibrated vehicle. Linearised: ``g_j = (P(theta + h_j e_j) - P(theta)) / h_j``
with ``h_j`` one standard error of parameter j (forward differences, stepping back at an upper
bound), and ``sigma_P^2 = g^T C g`` with the covariance C of the fit; the same for the hot fuel.
"""

from __future__ import annotations

import math

import numpy as np

from ...cosim import Climate, CoSimulation, RunOptions
from ...fmu import FMUInstances
from .simulate import Base, resolve

__all__ = ["penalty", "penalty_uncertainty"]

HOT, BASELINE, CYCLE = "paper-hot", "paper-baseline", "WLTC"
FUEL = "fuel_l_per_100km_soc_corrected"

_INSTANCES = None


def _fuel(base: Base, values: dict, scenario_name: str, instances) -> float:
    from ...cases import case_arguments

    args = case_arguments({"cycle": CYCLE, "scenario": scenario_name})
    r = resolve(base, values)
    sim = CoSimulation(args.cycle, Climate(**args.scenario.climate_kwargs()),
                       RunOptions(**args.scenario.options_kwargs(), **args.options), fmus=r.fmus,
                       vehicle=r.vehicle, instances=instances)
    return float(sim.run().summary[FUEL])


def penalty(job) -> tuple[float, float, float]:
    """(hot fuel, baseline fuel, penalty) in l/100 km for ``job = (base, values)``."""
    global _INSTANCES
    base, values = job
    if _INSTANCES is None:
        _INSTANCES = FMUInstances()
    hot = _fuel(base, values, HOT, _INSTANCES)
    baseline = _fuel(base, values, BASELINE, _INSTANCES)
    return hot, baseline, hot - baseline


def penalty_uncertainty(base: Base, values: dict, fitted: dict, pool=None, log=print) -> dict:
    """The penalty at ``values`` and its standard deviation from ``fitted`` (key -> entry with
    ``value``, ``stderr``, ``bounds``, and the stage covariance ``cov`` with its ``keys``)."""
    keys, cov = fitted["keys"], np.asarray(fitted["cov"])
    steps = []
    for k, key in enumerate(keys):
        p = fitted["parameters"][key]
        h = max(p["stderr"], 1e-3 * p["prior_sigma"])
        if p["value"] + h > p["bounds"][1]:
            h = -h
        steps.append(h)
    jobs = [(base, values)] + [(base, {**values, key: values[key] + h}) for key, h in zip(keys, steps)]
    log(f"penalty: {len(jobs)} hot/baseline pairs of {CYCLE} ({HOT} against {BASELINE})")
    results = list(pool.map(penalty, jobs)) if pool is not None else [penalty(j) for j in jobs]
    hot, baseline, p0 = results[0]
    g = np.array([(r[2] - p0) / h for r, h in zip(results[1:], steps)])
    g_hot = np.array([(r[0] - hot) / h for r, h in zip(results[1:], steps)])
    sigma = math.sqrt(max(float(g @ cov @ g), 0.0))
    return {"cycle": CYCLE, "hot_scenario": HOT, "baseline_scenario": BASELINE, "quantity": FUEL,
            "hot_l_per_100km": hot, "hot_stderr_l_per_100km": math.sqrt(max(float(g_hot @ cov @ g_hot), 0.0)),
            "baseline_l_per_100km": baseline, "penalty_l_per_100km": p0,
            "penalty_stderr_l_per_100km": sigma, "penalty_percent": 100.0 * p0 / baseline,
            "penalty_percent_stderr": 100.0 * sigma / baseline,
            "gradient_l_per_100km_per_unit": dict(zip(keys, g.tolist())), "steps": dict(zip(keys, steps)),
            "method": "linearised: forward differences of one stderr per parameter, sigma^2 = g^T C g"}
