"""Shared fixtures: the project's FMUs, built from source (incrementally) before the tests use them."""

import cabin_equations
import pytest

from hevcool import fmu_builder


@pytest.fixture(scope="session")
def project_fmus():
    """Path of every FMU of the project, by name; builds what is out of date."""
    return {name: fmu_builder.build_fmu(name)[0] for name in fmu_builder.FMUS}


@pytest.fixture(scope="module")
def cabin_params():
    """The cabin parameters of ``data/cabin.toml`` as the reference equations read them."""
    return cabin_equations.load_parameters()


@pytest.fixture(scope="module")
def cabin_toml():
    """``data/cabin.toml`` as read by the reference equations (scenarios, calibration)."""
    return cabin_equations.load_toml()
