within HEVCooling.Refrigeration.Components;
model Chiller "Refrigerant-coolant plate heat exchanger of the battery loop (Table 1: 87 x 43 x 62 mm, 3 kW)"
  import HEVCooling.Units;
  replaceable package Medium = HEVCooling.Media.PartialRefrigerant "Refrigerant";
  extends HEVCooling.Refrigeration.Interfaces.PartialSideVolume;

  // ---- geometry (docs/refrigeration.md, refrigeration.toml [geometry.chiller]); nominal defaults: the circuit
  // (RefrigerationFMU) sets every one, and the build gives it the values of refrigeration.toml
  parameter Units.Area A = 0.195307 "Heat transfer area of the plates (each side)";
  parameter Units.Area A_flow_ref = 0.000946 "Refrigerant flow cross-section (all channels)";
  parameter Units.Length D_h_ref = 0.0034188 "Hydraulic diameter of the refrigerant channels";
  parameter Units.Area A_flow_clnt = 0.000946 "Coolant flow cross-section (all channels)";
  parameter Units.Length D_h_clnt = 0.0034188 "Hydraulic diameter of the coolant channels";
  parameter Units.Volume V = 9.2302e-05 "Refrigerant volume (channels and ports)";
  parameter Units.Volume V_inlet = 1.0e-5 "Extra volume at the inlet (valve body, inlet pipe)";
  parameter Units.HeatCapacity C_wall = 405.0 "Heat capacity of the plate pack (brazed aluminium)";
  // ---- correlations --------------------------------------------------------------------------
  parameter Real k_ref(unit="1") = 1.0
    "Refrigerant side: correction factor of the Yan-Lin flow-boiling coefficient (eq. 12, calibrated)";
  parameter Real n_ref(unit="1") = 0.3
    "Refrigerant side: Prandtl exponent of the single-phase Dittus-Boelter coefficient (heat absorption)";
  parameter Units.TemperatureDifference dT_small = 0.1
    "Regularisation of the wall superheat in the boiling coefficient";
  parameter Real C1_clnt(unit="1") = 0.25 "Coolant side, Nu = C1 Re^C2 Pr^n: C1 (chevron plates)";
  parameter Real C2_clnt(unit="1") = 0.7 "Coolant side: Reynolds exponent (chevron plates)";
  parameter Real n_clnt(unit="1") = 0.4 "Coolant side: Prandtl exponent";
  parameter Real dx_blend(unit="1") = 0.1 "Width of the phase blends of the refrigerant-side coefficient";
  // ---- coolant properties ----------------------------------------------------------------------
  parameter Units.SpecificHeatCapacity cp_clnt_ref = 3650.0 "Coolant specific heat capacity at T_ref";
  parameter Real dcp_dT_clnt(unit="J/(kg.K2)") = 4.02 "Slope of the coolant specific heat capacity";
  parameter Units.Temperature T_ref = 298.15 "Reference temperature of the coolant heat capacity";
  parameter Real A_mu_clnt(unit="1") = -14.4944 "Coolant viscosity mu = exp(A + B/T) Pa.s: A";
  parameter Real B_mu_clnt(unit="K") = 2611.34 "Coolant viscosity mu = exp(A + B/T) Pa.s: B";
  parameter Units.ThermalConductivity lambda_clnt = 0.398 "Coolant thermal conductivity";
  // ---- offsets ---------------------------------------------------------------------------------
  parameter Units.MassFlowRate m_flow_small = 1e-3
    "Refrigerant flow regularisation in the correlations (offset flow)";
  parameter Units.MassFlowRate m_flow_clnt_small = 1e-4
    "Offset coolant flow: the coolant side never sees less (pump off)";
  // ---- initial values ----------------------------------------------------------------------------
  parameter Units.SpecificEnthalpy h1_start = 2.6e5 "Initial specific enthalpy, cell 1";
  parameter Units.SpecificEnthalpy h2_start = 2.6e5 "Initial specific enthalpy, cell 2";
  parameter Units.SpecificEnthalpy h3_start = 2.6e5 "Initial specific enthalpy, cell 3";
  parameter Units.Temperature T_wall_start = 298.15 "Initial wall temperature (all cells)";

  // ---- inputs ----------------------------------------------------------------------------------------
  input Units.MassFlowRate m_flow_in "Refrigerant mass flow rate entering (from the valve)";
  input Units.SpecificEnthalpy h_in "Specific enthalpy of the entering refrigerant";
  input Units.MassFlowRate m_flow_clnt "Coolant mass flow rate";
  input Units.Temperature T_clnt_in "Coolant inlet temperature";
  // ---- outputs ---------------------------------------------------------------------------------------
  output Units.MassFlowRate m_flow_out "Refrigerant mass flow rate leaving (mass balance)";
  output Units.MassFlowRate m_flow_out_0 "Leaving mass flow rate, part independent of dp/dt";
  output Real k_out(unit="m.s2") "Sensitivity of the leaving mass flow rate to dp/dt";
  output Units.SpecificEnthalpy h_out "Specific enthalpy of the leaving refrigerant";
  output Units.Temperature T_clnt_out "Coolant outlet temperature";
  output Units.HeatFlowRate Q_clnt "Heat flow rate taken from the coolant";
  output Units.HeatFlowRate Q_flow "Heat flow rate into the refrigerant";
  output Units.Temperature T_sat "Saturation temperature at the side pressure";
  output Units.Temperature T_wall "Mean wall temperature";
  output Units.TemperatureDifference SH "Superheat at the outlet, T - T_sat (0 if wet)";
  output Units.TemperatureDifference SH_ctrl
    "Enthalpy superheat at the outlet, (h - h_v)/cp_v: the superheat, negative if wet";
  output Units.Temperature T_out "Refrigerant temperature at the outlet";

  BaseClasses.EnthalpyCell cell1(V=V/3 + V_inlet, h_start=h1_start) "Cell 1 (refrigerant inlet)";
  BaseClasses.EnthalpyCell cell2(V=V/3, h_start=h2_start) "Cell 2";
  BaseClasses.EnthalpyCell cell3(V=V/3, h_start=h3_start) "Cell 3 (refrigerant outlet)";
  Units.Temperature T_w1(start=T_wall_start, fixed=true) "Wall temperature, cell 1";
  Units.Temperature T_w2(start=T_wall_start, fixed=true) "Wall temperature, cell 2";
  Units.Temperature T_w3(start=T_wall_start, fixed=true) "Wall temperature, cell 3";
  Units.CoefficientOfHeatTransfer alpha_clnt "Coolant-side heat transfer coefficient";
  Real eps_clnt(unit="1") "Coolant-side effectiveness of one cell against its wall";
  Units.MassFlowRate m_clnt "Effective coolant mass flow rate (with offset)";
  Units.SpecificHeatCapacity cp_clnt "Coolant specific heat capacity at the inlet temperature";
