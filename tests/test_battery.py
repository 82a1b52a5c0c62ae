"""The battery FMU (built from source) against exact solutions of the paper's eqs. 4-7.

Reference: ``python/hevcool/data/battery.toml`` (every parameter and its source) and the
equations of ``modelica/HEVCooling/Battery`` re-implemented below in numpy. Tolerances:

* steady state with the pump on and a constant chiller duty: every temperature within 0.01 K of
  the exact algebraic steady state (solved here with scipy to 1e-12 K);
* step response with the pump off: the fitted time constant within 1 % of
  C_batt/(1/R_amb + 1/R_cabin);
* pump on: at every output sample the outlet temperature is the exact solution of eq. 7 and the
  heat flow equals the log-mean temperature difference over R_clnt (1e-9 relative);
* energy balance over a run with switching inputs: the change of the stored energies equals the
  integrated heat flows within 0.5 % (battery alone, eq. 4, and the whole FMU);
* R_amb at 0 and 50 km/h equals Table 3.
"""

import math
import time
import tomllib
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description
from scipy.optimize import curve_fit, fsolve

import hevcool
from hevcool import fmu_builder
from hevcool.fmu import FMUModel, simulate

DATA = Path(hevcool.__file__).parent / "data" / "battery.toml"
TOL = 1e-8
KMH = 1 / 3.6


@pytest.fixture(scope="module")
def fmu():
    return fmu_builder.build_fmu("Battery")[0]


@pytest.fixture(scope="module")
def toml():
    with open(DATA, "rb") as f:
        return tomllib.load(f)


@pytest.fixture(scope="module")
def P(toml):
    return {name: float(entry["value"]) for name, entry in toml["parameters"].items()}


# ---- the model's equations in numpy -----------------------------------------------------------


def heat_capacity(P):
    return P["n_cells"] * P["m_cell"] * P["c_cell"] + P["n_modules"] * (
        P["m_module_al"] * P["c_al"] + P["m_module_polymer"] * P["c_polymer"] + P["m_module_cu"] * P["c_cu"])


def cp(P, T):
    return P["cp_clnt"] + P["dcp_dT_clnt"] * (T - P["T_ref"])


def h(P, T):
    d = T - P["T_ref"]
    return d * (P["cp_clnt"] + 0.5 * P["dcp_dT_clnt"] * d)


def r_amb(P, v):
    f = lambda v: (v**2 + P["v_eps"] ** 2) ** (0.5 * P["n_amb"]) - P["v_eps"] ** P["n_amb"]  # noqa: E731
    g0 = 1 / P["R_amb_0"]
    return 1 / (g0 + (1 / P["R_amb_50"] - g0) * f(v) / f(P["v_50"]))


def pipe(P, T_b, T_in, m):
    """Eq. 7 in the exact form of CoolingPipe: outlet temperature, mean cp, heat to the coolant."""
    T_out0 = T_b - (T_b - T_in) * np.exp(-1 / (P["R_clnt"] * m * cp(P, T_in)))
    c = cp(P, 0.5 * (T_in + T_out0))
    T_out = T_b - (T_b - T_in) * np.exp(-1 / (P["R_clnt"] * m * c))
    return T_out, c, m * c * (T_out - T_in)


def steady_state(P, Q_gen, T_amb, T_cabin_int, v, Q_chiller, m):
    """Exact steady state with the pump on: every mixing volume at its inlet temperature,
    battery balance (eq. 4) zero, coolant enthalpy rise in the pipe = chiller duty."""
    R_a = r_amb(P, v)

    def residual(x):
        T_b, T_in = x
        T_out, _, Q = pipe(P, T_b, T_in, m)
        return [(T_amb - T_b) / R_a + (T_cabin_int - T_b) / P["R_cabin"] + Q_gen - Q,
                (m * (h(P, T_out) - h(P, T_in)) - Q_chiller) / 1000.0]

    G = 1 / R_a + 1 / P["R_cabin"]
    T_b0 = (T_amb / R_a + T_cabin_int / P["R_cabin"] + Q_gen - Q_chiller) / G
    T_b, T_in = fsolve(residual, [T_b0, T_b0 - 3.0], xtol=1e-12)
    assert np.max(np.abs(residual([T_b, T_in]))) < 1e-9
    T_out = pipe(P, T_b, T_in, m)[0]
    return {"T_batt": T_b, "T_clnt_in": T_in, "T_clnt_out": T_out, "T_chiller_in": T_out,
            "T_chiller_out": T_in}


# ---- parameters ----------------------------------------------------------------------------------


