within HEVCooling.Media.R134a;
function lambda_l "Thermal conductivity of saturated liquid"
  input Real p(unit="Pa") "Absolute pressure";
  output Real lambda(unit="W/(m.K)") "Thermal conductivity of saturated liquid";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5076088601212 + (-6.504343023385));
  y_x := min(max(u, -1.0), 1.0);
  y := (-2.417023602965) + y_x*((-0.2818641683699) + y_x*((-0.09246311474203) + y_x*((-0.03603413185682) + y_x*((-0.0146329266139) + y_x*((-0.01035082599068) + y_x*((-0.009340774328681) + y_x*((-0.001836606218843) + y_x*(0.001478621269101)))))))) + ((-0.2818641683699) + y_x*((-0.1849262294841) + y_x*((-0.1081023955705) + y_x*((-0.05853170645558) + y_x*((-0.0517541299534) + y_x*((-0.05604464597209) + y_x*((-0.0128562435319) + y_x*(0.01182897015281))))))))*(u - y_x);
  lambda := exp(y);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(y) = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R134a, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end lambda_l;
