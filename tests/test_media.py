"""Generated Modelica property functions (HEVCooling.Media) against CoolProp.

The subject is the committed Modelica text: the Media files are parsed and flattened by
pymoca 0.12 inside small test models that call every function, turned into CasADi functions,
and evaluated on dense grids across the operating range:

* refrigerants R134a and R1234yf: saturation -25..70 degC, subcooled liquid down to -25 degC,
  superheated vapour up to 130 degC;
* tolerances: saturation pressure 0.5 %, enthalpies 1 kJ/kg, densities 1 % (two-phase density
  against the homogeneous rule evaluated with CoolProp's saturated values), temperatures
  0.2 K, entropies 2 J/(kg K), saturated transport properties and cp 1 %;
* C1 continuity across the saturation lines, consistency of the derivative function;
* the refrigerant-selection mechanism (replaceable package) through pymoca;
* the committed files equal what ``python -m hevcool.media.generate`` writes now.

Run ``pytest tests/test_media.py -s`` to print the maximum errors.
"""

from __future__ import annotations

import functools
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

CoolProp = pytest.importorskip("CoolProp.CoolProp")
pymoca_parser = pytest.importorskip("pymoca.parser")

from hevcool.media import generate as gen  # noqa: E402
from hevcool.fmu_builder import pymoca_patches  # noqa: E402

MEDIA = Path(__file__).resolve().parents[1] / "modelica" / "HEVCooling" / "Media"
T0 = 273.15
REFRIGERANTS = {"R134a": "R134a", "R1234yf": "R1234yf"}

SCALAR = [("p_sat", "T"), ("T_sat", "p"), ("h_l", "p"), ("h_v", "p"), ("rho_l", "p"),
          ("rho_v", "p"), ("s_l", "p"), ("s_v", "p"), ("cp_l", "p"), ("cp_v", "p"),
          ("mu_l", "p"), ("mu_v", "p"), ("lambda_l", "p"), ("lambda_v", "p"), ("x_ph", "p, h"),
          ("T_ph", "p, h"), ("rho_ph", "p, h"), ("s_ph", "p, h"), ("h_ps", "p, s")]
INPUTS = ["p", "h", "T", "s"]
MAX_ERRORS: dict = {}


def _eval_model(name: str, medium: str) -> str:
    lines = [f"  model {name}",
             f"    replaceable package Medium = {medium} constrainedby "
             "HEVCooling.Media.PartialRefrigerant;",
             "    input Real p; input Real h; input Real T; input Real s;"]
    lines += [f"    output Real o_{fn} = Medium.{fn}({args});" for fn, args in SCALAR]
    lines += ["    output Real o_drhodp = Medium.drhodp_ph(p, h);",
              "    output Real o_drhodh = Medium.drhodh_ph(p, h);", f"  end {name};"]
    return "\n".join(lines)


MOIST = [("p_ws", "T"), ("X_sat", "p, T"), ("X_pTphi", "p, T, phi"), ("phi_pTX", "p, T, X"),
         ("h_TX", "T, X"), ("T_hX", "h, X"), ("T_dew", "p, X")]

TEST_PACKAGE = "\n".join(
    ["within;", "package MediaTest"]
    + [_eval_model(f"Eval{n}", f"HEVCooling.Media.{n}") for n in REFRIGERANTS]
    + ["  model EvalMoistAir", "    input Real p; input Real T; input Real phi; input Real X;",
       "    input Real h;"]
    + [f"    output Real o_{fn} = HEVCooling.Media.MoistAir.{fn}({a});" for fn, a in MOIST]
    + ["  end EvalMoistAir;",
       # refrigerant selection: one default binding at the top, passed down to components
       "  model Component",
       "    replaceable package Medium = HEVCooling.Media.PartialRefrigerant;",
       "    input Real p; input Real h;",
       "    Real T; Real rho; Real ps;",
       "  equation",  # not in declaration bindings: pymoca resolves those once per class
       "    T = Medium.T_ph(p, h);",
       "    rho = Medium.rho_ph(p, h);",
       "    ps = Medium.p_sat(T);",
       "  end Component;",
       "  model Circuit",
       "    replaceable package Medium = HEVCooling.Media.R1234yf constrainedby "
       "HEVCooling.Media.PartialRefrigerant;",
       "    input Real pc; input Real hc;",
       "    Component c1(redeclare package Medium = Medium, p = pc, h = hc);",
       "    Component c2(redeclare package Medium = HEVCooling.Media.R134a, p = pc, h = hc);",
       "    output Real T1 = c1.T; output Real rho1 = c1.rho; output Real ps1 = c1.ps;",
       "    output Real T2 = c2.T; output Real rho2 = c2.rho; output Real ps2 = c2.ps;",
       "  end Circuit;",
       "end MediaTest;"])


