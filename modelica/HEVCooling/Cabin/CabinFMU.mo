within HEVCooling.Cabin;
model CabinFMU "Lumped cabin of the target vehicle, top level of the cabin FMU"
  import HEVCooling.Units;

  // ---- inputs -------------------------------------------------------------------------------
  input Units.Temperature T_amb(start=298.15, min=223.15, max=373.15) "Ambient air temperature";
  input Units.RelativeHumidity phi_amb(start=0.5, min=0, max=1) "Ambient relative humidity (fraction)";
  input Units.Irradiance SI(start=0, min=0, max=2000) "Solar irradiance on a horizontal surface";
  input Units.Velocity v_veh(start=0, min=0) "Vehicle speed";
  input Units.MassFlowRate m_flow_vent(start=0, min=0)
    "Vent air mass flow rate into the cabin (>= 0; the same flow leaves the cabin)";
  input Units.Temperature T_vent(start=298.15, min=223.15, max=373.15) "Vent air temperature";
  input Units.HumidityRatio W_vent(start=0.01, min=0)
    "Vent air humidity ratio (kg water per kg dry air)";
  input Real n_pas(unit="1", start=0, min=0) "Number of occupants";
  input Units.HeatFlowRate Q_flow_batt(start=0)
    "Heat from the traction battery into the lower interior (floor above the pack; eq. 6)";
  input Units.Fraction f_fresh(start=0, min=0, max=1)
    "Fresh-air share of the vent stream (dry-air mass fraction; its CO2 is the ambient one)";

  // ---- outputs: states and temperatures -------------------------------------------------------
  output Units.Temperature T_air "Cabin air temperature";
  output Units.HumidityRatio W_air "Cabin air humidity ratio (kg water per kg dry air)";
  output Units.RelativeHumidity phi_air "Cabin air relative humidity (fraction)";
  output Units.Temperature T_int_up "Temperature of the upper interior (dashboard, seat tops)";
  output Units.Temperature T_int_low "Temperature of the lower interior (floor, seat bases)";
  output Units.Temperature T_int "Mean interior temperature (heat-capacity weighted)";
  output Units.Temperature T_glass "Temperature of the glass block";
  output Units.Temperature T_wall "Temperature of the wall block (outer skin)";
  output Units.Temperature T_glass_in "Temperature of the inner glass surface";
  output Units.Temperature T_wall_in "Temperature of the inner wall surface";
  output Units.HumidityRatio W_amb "Ambient humidity ratio";
  output Units.MoleFraction x_CO2 "CO2 mole fraction of the cabin air";
  output Units.Temperature T_vent_out "Air temperature at the vents, after the dashboard duct";

  // ---- outputs: heat flow rates by path --------------------------------------------------------
  output Units.HeatFlowRate Q_flow_sol_glass "Solar irradiance absorbed by the glass (eq. 1)";
  output Units.HeatFlowRate Q_flow_sol_wall "Solar irradiance absorbed by the walls";
  output Units.HeatFlowRate Q_flow_sol_tr "Solar irradiance transmitted by the glass (eq. 2)";
  output Units.HeatFlowRate Q_flow_sol_int "Solar irradiance absorbed by the interior (eq. 3)";
  output Units.HeatFlowRate Q_flow_amb_glass "Convection from the ambient to the glass";
  output Units.HeatFlowRate Q_flow_amb_wall "Convection from the ambient to the walls";
  output Units.HeatFlowRate Q_flow_cond_glass
    "Conduction through the glass to its inner surface";
  output Units.HeatFlowRate Q_flow_cond_wall "Conduction through the walls to their inner surface";
  output Units.HeatFlowRate Q_flow_air_glass "Convection from the glass to the cabin air";
  output Units.HeatFlowRate Q_flow_air_wall "Convection from the walls to the cabin air";
  output Units.HeatFlowRate Q_flow_air_int_up
    "Convection from the upper interior to the cabin air";
  output Units.HeatFlowRate Q_flow_air_int_low
    "Convection from the lower interior to the cabin air";
  output Units.HeatFlowRate Q_flow_rad
    "Long-wave radiation from the glass to the upper interior";
  output Units.HeatFlowRate Q_flow_pas_sen "Sensible heat of the occupants (to the cabin air)";
  output Units.HeatFlowRate Q_flow_pas_lat "Latent heat of the occupants (to the cabin air)";
  output Units.HeatFlowRate Q_flow_vent_sen
    "Sensible heat added to the cabin by the vent stream entering the duct at T_vent (negative when cooling)";
  output Units.HeatFlowRate Q_flow_duct
    "Heat from the dashboard (upper interior) into the vent air in the supply duct";
  output Units.MassFlowRate m_flow_cond "Water vapour condensing out of the cabin air (fog)";
  output Units.HeatFlowRate Q_flow_cond
    "Latent heat released into the cabin air by the condensing vapour";
  output Units.HeatFlowRate Q_flow_vent_lat
    "Latent heat added to the cabin air by the vent stream (negative when dehumidifying)";
  output Units.HeatFlowRate Q_flow_leak_sen "Sensible heat added by the leakage of ambient air";
  output Units.HeatFlowRate Q_flow_leak_lat "Latent heat added by the leakage of ambient air";
  output Units.MassFlowRate m_flow_leak "Leakage mass flow rate of ambient air";
  output Units.CoefficientOfHeatTransfer h_out "Outer heat transfer coefficient";
  output Units.CoefficientOfHeatTransfer h_in "Inner heat transfer coefficient";

  // ---- calibrated factors: nominal values before calibration (the priors of cabin.toml); the
  // calibrated values are in python/hevcool/data/cabin.toml and set by the build (the FMU's defaults)
  parameter Real k_sol_glass(unit="1") = 0.39
    "Shape factor of the glass, eqs. (1)-(2) (calibrated, cabin.toml)";
  parameter Real k_sol_wall(unit="1") = 0.53 "Shape factor of the walls, eq. (1) (calibrated, cabin.toml)";
  parameter Real k_sol_int(unit="1") = 0.8
    "Correction factor of the interior, eq. (3) (calibrated, cabin.toml)";
  parameter Units.Fraction f_int_up = 0.4
    "Share of the interior heat capacity and area in the upper interior (calibrated, cabin.toml)";

  // ---- geometry and air --------------------------------------------------------------------------
  parameter Units.Area A_glass = 4.2 "Glass area of the shell";
  parameter Units.Area A_wall = 5.2 "Wall area of the shell (doors, posts, roof)";
  parameter Units.Volume V_air = 4.0 "Air volume of the cabin";
  parameter Units.Density rho_air = 1.15 "Density of the cabin air (held constant)";
  parameter Units.SpecificHeatCapacity cp_air = 1006.0 "Specific heat capacity of dry air";
  parameter Units.SpecificHeatCapacity cp_vapour = 1860.0 "Specific heat capacity of water vapour";
  parameter Units.SpecificEnthalpy h_fg = 2501000.0 "Enthalpy of vaporisation of water";
  parameter Units.AbsolutePressure p_atm = 101325.0 "Ambient pressure";

  // ---- shell ---------------------------------------------------------------------------------------
  parameter Units.AreicHeatCapacity C_area_glass = 9450.0 "Heat capacity per area of the glass";
  parameter Units.ThermalInsulance R_glass = 0.0045 "Conduction insulance of the glass";
  parameter Units.Absorptance alpha_glass = 0.35 "Solar absorptance of the glass";
  parameter Units.Transmittance tau_glass = 0.5 "Solar transmittance of the glass";
  parameter Units.Emissivity eps_glass = 0.84 "Long-wave emissivity of the glass";
  parameter Units.AreicHeatCapacity C_area_wall = 6400.0 "Heat capacity per area of the walls";
  parameter Units.ThermalInsulance R_wall = 0.25
    "Conduction insulance of the walls (skin to inner surface)";
  parameter Units.Absorptance alpha_wall = 0.6 "Solar absorptance of the walls";

  // ---- interior --------------------------------------------------------------------------------------
  parameter Units.HeatCapacity C_int = 200000.0
    "Total heat capacity of the interior (calibrated, cabin.toml)";
  parameter Units.Area A_int = 10.0 "Total surface area of the interior";
  parameter Units.Emissivity eps_int = 0.9 "Long-wave emissivity of the interior";
  parameter Units.Fraction F_glass_int = 0.5 "View factor from the glass to the upper interior";
  parameter Units.Fraction f_sol_up = 1.0
    "Share of the interior's absorbed irradiance on the upper interior";
  parameter Units.Temperature T_rad_ref = 313.15
    "Linearisation temperature of the radiation (if constantCoefficients)";

  // ---- heat transfer coefficients and leakage -------------------------------------------------------
  parameter Units.CoefficientOfHeatTransfer h_out_0 = 10.0 "Outer coefficient at standstill";
  parameter Units.CoefficientOfHeatTransfer h_out_1 = 38.9
    "Outer coefficient increment at v_nominal";
  parameter Units.Velocity v_nominal = 13.88888888888889
    "Reference speed of the outer coefficient (50 km/h)";
  parameter Real n_out(unit="1") = 0.8 "Exponent of the speed in the outer coefficient";
  parameter Units.Velocity v_eps = 0.1 "Regularisation of |v_veh| near standstill";
  parameter Units.CoefficientOfHeatTransfer h_in_0 = 4.0 "Inner coefficient with no vent flow";
  parameter Units.CoefficientOfHeatTransfer h_in_1 = 14.0
    "Inner coefficient increment at m_flow_nominal";
  parameter Units.MassFlowRate m_flow_nominal = 0.14 "Nominal (maximum) vent air flow";
  parameter Real n_in(unit="1") = 0.8 "Exponent of the vent flow in the inner coefficient";
  parameter Units.MassFlowRate m_flow_eps = 0.001 "Regularisation of |m_flow_vent| near zero";
  parameter Units.AirChangeRate ach_0 = 0.0002777777777777778
    "Leakage air change rate at standstill, windows closed (1/h)";
  parameter Real ach_v(unit="1/m") = 4.166666666666667e-05
    "Increase of the leakage air change rate per m/s of speed (0.15/h per m/s)";
  parameter Boolean constantCoefficients = false
    "= true: constant h_out = h_out_0, h_in = h_in_0, leakage ach_0, linearised radiation (linear RC network)";

  // ---- supply duct, saturation, CO2 ---------------------------------------------------------------
  parameter Units.ThermalConductance UA_duct = 5.0
    "Conductance between the vent air in the dashboard duct and the dashboard (upper interior)";
  parameter Units.Time tau_cond = 1.0 "Relaxation time of supersaturated cabin air (fog)";
  parameter Units.MoleFraction x_CO2_amb = 420e-6 "CO2 mole fraction of the ambient air";

  // ---- occupants ---------------------------------------------------------------------------------
  parameter Units.HeatFlowRate Q_flow_sen_occ = 70.0 "Sensible heat per occupant";
  parameter Units.HeatFlowRate Q_flow_lat_occ = 45.0 "Latent heat per occupant";
  parameter Units.MolarFlowRate n_flow_CO2_occ = 2.32e-4 "CO2 exhaled per occupant";

  // ---- initial values of the states --------------------------------------------------------------
  parameter Units.Temperature T_air_start = 298.15 "Initial cabin air temperature";
  parameter Units.HumidityRatio W_air_start = 0.01 "Initial cabin air humidity ratio";
  parameter Units.MoleFraction x_CO2_start = 420e-6 "Initial CO2 mole fraction of the cabin air";
  parameter Units.Temperature T_glass_start = 298.15 "Initial glass temperature";
  parameter Units.Temperature T_wall_start = 298.15 "Initial wall temperature";
  parameter Units.Temperature T_int_up_start = 298.15 "Initial upper interior temperature";
  parameter Units.Temperature T_int_low_start = 298.15 "Initial lower interior temperature";

  // ---- components ----------------------------------------------------------------------------------
  Components.CabinAir air(
    V=V_air,
    rho=rho_air,
    cp=cp_air,
    cp_vapour=cp_vapour,
    h_fg=h_fg,
    p=p_atm,
    tau_cond=tau_cond,
    T_start=T_air_start,
    W_start=W_air_start,
    x_CO2_start=x_CO2_start,
    m_flow_vent=m_flow_vent,
    T_vent=duct.T_out,
    W_vent=W_vent,
    f_fresh=f_fresh,
    m_flow_leak=leakage.m_flow,
    T_amb=T_amb,
    W_amb=W_amb,
    x_CO2_amb=x_CO2_amb,
    m_flow_water=passengers.m_flow_water,
    n_flow_CO2=passengers.n_flow_CO2_tot) "Cabin air";
  Components.SupplyDuct duct(UA=UA_duct, cp=cp_air + cp_vapour*W_vent, m_flow=m_flow_vent, T_in=T_vent)
    "Supply duct through the dashboard";
  Components.ShellBlock glass(
    A=A_glass,
    C_area=C_area_glass,
    R=R_glass,
    T_start=T_glass_start,
    Q_flow_sol=solar.Q_flow_glass) "Glass block";
  Components.ShellBlock wall(
    A=A_wall,
    C_area=C_area_wall,
    R=R_wall,
    T_start=T_wall_start,
    Q_flow_sol=solar.Q_flow_wall) "Wall block";
  HEVCooling.Thermal.HeatCapacitor int_up(C=f_int_up*C_int, T_start=T_int_up_start)
    "Upper interior";
  HEVCooling.Thermal.HeatCapacitor int_low(C=(1 - f_int_up)*C_int, T_start=T_int_low_start)
    "Lower interior";
  Components.SolarGains solar(
    A_glass=A_glass,
    A_wall=A_wall,
    alpha_glass=alpha_glass,
    tau_glass=tau_glass,
    alpha_wall=alpha_wall,
    k_sol_glass=k_sol_glass,
    k_sol_wall=k_sol_wall,
    k_sol_int=k_sol_int,
    f_sol_up=f_sol_up,
    SI=SI) "Solar gains, eqs. (1)-(3)";
  HEVCooling.Thermal.PrescribedHeatFlow sol_int_up(Q_flow=solar.Q_flow_int_up)
    "Irradiance absorbed by the upper interior";
  HEVCooling.Thermal.PrescribedHeatFlow sol_int_low(Q_flow=solar.Q_flow_int_low)
    "Irradiance absorbed by the lower interior";
  HEVCooling.Thermal.PrescribedHeatFlow batt_int_low(Q_flow=Q_flow_batt)
    "Heat from the traction battery through the floor into the lower interior";
  Components.ConvectionCoefficients coefficients(
    h_out_0=h_out_0,
    h_out_1=h_out_1,
    v_nominal=v_nominal,
    n_out=n_out,
    v_eps=v_eps,
    h_in_0=h_in_0,
    h_in_1=h_in_1,
    m_flow_nominal=m_flow_nominal,
    n_in=n_in,
    m_flow_eps=m_flow_eps,
    constantCoefficients=constantCoefficients,
    v=v_veh,
    m_flow_vent=m_flow_vent) "Heat transfer coefficients";
  Components.Leakage leakage(
    m_air=rho_air*V_air,
    ach_0=ach_0,
    ach_v=ach_v,
    v_eps=v_eps,
    constantCoefficients=constantCoefficients,
    v=v_veh) "Leakage of ambient air";
  Components.Passengers passengers(
    Q_flow_sen=Q_flow_sen_occ,
    Q_flow_lat=Q_flow_lat_occ,
    h_fg=h_fg,
    n_flow_CO2=n_flow_CO2_occ,
    n=n_pas) "Occupants";
  HEVCooling.Thermal.PrescribedTemperature ambient(T=T_amb) "Ambient air";
  HEVCooling.Thermal.Convection amb_glass(Gc=coefficients.h_out*A_glass)
    "Convection glass - ambient";
  HEVCooling.Thermal.Convection amb_wall(Gc=coefficients.h_out*A_wall)
    "Convection walls - ambient";
  HEVCooling.Thermal.Convection air_glass(Gc=coefficients.h_in*A_glass)
    "Convection glass - cabin air";
  HEVCooling.Thermal.Convection air_wall(Gc=coefficients.h_in*A_wall)
    "Convection walls - cabin air";
  HEVCooling.Thermal.Convection air_int_up(Gc=coefficients.h_in*f_int_up*A_int)
    "Convection upper interior - cabin air";
  HEVCooling.Thermal.Convection air_int_low(Gc=coefficients.h_in*(1 - f_int_up)*A_int)
    "Convection lower interior - cabin air";
  HEVCooling.Thermal.BodyRadiation rad(
    Gr=1/((1 - eps_glass)/(eps_glass*A_glass) + 1/(A_glass*F_glass_int)
      + (1 - eps_int)/(eps_int*f_int_up*A_int)),
    linearised=constantCoefficients,
    T_ref=T_rad_ref) "Long-wave radiation glass - upper interior";
