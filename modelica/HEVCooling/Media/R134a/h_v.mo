within HEVCooling.Media.R134a;
function h_v "Specific enthalpy of saturated vapour"
  input Real p(unit="Pa") "Absolute pressure";
  output Real h(unit="J/kg") "Specific enthalpy of saturated vapour";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5076088601212 + (-6.504343023385));
  y_x := min(max(u, -1.0), 1.0);
  y := 402296.247079 + y_x*(32614.56750619 + y_x*(3417.398620006 + y_x*((-2978.582875629) + y_x*((-3325.252104414) + y_x*(397.1419800966 + y_x*(1307.8292479 + y_x*((-2618.996479921) + y_x*((-2284.86428023))))))))) + (32614.56750619 + y_x*(6834.797240011 + y_x*((-8935.748626887) + y_x*((-13301.00841766) + y_x*(1985.709900483 + y_x*(7846.975487401 + y_x*((-18332.97535945) + y_x*((-18278.91424184)))))))))*(u - y_x);
  h := y;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: y = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R134a, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end h_v;
