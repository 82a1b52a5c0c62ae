"""The powertrain as a discrete-time system stepped by a co-simulation master.

>>> pt = Powertrain(load_vehicle(), ambient_temperature_K=298.15)
>>> r = pt.step(v_target_mps=1.0, dt_s=1.0, battery_temperature_K=303.15)
>>> r.mode, round(r.vehicle_speed_mps, 6)
('ev', 1.0)
>>> pt.step_tuple(2.0, 1.0, 303.15, 0.0, 0.0)[STEP_FIELDS.index("vehicle_speed_mps")]
2.0

One :meth:`Powertrain.step` advances the vehicle by ``dt_s`` towards the target speed at the end
of the step. Inputs per step: target speed (cycle), battery temperature (battery FMU), electrical
loads on the HV bus (e-compressor, from the refrigeration FMU) and additional 12 V loads (blower,
coolant pump) that reach the battery through the DC-DC converter. Outputs: a
:class:`StepResult` with step-mean powers and end-of-step states, among them the vehicle speed
and the battery Joule heat for the thermal FMUs. :meth:`Powertrain.step_tuple` is the same step
returning a plain tuple in :data:`STEP_FIELDS` order (the fast path of a co-simulation master).
The ambient temperature (air density for the aerodynamic drag) is fixed per instance.

Per step: driver force request → battery power limits at the present SoC and temperature →
energy management (mode, gear, torques) → eq. 13 gives the end speed → engine fuel, e-machine
electric power → battery current, voltage, heat and SoC. Shaft speeds use the planned mean speed
of the step, (v0 + v_target) / 2; when the powertrain cannot deliver the request the step is
evaluated once more at the mean speed actually reached, (v0 + v1) / 2. All state lives in the
instance (:meth:`get_state`, :meth:`set_state`, :meth:`copy`, :meth:`reset`); parameters are
immutable and shared.
"""

from __future__ import annotations

import copy as _copy
import math
from dataclasses import dataclass, fields

from .battery import Battery
from .driveline import Driveline
from .emachine import EMachine
from .ems import MODES, STANDSTILL, STANDSTILL_CHARGE, RuleBasedEms
from .engine import DieselEngine
from .params import VehicleParams, load_vehicle
from .vehicle import Driver, LongitudinalDynamics, air_density_kg_m3

__all__ = ["Powertrain", "PowertrainState", "StepResult", "STEP_FIELDS"]


@dataclass(slots=True)
class StepResult:
    """Result of one step. Powers and flows are means over the step; states are at its end.

    Signs: battery current and power > 0 when discharging; e-machine torque > 0 when motoring;
    friction brake force and power <= 0.
    """
    time_s: float                       #: time at the end of the step, s
    vehicle_speed_mps: float            #: vehicle speed at the end of the step, m/s
    vehicle_speed_target_mps: float     #: target (cycle) speed at the end of the step, m/s
    speed_error_mps: float              #: target - actual speed at the end of the step, m/s
    acceleration_mps2: float            #: mean acceleration over the step, m/s²
    distance_m: float                   #: distance since reset, m
    traction_force_request_N: float     #: driver's wheel force request, N
    powertrain_wheel_force_N: float     #: wheel force from engine and e-machine, N
    friction_brake_force_N: float       #: friction brake force requested, N (<= 0)
    powertrain_wheel_power_W: float     #: powertrain power at the wheels, W
    friction_brake_power_W: float       #: power dissipated by the friction brakes, W (<= 0)
    driveline_loss_W: float             #: gearbox, transfer case and drive-unit losses, W (>= 0)
    rolling_resistance_power_W: float   #: F_RR v, W
    aero_drag_power_W: float            #: F_A v, W
    inertia_power_W: float              #: d/dt (½ m_eq v²), W
    mode: str                           #: energy-management mode (see hevcool.powertrain.ems)
    gear: int                           #: engaged gear, 1..8
    clutch_closed: bool                 #: engine clutch closed (engine running)
    engine_speed_rad_s: float           #: engine speed, rad/s (0 when stopped)
    engine_torque_Nm: float             #: engine brake torque, N m
    engine_power_W: float               #: engine brake power, W
    clutch_slip_loss_W: float           #: engine torque × slip speed (clutch below idle), W
    fuel_mass_flow_kg_s: float          #: fuel mass flow, kg/s
    fuel_power_W: float                 #: fuel mass flow × LHV, W
    fuel_mass_kg: float                 #: fuel used since reset, kg
    em_speed_rad_s: float               #: e-machine speed, rad/s
    em_torque_Nm: float                 #: e-machine torque, N m
    em_mechanical_power_W: float        #: e-machine shaft power, W
    em_electric_power_W: float          #: e-machine DC power, W
    battery_current_A: float            #: pack current, A (> 0 discharge)
    battery_voltage_V: float            #: pack terminal voltage, V
    battery_ocv_V: float                #: pack open-circuit voltage at the start of the step, V
    battery_power_W: float              #: pack terminal power, W (> 0 discharge)
    battery_soc: float                  #: state of charge at the end of the step, -
    battery_joule_heat_W: float         #: I² R heat generated in the pack, W (to battery FMU)
    battery_resistance_ohm: float       #: pack resistance used in the step, Ω
    battery_discharge_limit_W: float    #: discharge power limit in the step, W
    battery_charge_limit_W: float       #: charge power limit in the step, W
    hv_aux_electric_W: float            #: HV loads (e-compressor), W
    lv_electric_W: float                #: total 12 V load (base + blower + pump ...), W
    dcdc_input_W: float                 #: DC-DC converter input on the HV side, W
    electric_deficit_W: float           #: electric demand the battery could not supply, W
    electric_surplus_W: float           #: generated power the battery could not absorb, W


