within HEVCooling.Media.R1234yf;
function s_l "Specific entropy of saturated liquid"
  input Real p(unit="Pa") "Absolute pressure";
  output Real s(unit="J/(kg.K)") "Specific entropy of saturated liquid";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5403220908407 + (-6.964114124199));
  y_x := min(max(u, -1.0), 1.0);
  y := 1032.223779347 + y_x*(270.1175426431 + y_x*(50.99739475678 + y_x*(13.97790502648 + y_x*(6.832500819378 + y_x*((-2.411696332673) + y_x*((-4.557888966938) + y_x*(5.371032083882 + y_x*(5.275033861885)))))))) + (270.1175426431 + y_x*(101.9947895136 + y_x*(41.93371507943 + y_x*(27.33000327751 + y_x*((-12.05848166336) + y_x*((-27.34733380163) + y_x*(37.59722458717 + y_x*(42.20027089508))))))))*(u - y_x);
  s := y;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: y = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R1234yf, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end s_l;