@functools.lru_cache(maxsize=1)
def _tree():
    pymoca_patches.apply()
    tree = None
    for path in sorted(MEDIA.rglob("*.mo")):
        parsed = pymoca_parser.parse(path.read_text(encoding="utf-8"))
        assert parsed is not None, f"pymoca cannot parse {path}"
        if tree is None:
            tree = parsed
        else:
            tree.extend(parsed)
    tree.extend(pymoca_parser.parse(TEST_PACKAGE))
    return tree


@functools.lru_cache(maxsize=None)
def _model(name: str):
    """Flatten a test model: (F, input names, output names, dF/dinputs), F(inputs, x) one
    substitution sweep ``x - r(x)`` of the (explicit, triangular) equations."""
    from pymoca.backends.casadi import generator

    model = generator.generate(_tree(), f"MediaTest.{name}")
    ins = [v.symbol for v in model.inputs]
    xs = [v.symbol for v in model.alg_states]
    x = ca.vertcat(*xs)
    r = ca.vertcat(*model.equations)
    assert r.numel() == x.numel()
    # equation i defines the variable whose coefficient is the constant 1
    jac = ca.Function("jacobian_r", [x] + ins, [ca.jacobian(r, x)])
    J = np.array(jac(np.full(x.numel(), 1.234e5), *[1.0e5] * len(ins)))
    J2 = np.array(jac(np.full(x.numel(), 2.345e5), *[2.0e5] * len(ins)))
    perm = np.full(x.numel(), -1)
    for i in range(x.numel()):
        ones = [j for j in range(x.numel()) if J[i, j] == 1.0 and J2[i, j] == 1.0]
        assert len(ones) >= 1, f"equation {i} of {name} is not explicit"
        perm[ones[0]] = i
    assert np.all(perm >= 0)
    step = x - r[list(perm)]
    sweep = ca.Function("sweep", ins + [x], [step])
    jacobian = ca.Function("sweep_jacobian", ins + [x], [ca.jacobian(step, ca.vertcat(*ins))])
    return sweep, [s.name() for s in ins], [s.name() for s in xs], jacobian


def evaluate(name: str, sweeps: int = 1, **inputs) -> dict:
    """Evaluate the flattened Modelica model ``name`` on arrays of inputs."""
    f, in_names, out_names, _ = _model(name)
    n = max(np.size(v) for v in inputs.values())
    args = [np.broadcast_to(np.asarray(inputs.get(k, 1.0e5), dtype=float), (n,)).reshape(1, -1)
            for k in in_names]
    fm = f.map(n, "thread", 2)
    x = np.ones((len(out_names), n))
    for _ in range(sweeps):
        x = np.array(fm(*args, x))
    return {k.removeprefix("o_"): x[i] for i, k in enumerate(out_names)}


# -- CoolProp reference --------------------------------------------------------------------------
def _state(fluid):
    return CoolProp.AbstractState("HEOS", fluid)


def sat_reference(fluid, T):
    AS = _state(fluid)
    keys = ["p", "hmass", "rhomass", "smass", "cpmass", "viscosity", "conductivity"]
    out = {q: {k: np.empty(len(T)) for k in keys} for q in (0, 1)}
    for i, t in enumerate(T):
        for q in (0, 1):
            AS.update(CoolProp.QT_INPUTS, q, t)
            for k in keys:
                out[q][k][i] = getattr(AS, k)()
    return out


