within HEVCooling.Media.R134a;
function T_sat "Saturation temperature"
  input Real p(unit="Pa") "Absolute pressure";
  output Real T(unit="K") "Saturation temperature";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5076088601212 + (-6.504343023385));
  y_x := min(max(u, -1.0), 1.0);
  y := 279.5667843623 + y_x*(57.31957435236 + y_x*(13.28252316901 + y_x*(2.751496399732 + y_x*(0.3760500290348 + y_x*(0.03316040922147 + y_x*((-0.002013470865621) + y_x*((-0.1040168153042) + y_x*((-0.07328734256976))))))))) + (57.31957435236 + y_x*(26.56504633801 + y_x*(8.254489199195 + y_x*(1.504200116139 + y_x*(0.1658020461074 + y_x*((-0.01208082519373) + y_x*((-0.7281177071294) + y_x*((-0.5862987405581)))))))))*(u - y_x);
  T := y;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: y = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R134a, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end T_sat;
