"""The pymoca-built FMUs against the reference traces of the second compiler (OpenModelica).

``tests/reference/omc_<FMU>.csv`` are the standard scenarios of ``omc_scenarios.py`` run with
the omc-built FMUs (``make_omc_reference.py``; no omc is needed here). Each variable has its own
tolerance on the largest difference over the scenario, set from measured accuracy (the numbers
below, printed by ``python tests/reference/omc_accuracy.py NAME``):

* pymoca here: relative tolerance 1e-10, communication step 1 s; its error (first number in the
  comments) is measured against a pymoca run at 1e-10 and 0.1 s;
* omc: OpenModelica's CS runtime at 0.1 s, with its own CVODE settings (it ignores the
  tolerance given to fmi2SetupExperiment and does not restart CVODE at input changes); its error
  against the same pymoca run is the second number;
* the tolerance is about twice the sum, rounded up: a model change that moves a variable by
  more than that fails here, neither compiler's integration error does.

Which compiler is right where they differ: the pymoca solution has converged (at 0.01 s and 1e-12
it moves by less than a tenth of the differences), so the second number is omc's own error.
"""

import numpy as np
import pytest

import make_omc_reference
import omc_scenarios


#: FMU -> variable -> largest allowed |pymoca - omc| (SI units). Comments: measured largest
#: error of pymoca here / of the omc trace, both against pymoca at 1e-10 and 0.1 s.
TOLERANCES: dict[str, dict[str, float]] = {
    # omc's error is largest at its first output (10 s), a start-up transient of its CVODE
    "Cabin": {
        "T_air": 4e-5,             # 3.4e-7 / 1.5e-5 K
        "W_air": 3e-8,             # 2.0e-11 / 1.2e-8
        "phi_air": 3e-7,           # 5.4e-9 / 1.2e-7
        "T_int_up": 4e-7,          # 3.0e-9 / 1.7e-7 K
        "T_int_low": 4e-7,         # 3.0e-9 / 1.5e-7 K
        "T_glass": 6e-7,           # 6.9e-9 / 2.5e-7 K
        "T_wall": 2e-6,            # 1.9e-9 / 6.5e-7 K
        "T_vent_out": 2e-7,        # 1.0e-10 / 4.9e-8 K
        "Q_flow_vent_sen": 5e-3,   # 4.8e-5 / 2.2e-3 W
    },
    # pump and chiller switching: omc does not restart CVODE at the input jumps (7.5e-3 K, about
    # 35 times pymoca's 2.1e-4 K, which comes from pymoca's 1 s step: 7.7e-6 K at 0.01 s)
    "Battery": {
        "T_batt": 2e-2,            # 2.1e-4 / 7.5e-3 K
        "T_clnt_in": 2e-2,         # 5.4e-5 / 5.8e-3 K
        "T_clnt_out": 2e-2,        # 2.1e-4 / 7.5e-3 K
        "T_chiller_in": 2e-2,      # 5.4e-5 / 5.8e-3 K
        "T_chiller_out": 2e-2,     # 5.4e-5 / 5.8e-3 K
        "m_flow": 1e-12,           # exact in both: the pump's flow follows its on/off input
        "Q_flow_clnt": 1.0,        # 0.018 / 0.49 W
        "Q_flow_amb": 4e-2,        # 4.8e-4 / 1.6e-2 W
        "Q_flow_cabin": 0.3,       # 3.5e-3 / 0.12 W
        "E_batt": 600.0,           # 7.5 / 265 J
        "E_clnt": 200.0,           # 0.50 / 53 J
    },
    # constant boundaries: both integrate the approach to the rating points closely (largest
    # differences at the first output, 10 s, where pymoca's start-up transient moves with the
    # rounding of its linear solver: measured again with the sparse Newton matrix of issue 20,
    # pymoca's Q_evap error there went 8.9e-7 -> 8.2e-6 W and its Q_cond error 4.2e-5 -> 1.2e-5 W)
    "RefrigerationRating": {
        "Q_evap": 2e-5,            # 8.2e-6 / 1.3e-6 W
        "Q_cond": 1e-4,            # 1.2e-5 / 3.6e-5 W
        "Q_chiller": 6e-6,         # 2.1e-6 / 4.9e-7 W
        "SH_evap": 9e-8,           # 3.2e-8 / 8.6e-9 K
        "SH_chiller": 4e-8,        # 1.4e-8 / 2.0e-9 K
        "SC_cond": 6e-7,           # 7.4e-8 / 2.2e-7 K
        "m_flow_evap": 4e-10,      # 1.3e-10 / 3.4e-11 kg/s
        "m_flow_chiller": 6e-11,   # 2.1e-11 / 5.1e-12 kg/s
        "T_air_off_evap": 2e-7,    # 1.5e-8 / 4.9e-8 K
        "T_clnt_out": 2e-7,        # 5.6e-9 / 4.9e-8 K
    },
    # compressor start and speed steps, chiller branch switched: omc is the less accurate one. Its
    # CS export adds output derivatives, so omc reduces the index and integrates the side pressures
    # instead of the side charges: its charge drifts by 4.9e-5 kg of 0.85 kg (pymoca: 1e-14 kg).
    # Largest errors at the compressor start (21 s) and the switchings (701, 1303, 1503 s).
    "Refrigeration": {
        "T_air_off": 2e-3,         # 4.3e-07 / 6.8e-04 K
        "T_clnt_out": 2e-3,        # 7.0e-07 / 5.9e-04 K
        "T_cond_air_off": 4e-3,    # 7.6e-08 / 1.9e-03 K
        "p_suc": 8e1,              # 6.6e-02 / 3.5e+01 Pa
        "p_dis": 3e2,              # 3.7e-02 / 1.3e+02 Pa
        "P_shaft": 3e-1,           # 1.2e-04 / 1.4e-01 W
        "Q_evap": 5e-1,            # 1.2e-04 / 2.4e-01 W
        "Q_chiller": 5e-1,         # 2.6e-04 / 2.2e-01 W
        "Q_cond": 5e0,             # 7.2e-05 / 2.0e+00 W
        "SH_evap": 5e-3,           # 4.7e-06 / 2.0e-03 K
        "SH_chiller": 6e-3,        # 8.3e-05 / 2.8e-03 K
        "SC": 7e-3,                # 9.6e-07 / 3.5e-03 K
        "T_evap": 2e-3,            # 4.3e-07 / 6.8e-04 K
        "T_dis": 5e-2,             # 6.3e-06 / 2.4e-02 K
        "m_flow_comp": 8e-5,       # 7.6e-09 / 3.7e-05 kg/s
        "fill_receiver": 4e-4,     # 2.2e-08 / 1.9e-04
    },
    "Refrigeration_R1234yf": {
        "T_air_off": 2e-3,         # 2.7e-07 / 5.1e-04 K
        "T_clnt_out": 6e-4,        # 6.0e-07 / 2.9e-04 K
        "T_cond_air_off": 2e-3,    # 9.9e-08 / 9.0e-04 K
        "p_suc": 4e1,              # 6.2e-03 / 1.7e+01 Pa
        "p_dis": 5e2,              # 1.6e-02 / 2.4e+02 Pa
        "P_shaft": 3e-1,           # 1.9e-05 / 1.0e-01 W
        "Q_evap": 3e-1,            # 7.8e-05 / 1.3e-01 W
        "Q_chiller": 3e-1,         # 2.2e-04 / 1.1e-01 W
        "Q_cond": 2e0,             # 7.6e-05 / 9.9e-01 W
        "SH_evap": 3e-3,           # 3.3e-07 / 1.5e-03 K
        "SH_chiller": 8e-3,        # 1.5e-06 / 3.8e-03 K
        "SC": 2e-2,                # 3.8e-07 / 8.5e-03 K
        "T_evap": 2e-3,            # 2.7e-07 / 5.1e-04 K
        "T_dis": 2e-2,             # 2.0e-06 / 6.2e-03 K
        "m_flow_comp": 2e-5,       # 6.9e-09 / 6.3e-06 kg/s
        "fill_receiver": 8e-4,     # 7.7e-08 / 3.8e-04
    },
    # hot WLTC inputs; the side pressures are omc's states (stateSelect in ThermalSystemFMU), so
    # its charge drifts as in the circuits; largest errors at the compressor start (12-22 s) and at
    # the switchings (about 1500 s)
    "ThermalSystem": {
        "T_air_off": 2e-2,         # 4.3e-07 / 5.2e-03 K
        "X_air_off": 6e-6,         # 3.6e-10 / 2.6e-06
        "Q_flow_evap_sens": 2e0,   # 6.2e-05 / 7.5e-01 W
        "Q_flow_evap_lat": 2e0,    # 1.2e-04 / 9.1e-01 W
        "Q_flow_chiller": 5e-1,    # 6.6e-05 / 2.4e-01 W
        "Q_flow_cond": 2e1,        # 8.1e-05 / 6.7e+00 W
        "P_comp_shaft": 4e0,       # 1.2e-04 / 2.0e+00 W
        "E_comp_el": 3e1,          # 1.5e-04 / 1.5e+01 J
        "p_suction": 3e3,          # 7.0e-02 / 1.2e+03 Pa
        "p_discharge": 1e3,        # 1.1e-02 / 4.9e+02 Pa
        "T_discharge": 2e-1,       # 7.9e-06 / 9.6e-02 K
        "superheat_evap": 4e-2,    # 1.6e-06 / 1.8e-02 K
        "superheat_chiller": 2e-2, # 5.3e-07 / 8.5e-03 K
        "T_evap": 2e-2,            # 4.3e-07 / 5.2e-03 K
        "T_chiller": 2e-3,         # 1.8e-07 / 8.9e-04 K
        "T_batt": 5e-3,            # 1.5e-08 / 2.4e-03 K
        "T_clnt_in": 2e-3,         # 1.6e-08 / 8.5e-04 K
        "T_clnt_out": 4e-3,        # 1.2e-08 / 1.7e-03 K
        "m_flow_comp": 3e-4,       # 6.8e-09 / 1.1e-04 kg/s
    },
}


