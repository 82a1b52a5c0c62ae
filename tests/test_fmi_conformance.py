"""FMI 2.0 conformance of the project's FMUs, checked with tools that are not the builder itself.

* modelDescription.xml against the FMI 2.0 XSD schema (``tests/fmi-schema``, see its README);
* the status codes and states of the FMI 2.0 Co-Simulation state machine, through raw FMI calls;
* the binaries' glibc symbol versions (``objdump -T``) and a rebuild from ``sources/`` alone;
* the declared dependencies against finite changes of the inputs;
* Model Exchange in fmpy's CVODE where it is declared, and not declared where it would fail.
"""

import shutil
import subprocess
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2Discard, fmi2Error, fmi2LastSuccessfulTime, fmi2Terminated

from hevcool import fmu_builder
from hevcool.fmu_builder.compile import GLIBC_BASELINE, build_command, compile_binary, glibc_versions
from hevcool.fmu import FMUError, FMUModel

SCHEMA = Path(__file__).parent / "fmi-schema" / "fmi2ModelDescription.xsd"
NAMES = sorted(fmu_builder.FMUS)


def _description(path) -> ET.Element:
    with zipfile.ZipFile(path) as z:
        return ET.fromstring(z.read("modelDescription.xml"))


@pytest.fixture(scope="module")
def schema():
    lxml = pytest.importorskip("lxml.etree")
    return lxml.XMLSchema(lxml.parse(str(SCHEMA)))


@pytest.mark.parametrize("name", NAMES)
def test_model_description_validates_against_the_fmi2_schema(project_fmus, schema, name):
    import lxml.etree

    with zipfile.ZipFile(project_fmus[name]) as z:
        document = lxml.etree.fromstring(z.read("modelDescription.xml"))
    assert schema.validate(document), str(schema.error_log)


def test_the_schema_rejects_what_it_should(project_fmus, schema):
    """The validation can fail: a variable without a type element is refused."""
    import lxml.etree

    with zipfile.ZipFile(project_fmus["Battery"]) as z:
        document = lxml.etree.fromstring(z.read("modelDescription.xml"))
    variable = document.find("ModelVariables/ScalarVariable")
    variable.remove(variable[0])
    assert not schema.validate(document)


@pytest.mark.parametrize("name", NAMES)
def test_metadata_is_complete(project_fmus, name):
    root = _description(project_fmus[name])
    experiment = root.find("DefaultExperiment")
    assert float(experiment.get("stopTime")) > float(experiment.get("startTime"))
    units = list(root.iter("Unit"))
    assert units and all(u.find("BaseUnit") is not None for u in units), [u.get("name") for u in units]
    variables = list(root.iter("ScalarVariable"))
    assert all(v.get("description") for v in variables), [v.get("name") for v in variables if not v.get("description")]
    for interface in ("ModelExchange", "CoSimulation"):
        element = root.find(interface)
        if element is not None:
            files = [f.get("name") for f in element.iter("File")]
            with zipfile.ZipFile(project_fmus[name]) as z:
                assert files and all(f"sources/{f}" in z.namelist() for f in files)
    structure = root.find("ModelStructure")
    for unknown in list(structure.find("Outputs")) + list(structure.find("Derivatives") or []):
        assert unknown.get("dependencies") is not None


def test_units_and_booleans_of_the_cabin(project_fmus):
    root = _description(project_fmus["Cabin"])
    units = {u.get("name"): u.find("BaseUnit").attrib for u in root.iter("Unit")}
    assert units["W"] == {"kg": "1", "m": "2", "s": "-3"}
    assert units["J/(kg.K)"] == {"m": "2", "s": "-2", "K": "-1"}
    assert root.find("DefaultExperiment").get("stopTime") == "21600.0"  # experiment(StopTime=21600)
    flag = next(v for v in root.iter("ScalarVariable") if v.get("name") == "constantCoefficients")
    assert flag.find("Boolean").get("start") == "false" and flag.find("Real") is None


