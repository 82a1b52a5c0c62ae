within HEVCooling.Refrigeration.Components;
model InternalHeatExchanger "Internal heat exchanger (IHX) between liquid line and suction line, with their volumes"
  import HEVCooling.Units;
  replaceable package Medium = HEVCooling.Media.PartialRefrigerant "Refrigerant";

  // ---- geometry (docs/refrigeration.md, refrigeration.toml [geometry.ihx]); nominal defaults: the circuit
  // (RefrigerationFMU) sets every one, and the build gives it the values of refrigeration.toml
  parameter Units.Area A_hot = 0.072 "Heat transfer area, high-pressure (liquid) side";
  parameter Units.Area A_flow_hot = 6e-05 "Flow cross-section, high-pressure side";
  parameter Units.Length D_h_hot = 0.002 "Hydraulic diameter, high-pressure side";
  parameter Units.Area A_cold = 0.1 "Heat transfer area, low-pressure (suction) side";
  parameter Units.Area A_flow_cold = 0.00025 "Flow cross-section, low-pressure side";
  parameter Units.Length D_h_cold = 0.006 "Hydraulic diameter, low-pressure side";
  parameter Units.Volume V_hot = 0.000136531
    "Refrigerant volume of the high-pressure side (IHX passages and liquid line)";
  parameter Units.Volume V_cold = 0.000551593
    "Refrigerant volume of the low-pressure side (IHX passages and suction line)";
  parameter Real k(unit="1") = 0.9 "Correction factor of the pipe correlation (eq. 12, paper: 0.90)";
  parameter Units.MassFlowRate m_flow_small = 1e-6
    "Flow regularisation in the correlations and capacity rates (far below the offset flows, so that
    the heat rate never exceeds what the actual flows can carry)";
  parameter Units.ThermalConductance G_rest = 0.1
    "Conductance between the suction gas at rest and the line's surroundings";
  parameter Units.MassFlowRate m_flow_rest = 2e-4
    "Compressor flow below which the suction line is at rest (weight 1/(1 + (m/m_flow_rest)^2))";
  // ---- initial values ----------------------------------------------------------------------------
  parameter Units.SpecificEnthalpy h_hot_start = 2.6e5 "Initial specific enthalpy, high-pressure side";
  parameter Units.SpecificEnthalpy h_cold_start = 4.1e5 "Initial specific enthalpy, low-pressure side";

  // ---- inputs ----------------------------------------------------------------------------------------
  parameter Units.AbsolutePressure p_hot_start = 15.0e5 "Start value of the high-side pressure";
  parameter Units.AbsolutePressure p_cold_start = 3.0e5 "Start value of the low-side pressure";
  input Units.AbsolutePressure p_hot(start=p_hot_start) "Pressure of the high-pressure side";
  input Real dpdt_hot(unit="Pa/s", nominal=1.0e4) "Time derivative of the high-side pressure";
  input Units.AbsolutePressure p_cold(start=p_cold_start) "Pressure of the low-pressure side";
  input Real dpdt_cold(unit="Pa/s", nominal=1.0e4) "Time derivative of the low-side pressure";
  input Units.MassFlowRate m_flow_hot_in_0 "Liquid entering from the subcooler, part independent of dp/dt";
  input Real k_hot_in(unit="m.s2") "Sensitivity of the entering liquid flow to dp/dt of the high side";
  input Units.SpecificEnthalpy h_hot_in "Specific enthalpy of the entering liquid";
  input Units.MassFlowRate m_flow_a_0 "Suction-side inflow from the evaporator, part independent of dp/dt";
  input Real k_a(unit="m.s2") "Sensitivity of the evaporator outflow to dp/dt of the low side";
  input Units.SpecificEnthalpy h_a "Specific enthalpy of the evaporator outflow";
  input Units.MassFlowRate m_flow_b_0 "Suction-side inflow from the chiller, part independent of dp/dt";
  input Real k_b(unit="m.s2") "Sensitivity of the chiller outflow to dp/dt of the low side";
  input Units.SpecificEnthalpy h_b "Specific enthalpy of the chiller outflow";
  input Units.MassFlowRate m_flow_hot "Design flow of the high-pressure side (sum of the valve flows)";
  input Units.MassFlowRate m_flow_cold "Design flow of the low-pressure side (compressor flow)";
  input Units.MassFlowRate m_flow_a_design "Design flow of branch a (valve 1) for the inlet mixture";
  input Units.MassFlowRate m_flow_b_design "Design flow of branch b (valve 2) for the inlet mixture";
  input Units.Temperature T_amb "Temperature of the suction line's surroundings";
  // ---- outputs ---------------------------------------------------------------------------------------
  output Units.HeatFlowRate Q_flow "Heat flow rate from the liquid to the suction gas";
  output Units.HeatFlowRate Q_rest "Heat flow rate from the surroundings into the suction gas at rest";
  output Units.Mass M_hot "Refrigerant mass, high-pressure side";
  output Units.Mass M_cold "Refrigerant mass, low-pressure side";
  output Units.MassFlowRate m_flow_hot_out "Liquid leaving to the valves (mass balance)";
  output Units.MassFlowRate m_flow_hot_out_0 "Liquid leaving, part independent of dp/dt";
  output Real k_hot_out(unit="m.s2") "Sensitivity of the leaving liquid flow to dp/dt";
  output Units.SpecificEnthalpy h_hot_out "Specific enthalpy of the liquid leaving to the valves";
  output Units.Density rho_hot_out "Density of the liquid leaving to the valves";
  output Units.MassFlowRate m_flow_cold_out "Suction gas leaving to the compressor (mass balance)";
  output Units.MassFlowRate m_flow_cold_out_0 "Suction gas leaving, part independent of dp/dt";
  output Real k_cold_out(unit="m.s2") "Sensitivity of the leaving suction gas flow to dp/dt";
  output Units.SpecificEnthalpy h_cold_out "Specific enthalpy of the suction gas leaving";
  output Units.Density rho_cold_out "Density of the suction gas leaving";
  output Units.Temperature T_hot_out "Liquid temperature at the valves";
  output Units.Temperature T_cold_out "Suction gas temperature at the compressor";
  output Real eps(unit="1") "Effectiveness";

  BaseClasses.EnthalpyCell hot(V=V_hot, h_start=h_hot_start) "High-pressure side volume";
  BaseClasses.MixingCell cold(V=V_cold, h_start=h_cold_start) "Low-pressure side volume";
  Real NTU(unit="1") "Number of transfer units";
  Units.ThermalConductance UA "Overall conductance";
