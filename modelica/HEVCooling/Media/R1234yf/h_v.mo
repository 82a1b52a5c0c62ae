within HEVCooling.Media.R1234yf;
function h_v "Specific enthalpy of saturated vapour"
  input Real p(unit="Pa") "Absolute pressure";
  output Real h(unit="J/kg") "Specific enthalpy of saturated vapour";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5403220908407 + (-6.964114124199));
  y_x := min(max(u, -1.0), 1.0);
  y := 367904.1980738 + y_x*(37018.20984492 + y_x*(5118.459538026 + y_x*((-3181.137633715) + y_x*((-4373.272686648) + y_x*(1431.2673748 + y_x*(3000.125645335 + y_x*((-3792.677639413) + y_x*((-3667.564408195))))))))) + (37018.20984492 + y_x*(10236.91907605 + y_x*((-9543.412901146) + y_x*((-17493.09074659) + y_x*(7156.336873998 + y_x*(18000.75387201 + y_x*((-26548.74347589) + y_x*((-29340.51526556)))))))))*(u - y_x);
  h := y;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: y = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R1234yf, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end h_v;
