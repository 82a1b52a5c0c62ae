"""A small fmpy layer: one FMI 2.0 Co-Simulation instance, addressed by variable names.

>>> with FMUModel("fmus/Cabin.fmu", parameters={"n_passengers": 0}) as cabin:  # doctest: +SKIP
...     cabin.initialize(inputs={"T_amb": 316.15})
...     cabin.step(1.0)
...     cabin.get(["T_air"])

Value references and the ctypes buffers for each set of names are cached, so a step costs a few
foreign calls. A master that sets and reads the same variables at every step prepares them once
(:meth:`FMUModel.prepare`) and passes plain sequences of numbers in their order, with no names
to look up per step. Every failure of the FMU is raised as :class:`FMUError`, which names the
FMU, the simulation time, the last inputs and the FMU's own log messages; an FMU file that is
damaged, or lacks a variable asked for, is an error that names the file and says to rebuild it.
Real, Boolean and Integer variables are set and read as numbers (a Boolean as 0/1 or False/True).
"""

from __future__ import annotations

import ctypes
import difflib
import hashlib
import io
import itertools
import math
import numbers
import os
import shutil
import zipfile
import zlib
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path

import numpy as np
import pandas as pd
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2Boolean,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Integer,
    fmi2Real,
    fmi2ValueReference,
)
from fmpy import calloc, free

__all__ = ["BrokenFMUError", "FMUError", "FMUInstances", "FMUModel", "PreparedVariables", "UnknownVariableError",
           "simulate"]

#: what reading a damaged FMU archive raises
_ARCHIVE_ERRORS = (zipfile.BadZipFile, zlib.error, EOFError, OSError, KeyError, ValueError)
#: the FMI types FMUModel sets and gets, as numbers
_NUMERIC_TYPES = ("Real", "Boolean", "Integer")
_REBUILD = "run `make build-fmus` to rebuild it"

# fmpy's native logger proxy (which formats the variadic message) keeps one Python logger per
# process, so all instances share one callback and messages are routed by instance name.
_LOGS: dict[str, list[str]] = {}
_instance_counter = itertools.count(1)
_CALLBACKS = None
#: parsed modelDescription.xml by resolved FMU path: (SHA-256 of the file, fmpy's ModelDescription);
#: see :func:`_model_description`
_DESCRIPTIONS: dict[Path, tuple[str, object]] = {}


def _log_message(env, instance, status, category, message):
    log = _LOGS.get(instance.decode("utf-8", "replace") if instance else "")
    if log is not None:
        log.append(message.decode("utf-8", "replace") if message else "")


def _callbacks():
    global _CALLBACKS
    if _CALLBACKS is None:
        from fmpy.logging import addLoggerProxy

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(_log_message)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(ctypes.byref(callbacks))
        _CALLBACKS = callbacks
    return _CALLBACKS


def _needed_to_load(member: str) -> bool:
    """Whether an FMU archive's member is needed to load and run the FMU: all but its C sources
    and documentation (the thermal system's sources are 2 MB of its 3.6)."""
    return not member.startswith(("sources/", "documentation/"))


def _model_description(path: Path):
    """fmpy's parse of the modelDescription.xml of the FMU file ``path``, parsed once per process
    and file content (keyed by the resolved path and the file's SHA-256: a rebuilt FMU is parsed
    afresh, and replaces the old entry). The description is shared by every instance of that
    file and read-only: nothing in hevcool changes it."""
    data = path.read_bytes()
    digest = hashlib.sha256(data).hexdigest()
    key = path.resolve()
    kept = _DESCRIPTIONS.get(key)
    if kept is not None and kept[0] == digest:
        return kept[1]
    md = read_model_description(io.BytesIO(data))
    _DESCRIPTIONS[key] = (digest, md)
    return md


class FMUError(RuntimeError):
    """An FMU call failed; the message says which FMU, when, with which inputs, and why."""

    def __init__(self, fmu: str, action: str, time: float, inputs: Mapping[str, float], log: list[str]):
        self.fmu, self.action, self.time = fmu, action, time
        self.inputs = dict(inputs)
        self.log = list(log)
        shown = ", ".join(f"{k}={v:.6g}" for k, v in self.inputs.items()) or "none"
        reason = "; ".join(self.log[-3:]) or "no message from the FMU"
        super().__init__(f"{fmu}: {action} failed at t = {time:g} s: {reason} (last inputs: {shown})")


