within HEVCooling.Refrigeration;
model RefrigerationFMU_R1234yf "Refrigeration circuit of the target vehicle with R1234yf, top level of the R1234yf refrigeration FMU"
  extends RefrigerationFMU(
    redeclare package Medium = HEVCooling.Media.R1234yf,
    m_charge_start = 0.77,
    // soak state: saturation properties of R1234yf at the soak temperature, degree-5 fits in
    // t_soak to CoolProp over -40..65 C (ln p within 0.0031 %, rho_l 0.015 %, ln rho_v 0.03 %,
    // h_l 0.0045 %, h_v 0.0049 %)
    p_soak = exp((((((0.002623098614)*t_soak + (-0.01577360115))*t_soak + 0.07857983234)*t_soak + (-0.3448320166))*t_soak + 1.695959876)*t_soak + 12.66311704),
    rho_l_soak = ((((((-2.541874489))*t_soak + (-1.894097611))*t_soak + (-4.880874556))*t_soak + (-19.43523304))*t_soak + (-157.463169))*t_soak + 1176.125298,
    rho_v_soak = exp((((((0.008398933128)*t_soak + (-0.01154998697))*t_soak + 0.086786431)*t_soak + (-0.2699275388))*t_soak + 1.643981466)*t_soak + 2.869818149),
    h_l_soak = (((((238.313245)*t_soak + 191.5748176)*t_soak + 545.6024524)*t_soak + 3932.205334)*t_soak + 65115.27562)*t_soak + 199999.2978,
    h_v_soak = ((((((-367.8840546))*t_soak + (-288.185782))*t_soak + (-1021.941673))*t_soak + (-2119.898707))*t_soak + 32657.23337)*t_soak + 363483.7808);
  annotation (
    experiment(StopTime=1800, Interval=1, Tolerance=1e-6),
    Documentation(info="<html>
<p>The circuit of <a href=\"modelica://HEVCooling.Refrigeration.RefrigerationFMU\">RefrigerationFMU</a>
with the refrigerant R1234yf: the same components and parameters, the R1234yf medium, the
R1234yf saturation properties of the soak start state and a charge of about 90 % of the R134a
mass (lower liquid density). The charge here is nominal: the build sets the value of
<code>python/hevcool/data/refrigeration.toml</code> <code>[start] charge_R1234yf</code>, and the
other parameters of its <code>[parameters]</code>, as the FMU's defaults.</p>
</html>"));
end RefrigerationFMU_R1234yf;
