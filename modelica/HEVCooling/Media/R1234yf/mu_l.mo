within HEVCooling.Media.R1234yf;
function mu_l "Dynamic viscosity of saturated liquid"
  input Real p(unit="Pa") "Absolute pressure";
  output Real mu(unit="Pa.s") "Dynamic viscosity of saturated liquid";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5403220908407 + (-6.964114124199));
  y_x := min(max(u, -1.0), 1.0);
  y := (-8.612952067631) + y_x*((-0.7166463146291) + y_x*((-0.1392123448931) + y_x*((-0.06286515589002) + y_x*((-0.03863586710003) + y_x*(0.01103964634005 + y_x*(0.02381254717991 + y_x*((-0.03020070827943) + y_x*((-0.02926367177989))))))))) + ((-0.7166463146291) + y_x*((-0.2784246897862) + y_x*((-0.18859546767) + y_x*((-0.1545434684001) + y_x*(0.05519823170024 + y_x*(0.1428752830795 + y_x*((-0.211404957956) + y_x*((-0.2341093742391)))))))))*(u - y_x);
  mu := exp(y);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(y) = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R1234yf, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end mu_l;
