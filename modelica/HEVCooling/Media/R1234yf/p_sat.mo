within HEVCooling.Media.R1234yf;
function p_sat "Saturation pressure"
  input Real T(unit="K") "Temperature";
  output Real p(unit="Pa") "Saturation pressure";
protected
  Real tau "scaled 1/T";
  Real lnp_x;
  Real lnp;
algorithm
  tau := 1372.282041667/max(T, 1.0) - 4.885833333333;
  lnp_x := min(max(tau, -1.0), 1.0);
  lnp := 12.91703330971 + lnp_x*((-1.833668579651) + lnp_x*((-0.03564195756072) + lnp_x*((-0.01450949481303) + lnp_x*(0.006589476564393 + lnp_x*((-0.0006784033489636) + lnp_x*((-0.0008214358564197) + lnp_x*((-0.001884602588122) + lnp_x*(0.00165786943163)))))))) + ((-1.833668579651) + lnp_x*((-0.07128391512144) + lnp_x*((-0.04352848443908) + lnp_x*(0.02635790625757 + lnp_x*((-0.003392016744818) + lnp_x*((-0.004928615138518) + lnp_x*((-0.01319221811685) + lnp_x*(0.01326295545304))))))))*(tau - lnp_x);
  p := exp(lnp);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(p_sat) = polynomial of degree 8 in tau = scaled 1/T on [-1, 1] (fit to CoolProp R1234yf), linear extension outside. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end p_sat;
