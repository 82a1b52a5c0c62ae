"""Heat-exchanger geometry, rating-point calibration (eq. 11) and start state of the refrigeration FMU.

Run ``python -m hevcool.calibration.heat_exchangers`` (from the repository root's venv). The command

1. reads ``python/hevcool/data/refrigeration.toml``: geometry assumptions (``[geometry.*]``), rating
   conditions (``[calibration.rating.*]``), the soak state (``[start]``) and every parameter of
   ``HEVCooling.Refrigeration.RefrigerationFMU`` with its source (``[parameters.*]``);
2. derives the areas, flow sections, hydraulic diameters, volumes and wall heat capacities from the
   geometry (the derivation is written out in ``docs/refrigeration.md``);
3. calibrates the air-side ``C1``, ``C2`` of ``Nu = C1 Re^C2 Pr^(1/3)`` (eq. 11) of the condenser and
   the evaporator by a linear regression of ``ln(Nu/Pr^n)`` on ``ln(Re)`` over characterisation
   points, and the correction factor ``k`` (eq. 12) of the chiller's refrigerant-side flow-boiling
   coefficient (Yan and Lin 1999) at its rating point. The component models used here are the steady states of the Modelica components
   (three cells, same correlations and offsets, CoolProp properties, scipy root finding);
4. writes the derived and calibrated values into the TOML file, their only home (``value = ...``
   of the parameters, ``[calibration.characterisation.*]``, ``[calibration.result.*]`` and the
   rating rig's boundaries ``[calibration.rig]``). The FMU build makes the file's values the
   defaults of the refrigeration FMUs (``RefrigerationFMU``, its R1234yf variant,
   ``Validation.RatingPoints`` and the circuit of both thermal-system FMUs;
   :mod:`hevcool.fmu_builder.defaults`), and the file is part of their rebuild hash.

``--check`` computes everything without writing, compares it with the TOML file, checks that the
built FMUs carry the file's values as their defaults, and runs the Modelica rating rigs (FMU
``RefrigerationRating``): each heat exchanger must deliver its rated capacity within 5 %. Exit
status 1 on a mismatch.

``--report`` runs the transient of the paper's Figures 9-12 through the refrigeration FMU and writes
``docs/figures/refrigeration_transient.png``; ``--bench`` prints the wall time of 1800 x 1 s with
compressor and valve switching.
"""

from __future__ import annotations

import argparse
import math
import re
import sys
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[3]
TOML_PATH = REPO / "python" / "hevcool" / "data" / "refrigeration.toml"
#: the FMUs whose defaults come from refrigeration.toml
FMUS = ("Refrigeration", "Refrigeration_R1234yf", "RefrigerationRating", "ThermalSystem", "ThermalSystem_R1234yf")
FIGURE_PATH = REPO / "docs" / "figures" / "refrigeration_transient.png"

RHO_AL = 2700.0  # kg/m3, aluminium
CP_AL = 900.0  # J/(kg K)
P_ATM = 101325.0
H_FG = 2.501e6  # J/kg, as the Modelica components
N_AIR = 1.0 / 3.0
# offsets and blends, as the Modelica defaults
M_FLOW_SMALL = 1e-3
CELL_M_FLOW_SMALL = 1e-5
DX_BLEND = 0.1
DX_SMALL = 1e-4
M_AIR_SMALL_EVAP = 0.005
M_AIR_SMALL_COND = 0.01
M_CLNT_SMALL = 1e-4
DT_SMALL_CHIL = 0.1


def load_toml(path: Path = TOML_PATH) -> dict:
    with open(path, "rb") as f:
        return tomllib.load(f)


def parameter_values(toml: dict) -> dict[str, float]:
    return {k: float(v["value"]) for k, v in toml["parameters"].items()}


# --- geometry -------------------------------------------------------------------------------------


def _fin_tube_air_side(g: dict, n_across: int, L_t: float):
    """Louvered-fin flat-tube core: fin height, fin and tube areas, air-side area, free-flow ratio,
    face area, minimum free-flow area and hydraulic diameter, for ``n_across`` tubes of length
    ``L_t`` across the face."""
    W, H, D = g["width"], g["height"], g["depth"]
    p_t, t_t, p_f, t_f = g["tube_pitch"], g["tube_thickness"], g["fin_pitch"], g["fin_thickness"]
    h_fin = p_t - t_t
    A_fin = (n_across + 1) * 2 * h_fin * D * (L_t / p_f)
    A_tube = n_across * 2 * D * L_t * (1 - t_f / p_f)
    A_air = A_fin + A_tube
    sigma = (1 - t_t / p_t) * (1 - t_f / p_f)
    A_face = W * H
    A_min = sigma * A_face
    return h_fin, A_fin, A_tube, A_air, sigma, A_face, A_min, 4 * A_min * D / A_air


def _refrigerant_side(g: dict, n_tubes: int, L_t: float):
    """Hydraulic diameter of the rectangular ports and refrigerant-side area of ``n_tubes`` tubes."""
    a, b, n_p = g["port_width"], g["port_height"], g["ports_per_tube"]
    return 2 * a * b / (a + b), n_tubes * n_p * 2 * (a + b) * L_t


def evaporator_geometry(g: dict) -> dict[str, float]:
    """Areas, sections, diameters, volume and wall capacity of the evaporator (docs/refrigeration.md)."""
    W, H, D = g["width"], g["height"], g["depth"]
    t_t, t_f = g["tube_thickness"], g["fin_thickness"]
    L_t = H  # tubes vertical
    n_row = math.floor(W / g["tube_pitch"])  # tubes per row
    n_tubes = n_row * g["tube_rows"]
    h_fin, A_fin, A_tube, A_air, sigma, A_face, A_min, D_h_air = _fin_tube_air_side(g, n_row, L_t)
    a, b, n_p = g["port_width"], g["port_height"], g["ports_per_tube"]
    D_h_ref, A_ref = _refrigerant_side(g, n_tubes, L_t)
    A_flow = n_tubes / g["passes"] * n_p * a * b
    V_tubes = n_tubes * n_p * a * b * L_t
    V_tanks = g["tank_count"] * math.pi / 4 * g["tank_diameter"] ** 2 * W
    w_tube = (D - (g["tube_rows"] - 1) * g["row_gap"]) / g["tube_rows"]
    m_fin = A_fin / 2 * t_f * RHO_AL
    m_tube = n_tubes * (w_tube * t_t - n_p * a * b) * L_t * RHO_AL
    m = m_fin + m_tube + g["tank_mass"]
    return dict(A_air_evap=A_air, A_min_air_evap=A_min, D_h_air_evap=D_h_air, A_ref_evap=A_ref,
                A_flow_evap=A_flow, D_h_ref_evap=D_h_ref, V_evap=V_tubes + V_tanks,
                C_wall_evap=m * CP_AL,
                _info=dict(tubes=n_tubes, tubes_per_row=n_row, fin_height=h_fin, A_fin=A_fin,
                           A_tube=A_tube, sigma=sigma, A_face=A_face, mass=m, m_fin=m_fin,
                           m_tube=m_tube, V_tubes=V_tubes, V_tanks=V_tanks,
                           area_density=A_air / (W * H * D)))


