within HEVCooling.Refrigeration.Components;
model Evaporator "Evaporator with moist-air air side (Table 1: 235 x 293 x 50 mm, 9 kW, cross flow)"
  import HEVCooling.Units;
  replaceable package Medium = HEVCooling.Media.PartialRefrigerant "Refrigerant";
  extends HEVCooling.Refrigeration.Interfaces.PartialSideVolume;

  // ---- geometry (docs/refrigeration.md, refrigeration.toml [geometry.evaporator]); nominal defaults: the circuit
  // (RefrigerationFMU) sets every one, and the build gives it the values of refrigeration.toml
  parameter Units.Area A_air = 4.7759 "Air-side heat transfer area (fins and tubes)";
  parameter Units.Area A_min_air = 0.0511494 "Minimum free-flow area of the air passages";
  parameter Units.Length D_h_air = 0.00214198 "Hydraulic diameter of the air passages";
  parameter Units.Area A_ref = 0.822744 "Refrigerant-side heat transfer area";
  parameter Units.Area A_flow_ref = 0.000234 "Refrigerant flow cross-section of one pass";
  parameter Units.Length D_h_ref = 0.00133333 "Hydraulic diameter of the refrigerant ports";
  parameter Units.Volume V = 0.000463246 "Refrigerant volume (tubes and tanks)";
  parameter Units.Volume V_inlet = 2.0e-5 "Extra volume at the inlet (valve body, inlet pipe)";
  parameter Units.HeatCapacity C_wall = 1474.03 "Heat capacity of the core (aluminium)";
  // ---- correlations --------------------------------------------------------------------------
  parameter Real C1_air(unit="1") = 0.26106 "Air side, Nu = C1 Re^C2 Pr^n (eq. 11): C1 (calibrated)";
  parameter Real C2_air(unit="1") = 0.51 "Air side, eq. 11: Reynolds exponent C2 (calibrated)";
  parameter Real n_air(unit="1") = 0.333333333333333 "Air side, eq. 11: Prandtl exponent";
  parameter Real C1_ref(unit="1") = 0.023 "Refrigerant side, eq. 10: Dittus-Boelter coefficient";
  parameter Real C2_ref(unit="1") = 0.8 "Refrigerant side, eq. 10: Reynolds exponent";
  parameter Real n_ref(unit="1") = 0.3 "Refrigerant side, eq. 10: Prandtl exponent (heat absorption)";
  parameter Real dx_blend(unit="1") = 0.1 "Width of the phase blends of the refrigerant-side coefficient";
  parameter Units.SpecificEnthalpy h_fg = 2.501e6 "Latent heat of the condensing water vapour";
  parameter Units.AbsolutePressure p_atm = 101325.0 "Air pressure";
  // ---- offsets ---------------------------------------------------------------------------------
  parameter Units.MassFlowRate m_flow_small = 1e-3
    "Refrigerant flow regularisation in the correlations (offset flow)";
  parameter Units.MassFlowRate m_flow_air_small = 0.005
    "Offset air flow: the air side never sees less (the paper's small offsets)";
  parameter Units.HumidityRatio dX_small = 1e-4
    "Smoothing width of the onset of condensation (humidity ratio; narrower for drier air)";
  // ---- initial values ----------------------------------------------------------------------------
  parameter Units.SpecificEnthalpy h1_start = 2.6e5 "Initial specific enthalpy, cell 1";
  parameter Units.SpecificEnthalpy h2_start = 2.6e5 "Initial specific enthalpy, cell 2";
  parameter Units.SpecificEnthalpy h3_start = 2.6e5 "Initial specific enthalpy, cell 3";
  parameter Units.Temperature T_wall_start = 298.15 "Initial wall temperature (all cells)";

  // ---- inputs ----------------------------------------------------------------------------------------
  input Units.MassFlowRate m_flow_in "Refrigerant mass flow rate entering (from the valve)";
  input Units.SpecificEnthalpy h_in "Specific enthalpy of the entering refrigerant";
  input Units.MassFlowRate m_flow_air "Air mass flow rate (blower)";
  input Units.Temperature T_air_in "Air inlet temperature";
  input Units.HumidityRatio X_air_in "Air inlet humidity ratio";
  // ---- outputs ---------------------------------------------------------------------------------------
  output Units.MassFlowRate m_flow_out "Refrigerant mass flow rate leaving (mass balance)";
  output Units.MassFlowRate m_flow_out_0 "Leaving mass flow rate, part independent of dp/dt";
  output Real k_out(unit="m.s2") "Sensitivity of the leaving mass flow rate to dp/dt";
  output Units.SpecificEnthalpy h_out "Specific enthalpy of the leaving refrigerant";
  output Units.Temperature T_air_out "Air-off temperature (mixed)";
  output Units.HumidityRatio X_air_out "Air-off humidity ratio (mixed)";
  output Units.HeatFlowRate Q_sens "Sensible heat flow rate taken from the air";
  output Units.HeatFlowRate Q_lat "Latent heat flow rate taken from the air (condensation)";
  output Units.HeatFlowRate Q_flow "Heat flow rate into the refrigerant";
  output Units.MassFlowRate m_flow_cond "Condensate mass flow rate";
  output Units.Temperature T_sat "Saturation temperature at the side pressure";
  output Units.Temperature T_wall "Mean wall (fin) temperature";
  output Units.TemperatureDifference SH "Superheat at the outlet, T - T_sat (0 if wet)";
  output Units.TemperatureDifference SH_ctrl
    "Enthalpy superheat at the outlet, (h - h_v)/cp_v: the superheat, negative if wet";
  output Units.Temperature T_out "Refrigerant temperature at the outlet";

  BaseClasses.EnthalpyCell cell1(V=V/3 + V_inlet, h_start=h1_start) "Cell 1 (inlet)";
  BaseClasses.EnthalpyCell cell2(V=V/3, h_start=h2_start) "Cell 2";
  BaseClasses.EnthalpyCell cell3(V=V/3, h_start=h3_start) "Cell 3 (outlet)";
  Units.Temperature T_w1(start=T_wall_start, fixed=true) "Wall temperature, cell 1";
  Units.Temperature T_w2(start=T_wall_start, fixed=true) "Wall temperature, cell 2";
  Units.Temperature T_w3(start=T_wall_start, fixed=true) "Wall temperature, cell 3";
  Units.CoefficientOfHeatTransfer alpha_air "Air-side heat transfer coefficient";
  Real NTU_air(unit="1") "Air-side number of transfer units";
  Real eps_air(unit="1") "Air-side effectiveness against the wall";
  Units.MassFlowRate m_air "Effective air mass flow rate (with offset)";
  Units.SpecificHeatCapacity cp_air "Specific heat capacity of the moist air per kg dry air";
