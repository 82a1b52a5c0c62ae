"""Rule-based energy management (paper, "Subsystem-level verification": EV mode at low speed,
hybrid drive above 24 km/h, engine stop, regeneration, SoC lower limit 50 % and charge event).

Modes (first rule that applies):

``standstill``         vehicle at rest and target 0: engine off, no torque.
``standstill_charge``  at rest, but SoC < ``soc_ev_min`` or the battery cannot carry the
                       electrical loads: clutch closed, gearbox in neutral, engine drives the
                       e-machine as a generator at ``standstill_charge_speed``; once started it
                       goes on until the charge event ends (SoC >= ``soc_charge_end``).
``braking``            wheel force request <= 0: clutch open, engine off; the e-machine
                       regenerates up to its torque/power limit and the battery's charge-power
                       limit (which is 0 at ``soc_max``), above ``regen_min_speed``; the friction
                       brakes take the rest.
``ev``                 traction with the target speed below ``hybrid_speed_threshold`` (24 km/h;
                       a running engine keeps running down to threshold - hysteresis), SoC >=
                       ``soc_ev_min``, and the e-machine and battery can deliver the request
                       within ``ev_max_power``: clutch open, engine off. Within
                       ``engine_min_dwell`` of its last start or stop the engine holds its
                       state instead of following the speed rule (a stopped engine starts
                       early only where EV drive cannot carry the request).
``hybrid``             otherwise: clutch closed (slipping below idle speed), the engine delivers
                       the request; the e-machine boosts when the engine is at full load, and
                       otherwise follows a SoC feedback (:meth:`RuleBasedEms.feedback_power`):
                       its DC power is proportional to SoC - ``soc_target``, up to
                       ``assist_power`` (assist, at most ``assist_max_share`` of the torque
                       request) above the target and down to ``-load_shift_power`` (load-point
                       shift: the engine drives the e-machine as a generator) below it. The
                       e-machine stays off while the requested power is below its no-load
                       losses. The feedback spends regenerated energy and replaces what EV
                       driving used, so the EMS is charge-sustaining: over a cycle the SoC
                       returns towards the target whatever it started from.
``hybrid_charge``      hybrid during a charge event (starts when SoC < ``soc_window_low`` = 50 %,
                       ends at ``soc_charge_end``): load-point shift, the engine also drives the
                       e-machine as a generator so that the battery charges at ``charge_power``
                       on top of the electrical loads.

In hybrid modes the e-machine also generates whatever electrical load the battery cannot carry.
"""

from __future__ import annotations

from .battery import Battery
from .driveline import Driveline
from .emachine import EMachine
from .engine import DieselEngine
from .params import EmsParams

__all__ = ["MODES", "RuleBasedEms"]

#: Mode names by code (the code is what :meth:`RuleBasedEms.decide` returns).
MODES = ("standstill", "standstill_charge", "braking", "ev", "hybrid", "hybrid_charge")
STANDSTILL, STANDSTILL_CHARGE, BRAKING, EV, HYBRID, HYBRID_CHARGE = range(6)


