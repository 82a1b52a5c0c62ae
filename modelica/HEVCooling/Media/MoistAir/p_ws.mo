within HEVCooling.Media.MoistAir;
function p_ws "Saturation pressure of water vapour"
  input Real T(unit="K") "Temperature";
  output Real p(unit="Pa") "Saturation pressure of water";
protected
  Real tau "scaled 1/T";
  Real lnpws_x;
  Real lnpws;
  Real pws "saturation pressure of water";
algorithm
  tau := 2038.796959696/max(T, 1.0) - 6.463746374637;
  lnpws_x := min(max(tau, -1.0), 1.0);
  lnpws := 9.027245334656 + lnpws_x*((-2.559129371054) + lnpws_x*((-0.05575357616589) + lnpws_x*(0.003886130874502 + lnpws_x*(6.75579311314e-05 + lnpws_x*((-0.0001701227864448) + lnpws_x*(2.810308195461e-05 + lnpws_x*((-5.542646279043e-06) + lnpws_x*((-4.889846076813e-07))))))))) + ((-2.559129371054) + lnpws_x*((-0.1115071523318) + lnpws_x*(0.01165839262351 + lnpws_x*(0.0002702317245256 + lnpws_x*((-0.0008506139322242) + lnpws_x*(0.0001686184917277 + lnpws_x*((-3.87985239533e-05) + lnpws_x*((-3.911876861451e-06)))))))))*(tau - lnpws_x);
  pws := exp(lnpws);
  p := pws;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>ln(p_ws) = polynomial of degree 8 in scaled 1/T. Saturation pressure fitted to CoolProp 'Water' (IAPWS-95, over liquid water) for 0.01 to 100 degC; below, ln(p_ws) continues linearly in 1/T (supercooled water, no ice); no enhancement factor. </html>"));
end p_ws;
