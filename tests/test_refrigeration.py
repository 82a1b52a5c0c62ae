"""The refrigeration FMU (built from source): parameters, rating points, conservation, transient,
envelope, the R1234yf variant.

Tolerances:

* rating points: each heat exchanger of ``Validation.RatingPoints`` delivers its rated capacity of
  Table 1 (9, 19, 3 kW) within 5 % at the rating conditions of refrigeration.toml;
* energy at steady state: compressor shaft power + evaporator + chiller capacity = condenser heat
  within 1 % (no ambient losses are modelled; the IHX is internal);
* charge: conserved within 0.1 % over every run (it is conserved exactly by construction: the side
  masses are states and only the compressor and valve flows move charge between them);
* transient (structure of Figures 9-12, 43 C) and envelope corners: complete without solver
  failure, with physically sensible ranges.
"""

import math
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description

from hevcool.calibration import heat_exchangers as hx
from hevcool.fmu import simulate

RPM = math.pi / 30


@pytest.fixture(scope="module")
def fmu(project_fmus):
    return project_fmus["Refrigeration"]


@pytest.fixture(scope="module")
def toml():
    return hx.load_toml()


@pytest.fixture(scope="module")
def transient(fmu):
    return hx.run_transient(fmu)


def _starts(path):
    md = read_model_description(str(path))
    return {v.name: v for v in md.modelVariables}


def test_parameter_defaults_equal_parameter_file(fmu, toml):
    """Every [parameters] value of refrigeration.toml is the FMU's default, and every top-level
    parameter of the FMU has its entry (value, unit, source) in the file."""
    variables = _starts(fmu)
    values = hx.parameter_values(toml)
    for name, value in values.items():
        assert name in variables, f"{name} is not a parameter of the FMU"
        assert variables[name].causality == "parameter"
        assert math.isclose(float(variables[name].start), value, rel_tol=1e-12), (name, variables[name].start, value)
        assert toml["parameters"][name]["source"]
    top_level = {n for n, v in variables.items() if v.causality == "parameter" and "." not in n}
    assert top_level <= set(values), sorted(top_level - set(values))


@pytest.mark.parametrize("name", hx.FMUS)
def test_built_fmus_carry_the_data_file_values(project_fmus, name):
    """The build makes refrigeration.toml's values the defaults of every FMU with the circuit
    (RefrigerationFMU, its R1234yf variant, the rating rig, both thermal systems): the check of
    ``python -m hevcool.calibration.heat_exchangers --check``."""
    from hevcool import fmu_builder
    from hevcool.fmu_builder.defaults import fmu_mismatches

    assert fmu_mismatches(project_fmus[name], fmu_builder.FMUS[name]) == []


def test_rating_rig_and_thermal_system_defaults_equal_the_parameter_file(project_fmus, toml):
    """The rig's boundaries (parameters and input starts) are [calibration.rig]; the thermal
    system's circuit has [parameters] but its soak temperature, which ThermalSystemFMU sets."""
    rig = _starts(project_fmus["RefrigerationRating"])
    for name, value in toml["calibration"]["rig"].items():
        assert float(rig[name].start) == pytest.approx(value, rel=1e-12), name
    assert rig["T_air_evap"].causality == "input"
    values = hx.parameter_values(toml)
    for fmu in ("ThermalSystem", "ThermalSystem_R1234yf"):
        variables = _starts(project_fmus[fmu])
        charge = toml["start"]["charge_R1234yf"] if fmu.endswith("R1234yf") else values["m_charge_start"]
        for name, value in {**values, "m_charge_start": charge}.items():
            if name != "T_wall_start":
                assert float(variables[f"refrigeration.{name}"].start) == pytest.approx(value, rel=1e-12), (fmu, name)


@pytest.mark.parametrize("name, fluid", [("Refrigeration", "R134a"), ("Refrigeration_R1234yf", "R1234yf")])
def test_soak_start_state_follows_coolprop(project_fmus, toml, name, fluid):
    """The soak-state fits of the circuits (bindings of RefrigerationFMU, modifiers of
    RefrigerationFMU_R1234yf) give the start state that CoolProp gives (start_parameters) over
    the fit range of [start]: pressures and enthalpies within 0.01 %, side masses within 0.1 %."""
    from hevcool.fmu import FMUModel

    P = hx.parameter_values(toml)
    charge = toml["start"]["charge_R1234yf"] if fluid == "R1234yf" else P["m_charge_start"]
    names = ["p_hi_start", "h_dis_start", "h_hi_start", "h_suc_start", "M_hi_start", "M_lo_start"]
    lo, hi = toml["start"]["fit_range"]
    for T in np.linspace(lo, hi, 5):
        with FMUModel(project_fmus[name], parameters={"T_wall_start": T}) as model:
            model.initialize()
            got = dict(zip(names, model.get(names)))
        expected = hx.start_parameters(T, charge, P, fluid)
        for key in names:
            tol = 1e-3 if key.startswith("M_") else 1e-4
            assert got[key] == pytest.approx(expected[key], rel=tol), (fluid, T, key)


