within HEVCooling.Refrigeration.Components;
model CondenserSubcooler "Air-cooled integrated condenser-subcooler with receiver (Table 1: 570 x 593 x 16 mm, 19 kW)"
  import HEVCooling.Units;
  replaceable package Medium = HEVCooling.Media.PartialRefrigerant "Refrigerant";
  extends HEVCooling.Refrigeration.Interfaces.PartialSideVolume;

  // ---- geometry (docs/refrigeration.md, refrigeration.toml [geometry.condenser]); nominal defaults: the circuit
  // (RefrigerationFMU) sets every one, and the build gives it the values of refrigeration.toml
  parameter Units.Area A_air = 7.99423 "Air-side heat transfer area (fins and tubes), whole core";
  parameter Units.Area A_min_air = 0.248775 "Minimum free-flow area of the air passages";
  parameter Units.Length D_h_air = 0.00199164 "Hydraulic diameter of the air passages";
  parameter Units.Area A_ref = 1.93709 "Refrigerant-side heat transfer area, whole core";
  parameter Units.Area A_flow_cond = 0.0002632
    "Refrigerant flow cross-section of one pass, condensing section";
  parameter Units.Area A_flow_sub = 0.0001008 "Refrigerant flow cross-section of one pass, subcooler";
  parameter Units.Length D_h_ref = 0.00116667 "Hydraulic diameter of the refrigerant ports";
  parameter Units.Volume V_cond = 0.000718571
    "Refrigerant volume of the condensing section (tubes, tanks, discharge line)";
  parameter Units.Volume V_sub = 0.000163412 "Refrigerant volume of the subcooler section";
  parameter Units.Volume V_rec = 0.00025 "Internal volume of the receiver";
  parameter Units.HeatCapacity C_wall = 2453.16 "Heat capacity of the core (aluminium)";
  parameter Units.Fraction f_sub = 0.20339
    "Share of the core (air-side and refrigerant-side area, air flow, wall) in the subcooler";
  // ---- correlations --------------------------------------------------------------------------
  parameter Real C1_air(unit="1") = 0.36625 "Air side, Nu = C1 Re^C2 Pr^n (eq. 11): C1 (calibrated)";
  parameter Real C2_air(unit="1") = 0.51 "Air side, eq. 11: Reynolds exponent C2 (calibrated)";
  parameter Real n_air(unit="1") = 0.333333333333333 "Air side, eq. 11: Prandtl exponent";
  parameter Real C1_ref(unit="1") = 0.023 "Refrigerant side, eq. 10: Dittus-Boelter coefficient";
  parameter Real C2_ref(unit="1") = 0.8 "Refrigerant side, eq. 10: Reynolds exponent";
  parameter Real n_ref(unit="1") = 0.4 "Refrigerant side, eq. 10: Prandtl exponent (heat rejection)";
  parameter Real dx_blend(unit="1") = 0.1 "Width of the phase blends of the refrigerant-side coefficient";
  parameter Units.Fraction alpha_dip = 0.05
    "Receiver: liquid volume fraction below which the outlet draws vapour";
  // ---- offsets ---------------------------------------------------------------------------------
  parameter Units.MassFlowRate m_flow_small = 1e-3
    "Refrigerant flow regularisation in the correlations (offset flow)";
  parameter Units.MassFlowRate m_flow_air_small = 0.01
    "Offset air flow: the air side never sees less (the paper's small offsets)";
  // ---- initial values ----------------------------------------------------------------------------
  parameter Units.SpecificEnthalpy h1_start = 3.0e5 "Initial specific enthalpy, cell 1";
  parameter Units.SpecificEnthalpy h2_start = 3.0e5 "Initial specific enthalpy, cell 2";
  parameter Units.SpecificEnthalpy hR_start = 3.0e5 "Initial specific enthalpy, receiver";
  parameter Units.SpecificEnthalpy h3_start = 3.0e5 "Initial specific enthalpy, subcooler";
  parameter Units.Temperature T_wall_start = 298.15 "Initial wall temperature (all cells)";

  // ---- inputs ----------------------------------------------------------------------------------------
  input Units.MassFlowRate m_flow_in "Refrigerant mass flow rate entering (from the compressor)";
  input Units.SpecificEnthalpy h_in "Specific enthalpy of the entering refrigerant";
  input Units.MassFlowRate m_flow_air "Air mass flow rate through the core";
  input Units.Temperature T_air_in "Air inlet temperature";
  // ---- outputs ---------------------------------------------------------------------------------------
  output Units.MassFlowRate m_flow_out "Refrigerant mass flow rate leaving (mass balance)";
  output Units.MassFlowRate m_flow_out_0 "Leaving mass flow rate, part independent of dp/dt";
  output Real k_out(unit="m.s2") "Sensitivity of the leaving mass flow rate to dp/dt";
  output Units.SpecificEnthalpy h_out "Specific enthalpy of the leaving refrigerant";
  output Units.Temperature T_air_out "Air-off temperature (mixed)";
  output Units.HeatFlowRate Q_flow "Heat flow rate to the air";
  output Units.HeatFlowRate Q_ref "Heat flow rate from the refrigerant";
  output Units.Temperature T_sat "Saturation temperature at the side pressure";
  output Units.Temperature T_wall "Mean wall temperature";
  output Units.TemperatureDifference SC "Subcooling at the outlet, T_sat - T (0 if two-phase)";
  output Units.Temperature T_out "Refrigerant temperature at the outlet";
  output Units.Fraction fill "Liquid volume fraction of the receiver (clamped to 0..1)";

  BaseClasses.EnthalpyCell cell1(V=V_cond/2, h_start=h1_start) "Condensing section, first half";
  BaseClasses.EnthalpyCell cell2(V=V_cond/2, h_start=h2_start) "Condensing section, second half";
  BaseClasses.ReceiverCell rec(V=V_rec, h_start=hR_start, alpha_dip=alpha_dip) "Receiver";
  BaseClasses.EnthalpyCell cell3(V=V_sub, h_start=h3_start) "Subcooler";
  Units.Temperature T_w1(start=T_wall_start, fixed=true) "Wall temperature, cell 1";
  Units.Temperature T_w2(start=T_wall_start, fixed=true) "Wall temperature, cell 2";
  Units.Temperature T_w3(start=T_wall_start, fixed=true) "Wall temperature, subcooler";
  Units.CoefficientOfHeatTransfer alpha_air "Air-side heat transfer coefficient";
  Real NTU_air(unit="1") "Air-side number of transfer units";
  Real eps_air(unit="1") "Air-side effectiveness against the wall";
  Units.MassFlowRate m_air "Effective air mass flow rate (with offset)";
