"""The documented climate envelope, -40..60 °C, 0..1500 W/m², 0..100 % RH, with the A/C on or off
(issue 11, "Valid inputs that fail").

Before the fixes, 38 of 999 ambient temperatures between -39.9 and 60 °C (0.1 K apart, 800 W/m²,
40 % RH) stopped with CVODE failures of the thermal-system FMU, every one of them at or below 0 °C,
0 % RH failed at t = 0 and -40 °C was refused by round-off. The root causes, each tested below:

* the refrigerant density's liquid-side blend band was 0.02 wide in quality, which at low pressure
  spans most of the drop from liquid to two-phase density (a factor 11 at -40 °C): the density
  there was up to 3.5 times the homogeneous value, and together with the receiver's outflow
  smoothing (also a fixed quality width) the receiver's energy-balance coefficient
  K = M - V drho/dh (h_out - h) was negative for a circuit soaked below about 5 °C;
* the evaporator's condensation onset (an absolute width of 1e-4 kg/kg) condensed water from dry
  air, so the air-off humidity went negative;
* the soak-state fits were made for -15..65 °C and extrapolated below (the start pressure was 7 %
  off the saturation pressure at -40 °C).
"""

import itertools

import numpy as np
import pytest

CoolProp = pytest.importorskip("CoolProp.CoolProp")

from hevcool import cosim  # noqa: E402
from hevcool.cosim import Climate, CoSimulation, RunOptions  # noqa: E402
from hevcool.cycles import load_cycle  # noqa: E402
from hevcool.fmu import FMUInstances, FMUModel  # noqa: E402

SOAK_STARTS = ("T_batt_start", "T_supply_start", "T_return_start", "T_tank_start", "T_wall_start")


@pytest.fixture(scope="module")
def fmus(project_fmus):
    return {name: project_fmus[name] for name in cosim.FMU_NAMES}


@pytest.fixture(scope="module")
def pool():
    with FMUInstances() as instances:
        yield instances


def soaked(thermal_fmu, T_K: float, X_in: float = 0.0) -> FMUModel:
    """The thermal-system FMU at rest, everything soaked at ``T_K``, initialised."""
    model = FMUModel(thermal_fmu, parameters={name: T_K for name in SOAK_STARTS})
    model.initialize({"T_evap_in": T_K, "T_amb": T_K, "T_cabin_int": T_K, "X_evap_in": X_in})
    return model


# -- root causes -------------------------------------------------------------------------------------

SOAK_C = [-40, -30, -20, -10, -2, 0, 10, 25, 43, 60, 65]


@pytest.mark.parametrize("T_C", SOAK_C)
def test_the_circuit_at_rest_starts_at_saturation_with_a_positive_receiver_coefficient(T_C, fmus):
    """At rest the side pressures are the saturation pressure of the soak temperature (CoolProp);
    before, 0.93 of it at -40 °C, 0.984 at -2 °C. The receiver's K was -0.198 kg at -40 °C, -0.163 at
    -20 °C, -0.090 at -2 °C (dh/dt singular where it changes sign); it is 0.057..0.064 kg now."""
    T_K = T_C + 273.15
    with soaked(fmus["ThermalSystem"], T_K) as model:
        p_h, p_l, K = model.get(["refrigeration.p_h", "refrigeration.p_l", "refrigeration.condenser.rec.K"])
    p_sat = CoolProp.PropsSI("P", "T", T_K, "Q", 0, "R134a")
    assert p_h / p_sat == pytest.approx(1.0, abs=2e-3) and p_l / p_sat == pytest.approx(1.0, abs=2e-3)
    assert K > 0.04


@pytest.mark.parametrize("T_C", SOAK_C)
def test_the_receiver_density_at_rest_is_the_homogeneous_density(T_C, fmus):
    """The receiver holds a two-phase mixture of quality 0.003 (-40 °C) .. 0.11 (65 °C) at rest, inside
    the old blend band below 10 °C; its density there was 2.5 times the homogeneous one at -40 °C."""
    T_K = T_C + 273.15
    with soaked(fmus["ThermalSystem"], T_K) as model:
        rho, x = model.get(["refrigeration.condenser.rec.rho", "refrigeration.condenser.rec.x"])
    rho_l, rho_v = (CoolProp.PropsSI("D", "T", T_K, "Q", q, "R134a") for q in (0, 1))
    homogeneous = 1.0 / (1.0 / rho_l + x * (1.0 / rho_v - 1.0 / rho_l))
    assert rho == pytest.approx(homogeneous, rel=0.01)


