"""The Modelica -> FMU builder, on small models whose solutions are known exactly."""

import os
import shutil
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu
from scipy.linalg import expm

from hevcool import fmu_builder
from hevcool.fmu import BrokenFMUError, FMUError, FMUInstances, FMUModel, UnknownVariableError, simulate

LIBRARY = __import__("pathlib").Path(__file__).parent / "modelica" / "BuildTests"


@pytest.fixture(scope="module")
def fmus(tmp_path_factory, monkeypatch_module):
    out = tmp_path_factory.mktemp("fmus")
    monkeypatch_module.setitem(fmu_builder.FMUS, "RCNetwork", "BuildTests.RCNetwork")
    monkeypatch_module.setitem(fmu_builder.FMUS, "NonlinearLoop", "BuildTests.NonlinearLoop")
    monkeypatch_module.setitem(fmu_builder.FMUS, "NoRealRoot", "BuildTests.NoRealRoot")
    monkeypatch_module.setitem(fmu_builder.FMUS, "BoundedLoop", "BuildTests.BoundedLoop")
    monkeypatch_module.setitem(fmu_builder.FMUS, "SameNameModifiers", "BuildTests.SameNameModifiers")
    monkeypatch_module.setitem(fmu_builder.FMUS, "FunctionCall", "BuildTests.FunctionCall")
    monkeypatch_module.setitem(fmu_builder.FMUS, "UsesTime", "BuildTests.UsesTime")
    paths = {}
    for name in ("RCNetwork", "NonlinearLoop", "NoRealRoot", "BoundedLoop", "SameNameModifiers", "FunctionCall", "UsesTime"):
        paths[name], rebuilt = fmu_builder.build_fmu(name, out_dir=out, library=LIBRARY)
        assert rebuilt
    return paths


@pytest.fixture(scope="module")
def monkeypatch_module():
    with pytest.MonkeyPatch.context() as mp:
        yield mp


def test_fmus_validate(fmus):
    for path in fmus.values():
        assert validate_fmu(str(path)) == []


def test_model_description_carries_units_causality_and_starts(fmus):
    with zipfile.ZipFile(fmus["RCNetwork"]) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    variables = {v.get("name"): v for v in root.iter("ScalarVariable")}
    t_amb = variables["T_amb"]
    assert t_amb.get("causality") == "input"
    assert t_amb.get("description") == "Ambient temperature"
    assert t_amb.find("Real").get("unit") == "K"
    assert float(t_amb.find("Real").get("start")) == 310.0
    assert variables["T1"].get("causality") == "output"
    assert variables["C1"].get("causality") == "parameter"
    assert variables["C2"].get("causality") == "calculatedParameter"
    assert variables["der(c1.T)"].find("Real").get("unit") == "K/s"
    assert root.find("CoSimulation") is not None and root.find("ModelExchange") is not None


def test_incremental_build(fmus, tmp_path):
    path, rebuilt = fmu_builder.build_fmu("RCNetwork", out_dir=fmus["RCNetwork"].parent, library=LIBRARY)
    assert not rebuilt and path == fmus["RCNetwork"]


def rc_exact(t, T_amb, C1=500.0, C2=1000.0, G12=5.0, Ga=2.0, T0=(290.0, 300.0)):
    """Exact solution of the linear RC network for piecewise-constant T_amb (numpy expm)."""
    A = np.array([[-(G12 + Ga) / C1, G12 / C1], [G12 / C2, -G12 / C2]])
    x = np.array(T0, float)
    out = [x[0]]
    for k in range(1, len(t)):
        dt = t[k] - t[k - 1]
        b = np.array([Ga * T_amb[k - 1] / C1, 0.0])
        xs = -np.linalg.solve(A, b)
        x = xs + expm(A * dt) @ (x - xs)
        out.append(x[0])
    return np.array(out)


def test_rc_network_matches_exact_solution_through_input_jumps(fmus):
    t = np.arange(0.0, 601.0)
    T_amb = np.where(t < 200, 310.0, np.where(t < 400, 280.0, 330.0))
    df = simulate(fmus["RCNetwork"], 600.0, inputs={"T_amb": lambda s: T_amb[int(round(s))]},
                  outputs=["T1", "Q_amb"], tolerance=1e-8)
    exact = rc_exact(t, T_amb)
    assert np.max(np.abs(df["T1"].to_numpy() - exact)) < 1e-4
    assert df.attrs["units"]["T1"] == "K"


