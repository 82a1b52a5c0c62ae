"""Every FMU of the project builds from source and validates with zero problems."""

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from hevcool import fmu_builder


@pytest.mark.parametrize("name", sorted(fmu_builder.FMUS))
def test_fmu_validates(project_fmus, name):
    assert validate_fmu(str(project_fmus[name])) == []


@pytest.mark.parametrize("name", sorted(fmu_builder.FMUS))
def test_fmu_is_self_contained_co_simulation(project_fmus, name):
    md = read_model_description(str(project_fmus[name]))
    assert md.coSimulation is not None  # Model Exchange where safe: test_fmi_conformance
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    assert outputs and inputs
    assert all(v.description for v in inputs + outputs), "every input and output has a description"
    assert all(v.unit is not None for v in inputs + outputs if v.type == "Real"), "every input and output has a unit"