class BrokenFMUError(FMUError):
    """The FMU file cannot be loaded (damaged, truncated, not an FMU, or its binary does not load)."""

    def __init__(self, path: Path, reason: str):
        self.fmu, self.action, self.time, self.inputs, self.log = path.name, "loading", 0.0, {}, [reason]
        RuntimeError.__init__(self, f"{path}: the FMU is broken ({reason}): {_REBUILD}")


class UnknownVariableError(KeyError):
    """A variable the FMU does not have (a misspelt name, or an FMU older than the code using it)."""

    def __str__(self):  # KeyError would quote the message
        return str(self.args[0])


class _ByName(dict):
    """A dict of the FMU's variables' attributes whose missing names raise UnknownVariableError."""

    def __init__(self, items, path: Path):
        super().__init__(items)
        self._path = path

    def __missing__(self, name):
        raise UnknownVariableError(_unknown_variable(self._path, name, self))


def _unknown_variable(path: Path, name: str, known) -> str:
    close = difflib.get_close_matches(name, known, n=3)
    hint = f"; did you mean {', '.join(close)}?" if close else ""
    return f"{path.name} has no variable {name!r}{hint} (if it should have, {path} is out of date: {_REBUILD})"


class FMUModel:
    """One instance of an FMI 2.0 Co-Simulation FMU.

    Parameters
    ----------
    path : FMU file.
    parameters : start values of parameters, by name, applied before initialisation.
    tolerance : relative tolerance of the FMU's integrator.
    start_time : simulation start time, s.
    instance_name : defaults to the FMU file's stem.
    """

    def __init__(self, path, parameters: Mapping[str, float] | None = None, tolerance: float = 1e-6,
                 start_time: float = 0.0, instance_name: str | None = None):
        self.path = Path(path)
        if not self.path.is_file():
            raise FileNotFoundError(f"FMU {self.path} does not exist: run `make build-fmus`")
        try:
            #: fmpy's ModelDescription, shared by the instances of this file: read-only
            self.model_description = _model_description(self.path)
        except _ARCHIVE_ERRORS as exc:
            raise BrokenFMUError(self.path, f"{type(exc).__name__}: {exc}") from None
        except Exception as exc:  # fmpy's own complaints about the modelDescription.xml
            raise BrokenFMUError(self.path, f"modelDescription.xml: {exc}") from None
        md = self.model_description
        self.name = instance_name or self.path.stem
        self.variables = _ByName(((v.name, v) for v in md.modelVariables), self.path)
        #: unit of each variable by name ("" where it has none)
        self.units = _ByName(((v.name, v.unit or "") for v in md.modelVariables), self.path)
        self.inputs = [v.name for v in md.modelVariables if v.causality == "input"]
        self.outputs = [v.name for v in md.modelVariables if v.causality == "output"]
        self.parameters = [v.name for v in md.modelVariables if v.causality == "parameter"]
        self.time = float(start_time)
        self._last_inputs = self._start_inputs()
        self._log: list[str] = []
        self._prepared: dict[tuple, PreparedVariables] = {}  # by (names, allowed)
        self._instance_id = f"{self.name}#{next(_instance_counter)}"
        self._fmu = None
        self._unzipdir = None
        if md.coSimulation is None:
            raise BrokenFMUError(self.path, "it has no Co-Simulation interface")
        try:
            self._unzipdir = extract(str(self.path), include=_needed_to_load)
            self._fmu = FMU2Slave(guid=md.guid, unzipDirectory=self._unzipdir,
                                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName=self._instance_id)
        except Exception as exc:  # a damaged archive, or fmpy's plain Exception naming a temporary folder
            if self._unzipdir is not None:
                shutil.rmtree(self._unzipdir, ignore_errors=True)
            raise BrokenFMUError(self.path, f"{type(exc).__name__}: {exc}".replace(f"{self._unzipdir}/", "")) from None
        _LOGS[self._instance_id] = self._log
        self._initialized = False
        self._call("instantiating", self._fmu.instantiate, callbacks=_callbacks())
        self._call("setting up the experiment", self._fmu.setupExperiment,
                   tolerance=tolerance, startTime=start_time)
        if parameters:
            self.set(parameters, allowed=("parameter",))

    def _start_inputs(self) -> dict[str, float]:
        return {n: _number(self.variables[n].start) for n in self.inputs}

    def _require_open(self, action: str) -> None:
        if self._fmu is None:
            raise FMUError(self.path.name, action, self.time, self._last_inputs, ["the instance is closed"])

    # -- names and prepared variables ------------------------------------------------------

    def _check_names(self, names: Iterable[str], allowed=None):
        for name in names:
            var = self.variables.get(name)
            if var is None:
                raise UnknownVariableError(_unknown_variable(self.path, name, self.variables))
            if allowed and var.causality not in allowed:
                raise KeyError(f"{self.path.name}: {name} is {_article(var.causality)}, not "
                               f"{' or '.join(map(_article, allowed))}")
            if var.type not in _NUMERIC_TYPES:
                raise TypeError(f"{self.path.name}: {name} is of type {var.type}; only Real, Boolean and Integer are supported")

    def prepare(self, names: Iterable[str], allowed=None) -> PreparedVariables:
        """The variables ``names`` (of a causality in ``allowed``, any if None), checked and with
        their value references prepared, to set or read by position (:class:`PreparedVariables`);
        the same object for the same names."""
        key = (tuple(names), allowed)
        prepared = self._prepared.get(key)
        if prepared is None:
            prepared = self._prepared[key] = PreparedVariables(self, *key)
        return prepared

    def _typed_number(self, name: str, value: float) -> float | int:
        """``value`` as the ctypes buffer of the variable's type takes it."""
        kind = self.variables[name].type
        if kind == "Boolean" and value not in (0.0, 1.0):
            raise ValueError(f"{self.path.name}: {name} is a Boolean: {value} is neither 0 (false) nor 1 (true)")
        if kind == "Integer" and value != int(value):
            raise ValueError(f"{self.path.name}: {name} is an Integer: {value} is not a whole number")
        return value if kind == "Real" else int(value)

    def _call(self, action: str | Callable[[], str], function: Callable, *args, **kwargs):
        """Call an fmpy function; ``action`` (or a function giving it, to spare formatting it on
        every step) says what was being done, for the error."""
        logged = len(self._log)
        try:
            return function(*args, **kwargs)
        except Exception as exc:  # FMICallException, or a plain Exception from fmpy
            messages = self._log[logged:] or [str(exc)]
            action = action() if callable(action) else action
            raise FMUError(self.path.name, action, self.time, self._last_inputs, messages) from None

    # -- the FMI calls ---------------------------------------------------------------------

    def set(self, values: Mapping[str, float], allowed=("parameter", "input")) -> None:
        """Set parameters (before :meth:`initialize`) or inputs, by name, in SI units."""
        if self._fmu is None:
            self._require_open("setting " + ", ".join(values))
        names = tuple(values)
        self.prepare(names, allowed).set([values[name] for name in names])

    def initialize(self, inputs: Mapping[str, float] | None = None) -> None:
        """Set the initial inputs and leave initialisation mode."""
        self._require_open("entering initialization")
        self._call("entering initialization", self._fmu.enterInitializationMode)
        if inputs:
            self.set(inputs, allowed=("input",))
        self._call("initializing", self._fmu.exitInitializationMode)
        self._initialized = True

    def get(self, names: Iterable[str]) -> np.ndarray:
        """Current values of the named variables (SI units), as a new array."""
        names = tuple(names)
        if self._fmu is None:
            self._require_open(f"getting {', '.join(names[:3])}")
        return np.array(self.prepare(names).get())

    def step(self, dt: float) -> None:
        """Advance by one communication step of ``dt`` seconds."""
        if self._fmu is None:
            self._require_open(f"doStep({self.time:g} s, {dt:g} s)")
        if not self._initialized:
            self.initialize()
        self._call(lambda: f"doStep({self.time:g} s, {dt:g} s)", self._fmu.doStep,
                   currentCommunicationPoint=self.time, communicationStepSize=dt)
        self.time += dt

    def reset(self, parameters: Mapping[str, float] | None = None, tolerance: float = 1e-6,
              start_time: float = 0.0) -> None:
        """Back to the state of a new instance (``fmi2Reset``), with new parameters and tolerance:
        reusing an instance spares unpacking and loading the FMU."""
        self._require_open("resetting")
        self._call("resetting", self._fmu.reset)
        self._initialized = False
        self.time = float(start_time)
        self._last_inputs = self._start_inputs()
        self._call("setting up the experiment", self._fmu.setupExperiment,
                   tolerance=tolerance, startTime=start_time)
        if parameters:
            self.set(parameters, allowed=("parameter",))

    def close(self) -> None:
        if getattr(self, "_fmu", None) is None:
            return
        try:
            if self._initialized:
                self._fmu.terminate()
        except Exception:
            pass  # terminating a failed instance may fail again; free it regardless
        self._fmu.freeInstance()
        self._fmu = None
        _LOGS.pop(self._instance_id, None)
        if self._unzipdir is not None:
            shutil.rmtree(self._unzipdir, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass


class PreparedVariables:
    """Variables of one :class:`FMUModel`, checked once and set or read by value references and
    ctypes buffers prepared once (:meth:`FMUModel.prepare`), as sequences of numbers in the order
    of ``names``: the fast path of a master that sets and reads the same variables every step.
    Real, Boolean and Integer variables are numbers alike (a Boolean 0/1, an Integer a whole
    number), as :meth:`FMUModel.set` and :meth:`FMUModel.get` take and give them."""

    def __init__(self, model: FMUModel, names: tuple[str, ...], allowed=None):
        model._check_names(names, allowed)
        self.model, self.names = model, names
        types = [model.variables[name].type for name in names]
        #: (FMI type, positions in names, value references, ctypes buffer) of each type present
        self._groups = []
        for fmi_type, ctype in (("Real", fmi2Real), ("Boolean", fmi2Boolean), ("Integer", fmi2Integer)):
            positions = [k for k, t in enumerate(types) if t == fmi_type]
            if positions:
                vrs = (fmi2ValueReference * len(positions))(*(model.variables[names[k]].valueReference
                                                              for k in positions))
                self._groups.append((fmi_type, positions, vrs, (ctype * len(positions))()))
        #: only Real variables: one buffer in the order of names
        self._real = [group[0] for group in self._groups] == ["Real"]
        #: positions of the inputs among the names: their last values go into an FMUError's message
        self._inputs = [k for k, name in enumerate(names) if model.variables[name].causality == "input"]

    def _setting(self) -> str:
        return f"setting {', '.join(self.names)}"

    def _getting(self) -> str:
        return f"getting {', '.join(self.names[:3])}"

    def _open_fmu(self, action: Callable[[], str]):
        fmu = self.model._fmu
        if fmu is None:
            self.model._require_open(action())
        return fmu

    def set(self, values: Sequence[float]) -> None:
        """Set the variables to ``values`` (SI units, in the order of ``names``)."""
        model, names = self.model, self.names
        fmu = self._open_fmu(self._setting)
        try:
            floats = [float(value) for value in values]
        except (TypeError, ValueError):
            name, value = next((n, v) for n, v in zip(names, values) if not _is_number(v))
            raise TypeError(f"{model.path.name}: {name} = {value!r} at t = {model.time:g} s is not a number") from None
        if not all(map(math.isfinite, floats)):
            name, value = next((n, v) for n, v in zip(names, floats) if not math.isfinite(v))
            raise ValueError(f"{model.path.name}: {name} = {value} at t = {model.time:g} s is not finite")
        if len(self._inputs) == len(names):
            model._last_inputs.update(zip(names, floats))
        else:
            model._last_inputs.update((names[k], floats[k]) for k in self._inputs)
        if self._real:
            _, _, vrs, buf = self._groups[0]
            buf[:] = floats
            model._call(self._setting, fmu.fmi2SetReal, fmu.component, vrs, len(floats), buf)
            return
        typed = [model._typed_number(name, number) for name, number in zip(names, floats)]
        for fmi_type, positions, vrs, buf in self._groups:
            for j, k in enumerate(positions):
                buf[j] = typed[k]
            model._call(self._setting, getattr(fmu, f"fmi2Set{fmi_type}"), fmu.component, vrs, len(positions), buf)

    def get(self) -> list[float]:
        """Current values (SI units) as a new list of floats in the order of ``names``."""
        model = self.model
        fmu = self._open_fmu(self._getting)
        if self._real:
            _, _, vrs, buf = self._groups[0]
            model._call(self._getting, fmu.fmi2GetReal, fmu.component, vrs, len(buf), buf)
            return buf[:]
        result = [0.0] * len(self.names)
        for fmi_type, positions, vrs, buf in self._groups:
            model._call(self._getting, getattr(fmu, f"fmi2Get{fmi_type}"), fmu.component, vrs, len(positions), buf)
            for j, k in enumerate(positions):
                result[k] = float(buf[j])
        return result


def _article(word: str) -> str:
    return f"{'an' if word[:1] in 'aeiou' else 'a'} {word}"


def _is_number(value) -> bool:
    try:
        float(value)
    except (TypeError, ValueError):
        return False
    return True


class FMUInstances:
    """Loaded FMU instances kept for reuse, one per FMU file (a sweep worker keeps one of these
    for all its cases). :meth:`acquire` hands out the instance reset to a new state; the caller
    uses it for one run at a time and does not close it. A changed FMU file (modification time or
    size) is loaded afresh."""

    def __init__(self):
        self._models: dict[Path, tuple[tuple[int, int], FMUModel]] = {}

    def acquire(self, path, parameters: Mapping[str, float] | None = None, tolerance: float = 1e-6) -> FMUModel:
        path = Path(path).resolve()
        stat = path.stat() if path.is_file() else None
        stamp = (stat.st_mtime_ns, stat.st_size) if stat else None
        kept = self._models.pop(path, None)
        if kept is not None:
            if stamp is not None and kept[0] == stamp:
                try:
                    kept[1].reset(parameters, tolerance)
                    self._models[path] = kept
                    return kept[1]
                except FMUError:
                    pass  # e.g. a parameter out of range: raise it from a fresh instance below
            kept[1].close()
        model = FMUModel(path, parameters=parameters, tolerance=tolerance)  # names a missing file
        self._models[path] = (stamp, model)
        return model

    def close(self) -> None:
        for _, model in self._models.values():
            model.close()
        self._models.clear()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def simulate(path, stop_time: float, inputs: Mapping[str, float | Callable[[float], float]] | pd.DataFrame | None = None,
             outputs: Iterable[str] | None = None, parameters: Mapping[str, float] | None = None,
             step: float = 1.0, tolerance: float = 1e-6) -> pd.DataFrame:
    """Run an FMU at a fixed communication step and collect the outputs.

    ``inputs`` maps input names to constants or functions of time (s), or is a DataFrame indexed by
    time (s) whose columns are interpolated linearly and sampled at each communication point (the
    FMU holds inputs constant over a step). The result is indexed by time in s; ``df.attrs["units"]``
    gives the unit of each column. On an FMU failure the rows computed so far are attached to the
    raised :class:`FMUError` as ``partial``.
    """
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"simulate: path = {path!r} is a {type(path).__name__}, not the path of an FMU")
    if inputs is not None and not isinstance(inputs, (Mapping, pd.DataFrame)):
        raise TypeError(f"simulate: inputs = {inputs!r} is a {type(inputs).__name__}, not a mapping or a DataFrame")
    inputs = {} if inputs is None else inputs
    for name, value in (("stop_time", stop_time), ("step", step)):
        if not (isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(value)
                and value > 0.0):
            raise ValueError(f"simulate: {name} = {value!r} must be a finite number of seconds > 0")
    if isinstance(inputs, pd.DataFrame):
        frame = inputs
        inputs = {c: (lambda t, c=c: float(np.interp(t, frame.index.to_numpy(float), frame[c].to_numpy(float))))
                  for c in frame.columns}
    for name, value in inputs.items():
        if not (callable(value) or (_is_number(value) and not isinstance(value, bool))):
            raise TypeError(f"simulate: input {name!r} = {value!r} is not a number or a function of time")
    n_steps = int(round(stop_time / step))
    if n_steps < 1 or not math.isclose(n_steps * step, stop_time, rel_tol=1e-9):
        raise ValueError(f"stop_time {stop_time} s is not a positive multiple of step {step} s")
    with FMUModel(path, parameters=parameters, tolerance=tolerance) as model:
        names = tuple(outputs) if outputs is not None else tuple(model.outputs)
        model._check_names(names)
        input_names = tuple(inputs)
        model._check_names(input_names, allowed=("input",))

        def inputs_at(t):
            return {n: (v(t) if callable(v) else v) for n, v in inputs.items()}

        rows = np.empty((n_steps + 1, len(names)))
        times = np.arange(n_steps + 1) * step
        k = 0
        try:
            model.initialize(inputs_at(0.0))
            rows[0] = model.get(names)
            for k in range(1, n_steps + 1):
                if input_names:
                    model.set(inputs_at(times[k - 1]), allowed=("input",))
                model.step(step)
                rows[k] = model.get(names)
        except FMUError as exc:
            exc.partial = _frame(rows[:k], times, names, model.units)
            raise
        return _frame(rows, times, names, model.units)


def _number(start: str) -> float:
    """A start value as fmpy reads it (a string; a Boolean's is "true" or "false") as a number."""
    return float(start == "true") if start in ("true", "false") else float(start)


def _frame(rows, times, names, units) -> pd.DataFrame:
    df = pd.DataFrame(rows, index=pd.Index(times[: len(rows)], name="time_s"), columns=list(names))
    df.attrs["units"] = {n: units.get(n, "") for n in names}
    return df
