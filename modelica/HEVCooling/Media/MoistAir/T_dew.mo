within HEVCooling.Media.MoistAir;
function T_dew "Dew-point temperature"
  input Real p(unit="Pa") "Total pressure of the moist air";
  input Real X(unit="1") "Humidity ratio (kg water vapour per kg dry air)";
  output Real T(unit="K") "Dew-point temperature";
protected
  Real Xc "humidity ratio (bounded)";
  Real pv "partial pressure of water vapour";
  Real v "scaled ln(p_w)";
  Real Td_x;
  Real Td;
algorithm
  Xc := max(X, 1e-7);
  pv := p*Xc/(0.621945 + Xc);
  v := log(max(pv, 1e-3))*0.391325272566 - 3.510808700739;
  Td_x := min(max(v, -1.0), 1.0);
  Td := 314.3630649281 + Td_x*(48.35581161159 + Td_x*(8.483363844961 + Td_x*(1.583987543167 + Td_x*(0.2994681966911 + Td_x*(0.05393285177605 + Td_x*(0.008974660078794 + Td_x*(0.001268000278008 + Td_x*(0.0001283708914895)))))))) + (48.35581161159 + Td_x*(16.96672768992 + Td_x*(4.751962629502 + Td_x*(1.197872786764 + Td_x*(0.2696642588802 + Td_x*(0.05384796047277 + Td_x*(0.008876001946053 + Td_x*(0.001026967131916))))))))*(v - Td_x);
  T := Td;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>T_dew = polynomial of degree 8 in scaled ln(p_w), p_w = p*X/(0.621945 + X); inverse of p_ws within its fitted range, linear in ln(p_w) below 0 degC. Saturation pressure fitted to CoolProp 'Water' (IAPWS-95, over liquid water) for 0.01 to 100 degC; below, ln(p_ws) continues linearly in 1/T (supercooled water, no ice); no enhancement factor. </html>"));
end T_dew;