def test_parameter_defaults_equal_parameter_file(fmu, P, toml):
    md = read_model_description(str(fmu))
    start = {v.name: v.start for v in md.modelVariables if v.causality == "parameter"}
    assert set(start) == set(P), "every FMU parameter is in battery.toml and vice versa"
    for name, value in P.items():
        assert math.isclose(float(start[name]), value, rel_tol=1e-12), name
    with FMUModel(fmu) as model:
        C = model.get(["cooling.pack.C"])[0]
    assert C == pytest.approx(heat_capacity(P), rel=1e-12)
    assert C == pytest.approx(toml["derived"]["C_batt"]["value"], rel=1e-12)
    assert heat_capacity(P) / (1 / P["R_amb_0"] + 1 / P["R_cabin"]) == pytest.approx(
        toml["derived"]["tau_pump_off"]["value"], abs=0.01)
    assert r_amb(P, 130 * KMH) == pytest.approx(toml["derived"]["R_amb_130"]["value"], abs=1e-4)


def test_r_amb_meets_table_3_and_extrapolates_smoothly(fmu, P):
    speeds = np.linspace(0.0, 130.0, 27) * KMH
    values = []
    with FMUModel(fmu) as model:
        model.initialize({"v_veh": 0.0})
        for v in speeds:
            model.set({"v_veh": v})
            values.append(model.get(["R_amb"])[0])
        model.set({"v_veh": 50 * KMH})
        assert model.get(["R_amb"])[0] == pytest.approx(0.47, rel=1e-12)  # Table 3, 50 km/h
    values = np.array(values)
    assert values[0] == pytest.approx(0.9, rel=1e-12)  # Table 3, 0 km/h
    assert np.all(np.diff(values) < 0), "R_amb falls monotonically with speed"
    assert np.allclose(values, r_amb(P, speeds), rtol=1e-12)
    assert 0.28 < values[-1] < 0.33  # 130 km/h: 0.301 K/W


# ---- eqs. 4-7: steady state, step response, LMTD ----------------------------------------------------

STEADY_CASES = {
    "hot, 50 km/h": dict(Q_gen=800.0, T_amb=313.15, T_cabin_int=303.15, v_veh=50 * KMH, Q_flow_chiller=1000.0),
    "parked, high load": dict(Q_gen=2500.0, T_amb=308.15, T_cabin_int=298.15, v_veh=0.0, Q_flow_chiller=2600.0),
}


@pytest.mark.parametrize("case", sorted(STEADY_CASES))
def test_steady_state_with_pump_on_equals_exact_algebraic_steady_state(fmu, P, case):
    inputs = dict(STEADY_CASES[case], pump_on=1.0)
    exact = steady_state(P, inputs["Q_gen"], inputs["T_amb"], inputs["T_cabin_int"], inputs["v_veh"],
                         inputs["Q_flow_chiller"], P["m_flow_nominal"])
    df = simulate(fmu, 60000.0, inputs=inputs, outputs=list(exact) + ["Q_flow_clnt", "m_flow"],
                  step=1000.0, tolerance=TOL)
    last = df.iloc[-1]
    for name, value in exact.items():
        assert abs(last[name] - value) < 0.01, f"{name}: FMU {last[name]:.6f} K, exact {value:.6f} K"
    assert last["m_flow"] == pytest.approx(P["m_flow_nominal"], rel=1e-12)
    # all the duty passes through the battery (eq. 4 at steady state)
    assert -last["Q_flow_clnt"] == pytest.approx(inputs["Q_flow_chiller"], rel=1e-5)


def test_step_response_with_pump_off_has_the_exact_time_constant(fmu, P):
    inputs = dict(Q_gen=200.0, T_amb=313.15, T_cabin_int=303.15, v_veh=0.0, pump_on=0.0, Q_flow_chiller=0.0)
    T0 = 298.15
    df = simulate(fmu, 8000.0, inputs=inputs, outputs=["T_batt", "m_flow"], step=10.0, tolerance=TOL)
    t, T = df.index.to_numpy(), df["T_batt"].to_numpy()
    G = 1 / P["R_amb_0"] + 1 / P["R_cabin"]
    tau_exact = heat_capacity(P) / G
    T_inf_exact = (inputs["T_amb"] / P["R_amb_0"] + inputs["T_cabin_int"] / P["R_cabin"] + inputs["Q_gen"]) / G

    (T_inf, tau), _ = curve_fit(lambda t, T_inf, tau: T_inf - (T_inf - T0) * np.exp(-t / tau), t, T,
                                p0=[T0 + 10.0, 1000.0])
    assert abs(tau / tau_exact - 1) < 0.01, f"tau {tau:.1f} s, exact {tau_exact:.1f} s"
    assert abs(T_inf - T_inf_exact) < 0.01 * (T_inf_exact - T0)
    first_order = T_inf_exact - (T_inf_exact - T0) * np.exp(-t / tau_exact)
    assert np.max(np.abs(T - first_order)) < 0.01 * (T_inf_exact - T0)
    assert df["m_flow"].iloc[-1] == pytest.approx(P["m_flow_min"], rel=1e-12)


