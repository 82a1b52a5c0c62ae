within HEVCooling.Media.R1234yf;
function h_l "Specific enthalpy of saturated liquid"
  input Real p(unit="Pa") "Absolute pressure";
  output Real h(unit="J/kg") "Specific enthalpy of saturated liquid";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5403220908407 + (-6.964114124199));
  y_x := min(max(u, -1.0), 1.0);
  y := 208981.5790052 + y_x*(76251.35654705 + y_x*(22663.31351391 + y_x*(7661.221482284 + y_x*(3473.162991794 + y_x*((-676.4728702448) + y_x*((-1664.788988056) + y_x*(2080.569907326 + y_x*(2020.266328101)))))))) + (76251.35654705 + y_x*(45326.62702781 + y_x*(22983.66444685 + y_x*(13892.65196718 + y_x*((-3382.364351224) + y_x*((-9988.733928336) + y_x*(14563.98935128 + y_x*(16162.13062481))))))))*(u - y_x);
  h := y;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: y = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R1234yf, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end h_l;