def test_parameters_and_bound_parameters(fmus):
    t = np.arange(0.0, 101.0)
    df = simulate(fmus["RCNetwork"], 100.0, inputs={"T_amb": 310.0}, outputs=["T1", "C2"],
                  parameters={"C1": 250.0}, tolerance=1e-8)
    assert df["C2"].iloc[-1] == 500.0
    exact = rc_exact(t, np.full_like(t, 310.0), C1=250.0, C2=500.0)
    assert np.max(np.abs(df["T1"].to_numpy() - exact)) < 1e-4


def test_model_exchange_agrees_with_co_simulation(fmus):
    me = simulate_fmu(str(fmus["RCNetwork"]), fmi_type="ModelExchange", stop_time=100, output_interval=10,
                      output=["T1"], relative_tolerance=1e-8)
    cs = simulate(fmus["RCNetwork"], 100.0, inputs={"T_amb": 310.0}, outputs=["T1"], tolerance=1e-8)
    assert abs(me["T1"][-1] - cs["T1"].iloc[-1]) < 1e-4


def test_newton_solves_the_algebraic_loop(fmus):
    df = simulate(fmus["NonlinearLoop"], 50.0, inputs={"u": lambda t: 2.0 + 0.05 * t}, outputs=["z", "x"])
    z, x = df["z"].to_numpy(), df["x"].to_numpy()
    u = 2.0 + 0.05 * np.maximum(df.index.to_numpy() - 1.0, 0.0)
    assert np.max(np.abs(z**3 + z - (u + x))) < 1e-8
    assert np.all(np.diff(x) < 0)


def test_newton_failure_is_a_clear_error(fmus):
    with FMUModel(fmus["NoRealRoot"]) as model:
        with pytest.raises(FMUError, match=r"NoRealRoot.fmu: initializing failed .*algebraic loop in z did not converge.*u=0"):
            model.initialize({"u": 0.0})
    with FMUModel(fmus["NoRealRoot"]) as model:
        model.initialize({"u": 5.0})
        assert model.get(["z"])[0] == pytest.approx(2.0, rel=1e-12)


def test_newton_keeps_tears_inside_their_bounds(fmus):
    """From z = 100 the full Newton step of sqrt(z) = 1 goes to z = -80, where the residual is
    flat (and smaller than at the start, so plain damping accepts it); the declared min = 0
    shortens the step, and the iteration converges."""
    with FMUModel(fmus["BoundedLoop"]) as model:
        model.initialize({"u": 1.0})
        assert model.get(["z"])[0] == pytest.approx(1.0, rel=1e-12)
        model.set({"u": 3.0}, allowed=("input",))
        model.step(1.0)
        assert model.get(["z"])[0] == pytest.approx(9.0, rel=1e-12)


def test_nan_input_is_rejected_before_the_fmu(fmus):
    with FMUModel(fmus["NonlinearLoop"]) as model:
        model.initialize({"u": 2.0})
        with pytest.raises(ValueError, match="u = nan at t = 0 s is not finite"):
            model.set({"u": float("nan")})


def test_unknown_variable_names_the_fmu_and_suggests(fmus):
    with FMUModel(fmus["RCNetwork"]) as model:
        with pytest.raises(KeyError, match=r"no variable .T_ambient.; did you mean .*T_amb"):
            model.set({"T_ambient": 300.0})


def test_out_of_range_input_is_an_fmu_error_naming_the_variable(fmus):
    with FMUModel(fmus["RCNetwork"]) as model:
        model.initialize()
        with pytest.raises(FMUError, match=r"T_amb = -5 is outside its range"):
            model.set({"T_amb": -5.0})


