"""Compressor map of the refrigeration circuit fitted to published data of a variable-speed
R134a scroll compressor (issue 23).

Tried and not adopted: fitted over PR 1.5-5, the map extrapolates to an isentropic efficiency of
0.24 at PR 11 and slowed the max-A/C pull-down to 5094 s against the paper's 4300 s, so the
model keeps the generic map until an automotive e-compressor's data are found
(docs/refrigeration.md, "Compressor map"); ``--write`` would put the fit into the data file.

No map of the target vehicle's 33 cm3 electric compressor and no published map of an automotive
electric scroll compressor (Denso ES27/ES34, Sanden SHS33, ...) were found. The nearest published
data with both isentropic and volumetric efficiency against speed and pressure ratio are those of
a variable-speed hermetic scroll compressor with R134a:

* Cuevas and Lebrun (2009), "Testing and modelling of a variable speed scroll compressor",
  Applied Thermal Engineering 29(2): 469-478, doi:10.1016/j.applthermaleng.2008.03.016. The points
  below are that data set's published regression (isentropic and volumetric efficiency as
  polynomials in speed and pressure ratio, the compressor's motor/inverter efficiency separate, as
  distributed with the AixLib Modelica library, Validation.StaticHeatPumpBoundaries), evaluated
  in the interior of the tested envelope (40-70 Hz, pressure ratio 1.5-5), where the polynomial is
  smooth; outside it (below 35 Hz, above 75 Hz, PR > 5.5) the polynomial turns unphysical and is
  not used.
* Cross-check: Cuevas, Lebrun, Lemort and Winandy (2010), "Characterization of a scroll compressor
  under extended operating conditions", Applied Thermal Engineering 30: 605-615 (R134a, 118 tests):
  best isentropic efficiency 0.72 at a pressure ratio of 2.5-2.6; volumetric efficiency falling
  linearly from almost 1.0 at PR 1.3 to 0.83 at PR 9.7.

The model's map (Components.Compressor) is fitted by least squares:
``eta_is = eta_is_max exp(-a_pi ln(PR/pi_opt)^2 - a_n ((n - n_opt)/n_opt)^2)`` to the isentropic
points (in ln eta) and ``eta_vol = eta_vol_0 (1 - c_vol (PR^(1/kappa_vol) - 1))`` to the
volumetric points (speed-averaged; the model has no speed term), with kappa_vol fixed at 1.1 (c_vol
and kappa_vol are not separable over PR 1.5-5). ``n_opt`` is taken from the fit in relative terms:
the best speed of the tested compressor (about 3300-3600 rpm) is applied to the automotive
compressor as the fitted value itself (it lies near 4000 rpm; a 33 cm3 automotive scroll runs to
8600 rpm, so the speed dependence is the least transferable part).

``python -m hevcool.calibration.compressor`` prints the fit; ``--write`` puts the values into
refrigeration.toml, their only home (the next FMU build makes them the FMUs' defaults).
"""

from __future__ import annotations

import argparse
import math

import numpy as np

from hevcool.calibration import heat_exchangers as hx

# Published regression of Cuevas and Lebrun (2009), evaluated: (speed Hz, PR, eta_is, eta_vol)
POINTS = [
    (40, 1.5, 0.596, 0.975), (40, 2.0, 0.675, 0.947), (40, 2.5, 0.669, 0.922),
    (40, 3.0, 0.627, 0.900), (40, 4.0, 0.560, 0.863), (40, 5.0, 0.540, 0.836),
    (50, 1.5, 0.571, 0.980), (50, 2.0, 0.665, 0.958), (50, 2.5, 0.672, 0.937),
    (50, 3.0, 0.643, 0.919), (50, 4.0, 0.590, 0.886), (50, 5.0, 0.560, 0.861),
    (60, 1.5, 0.568, 0.966), (60, 2.0, 0.663, 0.948), (60, 2.5, 0.673, 0.931),
    (60, 3.0, 0.646, 0.914), (60, 4.0, 0.590, 0.884), (60, 5.0, 0.537, 0.856),
    (70, 1.5, 0.570, 0.954), (70, 2.0, 0.664, 0.938), (70, 2.5, 0.676, 0.922),
    (70, 3.0, 0.651, 0.907), (70, 4.0, 0.595, 0.875), (70, 5.0, 0.527, 0.843),
]
KAPPA_VOL = 1.1
RPM = math.pi / 30


def fit(points=POINTS) -> dict[str, float]:
    from scipy.optimize import least_squares

    a = np.array(points, dtype=float)
    n, PR, eis, evol = a[:, 0] * 60 * RPM, a[:, 1], a[:, 2], a[:, 3]

    def r_is(z):
        e_max, pi_opt, a_pi, n_opt, a_n = z
        return (math.log(e_max) - a_pi * np.log(PR / pi_opt) ** 2 - a_n * ((n - n_opt) / n_opt) ** 2) - np.log(eis)

    s = least_squares(r_is, [0.68, 2.5, 0.2, 55 * 60 * RPM, 0.1],
                      bounds=([0.3, 1.2, 0.0, 100.0, 0.0], [0.95, 6.0, 2.0, 1000.0, 5.0]))
    e_max, pi_opt, a_pi, n_opt, a_n = s.x

    def r_vol(z):
        e0, c = z
        return e0 * (1 - c * (PR ** (1 / KAPPA_VOL) - 1)) - evol

    v = least_squares(r_vol, [0.95, 0.05])
    e0, c = v.x
    pred_is = np.exp(r_is(s.x) + np.log(eis))
    pred_vol = r_vol(v.x) + evol
    return dict(eta_is_max=float(f"{e_max:.4g}"), pi_opt=float(f"{pi_opt:.4g}"), a_pi=float(f"{a_pi:.4g}"),
                n_opt=float(f"{n_opt:.4g}"), a_n=float(f"{a_n:.4g}"), eta_vol_0=float(f"{e0:.4g}"),
                c_vol=float(f"{c:.4g}"), kappa_vol=KAPPA_VOL,
                _rms_is=float(np.sqrt(np.mean((pred_is - eis) ** 2))),
                _max_is=float(np.max(np.abs(pred_is - eis))),
                _rms_vol=float(np.sqrt(np.mean((pred_vol - evol) ** 2))),
                _max_vol=float(np.max(np.abs(pred_vol - evol))))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--write", action="store_true", help="write the fitted values into refrigeration.toml")
    args = ap.parse_args(argv)
    r = fit()
    for k, v in r.items():
        print(f"{k} = {v:.5g}" + (f"  ({v / RPM:.0f} rpm)" if k == "n_opt" else ""))
    if args.write:
        values = {k: v for k, v in r.items() if not k.startswith("_")}
        text = hx.TOML_PATH.read_text(encoding="utf-8")
        hx.TOML_PATH.write_text(hx.set_toml_values(text, values), encoding="utf-8")
        print(f"written to {hx.TOML_PATH}; the FMUs that use it are rebuilt with these defaults: make build-fmus")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