protected
  constant Units.SpecificHeatCapacity cp_air = 1006.0 "Specific heat capacity of (dry) air";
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
  Units.Temperature T_r3 "Refrigerant temperature, subcooler";
  Real x0(unit="1") "Vapour quality of the entering refrigerant (unclamped)";
  Real x1(unit="1") "Vapour quality, cell 1 (unclamped)";
  Real x2(unit="1") "Vapour quality, cell 2 (unclamped)";
  Real xR(unit="1") "Vapour quality leaving the receiver (unclamped)";
  Real x3(unit="1") "Vapour quality, subcooler (unclamped)";
  Units.CoefficientOfHeatTransfer a0 "Refrigerant-side coefficient at the inlet quality";
  Units.CoefficientOfHeatTransfer a1 "Refrigerant-side coefficient at the quality of cell 1";
  Units.CoefficientOfHeatTransfer a2 "Refrigerant-side coefficient at the quality of cell 2";
  Units.CoefficientOfHeatTransfer aR "Refrigerant-side coefficient (subcooler) at the receiver outflow";
  Units.CoefficientOfHeatTransfer a3 "Refrigerant-side coefficient at the quality of the subcooler";
  Units.HeatFlowRate Q_r1 "Heat flow refrigerant to wall, cell 1";
  Units.HeatFlowRate Q_r2 "Heat flow refrigerant to wall, cell 2";
  Units.HeatFlowRate Q_r3 "Heat flow refrigerant to wall, subcooler";
  Units.HeatFlowRate Q_a1 "Heat flow wall to air, cell 1";
  Units.HeatFlowRate Q_a2 "Heat flow wall to air, cell 2";
  Units.HeatFlowRate Q_a3 "Heat flow wall to air, subcooler";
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
  rec.rho = Medium.rho_ph(p, rec.h);
  rec.drhodp = Medium.drhodp_ph(p, rec.h);
  rec.drhodh = Medium.drhodh_ph(p, rec.h);
  cell3.rho = Medium.rho_ph(p, cell3.h);
  cell3.drhodp = Medium.drhodp_ph(p, cell3.h);
  cell3.drhodh = Medium.drhodh_ph(p, cell3.h);
  T_r1 = Medium.T_ph(p, cell1.h);
  T_r2 = Medium.T_ph(p, cell2.h);
  T_r3 = Medium.T_ph(p, cell3.h);
  x0 = (h_in - h_l)/(h_v - h_l);
  x1 = (cell1.h - h_l)/(h_v - h_l);
  x2 = (cell2.h - h_l)/(h_v - h_l);
  xR = (rec.h_out - h_l)/(h_v - h_l);
  x3 = (cell3.h - h_l)/(h_v - h_l);
  // refrigerant side (eqs. 9, 10): mean of the coefficients at the inflow and the cell quality
  a0 = BaseClasses.refrigerantHTC(m_flow_in, x0, A_flow_cond, D_h_ref, mu_l, mu_v, lambda_l,
    lambda_v, cp_l, cp_v, rho_l, rho_v, C1_ref, C2_ref, n_ref, m_flow_small, dx_blend);
  a1 = BaseClasses.refrigerantHTC(m_flow_in, x1, A_flow_cond, D_h_ref, mu_l, mu_v, lambda_l,
    lambda_v, cp_l, cp_v, rho_l, rho_v, C1_ref, C2_ref, n_ref, m_flow_small, dx_blend);
  a2 = BaseClasses.refrigerantHTC(m_flow_in, x2, A_flow_cond, D_h_ref, mu_l, mu_v, lambda_l,
    lambda_v, cp_l, cp_v, rho_l, rho_v, C1_ref, C2_ref, n_ref, m_flow_small, dx_blend);
  aR = BaseClasses.refrigerantHTC(m_flow_in, xR, A_flow_sub, D_h_ref, mu_l, mu_v, lambda_l,
    lambda_v, cp_l, cp_v, rho_l, rho_v, C1_ref, C2_ref, n_ref, m_flow_small, dx_blend);
  a3 = BaseClasses.refrigerantHTC(m_flow_in, x3, A_flow_sub, D_h_ref, mu_l, mu_v, lambda_l,
    lambda_v, cp_l, cp_v, rho_l, rho_v, C1_ref, C2_ref, n_ref, m_flow_small, dx_blend);
  Q_r1 = 0.5*(a0 + a1)*A_ref*(1 - f_sub)/2*(T_r1 - T_w1);
  Q_r2 = 0.5*(a1 + a2)*A_ref*(1 - f_sub)/2*(T_r2 - T_w2);
  Q_r3 = 0.5*(aR + a3)*A_ref*f_sub*(T_r3 - T_w3);
  // air side (eqs. 8, 11): each section sees its share of the air at the inlet state
  m_air = sqrt(m_flow_air*m_flow_air + m_flow_air_small*m_flow_air_small);
  alpha_air = BaseClasses.airHTC(m_air, T_air_in, A_min_air, D_h_air, C1_air, C2_air, n_air);
  NTU_air = alpha_air*A_air/(m_air*cp_air);
  eps_air = 1 - exp(-NTU_air);
  Q_a1 = eps_air*m_air*(1 - f_sub)/2*cp_air*(T_w1 - T_air_in);
  Q_a2 = eps_air*m_air*(1 - f_sub)/2*cp_air*(T_w2 - T_air_in);
  Q_a3 = eps_air*m_air*f_sub*cp_air*(T_w3 - T_air_in);
  // walls
  C_wall*(1 - f_sub)/2*der(T_w1) = Q_r1 - Q_a1;
  C_wall*(1 - f_sub)/2*der(T_w2) = Q_r2 - Q_a2;
  C_wall*f_sub*der(T_w3) = Q_r3 - Q_a3;
  // refrigerant path: cell 1, cell 2, receiver, subcooler
  cell1.dpdt = dpdt;
  cell2.dpdt = dpdt;
  rec.dpdt = dpdt;
  cell3.dpdt = dpdt;
  cell1.m_flow_in_0 = m_flow_in;
  cell1.k_in = 0;
  cell1.h_in = h_in;
  cell2.m_flow_in_0 = cell1.m_flow_out_0;
  cell2.k_in = cell1.k_out;
  cell2.h_in = cell1.h;
  rec.m_flow_in_0 = cell2.m_flow_out_0;
  rec.k_in = cell2.k_out;
  rec.h_in = cell2.h;
  rec.h_l = h_l;
  rec.h_v = h_v;
  rec.rho_l = rho_l;
  rec.rho_v = rho_v;
  cell3.m_flow_in_0 = rec.m_flow_out_0;
  cell3.k_in = rec.k_out;
  cell3.h_in = rec.h_out;
  cell1.Q_flow = -Q_r1;
  cell2.Q_flow = -Q_r2;
  cell3.Q_flow = -Q_r3;
  M = cell1.M + cell2.M + rec.M + cell3.M;
  m_flow_out = cell3.m_flow_out;
  m_flow_out_0 = cell3.m_flow_out_0;
  k_out = cell3.k_out;
  h_out = cell3.h;
  // outputs
  Q_flow = Q_a1 + Q_a2 + Q_a3;
  Q_ref = Q_r1 + Q_r2 + Q_r3;
  T_air_out = T_air_in + Q_flow/(m_air*cp_air);
  T_wall = (1 - f_sub)/2*(T_w1 + T_w2) + f_sub*T_w3;
  T_out = T_r3;
  SC = T_sat - T_r3;
  fill = min(max(rec.alpha_liq, 0.0), 1.0);
  annotation (Documentation(info="<html>
<p>Integrated condenser&ndash;subcooler of Table 1 (570 &times; 593 &times; 16 mm, rated 19 kW,
parallel-flow type: flat multiport tubes between two headers, louvred fins, air across the tubes)
on the high-pressure side. Refrigerant path: two cells of the condensing section (desuperheating
and condensing), the receiver (modulator, <a href=\"modelica://HEVCooling.Refrigeration.BaseClasses.ReceiverCell\">
ReceiverCell</a>), and the subcooler section (share <code>f_sub</code> of the core). The
compressor discharge line volume is lumped into the condensing section.</p>
<ul>
<li>Air side (eqs. 8, 11): every section sees its share of the air stream at the inlet
temperature, <code>Q = eps m_air,i cp (T_w - T_in)</code> with
<code>eps = 1 - exp(-alpha A/(m_air cp))</code> and <code>Nu = C1 Re^C2 Pr^(1/3)</code>
(calibrated <code>C1</code>, <code>C2</code>). The air flow comes from
<a href=\"modelica://HEVCooling.Refrigeration.Components.CondenserAirFlow\">CondenserAirFlow</a>.</li>
<li>Refrigerant side (eqs. 9, 10): Dittus&ndash;Boelter with <code>n = 0.4</code> and the two-phase
enhancement of <a href=\"modelica://HEVCooling.Refrigeration.BaseClasses.refrigerantHTC\">
refrigerantHTC</a> at the inlet flow; a cell's coefficient is the mean of those at its inflow and
its own quality.</li>
<li>Walls: aluminium core, heat capacity shared by area; the receiver is adiabatic.</li>
</ul>
<p>Outputs: heat to the air (condenser heat), mixed air-off temperature, subcooling and
receiver liquid fraction.</p>
</html>"));
end CondenserSubcooler;
