within HEVCooling.Media.R134a;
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
  u := (log(max(p, 1.0))*0.5076088601212 + (-6.504343023385));
  hl_x := min(max(u, -1.0), 1.0);
  hl := 208680.6913789 + hl_x*(78021.4815052 + hl_x*(22873.79114669 + hl_x*(7666.41886721 + hl_x*(3214.072915779 + hl_x*((-1.357200332787) + hl_x*((-792.3270270063) + hl_x*(1431.288277112 + hl_x*(1288.962285279)))))))) + (78021.4815052 + hl_x*(45747.58229337 + hl_x*(22999.25660163 + hl_x*(12856.29166312 + hl_x*((-6.786001663933) + hl_x*((-4753.962162038) + hl_x*(10019.01793979 + hl_x*(10311.69828223))))))))*(u - hl_x);
  rl_eta := (hl*1.147801206891e-05 + (-2.700399145622));
  rl_ln_x := min(max(rl_eta, -1.0), 1.0);
  rl_ln := 7.09406374906 + rl_ln_x*((-0.1924000235853) + rl_ln_x*((-0.04140818877634) + rl_ln_x*((-0.01631491324214) + rl_ln_x*((-0.00627375632107) + rl_ln_x*((-0.001927312530111) + rl_ln_x*((-0.0007059538548294) + rl_ln_x*((-0.001105564965918) + rl_ln_x*((-0.0006312561515747))))))))) + ((-0.1924000235853) + rl_ln_x*((-0.08281637755268) + rl_ln_x*((-0.04894473972642) + rl_ln_x*((-0.02509502528428) + rl_ln_x*((-0.009636562650553) + rl_ln_x*((-0.004235723128976) + rl_ln_x*((-0.007738954761424) + rl_ln_x*((-0.005050049212598)))))))))*(rl_eta - rl_ln_x);
  rl := exp(rl_ln);
  rho := rl;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: rho_l(p) = exp(R(eta)), eta = scaled h_l(p), R a polynomial of degree 8 fitted to ln(rho) against h along the saturated-liquid line of CoolProp R134a; identical to the liquid density used by rho_ph at x = 0. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end rho_l;
