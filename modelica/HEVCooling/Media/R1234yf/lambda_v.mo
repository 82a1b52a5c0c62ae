within HEVCooling.Media.R1234yf;
function lambda_v "Thermal conductivity of saturated vapour"
  input Real p(unit="Pa") "Absolute pressure";
  output Real lambda(unit="W/(m.K)") "Thermal conductivity of saturated vapour";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5403220908407 + (-6.964114124199));
  y_x := min(max(u, -1.0), 1.0);
  y := (-4.406248618776) + y_x*(0.3994917011403 + y_x*(0.06085733928533 + y_x*(0.09165014302448 + y_x*(0.09731260273649 + y_x*((-0.049633459311) + y_x*((-0.08438828813431) + y_x*(0.09701236738386 + y_x*(0.09543476265617)))))))) + (0.3994917011403 + y_x*(0.1217146785707 + y_x*(0.2749504290734 + y_x*(0.389250410946 + y_x*((-0.248167296555) + y_x*((-0.5063297288059) + y_x*(0.679086571687 + y_x*(0.7634781012494))))))))*(u - y_x);
  lambda := exp(y);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(y) = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R1234yf, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end lambda_v;