def condenser_geometry(g: dict) -> dict[str, float]:
    W, H, D = g["width"], g["height"], g["depth"]
    t_t, t_f = g["tube_thickness"], g["fin_thickness"]
    L_t = W  # tubes horizontal
    n_tubes = math.floor(H / g["tube_pitch"])
    f_sub = g["subcooler_share"]
    n_sub = round(f_sub * n_tubes)
    n_cond = n_tubes - n_sub
    h_fin, A_fin, A_tube, A_air, sigma, A_face, A_min, D_h_air = _fin_tube_air_side(g, n_tubes, L_t)
    a, b, n_p = g["port_width"], g["port_height"], g["ports_per_tube"]
    D_h_ref, A_ref = _refrigerant_side(g, n_tubes, L_t)
    A_flow_cond = n_cond / g["passes_condensing"] * n_p * a * b
    A_flow_sub = n_sub / g["passes_subcooler"] * n_p * a * b
    V_tube = n_p * a * b * L_t
    V_headers = g["header_count"] * math.pi / 4 * g["header_diameter"] ** 2 * H
    V_dis = math.pi / 4 * g["discharge_line_diameter"] ** 2 * g["discharge_line_length"]
    share = n_sub / n_tubes
    V_cond = n_cond * V_tube + (1 - share) * V_headers + V_dis
    V_sub = n_sub * V_tube + share * V_headers
    m_fin = A_fin / 2 * t_f * RHO_AL
    m_tube = n_tubes * (D * t_t - n_p * a * b) * L_t * RHO_AL
    m = m_fin + m_tube + g["header_mass"]
    return dict(A_air_cond=A_air, A_min_air_cond=A_min, D_h_air_cond=D_h_air, A_ref_cond=A_ref,
                A_flow_cond=A_flow_cond, A_flow_sub=A_flow_sub, D_h_ref_cond=D_h_ref,
                V_cond=V_cond, V_sub=V_sub, V_rec=g["receiver_volume"], C_wall_cond=m * CP_AL,
                f_sub=share, A_face_cond=A_face,
                _info=dict(tubes=n_tubes, tubes_subcooler=n_sub, fin_height=h_fin, A_fin=A_fin,
                           A_tube=A_tube, sigma=sigma, mass=m, m_fin=m_fin, m_tube=m_tube,
                           V_headers=V_headers, V_discharge_line=V_dis,
                           area_density=A_air / (W * H * D)))


def chiller_geometry(g: dict) -> dict[str, float]:
    n_plates = math.floor((g["stack_height"] - 2 * g["cover_thickness"]) / g["plate_pitch"])
    n_channels = n_plates - 1
    per_side = n_channels // 2
    L_eff = g["plate_length"] - 2 * g["port_length"]
    A_plate = L_eff * g["plate_width"] * g["enlargement"]
    A = (n_plates - 2) * A_plate
    gap = g["plate_pitch"] - g["plate_thickness"]
    D_h = 2 * gap / g["enlargement"]
    A_flow = per_side * gap * g["plate_width"]
    V = per_side * gap * g["plate_width"] * g["plate_length"] + g["port_volume"]
    return dict(A_chil=A, A_flow_ref_chil=A_flow, D_h_ref_chil=D_h, A_flow_clnt_chil=A_flow,
                D_h_clnt_chil=D_h, V_chil=V, C_wall_chil=g["mass"] * g["specific_heat"],
                _info=dict(plates=n_plates, channels_per_side=per_side, A_plate=A_plate, gap=gap))


def ihx_geometry(g: dict) -> dict[str, float]:
    L = g["length"]
    A_hot = 4 * g["hot_flow_area"] / g["hot_hydraulic_diameter"] * L
    A_cold = 4 * g["cold_flow_area"] / g["cold_hydraulic_diameter"] * L
    V_ll = math.pi / 4 * g["liquid_line_diameter"] ** 2 * g["liquid_line_length"] + g["hot_flow_area"] * L
    V_sl = (math.pi / 4 * g["suction_line_diameter"] ** 2 * g["suction_line_length"]
            + g["cold_flow_area"] * L + g["branch_outlet_volume"])
    return dict(A_hot_ihx=A_hot, A_flow_hot_ihx=g["hot_flow_area"], D_h_hot_ihx=g["hot_hydraulic_diameter"],
                A_cold_ihx=A_cold, A_flow_cold_ihx=g["cold_flow_area"],
                D_h_cold_ihx=g["cold_hydraulic_diameter"], V_liquid_line=V_ll, V_suction_line=V_sl,
                _info={})


def derived_geometry(toml: dict) -> dict[str, float]:
    out = {}
    for f, key in ((evaporator_geometry, "evaporator"), (condenser_geometry, "condenser"),
                   (chiller_geometry, "chiller"), (ihx_geometry, "ihx")):
        d = f(toml["geometry"][key])
        d.pop("_info")
        out.update(d)
    return out


# --- properties and correlations (as the Modelica functions) ----------------------------------------