def test_inputs_and_outputs_cover_the_interface(fmu):
    variables = _starts(fmu)
    inputs = {n for n, v in variables.items() if v.causality == "input"}
    outputs = {n for n, v in variables.items() if v.causality == "output"}
    assert {"n_comp", "txv1_open", "txv2_open", "m_flow_blower", "T_air_in", "X_air_in", "v_veh", "T_amb",
            "T_clnt_in", "m_flow_clnt"} <= inputs
    assert {"T_air_off", "X_air_off", "Q_evap_sens", "Q_evap_lat", "Q_chiller", "Q_cond", "P_shaft", "P_elec",
            "p_suc", "p_dis", "SH_evap", "SH_chiller", "T_evap", "T_chiller", "T_clnt_out", "m_flow_comp",
            "m_flow_txv1", "m_flow_txv2", "m_charge"} <= outputs
    assert variables["n_comp"].unit == "rad/s"


def test_rating_points_within_5_percent(project_fmus, toml):
    df = hx.run_rating_fmu(project_fmus["RefrigerationRating"])
    last, before = df.iloc[-1], df.iloc[-2]
    rating = toml["calibration"]["rating"]
    for out, kind in (("Q_evap", "evaporator"), ("Q_cond", "condenser"), ("Q_chiller", "chiller")):
        assert abs(last[out] - before[out]) < 1e-3 * last[out], f"{kind} rig not at steady state"
        assert last[out] == pytest.approx(rating[kind]["capacity"], rel=0.05), kind
    # the valves hold the superheat of the rating point, the condenser reaches its subcooling
    assert last["SH_evap"] == pytest.approx(5.0, abs=0.2)
    assert last["SH_chiller"] == pytest.approx(5.0, abs=0.2)
    assert last["SC_cond"] == pytest.approx(5.0, abs=0.2)


def _constant(n_rpm, txv1, txv2, T_amb=316.15, v=0.0, T_air=313.15, X=0.014, T_clnt=308.15, m_air=0.12):
    return dict(n_comp=n_rpm * RPM, txv1_open=txv1, txv2_open=txv2, m_flow_blower=m_air, T_air_in=T_air,
                X_air_in=X, v_veh=v, T_amb=T_amb, T_clnt_in=T_clnt, m_flow_clnt=0.1)


OUTS = ["Q_evap", "Q_chiller", "Q_cond", "P_shaft", "P_elec", "P_elec_corr", "m_charge", "p_suc", "p_dis",
        "SH_evap", "SH_chiller", "T_air_off", "T_clnt_out", "m_flow_comp", "m_flow_txv1", "m_flow_txv2",
        "Q_evap_sens", "Q_evap_lat", "fill_receiver", "Q_line"]


@pytest.mark.parametrize("txv1, txv2, shut", [(1.0, 0.0, "Q_chiller"), (0.0, 1.0, "Q_evap")])
def test_a_shut_branch_passes_no_meaningful_duty(fmu, txv1, txv2, shut):
    """Issue 9: with the old 1e-8 m2 leak area a shut TXV2 still gave 80-110 W of chiller duty,
    which held the battery below its band. After the branch's refrigerant has boiled off, the leak
    may evaporate only a few watts."""
    df = simulate(fmu, 900.0, inputs=_constant(6000, txv1, txv2), outputs=OUTS, step=5.0, tolerance=1e-6)
    late = df.loc[df.index >= 600.0, shut].abs()
    assert late.max() < 5.0, late.max()