class RuleBasedEms:
    """Stateless rules; the caller owns gear, engine-on and charge-event states."""

    def __init__(self, p: EmsParams, engine: DieselEngine, em: EMachine, driveline: Driveline,
                 battery: Battery):
        self.params = p
        self.engine, self.em, self.dl, self.battery = engine, em, driveline, battery
        self.v_on = p.hybrid_speed_threshold_mps
        self.v_off = p.hybrid_speed_threshold_mps - p.hybrid_speed_hysteresis_mps
        self.p_system = engine.params.rated_power_W + em.p_max

    def feedback_power(self, soc: float) -> float:
        """E-machine DC power the hybrid mode asks for at ``soc``, W (> 0 assist, < 0 load-point
        shift; the battery also carries the electrical loads): proportional to
        soc - soc_target, reaching ``assist_power`` and ``-load_shift_power`` at
        soc_target +- soc_feedback_band, constant beyond."""
        p = self.params
        x = (soc - p.soc_target) / p.soc_feedback_band
        if x >= 0.0:
            return p.assist_power_W * (x if x < 1.0 else 1.0)
        return p.load_shift_power_W * (x if x > -1.0 else -1.0)

    def update_charge_event(self, active: bool, soc: float) -> bool:
        """Charge-event flag for this step: set below ``soc_window_low``, cleared at
        ``soc_charge_end``."""
        if soc < self.params.soc_window_low:
            return True
        if soc >= self.params.soc_charge_end:
            return False
        return active

    def decide(self, f_req: float, v_mean: float, v_target: float, v0: float, gear: int,
               engine_was_on: bool, charge_event: bool, soc: float, p_dis_max: float,
               p_chg_max: float, p_aux: float, engine_held: bool) -> tuple:
        """Choose the mode and the torques for one step.

        Args:
            f_req: wheel force request of the driver, N.
            v_mean: planned mean speed of the step, m/s (sets the shaft speeds).
            v_target: target speed at the end of the step, m/s.
            v0: vehicle speed at the start of the step, m/s.
            gear: gear at the start of the step.
            engine_was_on: whether the engine ran in the previous step.
            engine_held: whether the engine is within its minimum dwell after a start or stop:
                in traction it then keeps ``engine_was_on`` instead of the speed rule.
            charge_event: charge-event flag (see :meth:`update_charge_event`).
            soc: state of charge, -.
            p_dis_max, p_chg_max: battery terminal power limits for this step, W (>= 0).
            p_aux: electrical loads on the HV bus (incl. DC-DC input), W.

        Returns:
            ``(mode, gear, clutch_closed, engine_speed, engine_torque, em_speed, em_torque,
            powertrain_wheel_force, friction_brake_force)`` in rad/s, N m and N; the friction
            brake force is <= 0.
        """
        p = self.params
        dl, em, eng = self.dl, self.em, self.engine

        if v0 <= 0.0 and v_target <= 0.0:
            if soc < p.soc_ev_min or p_aux > p_dis_max or (engine_was_on and charge_event):
                w = eng.params.standstill_charge_speed_rad_s
                p_gen = min(p.standstill_charge_power_W, p_chg_max) + p_aux
                t_em = max(em.torque_for_electric_power(-p_gen, w), -em.max_torque(w))
                t_eng = min(-t_em, eng.max_torque(w))
                return (STANDSTILL_CHARGE, 1, True, w, t_eng, w, -t_eng, 0.0, 0.0)
            return (STANDSTILL, 1, False, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)

        demand = f_req * v_mean / self.p_system if f_req > 0.0 else 0.0
        gear = dl.scheduled_gear(gear, v_mean, demand)
        w_in = dl.input_speed(v_mean, gear)

        if f_req <= 0.0:
            t_req = dl.input_torque(f_req, gear, w_in)
            t_em = 0.0
            if t_req > 0.0:                                 # less deceleration than the drag
                p_avail = p_dis_max - p_aux                 # gives: the e-machine makes it up
                if p_avail > 0.0 and w_in > 0.0:
                    t_em = min(t_req, em.max_torque(w_in),
                               em.torque_for_electric_power(p_avail, w_in))
                    if t_em < 0.0:
                        t_em = 0.0
            elif v_mean >= p.regen_min_speed_mps and p_chg_max + p_aux > 0.0:
                t_batt = em.torque_for_electric_power(-(p_chg_max + p_aux), w_in)
                t_em = max(t_req, -em.max_torque(w_in), t_batt)
                if t_em > 0.0:
                    t_em = 0.0
            f_pt = dl.wheel_force(t_em, gear, w_in)
            return (BRAKING, gear, False, 0.0, 0.0, w_in, t_em, f_pt, min(f_req - f_pt, 0.0))

        t_req = dl.input_torque(f_req, gear, w_in)
        if engine_held:
            want_engine = engine_was_on
        else:
            want_engine = v_target > self.v_on or (engine_was_on and v_target > self.v_off)
        if not want_engine and soc >= p.soc_ev_min:
            p_ev_avail = p_dis_max - p_aux
            if t_req <= em.max_torque(w_in) and t_req * w_in <= p.ev_max_power_W and \
                    em.electric_power(t_req, w_in) <= p_ev_avail:
                return (EV, gear, False, 0.0, 0.0, w_in, t_req, f_req, 0.0)

        # hybrid: keep the engine above idle where a lower gear allows, kick down if short
        w_idle, w_max = eng.idle_speed_rad_s, eng.max_speed_rad_s
        while gear > 1 and w_in < w_idle and dl.input_speed(v_mean, gear - 1) < 0.9 * w_max:
            gear -= 1
            w_in = dl.input_speed(v_mean, gear)
            t_req = dl.input_torque(f_req, gear, w_in)
        while gear > 1:
            w_e = w_in if w_in > w_idle else w_idle
            if t_req <= eng.max_torque(w_e) + em.max_torque(w_in):
                break
            w_lower = dl.input_speed(v_mean, gear - 1)
            if w_lower > 0.95 * w_max:
                break
            gear -= 1
            w_in = w_lower
            t_req = dl.input_torque(f_req, gear, w_in)
        w_eng = w_in if w_in > w_idle else w_idle           # clutch slips below idle speed

        if charge_event:                                    # charge event: fixed load shift
            mode = HYBRID_CHARGE
            p_em_el = -(min(p.charge_power_W, p_chg_max) + p_aux)
            switch_on = True
        else:                                               # SoC feedback: assist or charge
            mode = HYBRID
            p_em_el = min(max(self.feedback_power(soc), -p_chg_max - p_aux), p_dis_max - p_aux)
            switch_on = p_aux > p_dis_max                   # loads the battery cannot carry
        t_em = 0.0
        if w_in > 0.0 and (switch_on or abs(p_em_el) > em.no_load_loss(w_in)):
            t_em = em.torque_for_electric_power(p_em_el, w_in)
            if t_em > 0.0:
                t_em = min(t_em, p.assist_max_share * t_req, em.max_torque(w_in))
            else:
                t_em = max(t_em, -em.max_torque(w_in))
        t_eng = t_req - t_em
        t_eng_max = eng.max_torque(w_eng)
        if t_eng > t_eng_max:
            t_eng = t_eng_max
            t_em = t_req - t_eng
            if t_em > 0.0:                                  # boost
                p_avail = p_dis_max - p_aux
                t_batt = em.torque_for_electric_power(p_avail, w_in) if p_avail > 0.0 else 0.0
                t_em = min(t_em, em.max_torque(w_in), t_batt)
        f_pt = dl.wheel_force(t_eng + t_em, gear, w_in)
        return (mode, gear, True, w_eng, t_eng, w_in, t_em, f_pt, 0.0)
