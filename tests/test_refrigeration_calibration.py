"""Geometry derivation, calibration record and start state of the refrigeration model (Python side).

The Python component models are the steady states of the Modelica components (CoolProp properties);
the Modelica components themselves are checked at the rating points in test_refrigeration.py.
"""

import math

import numpy as np
import pytest

from hevcool.calibration import heat_exchangers as hx


@pytest.fixture(scope="module")
def toml():
    return hx.load_toml()


@pytest.fixture(scope="module")
def P(toml):
    return hx.parameter_values(toml)


def test_geometry_derivation_gives_the_parameter_values(toml, P):
    for name, value in hx.derived_geometry(toml).items():
        if name == "A_chil":  # calibrated (issue 23): the geometric area times the recorded factor
            rec = toml["calibration"]["result"]["chiller"]
            assert rec["area_geometry"] == pytest.approx(value, rel=1e-5)
            assert P[name] == pytest.approx(rec["area"], rel=1e-9)
            assert P[name] == pytest.approx(value * rec["area_factor"], rel=1e-4)
            continue
        assert P[name] == pytest.approx(value, rel=1e-5), name


def test_geometry_is_plausible(toml):
    evap = hx.evaporator_geometry(toml["geometry"]["evaporator"])["_info"]
    cond = hx.condenser_geometry(toml["geometry"]["condenser"])["_info"]
    # compact louvred-fin cores: 1000-1800 m2 of air-side area per m3 of core
    assert 1000 < evap["area_density"] < 1800 and 1000 < cond["area_density"] < 1800
    assert 1.0 < evap["mass"] < 2.5 and 1.5 < cond["mass"] < 4.0  # kg of aluminium


def test_regression_of_the_record_gives_C1_C2(toml):
    """ln(Nu/Pr^(1/3)) = ln C1 + C2 ln Re over the recorded characterisation points."""
    T = {"evaporator": toml["calibration"]["rating"]["evaporator"]["air_temperature"],
         "condenser": toml["calibration"]["rating"]["condenser"]["air_temperature"]}
    for kind in ("evaporator", "condenser"):
        c = toml["calibration"]["characterisation"][kind]
        Pr = hx.air_properties(T[kind])[2]
        y = np.log(np.array(c["Nu"]) / Pr ** (1 / 3))
        X = np.vstack([np.ones(len(c["Re"])), np.log(c["Re"])]).T
        (lnC1, C2), *_ = np.linalg.lstsq(X, y, rcond=None)
        result = toml["calibration"]["result"][kind]
        assert math.exp(lnC1) == pytest.approx(result["C1"], rel=1e-3)
        assert C2 == pytest.approx(result["C2"], rel=1e-3)
        assert result["capacity_model"] == pytest.approx(result["capacity_rated"], rel=1e-3)
        assert 30 < result["alpha_air_rated"] < 200  # W/(m2 K), effective louvred-fin coefficient


@pytest.mark.parametrize("kind", ["evaporator", "condenser", "chiller"])
def test_python_component_models_at_the_rating_points(toml, P, kind):
    ref = hx.Refrigerant()
    b = hx.rating_inputs(toml, ref, P)[kind]
    r = {"evaporator": hx.evaporator_at, "condenser": hx.condenser_at, "chiller": hx.chiller_at}[kind](ref, P, b)
    assert r["Q"] == pytest.approx(b["Q"], rel=2e-3)


def test_start_state_holds_the_charge(P):
    s = hx.start_parameters(316.15, 0.85, P)
    assert s["M_hi_start"] + s["M_lo_start"] == pytest.approx(0.85, rel=1e-9)
    assert s["p_hi_start"] == pytest.approx(11.0089e5, rel=1e-4)