def single_phase_reference(fluid, phase, n_p=24, n_T=20):
    """(p, T, h, rho, s) on subcooled (T >= -25 degC) or superheated (T <= 130 degC) grids."""
    AS = _state(fluid)
    AS.update(CoolProp.QT_INPUTS, 0, T0 - 25)
    p_lo = AS.p()
    AS.update(CoolProp.QT_INPUTS, 0, T0 + 70)
    p_hi = AS.p()
    rows = []
    for p in np.exp(np.linspace(np.log(p_lo), np.log(p_hi), n_p)):
        AS.update(CoolProp.PQ_INPUTS, p, 0)
        Ts = AS.T()
        if phase == "liquid":
            Ts_ = np.linspace(T0 - 25, Ts - 0.02, n_T) if Ts - (T0 - 25) > 0.1 else []
        else:
            Ts_ = Ts + (T0 + 130 - Ts) * np.linspace(0, 1, n_T)[1:] ** 1.5
            Ts_ = np.concatenate([[Ts + 0.02], Ts_])
        for t in Ts_:
            AS.update(CoolProp.PT_INPUTS, p, t)
            rows.append((p, t, AS.hmass(), AS.rhomass(), AS.smass()))
    return np.array(rows).T


def record(fluid, prop, err):
    MAX_ERRORS.setdefault(fluid, {})[prop] = float(np.max(np.abs(err)))
    return np.max(np.abs(err))


@pytest.fixture(scope="module", autouse=True)
def _report():
    yield
    if MAX_ERRORS:
        print("\nmaximum errors of the generated Modelica functions against CoolProp:")
        for fluid, errs in MAX_ERRORS.items():
            for k, v in errs.items():
                print(f"  {fluid:8s} {k:42s} {v:.4g}")


# -- tests -----------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", list(REFRIGERANTS))
def test_saturation(name):
    fluid = REFRIGERANTS[name]
    T = np.linspace(T0 - 25, T0 + 70, 191)
    ref = sat_reference(fluid, T)
    L, V = ref[0], ref[1]
    p = L["p"]
    r = evaluate(f"Eval{name}", T=T, p=p, h=L["hmass"])
    assert record(fluid, "p_sat rel", r["p_sat"] / p - 1) < 0.005
    assert record(fluid, "T_sat K", r["T_sat"] - T) < 0.2
    assert record(fluid, "h_l J/kg", r["h_l"] - L["hmass"]) < 1000
    assert record(fluid, "h_v J/kg", r["h_v"] - V["hmass"]) < 1000
    assert record(fluid, "rho_l rel", r["rho_l"] / L["rhomass"] - 1) < 0.01
    assert record(fluid, "rho_v rel", r["rho_v"] / V["rhomass"] - 1) < 0.01
    assert record(fluid, "s_l J/(kg K)", r["s_l"] - L["smass"]) < 2
    assert record(fluid, "s_v J/(kg K)", r["s_v"] - V["smass"]) < 2
    for fn, key in [("cp", "cpmass"), ("mu", "viscosity"), ("lambda", "conductivity")]:
        assert record(fluid, f"{fn}_l rel", r[f"{fn}_l"] / L[key] - 1) < 0.01
        assert record(fluid, f"{fn}_v rel", r[f"{fn}_v"] / V[key] - 1) < 0.01
    # (p, h) functions on the (fitted) saturation lines equal the saturated values
    rl = evaluate(f"Eval{name}", p=p, h=r["h_l"], T=T)
    rv = evaluate(f"Eval{name}", p=p, h=r["h_v"], T=T)
    assert np.max(np.abs(rl["x_ph"])) < 1e-12 and np.max(np.abs(rv["x_ph"] - 1)) < 1e-5
    assert np.max(np.abs(rl["rho_ph"] / r["rho_l"] - 1)) < 1e-12
    assert np.max(np.abs(rv["rho_ph"] / r["rho_v"] - 1)) < 0.002
    assert np.max(np.abs(rl["T_ph"] - r["T_sat"])) < 1e-9
    assert np.max(np.abs(rv["T_ph"] - r["T_sat"])) < 1e-6


