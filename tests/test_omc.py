"""The OpenModelica build path (needs ``omc`` on PATH): every FMU builds with omc from the same
sources, validates, and reproduces the committed omc reference trace of its standard scenario.

The omc FMUs are built once per session into ``fmus/omc/``, with the incremental stamps of
``make build-fmus TOOL=omc``: a second session rebuilds nothing.
"""

import os

import numpy as np
import pytest
from fmpy.validation import validate_fmu

import make_omc_reference
import omc_scenarios
from hevcool import fmu_builder
from hevcool.fmu_builder.omc import OMCError, build_with_omc, omc_available

pytestmark = [
    pytest.mark.omc,
    pytest.mark.skipif(not omc_available(), reason="OpenModelica's omc is not on PATH (the pymoca path is tested)"),
]


@pytest.fixture(scope="session")
def omc_fmus():
    """``get(name)``: the omc-built FMU, built on first use; a failed build fails every test that
    needs it with omc's message, without building again."""
    built, failed = {}, {}

    def get(name):
        if name in failed:
            pytest.fail(failed[name])
        if name not in built:
            try:
                built[name] = fmu_builder.build_fmu(name, tool="omc")[0]
            except OMCError as exc:
                failed[name] = f"{name}: {exc}"
                pytest.fail(failed[name])
        return built[name]

    return get


@pytest.mark.parametrize("name", sorted(fmu_builder.FMUS))
def test_omc_fmu_validates(omc_fmus, name):
    assert validate_fmu(str(omc_fmus(name))) == []


@pytest.mark.parametrize("name", sorted(omc_scenarios.scenarios()))
def test_omc_fmu_reproduces_its_reference_trace(omc_fmus, name):
    """The committed trace is what omc gives for today's sources (else regenerate it with
    make_omc_reference.py): the same build of the same sources runs the same arithmetic."""
    scenario = omc_scenarios.scenarios()[name]
    ref = omc_scenarios.load_reference(make_omc_reference.reference_path(name))
    df = omc_scenarios.run(omc_fmus(name), scenario, make_omc_reference.STEP_S)
    assert list(df.columns) == list(ref.columns) and len(df) == len(ref)
    scale = ref.abs().max() + 1e-300
    worst = ((df - ref).abs().max() / scale).max()
    assert worst < 1e-8, f"{name} differs from its omc reference by {worst:.1e} of a variable's range"


def test_omc_error_is_quoted(tmp_path):
    """A model omc rejects: the exception quotes omc's error line and names the kept log."""
    lib = tmp_path / "Broken"
    lib.mkdir()
    (lib / "package.mo").write_text('package Broken\n  model M\n    Real x;\n  equation\n'
                                    '    der(x) = -y;\n  end M;\nend Broken;\n')
    with pytest.raises(OMCError, match=r"omc failed to build Broken\.M: .*Error.*\by\b.*\(log: .*M\.omc\.log\)"):
        build_with_omc("Broken.M", "M", lib, tmp_path / "M.fmu")
    assert "Error" in (tmp_path / "M.omc.log").read_text()


def test_missing_library_is_one_line_error(tmp_path):
    with pytest.raises(OMCError, match=r"omc could not load .*nowhere"):
        build_with_omc("Nothing.M", "M", tmp_path / "nowhere", tmp_path / "M.fmu")


def test_ompython_driver(tmp_path):
    """As root omc refuses to serve OMPython: a clear error at once; as a user it builds."""
    if os.geteuid() == 0:
        with pytest.raises(OMCError, match="root; use the script driver"):
            fmu_builder.build_fmu("Battery", out_dir=tmp_path, tool="omc", omc_driver="ompython")
    else:
        path, rebuilt = fmu_builder.build_fmu("Battery", out_dir=tmp_path, tool="omc", omc_driver="ompython")
        assert rebuilt and validate_fmu(str(path)) == []
        assert np.isfinite(omc_scenarios.run(path, omc_scenarios.scenarios()["Battery"], 1.0).to_numpy()).all()