def test_boolean_parameter_is_set_and_read_as_a_boolean(project_fmus):
    with FMUModel(project_fmus["Cabin"], parameters={"constantCoefficients": True}) as cabin:
        assert cabin.get(["constantCoefficients", "leakage.constantCoefficients"]).tolist() == [1.0, 1.0]
        with pytest.raises(ValueError, match="constantCoefficients is a Boolean: 0.5"):
            cabin.set({"constantCoefficients": 0.5})
    with FMUModel(project_fmus["Cabin"]) as cabin:
        assert cabin.get(["constantCoefficients"])[0] == 0.0


# -- dependencies ----------------------------------------------------------------------------


def _dependencies(root):
    variables = list(root.iter("ScalarVariable"))
    name = {i + 1: v.get("name") for i, v in enumerate(variables)}
    return {name[int(u.get("index"))]: {name[int(k)] for k in u.get("dependencies").split()}
            for u in root.find("ModelStructure/Outputs")}


@pytest.mark.parametrize("name, inputs", [
    ("Cabin", {"T_amb": 308.15, "phi_amb": 0.4, "SI": 800.0, "v_veh": 10.0, "m_flow_vent": 0.1, "T_vent": 290.0,
               "W_vent": 0.008, "n_pas": 1.0, "Q_flow_batt": 50.0, "f_fresh": 0.3}),
    ("Battery", None),
])
def test_outputs_depend_on_no_input_they_do_not_list(project_fmus, name, inputs):
    """Changing an input that an output does not list leaves the output unchanged at the same
    state; every input listed by some output changes at least one of them."""
    path = project_fmus[name]
    root = _description(path)
    depends = _dependencies(root)
    with FMUModel(path) as model:
        base = inputs or {n: float(model.variables[n].start) for n in model.inputs}
        model.initialize(base)
        outputs = [n for n in model.outputs if model.variables[n].type == "Real"]
        before = model.get(outputs)
        for u in model.inputs:
            value = base[u]
            var = model.variables[u]
            changed = value * 1.01 + 0.01
            if var.max is not None and changed > float(var.max):
                changed = value * 0.99 - 0.01
            model.set({u: changed})
            after = model.get(outputs)
            model.set({u: value})
            moved = {o for o, a, b in zip(outputs, after, before) if a != b}
            listed = {o for o in outputs if u in depends[o]}
            assert moved <= listed, (u, moved - listed)
            if listed:
                assert moved, (u, "is listed but changes nothing")


def test_dependencies_of_known_structures(tmp_path, monkeypatch):
    """RCNetwork: T1 = c1.T (a state), Q_amb = G (T_amb - c1.T); NonlinearLoop: z^3 + z = u + x."""
    library = Path(__file__).parent / "modelica" / "BuildTests"
    for name in ("RCNetwork", "NonlinearLoop"):
        monkeypatch.setitem(fmu_builder.FMUS, name, f"BuildTests.{name}")
    rc = _dependencies(_description(fmu_builder.build_fmu("RCNetwork", out_dir=tmp_path, library=library)[0]))
    assert rc == {"T1": {"c1.T"}, "Q_amb": {"T_amb", "c1.T"}}
    loop = _dependencies(_description(fmu_builder.build_fmu("NonlinearLoop", out_dir=tmp_path, library=library)[0]))
    assert loop == {"z": {"u", "x"}}


# -- the binary ------------------------------------------------------------------------------


@pytest.mark.parametrize("name", NAMES)
def test_binary_loads_on_glibc_2_17(project_fmus, name, tmp_path):
    with zipfile.ZipFile(project_fmus[name]) as z:
        binary = tmp_path / f"{name}.so"
        binary.write_bytes(z.read(f"binaries/linux64/{name}.so"))
    versions = glibc_versions(binary)
    assert versions and max(versions.values()) <= GLIBC_BASELINE, versions
    assert versions.get("exp", GLIBC_BASELINE) < (2, 29)  # pinned to its old version where used


def test_rebuilding_from_sources_reproduces_the_binary(project_fmus, tmp_path):
    with zipfile.ZipFile(project_fmus["Battery"]) as z:
        z.extractall(tmp_path)
    binary = tmp_path / "binaries" / "linux64" / "Battery.so"
    original = binary.read_bytes()
    binary.unlink()
    shutil.rmtree(tmp_path / "binaries")
    subprocess.run(["sh", str(tmp_path / "sources" / "build.sh")], check=True)
    assert binary.read_bytes() == original


