within HEVCooling.Battery;
model BatteryFMU "Battery pack and coolant loop with an ideal chiller, top level of the battery FMU"
  import HEVCooling.Units;
  extends BaseClasses.LoopParameters;

  // ---- inputs ------------------------------------------------------------------------------------
  input Units.HeatFlowRate Q_gen(start=0) "Joule heat generated in the cells (from the powertrain)";
  input Units.Temperature T_amb(start=298.15) "Ambient air temperature";
  input Units.Velocity v_veh(start=0) "Vehicle speed";
  input Units.Temperature T_cabin_int(start=298.15)
    "Temperature of the cabin interior (from the cabin FMU)";
  input Real pump_on(unit="1", start=0) "Coolant pump command: 0 off, 1 on";
  input Units.HeatFlowRate Q_flow_chiller(start=0)
    "Heat flow removed from the coolant in the chiller (ideal chiller stand-in)";

  // ---- outputs: temperatures and flow -----------------------------------------------------------------
  output Units.Temperature T_batt "Lumped battery temperature";
  output Units.Temperature T_clnt_in "Coolant temperature at the battery inlet";
  output Units.Temperature T_clnt_out "Coolant temperature at the battery outlet";
  output Units.Temperature T_chiller_in "Coolant temperature at the chiller inlet";
  output Units.Temperature T_chiller_out "Coolant temperature at the chiller outlet";
  output Units.MassFlowRate m_flow "Coolant mass flow rate";
  output Real R_amb(unit="K/W") "Battery-ambient resistance at the current vehicle speed";

  // ---- outputs: heat flows (gains of the battery, eq. 4) and energies ------------------------------------
  output Units.HeatFlowRate Q_flow_amb "Heat flow from the ambient into the battery (eq. 5)";
  output Units.HeatFlowRate Q_flow_cabin
    "Heat flow from the cabin interior into the battery (eq. 6)";
  output Units.HeatFlowRate Q_flow_clnt "Heat flow from the coolant into the battery (eq. 7)";
  output Units.HeatFlowRate Q_flow_gen "Joule heat generated in the battery";
  output Units.HeatFlowRate Q_flow_chiller_removed
    "Heat flow actually removed in the chiller (= Q_flow_chiller above T_chiller_min + dT_chiller_fade)";
  output Units.Energy E_batt "Stored energy of the battery relative to 298.15 K (T_ref)";
  output Units.Energy E_clnt
    "Stored energy of coolant and walls (hoses, tank, chiller) relative to 298.15 K (T_ref)";

  // ---- the ideal chiller ----------------------------------------------------------------------
  parameter Units.Volume V_chiller = 0.0001 "Coolant volume of the chiller";
  parameter Units.HeatCapacity C_wall_chiller = 400
    "Heat capacity of the chiller wall on the coolant side";
  parameter Units.Temperature T_chiller_min = 273.15
    "Coolant temperature at which the ideal chiller's heat removal has faded to zero";
  parameter Units.TemperatureDifference dT_chiller_fade = 5
    "Fade width: full heat removal at and above T_chiller_min + dT_chiller_fade";
  parameter Units.Temperature T_chiller_start = 298.15 "Initial coolant temperature, chiller";

  CoolingLoop cooling(
    n_cells=n_cells,
    m_cell=m_cell,
    c_cell=c_cell,
    n_modules=n_modules,
    m_module_al=m_module_al,
    m_module_polymer=m_module_polymer,
    m_module_cu=m_module_cu,
    c_al=c_al,
    c_polymer=c_polymer,
    c_cu=c_cu,
    R_amb_0=R_amb_0,
    R_amb_50=R_amb_50,
    v_50=v_50,
    n_amb=n_amb,
    v_eps=v_eps,
    A_amb=A_amb,
    R_cabin=R_cabin,
    R_clnt=R_clnt,
    cp_clnt=cp_clnt,
    dcp_dT_clnt=dcp_dT_clnt,
    rho_clnt=rho_clnt,
    T_ref=T_ref,
    m_flow_nominal=m_flow_nominal,
    m_flow_min=m_flow_min,
    V_supply=V_supply,
    C_wall_supply=C_wall_supply,
    V_return=V_return,
    C_wall_return=C_wall_return,
    V_tank=V_tank,
    C_wall_tank=C_wall_tank,
    T_batt_start=T_batt_start,
    T_supply_start=T_supply_start,
    T_return_start=T_return_start,
    T_tank_start=T_tank_start,
    Q_gen=Q_gen,
    T_amb=T_amb,
    v_veh=v_veh,
    T_cabin_int=T_cabin_int,
    pump_on=pump_on,
    T_from_chiller=chiller.T) "Battery and coolant loop";
  Components.IdealChiller chiller(
    V=V_chiller,
    rho=rho_clnt,
    C_wall=C_wall_chiller,
    cp_ref=cp_clnt,
    dcp_dT=dcp_dT_clnt,
    T_ref=T_ref,
    T_start=T_chiller_start,
    T_min=T_chiller_min,
    dT_fade=dT_chiller_fade,
    m_flow=cooling.m_flow,
    T_in=cooling.T_to_chiller,
    Q_flow_set=Q_flow_chiller) "Coolant side of the chiller, ideal heat removal";
equation
  T_batt = cooling.pack.T;
  T_clnt_in = cooling.pipe.T_in;
  T_clnt_out = cooling.pipe.T_out;
  T_chiller_in = cooling.T_to_chiller;
  T_chiller_out = chiller.T;
  m_flow = cooling.m_flow;
  R_amb = cooling.pack.R_amb;
  Q_flow_amb = cooling.pack.Q_amb;
  Q_flow_cabin = cooling.pack.Q_cabin;
  Q_flow_clnt = cooling.pack.Q_clnt;
  Q_flow_gen = Q_gen;
  Q_flow_chiller_removed = chiller.Q_flow_removed;
  E_batt = cooling.E_batt;
  E_clnt = cooling.E_clnt + chiller.E;
  annotation (
    experiment(StopTime=3600, Interval=1, Tolerance=1e-6),
    Documentation(info="<html>
<p>Battery-cooling subsystem of the target vehicle after the paper's section <i>Battery-cooling
subsystem</i> (equations 4&ndash;7, Table 3, Figure 4):
<a href=\"modelica://HEVCooling.Battery.CoolingLoop\">CoolingLoop</a> (pack, cooling pipe, pump,
hoses, expansion tank) closed by the coolant side of an
<a href=\"modelica://HEVCooling.Battery.Components.IdealChiller\">ideal chiller</a> that removes
<code>Q_flow_chiller</code>, so that the FMU runs without the refrigeration circuit.</p>
<p><b>States</b> (start values from the <code>*_start</code> parameters): battery temperature and
the coolant temperatures of supply hose, return hose, expansion tank and chiller.</p>
<p><b>Heat flows</b> <code>Q_flow_amb</code>, <code>Q_flow_cabin</code>, <code>Q_flow_clnt</code>
and <code>Q_flow_gen</code> are gains of the battery: <code>C dT_batt/dt</code> is their sum
(eq. 4). Energy balance of the whole FMU: <code>d(E_batt + E_clnt)/dt = Q_flow_gen + Q_flow_amb +
Q_flow_cabin - Q_flow_chiller_removed</code>.</p>
<p>Every parameter value and its source is in <code>python/hevcool/data/battery.toml</code>; the
model, the capacity derivation and the tests are described in <code>docs/battery.md</code>.</p>
</html>"));
end BatteryFMU;