def varying_inputs(t):
    """Pump on, load and speed varying (for the eq. 7 check)."""
    return {
        "Q_gen": 900.0 + 700.0 * math.sin(2 * math.pi * t / 600.0),
        "T_amb": 308.15,
        "T_cabin_int": 300.15,
        "v_veh": min(t / 1800.0, 1.0) * 130 * KMH,
        "pump_on": 1.0,
        "Q_flow_chiller": 1200.0,
    }


def test_outlet_temperature_satisfies_eq_7_at_every_sample(fmu, P):
    df = simulate(fmu, 1800.0, inputs={k: (lambda t, k=k: varying_inputs(t)[k]) for k in varying_inputs(0)},
                  outputs=["T_batt", "T_clnt_in", "T_clnt_out", "m_flow", "Q_flow_clnt"], step=1.0,
                  parameters={"T_batt_start": 303.15, "T_supply_start": 293.15}, tolerance=1e-6)
    T_b, T_in, T_out = (df[c].to_numpy() for c in ("T_batt", "T_clnt_in", "T_clnt_out"))
    m, Q_to_coolant = df["m_flow"].to_numpy(), -df["Q_flow_clnt"].to_numpy()
    assert np.all(m == P["m_flow_nominal"])
    T_out_exact, c, Q_exact = pipe(P, T_b, T_in, m)
    assert np.max(np.abs(T_out - T_out_exact)) < 1e-9
    assert np.max(np.abs(Q_to_coolant - Q_exact)) < 1e-6
    # eq. 7: Q = dT_ln/R_clnt = m c (T_out - T_in), dT_ln the log-mean temperature difference
    assert np.all(np.abs(T_b - T_in) > 0.5), "the check needs a temperature difference"
    dT_ln = (T_out - T_in) / np.log((T_b - T_in) / (T_b - T_out))
    assert np.max(np.abs(Q_to_coolant / (dT_ln / P["R_clnt"]) - 1)) < 1e-9
    assert np.max(np.abs(Q_to_coolant / (m * c * (T_out - T_in)) - 1)) < 1e-12
    # and the coolant's enthalpy rise is that heat (the mean cp of the pipe)
    assert np.max(np.abs(m * (h(P, T_out) - h(P, T_in)) / Q_to_coolant - 1)) < 1e-5


def test_pipe_is_finite_as_the_flow_vanishes(fmu, P):
    """With m_flow_min = 0 and the pump off the exponent is -inf: T_out = T_b, no exchange."""
    with FMUModel(fmu, parameters={"m_flow_min": 0.0, "T_batt_start": 310.0}, tolerance=TOL) as model:
        model.initialize({"pump_on": 0.0, "Q_gen": 100.0})
        for _ in range(100):
            model.step(10.0)
        T_b, T_out, Q, m = model.get(["T_batt", "T_clnt_out", "Q_flow_clnt", "m_flow"])
    assert m == 0.0 and Q == 0.0 and T_out == T_b and math.isfinite(T_b)


# ---- energy balance --------------------------------------------------------------------------------