class Refrigerant:
    """CoolProp properties of one refrigerant, with the saturation set used by the components."""

    def __init__(self, fluid: str = "R134a"):
        import CoolProp.CoolProp as CP

        self.CP, self.fluid = CP, fluid

    def __call__(self, out, a, va, b, vb):
        return self.CP.PropsSI(out, a, va, b, vb, self.fluid)

    def sat(self, p: float) -> dict[str, float]:
        f = self
        return dict(
            T_sat=f("T", "P", p, "Q", 0), h_l=f("H", "P", p, "Q", 0), h_v=f("H", "P", p, "Q", 1),
            rho_l=f("D", "P", p, "Q", 0), rho_v=f("D", "P", p, "Q", 1),
            mu_l=f("V", "P", p, "Q", 0), mu_v=f("V", "P", p, "Q", 1),
            lambda_l=f("L", "P", p, "Q", 0), lambda_v=f("L", "P", p, "Q", 1),
            cp_l=f("C", "P", p, "Q", 0), cp_v=f("C", "P", p, "Q", 1))

    def T_ph(self, p, h):
        """Temperature; beyond 230 K and 450 K (outside every operating state) continued linearly in h."""
        h_max = self("H", "P", p, "T", 450.0)
        if h > h_max:
            return 450.0 + (h - h_max) / self("C", "P", p, "T", 450.0)
        h_min = self("H", "P", p, "T", 230.0)
        if h < h_min:
            return 230.0 + (h - h_min) / self("C", "P", p, "T", 230.0)
        return self("T", "P", p, "H", h)

    def h_pT(self, p, T):
        return self("H", "P", p, "T", T)

    def rho_ph(self, p, h):
        return self("D", "P", p, "H", h)


def smooth_max(a, b, eps):
    return 0.5 * (a + b + math.sqrt((a - b) ** 2 + eps * eps))


def smoothstep01(t):
    t = min(max(t, 0.0), 1.0)
    return t * t * (3 - 2 * t)


def refrigerant_htc(m_flow, x, A_flow, D_h, s, C1, C2, n, m_small=M_FLOW_SMALL, dx=DX_BLEND):
    """BaseClasses.refrigerantHTC."""
    G = math.sqrt(m_flow * m_flow + m_small * m_small) / A_flow
    Pr_l = s["cp_l"] * s["mu_l"] / s["lambda_l"]
    Pr_v = s["cp_v"] * s["mu_v"] / s["lambda_v"]
    Re_l = G * D_h / s["mu_l"]
    Re_v = G * D_h / s["mu_v"]
    xc = min(max(x, 0.0), 1.0)
    Re_tp = Re_l * (1 - xc + xc * math.sqrt(s["rho_l"] / s["rho_v"]))
    a_l = C1 * Re_l**C2 * Pr_l**n * s["lambda_l"] / D_h
    a_v = C1 * Re_v**C2 * Pr_v**n * s["lambda_v"] / D_h
    a_tp = C1 * Re_tp**C2 * Pr_l**n * s["lambda_l"] / D_h
    w1 = smoothstep01(x / dx + 0.5)
    w2 = smoothstep01((x - 1) / dx + 0.5)
    return (1 - w1) * a_l + (w1 - w2) * a_tp + w2 * a_v


def plate_evaporation_htc(m_flow, x, dT_wall, A_flow, D_h, s, k, n=0.3, m_small=M_FLOW_SMALL, dx=DX_BLEND,
                          dT_small=DT_SMALL_CHIL):
    """BaseClasses.plateEvaporationHTC: Yan-Lin flow boiling written in the wall superheat,
    Dittus-Boelter single phase."""
    G = math.sqrt(m_flow * m_flow + m_small * m_small) / A_flow
    Pr_l = s["cp_l"] * s["mu_l"] / s["lambda_l"]
    Pr_v = s["cp_v"] * s["mu_v"] / s["lambda_v"]
    Re_l = G * D_h / s["mu_l"]
    Re_v = G * D_h / s["mu_v"]
    a_l = 0.023 * Re_l**0.8 * Pr_l**n * s["lambda_l"] / D_h
    a_v = 0.023 * Re_v**0.8 * Pr_v**n * s["lambda_v"] / D_h
    xc = min(max(x, 0.0), 1.0)
    E = 1 - xc + xc * math.sqrt(s["rho_l"] / s["rho_v"])
    F = k * 1.926 * s["lambda_l"] / D_h * Pr_l ** (1 / 3) * Re_l**0.5 * E * (G * E * (s["h_v"] - s["h_l"])) ** -0.3
    dT_plus = 0.5 * (dT_wall + math.sqrt(dT_wall * dT_wall + dT_small * dT_small))
    a_tp = F ** (1 / 0.7) * dT_plus ** (0.3 / 0.7)
    w1 = smoothstep01(x / dx + 0.5)
    w2 = smoothstep01((x - 1) / dx + 0.5)
    return (1 - w1) * a_l + (w1 - w2) * a_tp + w2 * a_v


def air_properties(T):
    """BaseClasses.airHTC: mu, lambda, Pr of air (Incropera Table A.4, linear)."""
    return 1.846e-5 + 4.86e-8 * (T - 300.0), 0.0263 + 7.7e-5 * (T - 300.0), 0.707 - 2.0e-4 * (T - 300.0)


def air_reynolds(m_flow, T, A_min, D_h):
    mu, _, _ = air_properties(T)
    return m_flow * D_h / (A_min * mu)


def air_htc(m_flow, T, A_min, D_h, C1, C2, n=N_AIR):
    mu, lam, Pr = air_properties(T)
    Re = m_flow * D_h / (A_min * mu)
    return C1 * Re**C2 * Pr**n * lam / D_h


def water_saturation_pressure(T):
    import CoolProp.CoolProp as CP

    return CP.PropsSI("P", "T", max(T, 273.16), "Q", 0, "Water")


def X_sat(p, T):
    pws = water_saturation_pressure(T)
    return 0.621945 * pws / max(p - pws, 1000.0)


def X_from_rh(p, T, phi):
    pw = phi * water_saturation_pressure(T)
    return 0.621945 * pw / (p - pw)


def coolant_props(T, P):
    cp = P["cp_clnt_ref"] + P["dcp_dT_clnt"] * (T - 298.15)
    mu = math.exp(P["A_mu_clnt"] + P["B_mu_clnt"] / T)
    return cp, mu, P["lambda_clnt"]


# --- steady states of the Modelica components --------------------------------------------------------


@dataclass
class Cell:
    h: float
    T_w: float
    T_r: float
    Q: float


def _brentq(f, a, b, **kw):
    from scipy.optimize import brentq

    return brentq(f, a, b, xtol=1e-9, rtol=1e-12, maxiter=200, **kw)


def _upwind(m):
    return 0.5 * (m + math.sqrt(m * m + CELL_M_FLOW_SMALL**2))


