"""Build the project's Modelica models into FMI 2.0 FMUs (Model Exchange + Co-Simulation).

Default path: pymoca (flattening) -> CasADi (symbolic DAE, tearing, C code) -> the project's FMI
runtime (``fmu_runtime.c``) -> gcc, statically linked with CVODE. With ``tool="omc"`` the same
sources go through OpenModelica (see :mod:`hevcool.fmu_builder.omc`). On both paths the
calibrated and derived values of the data files become the FMU's parameter defaults
(:mod:`hevcool.fmu_builder.defaults`).

Builds are incremental: a hash of the model's Modelica sources, its data-file values, the builder
and the tool is kept
beside each FMU (``NAME.fmu.sha256``; for the pymoca path it is also the FMU's GUID) with the hash
of the FMU file itself, and an FMU whose sources and file both match is not rebuilt: a truncated,
damaged or edited FMU is rebuilt.
"""

from __future__ import annotations

import hashlib
from importlib.metadata import version
from pathlib import Path

from .. import paths

__all__ = ["FMUS", "MODEL_EXCHANGE_TESTED", "BuildError", "build_fmu", "build_all", "default_out_dir", "source_guid"]

#: FMU name -> top-level Modelica class
FMUS = {
    "Cabin": "HEVCooling.Cabin.CabinFMU",
    "Battery": "HEVCooling.Battery.BatteryFMU",
    "Refrigeration": "HEVCooling.Refrigeration.RefrigerationFMU",
    "Refrigeration_R1234yf": "HEVCooling.Refrigeration.RefrigerationFMU_R1234yf",
    "RefrigerationRating": "HEVCooling.Refrigeration.Validation.RatingPoints",
    "ThermalSystem": "HEVCooling.Systems.ThermalSystemFMU",
    "ThermalSystem_R1234yf": "HEVCooling.Systems.ThermalSystemFMU_R1234yf",
}

#: FMUs that declare Model Exchange although their torn system is nonlinear, because the test-suite
#: runs them in fmpy's Model Exchange mode through input steps (tests/test_fmi_conformance.py); the
#: others follow :func:`hevcool.fmu_builder.model_description.declares_model_exchange`.
MODEL_EXCHANGE_TESTED = frozenset({"Cabin"})



def source_guid(model_name: str, library: Path, tool: str = "pymoca") -> str:
    """A GUID that changes whenever the model's sources, its data-file values or the builder change."""
    from .defaults import hash_text
    from .flatten import library_sources

    digest = hashlib.sha256(f"{tool}\n{model_name}\n{hash_text(model_name)}\n".encode())
    for path in library_sources(library):
        digest.update(str(path.relative_to(library)).encode())
        digest.update(path.read_bytes())
    here = Path(__file__).parent
    for path in sorted(here.glob("*.py")) + sorted(here.glob("*.c")):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    for package in ("pymoca", "casadi"):
        digest.update(version(package).encode())
    if tool == "omc":
        from .omc import omc_version

        digest.update(omc_version().encode())
    h = digest.hexdigest()
    return "{" + f"{h[:8]}-{h[8:12]}-{h[12:16]}-{h[16:20]}-{h[20:32]}" + "}"


def default_out_dir(tool: str = "pymoca") -> Path:
    """``fmus/`` for pymoca, ``fmus/omc/`` for omc: the two tools' FMUs share names and stamps
    would make each tool rebuild the other's."""
    return paths.fmu_dir() / "omc" if tool == "omc" else paths.fmu_dir()


def _stamp(fmu: Path) -> Path:
    return fmu.with_name(fmu.name + ".sha256")


class BuildError(RuntimeError):
    """An FMU cannot be built where it is asked for (a message for the user, no traceback)."""


def _file_hash(fmu: Path) -> str:
    return hashlib.sha256(fmu.read_bytes()).hexdigest()


def _up_to_date(fmu: Path, guid: str) -> bool:
    """The stamp names these sources and this very file: any change of the FMU (truncated,
    damaged, edited) makes it out of date."""
    try:
        return fmu.is_file() and _stamp(fmu).read_text().split() == [guid, _file_hash(fmu)]
    except OSError:
        return False


def build_fmu(name: str, out_dir: Path | None = None, library: Path | None = None,
              tool: str = "pymoca", force: bool = False, omc_driver: str = "script") -> tuple[Path, bool]:
    """Build FMU ``name`` (a key of :data:`FMUS`); returns (path, rebuilt). ``omc_driver``:
    how omc is run with ``tool="omc"`` (see :func:`hevcool.fmu_builder.omc.build_with_omc`)."""
    if name not in FMUS:
        raise KeyError(f"unknown FMU {name!r}; known: {', '.join(FMUS)}")
    library = Path(library or paths.modelica_library())
    out_dir = Path(out_dir or default_out_dir(tool))
    fmu = out_dir / f"{name}.fmu"
    guid = source_guid(FMUS[name], library, tool)
    if not force and _up_to_date(fmu, guid):
        return fmu, False
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise BuildError(f"the FMU folder {out_dir} cannot be made ({exc.strerror}); set HEVCOOL_FMU_DIR "
                         f"to a writable folder or run `make build-fmus`") from exc
    if tool not in ("pymoca", "omc"):
        raise ValueError(f"unknown build tool {tool!r} (pymoca or omc)")
    _stamp(fmu).unlink(missing_ok=True)
    from . import defaults
    from .flatten import class_interface

    description, experiment, declarations = class_interface(library, FMUS[name])
    values = defaults.resolve(FMUS[name], declarations)
    if tool == "omc":
        _build_omc(name, library, fmu, values, description, experiment, omc_driver)
    else:
        from .causalize import causalize
        from .codegen import write_fmu
        from .flatten import flatten_model

        flat = flatten_model(library, FMUS[name])
        defaults.apply_to_flat(flat, values)
        write_fmu(causalize(flat), name, guid, fmu, model_exchange=True if name in MODEL_EXCHANGE_TESTED else None)
    _stamp(fmu).write_text(f"{guid}\n{_file_hash(fmu)}\n")
    return fmu, True


def _build_omc(name, library, fmu, values, description, experiment, driver) -> None:
    """omc builds the model itself, or, if data files give it defaults, a wrapper class that
    extends it with them (``NAME.defaults.mo`` beside the FMU; the sources stay untouched)."""
    from . import defaults
    from .omc import build_with_omc

    if not values:
        build_with_omc(FMUS[name], name, library, fmu, driver=driver)
        return
    wrapper = fmu.with_name(f"{name}.defaults.mo")
    temporary = wrapper.with_name(wrapper.name + ".tmp")
    temporary.write_text(defaults.wrapper_text(name, FMUS[name], values, description, experiment), encoding="utf-8")
    temporary.replace(wrapper)
    build_with_omc(defaults.wrapper_class_name(name), name, library, fmu, driver=driver, extra_files=(wrapper,))


def build_all(names=None, **kwargs) -> list[tuple[Path, bool]]:
    return [build_fmu(n, **kwargs) for n in (names or FMUS)]
