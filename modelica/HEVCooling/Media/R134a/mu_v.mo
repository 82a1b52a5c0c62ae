within HEVCooling.Media.R134a;
function mu_v "Dynamic viscosity of saturated vapour"
  input Real p(unit="Pa") "Absolute pressure";
  output Real mu(unit="Pa.s") "Dynamic viscosity of saturated vapour";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5076088601212 + (-6.504343023385));
  y_x := min(max(u, -1.0), 1.0);
  y := (-11.42084795417) + y_x*(0.1948361383399 + y_x*(0.04331036257426 + y_x*(0.0425290518151 + y_x*(0.04203094267214 + y_x*((-0.009026443243548) + y_x*((-0.02060698003246) + y_x*(0.03734073903374 + y_x*(0.03303960712676)))))))) + (0.1948361383399 + y_x*(0.08662072514851 + y_x*(0.1275871554453 + y_x*(0.1681237706886 + y_x*((-0.04513221621774) + y_x*((-0.1236418801947) + y_x*(0.2613851732362 + y_x*(0.2643168570141))))))))*(u - y_x);
  mu := exp(y);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(y) = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R134a, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end mu_v;