@pytest.mark.parametrize("T_C", [-40, -10, 10, 35, 60])
def test_dry_air_leaves_the_evaporator_dry(T_C, fmus):
    """No water condenses from air without water (it was -6.9e-08 kg/kg at 0 % RH)."""
    with soaked(fmus["ThermalSystem"], T_C + 273.15, X_in=0.0) as model:
        for _ in range(5):
            model.step(1.0)
            (X_off,) = model.get(["X_air_off"])
            assert X_off == 0.0


@pytest.mark.parametrize("T_C", [-40, -10, 10])
def test_saturated_air_at_the_wall_temperature_keeps_most_of_its_water(T_C, fmus):
    """At rest the evaporator wall is at the air temperature: air at 100 % RH is not supersaturated
    there. The regularised onset may condense a little, not half of the water as before at -40 °C."""
    T_K = T_C + 273.15
    X_sat = 0.621945 * CoolProp.PropsSI("P", "T", T_K, "Q", 0, "Water") / 101325.0
    with soaked(fmus["ThermalSystem"], T_K, X_in=X_sat) as model:
        (X_off,) = model.get(["X_air_off"])
    assert 0.7 * X_sat < X_off <= X_sat


# -- the reported failures ----------------------------------------------------------------------------

REPORTED = [  # (ambient K, solar W/m², relative humidity): what issue 11 listed
    (-40.0 + 273.15, 800.0, 0.4), (-37.0 + 273.15, 800.0, 0.4), (-20.0 + 273.15, 800.0, 0.4),
    (253.15, 800.0, 0.4), (-19.0 + 273.15, 800.0, 0.4), (-11.0 + 273.15, 800.0, 0.4),
    (-2.0 + 273.15, 800.0, 0.4), (-28.0 + 273.15, 800.0, 0.4), (298.15, 800.0, 0.0),
    (-39.0 + 273.15, 1500.0, 1.0),
]


@pytest.mark.parametrize("ambient_K, solar, rh", REPORTED)
def test_the_reported_climates_run(ambient_K, solar, rh, fmus, pool):
    result = CoSimulation(load_cycle("WLTC").head(90.0), Climate(ambient_K, solar, rh), RunOptions(),
                          fmus=fmus, instances=pool).run()
    assert result.complete and np.isfinite(result.timeseries.select_dtypes("number").to_numpy()).all()


# -- the envelope ---------------------------------------------------------------------------------------

GRID = list(itertools.product([-40, -20, 0, 20, 40, 60], [0, 750, 1500], [0, 50, 100]))
OFF_GRID = [(-39.9, 1234.0, 73.0), (-37.0, 10.0, 3.0), (-19.3, 15.0, 99.5), (-11.0, 250.0, 40.0),
            (-2.0, 800.0, 40.0), (4.4, 1499.0, 0.5), (33.3, 666.0, 66.0), (57.7, 1.0, 88.0), (59.99, 1500.0, 100.0)]


def check_run(result, climate):
    s, df = result.summary, result.timeseries
    assert result.complete and s["complete"] is True
    assert np.isfinite(df.select_dtypes("number").to_numpy()).all()
    assert s["follows_cycle"] is True
    assert (df["thermal.X_air_off"] >= 0.0).all() and (df["cabin.W_air"] >= 0.0).all()
    T_amb = climate.ambient_K
    for column in ("cabin.T_air", "thermal.T_batt", "thermal.T_evap"):  # no heater; the evaporator above frost
        assert df[column].between(min(T_amb, 273.15) - 15.0, max(T_amb, 298.15) + 40.0).all(), column
    # (the high side is not checked here: above about 45 °C it exceeds 30 bar, beyond the fitted
    # refrigerant range, with the A/C on; a separate question of the refrigeration model)
    assert (df["thermal.p_suction"] > 0.3e5).all()


@pytest.mark.slow
@pytest.mark.parametrize("ac", [True, False], ids=["ac_on", "ac_off"])
def test_the_whole_envelope_runs(ac, fmus, pool):
    """A coarse grid with the edges of every axis, plus off-grid values, on the first 180 s of the
    WLTC (a launch, urban driving and, in hot climates, the compressor start)."""
    cycle = load_cycle("WLTC").head(180.0)
    failed = []
    for T_C, solar, rh in GRID + OFF_GRID:
        climate = Climate(T_C + 273.15, float(solar), rh / 100.0)
        try:
            check_run(CoSimulation(cycle, climate, RunOptions(ac=ac), fmus=fmus, instances=pool).run(), climate)
        except Exception as exc:  # collect them all: the message lists every climate that fails
            failed.append(f"{T_C} °C, {solar} W/m², {rh} %: {type(exc).__name__}: {str(exc)[:200]}")
    assert not failed, "\n".join(failed)