@pytest.mark.parametrize("txv1, txv2", [(1.0, 1.0), (1.0, 0.0), (0.0, 1.0)])
def test_energy_balance_at_steady_state(fmu, txv1, txv2):
    df = simulate(fmu, 1500.0, inputs=_constant(4000, txv1, txv2), outputs=OUTS, step=5.0, tolerance=1e-6)
    s = df.iloc[-1]
    assert abs(df["Q_cond"].iloc[-1] - df["Q_cond"].iloc[-2]) < 1e-4 * s["Q_cond"], "not at steady state"
    balance = s["P_shaft"] + s["Q_evap"] + s["Q_chiller"] + s["Q_line"] - s["Q_cond"]
    assert abs(balance) < 0.01 * s["Q_cond"], (balance, s.to_dict())
    assert abs(s["Q_line"]) < 1e-3  # the suction line is adiabatic in operation
    # at steady state the refrigerant flows balance: compressor = valves
    assert s["m_flow_comp"] == pytest.approx(s["m_flow_txv1"] + s["m_flow_txv2"], rel=1e-6)
    assert s["Q_evap"] == pytest.approx(s["Q_evap_sens"] + s["Q_evap_lat"], rel=1e-12)
    assert s["P_elec"] == pytest.approx(s["P_shaft"] / 0.85, rel=1e-12)
    assert 1.0 < s["P_elec"] / s["P_elec_corr"] < 1.001  # the offset removed is tiny when running


def test_charge_conserved_in_the_transient(transient, toml):
    charge = transient["m_charge"].to_numpy()
    assert np.max(np.abs(charge / charge[0] - 1)) < 1e-3
    assert charge[0] == pytest.approx(toml["parameters"]["m_charge_start"]["value"], rel=1e-9)


def test_transient_of_figures_9_to_12(transient):
    """43 C chamber, compressor-speed and TXV2 profiles: completes, and stays physical."""
    df = transient
    assert len(df) == 1801 and np.all(np.isfinite(df.to_numpy()))
    run = df[df.index > 60]  # after the start-up
    assert run["p_suc"].between(1.5e5, 6e5).all()
    assert run["p_dis"].between(12e5, 30e5).all()
    assert (run["p_dis"] > 2 * run["p_suc"]).all()
    assert run["T_air_off"].between(273.15 + 5, 273.15 + 25).all()
    assert run["T_cond_air_off"].between(316.15, 273.15 + 70).all()
    assert run["P_elec"].between(300.0, 8000.0).all()
    assert run["Q_evap"].between(1000.0, 9000.0).all()
    flag = df["txv2_open"].to_numpy()
    since = np.zeros(len(df))  # seconds since TXV2 last switched
    for k in range(1, len(df)):
        since[k] = 0 if flag[k] != flag[k - 1] else since[k - 1] + 1
    settled_flag = df[(since > 60) & (df.index > 60)]
    chiller_on = settled_flag[settled_flag["txv2_open"] > 0.5]
    chiller_off = settled_flag[settled_flag["txv2_open"] < 0.5]
    assert len(chiller_on) > 300 and len(chiller_off) > 300
    assert (chiller_on["Q_chiller"] > 500.0).all()
    assert (chiller_off["Q_chiller"] < 300.0).all()  # leak flow only
    assert (chiller_on["T_clnt_out"] < chiller_on["T_clnt_out"].index.map(
        lambda t: hx.transient_inputs()["T_clnt_in"](t - 1))).all()
    # the valves keep the evaporator superheat near the static superheat once settled
    settled = df[(df.index % 300) > 200]
    assert settled["SH_evap"].between(2.0, 8.0).all()
    # energy: the condenser rejects capacities plus compressor work (walls store in transients)
    late = df.iloc[-1]
    assert late["Q_cond"] == pytest.approx(late["P_shaft"] + late["Q_evap"] + late["Q_chiller"], rel=0.02)


