within HEVCooling.Refrigeration;
model RefrigerationFMU "Refrigeration circuit of the target vehicle (R134a), top level of the refrigeration FMU"
  import HEVCooling.Units;
  replaceable package Medium = HEVCooling.Media.R134a
    constrainedby HEVCooling.Media.PartialRefrigerant "Refrigerant";

  // ---- inputs -------------------------------------------------------------------------------
  input Real n_comp(unit="rad/s", displayUnit="rpm", start=0.0)
    "Compressor speed (0 = stopped; the model keeps a small minimum-speed offset)";
  input Real txv1_open(unit="1", start=1.0, min=0, max=1)
    "Shut-off flag of TXV1 (evaporator branch): 1 open, 0 shut";
  input Real txv2_open(unit="1", start=0.0, min=0, max=1)
    "Shut-off flag of TXV2 (chiller branch): 1 open, 0 shut";
  input Units.MassFlowRate m_flow_blower(start=0.1, min=0)
    "Evaporator (blower) air mass flow rate, set by the blower controller";
  input Units.Temperature T_air_in(start=308.15) "Evaporator inlet air temperature";
  input Units.HumidityRatio X_air_in(start=0.01, min=0)
    "Evaporator inlet air humidity ratio (kg water per kg dry air)";
  input Units.Velocity v_veh(start=0.0, min=0) "Vehicle speed (condenser ram air)";
  input Units.Temperature T_amb(start=308.15) "Ambient air temperature (condenser inlet)";
  input Units.Temperature T_clnt_in(start=303.15) "Coolant temperature at the chiller inlet";
  input Units.MassFlowRate m_flow_clnt(start=0.1, min=0) "Coolant mass flow rate through the chiller";
  input Real fan_speed(unit="1", start=1.0, min=0, max=1)
    "Condenser fan speed command: 0 off, 1 full speed";
  input Units.Temperature T_vent_set(start=273.15)
    "Set temperature of the reheater after the evaporator (below the air-off temperature: no reheat)";

  // ---- outputs ----------------------------------------------------------------------------------
  output Units.Temperature T_air_off "Evaporator air-off temperature (mixed, before the reheater)";
  output Units.HumidityRatio X_air_off "Evaporator air-off humidity ratio";
  output Units.Temperature T_vent "Air temperature after the reheater (vent)";
  output Units.HeatFlowRate Q_reheat "Reheater heating power";
  output Units.HeatFlowRate Q_evap "Evaporator capacity (sensible + latent)";
  output Units.HeatFlowRate Q_evap_sens "Evaporator sensible capacity";
  output Units.HeatFlowRate Q_evap_lat "Evaporator latent capacity (condensation)";
  output Units.HeatFlowRate Q_chiller "Chiller capacity (heat taken from the coolant)";
  output Units.HeatFlowRate Q_cond "Condenser heat (to the air)";
  output Units.HeatFlowRate Q_ihx "Heat moved by the internal heat exchanger";
  output Units.HeatFlowRate Q_line
    "Heat from the surroundings into the suction line (the gas at rest relaxing; 0 in operation)";
  output Units.Power P_shaft "Compressor shaft power (including the minimum-speed offset)";
  output Units.Power P_elec "Compressor electric power (including the minimum-speed offset)";
  output Units.Power P_elec_corr
    "Compressor electric power attributable to the commanded speed (offset removed, 0 when stopped)";
  output Units.Power P_blower "Blower electric power (characteristic lookup)";
  output Units.Power P_fan "Condenser fan electric power";
  output Units.AbsolutePressure p_suc "Suction pressure (compressor inlet)";
  output Units.AbsolutePressure p_dis "Discharge pressure (compressor outlet)";
  output Units.AbsolutePressure p_hi "Pressure of the high-pressure side (condenser)";
  output Units.AbsolutePressure p_lo "Pressure of the low-pressure side (evaporator, chiller)";
  output Units.TemperatureDifference SH_evap "Superheat at the evaporator outlet (0 if wet)";
  output Units.TemperatureDifference SH_chiller "Superheat at the chiller outlet (0 if wet)";
  output Units.TemperatureDifference SC "Subcooling at the condenser-subcooler outlet";
  output Units.Temperature T_evap
    "Evaporator temperature: mean evaporator air-off temperature (the controller keeps it >= 5 C)";
  output Units.Temperature T_evap_fin "Mean evaporator wall (fin) temperature";
  output Units.Temperature T_chiller
    "Chiller temperature: coolant outlet temperature of the chiller (the controller keeps it >= 10 C)";
  output Units.Temperature T_clnt_out "Coolant temperature at the chiller outlet";
  output Units.Temperature T_sat_lo "Saturation temperature of the low-pressure side";
  output Units.Temperature T_sat_hi "Saturation temperature of the high-pressure side";
  output Units.Temperature T_cond_air_off "Condenser air-off temperature (mixed)";
  output Units.Temperature T_dis "Compressor discharge temperature";
  output Units.Temperature T_suc "Compressor suction temperature";
  output Units.MassFlowRate m_flow_comp "Refrigerant mass flow rate of the compressor";
  output Units.MassFlowRate m_flow_txv1 "Refrigerant mass flow rate through TXV1 (evaporator)";
  output Units.MassFlowRate m_flow_txv2 "Refrigerant mass flow rate through TXV2 (chiller)";
  output Units.MassFlowRate m_flow_air_cond "Air mass flow rate through the condenser";
  output Units.MassFlowRate m_flow_air_evap
    "Air mass flow rate through the evaporator (the blower flow with the evaporator's small offset)";
  output Units.Mass m_charge "Total refrigerant charge (sum of both sides)";
  output Units.Fraction fill_receiver "Liquid volume fraction of the receiver";
  output Real u_txv1(unit="1") "Opening of the thermostatic part of TXV1";
  output Real u_txv2(unit="1") "Opening of the thermostatic part of TXV2";

  // ---- compressor ---------------------------------------------------------------------------------
  parameter Units.Volume V_d = 3.3e-05 "Compressor displacement (paper: 33 cm3)";
  parameter Units.Fraction eta_el = 0.85 "Compressor electrical efficiency (paper: 85 %)";
  parameter Real n_small(unit="rad/s") = 0.05 "Compressor minimum-speed offset";
  parameter Units.Fraction eta_vol_0 = 0.95 "Volumetric efficiency at pressure ratio 1";
  parameter Real c_vol(unit="1") = 0.05 "Re-expansion coefficient of the volumetric efficiency";
  parameter Real kappa_vol(unit="1") = 1.1 "Polytropic exponent of the re-expansion";
  parameter Units.Fraction eta_is_max = 0.7 "Isentropic efficiency at the best point";
  parameter Real pi_opt(unit="1") = 3.0 "Pressure ratio of the best isentropic efficiency";
  parameter Real a_pi(unit="1") = 0.25 "Curvature of the efficiency map in ln(pressure ratio)";
  parameter Real n_opt(unit="rad/s") = 418.9 "Speed of the best isentropic efficiency";
  parameter Real a_n(unit="1") = 0.15 "Curvature of the efficiency map in the relative speed";
  parameter Units.Pressure dp_suc_nom = 30000.0 "Suction line pressure drop at the nominal flow";
  parameter Units.Pressure dp_dis_nom = 50000.0 "Discharge line and condenser pressure drop at the nominal flow";
  parameter Units.MassFlowRate m_flow_dp_nom = 0.06 "Nominal flow of the pressure drops";

  // ---- condenser-subcooler and its air flow ----------------------------------------------------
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
  parameter Units.Area A_face_cond = 0.33801 "Condenser: face area";
  parameter Units.Velocity u_fan_max = 2.0 "Condenser: face velocity with the fan at full speed, vehicle stopped";
  parameter Units.Velocity u_natural = 0.25 "Condenser: face velocity with the fan off, vehicle stopped";
  parameter Real k_ram(unit="1") = 0.15 "Condenser: face velocity per vehicle speed (ram air)";
  parameter Units.Power P_fan_max = 600.0 "Condenser: electric power of the fan at full speed";

  // ---- evaporator and blower -----------------------------------------------------------------------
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
  parameter Units.MassFlowRate m_flow_air_small = 0.005 "Evaporator: offset air flow (blower off)";

  // ---- chiller ------------------------------------------------------------------------------------------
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
  parameter Units.MassFlowRate m_flow_clnt_small = 0.0001 "Chiller: offset coolant flow (pump off)";
  parameter Units.SpecificHeatCapacity cp_clnt_ref = 3650.0 "Coolant: specific heat capacity at 25 C";
  parameter Real dcp_dT_clnt(unit="J/(kg.K2)") = 4.02 "Coolant: slope of the specific heat capacity";
  parameter Real A_mu_clnt(unit="1") = -14.4944 "Coolant: viscosity exp(A + B/T) Pa.s, A";
  parameter Real B_mu_clnt(unit="K") = 2611.34 "Coolant: viscosity exp(A + B/T) Pa.s, B";
  parameter Units.ThermalConductivity lambda_clnt = 0.398 "Coolant: thermal conductivity";

  // ---- internal heat exchanger, lines --------------------------------------------------------------
  parameter Units.Area A_hot_ihx = 0.072 "IHX: area, liquid side";
  parameter Units.Area A_flow_hot_ihx = 6e-05 "IHX: flow area, liquid side";
  parameter Units.Length D_h_hot_ihx = 0.002 "IHX: hydraulic diameter, liquid side";
  parameter Units.Area A_cold_ihx = 0.1 "IHX: area, suction side";
  parameter Units.Area A_flow_cold_ihx = 0.00025 "IHX: flow area, suction side";
  parameter Units.Length D_h_cold_ihx = 0.006 "IHX: hydraulic diameter, suction side";
  parameter Units.Volume V_liquid_line = 0.000136531 "Volume of the liquid line with the IHX liquid side";
  parameter Units.Volume V_suction_line = 0.000551593 "Volume of the suction line with the IHX suction side";
  parameter Real k_ihx(unit="1") = 0.9 "IHX: correction factor of the pipe correlation (eq. 12)";
  parameter Units.ThermalConductance G_line_rest = 0.1
    "Suction line: conductance between the gas at rest and the surroundings (ambient)";
  parameter Units.MassFlowRate m_flow_line_rest = 0.0002
    "Suction line: compressor flow below which the line is at rest (adiabatic in operation)";

  // ---- expansion valves ----------------------------------------------------------------------------
  parameter Units.Area A_max_txv1 = 4e-06 "TXV1: effective area, fully open";
  parameter Units.Area A_max_txv2 = 1.5e-06 "TXV2: effective area, fully open";
  parameter Units.Area A_leak_txv = 1e-10 "TXV1 and TXV2: effective leak area when shut";
  parameter Units.TemperatureDifference SH_set_txv1 = 5.0 "TXV1: superheat set point";
  parameter Units.TemperatureDifference SH_set_txv2 = 5.0 "TXV2: superheat set point";
  parameter Real k_p_txv(unit="1/K") = 0.02 "TXV1 and TXV2: proportional gain of the PI";
  parameter Units.Time T_i_txv = 30.0 "TXV1 and TXV2: integral time of the PI";
  parameter Units.Volume V_txv = 1e-05 "TXV1 and TXV2: valve volume (lumped downstream)";

  // ---- initial state: refrigerant at rest, saturated at the soak temperature -----------------
  parameter Units.Temperature T_wall_start = 316.15
    "Soak temperature: initial temperature of the walls and of the refrigerant (at rest, both sides saturated)";
  parameter Units.Mass m_charge_start = 0.85 "Refrigerant charge of the circuit";
  parameter Real I_txv_start(unit="1") = 0.3 "Initial integral part of both TXV controllers";
  // soak state: saturation properties of R134a at the soak temperature, degree-5 fits in t_soak
  // to CoolProp over -40..65 C (ln p within 0.0034 %, rho_l 0.0079 %, ln rho_v 0.017 %, h_l 0.0033 %,
  // h_v 0.0032 %); RefrigerationFMU_R1234yf gives its own for R1234yf
  parameter Real t_soak(unit="1") = (T_wall_start - 273.15)/50
    "Scaled soak temperature of the fits, (T - 273.15 K)/50 K";
  parameter Units.AbsolutePressure p_soak = exp((((((0.002906716701)*t_soak + (-0.01752518205))*t_soak + 0.08589868057)*t_soak + (-0.3784916296))*t_soak + 1.811505301)*t_soak + 12.58725391)
    "Saturation pressure at the soak temperature (fit to CoolProp of the refrigerant)";
  parameter Units.Density rho_l_soak = ((((((-1.696693788))*t_soak + (-1.840166288))*t_soak + (-5.242926418))*t_soak + (-18.38822929))*t_soak + (-165.313716))*t_soak + 1294.781766
    "Saturated liquid density at the soak temperature (fit to CoolProp of the refrigerant)";
  parameter Units.Density rho_v_soak = exp((((((0.006956892029)*t_soak + (-0.0141990425))*t_soak + 0.09288752134)*t_soak + (-0.3081715324))*t_soak + 1.747124638)*t_soak + 2.669171192)
    "Saturated vapour density at the soak temperature (fit to CoolProp of the refrigerant)";
  parameter Units.SpecificEnthalpy h_l_soak = (((((175.1819664)*t_soak + 200.1893945)*t_soak + 638.5748199)*t_soak + 3423.827817)*t_soak + 67186.48402)*t_soak + 199999.502
    "Saturated liquid enthalpy at the soak temperature (fit to CoolProp of the refrigerant)";
  parameter Units.SpecificEnthalpy h_v_soak = ((((((-300.9698151))*t_soak + (-213.5253611))*t_soak + (-1005.732071))*t_soak + (-2803.975035))*t_soak + 29155.93074)*t_soak + 398604.2449
    "Saturated vapour enthalpy at the soak temperature (fit to CoolProp of the refrigerant)";
  parameter Units.Volume V_vap_start = V_cond/2 + V_suction_line
    "Volume holding saturated vapour at rest (first condenser cell, suction line)";
  parameter Units.Volume V_mix_hi_start = V_cond/2 + V_sub + V_rec + V_liquid_line
    "High-side volume holding the two-phase mixture at rest";
  parameter Units.Volume V_mix_lo_start = V_evap + V_chil + 2*V_txv
    "Low-side volume holding the two-phase mixture at rest";
  parameter Real x_start(unit="1") = min(max(((V_mix_hi_start + V_mix_lo_start)
    /(m_charge_start - V_vap_start*rho_v_soak) - 1/rho_l_soak)/(1/rho_v_soak - 1/rho_l_soak), 0.001), 0.999)
    "Vapour quality of the mixture at rest that holds the charge (limited to 0.001..0.999)";
  parameter Units.Density rho_mix_start = 1/(1/rho_l_soak + x_start*(1/rho_v_soak - 1/rho_l_soak))
    "Density of the mixture at rest";
  parameter Units.Mass M_hi_start = V_cond/2*rho_v_soak + V_mix_hi_start*rho_mix_start
    "Initial refrigerant mass of the high-pressure side";
  parameter Units.Mass M_lo_start = V_suction_line*rho_v_soak + V_mix_lo_start*rho_mix_start
    "Initial refrigerant mass of the low-pressure side";
  parameter Units.AbsolutePressure p_hi_start = p_soak "Start value of the high-side pressure";
  parameter Units.AbsolutePressure p_lo_start = p_soak "Start value of the low-side pressure";
  parameter Units.SpecificEnthalpy h_dis_start = h_v_soak
    "Initial specific enthalpy of the first condenser cell (discharge gas)";
  parameter Units.SpecificEnthalpy h_hi_start = h_l_soak + x_start*(h_v_soak - h_l_soak)
    "Initial specific enthalpy of the other high-side cells (condenser, receiver, subcooler, liquid line)";
  parameter Units.SpecificEnthalpy h_lo_start = h_hi_start
    "Initial specific enthalpy of the evaporator and chiller cells";
  parameter Units.SpecificEnthalpy h_suc_start = h_v_soak
    "Initial specific enthalpy of the suction line (suction gas)";

  // ---- states and side variables -----------------------------------------------------------------
  Units.Mass M_hi(start=M_hi_start, fixed=true, nominal=0.5) "Refrigerant mass of the high-pressure side";
  Units.Mass M_lo(start=M_lo_start, fixed=true, nominal=0.5) "Refrigerant mass of the low-pressure side";
  Units.AbsolutePressure p_h(start=p_hi_start, nominal=1.0e6) "Pressure of the high-pressure side";
  Units.AbsolutePressure p_l(start=p_lo_start, nominal=3.0e5) "Pressure of the low-pressure side";
  Real dpdt_hi(unit="Pa/s", start=0.0, nominal=1.0e4) "Time derivative of the high-side pressure";
  Real dpdt_lo(unit="Pa/s", start=0.0, nominal=1.0e4) "Time derivative of the low-side pressure";

  // ---- components ------------------------------------------------------------------------------------
  Components.Compressor compressor(
    redeclare package Medium = Medium,
    V_d=V_d, eta_el=eta_el, n_small=n_small, eta_vol_0=eta_vol_0, c_vol=c_vol,
    kappa_vol=kappa_vol, eta_is_max=eta_is_max, pi_opt=pi_opt, a_pi=a_pi, n_opt=n_opt, a_n=a_n,
    dp_suc_nom=dp_suc_nom, dp_dis_nom=dp_dis_nom, m_flow_nom=m_flow_dp_nom,
    p_lo_start=p_lo_start, p_hi_start=p_hi_start,
    n=n_comp, p_lo=p_l, p_hi=p_h, h_suc=ihx.h_cold_out)
    "Electric compressor";
  Components.CondenserSubcooler condenser(
    redeclare package Medium = Medium,
    A_air=A_air_cond, A_min_air=A_min_air_cond, D_h_air=D_h_air_cond, A_ref=A_ref_cond,
    A_flow_cond=A_flow_cond, A_flow_sub=A_flow_sub, D_h_ref=D_h_ref_cond, V_cond=V_cond,
    V_sub=V_sub, V_rec=V_rec, C_wall=C_wall_cond, f_sub=f_sub, C1_air=C1_air_cond,
    C2_air=C2_air_cond,
    h1_start=h_dis_start, h2_start=h_hi_start, hR_start=h_hi_start, h3_start=h_hi_start,
    T_wall_start=T_wall_start, p_start=p_hi_start,
    p=p_h, dpdt=dpdt_hi, m_flow_in=compressor.m_flow, h_in=compressor.h_dis,
    m_flow_air=airflow.m_flow, T_air_in=T_amb) "Integrated condenser-subcooler with receiver";
  Components.CondenserAirFlow airflow(A_face=A_face_cond, u_fan_max=u_fan_max, u_natural=u_natural,
    k_ram=k_ram, P_fan_max=P_fan_max, s_fan=fan_speed, v=v_veh, T_amb=T_amb)
    "Condenser air flow (fan and ram air)";
  Components.InternalHeatExchanger ihx(
    redeclare package Medium = Medium,
    A_hot=A_hot_ihx, A_flow_hot=A_flow_hot_ihx, D_h_hot=D_h_hot_ihx, A_cold=A_cold_ihx,
    A_flow_cold=A_flow_cold_ihx, D_h_cold=D_h_cold_ihx, V_hot=V_liquid_line,
    V_cold=V_suction_line, k=k_ihx, G_rest=G_line_rest, m_flow_rest=m_flow_line_rest,
    h_hot_start=h_hi_start, h_cold_start=h_suc_start,
    p_hot_start=p_hi_start, p_cold_start=p_lo_start,
    p_hot=p_h, dpdt_hot=dpdt_hi, p_cold=p_l, dpdt_cold=dpdt_lo,
    m_flow_hot_in_0=condenser.m_flow_out_0, k_hot_in=condenser.k_out, h_hot_in=condenser.h_out,
    m_flow_a_0=evaporator.m_flow_out_0, k_a=evaporator.k_out, h_a=evaporator.h_out,
    m_flow_b_0=chiller.m_flow_out_0, k_b=chiller.k_out, h_b=chiller.h_out,
    m_flow_hot=txv1.m_flow + txv2.m_flow, m_flow_cold=compressor.m_flow,
    m_flow_a_design=txv1.m_flow, m_flow_b_design=txv2.m_flow, T_amb=T_amb)
    "Internal heat exchanger with the liquid and suction line volumes";
  Components.ExpansionValve txv1(A_max=A_max_txv1, A_leak=A_leak_txv, SH_set=SH_set_txv1,
    k_p=k_p_txv, T_i=T_i_txv, I_start=I_txv_start, p_in_start=p_hi_start,
    p_out_start=p_lo_start, open=txv1_open, SH=evaporator.SH_ctrl,
    p_in=p_h, p_out=p_l, rho_in=ihx.rho_hot_out, h_in=ihx.h_hot_out) "TXV1 (evaporator branch)";
  Components.ExpansionValve txv2(A_max=A_max_txv2, A_leak=A_leak_txv, SH_set=SH_set_txv2,
    k_p=k_p_txv, T_i=T_i_txv, I_start=I_txv_start, p_in_start=p_hi_start,
    p_out_start=p_lo_start, open=txv2_open, SH=chiller.SH_ctrl,
    p_in=p_h, p_out=p_l, rho_in=ihx.rho_hot_out, h_in=ihx.h_hot_out) "TXV2 (chiller branch)";
  Components.Evaporator evaporator(
    redeclare package Medium = Medium,
    A_air=A_air_evap, A_min_air=A_min_air_evap, D_h_air=D_h_air_evap, A_ref=A_ref_evap,
    A_flow_ref=A_flow_evap, D_h_ref=D_h_ref_evap, V=V_evap, V_inlet=V_txv, C_wall=C_wall_evap,
    C1_air=C1_air_evap, C2_air=C2_air_evap, m_flow_air_small=m_flow_air_small,
    h1_start=h_lo_start, h2_start=h_lo_start, h3_start=h_lo_start, T_wall_start=T_wall_start,
    p_start=p_lo_start, p=p_l, dpdt=dpdt_lo, m_flow_in=txv1.m_flow, h_in=txv1.h_out, m_flow_air=m_flow_blower,
    T_air_in=T_air_in, X_air_in=X_air_in) "Evaporator";
  Components.Chiller chiller(
    redeclare package Medium = Medium,
    A=A_chil, A_flow_ref=A_flow_ref_chil, D_h_ref=D_h_ref_chil, A_flow_clnt=A_flow_clnt_chil,
    D_h_clnt=D_h_clnt_chil, V=V_chil, V_inlet=V_txv, C_wall=C_wall_chil, k_ref=k_ref_chil,
    C1_clnt=C1_clnt_chil, C2_clnt=C2_clnt_chil,
    m_flow_clnt_small=m_flow_clnt_small, cp_clnt_ref=cp_clnt_ref, dcp_dT_clnt=dcp_dT_clnt,
    A_mu_clnt=A_mu_clnt, B_mu_clnt=B_mu_clnt, lambda_clnt=lambda_clnt,
    h1_start=h_lo_start, h2_start=h_lo_start, h3_start=h_lo_start, T_wall_start=T_wall_start,
    p_start=p_lo_start, p=p_l, dpdt=dpdt_lo, m_flow_in=txv2.m_flow, h_in=txv2.h_out, m_flow_clnt=m_flow_clnt,
    T_clnt_in=T_clnt_in) "Chiller";
  Components.Blower blower(m_flow=m_flow_blower) "Evaporator blower (characteristic)";
  Components.Reheater reheater(m_flow=evaporator.m_air, T_in=evaporator.T_air_out,
    X=evaporator.X_air_out, T_set=T_vent_set) "Ideal reheater after the evaporator";