@pytest.mark.parametrize("phase", ["liquid", "vapour"])
@pytest.mark.parametrize("name", list(REFRIGERANTS))
def test_single_phase(name, phase):
    fluid = REFRIGERANTS[name]
    p, T, h, rho, s = single_phase_reference(fluid, phase)
    r = evaluate(f"Eval{name}", p=p, h=h, s=s)
    assert record(fluid, f"T_ph {phase} K", r["T_ph"] - T) < 0.2
    assert record(fluid, f"rho_ph {phase} rel", r["rho_ph"] / rho - 1) < 0.01
    assert record(fluid, f"s_ph {phase} J/(kg K)", r["s_ph"] - s) < 2
    if phase == "vapour":
        assert record(fluid, "h_ps vapour J/kg", r["h_ps"] - h) < 1000
        assert np.min(r["x_ph"]) > 0.999


@pytest.mark.parametrize("name", list(REFRIGERANTS))
def test_two_phase(name):
    """Outside the smoothing bands (0.02 < x < 0.98): T = T_sat, homogeneous density."""
    fluid = REFRIGERANTS[name]
    T = np.linspace(T0 - 25, T0 + 70, 39)
    ref = sat_reference(fluid, T)
    x = np.linspace(0.03, 0.97, 25)
    TT, XX = np.meshgrid(T, x, indexing="ij")
    p = np.repeat(ref[0]["p"], len(x))
    hl, hv = np.repeat(ref[0]["hmass"], len(x)), np.repeat(ref[1]["hmass"], len(x))
    rl, rv = np.repeat(ref[0]["rhomass"], len(x)), np.repeat(ref[1]["rhomass"], len(x))
    sl, sv = np.repeat(ref[0]["smass"], len(x)), np.repeat(ref[1]["smass"], len(x))
    X = XX.ravel()
    h = hl + X * (hv - hl)
    s = sl + X * (sv - sl)
    r = evaluate(f"Eval{name}", p=p, h=h, s=s)
    assert record(fluid, "T_ph two-phase K", r["T_ph"] - TT.ravel()) < 0.2
    rho_hom = 1.0 / ((1 - X) / rl + X / rv)
    assert record(fluid, "rho_ph two-phase (homogeneous) rel", r["rho_ph"] / rho_hom - 1) < 0.01
    assert record(fluid, "s_ph two-phase J/(kg K)", r["s_ph"] - s) < 2
    assert record(fluid, "h_ps two-phase J/kg", r["h_ps"] - h) < 1000
    assert record(fluid, "x_ph two-phase", r["x_ph"] - X) < 0.01


@pytest.mark.parametrize("name", list(REFRIGERANTS))
def test_smooth_across_saturation_lines(name):
    """C1 across h_l and h_v; rho strictly decreasing in h; T bounded in the smoothing bands."""
    fluid = REFRIGERANTS[name]
    p = np.exp(np.linspace(np.log(1.1e5), np.log(21e5), 12))
    base = evaluate(f"Eval{name}", p=p, h=np.zeros_like(p))
    eps = 0.02  # J/kg
    worst = 0.0
    for line in ("h_l", "h_v"):
        hs = base[line]
        f = [evaluate(f"Eval{name}", p=p, h=hs + k * eps) for k in (-2, -1, 0, 1, 2)]
        for prop in ("T_ph", "rho_ph", "s_ph"):
            left = (f[2][prop] - f[0][prop]) / (2 * eps)
            right = (f[4][prop] - f[2][prop]) / (2 * eps)
            jump = np.abs(right - left) / np.maximum(np.abs(left), np.abs(right))
            worst = max(worst, np.max(jump))
            assert np.max(jump) < 0.02, (line, prop)
        # exact derivatives of the density are continuous, too. d(rho)/dp at constant h is 0 in
        # the liquid and rises from 0 as (x/band width)^2 in the dome: at 1.1 bar, where the
        # liquid-side band is 0.0016 wide, 1.3e-8 s2/m2 at x = 1e-7 (h_l + 0.02 J/kg), 1.3e-6 at
        # x = 1e-6 and 0.45 at x = 0.001 (the homogeneous mixture's own compressibility there)
        np.testing.assert_allclose(f[1]["drhodh"], f[3]["drhodh"], rtol=0.02, atol=1e-7)
        np.testing.assert_allclose(f[1]["drhodp"], f[3]["drhodp"], rtol=0.02, atol=1e-7)
    record(fluid, "C1: rel. jump of one-sided slopes at lines", worst)
    n = 1501
    h = np.linspace(base["h_l"] - 20e3, base["h_v"] + 20e3, n).T
    r = evaluate(f"Eval{name}", p=np.repeat(p, n), h=h.ravel())
    r = {k: v.reshape(len(p), n) for k, v in r.items()}
    assert np.all(np.isfinite(r["rho_ph"])) and np.all(np.isfinite(r["T_ph"]))
    assert np.all(np.diff(r["rho_ph"], axis=1) < 0)
    assert np.all(np.diff(r["s_ph"], axis=1) > 0)
    x = r["x_ph"]
    outside = (x[:, 1:] < 0) | ((x[:, :-1] > 0.02) & (x[:, 1:] < 0.99)) | (x[:, :-1] > 1)
    assert np.all(np.diff(r["T_ph"], axis=1)[outside] > -1e-9)
    dome = (x > 0) & (x < 1)
    dip = np.max(np.abs(r["T_ph"] - base["T_sat"][:, None])[dome])
    # the C1 blend inside the dome bends T away from T_sat by less than 1 K
    assert record(fluid, "T_ph deviation in smoothing bands K", dip) < 1.0