def evaporator_steady(ref: Refrigerant, P: dict, p, h_in, m_ref, m_air, T_air, X_air,
                      alpha_air=None, C1=None, C2=None):
    """Steady state of Components.Evaporator; returns capacities and cell states."""
    s = ref.sat(p)
    C1 = P["C1_air_evap"] if C1 is None else C1
    C2 = P["C2_air_evap"] if C2 is None else C2
    m_a = math.sqrt(m_air * m_air + M_AIR_SMALL_EVAP**2)
    cp_a = 1006.0 + 1860.0 * X_air
    if alpha_air is None:
        alpha_air = air_htc(m_a, T_air, P["A_min_air_evap"], P["D_h_air_evap"], C1, C2)
    eps = 1 - math.exp(-alpha_air * P["A_air_evap"] / (m_a * cp_a))
    hlv = s["h_v"] - s["h_l"]

    def a_of(h):
        return refrigerant_htc(m_ref, (h - s["h_l"]) / hlv, P["A_flow_evap"], P["D_h_ref_evap"], s,
                               0.023, 0.8, 0.3)

    cells, h_prev, Q_s, m_w_tot = [], h_in, 0.0, 0.0
    a_prev = a_of(h_in)
    for _ in range(3):
        def air(Tw):
            qs = eps * m_a / 3 * cp_a * (T_air - Tw)
            mw = eps * m_a / 3 * smooth_max(X_air - X_sat(P_ATM, Tw), 0.0, DX_SMALL)
            return qs, mw, qs + mw * H_FG

        def resid(Tw, h_prev=h_prev, a_prev=a_prev):
            q = air(Tw)[2]
            h = h_prev + q / _upwind(m_ref)
            return 0.5 * (a_prev + a_of(h)) * P["A_ref_evap"] / 3 * (Tw - ref.T_ph(p, h)) - q

        Tw = _brentq(resid, s["T_sat"] - 1.0, T_air)
        qs, mw, q = air(Tw)
        h = h_prev + q / _upwind(m_ref)
        cells.append(Cell(h, Tw, ref.T_ph(p, h), q))
        Q_s += qs
        m_w_tot += mw
        h_prev, a_prev = h, a_of(h)
    h_out = cells[-1].h
    return dict(Q=Q_s + m_w_tot * H_FG, Q_sens=Q_s, Q_lat=m_w_tot * H_FG, h_out=h_out,
                SH=cells[-1].T_r - s["T_sat"], SH_ctrl=(h_out - s["h_v"]) / s["cp_v"],
                T_air_out=T_air - Q_s / (m_a * cp_a), X_air_out=X_air - m_w_tot / m_a,
                alpha_air=alpha_air, cells=cells, m_ref=m_ref, sat=s)


def sh_ctrl_target(SH_set, SH_min=-5.0, width=1.0):
    """Enthalpy superheat at which the TXV's PI is at rest: smoothMax(SH, SH_min, width) = SH_set."""
    return _brentq(lambda a: smooth_max(a, SH_min, width) - SH_set, SH_set - 5, SH_set + 5)


def superheat_controlled(model, target, m_guess=0.05):
    """The refrigerant flow at which ``model(m)['SH_ctrl']`` equals ``target`` (the TXV at rest)."""
    f = lambda m: model(m)["SH_ctrl"] - target  # noqa: E731 - decreasing in m
    lo, hi = m_guess, m_guess
    while f(lo) < 0:
        lo /= 1.5
    while f(hi) > 0:
        hi *= 1.5
    return model(_brentq(f, lo, hi))


def chiller_steady(ref: Refrigerant, P: dict, p, h_in, m_ref, m_clnt, T_clnt, k=None):
    from scipy.optimize import root

    s = ref.sat(p)
    k = P["k_ref_chil"] if k is None else k
    hlv = s["h_v"] - s["h_l"]
    m_c = math.sqrt(m_clnt * m_clnt + M_CLNT_SMALL**2)
    cp_c, mu_c, lam_c = coolant_props(T_clnt, P)
    Re_c = m_c * P["D_h_clnt_chil"] / (P["A_flow_clnt_chil"] * mu_c)
    Pr_c = cp_c * mu_c / lam_c
    alpha_c = P["C1_clnt_chil"] * Re_c ** P["C2_clnt_chil"] * Pr_c**0.4 * lam_c / P["D_h_clnt_chil"]
    eps_c = 1 - math.exp(-alpha_c * P["A_chil"] / 3 / (m_c * cp_c))

    def a_of(h, dT):
        return plate_evaporation_htc(m_ref, (h - s["h_l"]) / hlv, dT, P["A_flow_ref_chil"], P["D_h_ref_chil"],
                                     s, k)

    def march(Tw):
        Tc, Qc = T_clnt, [0.0] * 3
        for i in (2, 1, 0):
            To = Tc - eps_c * (Tc - Tw[i])
            Qc[i] = m_c * cp_c * (Tc - To)
            Tc = To
        hs, h = [], h_in
        for i in range(3):
            h = h + Qc[i] / _upwind(m_ref)
            hs.append(h)
        return Qc, hs, Tc

    def resid(Tw):
        Qc, hs, _ = march(Tw)
        h_cell_in = [h_in] + hs[:-1]
        out = []
        for i in range(3):
            dT = Tw[i] - ref.T_ph(p, hs[i])
            alpha = 0.5 * (a_of(h_cell_in[i], dT) + a_of(hs[i], dT))
            out.append(alpha * P["A_chil"] / 3 * dT - Qc[i])
        return out

    guess = [0.5 * (s["T_sat"] + T_clnt)] * 3
    sol = root(resid, guess, method="hybr", options=dict(xtol=1e-12))
    if not sol.success:
        raise RuntimeError(f"chiller steady state: {sol.message}")
    Qc, hs, Tc_out = march(sol.x)
    return dict(Q=sum(Qc), h_out=hs[-1], SH=ref.T_ph(p, hs[-1]) - s["T_sat"],
                SH_ctrl=(hs[-1] - s["h_v"]) / s["cp_v"], T_clnt_out=Tc_out, alpha_clnt=alpha_c,
                T_w=list(sol.x), m_ref=m_ref)


