within HEVCooling.Media.R1234yf;
function lambda_l "Thermal conductivity of saturated liquid"
  input Real p(unit="Pa") "Absolute pressure";
  output Real lambda(unit="W/(m.K)") "Thermal conductivity of saturated liquid";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5403220908407 + (-6.964114124199));
  y_x := min(max(u, -1.0), 1.0);
  y := (-2.670365487824) + y_x*((-0.268348057132) + y_x*((-0.07392867421522) + y_x*((-0.01414506821464) + y_x*(0.002884448412674 + y_x*((-0.01466918057631) + y_x*((-0.02299731474061) + y_x*(0.004464586888495 + y_x*(0.01083731968503)))))))) + ((-0.268348057132) + y_x*((-0.1478573484304) + y_x*((-0.04243520464393) + y_x*(0.0115377936507 + y_x*((-0.07334590288156) + y_x*((-0.1379838884437) + y_x*(0.03125210821947 + y_x*(0.08669855748024))))))))*(u - y_x);
  lambda := exp(y);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(y) = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R1234yf, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end lambda_l;
