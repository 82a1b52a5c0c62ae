within HEVCooling.Refrigeration.Validation;
model RatingPoints "Condenser, evaporator and chiller at their rating conditions (three independent rigs)"
  import HEVCooling.Units;
  replaceable package Medium = HEVCooling.Media.R134a
    constrainedby HEVCooling.Media.PartialRefrigerant "Refrigerant";

  // ---- inputs: air and coolant sides (defaults: the rating conditions, nominal here; the build
  // sets refrigeration.toml [calibration.rig]) ---------------------------------------------------
  input Units.MassFlowRate m_flow_air_evap(start=0.2) "Evaporator rig: air mass flow rate";
  input Units.Temperature T_air_evap(start=313.15) "Evaporator rig: air inlet temperature";
  input Units.HumidityRatio X_air_evap(start=0.0186763) "Evaporator rig: air inlet humidity ratio";
  input Units.MassFlowRate m_flow_air_cond(start=1.74236) "Condenser rig: air mass flow rate";
  input Units.Temperature T_air_cond(start=308.15) "Condenser rig: air inlet temperature";
  input Units.MassFlowRate m_flow_clnt(start=0.1) "Chiller rig: coolant mass flow rate";
  input Units.Temperature T_clnt_in(start=308.15) "Chiller rig: coolant inlet temperature";
  // ---- outputs --------------------------------------------------------------------------------
  output Units.HeatFlowRate Q_evap "Evaporator capacity (sensible + latent)";
  output Units.HeatFlowRate Q_evap_lat "Evaporator latent capacity";
  output Units.HeatFlowRate Q_cond "Condenser heat (to the air)";
  output Units.HeatFlowRate Q_chiller "Chiller capacity (from the coolant)";
  output Units.TemperatureDifference SH_evap "Evaporator outlet superheat";
  output Units.TemperatureDifference SH_chiller "Chiller outlet superheat";
  output Units.TemperatureDifference SC_cond "Condenser outlet subcooling";
  output Units.MassFlowRate m_flow_evap "Evaporator refrigerant flow (TXV)";
  output Units.MassFlowRate m_flow_chiller "Chiller refrigerant flow (TXV)";
  output Units.Temperature T_air_off_evap "Evaporator air-off temperature";
  output Units.Temperature T_clnt_out "Chiller coolant outlet temperature";

  // ---- refrigerant boundaries (refrigeration.toml [calibration.rating]; nominal here, the build
  // sets the values of [calibration.rig]) ----------------------------------------------------------
  parameter Units.AbsolutePressure p_evap_rating = 350000.0 "Evaporating pressure of the evaporator rig";
  parameter Units.AbsolutePressure p_in_evap_rating = 1600000.0 "Pressure before TXV1";
  parameter Units.SpecificEnthalpy h_in_evap_rating = 271506.0 "Enthalpy before TXV1 (16 bar, 50 C)";
  parameter Units.AbsolutePressure p_cond_rating = 1850000.0 "Condensing pressure of the condenser rig";
  parameter Units.SpecificEnthalpy h_in_cond_rating = 460841.0 "Condenser inlet enthalpy (90 C)";
  parameter Units.MassFlowRate m_flow_cond_rating = 0.108579 "Condenser refrigerant flow (prescribed)";
  parameter Units.AbsolutePressure p_chil_rating = 350000.0 "Evaporating pressure of the chiller rig";
  parameter Units.AbsolutePressure p_in_chil_rating = 1600000.0 "Pressure before TXV2";
  parameter Units.SpecificEnthalpy h_in_chil_rating = 271506.0 "Enthalpy before TXV2 (16 bar, 50 C)";

  // ---- component parameters (as RefrigerationFMU; nominal here, the build sets the values of
  // refrigeration.toml [parameters]) -------------------------------------------------------------
  parameter Units.Area A_air_cond = 7.99423 "Condenser: air-side area";
  parameter Units.Area A_min_air_cond = 0.248775 "Condenser: minimum free-flow area, air";
  parameter Units.Length D_h_air_cond = 0.00199164 "Condenser: hydraulic diameter, air";
  parameter Units.Area A_ref_cond = 1.93709 "Condenser: refrigerant-side area";
  parameter Units.Area A_flow_cond = 0.0002632 "Condenser: refrigerant flow area per pass, condensing section";
  parameter Units.Area A_flow_sub = 0.0001008 "Condenser: refrigerant flow area per pass, subcooler";
  parameter Units.Length D_h_ref_cond = 0.00116667 "Condenser: hydraulic diameter of the ports";
  parameter Units.Volume V_cond = 0.000718571 "Condenser: refrigerant volume, condensing section and discharge line";
  parameter Units.Volume V_sub = 0.000163412 "Condenser: refrigerant volume, subcooler";
  parameter Units.Volume V_rec = 0.00025 "Receiver volume";
  parameter Units.HeatCapacity C_wall_cond = 2453.16 "Condenser: core heat capacity";
  parameter Units.Fraction f_sub = 0.20339 "Condenser: share of the core in the subcooler";
  parameter Real C1_air_cond(unit="1") = 0.36625 "Condenser: air-side C1 of eq. 11 (calibrated)";
  parameter Real C2_air_cond(unit="1") = 0.51 "Condenser: air-side C2 of eq. 11 (calibrated)";
  parameter Units.Area A_air_evap = 4.7759 "Evaporator: air-side area";
  parameter Units.Area A_min_air_evap = 0.0511494 "Evaporator: minimum free-flow area, air";
  parameter Units.Length D_h_air_evap = 0.00214198 "Evaporator: hydraulic diameter, air";
  parameter Units.Area A_ref_evap = 0.822744 "Evaporator: refrigerant-side area";
  parameter Units.Area A_flow_evap = 0.000234 "Evaporator: refrigerant flow area per pass";
  parameter Units.Length D_h_ref_evap = 0.00133333 "Evaporator: hydraulic diameter of the ports";
  parameter Units.Volume V_evap = 0.000463246 "Evaporator: refrigerant volume";
  parameter Units.HeatCapacity C_wall_evap = 1474.03 "Evaporator: core heat capacity";
  parameter Real C1_air_evap(unit="1") = 0.26106 "Evaporator: air-side C1 of eq. 11 (calibrated)";
  parameter Real C2_air_evap(unit="1") = 0.51 "Evaporator: air-side C2 of eq. 11 (calibrated)";
  parameter Units.MassFlowRate m_flow_air_small = 0.005 "Evaporator: offset air flow";
  parameter Units.Area A_chil = 0.195307 "Chiller: plate area (each side)";
  parameter Units.Area A_flow_ref_chil = 0.000946 "Chiller: refrigerant flow area";
  parameter Units.Length D_h_ref_chil = 0.0034188 "Chiller: hydraulic diameter, refrigerant channels";
  parameter Units.Area A_flow_clnt_chil = 0.000946 "Chiller: coolant flow area";
  parameter Units.Length D_h_clnt_chil = 0.0034188 "Chiller: hydraulic diameter, coolant channels";
  parameter Units.Volume V_chil = 9.2302e-05 "Chiller: refrigerant volume";
  parameter Units.HeatCapacity C_wall_chil = 405.0 "Chiller: plate-pack heat capacity";
  parameter Real k_ref_chil(unit="1") = 1.0
    "Chiller: correction factor of the refrigerant-side Yan-Lin boiling coefficient (calibrated)";
  parameter Real C1_clnt_chil(unit="1") = 0.25 "Chiller: coolant-side C1 (chevron plates)";
  parameter Real C2_clnt_chil(unit="1") = 0.7 "Chiller: coolant-side C2 (chevron plates)";
  parameter Units.MassFlowRate m_flow_clnt_small = 0.0001 "Chiller: offset coolant flow";
  parameter Units.SpecificHeatCapacity cp_clnt_ref = 3650.0 "Coolant: specific heat capacity at 25 C";
  parameter Real dcp_dT_clnt(unit="J/(kg.K2)") = 4.02 "Coolant: slope of the specific heat capacity";
  parameter Real A_mu_clnt(unit="1") = -14.4944 "Coolant: viscosity exp(A + B/T) Pa.s, A";
  parameter Real B_mu_clnt(unit="K") = 2611.34 "Coolant: viscosity exp(A + B/T) Pa.s, B";
  parameter Units.ThermalConductivity lambda_clnt = 0.398 "Coolant: thermal conductivity";
  parameter Units.Area A_max_txv1 = 4e-06 "TXV1: effective area, fully open";
  parameter Units.Area A_max_txv2 = 1.5e-06 "TXV2: effective area, fully open";
  parameter Units.Area A_leak_txv = 1e-10 "TXV1 and TXV2: effective leak area when shut";
  parameter Units.TemperatureDifference SH_set_txv1 = 5.0 "TXV1: superheat set point";
  parameter Units.TemperatureDifference SH_set_txv2 = 5.0 "TXV2: superheat set point";
  parameter Real k_p_txv(unit="1/K") = 0.02 "TXV1 and TXV2: proportional gain of the PI";
  parameter Units.Time T_i_txv = 30.0 "TXV1 and TXV2: integral time of the PI";
  parameter Units.Volume V_txv = 1e-05 "TXV1 and TXV2: valve volume (lumped downstream)";

  Components.Evaporator evaporator(
    redeclare package Medium = Medium,
    A_air=A_air_evap, A_min_air=A_min_air_evap, D_h_air=D_h_air_evap, A_ref=A_ref_evap,
    A_flow_ref=A_flow_evap, D_h_ref=D_h_ref_evap, V=V_evap, V_inlet=V_txv, C_wall=C_wall_evap,
    C1_air=C1_air_evap, C2_air=C2_air_evap, m_flow_air_small=m_flow_air_small,
    h1_start=3.0e5, h2_start=3.5e5, h3_start=4.0e5, T_wall_start=290.0, p_start=p_evap_rating,
    p=p_evap_rating, dpdt=0.0, m_flow_in=txv1.m_flow, h_in=txv1.h_out,
    m_flow_air=m_flow_air_evap, T_air_in=T_air_evap, X_air_in=X_air_evap) "Evaporator rig";
  Components.ExpansionValve txv1(A_max=A_max_txv1, A_leak=A_leak_txv, SH_set=SH_set_txv1,
    k_p=k_p_txv, T_i=T_i_txv, I_start=0.3, p_in_start=p_in_evap_rating, p_out_start=p_evap_rating,
    open=1.0, SH=evaporator.SH_ctrl, p_in=p_in_evap_rating, p_out=p_evap_rating, rho_in=rho_in_evap,
    h_in=h_in_evap_rating) "TXV1 of the evaporator rig";
  Components.CondenserSubcooler condenser(
    redeclare package Medium = Medium,
    A_air=A_air_cond, A_min_air=A_min_air_cond, D_h_air=D_h_air_cond, A_ref=A_ref_cond,
    A_flow_cond=A_flow_cond, A_flow_sub=A_flow_sub, D_h_ref=D_h_ref_cond, V_cond=V_cond,
    V_sub=V_sub, V_rec=V_rec, C_wall=C_wall_cond, f_sub=f_sub, C1_air=C1_air_cond,
    C2_air=C2_air_cond, h1_start=4.3e5, h2_start=3.5e5, hR_start=3.0e5, h3_start=2.8e5,
    T_wall_start=330.0, p_start=p_cond_rating,
    p=p_cond_rating, dpdt=0.0, m_flow_in=m_flow_cond_rating, h_in=h_in_cond_rating,
    m_flow_air=m_flow_air_cond, T_air_in=T_air_cond) "Condenser rig (prescribed refrigerant flow)";
  Components.Chiller chiller(
    redeclare package Medium = Medium,
    A=A_chil, A_flow_ref=A_flow_ref_chil, D_h_ref=D_h_ref_chil, A_flow_clnt=A_flow_clnt_chil,
    D_h_clnt=D_h_clnt_chil, V=V_chil, V_inlet=V_txv, C_wall=C_wall_chil, k_ref=k_ref_chil,
    C1_clnt=C1_clnt_chil, C2_clnt=C2_clnt_chil,
    m_flow_clnt_small=m_flow_clnt_small, cp_clnt_ref=cp_clnt_ref, dcp_dT_clnt=dcp_dT_clnt,
    A_mu_clnt=A_mu_clnt, B_mu_clnt=B_mu_clnt, lambda_clnt=lambda_clnt,
    h1_start=3.0e5, h2_start=3.5e5, h3_start=4.0e5, T_wall_start=295.0, p_start=p_chil_rating,
    p=p_chil_rating, dpdt=0.0, m_flow_in=txv2.m_flow, h_in=txv2.h_out, m_flow_clnt=m_flow_clnt,
    T_clnt_in=T_clnt_in) "Chiller rig";
  Components.ExpansionValve txv2(A_max=A_max_txv2, A_leak=A_leak_txv, SH_set=SH_set_txv2,
    k_p=k_p_txv, T_i=T_i_txv, I_start=0.3, p_in_start=p_in_chil_rating, p_out_start=p_chil_rating,
    open=1.0, SH=chiller.SH_ctrl, p_in=p_in_chil_rating, p_out=p_chil_rating, rho_in=rho_in_chil,
    h_in=h_in_chil_rating) "TXV2 of the chiller rig";