def condenser_steady(ref: Refrigerant, P: dict, p, h_in, m_ref, m_air, T_air, alpha_air=None,
                     C1=None, C2=None):
    s = ref.sat(p)
    C1 = P["C1_air_cond"] if C1 is None else C1
    C2 = P["C2_air_cond"] if C2 is None else C2
    f_sub = P["f_sub"]
    m_a = math.sqrt(m_air * m_air + M_AIR_SMALL_COND**2)
    cp_a = 1006.0
    if alpha_air is None:
        alpha_air = air_htc(m_a, T_air, P["A_min_air_cond"], P["D_h_air_cond"], C1, C2)
    eps = 1 - math.exp(-alpha_air * P["A_air_cond"] / (m_a * cp_a))
    hlv = s["h_v"] - s["h_l"]

    def a_of(h, A_flow):
        return refrigerant_htc(m_ref, (h - s["h_l"]) / hlv, A_flow, P["D_h_ref_cond"], s, 0.023, 0.8, 0.4)

    shares = [(1 - f_sub) / 2, (1 - f_sub) / 2, f_sub]
    flows = [P["A_flow_cond"], P["A_flow_cond"], P["A_flow_sub"]]
    cells, h_prev, Q = [], h_in, 0.0
    for i in range(3):
        share, A_flow = shares[i], flows[i]
        a_prev = a_of(h_prev, A_flow)  # cell 3: the receiver passes h_2 (steady state)

        def resid(Tw, h_prev=h_prev, a_prev=a_prev, share=share, A_flow=A_flow):
            q = eps * m_a * share * cp_a * (Tw - T_air)
            h = h_prev - q / _upwind(m_ref)
            return 0.5 * (a_prev + a_of(h, A_flow)) * P["A_ref_cond"] * share * (ref.T_ph(p, h) - Tw) - q

        Tw = _brentq(resid, T_air, ref.T_ph(p, h_prev))
        q = eps * m_a * share * cp_a * (Tw - T_air)
        h = h_prev - q / _upwind(m_ref)
        cells.append(Cell(h, Tw, ref.T_ph(p, h), q))
        Q += q
        h_prev = h
    return dict(Q=Q, h_out=h_prev, SC=s["T_sat"] - cells[-1].T_r, T_air_out=T_air + Q / (m_a * cp_a),
                alpha_air=alpha_air, cells=cells, m_ref=m_ref, sat=s)


# --- rating points -----------------------------------------------------------------------------------


def rating_inputs(toml: dict, ref: Refrigerant | None = None, P: dict | None = None) -> dict[str, dict]:
    """Boundary conditions of the three rating rigs, in the units of the models."""
    ref = ref or Refrigerant()
    r = toml["calibration"]["rating"]
    P = P or parameter_values(toml)
    e, c, ch = r["evaporator"], r["condenser"], r["chiller"]
    evap = dict(p=e["evaporating_pressure"], h_in=ref.h_pT(e["inlet_pressure"], e["inlet_temperature"]),
                m_air=e["air_mass_flow"], T_air=e["air_temperature"],
                X_air=X_from_rh(e["air_pressure"], e["air_temperature"], e["air_relative_humidity"]),
                p_in=e["inlet_pressure"], Q=e["capacity"], SH=e["superheat"])
    p = c["condensing_pressure"]
    h_in = ref.h_pT(p, c["inlet_temperature"])
    h_out = ref.h_pT(p, ref.sat(p)["T_sat"] - c["subcooling"])
    rho_air = c["air_pressure"] / (287.05 * c["air_temperature"])
    cond = dict(p=p, h_in=h_in, m_ref=c["capacity"] / (h_in - h_out),
                m_air=rho_air * P["A_face_cond"] * c["air_face_velocity"], T_air=c["air_temperature"],
                Q=c["capacity"])
    chil = dict(p=ch["evaporating_pressure"], h_in=ref.h_pT(ch["inlet_pressure"], ch["inlet_temperature"]),
                m_clnt=ch["coolant_mass_flow"], T_clnt=ch["coolant_temperature"],
                p_in=ch["inlet_pressure"], Q=ch["capacity"], SH=ch["superheat"])
    return dict(evaporator=evap, condenser=cond, chiller=chil)


def evaporator_at(ref, P, b, m_air=None, **kw):
    target = sh_ctrl_target(b["SH"])
    m_air = b["m_air"] if m_air is None else m_air
    return superheat_controlled(
        lambda m: evaporator_steady(ref, P, b["p"], b["h_in"], m, m_air, b["T_air"], b["X_air"], **kw), target)


def chiller_at(ref, P, b, **kw):
    target = sh_ctrl_target(b["SH"])
    return superheat_controlled(
        lambda m: chiller_steady(ref, P, b["p"], b["h_in"], m, b["m_clnt"], b["T_clnt"], **kw), target,
        m_guess=0.02)


def condenser_at(ref, P, b, m_air=None, **kw):
    m_air = b["m_air"] if m_air is None else m_air
    return condenser_steady(ref, P, b["p"], b["h_in"], b["m_ref"], m_air, b["T_air"], **kw)


# --- calibration --------------------------------------------------------------------------------------


def _air_side(kind, P):
    if kind == "evaporator":
        return P["A_min_air_evap"], P["D_h_air_evap"], M_AIR_SMALL_EVAP, evaporator_at
    return P["A_min_air_cond"], P["D_h_air_cond"], M_AIR_SMALL_COND, condenser_at