protected
  Units.SpecificEnthalpy h_cold_in "Suction-side inlet enthalpy for the heat rate (design flows)";
  Units.Temperature T_hot_in "Liquid inlet temperature";
  Units.Temperature T_cold_in "Suction gas inlet temperature";
  Units.SpecificHeatCapacity cp_hot "Heat capacity of the liquid (saturated)";
  Units.SpecificHeatCapacity cp_cold "Heat capacity of the gas (saturated)";
  Real mu_hot(unit="Pa.s") "Viscosity of the liquid (saturated)";
  Real mu_cold(unit="Pa.s") "Viscosity of the gas (saturated)";
  Units.ThermalConductivity lambda_hot "Conductivity of the liquid (saturated)";
  Units.ThermalConductivity lambda_cold "Conductivity of the gas (saturated)";
  Units.MassFlowRate m_hot "Regularised high-side flow";
  Units.MassFlowRate m_cold "Regularised low-side flow";
  Units.MassFlowRate m_a "Regularised design flow of branch a";
  Units.MassFlowRate m_b "Regularised design flow of branch b";
  Units.CoefficientOfHeatTransfer alpha_hot "Coefficient, high-pressure side (corrected)";
  Units.CoefficientOfHeatTransfer alpha_cold "Coefficient, low-pressure side (corrected)";
  Units.ThermalConductance C_hot "Capacity rate of the liquid";
  Units.ThermalConductance C_cold "Capacity rate of the gas";
  Units.ThermalConductance C_min "Smaller capacity rate";
  Units.ThermalConductance C_max "Larger capacity rate";
