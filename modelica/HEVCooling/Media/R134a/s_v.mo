within HEVCooling.Media.R134a;
function s_v "Specific entropy of saturated vapour"
  input Real p(unit="Pa") "Absolute pressure";
  output Real s(unit="J/(kg.K)") "Specific entropy of saturated vapour";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5076088601212 + (-6.504343023385));
  y_x := min(max(u, -1.0), 1.0);
  y := 1723.760944557 + y_x*((-27.4210405158) + y_x*(11.07750890828 + y_x*((-7.006642135559) + y_x*((-7.916569547132) + y_x*(1.303422439679 + y_x*(3.518871149082 + y_x*((-6.525579342298) + y_x*((-5.766782445952))))))))) + ((-27.4210405158) + y_x*(22.15501781656 + y_x*((-21.01992640668) + y_x*((-31.66627818853) + y_x*(6.517112198396 + y_x*(21.11322689449 + y_x*((-45.67905539609) + y_x*((-46.13425956762)))))))))*(u - y_x);
  s := y;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: y = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R134a, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end s_v;