def calibrate_air_side(kind: str, toml: dict, P: dict, ref: Refrigerant, verbose=False) -> dict:
    """C1, C2 of eq. 11 by regression in log space over the characterisation points."""
    b = rating_inputs(toml, ref, P)[kind]
    cal = toml["calibration"]
    A_min, D_h, m_small, at = _air_side(kind, P)
    T = b["T_air"]
    mu, lam, Pr = air_properties(T)
    factors = [float(f) for f in cal["flow_factors"]]
    expo = float(cal["Re_exponent_characterisation"])
    flows = [f * b["m_air"] for f in factors]
    m_eff = [math.sqrt(m * m + m_small * m_small) for m in flows]
    Re = [air_reynolds(m, T, A_min, D_h) for m in m_eff]
    # characterisation capacities (synthetic, see [calibration] characterisation)
    points = toml["calibration"].get("characterisation", {}).get(kind, {})
    if points.get("measured", False):
        Q_points = [float(q) for q in points["capacity"]]
    else:
        def Q_shape(C1):
            return at(ref, P, b, C1=C1, C2=expo)["Q"]

        C1_shape = _brentq(lambda c: Q_shape(c) - b["Q"], 0.01, 5.0)
        Q_points = [at(ref, P, b, m_air=m, C1=C1_shape, C2=expo)["Q"] for m in flows]
    # invert each point for the air-side coefficient, then Nu
    Nu = []
    for m, Q in zip(flows, Q_points):
        alpha = _brentq(lambda a: at(ref, P, b, m_air=m, alpha_air=a)["Q"] - Q, 5.0, 2000.0)
        Nu.append(alpha * D_h / lam)
    y = np.log(np.array(Nu) / Pr**N_AIR)
    X = np.vstack([np.ones(len(Re)), np.log(Re)]).T
    (lnC1, C2), *_ = np.linalg.lstsq(X, y, rcond=None)
    C1 = float(math.exp(lnC1))
    C1, C2 = float(f"{C1:.5g}"), float(f"{C2:.5g}")
    Q_rated_model = at(ref, P, b, C1=C1, C2=C2)["Q"]
    res = dict(C1=C1, C2=C2, flow_factors=factors, air_mass_flow=flows, Re=Re, Nu=Nu, capacity=Q_points,
               capacity_model=[at(ref, P, b, m_air=m, C1=C1, C2=C2)["Q"] for m in flows],
               Q_rated=b["Q"], Q_rated_model=Q_rated_model,
               alpha_rated=air_htc(math.sqrt(b["m_air"] ** 2 + m_small**2), T, A_min, D_h, C1, C2))
    if verbose:
        print(f"{kind}: C1 = {C1:.5g}, C2 = {C2:.5g}; rated {b['Q']:.0f} W, model {Q_rated_model:.1f} W")
    return res


def calibrate_chiller(toml: dict, P: dict, ref: Refrigerant, verbose=False) -> dict:
    """The effective heat-transfer area A_chil at the rating point (issue 23): Yan and Lin's boiling
    coefficient is kept as published (k_ref_chil = 1, from the TOML, not calibrated) and the area
    (the plate geometry of the target chiller is not published) is found by root finding."""
    b = rating_inputs(toml, ref, P)["chiller"]
    A_geo = P["A_chil"]

    def Q(f):
        return chiller_at(ref, {**P, "A_chil": f * A_geo}, b)["Q"]

    f = _brentq(lambda c: Q(c) - b["Q"], 0.1, 20.0)
    A = _round(f * A_geo)
    r = chiller_at(ref, {**P, "A_chil": A}, b)
    if verbose:
        print(f"chiller: A = {A:.6g} m2 = {A / A_geo:.4g} x geometry ({A_geo:.6g} m2), k_ref = {P['k_ref_chil']:g} "
              f"(Yan-Lin flow boiling as published); rated {b['Q']:.0f} W, model {r['Q']:.1f} W")
    return dict(A=A, A_geometry=A_geo, area_factor=float(f"{A / A_geo:.5g}"), k=P["k_ref_chil"], Q_rated=b["Q"],
                Q_rated_model=r["Q"], m_ref=r["m_ref"], T_clnt_out=r["T_clnt_out"], alpha_clnt=r["alpha_clnt"])


def rating_modelica_values(toml: dict, P: dict, ref: Refrigerant | None = None) -> tuple[dict, dict]:
    """Parameters and input start values of Validation.RatingPoints (the rating boundaries)."""
    ref = ref or Refrigerant()
    b = rating_inputs(toml, ref, P)
    e, c, ch = b["evaporator"], b["condenser"], b["chiller"]
    params = dict(p_evap_rating=e["p"], p_in_evap_rating=e["p_in"], h_in_evap_rating=_round(e["h_in"]),
                  p_cond_rating=c["p"], h_in_cond_rating=_round(c["h_in"]),
                  m_flow_cond_rating=_round(c["m_ref"]), p_chil_rating=ch["p"],
                  p_in_chil_rating=ch["p_in"], h_in_chil_rating=_round(ch["h_in"]))
    inputs = dict(m_flow_air_evap=e["m_air"], T_air_evap=e["T_air"], X_air_evap=_round(e["X_air"]),
                  m_flow_air_cond=_round(c["m_air"]), T_air_cond=c["T_air"], m_flow_clnt=ch["m_clnt"],
                  T_clnt_in=ch["T_clnt"])
    return params, inputs


# --- start state ---------------------------------------------------------------------------------------


def start_parameters(T_soak: float, charge: float, P: dict | None = None, fluid: str = "R134a") -> dict:
    """FMU parameters of the refrigerant at rest at ``T_soak`` with total mass ``charge``.

    Both sides at the saturation pressure; vapour in the first condenser cell and the suction line,
    one common quality elsewhere (so that the masses add up to the charge).
    """
    ref = Refrigerant(fluid)
    P = P or parameter_values(load_toml())
    p = ref("P", "T", T_soak, "Q", 0)
    h_v = ref("H", "T", T_soak, "Q", 1)
    rho_v = ref("D", "T", T_soak, "Q", 1)
    V_dis = P["V_cond"] / 2
    V_hi = P["V_cond"] / 2 + P["V_sub"] + P["V_rec"] + P["V_liquid_line"]
    V_lo = P["V_evap"] + P["V_chil"] + 2 * P["V_txv"]
    V_suc = P["V_suction_line"]

    def mass(x):
        return (V_dis + V_suc) * rho_v + (V_hi + V_lo) * ref("D", "T", T_soak, "Q", x)

    if not mass(0.999) < charge < mass(0.0):
        raise ValueError(f"charge {charge} kg does not fit the volumes at {T_soak} K")
    x = _brentq(lambda x: mass(x) - charge, 0.0, 0.999)
    rho = ref("D", "T", T_soak, "Q", x)
    h = ref("H", "T", T_soak, "Q", x)
    return dict(M_hi_start=V_dis * rho_v + V_hi * rho, M_lo_start=V_suc * rho_v + V_lo * rho,
                p_hi_start=p, p_lo_start=p, h_dis_start=h_v, h_hi_start=h, h_lo_start=h,
                h_suc_start=h_v, T_wall_start=T_soak)


# --- files ---------------------------------------------------------------------------------------------


def _round(v: float) -> float:
    return float(f"{v:.6g}")


