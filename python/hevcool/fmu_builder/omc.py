"""The OpenModelica build path: the same Modelica sources, built by ``omc``.

Used by ``make build-fmus TOOL=omc`` where ``omc`` is on PATH. The FMU is FMI 2.0 Co-Simulation
with CVODE inside (``--fmiFlags=s:cvode``), its runtime linked statically.

omc runs a generated ``.mos`` script, one process per FMU, so that it works as root: omc refuses
to start as a server (``--interactive=zmq``, which OMPython needs) for the root user. The omc log
is kept beside the FMU (``NAME.omc.log``). ``driver="ompython"`` sends the same statements through
an OMPython session instead, for users who script omc that way (not as root).
"""

from __future__ import annotations

import functools
import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from . import BuildError

__all__ = ["OMC_FLAGS", "OMCError", "omc_available", "omc_version", "mos_statements", "build_with_omc"]

#: omc's command-line options of the build: CVODE as the Co-Simulation solver of the FMU
OMC_FLAGS = "--fmiFlags=s:cvode"
#: a stuck omc is stopped after this; the longest build on 2 cores takes 40 s (docs/openmodelica.md)
TIMEOUT_S = 3600.0
#: lines of omc's output that say why a build failed
_ERROR_LINE = re.compile(r"\b(Error|Internal error|Failed)\b|\berror:", re.IGNORECASE)
_MARK = "hevcool-result:"


class OMCError(BuildError):
    """omc is missing, cannot load the library or fails to build (one-line message)."""


def omc_available() -> bool:
    return shutil.which("omc") is not None


@functools.lru_cache(maxsize=1)
def omc_version() -> str:
    """omc's version line, e.g. "OpenModelica v1.26.9" (part of the incremental build's hash)."""
    if not omc_available():
        raise OMCError("omc (OpenModelica) is not on PATH; install OpenModelica or use --tool pymoca")
    run = subprocess.run(["omc", "--version"], capture_output=True, text=True, timeout=60)
    return run.stdout.strip() or run.stderr.strip()


def mos_statements(model_name: str, identifier: str, library: Path, extra_files=()) -> list[str]:
    """The scripting statements of one build; each result is printed after a marker line.
    ``extra_files``: further ``.mo`` files loaded after the library (the build's wrapper class)."""
    package = (Path(library) / "package.mo").resolve()
    return [
        f'setCommandLineOptions("{OMC_FLAGS}")',
        f'loadFile("{package.as_posix()}")',
        *(f'loadFile("{Path(f).resolve().as_posix()}")' for f in extra_files),
        f'buildModelFMU({model_name}, version="2.0", fmuType="cs", fileNamePrefix="{identifier}")',
    ]


def _script(statements: list[str]) -> str:
    lines = []
    for s in statements:
        lines += [f'print("{_MARK}{s.split("(")[0]}\\n");', f"{s};", "getErrorString();"]
    return "\n".join(lines) + "\n"


def _relevant(log: str, limit: int = 3) -> str:
    lines = [ln.strip().strip('"') for ln in log.splitlines() if _ERROR_LINE.search(ln)]
    return " | ".join(lines[:limit]) or (log.strip().splitlines() or ["no output"])[-1]


def _run_script(statements: list[str], workdir: Path, log_path: Path) -> str:
    script = workdir / "build.mos"
    script.write_text(_script(statements))
    try:
        run = subprocess.run(["omc", script.name], cwd=workdir, capture_output=True, text=True,
                             timeout=TIMEOUT_S)
        log = run.stdout + run.stderr
        if run.returncode != 0:
            log += f"\nomc exited with status {run.returncode}\n"
    except subprocess.TimeoutExpired as exc:
        log = f"{exc.stdout or ''}{exc.stderr or ''}\nomc did not finish within {TIMEOUT_S:.0f} s"
    log_path.write_text(log)
    return log


def _run_ompython(statements: list[str], workdir: Path, log_path: Path) -> str:
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        raise OMCError("omc refuses to run as a server (OMPython) for root; use the script driver")
    from OMPython import OMCSessionZMQ

    omc = OMCSessionZMQ()
    parts = []
    try:
        omc.sendExpression(f'cd("{workdir.as_posix()}")')
        for s in statements:
            parts += [f"{_MARK}{s.split('(')[0]}", repr(omc.sendExpression(s)),
                      str(omc.sendExpression("getErrorString()"))]
    finally:
        omc.sendExpression("quit()")
    log = "\n".join(parts) + "\n"
    log_path.write_text(log)
    return log


def _results(log: str) -> dict[str, str]:
    """{statement name: the output up to the next marker}"""
    out = {}
    for block in log.split(_MARK)[1:]:
        name, _, rest = block.partition("\n")
        out[name.strip()] = rest
    return out


def build_with_omc(model_name: str, identifier: str, library: Path, fmu_path: Path,
                   driver: str = "script", extra_files=()) -> Path:
    """Build ``model_name`` into ``fmu_path``; raises :class:`OMCError` naming omc's own error.
    ``extra_files``: ``.mo`` files loaded after the library (see :func:`mos_statements`)."""
    omc_version()  # a clear error if omc is missing
    run = {"script": _run_script, "ompython": _run_ompython}[driver]
    log_path = fmu_path.with_name(fmu_path.name.removesuffix(".fmu") + ".omc.log")
    with tempfile.TemporaryDirectory(prefix=f"hevcool-omc-{identifier}-") as tmp:
        log = run(mos_statements(model_name, identifier, library, extra_files), Path(tmp), log_path)
        results = _results(log)
        loaded = results.get("loadFile")
        if loaded is not None and not loaded.lstrip().startswith("true"):
            raise OMCError(f"omc could not load {library}: {_relevant(loaded)} "
                           f"(log: {log_path})")
        built = Path(tmp) / f"{identifier}.fmu"
        if not built.is_file():
            raise OMCError(f"omc failed to build {model_name}: "
                           f"{_relevant(results.get('buildModelFMU', log))} (log: {log_path})")
        shutil.move(built, fmu_path)
    return fmu_path
