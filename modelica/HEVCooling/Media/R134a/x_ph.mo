within HEVCooling.Media.R134a;
function x_ph "Vapour quality (unclamped) from p and h"
  input Real p(unit="Pa") "Absolute pressure";
  input Real h(unit="J/kg") "Specific enthalpy";
  output Real x(unit="1") "Vapour quality (h - h_l)/(h_v - h_l), not clamped";
protected
  Real u "scaled ln(p)";
  Real hl_x;
  Real hl;
  Real hv_x;
  Real hv;
  Real hlv;
algorithm
  u := (log(max(p, 1.0))*0.5076088601212 + (-6.504343023385));
  hl_x := min(max(u, -1.0), 1.0);
  hl := 208680.6913789 + hl_x*(78021.4815052 + hl_x*(22873.79114669 + hl_x*(7666.41886721 + hl_x*(3214.072915779 + hl_x*((-1.357200332787) + hl_x*((-792.3270270063) + hl_x*(1431.288277112 + hl_x*(1288.962285279)))))))) + (78021.4815052 + hl_x*(45747.58229337 + hl_x*(22999.25660163 + hl_x*(12856.29166312 + hl_x*((-6.786001663933) + hl_x*((-4753.962162038) + hl_x*(10019.01793979 + hl_x*(10311.69828223))))))))*(u - hl_x);
  hv_x := min(max(u, -1.0), 1.0);
  hv := 402296.247079 + hv_x*(32614.56750619 + hv_x*(3417.398620006 + hv_x*((-2978.582875629) + hv_x*((-3325.252104414) + hv_x*(397.1419800966 + hv_x*(1307.8292479 + hv_x*((-2618.996479921) + hv_x*((-2284.86428023))))))))) + (32614.56750619 + hv_x*(6834.797240011 + hv_x*((-8935.748626887) + hv_x*((-13301.00841766) + hv_x*(1985.709900483 + hv_x*(7846.975487401 + hv_x*((-18332.97535945) + hv_x*((-18278.91424184)))))))))*(u - hv_x);
  hlv := 0.5*((hv + (-hl)) + sqrt((hv + (-hl))*(hv + (-hl)) + 10000.0));
  x := (h + (-hl))/hlv;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>x = (h - h_l(p))/(h_v(p) - h_l(p)) with the fits of h_l and h_v; x &lt; 0 subcooled, x &gt; 1 superheated. Range: saturation temperatures -40 to 80 degC (p = 0.512 to 26.33 bar).</html>"));
end x_ph;
