within HEVCooling.Media.R1234yf;
function s_v "Specific entropy of saturated vapour"
  input Real p(unit="Pa") "Absolute pressure";
  output Real s(unit="J/(kg.K)") "Specific entropy of saturated vapour";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5403220908407 + (-6.964114124199));
  y_x := min(max(u, -1.0), 1.0);
  y := 1599.838011307 + y_x*(13.03788416372 + y_x*(14.54331804564 + y_x*((-8.573901154244) + y_x*((-11.17423504348) + y_x*(4.036950688633 + y_x*(8.108680607317 + y_x*((-9.717109375455) + y_x*((-9.521995179255))))))))) + (13.03788416372 + y_x*(29.08663609128 + y_x*((-25.72170346273) + y_x*((-44.69694017392) + y_x*(20.18475344316 + y_x*(48.6520836439 + y_x*((-68.01976562818) + y_x*((-76.17596143404)))))))))*(u - y_x);
  s := y;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: y = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R1234yf, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end s_v;