def switching_inputs(t):
    """Pump and chiller switching, load pulses, speed and ambient changing."""
    phase = int(t // 300) % 4
    pump = 1.0 if phase in (0, 2) else 0.0
    return {
        "Q_gen": 1500.0 if int(t // 100) % 3 else 200.0,
        "T_amb": 306.15 + 4.0 * math.sin(2 * math.pi * t / 2400.0),
        "T_cabin_int": 301.15 - 3.0 * min(t / 3600.0, 1.0),
        "v_veh": (0.5 + 0.5 * math.sin(2 * math.pi * t / 900.0)) * 120 * KMH,
        "pump_on": pump,
        # chiller with the pump (phases 0, 2), but also on once while the pump is off (phase 3)
        "Q_flow_chiller": 1800.0 if pump or phase == 3 else 0.0,
    }


BALANCE = ("E_batt", "E_clnt", "Q_flow_amb", "Q_flow_cabin", "Q_flow_clnt", "Q_flow_gen", "Q_flow_chiller_removed")


def balance_grid(stop=3600.0, period=300.0, fine=0.05, fine_for=30.0):
    """Communication points: 1 s, and 0.05 s for 30 s after each switching instant, so that the
    trapezoidal rule resolves the fast coolant transients (a few seconds) after pump and chiller
    switching."""
    points = set(np.arange(0.0, stop + 0.5, 1.0).round(6))
    for t0 in np.arange(0.0, stop, period):
        points |= set(np.arange(t0, t0 + fine_for, fine).round(6))
    return np.array(sorted(points))


def test_energy_balance_over_a_switching_run(fmu, P):
    starts = {"T_batt_start": 303.15, "T_supply_start": 295.15, "T_return_start": 300.15,
              "T_tank_start": 299.15, "T_chiller_start": 293.15}
    grid = balance_grid()
    i_Eb, i_Ec, i_amb, i_cab, i_clnt, i_gen, i_chl = range(len(BALANCE))
    in_sys = in_batt = abs_flows = 0.0
    with FMUModel(fmu, parameters=starts, tolerance=1e-10) as model:
        model.initialize(switching_inputs(0.0))
        first = model.get(BALANCE)
        for t_a, t_b in zip(grid[:-1], grid[1:]):
            model.set(switching_inputs(t_a))
            a = model.get(BALANCE)  # start of the interval, with the interval's inputs
            model.step(t_b - t_a)
            b = model.get(BALANCE)  # end of the interval
            dt = t_b - t_a
            for x in (a, b):
                in_sys += 0.5 * dt * (x[i_gen] + x[i_amb] + x[i_cab] - x[i_chl])
                in_batt += 0.5 * dt * (x[i_gen] + x[i_amb] + x[i_cab] + x[i_clnt])
                abs_flows += 0.5 * dt * (abs(x[i_gen]) + abs(x[i_amb]) + abs(x[i_cab]) + abs(x[i_chl]))
    dE = (b[i_Eb] + b[i_Ec]) - (first[i_Eb] + first[i_Ec])
    dEb = b[i_Eb] - first[i_Eb]
    assert abs(dE) > 1e5 and abs(dEb) > 1e5, "the run must change the stored energies"
    assert abs(dE - in_sys) < 0.005 * abs(dE), f"whole FMU: dE {dE:.1f} J, integrated flows {in_sys:.1f} J"
    assert abs(dEb - in_batt) < 0.005 * abs(dEb), f"battery: dE {dEb:.1f} J, integrated flows {in_batt:.1f} J"
    # in fact the balance closes to the integration error: 1e-4 of the energy that crossed the boundary
    assert abs(dE - in_sys) < 1e-4 * abs_flows
    assert abs(dEb - in_batt) < 1e-4 * abs_flows


# ---- robustness through the fmpy layer ------------------------------------------------------------------


def test_pump_switching_through_the_fmpy_layer_without_solver_failure(fmu, P):
    def inputs(t):
        pump = 1.0 if int(t // 60) % 2 == 0 else 0.0
        return {
            "Q_gen": 3000.0 * abs(math.sin(2 * math.pi * t / 500.0)),
            "T_amb": 316.15,
            "T_cabin_int": 306.15,
            "v_veh": (t / 1800.0) * 130 * KMH,
            "pump_on": pump,
            # the chiller stays on during one pump-off period (t = 60-120 s) and the last one
            "Q_flow_chiller": 2500.0 if pump or 60 <= t < 120 or t >= 1740 else 0.0,
        }

    names = ["Q_gen", "T_amb", "T_cabin_int", "v_veh", "pump_on", "Q_flow_chiller"]
    t0 = time.perf_counter()
    df = simulate(fmu, 1800.0, inputs={k: (lambda t, k=k: inputs(t)[k]) for k in names}, step=1.0)
    wall = time.perf_counter() - t0
    assert len(df) == 1801 and np.all(np.isfinite(df.to_numpy()))
    temps = df[["T_batt", "T_clnt_in", "T_clnt_out", "T_chiller_in", "T_chiller_out"]].to_numpy()
    assert temps.min() > P["T_chiller_min"] - 1.0 and temps.max() < 340.0
    assert df["m_flow"].min() == pytest.approx(P["m_flow_min"]) and df["m_flow"].max() == pytest.approx(P["m_flow_nominal"])
    # the ideal chiller cannot pull the coolant below its floor with the pump off
    assert df["T_chiller_out"].min() > P["T_chiller_min"]
    assert wall < 10.0
