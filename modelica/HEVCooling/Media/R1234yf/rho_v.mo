within HEVCooling.Media.R1234yf;
function rho_v "Density of saturated vapour"
  input Real p(unit="Pa") "Absolute pressure";
  output Real rho(unit="kg/m3") "Density of saturated vapour";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5403220908407 + (-6.964114124199));
  y_x := min(max(u, -1.0), 1.0);
  y := 3.089898859762 + y_x*(1.813035262403 + y_x*(0.09294897722845 + y_x*(0.08575001130934 + y_x*(0.07182045189019 + y_x*((-0.02910213608492) + y_x*((-0.05436763389728) + y_x*(0.06121722477645 + y_x*(0.06087274755497)))))))) + (1.813035262403 + y_x*(0.1858979544569 + y_x*(0.257250033928 + y_x*(0.2872818075608 + y_x*((-0.1455106804246) + y_x*((-0.3262058033837) + y_x*(0.4285205734352 + y_x*(0.4869819804398))))))))*(u - y_x);
  rho := exp(y);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(y) = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R1234yf, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end rho_v;