#: Field names of :class:`StepResult` in order.
STEP_FIELDS = tuple(f.name for f in fields(StepResult))
_MODE_INDEX = STEP_FIELDS.index("mode")


@dataclass
class PowertrainState:
    """Complete dynamic state of a :class:`Powertrain` (SI units)."""
    time_s: float = 0.0
    speed_mps: float = 0.0
    target_prev_mps: float = 0.0
    speed_error_integral_m: float = 0.0
    gear: int = 1
    engine_on: bool = False
    charge_event: bool = False
    soc: float = 0.5
    distance_m: float = 0.0
    fuel_mass_kg: float = 0.0
    engine_starts: int = 0
    engine_switch_time_s: float = -math.inf


class Powertrain:
    """Parallel HEV powertrain and vehicle, stepped at a fixed or variable step.

    Args:
        params: vehicle parameters (default: :func:`load_vehicle` of the packaged file).
        initial_soc: state of charge at reset (default ``params.battery.initial_soc``).
        ambient_temperature_K: ambient air temperature, K; sets the air density of the drag
            (dry air at 101325 Pa); default 298.15 K, the paper's 25 °C baseline.
    """

    def __init__(self, params: VehicleParams | None = None, *, initial_soc: float | None = None,
                 ambient_temperature_K: float = 298.15):
        p = params if params is not None else load_vehicle()
        if not (200.0 < ambient_temperature_K < 350.0):
            raise ValueError(f"ambient_temperature_K = {ambient_temperature_K!r} must be in "
                             f"(200, 350) K")
        self._params = p
        self.ambient_temperature_K = float(ambient_temperature_K)
        self.dynamics = LongitudinalDynamics(p.body, air_density_kg_m3(ambient_temperature_K))
        self.driver = Driver(p.driver, self.dynamics)
        self.engine = DieselEngine(p.engine, p.fuel)
        self.emachine = EMachine(p.emachine)
        self.driveline = Driveline(p.driveline, p.shift, p.body.wheel_radius_m)
        self.battery = Battery(p.battery)
        self.ems = RuleBasedEms(p.ems, self.engine, self.emachine, self.driveline, self.battery)
        self._lhv = p.fuel.lower_heating_value_J_kg
        self._eta_dcdc = p.electrical.dcdc_efficiency
        self._lv_base = p.electrical.lv_base_load_W
        self._min_dwell = p.ems.engine_min_dwell_s
        self.reset(initial_soc=initial_soc)

    @property
    def params(self) -> VehicleParams:
        """The (immutable) vehicle parameters."""
        return self._params

    # -- state ----------------------------------------------------------------------------

    def reset(self, *, initial_soc: float | None = None, speed_mps: float = 0.0) -> None:
        """Back to t = 0 at ``speed_mps`` with ``initial_soc`` (default from the parameters)."""
        b = self._params.battery
        soc = b.initial_soc if initial_soc is None else float(initial_soc)
        if not b.soc_min <= soc <= b.soc_max:
            raise ValueError(f"initial_soc = {soc!r} outside the battery's SoC bounds "
                             f"[{b.soc_min}, {b.soc_max}]")
        if not (math.isfinite(speed_mps) and speed_mps >= 0.0):
            raise ValueError(f"speed_mps = {speed_mps!r} must be finite and >= 0")
        self._t = 0.0
        self._v = float(speed_mps)
        self._vt_prev = float(speed_mps)
        self._integral = 0.0
        self._gear = 1
        self._engine_on = False
        self._charge_event = False
        self._soc = soc
        self._dist = 0.0
        self._fuel = 0.0
        self._starts = 0
        self._switch_t = -math.inf  # start of the step in which the engine last started or stopped, s

    def get_state(self) -> PowertrainState:
        """A snapshot of the dynamic state."""
        return PowertrainState(self._t, self._v, self._vt_prev, self._integral, self._gear,
                               self._engine_on, self._charge_event, self._soc, self._dist,
                               self._fuel, self._starts, self._switch_t)

    def set_state(self, state: PowertrainState) -> None:
        """Restore a snapshot taken with :meth:`get_state`."""
        (self._t, self._v, self._vt_prev, self._integral, self._gear, self._engine_on,
         self._charge_event, self._soc, self._dist, self._fuel, self._starts, self._switch_t) = (
            state.time_s, state.speed_mps, state.target_prev_mps, state.speed_error_integral_m,
            state.gear, state.engine_on, state.charge_event, state.soc, state.distance_m,
            state.fuel_mass_kg, state.engine_starts, state.engine_switch_time_s)

    def copy(self) -> "Powertrain":
        """An independent copy with the same state (parameters and component models shared)."""
        return _copy.copy(self)

    @property
    def soc(self) -> float:
        """Present state of charge, -."""
        return self._soc

    @property
    def speed_mps(self) -> float:
        """Present vehicle speed, m/s."""
        return self._v

    @property
    def time_s(self) -> float:
        """Time since reset, s."""
        return self._t

    @property
    def fuel_mass_kg(self) -> float:
        """Fuel used since reset, kg."""
        return self._fuel

    @property
    def engine_starts(self) -> int:
        """Number of engine starts since reset."""
        return self._starts

    # -- stepping -------------------------------------------------------------------------

    def step(self, v_target_mps: float, dt_s: float, battery_temperature_K: float,
             hv_aux_electric_W: float = 0.0, lv_aux_electric_W: float = 0.0) -> StepResult:
        """Advance by ``dt_s`` s towards ``v_target_mps`` (target speed at the end of the step).

        Args:
            v_target_mps: cycle speed at the end of the step, m/s (>= 0).
            dt_s: step length, s (> 0; 1 s is the default of the tool).
            battery_temperature_K: lumped battery temperature from the battery FMU, K.
            hv_aux_electric_W: electrical loads on the HV bus (e-compressor), W (>= 0).
            lv_aux_electric_W: 12 V loads on top of the base load (blower, pump), W (>= 0).
        """
        out = self.step_tuple(v_target_mps, dt_s, battery_temperature_K, hv_aux_electric_W,
                              lv_aux_electric_W)
        res = StepResult(*out)
        res.mode = MODES[out[_MODE_INDEX]]
        return res

    def step_tuple(self, v_target: float, dt: float, temp_K: float, p_hv: float,
                   p_lv: float) -> tuple:
        """:meth:`step` with positional arguments, returning a plain tuple of the
        :class:`StepResult` values in :data:`STEP_FIELDS` order, the mode as its index in
        :data:`~hevcool.powertrain.ems.MODES` and the clutch as a bool (no object is built: the
        fast path for a master that stores rows)."""
        if not (dt > 0.0 and dt < 1e6):
            raise ValueError(f"dt_s = {dt!r} must be a positive finite number of seconds")
        if not (0.0 <= v_target < 150.0):
            raise ValueError(f"v_target_mps = {v_target!r} must be in [0, 150) m/s")
        if not (150.0 < temp_K < 450.0):
            raise ValueError(f"battery_temperature_K = {temp_K!r} must be in (150, 450) K")
        if not (0.0 <= p_hv < 1e6 and 0.0 <= p_lv < 1e6):
            raise ValueError(f"hv_aux_electric_W = {p_hv!r} and lv_aux_electric_W = {p_lv!r} "
                             f"must be finite and >= 0")

        dyn, bat = self.dynamics, self.battery
        v0, vtp, soc = self._v, self._vt_prev, self._soc

        # driver
        if v_target <= 0.0 and v0 <= 0.0:
            f_req, err = 0.0, 0.0
        else:
            f_req, err = self.driver.force_request(v_target, vtp, v0, self._integral, dt)
        v_mean = 0.5 * (v0 + v_target)

        # battery limits and electrical loads
        ocv = bat.ocv(soc)
        r = bat.resistance(temp_K, soc)
        p_dis, p_chg = bat.power_limits(soc, ocv, r, dt)
        p_lv_total = self._lv_base + p_lv
        p_dcdc = p_lv_total / self._eta_dcdc
        p_aux = p_hv + p_dcdc

        # energy management
        charge_event = self.ems.update_charge_event(self._charge_event, soc)
        held = self._t - self._switch_t < self._min_dwell - 1e-9 * dt
        mode, gear, clutch, w_eng, t_eng, w_em, t_em, f_pt, f_brake = self.ems.decide(
            f_req, v_mean, v_target, v0, self._gear, self._engine_on, charge_event, soc,
            p_dis, p_chg, p_aux, held)

        # vehicle (eq. 13)
        v1 = dyn.end_speed(v0, f_pt + f_brake, dt)
        if f_req > 0.0 and v1 < v_target - 1e-3:
            # traction-limited: the shafts turn slower than planned; redo the step once at the
            # mean speed actually reached, so that gear choice and shaft powers fit the motion
            v_mean = 0.5 * (v0 + v1)
            mode, gear, clutch, w_eng, t_eng, w_em, t_em, f_pt, f_brake = self.ems.decide(
                f_req, v_mean, v_target, v0, self._gear, self._engine_on, charge_event, soc,
                p_dis, p_chg, p_aux, held)
            v1 = dyn.end_speed(v0, f_pt + f_brake, dt)
        v_avg = 0.5 * (v0 + v1)
        f_rr, f_aero = dyn.road_load(v0, v1)
        p_roll = f_rr * v_avg
        p_aero = f_aero * v_avg
        p_inertia = 0.5 * dyn.m_eq * (v1 * v1 - v0 * v0) / dt
        p_wheel = f_pt * v_avg
        p_brake = p_roll + p_aero + p_inertia - p_wheel     # energy balance: <= 0 (rounding)
        # (standstill charging: gearbox in neutral, engine and e-machine turn alone)
        p_driveline = 0.0 if mode == STANDSTILL_CHARGE else \
            self.driveline.loss_power(t_eng + t_em, w_em, gear)

        # engine and e-machine
        if clutch:
            p_fuel = self.engine.fuel_power(t_eng, w_eng)
            p_slip = t_eng * (w_eng - w_em)                 # e-machine turns with the gearbox
        else:
            p_fuel = p_slip = 0.0
        mdot = p_fuel / self._lhv
        p_em_mech = t_em * w_em
        p_em_el = self.emachine.electric_power(t_em, w_em)

        # battery
        p_batt = p_em_el + p_aux
        deficit = surplus = 0.0
        if p_batt > p_dis:
            deficit = p_batt - p_dis
            p_batt = p_dis
        elif p_batt < -p_chg:
            surplus = -p_chg - p_batt
            p_batt = -p_chg
        current = bat.current(p_batt, ocv, r)
        soc_new = soc - current * dt / bat.capacity_As

        # state update
        if f_req > 0.0 and f_pt < f_req - 1.0:
            pass                                            # saturated: freeze the integral
        elif mode == STANDSTILL:
            self._integral = 0.0
        else:
            self._integral += err * dt
        if clutch and not self._engine_on:
            self._starts += 1
        if clutch != self._engine_on:
            self._switch_t = self._t  # the new state holds from the start of this step
        self._t += dt
        self._v = v1
        self._vt_prev = v_target
        self._gear = gear
        self._engine_on = clutch
        self._charge_event = charge_event
        self._soc = soc_new
        self._dist += v_avg * dt
        self._fuel += mdot * dt

        return (self._t, v1, v_target, v_target - v1, (v1 - v0) / dt, self._dist,
                f_req, f_pt, f_brake, p_wheel, p_brake, p_driveline,
                p_roll, p_aero, p_inertia,
                mode, gear, clutch,
                w_eng, t_eng, t_eng * w_eng, p_slip, mdot, p_fuel, self._fuel,
                w_em, t_em, p_em_mech, p_em_el,
                current, ocv - current * r, ocv, p_batt, soc_new, current * current * r, r,
                p_dis, p_chg,
                p_hv, p_lv_total, p_dcdc, deficit, surplus)
