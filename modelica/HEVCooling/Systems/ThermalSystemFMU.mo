within HEVCooling.Systems;
model ThermalSystemFMU
  "Refrigeration circuit, chiller and battery cooling loop: top level of the thermal-system FMU"
  import HEVCooling.Units;

  // ---- inputs -------------------------------------------------------------------------------
  input Real n_comp(unit="rad/s", displayUnit="rpm", start=0.0, min=0)
    "Compressor speed (0 = stopped; the circuit keeps a small minimum-speed offset)";
  input Real txv1_open(unit="1", start=0.0, min=0, max=1)
    "Shut-off flag of TXV1 (evaporator branch): 1 open, 0 shut";
  input Real txv2_open(unit="1", start=0.0, min=0, max=1)
    "Shut-off flag of TXV2 (chiller branch): 1 open, 0 shut";
  input Units.MassFlowRate m_flow_blower(start=0.01, min=0) "Evaporator (blower) air mass flow rate";
  input Units.Temperature T_evap_in(start=298.15, min=223.15, max=373.15)
    "Air temperature at the blower inlet (recirculated cabin air mixed with fresh air)";
  input Units.HumidityRatio X_evap_in(start=0.008, min=0) "Evaporator inlet air humidity ratio";
  input Units.Velocity v_veh(start=0.0, min=0) "Vehicle speed";
  input Units.Temperature T_amb(start=298.15, min=223.15, max=373.15) "Ambient air temperature";
  input Units.HeatFlowRate Q_gen(start=0.0, min=0) "Joule heat generated in the battery cells";
  input Units.Temperature T_cabin_int(start=298.15, min=223.15, max=373.15)
    "Temperature of the cabin's lower interior, the floor above the pack (battery-cabin heat flow, eq. 6)";
  input Real pump_on(unit="1", start=1.0, min=0, max=1) "Coolant pump command: 1 on, 0 off";
  input Real fan_speed(unit="1", start=0.0, min=0, max=1)
    "Condenser air request of the A/C: the fan speed that would give the wanted face velocity at standstill (0 none, 1 full speed)";
  input Units.Temperature T_vent_set(start=273.15, min=223.15, max=373.15)
    "Vent temperature the climate control blends to: the heater core after the evaporator reheats the air up to it (below the air-off temperature: no reheat)";
  input Units.MassFlowRate m_flow_air_engine(start=0.0, min=0)
    "Air mass flow the engine's radiator needs (it sits behind the condenser in the same air stream)";

  // ---- outputs ----------------------------------------------------------------------------------
  output Units.Temperature T_air_off "Evaporator air-off temperature (to the cabin vents)";
  output Units.HumidityRatio X_air_off "Evaporator air-off humidity ratio";
  output Units.HeatFlowRate Q_flow_evap_sens "Evaporator sensible capacity";
  output Units.HeatFlowRate Q_flow_evap_lat "Evaporator latent capacity (condensation)";
  output Units.HeatFlowRate Q_flow_chiller "Chiller capacity (heat taken from the coolant)";
  output Units.HeatFlowRate Q_flow_cond "Condenser heat (to the air)";
  output Units.HeatFlowRate Q_flow_reheat "Heat of the heater core after the evaporator (from the engine coolant)";
  output Units.Energy E_reheat "Heater-core heat since the start (of Q_flow_reheat)";
  output Units.Power P_comp_shaft "Compressor shaft power";
  output Units.Power P_comp_el
    "Compressor electric power booked to the vehicle (the minimum-speed offset removed)";
  output Units.Energy E_comp_el "Compressor electric energy since the start (of P_comp_el)";
  output Units.Power P_blower_el
    "Blower electric power; it ends up as heat in the air stream ahead of the evaporator";
  output Units.Energy E_blower_el "Blower electric energy since the start (of P_blower_el)";
  output Units.Power P_fan_el "Condenser fan electric power";
  output Real fan_speed_applied(unit="1")
    "Speed the fan runs at: the larger request, less what the ram air gives (0 once the ram air alone meets it)";
  output Units.Energy E_fan_el "Condenser fan electric energy since the start (of P_fan_el)";
  output Units.Temperature T_evap_blower_out
    "Air temperature entering the evaporator: the inlet air warmed by the blower";
  output Units.MassFlowRate m_flow_vent
    "Air mass flow rate through the evaporator to the cabin vents (the blower flow with the evaporator's small offset)";
  output Units.Power P_pump_el "Coolant pump electric power";
  output Units.Energy E_pump_el "Coolant pump electric energy since the start";
  output Units.AbsolutePressure p_suction "Compressor suction pressure";
  output Units.AbsolutePressure p_discharge "Compressor discharge pressure";
  output Units.Temperature T_discharge "Compressor discharge temperature";
  output Units.TemperatureDifference superheat_evap "Superheat at the evaporator outlet";
  output Units.TemperatureDifference superheat_chiller "Superheat at the chiller outlet";
  output Units.Temperature T_evap "Evaporator temperature held at 5 degC or above by the controller";
  output Units.Temperature T_evap_fin "Mean evaporator fin (wall) temperature (frost protection)";
  output Units.Temperature T_chiller "Chiller temperature held at 10 degC or above by the controller";
  output Units.Temperature T_batt "Lumped battery temperature";
  output Units.Temperature T_clnt_in "Coolant temperature at the battery inlet";
  output Units.Temperature T_clnt_out "Coolant temperature at the battery outlet";
  output Units.HeatFlowRate Q_flow_batt_amb "Heat flow from the ambient into the battery (eq. 5)";
  output Units.HeatFlowRate Q_flow_batt_cabin "Heat flow from the cabin interior into the battery (eq. 6)";
  output Units.Energy E_batt_cabin
    "Heat from the cabin interior into the battery since the start (of Q_flow_batt_cabin; the master gives the cabin its negative)";
  output Units.HeatFlowRate Q_flow_batt_clnt "Heat flow from the coolant into the battery (eq. 7)";
  output Units.MassFlowRate m_flow_comp "Refrigerant mass flow rate of the compressor";
  output Units.Mass charge "Refrigerant charge of the circuit";

  // ---- parameters -------------------------------------------------------------------------------
  parameter Units.Power P_pump_nominal = 25.0
    "Electric power of the coolant pump when on (generic 12 V coolant pump, 20-40 W)";
  parameter Units.Temperature T_batt_start = 298.15 "Initial battery temperature";
  parameter Units.Temperature T_supply_start = 298.15 "Initial coolant temperature, supply hose";
  parameter Units.Temperature T_return_start = 298.15 "Initial coolant temperature, return hose";
  parameter Units.Temperature T_tank_start = 298.15 "Initial coolant temperature, expansion tank";
  parameter Units.Temperature T_wall_start = 298.15
    "Initial temperature of the heat exchanger walls (the vehicle soaked at ambient)";

  replaceable model Circuit = HEVCooling.Refrigeration.RefrigerationFMU
    "Refrigeration circuit (its refrigerant)";
  // the side pressures as states: omc's Co-Simulation export differentiates the outputs and reduces
  // the index; with its own choice of states its FMU does not initialise (docs/openmodelica.md)
  Circuit refrigeration(
    p_h(stateSelect=StateSelect.prefer), p_l(stateSelect=StateSelect.prefer),
    n_comp=n_comp, txv1_open=txv1_open, txv2_open=txv2_open, m_flow_blower=m_flow_blower,
    T_air_in=T_evap_blower_out, X_air_in=X_evap_in, v_veh=v_veh, T_amb=T_amb, fan_speed=fan_speed_applied,
    T_clnt_in=cooling.T_to_chiller, m_flow_clnt=cooling.m_flow, T_vent_set=T_vent_set,
    T_wall_start=T_wall_start) "Refrigeration circuit with the chiller (its coolant side included)";
  HEVCooling.Battery.CoolingLoop cooling(
    Q_gen=Q_gen, T_amb=T_amb, v_veh=v_veh, T_cabin_int=T_cabin_int, pump_on=pump_on,
    T_from_chiller=refrigeration.T_clnt_out, T_batt_start=T_batt_start, T_supply_start=T_supply_start,
    T_return_start=T_return_start, T_tank_start=T_tank_start) "Battery and its coolant loop";
  Real fan_request(unit="1")
    "The larger of the A/C's and the radiator's air requests, as the fan speed that meets it at standstill";
  Units.Energy E_comp(start=0.0, fixed=true) "Integral of P_comp_el";
  Units.Energy E_blower(start=0.0, fixed=true) "Integral of P_blower_el";
  Units.Energy E_pump(start=0.0, fixed=true) "Integral of P_pump_el";
  Units.Energy E_fan(start=0.0, fixed=true) "Integral of P_fan_el";
  Units.Energy E_cabin(start=0.0, fixed=true) "Integral of Q_flow_batt_cabin";
  Units.Energy E_heat(start=0.0, fixed=true) "Integral of Q_flow_reheat";
