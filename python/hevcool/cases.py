"""The keys of a sweep case -> the arguments of one co-simulation (:func:`hevcool.cosim.run_case`).

A case is a flat dict of JSON scalars (see :mod:`hevcool.sweep.grid`). The keys, in the units
of the user interface:

=========================  =====================================================================
``cycle``                  NEDC, WLTC, PULLDOWN or a cycle CSV (default WLTC)
``scenario``               a scenario of ``scenarios.toml`` (default: its default scenario)
``ambient_C``,             settings that override the scenario's (:data:`hevcool.scenarios.SETTINGS`:
``solar_W_m2``,            °C, W/m², %, ``"on"``/``"off"``, ``"shade"``/``"sun"``, hours or
``rh_percent``, ``ac``,    ``"saturation"``, ``"auto"`` or a share 0..1, a whole number)
``soak``, ``soak_hours``,
``fresh_air``,
``occupants``
``initial_soc``            SoC 0..1 the drive starts from (the first pass, with ``charge_balance``)
``charge_balance``         true (default): repeat the drive from the charge-balanced SoC; false:
                           a single pass from ``initial_soc``, GTR 15 corrected
``vehicle_file``,          a vehicle file (path) over the paper's vehicle (default: the paper's),
``vehicle_sha256``         and the SHA-256 its content must have (:func:`vehicle_case_keys`)
``controller_file``,       a controller file (path, docs/strategies.md) over the vehicle's controller
``controller_sha256``      settings, and the SHA-256 its content must have (:func:`vehicle_case_keys`)
``vehicle.<table.key>``    a vehicle-file value (file units), e.g. ``vehicle.vehicle.test_mass_kg``
                           or ``vehicle.cabin.UA_duct``
``controller.<name>``      a :class:`hevcool.control.ControllerParams` field in its SI unit, e.g.
                           ``controller.T_evaporator_min`` (K), ``controller.blower_mass_flow_max``
                           (kg/s)
``cabin.<name>``           a parameter of the Cabin FMU, e.g. ``cabin.UA_duct`` (W/K)
=========================  =====================================================================

Any other key is an error, so that a misspelt key never runs the default silently.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .control import ControllerParams
from .vehicle import Vehicle, VehicleFileError, apply_controller_file, load_vehicle_file
from .scenarios import SETTINGS, Scenario, ScenarioError, get_scenario, parse_scenario_name

__all__ = ["CASE_KEYS", "FILE_KINDS", "PREFIXES", "CaseArguments", "CaseError", "case_arguments", "checked_vehicle",
           "vehicle_case_keys"]

#: keys of a case besides the prefixed overrides
#: the files a case may name: ``<kind>_file`` and ``<kind>_sha256``
FILE_KINDS = ("vehicle", "controller")
CASE_KEYS = ("cycle", "scenario", *SETTINGS, "initial_soc", "charge_balance",
             *(f"{kind}_{what}" for kind in FILE_KINDS for what in ("file", "sha256")))
#: prefixes of the override keys
PREFIXES = ("vehicle.", "controller.", "cabin.")


class CaseError(ScenarioError):
    """A case key or value is invalid; the message names the key and the value."""


@dataclasses.dataclass(frozen=True)
class CaseArguments:
    """What one case runs: the cycle, the scenario with the case's settings, further
    :class:`~hevcool.cosim.RunOptions` arguments, the vehicle, the controller parameters and the
    Cabin FMU parameter overrides."""

    cycle: str
    scenario: Scenario
    options: dict[str, Any]
    vehicle: Vehicle
    controller_params: ControllerParams
    cabin_parameters: dict[str, float]


def _float(key: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise CaseError(f"case: {key}: value {value!r} is not a finite number")
    return float(value)


def _controller_value(key: str, value: Any) -> Any:
    if isinstance(value, (bool, str)):
        return value
    return _float(key, value)


def checked_vehicle(vehicle_file=None, controller_file=None) -> Vehicle:
    """The vehicle of the vehicle file with the controller file over it (either None: the paper's
    vehicle, its own controller settings), as the options ``--vehicle FILE`` and ``--controller
    FILE`` of every command give them (and a case, :func:`case_arguments`, or a worker of the annual
    method). Raises :class:`~hevcool.powertrain.params.VehicleFileError`
    whose one line starts with the option of the bad file (``--controller: my.toml: ...``)."""
    try:
        vehicle = load_vehicle_file(vehicle_file)
    except VehicleFileError as exc:
        raise VehicleFileError(f"--vehicle: {exc}") from None
    if controller_file is None:
        return vehicle
    try:
        return apply_controller_file(vehicle, controller_file)
    except VehicleFileError as exc:
        raise VehicleFileError(f"--controller: {exc}") from None


def vehicle_case_keys(vehicle_file=None, controller_file=None) -> dict[str, str]:
    """The case keys of the vehicle file and the controller file (either may be None; checked now,
    before any case runs, :func:`checked_vehicle`): their absolute paths and SHA-256s, so that a
    case (and a resumed sweep) runs the files it was made with."""
    vehicle = checked_vehicle(vehicle_file, controller_file)
    keys = {}
    for kind, path, digest in (("vehicle", vehicle_file, vehicle.sha256),
                               ("controller", controller_file, vehicle.controller_sha256)):
        if path is not None:
            keys.update({f"{kind}_file": str(Path(path).resolve()), f"{kind}_sha256": digest})
    return keys


def _case_vehicle(case: Mapping[str, Any]) -> Vehicle:
    """The vehicle of the case's vehicle and controller files, each checked against its SHA-256."""
    files = {}
    for kind in FILE_KINDS:
        file = case.get(f"{kind}_file")
        if file is not None and not isinstance(file, str):
            raise CaseError(f"case: {kind}_file: value {file!r} is not a path")
        files[kind] = file
    vehicle = checked_vehicle(files["vehicle"], files["controller"])
    for kind, digest in (("vehicle", vehicle.sha256), ("controller", vehicle.controller_sha256)):
        given = case.get(f"{kind}_sha256")
        if given is not None and given != digest:
            raise CaseError(f"case: {kind}_file {files[kind]}: its content changed since the case was made "
                            f"(sha256 {str(digest)[:12]}, the case has {str(given)[:12]})")
    return vehicle