@pytest.fixture(scope="module")
def scenarios():
    return omc_scenarios.scenarios()


def _reference(name):
    return omc_scenarios.load_reference(make_omc_reference.reference_path(name))


@pytest.mark.parametrize("name", sorted(TOLERANCES))
def test_pymoca_fmu_matches_the_omc_reference(project_fmus, scenarios, name):
    ref = _reference(name)
    df = omc_scenarios.run(project_fmus[name], scenarios[name], omc_scenarios.PYMOCA_STEP_S,
                           omc_scenarios.PYMOCA_TOLERANCE)
    assert np.array_equal(df.index, ref.index)
    errors = {var: float((df[var] - ref[var]).abs().max()) for var in TOLERANCES[name]}
    beyond = {var: f"{err:.3g} > {TOLERANCES[name][var]:.3g}" for var, err in errors.items()
              if not err <= TOLERANCES[name][var]}
    assert not beyond, f"{name}: pymoca differs from the omc reference: {beyond}"


@pytest.mark.parametrize("name", sorted(TOLERANCES))
def test_every_output_is_compared_and_can_fail(scenarios, name):
    """Each recorded variable has a tolerance below 1 % of how far it moves in the scenario."""
    ref = _reference(name)
    assert set(TOLERANCES[name]) == set(scenarios[name].outputs) == set(ref.columns)
    for var, tol in TOLERANCES[name].items():
        assert tol < 0.01 * np.ptp(ref[var].to_numpy()), var


def test_every_scenario_has_a_reference_from_openmodelica(scenarios):
    assert set(TOLERANCES) == set(scenarios)
    for name in TOLERANCES:
        head = [ln for ln in make_omc_reference.reference_path(name).read_text().splitlines() if ln.startswith("#")]
        assert "built by OpenModelica" in head[0]
        assert any(ln.startswith("# omc: OpenModelica v1.26.9; flags --fmiFlags=s:cvode") for ln in head)
        assert any(f"communication step {make_omc_reference.STEP_S} s" in ln for ln in head)
