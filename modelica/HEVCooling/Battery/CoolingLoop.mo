within HEVCooling.Battery;
model CoolingLoop "Battery pack and its coolant loop up to the chiller (reusable subsystem)"
  import HEVCooling.Units;

  extends BaseClasses.LoopParameters;

  // ---- inputs --------------------------------------------------------------------------------------
  input Units.HeatFlowRate Q_gen "Joule heat generated in the cells";
  input Units.Temperature T_amb "Ambient air temperature";
  input Units.Velocity v_veh "Vehicle speed";
  input Units.Temperature T_cabin_int "Temperature of the cabin interior";
  input Real pump_on(unit="1") "Pump command (0 off, 1 on)";
  input Units.Temperature T_from_chiller "Coolant temperature at the chiller outlet (returning)";

  // ---- interface to the chiller ------------------------------------------------------------------
  output Units.Temperature T_to_chiller "Coolant temperature leaving the loop towards the chiller";
  output Units.MassFlowRate m_flow "Coolant mass flow rate";

  Components.Pack pack(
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
    T_ref=T_ref,
    T_start=T_batt_start,
    Q_gen=Q_gen,
    T_amb=T_amb,
    T_cabin_int=T_cabin_int,
    v_veh=v_veh) "Battery pack (eqs. 4-6)";
  Components.Pump pump(m_flow_nominal=m_flow_nominal, m_flow_min=m_flow_min, on=pump_on)
    "Coolant pump";
  Components.MixingVolume supply(
    V=V_supply,
    rho=rho_clnt,
    C_wall=C_wall_supply,
    cp_ref=cp_clnt,
    dcp_dT=dcp_dT_clnt,
    T_ref=T_ref,
    T_start=T_supply_start,
    m_flow=pump.m_flow,
    T_in=T_from_chiller) "Hose from the chiller to the battery";
  Components.CoolingPipe pipe(
    R_clnt=R_clnt,
    cp_ref=cp_clnt,
    dcp_dT=dcp_dT_clnt,
    T_ref=T_ref,
    m_flow=pump.m_flow,
    T_in=supply.T) "Cooling pipe in the battery (eq. 7)";
  Components.MixingVolume hose_return(
    V=V_return,
    rho=rho_clnt,
    C_wall=C_wall_return,
    cp_ref=cp_clnt,
    dcp_dT=dcp_dT_clnt,
    T_ref=T_ref,
    T_start=T_return_start,
    m_flow=pump.m_flow,
    T_in=pipe.T_out) "Hose from the battery to the expansion tank";
  Components.MixingVolume tank(
    V=V_tank,
    rho=rho_clnt,
    C_wall=C_wall_tank,
    cp_ref=cp_clnt,
    dcp_dT=dcp_dT_clnt,
    T_ref=T_ref,
    T_start=T_tank_start,
    m_flow=pump.m_flow,
    T_in=hose_return.T) "Expansion tank at the pump suction";
  Units.Energy E_batt "Stored energy of the battery relative to T_ref";
  Units.Energy E_clnt "Stored energy of the loop's coolant and walls relative to T_ref";
equation
  connect(pack.port, pipe.port);
  T_to_chiller = tank.T;
  m_flow = pump.m_flow;
  E_batt = pack.E;
  E_clnt = supply.E + hose_return.E + tank.E;
  annotation (Documentation(info="<html>
<p>The battery-cooling circuit of the paper's Figure 4 without the chiller: coolant returning from
the chiller at <code>T_from_chiller</code> flows through the supply hose to the cooling pipe in the
pack, then through the return hose to the expansion tank and the pump, and leaves towards the
chiller at <code>T_to_chiller</code> with the mass flow rate <code>m_flow</code> set by the pump.
The hoses and the tank are ideally mixed coolant volumes with the heat capacity of their walls;
heat losses of hoses and tank to their surroundings are neglected.</p>
<p>This is the interface to the refrigeration circuit (Figure 9): a refrigerant&ndash;coolant
chiller takes <code>T_to_chiller</code> and <code>m_flow</code> and returns its coolant outlet
temperature as <code>T_from_chiller</code>. <a href=\"modelica://HEVCooling.Battery.BatteryFMU\">
BatteryFMU</a> closes the loop with an ideal chiller instead. The coolant in the chiller is not
part of this model (it belongs to the chiller).</p>
<p><code>E_batt</code> and <code>E_clnt</code> are the stored energies relative to
<code>T_ref</code>; over any run <code>d(E_batt + E_clnt)/dt = Q_gen + pack.Q_amb + pack.Q_cabin
+ m_flow (h(T_from_chiller) - h(T_to_chiller))</code>.</p>
</html>"));
end CoolingLoop;
