within HEVCooling.Media.R1234yf;
function rho_l "Density of saturated liquid"
  input Real p(unit="Pa") "Absolute pressure";
  output Real rho(unit="kg/m3") "Density of saturated liquid";
protected
  Real u "scaled ln(p)";
  Real hl_x;
  Real hl;
  Real rl_eta "scaled enthalpy";
  Real rl_ln_x;
  Real rl_ln;
  Real rl "liquid density (function of h only)";
algorithm
  u := (log(max(p, 1.0))*0.5403220908407 + (-6.964114124199));
  hl_x := min(max(u, -1.0), 1.0);
  hl := 208981.5790052 + hl_x*(76251.35654705 + hl_x*(22663.31351391 + hl_x*(7661.221482284 + hl_x*(3473.162991794 + hl_x*((-676.4728702448) + hl_x*((-1664.788988056) + hl_x*(2080.569907326 + hl_x*(2020.266328101)))))))) + (76251.35654705 + hl_x*(45326.62702781 + hl_x*(22983.66444685 + hl_x*(13892.65196718 + hl_x*((-3382.364351224) + hl_x*((-9988.733928336) + hl_x*(14563.98935128 + hl_x*(16162.13062481))))))))*(u - hl_x);
  rl_eta := (hl*1.17197509493e-05 + (-2.759737235339));
  rl_ln_x := min(max(rl_eta, -1.0), 1.0);
  rl_ln := 6.991060415256 + rl_ln_x*((-0.2068873657175) + rl_ln_x*((-0.04848955758461) + rl_ln_x*((-0.02134586439962) + rl_ln_x*((-0.009974463906908) + rl_ln_x*((-0.00353350691488) + rl_ln_x*((-0.001217872168639) + rl_ln_x*((-0.002323170547689) + rl_ln_x*((-0.001418083431688))))))))) + ((-0.2068873657175) + rl_ln_x*((-0.09697911516923) + rl_ln_x*((-0.06403759319887) + rl_ln_x*((-0.03989785562763) + rl_ln_x*((-0.0176675345744) + rl_ln_x*((-0.007307233011837) + rl_ln_x*((-0.01626219383382) + rl_ln_x*((-0.0113446674535)))))))))*(rl_eta - rl_ln_x);
  rl := exp(rl_ln);
  rho := rl;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: rho_l(p) = exp(R(eta)), eta = scaled h_l(p), R a polynomial of degree 8 fitted to ln(rho) against h along the saturated-liquid line of CoolProp R1234yf; identical to the liquid density used by rho_ph at x = 0. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end rho_l;
