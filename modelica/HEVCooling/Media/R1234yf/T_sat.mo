within HEVCooling.Media.R1234yf;
function T_sat "Saturation temperature"
  input Real p(unit="Pa") "Absolute pressure";
  output Real T(unit="K") "Saturation temperature";
protected
  Real u "scaled ln(p)";
  Real y_x;
  Real y;
algorithm
  u := (log(max(p, 1.0))*0.5403220908407 + (-6.964114124199));
  y_x := min(max(u, -1.0), 1.0);
  y := 279.9880929731 + y_x*(57.62460693242 + y_x*(13.01062628503 + y_x*(2.495204118689 + y_x*(0.2271055523045 + y_x*((-0.00240765290806) + y_x*(0.01716248992132 + y_x*((-0.1170434104551) + y_x*((-0.09285438840733))))))))) + (57.62460693242 + y_x*(26.02125257006 + y_x*(7.485612356068 + y_x*(0.908422209218 + y_x*((-0.0120382645403) + y_x*(0.1029749395279 + y_x*((-0.8193038731856) + y_x*((-0.7428351072587)))))))))*(u - y_x);
  T := y;
  annotation(Inline = false, smoothOrder = 1, Documentation(info = "<html>Form: y = polynomial of degree 8 in u = scaled ln(p) on [-1, 1] (least-squares Chebyshev fit to CoolProp R1234yf, power basis, Horner), linear extension in u outside the fitted range. Range: saturation temperatures -40 to 80 degC (p = 0.622 to 25.19 bar).</html>"));
end T_sat;