def case_arguments(case: Mapping[str, Any]) -> CaseArguments:
    """The arguments of the co-simulation of ``case`` (see the module docs for the keys).

    Raises:
        CaseError: an unknown key or an invalid value; ScenarioError for an unknown scenario;
        ValueError from the vehicle file or the controller parameters for a value they refuse.
    """
    vehicle_overrides, controller, cabin = {}, {}, {}
    for key, value in case.items():
        if key.startswith("vehicle."):
            vehicle_overrides[key[len("vehicle."):]] = _float(key, value)
        elif key.startswith("controller."):
            controller[key[len("controller."):]] = _controller_value(key, value)
        elif key.startswith("cabin."):
            cabin[key[len("cabin."):]] = _float(key, value)
        elif key not in CASE_KEYS:
            raise CaseError(f"case: unknown key {key!r} (known: {', '.join(CASE_KEYS)}, and "
                            f"{', '.join(p + '<name>' for p in PREFIXES)})")
    name = case.get("scenario")
    scenario = get_scenario(None if name is None else parse_scenario_name("case: scenario", name))
    scenario = scenario.with_settings({k: case[k] for k in SETTINGS if k in case}, where="case: ")
    options: dict[str, Any] = {}
    if "initial_soc" in case:
        soc = _float("initial_soc", case["initial_soc"])
        if not 0.0 < soc < 1.0:
            raise CaseError(f"case: initial_soc: value {soc!r} is outside 0..1")
        options["initial_soc"] = soc
    if "charge_balance" in case:
        if not isinstance(case["charge_balance"], bool):
            raise CaseError(f"case: charge_balance: value {case['charge_balance']!r} is not "
                            f"true or false")
        options["charge_balance"] = case["charge_balance"]
    vehicle = _case_vehicle(case)
    if vehicle_overrides:
        vehicle = vehicle.with_values(vehicle_overrides, where="case: vehicle overrides")
    try:
        params = dataclasses.replace(vehicle.controller_params, **controller) if controller else \
            vehicle.controller_params
    except (TypeError, ValueError) as exc:
        raise CaseError(f"case: controller overrides {controller}: {exc}") from None
    return CaseArguments(str(case.get("cycle", "WLTC")), scenario, options, vehicle, params, cabin)

