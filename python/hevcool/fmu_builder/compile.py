"""The FMU's C sources -> its Linux shared library, by a build script that ships in ``sources/``.

The script (``sources/build.sh``) is the one place the compiler command is written: the builder runs
it, and anyone can run it again on the unzipped FMU to rebuild the binary from ``sources/`` alone
(gcc, the static CVODE libraries of SUNDIALS 6 or 7 and SuiteSparse's KLU are all it needs; the
result is the same file). It refuses undefined symbols and implicit declarations, so that a binary which would fail to
load (e.g. built against a SUNDIALS whose API changed) is never written. After linking, every
versioned glibc symbol is checked against :data:`GLIBC_BASELINE`, the oldest glibc the FMUs load on.
"""

from __future__ import annotations

import platform
import re
import shlex
import subprocess
from pathlib import Path

__all__ = ["SUNDIALS_LIBRARIES", "KLU_LIBRARIES", "GLIBC_BASELINE", "WRAPPED_FUNCTIONS", "build_script", "compile_binary",
           "glibc_versions"]

#: Static CVODE libraries linked into every FMU (Debian's libsundials-dev), with the sparse direct
#: solver KLU that CVODE's Newton iteration uses (SuiteSparse: Debian's libsuitesparse-dev)
SUNDIALS_LIBRARIES = (
    "sundials_cvode",
    "sundials_sunlinsolklu",
    "sundials_sunmatrixsparse",
    "sundials_sunmatrixdense",
    "sundials_nvecserial",
)
KLU_LIBRARIES = ("klu", "amd", "colamd", "btf", "suitesparseconfig")
#: where SuiteSparse installs klu.h (Debian, Ubuntu, Fedora), which sunlinsol_klu.h includes
SUITESPARSE_INCLUDE = "/usr/include/suitesparse"

#: Highest glibc symbol version the binaries may need: glibc 2.17 (CentOS 7, the manylinux2014
#: baseline) and later load them.
GLIBC_BASELINE = (2, 17)

#: libm functions whose default symbol version is newer than the baseline (glibc 2.29 gave exp,
#: log, pow, exp2 and log2 new versions without the SVID error handling; the results are the same).
#: The link redirects them (``--wrap``) to ``fmu_runtime.c``'s wrappers, which call the baseline
#: version of the same function.
WRAPPED_FUNCTIONS = ("exp", "log", "pow", "exp2", "log2")

#: -O2 rather than -O1: the thermal system's doStep takes 12 % less CPU (the same results, bitwise);
#: building all seven FMUs takes 213 instead of 143 s of CPU
C_FLAGS = ("-O2", "-fPIC", "-std=gnu11", "-fvisibility=hidden", "-Wno-unused-parameter",
           "-Werror=implicit-function-declaration", "-I.", f"-I{SUITESPARSE_INCLUDE}")
LINK_FLAGS = ("-shared", "-Wl,--no-undefined", "-Wl,--exclude-libs,ALL", "-Wl,-Bsymbolic")


def _glibc_wrapping() -> list[str]:
    """Link options that pin the libm symbols to their baseline versions (x86_64 and aarch64 glibc)."""
    if platform.system() != "Linux" or platform.machine() not in ("x86_64", "aarch64"):
        return []
    return ["-DHEVCOOL_PIN_GLIBC_SYMBOLS", "-Wl," + ",".join(f"--wrap={f}" for f in WRAPPED_FUNCTIONS)]


#: SUNDIALS 7 moved what the CVODE libraries share (SUNLinSolFree, SUNMatDestroy, N_VDestroy, ...)
#: into this library, linked after the others when it exists (SUNDIALS 6 has none)
SUNDIALS_CORE = "sundials_core"


def build_command(identifier: str) -> list[str]:
    """The gcc command, run in ``sources/``, that writes ``../binaries/linux64/IDENTIFIER.so``
    (``build.sh`` adds ``-l:libsundials_core.a`` before ``-lm`` where SUNDIALS 7 has it)."""
    return ["gcc", *C_FLAGS, *LINK_FLAGS, *_glibc_wrapping(), "fmu_runtime.c",
            "-o", f"../binaries/linux64/{identifier}.so",
            *[f"-l:lib{name}.a" for name in SUNDIALS_LIBRARIES + KLU_LIBRARIES], "-lm"]


def build_script(identifier: str) -> str:
    """``sources/build.sh``: rebuilds the binary from the sources next to it."""
    *command, libm = build_command(identifier)
    command = " ".join(shlex.quote(a) for a in command)
    return f"""#!/bin/sh
# Rebuilds binaries/linux64/{identifier}.so from the sources in this folder. Needs gcc, the static
# CVODE libraries of SUNDIALS 6 or 7 and SuiteSparse's KLU on the linker's search path (Debian:
# apt-get install libsundials-dev libsuitesparse-dev). The sources are fmu_runtime.c, which includes model.h (generated tables) and
# model_functions.c (CasADi-generated model functions), and the FMI 2.0 headers fmi2*.h.
set -e
cd "$(dirname "$0")"
mkdir -p ../binaries/linux64
# SUNDIALS 7 keeps what the CVODE libraries share in lib{SUNDIALS_CORE}.a; SUNDIALS 6 has none
core=""
if [ -f "$(gcc -print-file-name=lib{SUNDIALS_CORE}.a)" ]; then core="-l:lib{SUNDIALS_CORE}.a"; fi
{command} $core {libm}
"""


def _check_libraries() -> None:
    for names, package in ((SUNDIALS_LIBRARIES, "libsundials-dev"), (KLU_LIBRARIES, "libsuitesparse-dev")):
        for name in names:
            found = subprocess.run(["gcc", f"-print-file-name=lib{name}.a"], capture_output=True, text=True).stdout.strip()
            if not Path(found).is_absolute() or not Path(found).is_file():
                raise FileNotFoundError(
                    f"lib{name}.a is not on gcc's library path: install Debian's {package} "
                    f"(apt-get install {package})"
                )


def glibc_versions(binary: Path) -> dict[str, tuple[int, int]]:
    """The glibc version each dynamic symbol of ``binary`` needs (``objdump -T``)."""
    table = subprocess.run(["objdump", "-T", str(binary)], capture_output=True, text=True, check=True).stdout
    versions = {}
    for line in table.splitlines():
        match = re.search(r"\(?GLIBC_(\d+)\.(\d+)(?:\.\d+)?\)?\s+(\S+)$", line)
        if match:
            versions[match.group(3)] = (int(match.group(1)), int(match.group(2)))
    return versions


def compile_binary(sources: Path, identifier: str) -> Path:
    """Run ``sources/build.sh``; returns the binary, checked against the glibc baseline."""
    _check_libraries()
    result = subprocess.run(["sh", str(sources / "build.sh")], capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"gcc failed for {identifier}:\n{result.stderr[-4000:]}")
    binary = sources.parent / "binaries" / "linux64" / f"{identifier}.so"
    if platform.system() == "Linux":
        newer = {s: v for s, v in glibc_versions(binary).items() if v > GLIBC_BASELINE}
        if newer:
            listed = ", ".join(f"{s}@GLIBC_{v[0]}.{v[1]}" for s, v in sorted(newer.items()))
            raise RuntimeError(
                f"{identifier}.so needs glibc symbols newer than {GLIBC_BASELINE[0]}.{GLIBC_BASELINE[1]}: "
                f"{listed} (add them to hevcool.fmu_builder.compile.WRAPPED_FUNCTIONS)"
            )
    return binary
