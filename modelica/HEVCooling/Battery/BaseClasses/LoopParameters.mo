within HEVCooling.Battery.BaseClasses;
partial model LoopParameters "Parameters of the battery pack and its coolant loop (shared by CoolingLoop and BatteryFMU)"
  import HEVCooling.Units;

  // ---- pack: heat capacity from cell and module data ------------------------------------------
  parameter Real n_cells(unit="1") = 72 "Number of cells (72S1P)";
  parameter Units.Mass m_cell = 0.35 "Mass of one cylindrical 6.7 Ah cell";
  parameter Units.SpecificHeatCapacity c_cell = 1000 "Mean specific heat capacity of a cell";
  parameter Real n_modules(unit="1") = 6 "Number of modules";
  parameter Units.Mass m_module_al = 1.0
    "Aluminium per module (housing, share of the cooling pipe and plate)";
  parameter Units.Mass m_module_polymer = 0.5 "Polymer per module (cell holders, covers)";
  parameter Units.Mass m_module_cu = 0.2 "Copper per module (bus bars, terminals)";
  parameter Units.SpecificHeatCapacity c_al = 900 "Specific heat capacity of aluminium";
  parameter Units.SpecificHeatCapacity c_polymer = 1500 "Specific heat capacity of the polymers";
  parameter Units.SpecificHeatCapacity c_cu = 385 "Specific heat capacity of copper";

  // ---- pack: heat transfer (Table 3) ---------------------------------------------------------
  parameter Real R_amb_0(unit="K/W") = 0.9 "Battery-ambient resistance at standstill";
  parameter Real R_amb_50(unit="K/W") = 0.47 "Battery-ambient resistance at v_50";
  parameter Units.Velocity v_50 = 13.88888888888889 "Speed of the second point of R_amb (50 km/h)";
  parameter Real n_amb(unit="1") = 0.8 "Exponent of the speed in the ambient conductance";
  parameter Units.Velocity v_eps = 0.1 "Regularisation of |v_veh| near standstill";
  parameter Units.Area A_amb = 0.432 "Heat transfer area battery-ambient";
  parameter Real R_cabin(unit="K/W") = 0.06 "Battery-cabin interior resistance";
  parameter Real R_clnt(unit="K/W") = 0.002 "Battery-coolant resistance along the cooling pipe";

  // ---- coolant (water-glycol) ------------------------------------------------------------------
  parameter Units.SpecificHeatCapacity cp_clnt = 3650 "Coolant specific heat capacity at T_ref";
  parameter Real dcp_dT_clnt(unit="J/(kg.K2)") = 4.02
    "Slope of the coolant specific heat capacity with temperature";
  parameter Units.Density rho_clnt = 1076 "Coolant density (held constant)";
  parameter Units.Temperature T_ref = 298.15
    "Reference temperature of the coolant properties and of the stored energies";

  // ---- pump, hoses and expansion tank ----------------------------------------------------------
  parameter Units.MassFlowRate m_flow_nominal = 0.1 "Coolant mass flow rate with the pump on";
  parameter Units.MassFlowRate m_flow_min = 1e-5 "Offset flow with the pump off (> 0)";
  parameter Units.Volume V_supply = 0.0004 "Coolant volume of the hose chiller - battery";
  parameter Units.HeatCapacity C_wall_supply = 1000 "Heat capacity of the hose chiller - battery";
  parameter Units.Volume V_return = 0.0006
    "Coolant volume of the hose battery - tank, with the hold-up of the cooling pipe";
  parameter Units.HeatCapacity C_wall_return = 1000 "Heat capacity of the hose battery - tank";
  parameter Units.Volume V_tank = 0.0005 "Coolant volume of the expansion tank (and pump)";
  parameter Units.HeatCapacity C_wall_tank = 500 "Heat capacity of the expansion tank";

  // ---- initial values ----------------------------------------------------------------------------
  parameter Units.Temperature T_batt_start = 298.15 "Initial battery temperature";
  parameter Units.Temperature T_supply_start = 298.15 "Initial coolant temperature, supply hose";
  parameter Units.Temperature T_return_start = 298.15 "Initial coolant temperature, return hose";
  parameter Units.Temperature T_tank_start = 298.15 "Initial coolant temperature, expansion tank";
  annotation(Documentation(info="<html>
<p>The parameters of the pack (heat capacity from cell and module data, Table 3 heat transfer),
the coolant and the loop, declared once for the subsystem and the top level of the battery FMU.
The values are nominal; the vehicle's values and their sources live in
<code>python/hevcool/data/battery.toml</code>, which the FMU build makes the defaults of the
battery FMU and of the battery loop in the thermal-system FMUs.</p>
</html>"));
end LoopParameters;
