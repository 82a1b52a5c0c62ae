within HEVCooling.Media.R134a;
function rho_v "Density of saturated vapour"
  input Real p(unit="Pa") "Absolute pressure";
  output Real rho(unit="kg/m3") "Density of saturated vapour";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5076088601212 + (-6.504343023385));
  y_x := min(max(u, -1.0), 1.0);
  y := 2.888541304681 + y_x*(1.91626577278 + y_x*(0.0826913994366 + y_x*(0.06812546954246 + y_x*(0.04855616958323 + y_x*((-0.007861470901075) + y_x*((-0.02068220944799) + y_x*(0.03597556445186 + y_x*(0.03214656881284)))))))) + (1.91626577278 + y_x*(0.1653827988732 + y_x*(0.2043764086274 + y_x*(0.1942246783329 + y_x*((-0.03930735450537) + y_x*((-0.124093256688) + y_x*(0.251828951163 + y_x*(0.2571725505027))))))))*(u - y_x);
  rho := exp(y);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(y) = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R134a, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end rho_v;
