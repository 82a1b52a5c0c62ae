within HEVCooling.Media.R1234yf;
function cp_v "Specific heat capacity of saturated vapour"
  input Real p(unit="Pa") "Absolute pressure";
  output Real cp(unit="J/(kg.K)") "Specific isobaric heat capacity of saturated vapour";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5403220908407 + (-6.964114124199));
  y_x := min(max(u, -1.0), 1.0);
  y := 6.85837303416 + y_x*(0.2614642336591 + y_x*(0.09020088903752 + y_x*(0.194529166209 + y_x*(0.2791170748909 + y_x*((-0.2681116558149) + y_x*((-0.4111301920516) + y_x*(0.3313191479959 + y_x*(0.3657358767284)))))))) + (0.2614642336591 + y_x*(0.180401778075 + y_x*(0.5835874986269 + y_x*(1.116468299564 + y_x*((-1.340558279074) + y_x*((-2.466781152309) + y_x*(2.319234035971 + y_x*(2.925887013828))))))))*(u - y_x);
  cp := exp(y);
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: ln(y) = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R1234yf, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end cp_v;
