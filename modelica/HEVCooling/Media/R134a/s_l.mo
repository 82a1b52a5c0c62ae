within HEVCooling.Media.R134a;
function s_l "Specific entropy of saturated liquid"
  input Real p(unit="Pa") "Absolute pressure";
  output Real s(unit="J/(kg.K)") "Specific entropy of saturated liquid";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5076088601212 + (-6.504343023385));
  y_x := min(max(u, -1.0), 1.0);
  y := 1031.199835435 + y_x*(277.0778218275 + y_x*(51.33749893864 + y_x*(14.04682985371 + y_x*(6.070513878142 + y_x*((-0.7232724560546) + y_x*((-2.293556197467) + y_x*(3.599276648956 + y_x*(3.30542568839)))))))) + (277.0778218275 + y_x*(102.6749978773 + y_x*(42.14048956112 + y_x*(24.28205551257 + y_x*((-3.616362280273) + y_x*((-13.7613371848) + y_x*(25.19493654269 + y_x*(26.44340550712))))))))*(u - y_x);
  s := y;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: y = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R134a, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end s_l;