@pytest.mark.parametrize("name", list(REFRIGERANTS))
def test_density_derivatives(name):
    """drhodp_ph and drhodh_ph are the derivatives of rho_ph (central differences)."""
    p = np.exp(np.linspace(np.log(1.1e5), np.log(21e5), 15))
    base = evaluate(f"Eval{name}", p=p, h=np.zeros_like(p))
    h = np.linspace(base["h_l"] - 60e3, base["h_v"] + 80e3, 60).T.ravel()
    P = np.repeat(p, 60)
    r = evaluate(f"Eval{name}", p=P, h=h)
    dh, dp = 0.5, P * 1e-6
    rh = (evaluate(f"Eval{name}", p=P, h=h + dh)["rho_ph"]
          - evaluate(f"Eval{name}", p=P, h=h - dh)["rho_ph"]) / (2 * dh)
    rp = (evaluate(f"Eval{name}", p=P + dp, h=h)["rho_ph"]
          - evaluate(f"Eval{name}", p=P - dp, h=h)["rho_ph"]) / (2 * dp)
    assert np.max(np.abs(r["drhodh"] - rh) / (np.abs(rh) + 1e-5)) < 1e-3
    assert np.max(np.abs(r["drhodp"] - rp) / (np.abs(rp) + 1e-7)) < 1e-3
    assert np.all(r["drhodh"] < 0)


@pytest.mark.parametrize("name", [*REFRIGERANTS, "MoistAir"])
def test_finite_everywhere(name):
    """No NaN/inf in values or CasADi derivatives, even far outside the fitted range."""
    f, in_names, out_names, jac = _model(f"Eval{name}")
    grid = {"p": [1e-3, 1.0, 1e3, 1e5, 2e6, 1e8, 1e10], "h": [-1e7, -1e5, 0.0, 3e5, 1e6, 1e8],
            "T": [1e-3, 1.0, 250.0, 350.0, 1e4], "s": [-1e5, 0.0, 1.7e3, 1e5],
            "phi": [-0.5, 0.0, 0.5, 2.0], "X": [-0.1, 0.0, 0.01, 10.0]}
    axes = [grid[k] for k in in_names]
    pts = np.array(np.meshgrid(*axes, indexing="ij")).reshape(len(axes), -1)
    x0 = np.ones(len(out_names))
    for pt in pts.T:
        y = np.array(f(*pt, x0)).ravel()
        J = np.array(jac(*pt, x0))
        assert np.all(np.isfinite(y)), dict(zip(in_names, pt))
        assert np.all(np.isfinite(J)), dict(zip(in_names, pt))