def test_prepared_variables_are_set_and_read_by_position(fmus):
    """Variables prepared once are set and read by position as set() and get() do by name; a bad
    value names its variable, and an FMU error reports the inputs set that way."""
    with FMUModel(fmus["RCNetwork"]) as model:
        model.initialize()
        inputs, outputs = model.prepare(["T_amb"], allowed=("input",)), model.prepare(["T1", "Q_amb"])
        assert model.prepare(("T1", "Q_amb")) is outputs
        inputs.set([310.0])
        for _ in range(100):
            model.step(1.0)
        T1, Q_amb = outputs.get()
        t = np.arange(0.0, 101.0)
        assert abs(T1 - rc_exact(t, np.full_like(t, 310.0))[-1]) < 1e-3
        assert [T1, Q_amb] == model.get(["T1", "Q_amb"]).tolist()
        with pytest.raises(ValueError, match="T_amb = nan at t = 100 s is not finite"):
            inputs.set([float("nan")])
        with pytest.raises(TypeError, match="T_amb = None at t = 100 s is not a number"):
            inputs.set([None])
        with pytest.raises(KeyError, match="T1 is an output, not an input"):
            model.prepare(["T1"], allowed=("input",))
        with pytest.raises(FMUError, match=r"T_amb = -5 is outside its range.*\(last inputs: T_amb=-5\)"):
            inputs.set([-5.0])
        model.set({})  # nothing to set or read
        assert model.get([]).tolist() == [] and model.prepare([]).get() == []


def test_several_instances_in_one_process(fmus):
    a = FMUModel(fmus["RCNetwork"], parameters={"C1": 250.0})
    b = FMUModel(fmus["RCNetwork"])
    a.initialize()
    b.initialize()
    for _ in range(100):
        a.step(1.0)
        b.step(1.0)
    t = np.arange(0.0, 101.0)
    ta = rc_exact(t, np.full_like(t, 310.0), C1=250.0, C2=500.0)[-1]
    tb = rc_exact(t, np.full_like(t, 310.0))[-1]
    assert abs(a.get(["T1"])[0] - ta) < 1e-3 and abs(b.get(["T1"])[0] - tb) < 1e-3
    a.close()
    b.close()


def test_instance_pool_resets_reuses_and_reloads(fmus, tmp_path):
    fmu = tmp_path / "RC.fmu"
    shutil.copy(fmus["RCNetwork"], fmu)
    t = np.arange(0.0, 101.0)
    with FMUInstances() as pool:
        first = pool.acquire(fmu, parameters={"C1": 250.0})
        first.initialize()
        for _ in range(50):
            first.step(1.0)
        again = pool.acquire(fmu)  # reset: default parameters, time 0, fresh state
        assert again is first and again.time == 0.0
        again.initialize()
        for _ in range(100):
            again.step(1.0)
        assert abs(again.get(["T1"])[0] - rc_exact(t, np.full_like(t, 310.0))[-1]) < 1e-3
        stat = fmu.stat()
        os.utime(fmu, ns=(stat.st_atime_ns, stat.st_mtime_ns + 10**9))  # a rebuilt FMU is loaded afresh
        assert pool.acquire(fmu) is not first
        fmu.unlink()
        with pytest.raises(FileNotFoundError, match="RC.fmu does not exist"):
            pool.acquire(fmu)


def test_modifier_values_resolve_in_the_enclosing_scope(fmus):
    # gain(k = k, u = u): both right-hand sides are the enclosing model's k and u
    df = simulate(fmus["SameNameModifiers"], 2.0, inputs={"u": 5.0}, outputs=["y", "gain.k"])
    assert df["gain.k"].iloc[-1] == 3.0
    assert df["y"].iloc[-1] == pytest.approx(15.0, rel=1e-12)


def test_functions_with_derived_type_arguments(fmus):
    df = simulate(fmus["FunctionCall"], 1.0, inputs={"u": 343.0}, outputs=["y"])
    assert df["y"].iloc[-1] == pytest.approx(7.0, rel=1e-12)


def test_time_is_available_to_the_model(fmus):
    df = simulate(fmus["UsesTime"], 10.0, inputs={"u": 1.0}, outputs=["x", "t"], tolerance=1e-10)
    t = df.index.to_numpy()
    assert np.allclose(df["t"].to_numpy(), t)
    assert np.allclose(df["x"].to_numpy(), t**2 / 2 + t, atol=1e-6)
    me = simulate_fmu(str(fmus["UsesTime"]), fmi_type="ModelExchange", stop_time=10, output=["x"],
                      start_values={"u": 1.0}, relative_tolerance=1e-10)
    assert me["x"][-1] == pytest.approx(60.0, rel=1e-6)