equation
  T_air_off = refrigeration.T_vent;
  X_air_off = refrigeration.X_air_off;
  Q_flow_evap_sens = refrigeration.Q_evap_sens;
  Q_flow_evap_lat = refrigeration.Q_evap_lat;
  Q_flow_chiller = refrigeration.Q_chiller;
  Q_flow_cond = refrigeration.Q_cond;
  Q_flow_reheat = refrigeration.Q_reheat;
  der(E_heat) = Q_flow_reheat;
  E_reheat = E_heat;
  P_comp_shaft = refrigeration.P_shaft;
  P_comp_el = refrigeration.P_elec_corr;
  P_blower_el = refrigeration.P_blower;
  m_flow_vent = refrigeration.m_flow_air_evap;
  T_evap_blower_out = T_evap_in + P_blower_el/((1006.0 + 1860.0*X_evap_in)*m_flow_vent);
  // the radiator's need as a face velocity of the common front-end air stream, then as the fan
  // speed that gives it at standstill (u^2 = (s u_fan_max)^2 + u_natural^2)
  fan_request = max(fan_speed, sqrt(max((m_flow_air_engine*287.05*T_amb/(refrigeration.airflow.p_atm
    *refrigeration.A_face_cond))^2 - refrigeration.u_natural^2, 0.0))/refrigeration.u_fan_max);
  // ram air adds (k_ram v)^2 to u^2: the fan makes up only what it lacks
  fan_speed_applied = min(sqrt(max(fan_request^2 - (refrigeration.k_ram*v_veh/refrigeration.u_fan_max)^2, 0.0)), 1.0);
  P_fan_el = refrigeration.P_fan;
  der(E_fan) = P_fan_el;
  E_fan_el = E_fan;
  P_pump_el = pump_on*P_pump_nominal;
  der(E_comp) = P_comp_el;
  der(E_blower) = P_blower_el;
  der(E_pump) = P_pump_el;
  E_comp_el = E_comp;
  E_blower_el = E_blower;
  E_pump_el = E_pump;
  p_suction = refrigeration.p_suc;
  p_discharge = refrigeration.p_dis;
  T_discharge = refrigeration.T_dis;
  superheat_evap = refrigeration.SH_evap;
  superheat_chiller = refrigeration.SH_chiller;
  T_evap = refrigeration.T_evap;
  T_evap_fin = refrigeration.T_evap_fin;
  T_chiller = refrigeration.T_chiller;
  T_batt = cooling.pack.T;
  T_clnt_in = cooling.pipe.T_in;
  T_clnt_out = cooling.pipe.T_out;
  Q_flow_batt_amb = cooling.pack.Q_amb;
  Q_flow_batt_cabin = cooling.pack.Q_cabin;
  der(E_cabin) = Q_flow_batt_cabin;
  E_batt_cabin = E_cabin;
  Q_flow_batt_clnt = cooling.pack.Q_clnt;
  m_flow_comp = refrigeration.m_flow_comp;
  charge = refrigeration.m_charge;
  annotation (Documentation(info="<html>
<p>The refrigeration circuit (<code>HEVCooling.Refrigeration.RefrigerationFMU</code>) and the battery
cooling loop (<code>HEVCooling.Battery.CoolingLoop</code>) joined at the chiller: the loop sends its
coolant to the chiller and receives the chiller's outlet temperature back. The blower sits ahead of
the evaporator (a blow-through HVAC module): its electric power ends up as heat in the air stream
entering the evaporator. The condenser fan is the front-end fan that the condenser shares with
the engine's radiator behind it: the controller requests an air flow for the A/C (as the fan speed
that gives it at standstill) and the engine's cooling needs one for the radiator
(<code>m_flow_air_engine</code>); the fan runs for the larger of the two, and only as fast as the
ram air leaves it to: with <code>u^2 = (s u_fan_max)^2 + (k_ram v)^2 + u_natural^2</code>
(<code>CondenserAirFlow</code>), the speed that gives the requested face velocity is
<code>s = ((s_request u_fan_max)^2 - (k_ram v)^2)^0.5 / u_fan_max</code>, 0 once the ram air alone
gives it. Energy booking
follows the paper's remark on offsets: the compressor power without its minimum-speed offset; the
blower, fan and pump powers as drawn; each is integrated, so the master books the exact energy of
a communication step. The heater core after the evaporator (the paper's reheater) blends the air
up to the vent temperature the climate control sets; its heat comes from the engine coolant and
is integrated likewise (<code>E_reheat</code>).</p>
</html>"));
end ThermalSystemFMU;
