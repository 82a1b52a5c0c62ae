within HEVCooling.Media.R1234yf;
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
  u := (log(max(p, 1.0))*0.5403220908407 + (-6.964114124199));
  hl_x := min(max(u, -1.0), 1.0);
  hl := 208981.5790052 + hl_x*(76251.35654705 + hl_x*(22663.31351391 + hl_x*(7661.221482284 + hl_x*(3473.162991794 + hl_x*((-676.4728702448) + hl_x*((-1664.788988056) + hl_x*(2080.569907326 + hl_x*(2020.266328101)))))))) + (76251.35654705 + hl_x*(45326.62702781 + hl_x*(22983.66444685 + hl_x*(13892.65196718 + hl_x*((-3382.364351224) + hl_x*((-9988.733928336) + hl_x*(14563.98935128 + hl_x*(16162.13062481))))))))*(u - hl_x);
  hv_x := min(max(u, -1.0), 1.0);
  hv := 367904.1980738 + hv_x*(37018.20984492 + hv_x*(5118.459538026 + hv_x*((-3181.137633715) + hv_x*((-4373.272686648) + hv_x*(1431.2673748 + hv_x*(3000.125645335 + hv_x*((-3792.677639413) + hv_x*((-3667.564408195))))))))) + (37018.20984492 + hv_x*(10236.91907605 + hv_x*((-9543.412901146) + hv_x*((-17493.09074659) + hv_x*(7156.336873998 + hv_x*(18000.75387201 + hv_x*((-26548.74347589) + hv_x*((-29340.51526556)))))))))*(u - hv_x);
  hlv := 0.5*((hv + (-hl)) + sqrt((hv + (-hl))*(hv + (-hl)) + 10000.0));
  x := (h + (-hl))/hlv;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>x = (h - h_l(p))/(h_v(p) - h_l(p)) with the fits of h_l and h_v; x &lt; 0 subcooled, x &gt; 1 superheated. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end x_ph;