def _sources_with(tmp_path, body: str) -> Path:
    sources = tmp_path / "sources"
    sources.mkdir()
    (sources / "fmu_runtime.c").write_text(body)
    (sources / "build.sh").write_text(
        "cd \"$(dirname \"$0\")\" && mkdir -p ../binaries/linux64 && "
        + " ".join(build_command("T")) + "\n")
    return sources


def test_build_refuses_implicit_declarations(tmp_path):
    sources = _sources_with(tmp_path, "double f(double x) { return undeclared_function(x); }\n")
    with pytest.raises(RuntimeError, match="implicit declaration of function .undeclared_function"):
        compile_binary(sources, "T")


def test_build_refuses_undefined_symbols(tmp_path):
    sources = _sources_with(tmp_path, "double missing(double);\ndouble f(double x) { return missing(x); }\n")
    with pytest.raises(RuntimeError, match="undefined reference to .missing"):
        compile_binary(sources, "T")


# -- the FMI 2.0 state machine, through raw calls --------------------------------------------


class Slave:
    """An fmpy FMU2Slave of an FMU with its log; closes and cleans up."""

    def __init__(self, path):
        self.md = read_model_description(str(path))
        self.dir = extract(str(path))
        self.log = []
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir, modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName="test")
        self.fmu.instantiate(callbacks=None, loggingOn=False)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}

    def initialize(self):
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def status(self, call, *args):
        try:
            call(*args)
            return 0
        except FMICallException as exc:
            return exc.status

    def close(self):
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


@pytest.fixture
def refrigeration(project_fmus):
    slave = Slave(project_fmus["Refrigeration"])
    yield slave
    slave.close()


def test_out_of_range_input_is_discarded_and_the_instance_goes_on(refrigeration):
    s = refrigeration
    s.initialize()
    before = s.fmu.getReal([s.vr["m_flow_blower"]])[0]
    assert s.status(s.fmu.setReal, [s.vr["m_flow_blower"]], [-1.0]) == fmi2Discard
    assert s.fmu.getReal([s.vr["m_flow_blower"]])[0] == before  # not applied
    s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.0)  # still usable
    assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == 1.0


def test_failed_step_is_discarded_and_stops_where_the_integrator_stopped(refrigeration):
    """n_comp = 3000 rad/s (29 000 rpm) is inside the declared range but beyond what the circuit
    can follow: CVODE gives up within the step."""
    s = refrigeration
    s.initialize()
    s.fmu.setReal([s.vr["n_comp"]], [3000.0])
    assert s.status(s.fmu.doStep, 0.0, 100.0) == fmi2Discard
    reached = s.fmu.getRealStatus(fmi2LastSuccessfulTime)
    assert 0.0 <= reached < 100.0
    assert s.fmu.getBooleanStatus(fmi2Terminated)
    assert np.all(np.isfinite(s.fmu.getReal([s.vr["p_suc"], s.vr["p_dis"]])))  # getters stay available
    assert s.status(s.fmu.doStep, reached, 1.0) == fmi2Error  # no further step from stepFailed
    s.fmu.reset()  # and a reset brings it back
    s.initialize()
    s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.0)


def test_getters_work_in_the_error_state(refrigeration):
    s = refrigeration
    s.initialize()
    p_suc = s.fmu.getReal([s.vr["p_suc"]])[0]
    assert s.status(s.fmu.setReal, [s.vr["p_suc"]], [1e5]) == fmi2Error  # an output cannot be set
    assert s.fmu.getReal([s.vr["p_suc"]])[0] == p_suc
    assert s.status(s.fmu.doStep, 0.0, 1.0) == fmi2Error


def test_fmpy_stops_cleanly_at_the_last_successful_time(project_fmus):
    result = simulate_fmu(str(project_fmus["Refrigeration"]), stop_time=100.0, output_interval=10.0,
                          start_values={"n_comp": 3000.0}, output=["p_suc"])
    assert 0.0 <= result["time"][-1] < 100.0