def _steps(levels, dt):
    return lambda t: levels[min(int(t // dt), len(levels) - 1)]


CORNERS = {
    # name: ambient, vehicle speed, compressor speeds (rpm, 150 s each), TXV1, TXV2 flags
    "10C_130kmh_both_open_max_speed": (283.15, 36.1, [0, 8600, 8600, 4000, 8600], [1] * 5, [1, 1, 0, 1, 1]),
    "50C_stopped_both_open_max_speed": (323.15, 0.0, [0, 8600, 8600, 2000, 8600], [1] * 5, [1, 1, 1, 0, 1]),
    "50C_stopped_evaporator_only_min_speed": (323.15, 0.0, [0, 800, 800, 8600, 800], [1] * 5, [0] * 5),
    "10C_stopped_chiller_only": (283.15, 0.0, [0, 800, 3000, 800, 0], [0] * 5, [1] * 5),
    "30C_130kmh_switching": (303.15, 36.1, [0, 5000, 800, 8600, 0], [1, 0, 1, 1, 1], [0, 1, 1, 0, 0]),
}


@pytest.mark.parametrize("name", sorted(CORNERS))
def test_envelope_corner(fmu, name):
    T, v, speeds, txv1, txv2 = CORNERS[name]
    u = dict(n_comp=_steps([n * RPM for n in speeds], 150), txv1_open=_steps(txv1, 150),
             txv2_open=_steps(txv2, 150), m_flow_blower=0.12, T_air_in=min(T, 313.15), X_air_in=0.012,
             v_veh=v, T_amb=T, T_clnt_in=min(T, 308.15), m_flow_clnt=0.1)
    df = simulate(fmu, 750.0, inputs=u, outputs=OUTS + ["T_dis"], parameters=dict(T_wall_start=T), tolerance=1e-4)
    assert np.all(np.isfinite(df.to_numpy()))
    assert np.max(np.abs(df["m_charge"] / df["m_charge"].iloc[0] - 1)) < 1e-3
    assert df["p_suc"].between(0.5e5, 15e5).all() and df["p_dis"].between(3e5, 32e5).all()
    assert df["T_dis"].max() < 273.15 + 200
    assert (df["fill_receiver"] > 0.0).all()  # the receiver never runs dry of liquid here
    running = df[df.index % 150 > 100]
    assert (running["Q_cond"] > -100.0).all()


def test_stopped_compressor_with_both_valves_shut_equalises(fmu):
    """The controller's 'off' state (speed 0, both flags 0) after a run: no failure; the low side
    warms up and its pressure rises, the high side cools towards the ambient: the pressures approach."""
    u = dict(_constant(0, 0.0, 0.0), n_comp=lambda t: 6000 * RPM if t < 300 else 0.0,
             txv1_open=lambda t: 1.0 if t < 300 else 0.0)
    df = simulate(fmu, 1500.0, inputs=u, outputs=OUTS, step=5.0, tolerance=1e-4)
    dp = (df["p_dis"] - df["p_suc"]).to_numpy()
    t = df.index.to_numpy()
    assert dp[t == 295][0] > 8e5
    assert dp[-1] < 0.5 * dp[t == 305][0]
    assert df["p_suc"].iloc[-1] > df["p_suc"].loc[305.0]  # the stopped compressor pumps nothing down
    assert df["P_elec_corr"].iloc[-1] == 0.0
    assert df["P_elec"].iloc[-1] < 1.0  # the minimum-speed offset


def test_r1234yf_variant(project_fmus, fmu, toml):
    """The variant with the other refrigerant builds (test_fmus validates it), runs, differs."""
    path = project_fmus["Refrigeration_R1234yf"]
    variables = _starts(path)
    assert float(variables["m_charge_start"].start) == toml["start"]["charge_R1234yf"]
    u = _constant(4000, 1.0, 1.0)
    yf = simulate(path, 900.0, inputs=u, outputs=OUTS, step=5.0, tolerance=1e-6).iloc[-1]
    r134a = simulate(fmu, 900.0, inputs=u, outputs=OUTS, step=5.0, tolerance=1e-6).iloc[-1]
    assert yf["m_charge"] == pytest.approx(0.77, rel=1e-9)
    assert abs(yf["p_dis"] / r134a["p_dis"] - 1) > 0.01  # another refrigerant
    assert yf["P_shaft"] + yf["Q_evap"] + yf["Q_chiller"] == pytest.approx(yf["Q_cond"], rel=0.01)


def test_example_flattens_and_tears_only_the_pressures():
    """Examples.CompressorSteps (RefrigerationFMU as a component) is accepted by the builder."""
    from hevcool import paths
    from hevcool.fmu_builder.causalize import causalize
    from hevcool.fmu_builder.flatten import flatten_model

    flat = flatten_model(Path(paths.modelica_library()), "HEVCooling.Refrigeration.Examples.CompressorSteps")
    causal = causalize(flat)
    assert len(flat.states) == 25
    assert sorted(flat.algebraics[i].name for i in causal.tears) == ["plant.condenser.p", "plant.evaporator.p"]


def test_benchmark_wall_time_is_reported(fmu, capsys):
    """Wall time of 1800 x 1 s with compressor and valve switching (printed, not asserted)."""
    wall = hx.benchmark(fmu, repeat=1)
    with capsys.disabled():
        print(f"\nRefrigeration FMU, 1800 x 1 s with compressor and valve switching: {wall:.3f} s wall time")
    assert wall > 0