equation
  // properties
  hot.rho = Medium.rho_ph(p_hot, hot.h);
  hot.drhodp = Medium.drhodp_ph(p_hot, hot.h);
  hot.drhodh = Medium.drhodh_ph(p_hot, hot.h);
  cold.rho = Medium.rho_ph(p_cold, cold.h);
  cold.drhodp = Medium.drhodp_ph(p_cold, cold.h);
  cold.drhodh = Medium.drhodh_ph(p_cold, cold.h);
  cp_hot = Medium.cp_l(p_hot);
  mu_hot = Medium.mu_l(p_hot);
  lambda_hot = Medium.lambda_l(p_hot);
  cp_cold = Medium.cp_v(p_cold);
  mu_cold = Medium.mu_v(p_cold);
  lambda_cold = Medium.lambda_v(p_cold);
  // heat rate: counterflow effectiveness from the inlet states (design flows)
  m_hot = sqrt(m_flow_hot*m_flow_hot + m_flow_small*m_flow_small);
  m_cold = sqrt(m_flow_cold*m_flow_cold + m_flow_small*m_flow_small);
  m_a = BaseClasses.smoothMax(m_flow_a_design, 0.0, m_flow_small);
  m_b = BaseClasses.smoothMax(m_flow_b_design, 0.0, m_flow_small);
  h_cold_in = (m_a*h_a + m_b*h_b)/(m_a + m_b);
  T_hot_in = Medium.T_ph(p_hot, h_hot_in);
  T_cold_in = Medium.T_ph(p_cold, h_cold_in);
  alpha_hot = k*BaseClasses.pipeNusselt(m_hot*D_h_hot/(A_flow_hot*mu_hot), cp_hot*mu_hot/lambda_hot)
    *lambda_hot/D_h_hot;
  alpha_cold = k*BaseClasses.pipeNusselt(m_cold*D_h_cold/(A_flow_cold*mu_cold),
    cp_cold*mu_cold/lambda_cold)*lambda_cold/D_h_cold;
  UA = 1/(1/(alpha_hot*A_hot) + 1/(alpha_cold*A_cold));
  C_hot = m_hot*cp_hot;
  C_cold = m_cold*cp_cold;
  C_min = min(C_hot, C_cold);
  C_max = max(C_hot, C_cold);
  NTU = UA/C_min;
  eps = BaseClasses.counterflowEffectiveness(NTU, C_min/C_max);
  Q_flow = eps*C_min*(T_hot_in - T_cold_in);
  // the suction gas at rest relaxes to the line's surroundings (adiabatic line in operation)
  Q_rest = G_rest*(T_amb - T_cold_out)/(1 + (m_flow_cold/m_flow_rest)^2);
  // volumes
  hot.dpdt = dpdt_hot;
  hot.m_flow_in_0 = m_flow_hot_in_0;
  hot.k_in = k_hot_in;
  hot.h_in = h_hot_in;
  hot.Q_flow = -Q_flow;
  cold.dpdt = dpdt_cold;
  cold.m_flow_a_0 = m_flow_a_0;
  cold.k_a = k_a;
  cold.h_a = h_a;
  cold.m_flow_b_0 = m_flow_b_0;
  cold.k_b = k_b;
  cold.h_b = h_b;
  cold.Q_flow = Q_flow + Q_rest;
  M_hot = hot.M;
  M_cold = cold.M;
  m_flow_hot_out = hot.m_flow_out;
  m_flow_hot_out_0 = hot.m_flow_out_0;
  k_hot_out = hot.k_out;
  h_hot_out = hot.h;
  rho_hot_out = hot.rho;
  m_flow_cold_out = cold.m_flow_out;
  m_flow_cold_out_0 = cold.m_flow_out_0;
  k_cold_out = cold.k_out;
  h_cold_out = cold.h;
  rho_cold_out = cold.rho;
  T_hot_out = Medium.T_ph(p_hot, hot.h);
  T_cold_out = Medium.T_ph(p_cold, cold.h);
  annotation (Documentation(info="<html>
<p>Coaxial internal heat exchanger between the liquid line (high pressure, after the
subcooler) and the suction line (low pressure, after the evaporator and chiller outlets have
mixed), together with the volumes of both lines: one enthalpy cell per side.</p>
<ul>
<li>Heat rate: counterflow <code>Q = eps C_min (T_hot,in - T_cold,in)</code> from the inlet
states, with <code>UA = 1/(1/(alpha_h A_h) + 1/(alpha_c A_c))</code> and, on both sides, the
single-phase pipe correlation of Gnielinski (VDI Heat Atlas G1, the paper's reference 55)
times the paper's correction factor <code>k = 0.90</code> (eq. 12). Capacity rates and
Reynolds numbers use the design flows (valve flows on the liquid side, compressor flow on the
suction side), the suction inlet state the valve-flow-weighted mixture of the evaporator and
chiller outlets. The wall is not a state (thin tube, small mass).</li>
<li>Suction line at rest: <code>Q_rest = G_rest (T_amb - T_cold,out)/(1 + (m/m_rest)^2)</code>
with the compressor flow <code>m</code>. In operation the lines are adiabatic, as in the paper
(their heat exchange with the surroundings, a few tenths of a W/K, is small against the
enthalpy flow, and the calibration rests on that): the weight is below 2e-3 above 5 g/s. With the compressor
stopped the gas stands still (the compressor's offset flow, 1e-6 to 2e-5 kg/s, leaves the weight
at 1), and this exchange is what sets its temperature: the 1.5 g of vapour in the line at
-40 C hold 1.2 J/K. Without it the gas had no tie to anything at rest, and the small transient
energy errors of the cell formulation (see
<a href=\"modelica://HEVCooling.Refrigeration.BaseClasses.EnthalpyCell\">EnthalpyCell</a>: the
coupling limiter and the smooth upwind weights, while liquid flashed by a falling low-side
pressure moves through the line) heated it without bound, from 233 to 1077 K in 900 s of a
-40 C soak, and CVODE failed.</li>
<li>Volumes: the heat leaves the liquid cell and enters the suction cell, whose outflow is the
compressor inlet state. Liquid properties for the liquid side, vapour properties for the
suction side (saturated, at the side pressure).</li>
</ul>
</html>"));
end InternalHeatExchanger;