def test_convergence_failure_names_the_integrators_time(tmp_path, monkeypatch):
    library = Path(__file__).parent / "modelica" / "BuildTests"
    monkeypatch.setitem(fmu_builder.FMUS, "LoopFailsInStep", "BuildTests.LoopFailsInStep")
    path, _ = fmu_builder.build_fmu("LoopFailsInStep", out_dir=tmp_path, library=library)
    with FMUModel(path) as model:
        model.initialize()
        with pytest.raises(FMUError) as failure:
            model.step(10.0)
    times = [float(m.split("converge at t = ")[1].split(" s")[0]) for m in failure.value.log if "converge at t" in m]
    assert times and all(4.9 < t < 5.1 for t in times), failure.value.log


# -- Model Exchange --------------------------------------------------------------------------


@pytest.mark.parametrize("name", NAMES)
def test_model_exchange_is_declared_only_where_it_is_safe(project_fmus, name):
    root = _description(project_fmus[name])
    declared = root.find("ModelExchange") is not None
    expected = name not in ("Refrigeration", "Refrigeration_R1234yf", "ThermalSystem", "ThermalSystem_R1234yf")
    assert declared == expected


def _steps(times, levels, names):
    rows = []
    for k, (t, level) in enumerate(zip(times, levels)):
        if k:
            rows.append((t,) + tuple(levels[k - 1]))
        rows.append((t,) + tuple(level))
    rows.append((times[-1] + (times[1] - times[0]),) + tuple(levels[-1]))
    return np.array(rows, dtype=[("time", float)] + [(n, float) for n in names])


def test_cabin_model_exchange_runs_through_input_steps(project_fmus):
    """fmpy's CVODE on the cabin's Model Exchange interface, through steps of the ventilation, the
    vehicle speed and the sun every 300 s, agrees with the Co-Simulation interface."""
    levels = [(0.0, 308.15, 0.0, 800.0), (0.12, 283.15, 20.0, 800.0), (0.02, 290.15, 36.0, 0.0),
              (0.15, 278.15, 0.0, 1200.0)] * 3
    signals = _steps(np.arange(0.0, 3600.0, 300.0), levels, ["m_flow_vent", "T_vent", "v_veh", "SI"])
    common = dict(stop_time=3600.0, input=signals, start_values=dict(T_amb=308.15, phi_amb=0.4, W_vent=0.008),
                  relative_tolerance=1e-6, output=["T_air"])
    me = simulate_fmu(str(project_fmus["Cabin"]), fmi_type="ModelExchange", output_interval=10.0, **common)
    cs = simulate_fmu(str(project_fmus["Cabin"]), fmi_type="CoSimulation", output_interval=10.0, **common)
    assert me["time"][-1] == 3600.0
    # the CS master holds an input over a step where the ME master interpolates: compare between steps
    settled = (cs["time"] % 300.0) > 200.0
    me_at_cs = np.interp(cs["time"], me["time"], me["T_air"])
    assert np.max(np.abs(me_at_cs[settled] - cs["T_air"][settled])) < 0.05


@pytest.mark.parametrize("name", ["RefrigerationRating"])
def test_model_exchange_default_experiment_runs_in_fmpy(name, project_fmus):
    """What fmusim and fmpy do with an FMU and nothing else: Model Exchange with the
    DefaultExperiment's step size as output interval and its tolerance, fmpy's CVODE (at most 500
    steps between outputs). RefrigerationRating's 30 s stopped at t = 1.06 s ("CVode mxstep steps
    taken before reaching tout": the rigs' fast start needs more in its first seconds); 1 s runs."""
    experiment = read_model_description(str(project_fmus[name])).defaultExperiment
    start, stop, step, tolerance = (float(v) for v in (experiment.startTime, experiment.stopTime,
                                                       experiment.stepSize, experiment.tolerance))
    result = simulate_fmu(str(project_fmus[name]), fmi_type="ModelExchange", start_time=start, stop_time=stop,
                          output_interval=step, relative_tolerance=tolerance)
    assert result["time"][-1] == pytest.approx(stop)
    assert np.isfinite(result["Q_evap"]).all() and result["Q_evap"][-1] > 0.0
