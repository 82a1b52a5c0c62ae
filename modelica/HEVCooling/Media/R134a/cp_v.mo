within HEVCooling.Media.R134a;
function cp_v "Specific heat capacity of saturated vapour"
  input Real p(unit="Pa") "Absolute pressure";
  output Real cp(unit="J/(kg.K)") "Specific isobaric heat capacity of saturated vapour";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5076088601212 + (-6.504343023385));
  y_x := min(max(u, -1.0), 1.0);
  y := 6.832779114432 + y_x*(0.2987599277267 + y_x*(0.121481145604 + y_x*(0.1277766763305 + y_x*(0.146688378418 + y_x*((-0.1062170664108) + y_x*((-0.1609500872085) + y_x*(0.1730485626067 + y_x*(0.1725797914792)))))))) + (0.2987599277267 + y_x*(0.2429622912081 + y_x*(0.3833300289915 + y_x*(0.5867535136721 + y_x*((-0.5310853320538) + y_x*((-0.965700523251) + y_x*(1.211339938247 + y_x*(1.380638331833))))))))*(u - y_x);
  cp := exp(y);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(y) = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R134a, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end cp_v;