protected
  Units.SpecificEnthalpy h_l "Saturated liquid enthalpy";
  Units.SpecificEnthalpy h_v "Saturated vapour enthalpy";
  Units.Density rho_l "Saturated liquid density";
  Units.Density rho_v "Saturated vapour density";
  Real mu_l(unit="Pa.s") "Saturated liquid viscosity";
  Real mu_v(unit="Pa.s") "Saturated vapour viscosity";
  Units.ThermalConductivity lambda_l "Saturated liquid conductivity";
  Units.ThermalConductivity lambda_v "Saturated vapour conductivity";
  Units.SpecificHeatCapacity cp_l "Saturated liquid heat capacity";
  Units.SpecificHeatCapacity cp_v "Saturated vapour heat capacity";
  Units.Temperature T_r1 "Refrigerant temperature, cell 1";
  Units.Temperature T_r2 "Refrigerant temperature, cell 2";
  Units.Temperature T_r3 "Refrigerant temperature, cell 3";
  Real x1(unit="1") "Vapour quality, cell 1 (unclamped)";
  Real x2(unit="1") "Vapour quality, cell 2 (unclamped)";
  Real x3(unit="1") "Vapour quality, cell 3 (unclamped)";
  Real x0(unit="1") "Vapour quality of the entering refrigerant (unclamped)";
  Units.CoefficientOfHeatTransfer a0 "Refrigerant-side coefficient at the inlet quality";
  Units.CoefficientOfHeatTransfer a1 "Refrigerant-side coefficient at the quality of cell 1";
  Units.CoefficientOfHeatTransfer a2 "Refrigerant-side coefficient at the quality of cell 2";
  Units.CoefficientOfHeatTransfer a3 "Refrigerant-side coefficient at the quality of cell 3";
  Units.CoefficientOfHeatTransfer alpha_r1 "Refrigerant-side coefficient, cell 1";
  Units.CoefficientOfHeatTransfer alpha_r2 "Refrigerant-side coefficient, cell 2";
  Units.CoefficientOfHeatTransfer alpha_r3 "Refrigerant-side coefficient, cell 3";
  Units.HeatFlowRate Q_r1 "Heat flow wall to refrigerant, cell 1";
  Units.HeatFlowRate Q_r2 "Heat flow wall to refrigerant, cell 2";
  Units.HeatFlowRate Q_r3 "Heat flow wall to refrigerant, cell 3";
  Units.HeatFlowRate Q_s1 "Sensible heat flow air to wall, cell 1";
  Units.HeatFlowRate Q_s2 "Sensible heat flow air to wall, cell 2";
  Units.HeatFlowRate Q_s3 "Sensible heat flow air to wall, cell 3";
  Units.MassFlowRate m_w1 "Condensate flow, cell 1";
  Units.MassFlowRate m_w2 "Condensate flow, cell 2";
  Units.MassFlowRate m_w3 "Condensate flow, cell 3";
  Units.HumidityRatio X_s1 "Saturation humidity ratio at the wall, cell 1";
  Units.HumidityRatio X_s2 "Saturation humidity ratio at the wall, cell 2";
  Units.HumidityRatio X_s3 "Saturation humidity ratio at the wall, cell 3";
  Units.HumidityRatio dX_onset
    "Smoothing width of the onset of condensation, below the inlet humidity (so the regularised condensate never exceeds the water the air carries)";
