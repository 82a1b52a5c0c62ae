within HEVCooling.Media.R1234yf;
function cp_l "Specific heat capacity of saturated liquid"
  input Real p(unit="Pa") "Absolute pressure";
  output Real cp(unit="J/(kg.K)") "Specific isobaric heat capacity of saturated liquid";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5403220908407 + (-6.964114124199));
  y_x := min(max(u, -1.0), 1.0);
  y := 7.187468520425 + y_x*(0.1426235886436 + y_x*(0.0560706586332 + y_x*(0.1341086035154 + y_x*(0.1993174209742 + y_x*((-0.1907758388559) + y_x*((-0.3029629342715) + y_x*(0.2229584887295 + y_x*(0.2559555296653)))))))) + (0.1426235886436 + y_x*(0.1121413172664 + y_x*(0.4023258105461 + y_x*(0.797269683897 + y_x*((-0.9538791942795) + y_x*((-1.817777605629) + y_x*(1.560709421107 + y_x*(2.047644237322))))))))*(u - y_x);
  cp := exp(y);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(y) = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R1234yf, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end cp_l;