equation
  W_amb = HEVCooling.Media.MoistAir.X_pTphi(p_atm, T_amb, phi_amb);

  // shell - ambient
  connect(glass.port_out, amb_glass.solid);
  connect(amb_glass.fluid, ambient.port);
  connect(wall.port_out, amb_wall.solid);
  connect(amb_wall.fluid, ambient.port);
  // shell - cabin air, radiation to the upper interior
  connect(glass.port_in, air_glass.solid);
  connect(air_glass.fluid, air.port);
  connect(wall.port_in, air_wall.solid);
  connect(air_wall.fluid, air.port);
  connect(glass.port_in, rad.port_a);
  connect(rad.port_b, int_up.port);
  // interior
  connect(sol_int_up.port, int_up.port);
  connect(sol_int_low.port, int_low.port);
  connect(batt_int_low.port, int_low.port);
  connect(duct.port, int_up.port);
  connect(int_up.port, air_int_up.solid);
  connect(air_int_up.fluid, air.port);
  connect(int_low.port, air_int_low.solid);
  connect(air_int_low.fluid, air.port);
  // occupants
  connect(passengers.port, air.port);

  // outputs
  T_air = air.T;
  W_air = air.W;
  phi_air = HEVCooling.Media.MoistAir.phi_pTX(p_atm, air.T, air.W);
  T_int_up = int_up.T;
  T_int_low = int_low.T;
  T_int = f_int_up*int_up.T + (1 - f_int_up)*int_low.T;
  T_glass = glass.T;
  T_wall = wall.T;
  T_glass_in = glass.T_in;
  T_wall_in = wall.T_in;
  Q_flow_sol_glass = solar.Q_flow_glass;
  Q_flow_sol_wall = solar.Q_flow_wall;
  Q_flow_sol_tr = solar.Q_flow_tr;
  Q_flow_sol_int = solar.Q_flow_int;
  Q_flow_amb_glass = -amb_glass.Q_flow;
  Q_flow_amb_wall = -amb_wall.Q_flow;
  Q_flow_cond_glass = glass.Q_flow_cond;
  Q_flow_cond_wall = wall.Q_flow_cond;
  Q_flow_air_glass = air_glass.Q_flow;
  Q_flow_air_wall = air_wall.Q_flow;
  Q_flow_air_int_up = air_int_up.Q_flow;
  Q_flow_air_int_low = air_int_low.Q_flow;
  Q_flow_rad = rad.Q_flow;
  Q_flow_pas_sen = passengers.Q_flow_sen_tot;
  Q_flow_pas_lat = passengers.Q_flow_lat_tot;
  Q_flow_vent_sen = m_flow_vent*(cp_air + cp_vapour*W_vent)*(T_vent - air.T);
  Q_flow_duct = duct.Q_flow;
  m_flow_cond = air.m_flow_cond;
  Q_flow_cond = air.Q_flow_cond;
  x_CO2 = air.x_CO2;
  T_vent_out = duct.T_out;
  Q_flow_vent_lat = air.Q_flow_vent_lat;
  Q_flow_leak_sen = air.Q_flow_leak_sen;
  Q_flow_leak_lat = air.Q_flow_leak_lat;
  m_flow_leak = leakage.m_flow;
  h_out = coefficients.h_out;
  h_in = coefficients.h_in;
  annotation (
    experiment(StopTime=21600, Interval=60, Tolerance=1e-6),
    Documentation(info="<html>
<p>Lumped cabin of the target vehicle (2900 &times; 1700 mm; 4.2 m<sup>2</sup> glass,
5.2 m<sup>2</sup> walls), after the paper's section <i>The cabin subsystem</i>.</p>
<p><b>States</b> (start values from the <code>*_start</code> parameters): cabin air temperature
and humidity ratio, glass, wall, upper and lower interior temperatures.</p>
<p><b>Heat paths</b> (outputs <code>Q_flow_*</code>, W, positive in the direction named):</p>
<ul>
<li>solar irradiance absorbed by glass and walls, <code>k alpha SI A</code> (eq. 1), and by the
interior, <code>k_sol_int k_sol_glass tau SI A_glass</code> (eqs. 2&ndash;3), on the upper
interior (share <code>f_sol_up</code>);</li>
<li>convection ambient&ndash;shell with <code>h_out(v_veh)</code>; conduction through the shell
(insulance <code>R</code>) to its inner surface; convection inner surface&ndash;cabin air and
interior&ndash;cabin air with <code>h_in(m_flow_vent)</code>;</li>
<li>long-wave radiation between the inner glass surface and the upper interior, grey-body
<code>sigma Gr (T^4 - T^4)</code> (exact; linearised at <code>T_rad_ref</code> only when
<code>constantCoefficients = true</code>);</li>
<li>occupants' sensible heat (to the air) and latent heat (water vapour);</li>
<li>vent air (in = out) and leakage of ambient air, each with a sensible and a latent part; the
vent air (<code>T_vent</code>, the evaporator air-off) reaches the cabin through the supply duct
in the dashboard, where it takes up <code>Q_flow_duct</code> from the upper interior
(<a href=\"modelica://HEVCooling.Cabin.Components.SupplyDuct\">SupplyDuct</a>);</li>
<li>heat from the traction battery under the floor into the lower interior,
<code>Q_flow_batt</code> (an input: the battery model's eq. 6 with the lower interior
temperature <code>T_int_low</code>, so what the battery gives the cabin receives);</li>
<li>condensation of supersaturated cabin air (fog, <code>m_flow_cond</code>), whose latent heat
goes into the air.</li>
</ul>
<p><b>CO2</b> of the cabin air (mole fraction <code>x_CO2</code>): the occupants exhale
<code>n_flow_CO2_occ</code> each; the vent stream carries the fresh-air share
<code>f_fresh</code> at the ambient <code>x_CO2_amb</code> and the rest at the cabin's own value
(recirculated), the leakage the ambient value.</p>
<p>Moist air (ambient humidity ratio <code>W_amb</code> from <code>phi_amb</code>, cabin relative
humidity <code>phi_air</code>) at the total pressure <code>p_atm</code> with the functions of
<a href=\"modelica://HEVCooling.Media.MoistAir\">HEVCooling.Media.MoistAir</a>, the moist-air
package the refrigeration circuit uses as well.</p>
<p>The interior heat capacity <code>C_int</code> and area <code>A_int</code> are split between
the upper interior (share <code>f_int_up</code>) and the lower interior. The four factors
<code>k_sol_glass</code>, <code>k_sol_wall</code>, <code>k_sol_int</code> and
<code>f_int_up</code> and the interior heat capacity <code>C_int</code> are calibrated against
the climatic-chamber tests of Table 2 by <code>python -m hevcool.calibration.cabin</code>, which
writes them into <code>python/hevcool/data/cabin.toml</code>. That file holds every parameter
with its source; the FMU build makes its values the FMU's defaults
(<code>python/hevcool/fmu_builder/defaults.py</code>). The defaults here are nominal: for the five
calibrated values the priors before calibration, for the others the data file's values at the
time of writing.</p>
<p><code>constantCoefficients = true</code> makes every coefficient constant, so that with
constant inputs the model is a linear RC network (analytic validation).</p>
</html>"));
end CabinFMU;
