"""Case functions for the tests of hevcool.annual: cheap, analytic, importable by worker processes.

:func:`analytic_trip` returns what ``hevcool.annual.case:run_trip`` returns, from closed-form
functions of the case's climate, so that the annual method's interpolation and its check can be
compared with the exact sum over the trips (:func:`exact_penalty`).
"""

from __future__ import annotations

import hashlib
from pathlib import Path



def exact_baseline(ambient_C: float, solar_W_m2: float) -> float:
    """A/C-off fuel, l/100 km: smooth in ambient (drag), slightly lower with a sun-warmed battery."""
    return 6.75 + 0.012 * (25.0 - ambient_C) + 2e-5 * (ambient_C - 25.0) ** 2 - 1.5e-5 * solar_W_m2


def exact_penalty(ambient_C: float, solar_W_m2: float, rh_percent: float, curvature: float = 1.0) -> float:
    """Cooling penalty, l/100 km: zero below an onset that the sun moves down, then growing
    faster than linearly; more with humid air."""
    excess = max(0.0, ambient_C - 20.0 + 0.015 * solar_W_m2)
    return 0.02 * excess * (1.0 + curvature * 0.08 * excess) * (1.0 + 0.4 * rh_percent / 100.0)


def exact_discomfort(ambient_C: float, solar_W_m2: float, rh_percent: float) -> float:
    """PPD-minutes of a trip with the A/C: more in hotter, sunnier, more humid weather; linear in
    the climate, so that the penalty grid (soak temperature = ambient + k x irradiance, irradiance,
    humidity) interpolates it exactly."""
    return 100.0 + 3.0 * ambient_C + 0.02 * solar_W_m2 + 0.1 * rh_percent


def _trip(case: dict, curvature: float) -> dict:
    T, S, RH = case["ambient_C"], case["solar_W_m2"], case["rh_percent"]
    fuel = exact_baseline(T, S)
    out = {"distance_km": 23.27}
    if case["ac"] == "on":
        fuel += exact_penalty(T, S, RH, curvature)
        out["comfort.ppd_minutes"] = exact_discomfort(T, S, RH)
    return {**out, "fuel_l_per_100km_soc_corrected": fuel}


#: curvature of :func:`analytic_trip`'s penalty, and of :func:`curved_trip`'s
CURVATURE, STRONG_CURVATURE = 0.3, 10.0


def analytic_trip(case: dict) -> dict:
    return _trip(case, CURVATURE)


def curved_trip(case: dict) -> dict:
    """:func:`analytic_trip` with a penalty that curves far more strongly."""
    return _trip(case, STRONG_CURVATURE)


def file_digest(case: dict) -> dict:
    """The SHA-256 of each shipped file the case got (keys ``file.<name>``) and where it was."""
    out = {}
    for key, value in case.items():
        if key.startswith("file."):
            out[f"sha256.{key[5:]}"] = hashlib.sha256(Path(value).read_bytes()).hexdigest()
            out[f"path.{key[5:]}"] = value
    return out


def where_is_hevcool() -> tuple[str, str, str]:
    """(hevcool's module file, the working folder, whether a checkout is found) in this process."""
    import os

    import hevcool
    import hevcool.paths

    try:
        hevcool.paths.fmu_dir()
        checkout = "found"
    except FileNotFoundError:
        checkout = "none"
    return hevcool.__file__, os.getcwd(), checkout


def failing_trip(case: dict) -> dict:
    """Every run fails (as every run does at a tolerance the FMUs refuse)."""
    raise ValueError("tolerance 1 is not in (0, 1)")
