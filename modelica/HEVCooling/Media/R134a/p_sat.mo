within HEVCooling.Media.R134a;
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
  lnp := 12.85823264829 + lnp_x*((-1.955158205734) + lnp_x*((-0.05107540824628) + lnp_x*((-0.01245235567185) + lnp_x*(0.005453663745521 + lnp_x*((-0.0008827221756126) + lnp_x*((-5.827827955661e-05) + lnp_x*((-0.001523904787546) + lnp_x*(0.00113720816251)))))))) + ((-1.955158205734) + lnp_x*((-0.1021508164926) + lnp_x*((-0.03735706701555) + lnp_x*(0.02181465498208 + lnp_x*((-0.004413610878063) + lnp_x*((-0.0003496696773397) + lnp_x*((-0.01066733351282) + lnp_x*(0.009097665300079))))))))*(tau - lnp_x);
  p := exp(lnp);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(p_sat) = polynomial of degree 8 in tau = scaled 1/T on [-1, 1] (fit to CoolProp R134a), linear extension outside. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end p_sat;
