within HEVCooling.Media.R134a;
function h_l "Specific enthalpy of saturated liquid"
  input Real p(unit="Pa") "Absolute pressure";
  output Real h(unit="J/kg") "Specific enthalpy of saturated liquid";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5076088601212 + (-6.504343023385));
  y_x := min(max(u, -1.0), 1.0);
  y := 208680.6913789 + y_x*(78021.4815052 + y_x*(22873.79114669 + y_x*(7666.41886721 + y_x*(3214.072915779 + y_x*((-1.357200332787) + y_x*((-792.3270270063) + y_x*(1431.288277112 + y_x*(1288.962285279)))))))) + (78021.4815052 + y_x*(45747.58229337 + y_x*(22999.25660163 + y_x*(12856.29166312 + y_x*((-6.786001663933) + y_x*((-4753.962162038) + y_x*(10019.01793979 + y_x*(10311.69828223))))))))*(u - y_x);
  h := y;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: y = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R134a, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end h_l;