protected
  Units.Density rho_in_evap "Density before TXV1";
  Units.Density rho_in_chil "Density before TXV2";
equation
  rho_in_evap = Medium.rho_ph(p_in_evap_rating, h_in_evap_rating);
  rho_in_chil = Medium.rho_ph(p_in_chil_rating, h_in_chil_rating);
  Q_evap = evaporator.Q_sens + evaporator.Q_lat;
  Q_evap_lat = evaporator.Q_lat;
  Q_cond = condenser.Q_flow;
  Q_chiller = chiller.Q_clnt;
  SH_evap = evaporator.SH;
  SH_chiller = chiller.SH;
  SC_cond = condenser.SC;
  m_flow_evap = txv1.m_flow;
  m_flow_chiller = txv2.m_flow;
  T_air_off_evap = evaporator.T_air_out;
  T_clnt_out = chiller.T_clnt_out;
  annotation (
    experiment(StopTime=900, Interval=1, Tolerance=1e-8),
    Documentation(info="<html>
<p>The three rating rigs of <code>python/hevcool/data/refrigeration.toml</code>
<code>[calibration.rating]</code>, each with prescribed refrigerant pressure
(<code>dpdt = 0</code>) and inlet state, run to steady state:</p>
<ul>
<li>evaporator: liquid from 16 bar, 50 C through TXV1, which sets the flow for 5 K superheat
at 3.5 bar; air 40 C, 40 % RH, 0.2 kg/s (inputs);</li>
<li>condenser&ndash;subcooler: 18.5 bar, 90 C vapour at the flow of the rated capacity with 5 K
subcooling; air 35 C at 4.5 m/s face velocity (inputs);</li>
<li>chiller: as the evaporator, TXV2 for 5 K superheat at 3.5 bar; coolant 35 C, 0.1 kg/s.</li>
</ul>
<p>Every outlet flow goes to a pressure sink (the cell mass balances give it). Parameters are
those of <a href=\"modelica://HEVCooling.Refrigeration.RefrigerationFMU\">RefrigerationFMU</a>
(same names); their home is <code>refrigeration.toml</code>, as is that of the rig's boundaries
(<code>[calibration.rig]</code>, written by <code>python -m hevcool.calibration.heat_exchangers</code>),
and the FMU build makes the file's values the FMU's defaults. Target: the rated capacities of
Table 1 (9, 19, 3 kW) within 5 %.</p>
</html>"));
end RatingPoints;