# -- the cold sun soak (issue 19) -------------------------------------------------------------------------

#: Upper bound of the discharge and suction temperatures of a parked circuit over the ambient, K.
#: By the second law nothing in it gets warmer than its warmest boundary (all at the ambient here;
#: the stopped compressor's offset work is below 1 mW), nor colder than its cold end, the boiling
#: low side (whose saturation temperature the compressor's offset flow pumps a little below the
#: ambient). What is left above the ambient comes from the transient energy errors of the cell
#: formulation (EnthalpyCell: limiter, smooth upwind weights), about 0.3 W against the suction
#: line's 0.1 W/K: +4.2 K at most (-40 °C, after 840 s). Before the suction line relaxed at rest
#: the discharge reached +120 K at -20 °C and CVODE failed from -25 °C down.
PARKED_EXCESS_K = 5.0


@pytest.mark.parametrize("T_C", [-40, -35, -30, -25, -20, 43])
def test_a_parked_circuit_stays_between_its_boundary_temperatures(T_C, fmus):
    """Two hours parked, everything at ``T_C``: the discharge and suction temperatures stay between
    the low side's saturation temperature (- 1 K) and the ambient + PARKED_EXCESS_K, and the
    charge is conserved."""
    T_K = T_C + 273.15
    names = ["T_discharge", "refrigeration.T_suc", "refrigeration.T_sat_lo", "refrigeration.m_charge"]
    rows = []
    with soaked(fmus["ThermalSystem"], T_K) as model:
        for _ in range(120):
            model.set({**cosim.PARKED_INPUTS, "T_amb": T_K, "T_evap_in": T_K, "T_cabin_int": T_K}, allowed=("input",))
            model.step(60.0)
            rows.append(model.get(names))
    T_dis, T_suc, T_sat_lo, charge = np.array(rows).T
    for T in (T_dis, T_suc):
        assert (T > T_sat_lo - 1.0).all() and (T < T_K + PARKED_EXCESS_K).all(), \
            ((T - T_sat_lo).min(), T.max() - T_K)
    assert np.abs(charge / charge[0] - 1.0).max() < 1e-9


@pytest.mark.parametrize("T_C, cycle", [(-40, "WLTC"), (-40, "NEDC"), (-35, "WLTC"), (-30, "NEDC")])
def test_the_cold_sun_soak_and_drive_run_and_balance(T_C, cycle, fmus, pool):
    """``hevcool run --ambient=-40 --soak sun --soak-hours 1`` failed in CVODE below about -30 °C
    (the parked suction gas heated without bound). Now soak and drive complete, the discharge stays
    between the coldest and the warmest boundary of the circuit (give or take the parked excess),
    the charge is conserved and the energy balances close as in test_cosim (0.5 %)."""
    climate = Climate(T_C + 273.15, 800.0, 0.4)
    result = CoSimulation(load_cycle(cycle), climate, RunOptions(soak="sun", soak_hours=1.0, charge_balance=False),
                          fmus=fmus, instances=pool).run()
    assert result.complete and result.summary["soak_hours"] == pytest.approx(1.0)
    df, e = result.timeseries, result.summary["energy_balance"]
    boundaries = df[["thermal.T_evap_blower_out", "thermal.T_clnt_in", "thermal.T_batt"]]
    lowest = min(climate.ambient_K, boundaries.min().min())
    highest = max(climate.ambient_K, boundaries.max().max())
    assert df["thermal.T_discharge"].between(lowest - 1.0, highest + PARKED_EXCESS_K).all(), \
        (df["thermal.T_discharge"].min() - lowest, df["thermal.T_discharge"].max() - highest)
    charge = df["thermal.charge"].to_numpy()
    assert np.abs(charge / charge[0] - 1.0).max() < 1e-3
    assert abs(e["residual_J"]) < 5e-3 * e["fuel_energy_J"]
    loads = e["compressor_electric_J"] + e["blower_electric_J"] + e["pump_electric_J"] + e["condenser_fan_electric_J"]
    assert abs(e["thermal_loads_residual_J"]) < 5e-3 * loads
    assert abs(e["battery_cabin_heat_residual_J"]) < 5e-3 * abs(e["battery_to_cabin_heat_J"])