equation
  // saturation properties at the side pressure
  h_l = Medium.h_l(p);
  h_v = Medium.h_v(p);
  rho_l = Medium.rho_l(p);
  rho_v = Medium.rho_v(p);
  mu_l = Medium.mu_l(p);
  mu_v = Medium.mu_v(p);
  lambda_l = Medium.lambda_l(p);
  lambda_v = Medium.lambda_v(p);
  cp_l = Medium.cp_l(p);
  cp_v = Medium.cp_v(p);
  T_sat = Medium.T_sat(p);
  // cell states
  cell1.rho = Medium.rho_ph(p, cell1.h);
  cell1.drhodp = Medium.drhodp_ph(p, cell1.h);
  cell1.drhodh = Medium.drhodh_ph(p, cell1.h);
  cell2.rho = Medium.rho_ph(p, cell2.h);
  cell2.drhodp = Medium.drhodp_ph(p, cell2.h);
  cell2.drhodh = Medium.drhodh_ph(p, cell2.h);
  cell3.rho = Medium.rho_ph(p, cell3.h);
  cell3.drhodp = Medium.drhodp_ph(p, cell3.h);
  cell3.drhodh = Medium.drhodh_ph(p, cell3.h);
  T_r1 = Medium.T_ph(p, cell1.h);
  T_r2 = Medium.T_ph(p, cell2.h);
  T_r3 = Medium.T_ph(p, cell3.h);
  x1 = (cell1.h - h_l)/(h_v - h_l);
  x2 = (cell2.h - h_l)/(h_v - h_l);
  x3 = (cell3.h - h_l)/(h_v - h_l);
  // refrigerant side (eqs. 9, 10), all cells at the inlet flow
  x0 = (h_in - h_l)/(h_v - h_l);
  a0 = BaseClasses.refrigerantHTC(m_flow_in, x0, A_flow_ref, D_h_ref, mu_l, mu_v, lambda_l,
    lambda_v, cp_l, cp_v, rho_l, rho_v, C1_ref, C2_ref, n_ref, m_flow_small, dx_blend);
  a1 = BaseClasses.refrigerantHTC(m_flow_in, x1, A_flow_ref, D_h_ref, mu_l, mu_v, lambda_l,
    lambda_v, cp_l, cp_v, rho_l, rho_v, C1_ref, C2_ref, n_ref, m_flow_small, dx_blend);
  a2 = BaseClasses.refrigerantHTC(m_flow_in, x2, A_flow_ref, D_h_ref, mu_l, mu_v, lambda_l,
    lambda_v, cp_l, cp_v, rho_l, rho_v, C1_ref, C2_ref, n_ref, m_flow_small, dx_blend);
  a3 = BaseClasses.refrigerantHTC(m_flow_in, x3, A_flow_ref, D_h_ref, mu_l, mu_v, lambda_l,
    lambda_v, cp_l, cp_v, rho_l, rho_v, C1_ref, C2_ref, n_ref, m_flow_small, dx_blend);
  alpha_r1 = 0.5*(a0 + a1);
  alpha_r2 = 0.5*(a1 + a2);
  alpha_r3 = 0.5*(a2 + a3);
  Q_r1 = alpha_r1*A_ref/3*(T_w1 - T_r1);
  Q_r2 = alpha_r2*A_ref/3*(T_w2 - T_r2);
  Q_r3 = alpha_r3*A_ref/3*(T_w3 - T_r3);
  // air side (eqs. 8, 11): each cell sees a third of the air at the inlet state
  m_air = sqrt(m_flow_air*m_flow_air + m_flow_air_small*m_flow_air_small);
  cp_air = 1006.0 + 1860.0*X_air_in;
  alpha_air = BaseClasses.airHTC(m_air, T_air_in, A_min_air, D_h_air, C1_air, C2_air, n_air);
  NTU_air = alpha_air*A_air/(m_air*cp_air);
  eps_air = 1 - exp(-NTU_air);
  Q_s1 = eps_air*m_air/3*cp_air*(T_air_in - T_w1);
  Q_s2 = eps_air*m_air/3*cp_air*(T_air_in - T_w2);
  Q_s3 = eps_air*m_air/3*cp_air*(T_air_in - T_w3);
  // condensation on a wall below the dew point (Lewis analogy, Le = 1), smooth onset
  X_s1 = HEVCooling.Media.MoistAir.X_sat(p_atm, T_w1);
  X_s2 = HEVCooling.Media.MoistAir.X_sat(p_atm, T_w2);
  X_s3 = HEVCooling.Media.MoistAir.X_sat(p_atm, T_w3);
  dX_onset = dX_small*X_air_in/(X_air_in + dX_small);
  m_w1 = eps_air*m_air/3*BaseClasses.smoothMax(X_air_in - X_s1, 0.0, dX_onset);
  m_w2 = eps_air*m_air/3*BaseClasses.smoothMax(X_air_in - X_s2, 0.0, dX_onset);
  m_w3 = eps_air*m_air/3*BaseClasses.smoothMax(X_air_in - X_s3, 0.0, dX_onset);
  // walls
  C_wall/3*der(T_w1) = Q_s1 + m_w1*h_fg - Q_r1;
  C_wall/3*der(T_w2) = Q_s2 + m_w2*h_fg - Q_r2;
  C_wall/3*der(T_w3) = Q_s3 + m_w3*h_fg - Q_r3;
  // refrigerant cells in series
  cell1.dpdt = dpdt;
  cell2.dpdt = dpdt;
  cell3.dpdt = dpdt;
  cell1.m_flow_in_0 = m_flow_in;
  cell1.k_in = 0;
  cell1.h_in = h_in;
  cell2.m_flow_in_0 = cell1.m_flow_out_0;
  cell2.k_in = cell1.k_out;
  cell2.h_in = cell1.h;
  cell3.m_flow_in_0 = cell2.m_flow_out_0;
  cell3.k_in = cell2.k_out;
  cell3.h_in = cell2.h;
  cell1.Q_flow = Q_r1;
  cell2.Q_flow = Q_r2;
  cell3.Q_flow = Q_r3;
  M = cell1.M + cell2.M + cell3.M;
  m_flow_out = cell3.m_flow_out;
  m_flow_out_0 = cell3.m_flow_out_0;
  k_out = cell3.k_out;
  h_out = cell3.h;
  // outputs
  Q_sens = Q_s1 + Q_s2 + Q_s3;
  m_flow_cond = m_w1 + m_w2 + m_w3;
  Q_lat = m_flow_cond*h_fg;
  Q_flow = Q_r1 + Q_r2 + Q_r3;
  T_air_out = T_air_in - Q_sens/(m_air*cp_air);
  X_air_out = X_air_in - m_flow_cond/m_air;
  T_wall = (T_w1 + T_w2 + T_w3)/3;
  T_out = T_r3;
  SH = T_r3 - T_sat;
  SH_ctrl = (cell3.h - h_v)/cp_v;
  annotation (Documentation(info="<html>
<p>Evaporator core of Table 1 (235 &times; 293 &times; 50 mm, rated 9 kW, cross flow) on the
low-pressure side: three refrigerant cells in series along the refrigerant path, each with its
share of the wall heat capacity and of the air-side and refrigerant-side areas. In cross flow
every cell sees a third of the air stream at the inlet state; the mixed air-off state is
returned.</p>
<ul>
<li>Air side (eqs. 8, 11): <code>Q = alpha A (T_air - T_w)</code>, integrated over the air path
of each cell against its wall temperature: <code>Q_s = eps m_air/3 cp (T_in - T_w)</code>,
<code>eps = 1 - exp(-alpha A/(m_air cp))</code>; <code>alpha</code> from
<code>Nu = C1 Re^C2 Pr^(1/3)</code> with calibrated <code>C1</code>, <code>C2</code>.</li>
<li>Moisture: where the wall is below the dew point the wall condenses water at
<code>m_w = eps m_air/3 (X_in - X_sat(T_w))</code> (Lewis analogy with Le = 1, the same
effectiveness for heat and mass), with a smooth onset of width <code>dX_small</code>, narrowed
to <code>dX_small X_in/(X_in + dX_small)</code> for dry air so that the regularised condensate
never exceeds the water the air carries (dry air gave a negative air-off humidity); latent
heat <code>m_w h_fg</code>. Sensible and latent capacity are returned separately.</li>
<li>Refrigerant side (eqs. 9, 10): <code>Q = alpha A (T_w - T_r)</code>, Dittus&ndash;Boelter with
<code>n = 0.3</code> and the two-phase enhancement of
<a href=\"modelica://HEVCooling.Refrigeration.BaseClasses.refrigerantHTC\">refrigerantHTC</a>,
evaluated at the inlet flow for all cells. A cell's coefficient is the mean of the coefficients
at the quality of its inflow and of its own (outflow) state, so that a cell that holds the end of
evaporation (partly two-phase, partly superheated) is not treated as all vapour.</li>
<li>Offsets: the air side never sees less than <code>m_flow_air_small</code> (blower off), the
refrigerant correlation never less than <code>m_flow_small</code>.</li>
</ul>
<p>Assumptions: uniform air distribution, no fin-efficiency change when wet, condensate leaves
at once (no water hold-up), no frost (the controller keeps the evaporator above 5 &deg;C).</p>
</html>"));
end Evaporator;
