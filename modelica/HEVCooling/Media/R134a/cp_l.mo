within HEVCooling.Media.R134a;
function cp_l "Specific heat capacity of saturated liquid"
  input Real p(unit="Pa") "Absolute pressure";
  output Real cp(unit="J/(kg.K)") "Specific isobaric heat capacity of saturated liquid";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5076088601212 + (-6.504343023385));
  y_x := min(max(u, -1.0), 1.0);
  y := 7.214998421158 + y_x*(0.1230005397908 + y_x*(0.06652408339806 + y_x*(0.089830005187 + y_x*(0.105866606587 + y_x*((-0.0820421953163) + y_x*((-0.1276367323164) + y_x*(0.1177269938898 + y_x*(0.1237107923932)))))))) + (0.1230005397908 + y_x*(0.1330481667961 + y_x*(0.269490015561 + y_x*(0.423466426348 + y_x*((-0.4102109765815) + y_x*((-0.7658203938985) + y_x*(0.8240889572286 + y_x*(0.9896863391454))))))))*(u - y_x);
  cp := exp(y);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(y) = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R134a, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end cp_l;