def test_moist_air():
    HA = CoolProp.HAPropsSI
    AS = _state("Water")
    T = np.linspace(T0 + 0.01, T0 + 80, 81)
    pws = []
    for t in T:
        AS.update(CoolProp.QT_INPUTS, 0, t)
        pws.append(AS.p())
    pws = np.array(pws)
    r = evaluate("EvalMoistAir", T=T, p=101325.0, phi=0.5, X=0.01, h=0.0)
    assert record("MoistAir", "p_ws rel", r["p_ws"] / pws - 1) < 1e-3
    X = 0.621945 * 0.5 * pws / (101325.0 - 0.5 * pws)
    assert record("MoistAir", "X_pTphi rel", r["X_pTphi"] / X - 1) < 1e-3
    # against CoolProp's humid air (includes the enhancement factor, ~0.5 %)
    Tg, phig = np.meshgrid(np.linspace(T0 + 0, T0 + 50, 11), np.linspace(0.1, 1.0, 10))
    Tg, phig = Tg.ravel(), phig.ravel()
    W = np.array([HA("W", "T", t, "P", 101325.0, "R", f) for t, f in zip(Tg, phig)])
    H = np.array([HA("H", "T", t, "P", 101325.0, "W", w) for t, w in zip(Tg, W)])
    Tdp = np.array([HA("Tdp", "T", t, "P", 101325.0, "W", w) for t, w in zip(Tg, W)])
    r = evaluate("EvalMoistAir", T=Tg, p=101325.0, phi=phig, X=W, h=H)
    assert record("MoistAir", "X_pTphi vs HAPropsSI rel", r["X_pTphi"] / W - 1) < 0.01
    assert record("MoistAir", "h_TX vs HAPropsSI J/kg", r["h_TX"] - H) < 500
    assert record("MoistAir", "T_hX vs HAPropsSI K", r["T_hX"] - Tg) < 0.3
    m = Tdp > T0 + 0.5
    assert record("MoistAir", "T_dew vs HAPropsSI K", (r["T_dew"] - Tdp)[m]) < 0.2
    assert record("MoistAir", "phi_pTX vs HAPropsSI", r["phi_pTX"] - phig) < 0.01
    assert np.all(r["X_sat"] >= r["X_pTphi"] * 0.999)


def test_refrigerant_selection():
    """replaceable package Medium, default binding passed down with redeclare = Medium."""
    p = np.array([3e5, 12e5])
    h = np.array([420e3, 250e3])
    c = evaluate("Circuit", sweeps=6, pc=p, hc=h)
    yf = evaluate("EvalR1234yf", p=p, h=h, T=c["T1"])
    ra = evaluate("EvalR134a", p=p, h=h, T=c["T2"])
    np.testing.assert_allclose(c["T1"], yf["T_ph"], rtol=1e-14)
    np.testing.assert_allclose(c["rho1"], yf["rho_ph"], rtol=1e-14)
    np.testing.assert_allclose(c["ps1"], yf["p_sat"], rtol=1e-14)
    np.testing.assert_allclose(c["T2"], ra["T_ph"], rtol=1e-14)
    np.testing.assert_allclose(c["rho2"], ra["rho_ph"], rtol=1e-14)
    np.testing.assert_allclose(c["ps2"], ra["p_sat"], rtol=1e-14)
    assert np.all(np.abs(c["T1"] - c["T2"]) > 0.1)


def test_generated_files_are_current():
    diff = gen.differences(gen.generate(), MEDIA)
    assert not diff, f"regenerate with `python -m hevcool.media.generate`: {diff}"


def test_generated_text_comparison_tolerates_only_round_off():
    text = "p := 12.5 + x*(-1.955158205734 + x*(-5.8278e-05));"
    assert gen.same_text(text, text.replace("-5.8278e-05", "-5.8279e-05"))  # 8e-10 of 12.5
    assert not gen.same_text(text, text.replace("-5.8278e-05", "-5.9e-05"))
    assert not gen.same_text(text, text.replace("12.5", "12.5000001"))
    assert not gen.same_text(text, text.replace("x*(", "y*("))
