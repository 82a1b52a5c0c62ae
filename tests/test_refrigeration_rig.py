"""Steady-state test rig of the refrigeration circuit (issue 3, verification item 2; the structure
of the paper's Figure 8): nine test points (1-3 evaporator and chiller, 4-6 evaporator only,
7-9 chiller only) with the boundary conditions of ``tests/reference/refrigeration_rig_points.csv``.

The dynamic FMU ``Refrigeration`` is run to steady state (1500 s, constant inputs, soak temperature
= ambient) and compared with the independent steady-state cycle calculation
``tests/reference/refrigeration_steady.py`` (CoolProp properties, the same correlations, scipy root
finding). Required agreement (the issue): suction and discharge pressure within 0.3 bar, evaporator
air-off and coolant outlet temperature within 0.5 K, powers within 3 % (compressor shaft and
electric power, and the evaporator, chiller and condenser heat flows).
"""

import csv
from pathlib import Path

import pytest

import refrigeration_steady as steady
from hevcool.fmu import simulate

REF_DIR = Path(__file__).parent / "reference"

POINTS_CSV = REF_DIR / "refrigeration_rig_points.csv"
with open(POINTS_CSV) as _f:
    ROWS = list(csv.DictReader(line for line in _f if not line.startswith("#")))

TOL_P = 0.3e5  # Pa
TOL_T = 0.5  # K
TOL_POWER = 0.03  # relative
PRESSURES = ("p_suc", "p_dis")
TEMPERATURES = ("T_air_off", "T_clnt_out")
POWERS = ("P_shaft", "P_elec", "Q_evap", "Q_chiller", "Q_cond")
OUTS = list(PRESSURES + TEMPERATURES + POWERS) + ["SH_evap", "SH_chiller", "SC", "u_txv1", "u_txv2",
                                                   "m_flow_comp", "fill_receiver"]

# Points that do not meet the tolerances are marked here with the measured numbers (none so far).
XFAIL: dict[str, str] = {}


@pytest.fixture(scope="module")
def fmu(project_fmus):
    return project_fmus["Refrigeration"]


@pytest.fixture(scope="module")
def fluid():
    return steady.Fluid(), steady.load_parameters()


def run_fmu(fmu, pt: steady.Point):
    inputs = dict(n_comp=pt.n_comp, txv1_open=pt.txv1_open, txv2_open=pt.txv2_open,
                  m_flow_blower=pt.m_flow_blower, T_air_in=pt.T_air_in, X_air_in=pt.X_air_in,
                  v_veh=pt.v_veh, T_amb=pt.T_amb, T_clnt_in=pt.T_clnt_in, m_flow_clnt=pt.m_flow_clnt,
                  T_vent_set=273.15)
    df = simulate(fmu, 1500.0, inputs=inputs, outputs=OUTS, step=5.0, tolerance=1e-6,
                  parameters=dict(T_wall_start=pt.T_amb))
    return df


def compare(fmu_row, ref: dict) -> dict[str, tuple[float, float, float, float]]:
    """name -> (FMU, reference, difference, tolerance); pressures and temperatures absolute,
    powers relative to the reference."""
    out = {}
    for k in PRESSURES:
        out[k] = (fmu_row[k], ref[k], fmu_row[k] - ref[k], TOL_P)
    for k in TEMPERATURES:
        out[k] = (fmu_row[k], ref[k], fmu_row[k] - ref[k], TOL_T)
    for k in POWERS:
        out[k] = (fmu_row[k], ref[k], fmu_row[k] / ref[k] - 1, TOL_POWER)
    return out


@pytest.mark.parametrize("row", [pytest.param(r, id=f"point{r['point']}", marks=(
    [pytest.mark.xfail(reason=XFAIL[r["point"]], strict=True)] if r["point"] in XFAIL else []))
    for r in ROWS])
def test_rig_point_fmu_matches_steady_state_cycle(fmu, fluid, row):
    pt = steady.point_from_row(row)
    F, P = fluid
    ref = steady.solve(pt, F, P)
    assert ref["residual"] < 1e-5
    df = run_fmu(fmu, pt)
    s, before = df.iloc[-1], df.iloc[-2]
    # the FMU is at steady state
    assert abs(s["Q_cond"] - before["Q_cond"]) < 1e-4 * s["Q_cond"]
    assert abs(s["p_suc"] - before["p_suc"]) < 10.0
    # the open valves regulate (not at a stop), as the reference assumes; the shut ones leak only
    for flag, u in ((pt.txv1_open, "u_txv1"), (pt.txv2_open, "u_txv2")):
        if flag > 0.5:
            assert 0.02 < s[u] < 0.98, (u, s[u])
    failures = []
    for name, (f, r, d, tol) in compare(s, ref).items():
        if not abs(d) <= tol:
            failures.append(f"{name}: FMU {f:.6g}, reference {r:.6g}, difference {d:.4g} (tolerance {tol:g})")
    assert not failures, f"point {row['point']}: " + "; ".join(failures)