def compute(toml: dict, verbose=True) -> tuple[dict, dict]:
    """Derived and calibrated parameter values, and the calibration record."""
    ref = Refrigerant()
    P = parameter_values(toml)
    geo = {k: _round(v) for k, v in derived_geometry(toml).items()}
    P.update(geo)
    record = {}
    for kind in ("evaporator", "condenser"):
        r = calibrate_air_side(kind, toml, P, ref, verbose)
        suffix = "evap" if kind == "evaporator" else "cond"
        P[f"C1_air_{suffix}"], P[f"C2_air_{suffix}"] = r["C1"], r["C2"]
        record[kind] = r
    r = calibrate_chiller(toml, P, ref, verbose)
    P["A_chil"] = r["A"]
    record["chiller"] = r
    values = dict(geo)
    values["A_chil"] = r["A"]
    values.update({k: P[k] for k in ("C1_air_evap", "C2_air_evap", "C1_air_cond", "C2_air_cond")})
    record["rating_parameters"], record["rating_inputs"] = rating_modelica_values(toml, P, ref)
    return values, record


def _fmt(v: float) -> str:
    return repr(float(v))


def set_toml_values(text: str, values: dict[str, float]) -> str:
    for name, v in values.items():
        pat = re.compile(rf"(\[parameters\.{re.escape(name)}\]\nvalue = )([^\n]+)")
        if not pat.search(text):
            raise KeyError(f"[parameters.{name}] not found in {TOML_PATH}")
        text = pat.sub(lambda m: m.group(1) + _fmt(v), text, count=1)
    return text


def _toml_list(xs) -> str:
    return "[" + ", ".join(_fmt(x) for x in xs) + "]"


def set_toml_record(text: str, record: dict) -> str:
    marker = "# ---- written by python -m hevcool.calibration.heat_exchangers (calibration record) ----"
    text = text.split("\n" + marker)[0].rstrip() + "\n"
    lines = ["", marker, ""]
    for kind in ("evaporator", "condenser"):
        r = record[kind]
        lines += [f"[calibration.characterisation.{kind}]", "measured = false",
                  f"flow_factors = {_toml_list(r['flow_factors'])}",
                  f"air_mass_flow = {_toml_list(_round(x) for x in r['air_mass_flow'])}",
                  f"capacity = {_toml_list(_round(x) for x in r['capacity'])}",
                  f"Re = {_toml_list(_round(x) for x in r['Re'])}",
                  f"Nu = {_toml_list(_round(x) for x in r['Nu'])}", ""]
        lines += [f"[calibration.result.{kind}]", f"C1 = {_fmt(r['C1'])}", f"C2 = {_fmt(r['C2'])}",
                  f"capacity_rated = {_fmt(r['Q_rated'])}",
                  f"capacity_model = {_fmt(_round(r['Q_rated_model']))}",
                  f"capacity_model_points = {_toml_list(_round(x) for x in r['capacity_model'])}",
                  f"alpha_air_rated = {_fmt(_round(r['alpha_rated']))}", ""]
    r = record["chiller"]
    lines += ["[calibration.result.chiller]", "# calibrated: the effective area A_chil; k_ref_chil fixed (not calibrated)",
              f"area = {_fmt(r['A'])}", f"area_geometry = {_fmt(r['A_geometry'])}",
              f"area_factor = {_fmt(r['area_factor'])}", f"k = {_fmt(r['k'])}",
              f"capacity_rated = {_fmt(r['Q_rated'])}", f"capacity_model = {_fmt(_round(r['Q_rated_model']))}",
              f"refrigerant_mass_flow = {_fmt(_round(r['m_ref']))}",
              f"coolant_outlet_temperature = {_fmt(_round(r['T_clnt_out']))}",
              f"alpha_coolant = {_fmt(_round(r['alpha_clnt']))}", ""]
    lines += ["[calibration.rig]", "# boundaries of Validation.RatingPoints (parameters and input start values)"]
    lines += [f"{k} = {_fmt(v)}" for k, v in {**record["rating_parameters"], **record["rating_inputs"]}.items()]
    return text + "\n".join(lines) + "\n"


def write(values: dict, record: dict) -> None:
    """The derived and calibrated values and the calibration record into the TOML file (atomically)."""
    text = set_toml_record(set_toml_values(TOML_PATH.read_text(encoding="utf-8"), values), record)
    temporary = TOML_PATH.with_name(TOML_PATH.name + ".tmp")
    temporary.write_text(text, encoding="utf-8")
    temporary.replace(TOML_PATH)


def check_fmus() -> list[str]:
    """Where the refrigeration FMUs (built or rebuilt now) do not carry the TOML file's values as
    their defaults."""
    from hevcool import fmu_builder
    from hevcool.fmu_builder.defaults import fmu_mismatches

    return [problem for name in FMUS for problem in fmu_mismatches(_fmu(name), fmu_builder.FMUS[name])]


# --- Modelica rating rigs, transient and benchmark -----------------------------------------------------


RATING_OUTPUTS = ("Q_evap", "Q_cond", "Q_chiller", "SH_evap", "SH_chiller", "SC_cond", "m_flow_evap",
                  "m_flow_chiller")


def run_rating_fmu(fmu, stop_time=900.0):
    """Steady state of the three Modelica rating rigs (FMU ``RefrigerationRating``)."""
    from hevcool.fmu import simulate

    df = simulate(fmu, stop_time, outputs=RATING_OUTPUTS, step=stop_time / 30, tolerance=1e-8)
    return df


def transient_inputs():
    """Inputs of the transient of the paper's Figures 9-12 (43 C chamber), as functions of time.

    Compressor speed and TXV2 flag are the control signals of Figure 10 (its numbers are not given
    in the paper, so the profile has its structure: start-up, high speed during the pull-down,
    speed steps, the chiller branch switched on and off); the coolant temperature at the chiller
    inlet is a simple prescribed profile (battery loop warm at 38 C, cooled while the chiller runs).
    """
    rpm = math.pi / 30

    def speed(t):
        for t0, n in ((1500, 2500), (1200, 5500), (900, 3500), (600, 7000), (300, 8600), (20, 6000)):
            if t >= t0:
                return n * rpm
        return 0.0

    def txv2(t):
        return 1.0 if (400 <= t < 1000 or t >= 1300) else 0.0

    def T_clnt(t):
        return 311.15 - 5.0 * (1 - math.exp(-max(t - 400, 0) / 600))

    def T_air(t):  # recirculated cabin air cooling down from 43 C
        return 303.15 + 13.0 * math.exp(-t / 900)

    return dict(n_comp=speed, txv1_open=1.0, txv2_open=txv2, m_flow_blower=0.12, T_air_in=T_air,
                X_air_in=0.016, v_veh=lambda t: 0.0 if t < 700 else 13.9, T_amb=316.15,
                T_clnt_in=T_clnt, m_flow_clnt=0.1)


