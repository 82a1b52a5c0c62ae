within HEVCooling.Media.R134a;
function mu_l "Dynamic viscosity of saturated liquid"
  input Real p(unit="Pa") "Absolute pressure";
  output Real mu(unit="Pa.s") "Dynamic viscosity of saturated liquid";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5076088601212 + (-6.504343023385));
  y_x := min(max(u, -1.0), 1.0);
  y := (-8.311535453524) + y_x*((-0.721576178914) + y_x*((-0.1236341701696) + y_x*((-0.07650280460059) + y_x*((-0.04887033012059) + y_x*(0.006626828514672 + y_x*(0.02081222910598 + y_x*((-0.03257410702516) + y_x*((-0.02998518921804))))))))) + ((-0.721576178914) + y_x*((-0.2472683403392) + y_x*((-0.2295084138018) + y_x*((-0.1954813204824) + y_x*(0.03313414257336 + y_x*(0.1248733746359 + y_x*((-0.2280187491761) + y_x*((-0.2398815137443)))))))))*(u - y_x);
  mu := exp(y);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(y) = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R134a, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end mu_l;