def _corrupt(path, at=0.5):
    """Overwrite 64 bytes in the middle of the file (inside the binary, the largest member)."""
    data = bytearray(path.read_bytes())
    k = int(len(data) * at)
    data[k:k + 64] = bytes(64)
    path.write_bytes(bytes(data))


def test_a_truncated_corrupted_or_edited_fmu_is_rebuilt(fmus):
    path = fmus["RCNetwork"]

    def edit(p):
        with zipfile.ZipFile(p, "a") as z:
            z.writestr("extra.txt", "not from the builder")

    for damage in (lambda p: p.write_bytes(p.read_bytes()[: p.stat().st_size // 2]), _corrupt, edit):
        damage(path)
        _, rebuilt = fmu_builder.build_fmu("RCNetwork", out_dir=path.parent, library=LIBRARY)
        assert rebuilt
        FMUModel(path).close()
    assert not fmu_builder.build_fmu("RCNetwork", out_dir=path.parent, library=LIBRARY)[1]


def test_a_broken_fmu_is_an_error_naming_the_file(fmus, tmp_path):
    fmu = tmp_path / "RC.fmu"
    fmu.write_bytes(np.random.default_rng(1).bytes(20000))
    with pytest.raises(BrokenFMUError, match=r"RC.fmu: the FMU is broken .*run `make build-fmus`"):
        FMUModel(fmu)
    shutil.copy(fmus["RCNetwork"], fmu)
    _corrupt(fmu)
    with pytest.raises(BrokenFMUError, match=r"RC.fmu: the FMU is broken .*run `make build-fmus`"):
        FMUModel(fmu)


def _rename_T_amb(source, fmu):
    """Write ``source`` to ``fmu`` with its input T_amb renamed T_ambient in the modelDescription."""
    with zipfile.ZipFile(source) as old, zipfile.ZipFile(fmu, "w") as new:
        for item in old.infolist():
            data = old.read(item)
            if item.filename == "modelDescription.xml":
                data = data.replace(b'name="T_amb"', b'name="T_ambient"')
            new.writestr(item, data)


def test_a_variable_missing_from_the_fmu_names_the_file(fmus, tmp_path):
    """An FMU older than the code that uses it (here: T_amb renamed)."""
    fmu = tmp_path / "RC.fmu"
    _rename_T_amb(fmus["RCNetwork"], fmu)
    with FMUModel(fmu) as model:
        for access in (lambda: model.units["T_amb"], lambda: model.set({"T_amb": 300.0})):
            with pytest.raises(UnknownVariableError) as error:
                access()
            assert str(error.value).startswith("RC.fmu has no variable 'T_amb'; did you mean ") and "T_ambient" in str(error.value)
            assert f"{fmu} is out of date: run `make build-fmus`" in str(error.value)


def test_the_model_description_is_parsed_once_per_file_content(fmus, tmp_path):
    """Instances of one FMU file share its parsed modelDescription; the file rewritten at the same
    path with other content is parsed afresh."""
    fmu = tmp_path / "RC.fmu"
    shutil.copy(fmus["RCNetwork"], fmu)
    with FMUModel(fmu) as a, FMUModel(fmu) as b:
        assert a.model_description is b.model_description
    _rename_T_amb(fmus["RCNetwork"], fmu)
    with FMUModel(fmu) as c:
        assert c.model_description is not a.model_description
        assert "T_ambient" in c.variables and "T_amb" not in c.variables


def test_omc_missing_is_a_one_line_error(monkeypatch, tmp_path):
    """TOOL=omc without OpenModelica: a BuildError that says so (the CLI prints it on one line)."""
    from hevcool.fmu_builder import omc

    monkeypatch.setenv("PATH", str(tmp_path))
    omc.omc_version.cache_clear()
    try:
        with pytest.raises(fmu_builder.BuildError, match=r"^omc \(OpenModelica\) is not on PATH; install OpenModelica"):
            fmu_builder.build_fmu("Cabin", out_dir=tmp_path, tool="omc")
    finally:
        omc.omc_version.cache_clear()
    assert not (tmp_path / "Cabin.fmu").exists()


def test_omc_that_dies_is_reported_as_such(monkeypatch, tmp_path):
    """An omc that stops without output (killed, crashed): the error says how it ended."""
    from hevcool.fmu_builder import omc

    fake = tmp_path / "bin" / "omc"
    fake.parent.mkdir()
    fake.write_text('#!/bin/sh\n[ "$1" = --version ] && echo "OpenModelica v0.0.0" && exit 0\nexit 3\n')
    fake.chmod(0o755)
    monkeypatch.setenv("PATH", f"{fake.parent}:{os.environ['PATH']}")
    omc.omc_version.cache_clear()
    try:
        with pytest.raises(fmu_builder.BuildError, match=r"^omc failed to build Cabin_defaults: "
                                                   r"omc exited with status 3 \(log: .*Cabin\.omc\.log\)$"):
            fmu_builder.build_fmu("Cabin", out_dir=tmp_path, tool="omc")
    finally:
        omc.omc_version.cache_clear()


@pytest.mark.parametrize("sundials", [6, 7])
def test_build_script_links_sundials_core_where_it_exists(tmp_path, sundials):
    """SUNDIALS 7 moved SUNLinSolFree, SUNMatDestroy, N_VDestroy, ... into libsundials_core.a, which
    the shipped build.sh did not link (issue 19: undefined symbols against SUNDIALS 7.5). A fake
    gcc records the link command; it has libsundials_core.a only for SUNDIALS 7."""
    from hevcool.fmu_builder.compile import build_script

    libs = tmp_path / "lib"
    libs.mkdir()
    if sundials == 7:
        (libs / "libsundials_core.a").write_bytes(b"!<arch>\n")
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    log = tmp_path / "gcc.log"
    (bin_dir / "gcc").write_text(f"""#!/bin/sh
case "$1" in
  -print-file-name=*) name="${{1#-print-file-name=}}"; if [ -f "{libs}/$name" ]; then echo "{libs}/$name"; else echo "$name"; fi ;;
  *) echo "$@" > "{log}" ;;
esac
""")
    (bin_dir / "gcc").chmod(0o755)
    sources = tmp_path / "fmu" / "sources"
    sources.mkdir(parents=True)
    (sources / "build.sh").write_text(build_script("Cabin"))
    subprocess.run(["sh", str(sources / "build.sh")], check=True,
                   env={**os.environ, "PATH": f"{bin_dir}{os.pathsep}{os.environ['PATH']}"})
    args = log.read_text().split()
    assert args[-1] == "-lm" and "-l:libsundials_nvecserial.a" in args
    if sundials == 7:     # after every library that needs it
        assert args[-2] == "-l:libsundials_core.a"
    else:
        assert "-l:libsundials_core.a" not in args


@pytest.fixture
def rc_data(tmp_path, monkeypatch):
    """BuildTests.RCNetwork with a data file that is the home of C1 and of T_amb's start."""
    from hevcool.fmu_builder import defaults

    data = tmp_path / "data"
    data.mkdir()
    (data / "rc.toml").write_text('[parameters.C1]\nvalue = 800.0\nsource = "test"\n\n'
                                  '[parameters.T_amb]\nvalue = 300.0\nsource = "test"\n')
    monkeypatch.setattr(defaults, "DATA_DIR", data)
    monkeypatch.setitem(defaults.MODEL_DEFAULTS, "BuildTests.RCNetwork", (defaults.Table("rc.toml", "parameters"),))
    monkeypatch.setitem(fmu_builder.FMUS, "RCData", "BuildTests.RCNetwork")
    return data / "rc.toml"


def test_data_file_values_become_the_fmus_defaults(rc_data, tmp_path):
    """pymoca path: the data file's values replace the .mo's nominal ones (C1 = 500, T_amb start
    310) as the FMU's defaults, parameters bound to C1 follow, and the file is in the rebuild hash."""
    from hevcool.fmu_builder.defaults import fmu_mismatches

    guid = fmu_builder.source_guid("BuildTests.RCNetwork", LIBRARY)
    fmu, _ = fmu_builder.build_fmu("RCData", out_dir=tmp_path / "out", library=LIBRARY)
    with zipfile.ZipFile(fmu) as z:
        variables = {v.get("name"): v for v in ET.fromstring(z.read("modelDescription.xml")).iter("ScalarVariable")}
    assert float(variables["C1"].find("Real").get("start")) == 800.0
    assert float(variables["T_amb"].find("Real").get("start")) == 300.0
    assert fmu_mismatches(fmu, "BuildTests.RCNetwork") == []
    with FMUModel(fmu) as model:
        model.initialize()
        assert model.get(["c2.C"])[0] == 1600.0  # C2 = 2 C1
    rc_data.write_text(rc_data.read_text().replace("800.0", "900.0"))
    assert fmu_builder.source_guid("BuildTests.RCNetwork", LIBRARY) != guid
    assert fmu_mismatches(fmu, "BuildTests.RCNetwork") == [
        "RCData.fmu: C1 defaults to 800.0, rc.toml parameters has 900.0"]


def test_data_file_value_for_a_bound_or_unknown_parameter_is_a_one_line_error(rc_data, tmp_path):
    rc_data.write_text('[parameters.C2]\nvalue = 1.0\nsource = "test"\n')
    with pytest.raises(fmu_builder.BuildError, match=r"^BuildTests\.RCNetwork: parameter C2 is bound to an expression"):
        fmu_builder.build_fmu("RCData", out_dir=tmp_path / "out", library=LIBRARY)
    rc_data.write_text('[parameters.C3]\nvalue = 1.0\nsource = "test"\n')
    with pytest.raises(fmu_builder.BuildError, match=r"rc\.toml: C3 is not declared by BuildTests\.RCNetwork$"):
        fmu_builder.build_fmu("RCData", out_dir=tmp_path / "out", library=LIBRARY)


def test_omc_builds_a_wrapper_with_the_data_file_values(rc_data, monkeypatch, tmp_path):
    """omc path (a fake omc that keeps its script): the build writes ``RCData_defaults extends
    BuildTests.RCNetwork(...)`` beside the FMU, loads it after the library and builds it."""
    from hevcool.fmu_builder import omc

    fake = tmp_path / "bin" / "omc"
    fake.parent.mkdir()
    kept = tmp_path / "kept.mos"
    fake.write_text(f'#!/bin/sh\n[ "$1" = --version ] && echo "OpenModelica v0.0.0" && exit 0\ncp "$1" {kept}\nexit 3\n')
    fake.chmod(0o755)
    monkeypatch.setenv("PATH", f"{fake.parent}:{os.environ['PATH']}")
    omc.omc_version.cache_clear()
    try:
        with pytest.raises(fmu_builder.BuildError, match=r"^omc failed to build RCData_defaults"):
            fmu_builder.build_fmu("RCData", out_dir=tmp_path / "out", library=LIBRARY, tool="omc")
    finally:
        omc.omc_version.cache_clear()
    wrapper = tmp_path / "out" / "RCData.defaults.mo"
    assert wrapper.read_text() == (
        'model RCData_defaults "Two capacities in series between a prescribed temperature and each other"\n'
        "  extends BuildTests.RCNetwork(\n"
        "    C1 = 800.0,\n"
        "    T_amb(start = 300.0));\n"
        "end RCData_defaults;\n")
    script = kept.read_text()
    assert script.index(f'loadFile("{LIBRARY.resolve() / "package.mo"}")') < script.index(f'loadFile("{wrapper.resolve()}")')
    assert 'buildModelFMU(RCData_defaults, version="2.0", fmuType="cs", fileNamePrefix="RCData")' in script


def test_wrapper_nests_component_modifiers_and_keeps_the_experiment():
    """The thermal system's circuit values are modifiers of its component ``refrigeration``."""
    from hevcool.fmu_builder.defaults import wrapper_text

    text = wrapper_text("ThermalSystem_R1234yf", "HEVCooling.Systems.ThermalSystemFMU_R1234yf",
                        {"refrigeration.V_d": ("parameter", 3.3e-05), "refrigeration.m_charge_start": ("parameter", 0.77),
                         "P_pump_nominal": ("parameter", 25.0), "constantCoefficients": ("parameter", False)},
                        "Thermal system", {"StopTime": 1800.0, "Tolerance": 1e-06})
    assert text == (
        'model ThermalSystem_R1234yf_defaults "Thermal system"\n'
        "  extends HEVCooling.Systems.ThermalSystemFMU_R1234yf(\n"
        "    P_pump_nominal = 25.0,\n"
        "    constantCoefficients = false,\n"
        "    refrigeration(\n"
        "      V_d = 3.3e-05,\n"
        "      m_charge_start = 0.77));\n"
        "  annotation(experiment(StopTime=1800.0, Tolerance=1e-06));\n"
        "end ThermalSystem_R1234yf_defaults;\n")