TRANSIENT_OUTPUTS = ("T_air_off", "T_clnt_out", "T_cond_air_off", "p_suc", "p_dis", "P_elec", "P_shaft",
                     "Q_evap", "Q_chiller", "Q_cond", "m_charge", "SH_evap", "SH_chiller", "n_comp",
                     "txv2_open", "T_evap", "fill_receiver", "m_flow_comp")


def run_transient(fmu, stop_time=1800.0, tolerance=1e-4):
    from hevcool.fmu import simulate

    outs = [o for o in TRANSIENT_OUTPUTS if o not in ("n_comp", "txv2_open")]
    u = transient_inputs()
    df = simulate(fmu, stop_time, inputs=u, outputs=outs, tolerance=tolerance)
    t = df.index.to_numpy()
    df["n_comp"] = [u["n_comp"](max(x - 1, 0)) for x in t]
    df["txv2_open"] = [u["txv2_open"](max(x - 1, 0)) for x in t]
    return df


def plot_transient(df, path: Path = FIGURE_PATH) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = df.index.to_numpy() / 60
    fig, ax = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    ax[0].plot(t, df["n_comp"] * 30 / math.pi, label="compressor speed (rpm)")
    ax0 = ax[0].twinx()
    ax0.step(t, df["txv2_open"], "k--", where="post", label="TXV2 flag")
    ax0.set_ylim(-0.1, 1.5)
    ax[0].set_ylabel("rpm")
    ax[0].legend(loc="upper left")
    ax0.legend(loc="upper right")
    ax[0].set_title("Refrigeration FMU, 43 C transient (structure of Figures 9-12)")
    for col, lab in (("T_air_off", "evaporator air-off"), ("T_clnt_out", "coolant (chiller outlet)"),
                     ("T_cond_air_off", "condenser air-off")):
        ax[1].plot(t, df[col] - 273.15, label=lab)
    ax[1].set_ylabel("C")
    ax[1].legend()
    ax[2].plot(t, df["p_suc"] / 1e5, label="suction")
    ax[2].plot(t, df["p_dis"] / 1e5, label="discharge")
    ax[2].set_ylabel("bar")
    ax[2].legend()
    ax[3].plot(t, df["P_elec"] / 1e3, label="compressor electric power")
    ax[3].plot(t, df["Q_evap"] / 1e3, label="evaporator capacity")
    ax[3].plot(t, df["Q_chiller"] / 1e3, label="chiller capacity")
    ax[3].set_ylabel("kW")
    ax[3].set_xlabel("time (min)")
    ax[3].legend()
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def benchmark_inputs():
    """1800 s with compressor-speed steps and TXV switching (the 'Speed' item of the issue)."""
    rpm = math.pi / 30

    def speed(t):
        k = int(t // 120)
        return (0.0, 3000, 6000, 8600, 2000, 800, 5000, 0.0, 4000, 7000, 3000, 6000, 1500, 8600, 4000)[k % 15] * rpm

    return dict(n_comp=speed, txv1_open=lambda t: 0.0 if 1000 <= t < 1300 else 1.0,
                txv2_open=lambda t: 1.0 if (int(t // 200) % 2) else 0.0, m_flow_blower=0.12,
                T_air_in=313.15, X_air_in=0.014, v_veh=lambda t: 10.0 if t > 900 else 0.0, T_amb=316.15,
                T_clnt_in=308.15, m_flow_clnt=0.1)


def benchmark(fmu, repeat=3) -> float:
    from hevcool.fmu import simulate

    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        simulate(fmu, 1800.0, inputs=benchmark_inputs(), outputs=["P_elec", "T_air_off"], tolerance=1e-4)
        times.append(time.perf_counter() - t0)
    return min(times)


# --- command line --------------------------------------------------------------------------------------


def _fmu(name):
    from hevcool import fmu_builder

    return fmu_builder.build_fmu(name)[0]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m hevcool.calibration.heat_exchangers", description=__doc__.split("\n")[0])
    ap.add_argument("--check", action="store_true", help="compute and compare, do not write")
    ap.add_argument("--report", action="store_true", help="run the transient and write the figure")
    ap.add_argument("--bench", action="store_true", help="wall time of 1800 x 1 s with switching")
    args = ap.parse_args(argv)
    if args.report or args.bench:
        fmu = _fmu("Refrigeration")
        if args.report:
            df = run_transient(fmu)
            print(f"wrote {plot_transient(df)}")
            print(df.iloc[::120][["T_air_off", "T_clnt_out", "p_suc", "p_dis", "P_elec", "Q_evap",
                                  "Q_chiller", "m_charge"]].to_string(float_format=lambda x: f"{x:.4g}"))
        if args.bench:
            print(f"1800 x 1 s with compressor and valve switching: {benchmark(fmu):.3f} s wall time (best of 3)")
        return 0
    toml = load_toml()
    values, record = compute(toml, verbose=True)
    if not args.check:
        write(values, record)
        print(f"wrote {TOML_PATH.relative_to(REPO)} (the FMUs that use it are rebuilt with these defaults: "
              f"make build-fmus)")
        return 0
    ok = True
    current = parameter_values(toml)
    for k, v in values.items():
        if not math.isclose(current[k], v, rel_tol=1e-6):
            print(f"MISMATCH {k}: toml {current[k]!r}, computed {v!r}")
            ok = False
    for problem in check_fmus():
        print("MISMATCH", problem)
        ok = False
    try:
        df = run_rating_fmu(_fmu("RefrigerationRating"))
        last = df.iloc[-1]
        for out, kind in (("Q_evap", "evaporator"), ("Q_cond", "condenser"), ("Q_chiller", "chiller")):
            rated = toml["calibration"]["rating"][kind]["capacity"]
            err = last[out] / rated - 1
            print(f"Modelica {kind}: {last[out]:.0f} W at the rating point ({100 * err:+.2f} % of {rated:.0f} W)")
            ok &= abs(err) <= toml["calibration"]["tolerance"]
    except Exception as exc:  # noqa: BLE001 - report, do not hide
        print(f"Modelica rating rigs not run: {exc}")
        ok = False
    print("OK" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
