within HEVCooling.Media.R1234yf;
function mu_v "Dynamic viscosity of saturated vapour"
  input Real p(unit="Pa") "Absolute pressure";
  output Real mu(unit="Pa.s") "Dynamic viscosity of saturated vapour";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5403220908407 + (-6.964114124199));
  y_x := min(max(u, -1.0), 1.0);
  y := (-11.35754565755) + y_x*(0.2248660081322 + y_x*(0.04418146727826 + y_x*(0.04940467396573 + y_x*(0.05966075990481 + y_x*((-0.03830493334812) + y_x*((-0.06039377594371) + y_x*(0.06750470617877 + y_x*(0.06676374861872)))))))) + (0.2248660081322 + y_x*(0.08836293455653 + y_x*(0.1482140218972 + y_x*(0.2386430396192 + y_x*((-0.1915246667406) + y_x*((-0.3623626556622) + y_x*(0.4725329432514 + y_x*(0.5341099889497))))))))*(u - y_x);
  mu := exp(y);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(y) = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R1234yf, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end mu_v;
