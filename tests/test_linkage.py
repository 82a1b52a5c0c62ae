"""The FMU binaries depend only on libc and libm: CVODE is linked statically."""

import subprocess
import zipfile

import pytest

from hevcool import fmu_builder


@pytest.mark.parametrize("name", sorted(fmu_builder.FMUS))
def test_binary_needs_only_libc_and_libm(project_fmus, name, tmp_path):
    with zipfile.ZipFile(project_fmus[name]) as z:
        z.extract(f"binaries/linux64/{name}.so", tmp_path)
    dynamic = subprocess.run(["readelf", "-d", str(tmp_path / "binaries" / "linux64" / f"{name}.so")],
                             capture_output=True, text=True, check=True).stdout
    needed = sorted(line.split("[")[1].split("]")[0] for line in dynamic.splitlines() if "(NEEDED)" in line)
    assert set(needed) <= {"libc.so.6", "libm.so.6"}, needed
    exported = subprocess.run(["nm", "-D", "--defined-only", str(tmp_path / "binaries" / "linux64" / f"{name}.so")],
                              capture_output=True, text=True, check=True).stdout
    symbols = {line.split()[-1] for line in exported.splitlines() if line.strip()}
    assert not any(s.startswith(("CVode", "N_V", "SUN")) for s in symbols), "CVODE symbols must stay private"
    assert "fmi2DoStep" in symbols and "fmi2GetDerivatives" in symbols
