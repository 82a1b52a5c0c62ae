"""Checks of the independent cabin reference (numpy/scipy), the calibration and the traces.

* analytic: with constant coefficients, no sun and no occupants the reference equations equal
  the exact solution of the linear RC network (matrix exponential) to 1e-6 K;
* the reference conserves energy (stored sensible energy = integrated boundary heat flows), and
  condensation turns latent into sensible heat without loss;
* the calibrated values come within 2 K and 3 % of the targets of the paper (hot soak 60 C,
  pull-down 4300 s) in the co-simulation they were calibrated in, say truly whether they meet
  them, and reproduce the stored calibration result;
* the CabinFMU defaults equal the parameter file, and the reference CSVs were made with it.
"""

import math
from pathlib import Path

import numpy as np
import pytest

import cabin_analytic
import cabin_equations as ce
import make_cabin_reference as reference
from hevcool.calibration import cabin as calibration
from hevcool.fmu import FMUInstances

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
    err_T = np.abs(res.y.T[:, :6] - exact)[:, [0, 2, 3, 4, 5]].max()
    err_W = np.abs(res.y.T[:, :6] - exact)[:, 1].max()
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


BOUNDARY = ("Q_flow_sol_glass", "Q_flow_sol_wall", "Q_flow_sol_int", "Q_flow_amb_glass",
            "Q_flow_amb_wall", "Q_flow_pas_sen", "Q_flow_vent_sen", "Q_flow_leak_sen")
LATENT = ("Q_flow_vent_lat", "Q_flow_leak_lat", "Q_flow_pas_lat")


@pytest.mark.parametrize("case", ["pull_down", "cold_and_humid"])
def test_reference_energy_balance(cabin_params, cabin_toml, case):
    """Stored sensible energy changes by the integral of the boundary flows, the battery's heat
    and the latent heat of condensation; the latent balance loses exactly that heat. The cold and
    humid case saturates the air (occupants in a cold cabin) so that the fog condenses."""
    from scipy.integrate import quad

    p = cabin_params
    u = reference.scenario_inputs(cabin_toml["scenarios"]["pull_down"])
    u.update(Q_flow_batt=60.0, f_fresh=0.3, n_pas=2.0)
    x0 = np.array([333.15, 0.0335, 328.15, 335.15, 339.15, 333.15, 8e-4])
    if case == "cold_and_humid":
        u.update(T_amb=253.15, phi_amb=1.0, SI=0.0, m_flow_vent=0.0, n_pas=4.0)
        x0 = np.array([278.15, 0.0055, 275.15, 273.15, 279.15, 278.15, 8e-4])
    res = ce.simulate(p, lambda t: u, x0, 3600.0)

    def flows(t):
        return ce.heat_flows(p, res.sol(t), u)

    def integral(f):
        return quad(f, 0.0, 3600.0, limit=400, epsrel=1e-9)[0]

    C = ce.heat_capacities(p)
    dE = float(C @ (res.y[:, -1] - x0))
    E_in = integral(lambda t: sum(flows(t)[k] for k in BOUNDARY) + u["Q_flow_batt"] + flows(t)["Q_flow_cond"])
    assert abs(dE) > 1e6
    assert abs(dE - E_in) < 1e-6 * abs(dE)
    dL = p["rho_air"] * p["V_air"] * p["h_fg"] * (res.y[1, -1] - x0[1])
    L_in = integral(lambda t: sum(flows(t)[k] for k in LATENT) - flows(t)["Q_flow_cond"])
    assert abs(dL - L_in) < 1e-6 * abs(dL) + 1.0
    condensed = integral(lambda t: flows(t)["Q_flow_cond"])
    if case == "cold_and_humid":
        assert condensed > 1e5  # the fog case condenses ...
        assert max(flows(t)["phi_air"] for t in np.linspace(0, 3600, 61)) < 1.05  # ... and holds saturation
    else:
        assert condensed == 0.0


@pytest.fixture(scope="module")
def calibrated(project_fmus, cabin_toml):
    with FMUInstances() as instances:
        return calibration.evaluate(calibration.current_values(cabin_toml), cabin_toml, instances)


def test_the_calibration_says_whether_it_meets_the_targets_and_misses_them_by_little(calibrated, cabin_toml):
    """cabin.toml's result says truly whether its values meet both Table 2 targets in the
    co-simulation (hot soak of the parked vehicle; pull-down with the thermal system and controller
    at maximum A/C), and they come within 2 K and 3 % of them. (With a compressor map fitted to a
    hermetic compressor, tried in issue 23, the least-squares compromise missed both targets.)"""
    targets = cabin_toml["calibration"]["targets"]
    met = all(abs(calibrated[n] - targets[n]["value"]) <= targets[n]["tolerance"]
              for n in ("T_air_hot_soak", "t_pull_down"))
    assert cabin_toml["calibration"]["result"]["targets_met"] == met
    assert abs(calibrated["T_air_hot_soak"] - targets["T_air_hot_soak"]["value"]) < 2.0
    assert abs(calibrated["t_pull_down"] / targets["t_pull_down"]["value"] - 1.0) < 0.03


def test_stored_calibration_result_is_reproduced(calibrated, cabin_toml):
    stored = cabin_toml["calibration"]["result"]
    assert math.isclose(stored["T_air_hot_soak"], calibrated["T_air_hot_soak"], abs_tol=0.01)
    assert math.isclose(stored["t_pull_down"], calibrated["t_pull_down"], abs_tol=5.0)


def test_calibrated_factors_within_bounds(cabin_params, cabin_toml):
    for name, prior in cabin_toml["calibration"]["priors"].items():
        assert prior["lower"] <= cabin_params[name] <= prior["upper"], name


def test_cabin_fmu_carries_the_parameter_file(project_fmus):
    """The check of ``python -m hevcool.calibration.cabin --check``: the built Cabin FMU's defaults
    are cabin.toml's values (the build sets them; CabinFMU.mo keeps the priors)."""
    assert calibration.check_fmu() == []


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
    u = reference.scenario_inputs(cabin_toml["scenarios"]["hot_soak"])
    x0 = reference.hot_soak_initial(cabin_toml, cabin_params)
    t = data["time"].to_numpy()
    res = ce.simulate(cabin_params, lambda _t: u, x0, float(t[-1]), t_eval=t, rtol=1e-8)
    for i, n in enumerate(ce.STATE_NAMES):
        assert np.abs(res.y[i] - data[n].to_numpy()).max() < (1e-8 if n == "W_air" else 1e-4), n
