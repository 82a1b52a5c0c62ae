within HEVCooling.Media.R134a;
function lambda_v "Thermal conductivity of saturated vapour"
  input Real p(unit="Pa") "Absolute pressure";
  output Real lambda(unit="W/(m.K)") "Thermal conductivity of saturated vapour";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5076088601212 + (-6.504343023385));
  y_x := min(max(u, -1.0), 1.0);
  y := (-4.416109683257) + y_x*(0.4223215071195 + y_x*(0.05628714386893 + y_x*(0.0631629970863 + y_x*(0.06167145027744 + y_x*((-0.01964765014443) + y_x*((-0.03301650880087) + y_x*(0.06707740589582 + y_x*(0.05737636288384)))))))) + (0.4223215071195 + y_x*(0.1125742877379 + y_x*(0.1894889912589 + y_x*(0.2466858011098 + y_x*((-0.09823825072214) + y_x*((-0.1980990528052) + y_x*(0.4695418412707 + y_x*(0.4590109030708))))))))*(u - y_x);
  lambda := exp(y);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(y) = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R134a, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end lambda_v;