equation
  // high-pressure side: charge balance; the pressure from the charge; dp/dt such that the cells
  // deliver the valve flows (the differentiated charge constraint, explicit in dp/dt)
  der(M_hi) = compressor.m_flow - txv1.m_flow - txv2.m_flow;
  M_hi = condenser.M + ihx.M_hot;
  dpdt_hi = (txv1.m_flow + txv2.m_flow - ihx.m_flow_hot_out_0)/ihx.k_hot_out;
  // low-pressure side: the cells deliver the compressor flow
  der(M_lo) = txv1.m_flow + txv2.m_flow - compressor.m_flow;
  M_lo = evaporator.M + chiller.M + ihx.M_cold;
  dpdt_lo = (compressor.m_flow - ihx.m_flow_cold_out_0)/ihx.k_cold_out;

  // outputs
  T_air_off = evaporator.T_air_out;
  X_air_off = evaporator.X_air_out;
  T_vent = reheater.T_out;
  Q_reheat = reheater.Q_flow;
  Q_evap_sens = evaporator.Q_sens;
  Q_evap_lat = evaporator.Q_lat;
  Q_evap = evaporator.Q_sens + evaporator.Q_lat;
  Q_chiller = chiller.Q_clnt;
  Q_cond = condenser.Q_flow;
  Q_ihx = ihx.Q_flow;
  Q_line = ihx.Q_rest;
  P_shaft = compressor.P_shaft;
  P_elec = compressor.P_elec;
  P_elec_corr = compressor.P_elec_corr;
  P_blower = blower.P_elec;
  P_fan = airflow.P_fan;
  p_suc = compressor.p_suc;
  p_dis = compressor.p_dis;
  p_hi = p_h;
  p_lo = p_l;
  SH_evap = evaporator.SH;
  SH_chiller = chiller.SH;
  SC = condenser.SC;
  T_evap = evaporator.T_air_out;
  T_evap_fin = evaporator.T_wall;
  T_chiller = chiller.T_clnt_out;
  T_clnt_out = chiller.T_clnt_out;
  T_sat_lo = evaporator.T_sat;
  T_sat_hi = condenser.T_sat;
  T_cond_air_off = condenser.T_air_out;
  T_dis = compressor.T_dis;
  T_suc = ihx.T_cold_out;
  m_flow_comp = compressor.m_flow;
  m_flow_txv1 = txv1.m_flow;
  m_flow_txv2 = txv2.m_flow;
  m_flow_air_cond = airflow.m_flow;
  m_flow_air_evap = evaporator.m_air;
  m_charge = M_hi + M_lo;
  fill_receiver = condenser.fill;
  u_txv1 = txv1.u;
  u_txv2 = txv2.u;
  annotation (
    experiment(StopTime=1800, Interval=1, Tolerance=1e-6),
    Documentation(info="<html>
<p>Vapour-compression circuit of the target vehicle (paper: Figure 5, Table 1): electric
compressor, integrated condenser&ndash;subcooler with receiver, internal heat exchanger, TXV1
and evaporator (cabin), TXV2 and chiller (battery coolant), as an FMU for the 1 s co-simulation.
Refrigerant: <code>Medium</code>, R134a by default;
<a href=\"modelica://HEVCooling.Refrigeration.RefrigerationFMU_R1234yf\">RefrigerationFMU_R1234yf</a>
extends this model with R1234yf (<code>redeclare package Medium</code>), its soak state and charge.</p>
<p><b>Formulation.</b> One lumped pressure per side. The side masses <code>M_hi</code>,
<code>M_lo</code> are states, changed only by the compressor and valve flows, so the charge
<code>M_hi + M_lo</code> is conserved exactly by construction. Each side's pressure follows
from <code>sum(V_i rho(p, h_i)) = M_side</code>, its derivative <code>dpdt</code> from the
condition that the mass balances of the cells in series deliver exactly the flow the side's
outlet device takes (valves on the high side, compressor on the low side), which is the
differentiated constraint; the cell balances are linear in <code>dpdt</code>, so it is explicit,
<code>dpdt = (m_device - m_0)/k</code>, and only the two pressures are iterated (their charge
constraints contain densities only). States: <code>M_hi</code>, <code>M_lo</code>; specific enthalpies of
the cells (condenser 2 + receiver + subcooler, liquid line, evaporator 3, chiller 3, suction
line); wall temperatures (condenser 3, evaporator 3, chiller 3); the integral parts of the two
TXV controllers: 25 states, two torn unknowns (the two pressures).</p>
<p><b>Initial state</b>: the circuit at rest, soaked at <code>T_wall_start</code>: both sides at
the saturation pressure, vapour in the first condenser cell and the suction line, one common
quality elsewhere such that the masses add up to <code>m_charge_start</code>. The saturation
properties at the soak temperature come from polynomial fits of the refrigerant to CoolProp (in
the parameter bindings, -40 to 65 C, within 0.03 %; checked against CoolProp by
<code>tests/test_refrigeration.py</code>), since parameter bindings do not call medium
functions.</p>
<p><b>Offsets</b> against zero flows (the paper's limit): the compressor never turns slower than
about <code>n_small</code>, shut valves leak through <code>A_leak_txv</code>, the evaporator air
side never sees less than <code>m_flow_air_small</code>, the chiller coolant side never less
than <code>m_flow_clnt_small</code>. All outputs are the model's actual flows;
<code>P_elec_corr</code> removes the compressor offset's energy.</p>
<p><b>At rest</b> the suction line's gas relaxes to the ambient through
<code>G_line_rest</code> (output <code>Q_line</code>); the weight
<code>1/(1 + (m_comp/m_flow_line_rest)^2)</code> keeps the lines adiabatic in operation, as in the
paper (see <a href=\"modelica://HEVCooling.Refrigeration.Components.InternalHeatExchanger\">
InternalHeatExchanger</a>).</p>
<p>Parameters and their sources: <code>python/hevcool/data/refrigeration.toml</code>, the home of
every value, derived and calibrated ones included (<code>python -m hevcool.calibration.heat_exchangers</code>
writes them there); the FMU build makes its values the FMU's defaults. The defaults here are
nominal (the data file's values at the time of writing); design notes:
<code>docs/refrigeration.md</code>.</p>
</html>"));
end RefrigerationFMU;