protected
  Real mu_clnt(unit="Pa.s") "Coolant viscosity at the inlet temperature";
  Real Re_clnt(unit="1") "Coolant Reynolds number";
  Real Pr_clnt(unit="1") "Coolant Prandtl number";
  Units.Temperature T_c3 "Coolant temperature after cell 3 (coolant enters at the refrigerant outlet)";
  Units.Temperature T_c2 "Coolant temperature after cell 2";
  Units.Temperature T_c1 "Coolant temperature after cell 1 (coolant outlet)";
  Units.HeatFlowRate Q_c1 "Heat flow coolant to wall, cell 1";
  Units.HeatFlowRate Q_c2 "Heat flow coolant to wall, cell 2";
  Units.HeatFlowRate Q_c3 "Heat flow coolant to wall, cell 3";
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
  Units.SpecificEnthalpy h_lv "Enthalpy of vaporisation";
  Units.CoefficientOfHeatTransfer a10 "Refrigerant-side coefficient of cell 1 at its inlet quality";
  Units.CoefficientOfHeatTransfer a11 "Refrigerant-side coefficient of cell 1 at its own quality";
  Units.CoefficientOfHeatTransfer a21 "Refrigerant-side coefficient of cell 2 at its inlet quality";
  Units.CoefficientOfHeatTransfer a22 "Refrigerant-side coefficient of cell 2 at its own quality";
  Units.CoefficientOfHeatTransfer a32 "Refrigerant-side coefficient of cell 3 at its inlet quality";
  Units.CoefficientOfHeatTransfer a33 "Refrigerant-side coefficient of cell 3 at its own quality";
  Units.CoefficientOfHeatTransfer alpha_r1 "Refrigerant-side coefficient, cell 1";
  Units.CoefficientOfHeatTransfer alpha_r2 "Refrigerant-side coefficient, cell 2";
  Units.CoefficientOfHeatTransfer alpha_r3 "Refrigerant-side coefficient, cell 3";
  Units.HeatFlowRate Q_r1 "Heat flow wall to refrigerant, cell 1";
  Units.HeatFlowRate Q_r2 "Heat flow wall to refrigerant, cell 2";
  Units.HeatFlowRate Q_r3 "Heat flow wall to refrigerant, cell 3";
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
  // refrigerant side (eq. 9): flow boiling (Yan and Lin), each cell at its wall superheat, the mean
  // of the coefficients at its inlet and outlet qualities; all cells at the inlet flow
  x0 = (h_in - h_l)/(h_v - h_l);
  h_lv = h_v - h_l;
  a10 = BaseClasses.plateEvaporationHTC(m_flow_in, x0, T_w1 - T_r1, A_flow_ref, D_h_ref, mu_l, mu_v,
    lambda_l, lambda_v, cp_l, cp_v, rho_l, rho_v, h_lv, k_ref, n_ref, m_flow_small, dx_blend, dT_small);
  a11 = BaseClasses.plateEvaporationHTC(m_flow_in, x1, T_w1 - T_r1, A_flow_ref, D_h_ref, mu_l, mu_v,
    lambda_l, lambda_v, cp_l, cp_v, rho_l, rho_v, h_lv, k_ref, n_ref, m_flow_small, dx_blend, dT_small);
  a21 = BaseClasses.plateEvaporationHTC(m_flow_in, x1, T_w2 - T_r2, A_flow_ref, D_h_ref, mu_l, mu_v,
    lambda_l, lambda_v, cp_l, cp_v, rho_l, rho_v, h_lv, k_ref, n_ref, m_flow_small, dx_blend, dT_small);
  a22 = BaseClasses.plateEvaporationHTC(m_flow_in, x2, T_w2 - T_r2, A_flow_ref, D_h_ref, mu_l, mu_v,
    lambda_l, lambda_v, cp_l, cp_v, rho_l, rho_v, h_lv, k_ref, n_ref, m_flow_small, dx_blend, dT_small);
  a32 = BaseClasses.plateEvaporationHTC(m_flow_in, x2, T_w3 - T_r3, A_flow_ref, D_h_ref, mu_l, mu_v,
    lambda_l, lambda_v, cp_l, cp_v, rho_l, rho_v, h_lv, k_ref, n_ref, m_flow_small, dx_blend, dT_small);
  a33 = BaseClasses.plateEvaporationHTC(m_flow_in, x3, T_w3 - T_r3, A_flow_ref, D_h_ref, mu_l, mu_v,
    lambda_l, lambda_v, cp_l, cp_v, rho_l, rho_v, h_lv, k_ref, n_ref, m_flow_small, dx_blend, dT_small);
  alpha_r1 = 0.5*(a10 + a11);
  alpha_r2 = 0.5*(a21 + a22);
  alpha_r3 = 0.5*(a32 + a33);
  Q_r1 = alpha_r1*A/3*(T_w1 - T_r1);
  Q_r2 = alpha_r2*A/3*(T_w2 - T_r2);
  Q_r3 = alpha_r3*A/3*(T_w3 - T_r3);
  // coolant side: counterflow, the coolant enters at cell 3; quasi-static (its hold-up belongs to
  // the coolant loop model)
  m_clnt = sqrt(m_flow_clnt*m_flow_clnt + m_flow_clnt_small*m_flow_clnt_small);
  cp_clnt = cp_clnt_ref + dcp_dT_clnt*(T_clnt_in - T_ref);
  mu_clnt = exp(A_mu_clnt + B_mu_clnt/T_clnt_in);
  Re_clnt = m_clnt*D_h_clnt/(A_flow_clnt*mu_clnt);
  Pr_clnt = cp_clnt*mu_clnt/lambda_clnt;
  alpha_clnt = C1_clnt*Re_clnt^C2_clnt*Pr_clnt^n_clnt*lambda_clnt/D_h_clnt;
  eps_clnt = 1 - exp(-alpha_clnt*A/3/(m_clnt*cp_clnt));
  T_c3 = T_clnt_in - eps_clnt*(T_clnt_in - T_w3);
  T_c2 = T_c3 - eps_clnt*(T_c3 - T_w2);
  T_c1 = T_c2 - eps_clnt*(T_c2 - T_w1);
  Q_c3 = m_clnt*cp_clnt*(T_clnt_in - T_c3);
  Q_c2 = m_clnt*cp_clnt*(T_c3 - T_c2);
  Q_c1 = m_clnt*cp_clnt*(T_c2 - T_c1);
  // walls
  C_wall/3*der(T_w1) = Q_c1 - Q_r1;
  C_wall/3*der(T_w2) = Q_c2 - Q_r2;
  C_wall/3*der(T_w3) = Q_c3 - Q_r3;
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
  T_clnt_out = T_c1;
  Q_clnt = Q_c1 + Q_c2 + Q_c3;
  Q_flow = Q_r1 + Q_r2 + Q_r3;
  T_wall = (T_w1 + T_w2 + T_w3)/3;
  T_out = T_r3;
  SH = T_r3 - T_sat;
  SH_ctrl = (cell3.h - h_v)/cp_v;
  annotation (Documentation(info="<html>
<p>Brazed plate chiller of Table 1 (87 &times; 43 &times; 62 mm, rated 3 kW) between the
low-pressure side and the coolant of the battery loop: three refrigerant cells in series, each
with a third of the plate area and of the plate-pack heat capacity; the coolant flows counter
to the refrigerant and is quasi-static (no coolant hold-up here: the coolant volume of the
chiller belongs to the coolant-loop model, which gives the chiller inlet temperature and flow
and receives <code>T_clnt_out</code>).</p>
<ul>
<li>Refrigerant side: flow boiling in plate channels after Yan and Lin (1999), the correlation
measured for R-134a in a plate evaporator, with the paper's correction factor (eq. 12)
<code>k_ref</code> calibrated at the rating point; Dittus&ndash;Boelter for the single-phase
ends (<a href=\"modelica://HEVCooling.Refrigeration.BaseClasses.plateEvaporationHTC\">
plateEvaporationHTC</a>). The paper uses the smooth-tube Dittus&ndash;Boelter correlation here;
in plate channels at the chiller's low mass flux, boiling is several times stronger than that
convective value.</li>
<li>Coolant side (water&ndash;glycol): <code>Nu = C1 Re^C2 Pr^0.4</code> with the Reynolds
exponent 0.7 typical of chevron plates; per cell <code>T_out = T_in - eps (T_in - T_w)</code>,
<code>eps = 1 - exp(-alpha A/3/(m cp))</code>. Properties at the inlet temperature:
<code>cp</code> linear (Table 3 anchor, battery.toml slope), viscosity
<code>exp(A + B/T)</code> fitted to CoolProp's MEG-50 %, constant conductivity.</li>
<li>Offsets: coolant flow never below <code>m_flow_clnt_small</code>, refrigerant correlation
flow never below <code>m_flow_small</code>.</li>
</ul>
</html>"));
end Chiller;
