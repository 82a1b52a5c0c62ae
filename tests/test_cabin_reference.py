"""Checks of the independent cabin reference (numpy/scipy), its calibration and its traces.

* analytic: with constant coefficients, no sun and no occupants the reference equations equal
  the exact solution of the linear RC network (matrix exponential) to 1e-6 K;
* the reference conserves energy (stored sensible energy = integrated boundary heat flows);
* the calibrated factors meet the targets of the paper (hot soak 60 C, pull-down 4300 s);
* the CabinFMU defaults equal the parameter file, and the reference CSVs were made with it.
"""

import math
from pathlib import Path

import numpy as np
import pytest

import cabin_analytic
import cabin_equations as ce
from hevcool.calibration import cabin as calibration

REF = Path(__file__).resolve().parent / "reference"


def rc_case(params):
    p = dict(params, constantCoefficients=True, **cabin_analytic.RC_START)
    return p, dict(cabin_analytic.RC_INPUTS), ce.initial_state(p)


def test_reference_equals_analytic_rc_network(cabin_params):
    p, u, x0 = rc_case(cabin_params)
    times = np.linspace(0.0, 7200.0, 25)
    exact = cabin_analytic.solution(p, u, x0, times)
    res = ce.simulate(p, lambda t: u, x0, times[-1], t_eval=times)
    assert res.success
    err_T = np.abs(res.y.T - exact)[:, [0, 2, 3, 4, 5]].max()
    err_W = np.abs(res.y.T - exact)[:, 1].max()
    assert err_T < 1e-6, f"reference differs from the exact RC solution by {err_T:.2e} K"
    assert err_W < 1e-10
    # the case is not trivial: the temperatures move by tens of kelvin
    assert np.ptp(exact[:, 4]) > 20.0


def test_rc_network_varies_with_every_coefficient(cabin_params):
    """Sanity of the analytic test itself: a 10 % change of any conductance shows up."""
    p, u, x0 = rc_case(cabin_params)
    base = cabin_analytic.solution(p, u, x0, [1800.0])
    for name in ("h_out_0", "h_in_0", "R_glass", "R_wall", "ach_0", "F_glass_int"):
        q = dict(p, **{name: 1.1 * p[name]})
        assert np.abs(cabin_analytic.solution(q, u, x0, [1800.0]) - base).max() > 1e-3, name


def _boundary(hf):
    return (hf["Q_flow_sol_glass"] + hf["Q_flow_sol_wall"] + hf["Q_flow_sol_int"]
            + hf["Q_flow_amb_glass"] + hf["Q_flow_amb_wall"] + hf["Q_flow_pas_sen"]
            + hf["Q_flow_vent_sen"] + hf["Q_flow_leak_sen"])


def test_reference_energy_balance(cabin_params, cabin_toml):
    """Stored sensible energy changes by the integral of the boundary flows (pull-down)."""
    from scipy.integrate import quad

    p = cabin_params
    u = calibration.scenario_inputs(cabin_toml["scenarios"]["pull_down"])
    x0 = np.array([333.15, 0.0335, 328.15, 335.15, 339.15, 333.15])
    res = ce.simulate(p, lambda t: u, x0, 3600.0)
    C = ce.heat_capacities(p)
    dE = float(C @ (res.y[:, -1] - x0))
    E_in, _ = quad(lambda t: _boundary(ce.heat_flows(p, res.sol(t), u)), 0.0, 3600.0,
                   limit=200, epsrel=1e-10)
    assert abs(dE) > 1e6
    assert abs(dE - E_in) < 1e-6 * abs(dE)
    # latent: m h_fg dW = integral of the latent flows
    dL = p["rho_air"] * p["V_air"] * p["h_fg"] * (res.y[1, -1] - x0[1])
    L_in, _ = quad(lambda t: sum(ce.heat_flows(p, res.sol(t), u)[k] for k in
                                 ("Q_flow_vent_lat", "Q_flow_leak_lat", "Q_flow_pas_lat")),
                   0.0, 3600.0, limit=200, epsrel=1e-10)
    assert abs(dL - L_in) < 1e-6 * abs(dL)


def test_calibration_targets_met(cabin_params, cabin_toml):
    result = calibration.evaluate(ce, cabin_params, cabin_toml)
    targets = cabin_toml["calibration"]["targets"]
    for name in ("T_air_hot_soak", "t_pull_down"):
        t = targets[name]
        assert abs(result[name] - t["value"]) <= t["tolerance"], (name, result[name])
    # the stored result is the one the current parameters give
    stored = cabin_toml["calibration"]["result"]
    assert math.isclose(stored["T_air_hot_soak"], result["T_air_hot_soak"], abs_tol=1e-3)
    assert math.isclose(stored["t_pull_down"], result["t_pull_down"], abs_tol=0.5)


def test_calibrated_factors_within_bounds(cabin_params, cabin_toml):
    for name, prior in cabin_toml["calibration"]["priors"].items():
        assert prior["lower"] <= cabin_params[name] <= prior["upper"], name


def test_modelica_defaults_equal_parameter_file(cabin_toml):
    assert calibration.check_modelica(cabin_toml) == []


@pytest.mark.parametrize("name", ["cabin_hot_soak.csv", "cabin_pull_down.csv"])
def test_reference_traces_made_with_current_parameters(name, cabin_params):
    lines = (REF / name).read_text().splitlines()
    head = [line for line in lines if line.startswith("#")]
    assert any("solve_ivp" in line and "rtol 1e-10" in line for line in head)
    (line,) = [line for line in head if line.startswith("# parameters:")]
    stated = dict(item.split("=", 1) for item in line.split(", ")[1:])
    for key, value in cabin_params.items():
        if key.endswith("_start"):
            continue
        assert key in stated, key
        assert str(value) == stated[key] or (
            not isinstance(value, bool) and math.isclose(float(stated[key]), value)
        ), (key, stated[key], value)


def test_reference_trace_reproducible(cabin_params, cabin_toml):
    """The hot-soak CSV is what the reference equations give (re-solved at rtol 1e-8)."""
    data = ce.load_trace(REF / "cabin_hot_soak.csv")
    u = calibration.scenario_inputs(cabin_toml["scenarios"]["hot_soak"])
    x0 = calibration.hot_soak_initial_state(ce, cabin_toml)
    t = data["time"].to_numpy()
    res = ce.simulate(cabin_params, lambda _t: u, x0, float(t[-1]), t_eval=t, rtol=1e-8)
    for i, n in enumerate(ce.STATE_NAMES):
        assert np.abs(res.y[i] - data[n].to_numpy()).max() < (1e-8 if n == "W_air" else 1e-4), n
