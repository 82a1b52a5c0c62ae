"""Measured traces for ``hevcool calibrate``: read and validate a data folder (``docs/calibration.md``).

A data folder holds CSV files (``#`` comment lines allowed, then a header line) and ``tests.toml``:

=================  ===========================================================================
``hot_soak.csv``   parked, A/C off: ``time_s, ambient_C, solar_W_m2, cabin_C``
``pulldown.csv``   A/C at maximum: ``time_s, ambient_C, solar_W_m2, rh_percent, cabin_C``,
                   optional ``vent_C``
``drive_*.csv``    ``time_s, speed_kmh, ambient_C, solar_W_m2, rh_percent, ac`` (0/1), optional
                   ``cabin_C, battery_C, soc`` (0..1), ``fuel_g`` (cumulative), ``compressor_W``
=================  ===========================================================================

Everything is checked before any simulation; the first problem raises :class:`MeasuredDataError`
with one line naming file, data row (1 = first row after the header) and column. °C, km/h and
percent exist only in the files: :class:`Trace` holds SI units (s, K, m/s, W/m², 0..1, kg, W).
"""

from __future__ import annotations

import csv
import hashlib
import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["MeasuredDataError", "Trace", "DataSet", "load_data", "CHANNELS", "TARGET_CHANNELS", "DEFAULT_NOISE"]


class MeasuredDataError(ValueError):
    """A data folder, file, row or value is invalid; the message is one line naming where."""


#: required and optional columns per kind of file
REQUIRED = {
    "hot_soak": ("time_s", "ambient_C", "solar_W_m2", "cabin_C"),
    "pulldown": ("time_s", "ambient_C", "solar_W_m2", "rh_percent", "cabin_C"),
    "drive": ("time_s", "speed_kmh", "ambient_C", "solar_W_m2", "rh_percent", "ac"),
}
OPTIONAL = {
    "hot_soak": ("rh_percent",),
    "pulldown": ("vent_C",),
    "drive": ("cabin_C", "battery_C", "soc", "fuel_g", "compressor_W"),
}
#: measured channels that a simulation can be compared with -> SI name in :attr:`Trace.measured`
CHANNELS = {"cabin_C": "cabin_K", "vent_C": "vent_K", "battery_C": "battery_K", "soc": "soc",
            "fuel_g": "fuel_kg", "compressor_W": "compressor_W"}
#: scalar targets of targets.toml (table.key) -> SI channel of their pseudo-trace (kind ``chamber``)
TARGET_CHANNELS = {"hot_soak_saturation.cabin_C": "saturation_K", "pulldown.time_s": "pulldown_time_s"}
#: default sensor noise (one standard deviation, in file units) of each channel: typical
#: thermocouples/thermistors, a BMS SoC estimate, a fuel-flow meter integrated, a power meter
DEFAULT_NOISE = {"cabin_C": 0.3, "vent_C": 0.5, "battery_C": 0.2, "soc": 0.005, "fuel_g": 2.0,
                 "compressor_W": 50.0}
#: plausible ranges in file units (beyond them the value is a unit error or a broken sensor)
_TEMPERATURE_RANGE = {"ambient_C": (-40.0, 60.0), "cabin_C": (-40.0, 90.0), "vent_C": (-40.0, 90.0),
                      "battery_C": (-40.0, 65.0)}
_MAX_ACCELERATION_MPS2 = 5.0
#: largest fall of a cumulative fuel reading below its running maximum, g (meter noise)
FUEL_DIP_G = 20.0
#: a sampling step longer than this many times the median step is a gap
GAP_FACTOR = 3.0
_DECIMAL = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
_KNOWN_FOREIGN = {"speed_mps": "speed_kmh (km/h)", "speed_ms": "speed_kmh (km/h)",
                  "rh": "rh_percent (percent)", "rh_fraction": "rh_percent (percent)",
                  "fuel_kg": "fuel_g (grams, cumulative)", "soc_percent": "soc (fraction 0..1)"}


def _kind(name: str) -> str | None:
    if name == "hot_soak.csv":
        return "hot_soak"
    if name == "pulldown.csv":
        return "pulldown"
    if name.startswith("drive_") and name.endswith(".csv"):
        return "drive"
    return None


@dataclass(frozen=True)
class Trace:
    """One measured test in SI units. ``measured`` maps channel (``cabin_K``, ``battery_K``,
    ``soc``, ``fuel_kg``, ``vent_K``, ``compressor_W``) to values at ``time_s``; ``start``
    holds the start state from tests.toml (``cabin_K``, ``battery_K``, ``soc``, optional
    ``interior_K``); ``noise`` and ``tau_s`` the sensor noise (SI) and first-order lag (s) per
    channel."""

    name: str
    kind: str
    path: Path
    sha256: str
    time_s: np.ndarray
    ambient_K: np.ndarray
    solar_W_m2: np.ndarray
    relative_humidity: np.ndarray
    speed_mps: np.ndarray
    ac: bool
    measured: dict
    start: dict
    noise: dict
    tau_s: dict
    validation: bool = False

    @property
    def duration_s(self) -> float:
        return float(self.time_s[-1] - self.time_s[0])


@dataclass(frozen=True)
class DataSet:
    folder: Path
    traces: tuple[Trace, ...]
    tests_sha256: str = ""
    notes: tuple[str, ...] = field(default=())

    def calibration(self) -> list[Trace]:
        return [t for t in self.traces if not t.validation]

    def validation(self) -> list[Trace]:
        return [t for t in self.traces if t.validation]


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _read_csv(path: Path) -> tuple[list[str], list[list[str]], int]:
    """(header, rows, line number of the header); comment lines start with '#'."""
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise MeasuredDataError(f"{path}: not UTF-8 text") from None
    lines = text.splitlines()
    first = next((i for i, line in enumerate(lines) if line.strip() and not line.lstrip().startswith("#")), None)
    if first is None:
        raise MeasuredDataError(f"{path}: no header line")
    data = [line for line in lines[first + 1:] if line.strip() and not line.lstrip().startswith("#")]
    reader = list(csv.reader([lines[first], *data]))
    header = [h.strip() for h in reader[0]]
    return header, [[c.strip() for c in r] for r in reader[1:]], first + 1


def _check_header(path: Path, kind: str, header: list[str]) -> None:
    allowed = set(REQUIRED[kind]) | set(OPTIONAL[kind])
    for col in header:
        if col in allowed:
            continue
        if col in _KNOWN_FOREIGN:
            raise MeasuredDataError(f"{path}: column {col!r}: hevcool expects {_KNOWN_FOREIGN[col]}; convert the column")
        if col.endswith("_F") or col.endswith("_K"):
            raise MeasuredDataError(f"{path}: column {col!r}: temperatures are given in °C ({col[:-2]}_C)")
        raise MeasuredDataError(f"{path}: unknown column {col!r} (a {kind} file has "
                                f"{', '.join(REQUIRED[kind])}; optional {', '.join(OPTIONAL[kind])})")
    for col in REQUIRED[kind]:
        if col not in header:
            raise MeasuredDataError(f"{path}: missing column {col!r} (a {kind} file needs {', '.join(REQUIRED[kind])})")
    if len(set(header)) != len(header):
        dup = next(c for c in header if header.count(c) > 1)
        raise MeasuredDataError(f"{path}: column {dup!r} appears twice")


def _columns(path: Path, header: list[str], rows: list[list[str]]) -> dict[str, np.ndarray]:
    if len(rows) < 2:
        raise MeasuredDataError(f"{path}: {len(rows)} data row(s); at least 2 are needed")
    cols = {c: np.empty(len(rows)) for c in header}
    for r, row in enumerate(rows, start=1):
        if len(row) != len(header):
            raise MeasuredDataError(f"{path}: row {r}: {len(row)} fields, the header has {len(header)} "
                                    f"(a decimal comma?)")
        for c, text in zip(header, row):
            if text == "" or text.lower() in ("nan", "na", "null", "none", "-"):
                raise MeasuredDataError(f"{path}: row {r}, column {c}: missing value {text!r} (NaN)")
            if not _DECIMAL.fullmatch(text):
                raise MeasuredDataError(f"{path}: row {r}, column {c}: {text!r} is not a decimal number")
            value = float(text)
            if not math.isfinite(value):
                raise MeasuredDataError(f"{path}: row {r}, column {c}: {text!r} is not finite")
            cols[c][r - 1] = value
    return cols


def _check_range(path, cols: dict, name: str, lo: float, hi: float, unit: str, hint=None) -> None:
    """MeasuredDataError naming the first row of column ``name`` (if the file has it) outside lo..hi;
    ``hint(value)`` adds what the value looks like (a unit slip)."""
    if name not in cols:
        return
    x = cols[name]
    bad = (x < lo) | (x > hi)
    if np.any(bad):
        k = _first(bad)
        u = f" {unit}" if unit else ""
        raise MeasuredDataError(f"{path}: row {k + 1}, column {name}: {x[k]:g}{u} is outside {lo:g}..{hi:g}{u}"
                                f"{hint(x[k]) if hint else ''}")


def _temperature_hint(lo: float, hi: float):
    """What an out-of-range °C value looks like: kelvin, or °F that would be in range."""
    def hint(v: float) -> str:
        if v > 200.0:
            return f"; it looks like kelvin ({v - 273.15:.1f} °C)"
        if v > hi and lo <= (v - 32.0) / 1.8 <= hi:
            return f"; it looks like °F ({(v - 32) / 1.8:.1f} °C)"
        return ""
    return hint


def _soc_hint(q: float) -> str:
    return "; it looks like percent, give a fraction 0..1" if 1.0 < q <= 100.0 else ""


def _first(mask: np.ndarray) -> int:
    return int(np.nonzero(mask)[0][0])


def _check_values(path: Path, kind: str, cols: dict[str, np.ndarray]) -> None:
    t = cols["time_s"]
    dt = np.diff(t)
    if np.any(dt <= 0.0):
        k = _first(dt <= 0.0)
        raise MeasuredDataError(f"{path}: row {k + 2}, column time_s: time {t[k + 1]:g} s is not after "
                                f"{t[k]:g} s (time must increase strictly)")
    median = float(np.median(dt))
    if np.any(dt > GAP_FACTOR * median):
        k = _first(dt > GAP_FACTOR * median)
        raise MeasuredDataError(f"{path}: row {k + 2}, column time_s: gap of {dt[k]:g} s after {t[k]:g} s "
                                f"(the median step is {median:g} s; fill or split the file)")
    for c, (lo, hi) in _TEMPERATURE_RANGE.items():
        _check_range(path, cols, c, lo, hi, "°C", _temperature_hint(lo, hi))
    if "cabin_C" in cols and "ambient_C" in cols and kind != "drive":
        # a °F cabin column in a file whose ambient is in °C: every value 'hot' by the same factor
        v, a = cols["cabin_C"], cols["ambient_C"]
        if np.all(v > 1.6 * a + 20.0) and np.all(np.abs((v - 32) / 1.8 - a) < 40):
            raise MeasuredDataError(f"{path}: row 1, column cabin_C: {v[0]:g} °C against {a[0]:g} °C ambient "
                                    f"throughout; it looks like °F ({(v[0] - 32) / 1.8:.1f} °C)")
    _check_range(path, cols, "solar_W_m2", 0.0, 1500.0, "W/m²")
    _check_range(path, cols, "rh_percent", 0.0, 100.0, "%")
    if "rh_percent" in cols:
        h = cols["rh_percent"]
        if np.all(h <= 1.0) and np.any(h > 0.0):
            raise MeasuredDataError(f"{path}: row 1, column rh_percent: every value is at most 1 ({h.max():g}); "
                                    f"it looks like a fraction, give percent (0..100)")
    _check_range(path, cols, "soc", 0.0, 1.0, "", _soc_hint)
    if "ac" in cols:
        a = cols["ac"]
        if np.any((a != 0.0) & (a != 1.0)):
            k = _first((a != 0.0) & (a != 1.0))
            raise MeasuredDataError(f"{path}: row {k + 1}, column ac: {a[k]:g} is not 0 or 1")
        if np.any(a != a[0]):
            k = _first(a != a[0])
            raise MeasuredDataError(f"{path}: row {k + 1}, column ac: the A/C switches within the file "
                                    f"(not supported: split the file where it switches)")
    if "fuel_g" in cols:
        # cumulative: it may dip by its noise, not more (FUEL_DIP_G; a dip of kilograms is a reset
        # or a flow in g/s, not a cumulative mass)
        f = cols["fuel_g"]
        drop = np.maximum.accumulate(f) - f
        if np.any(drop > FUEL_DIP_G):
            k = _first(drop > FUEL_DIP_G)
            raise MeasuredDataError(f"{path}: row {k + 1}, column fuel_g: {f[k]:g} g after {f[:k].max():g} g "
                                    f"(the fuel is cumulative: it cannot fall by more than {FUEL_DIP_G:g} g)")
    _check_range(path, cols, "compressor_W", 0.0, 20000.0, "W")
    if "speed_kmh" in cols:
        v = cols["speed_kmh"]
        if np.any(v < 0.0):
            k = _first(v < 0.0)
            raise MeasuredDataError(f"{path}: row {k + 1}, column speed_kmh: {v[k]:g} km/h is negative")
        acc = np.diff(v / 3.6) / dt
        if np.any(np.abs(acc) > _MAX_ACCELERATION_MPS2):
            k = _first(np.abs(acc) > _MAX_ACCELERATION_MPS2)
            raise MeasuredDataError(f"{path}: row {k + 2}, column speed_kmh: {acc[k]:+.1f} m/s² from {v[k]:g} to "
                                    f"{v[k + 1]:g} km/h is beyond what tyres transmit (a speed in m/s·3.6 or mph?)")
        moving = v.max() > 0.0
        if moving and v.max() <= 60.0 and np.max(np.abs(acc)) < 0.5 and v.max() * 3.6 <= 200.0:
            k = int(np.argmax(v))
            raise MeasuredDataError(f"{path}: row {k + 1}, column speed_kmh: peak {v[k]:g} km/h with at most "
                                    f"{np.max(np.abs(acc)):.2f} m/s²; it looks like m/s ({v[k] * 3.6:.0f} km/h)")


def _start(path_name: str, entry: dict, where: str) -> dict:
    out = {}
    for key, si, lo, hi in (("cabin_C", "cabin_K", -40.0, 90.0), ("battery_C", "battery_K", -40.0, 65.0),
                            ("interior_C", "interior_K", -40.0, 100.0), ("soc", "soc", 0.0, 1.0)):
        if key not in entry:
            continue
        v = entry[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not lo <= v <= hi:
            raise MeasuredDataError(f"{where}: [files.\"{path_name}\"] {key} = {v!r} is not a number in {lo:g}..{hi:g}")
        out[si] = float(v) + (273.15 if key.endswith("_C") else 0.0)
    return out


_ENTRY_KEYS = {"cabin_C", "battery_C", "interior_C", "soc", "validation", "rh_percent", "note"}


def _read_tests(folder: Path) -> tuple[dict, str]:
    path = folder / "tests.toml"
    if not path.is_file():
        raise MeasuredDataError(f"{folder}: no tests.toml (it names each file's start state; see docs/calibration.md)")
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise MeasuredDataError(f"{path}: not valid TOML: {exc}") from None
    unknown = set(data) - {"files", "sensors"}
    if unknown:
        raise MeasuredDataError(f"{path}: unknown table(s) {', '.join(sorted(unknown))} (known: files, sensors)")
    return data, _sha256(path)


def _sensors(path: Path, data: dict) -> tuple[dict, dict]:
    """Noise (file units) and lag (s) per channel from [sensors.<channel>] noise, tau_s."""
    noise, tau = dict(DEFAULT_NOISE), {c: 0.0 for c in CHANNELS}
    for channel, entry in data.get("sensors", {}).items():
        if channel not in CHANNELS or not isinstance(entry, dict):
            raise MeasuredDataError(f"{path}: [sensors.{channel}]: unknown channel (known: {', '.join(CHANNELS)})")
        for key, value in entry.items():
            if key not in ("noise", "tau_s") or isinstance(value, bool) or not isinstance(value, (int, float)) \
                    or not (value > 0 if key == "noise" else value >= 0):
                raise MeasuredDataError(f"{path}: [sensors.{channel}] {key} = {value!r}: give noise > 0 "
                                        f"(file units) and tau_s >= 0 (s)")
            (noise if key == "noise" else tau)[channel] = float(value)
    return noise, tau


_TARGET_TABLES = {
    "chamber": {"ambient_C": (-40.0, 60.0), "solar_W_m2": (0.0, 1500.0), "rh_percent": (0.0, 100.0)},
    "hot_soak_saturation": {"cabin_C": (-40.0, 90.0), "sigma_C": (1e-3, 20.0)},
    "pulldown": {"level_C": (-10.0, 60.0), "time_s": (1.0, 86400.0), "sigma_s": (1e-3, 86400.0)},
}


def _number(path: Path, table: str, key: str, value, lo: float, hi: float) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not lo <= value <= hi:
        raise MeasuredDataError(f"{path}: [{table}] {key} = {value!r} is not a number in {lo:g}..{hi:g}")
    return float(value)


def _read_targets(folder: Path) -> Trace | None:
    """targets.toml (docs/calibration.md): scalar targets of climatic-chamber tests, as a
    pseudo-trace of kind ``chamber`` with one sample per target (its stated sigma as the noise)."""
    path = folder / "targets.toml"
    if not path.is_file():
        return None
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise MeasuredDataError(f"{path}: not valid TOML: {exc}") from None
    unknown = set(data) - set(_TARGET_TABLES)
    if unknown:
        raise MeasuredDataError(f"{path}: unknown table(s) {', '.join(sorted(unknown))} "
                                f"(known: {', '.join(_TARGET_TABLES)})")
    values = {}
    for table, keys in _TARGET_TABLES.items():
        entry = data.get(table, {})
        if not isinstance(entry, dict):
            raise MeasuredDataError(f"{path}: [{table}] must be a table")
        extra = set(entry) - set(keys) - {"source"}
        if extra:
            raise MeasuredDataError(f"{path}: [{table}]: unknown key(s) {', '.join(sorted(extra))} "
                                    f"(known: {', '.join(keys)}, source)")
        if entry and table != "chamber":
            missing = [k for k in keys if k not in entry]
            if missing:
                raise MeasuredDataError(f"{path}: [{table}]: missing {', '.join(missing)}")
        for key, (lo, hi) in keys.items():
            if key in entry:
                values[f"{table}.{key}"] = _number(path, table, key, entry[key], lo, hi)
    missing = [k for k in _TARGET_TABLES["chamber"] if f"chamber.{k}" not in values]
    if missing:
        raise MeasuredDataError(f"{path}: [chamber]: missing {', '.join(missing)}")
    if "hot_soak_saturation.cabin_C" not in values and "pulldown.time_s" not in values:
        raise MeasuredDataError(f"{path}: no target: give [hot_soak_saturation] and/or [pulldown]")
    measured, noise, start = {}, {}, {}
    if "hot_soak_saturation.cabin_C" in values:
        measured["saturation_K"] = np.array([values["hot_soak_saturation.cabin_C"] + 273.15])
        noise["saturation_K"] = values["hot_soak_saturation.sigma_C"]
    if "pulldown.time_s" in values:
        measured["pulldown_time_s"] = np.array([values["pulldown.time_s"]])
        noise["pulldown_time_s"] = values["pulldown.sigma_s"]
        start["pulldown_level_K"] = values["pulldown.level_C"] + 273.15
    return Trace(name="targets.toml", kind="chamber", path=path, sha256=_sha256(path), time_s=np.zeros(1),
                 ambient_K=np.array([values["chamber.ambient_C"] + 273.15]),
                 solar_W_m2=np.array([values["chamber.solar_W_m2"]]),
                 relative_humidity=np.array([values["chamber.rh_percent"] / 100.0]), speed_mps=np.zeros(1), ac=True,
                 measured=measured, start=start, noise=noise, tau_s={c: 0.0 for c in measured})


def load_data(folder: str | Path) -> DataSet:
    """Read and validate every file of ``folder`` (see the module docs); MeasuredDataError on the
    first problem."""
    folder = Path(folder)
    if not folder.is_dir():
        raise MeasuredDataError(f"--data {folder}: not a folder")
    targets = _read_targets(folder)
    csvs = sorted(p.name for p in folder.glob("*.csv"))
    tests_path = folder / "tests.toml"
    if targets is not None and not csvs and not tests_path.is_file():
        return DataSet(folder, (targets,))
    tests, tests_hash = _read_tests(folder)
    files = tests.get("files", {})
    for name in csvs:
        if _kind(name) is None:
            raise MeasuredDataError(f"{folder / name}: unknown file name (hot_soak.csv, pulldown.csv or drive_*.csv)")
        if name not in files:
            raise MeasuredDataError(f"{tests_path}: no [files.\"{name}\"] entry (its start state)")
    for name in files:
        if name not in csvs:
            raise MeasuredDataError(f"{tests_path}: [files.\"{name}\"]: no such file in {folder}")
    if not csvs and targets is None:
        raise MeasuredDataError(f"{folder}: no hot_soak.csv, pulldown.csv, drive_*.csv or targets.toml")
    noise_file, tau = _sensors(tests_path, tests)
    traces = []
    for name in csvs:
        kind, path, entry = _kind(name), folder / name, files[name]
        where = str(tests_path)
        if not isinstance(entry, dict):
            raise MeasuredDataError(f"{where}: [files.\"{name}\"] must be a table")
        unknown = set(entry) - _ENTRY_KEYS
        if unknown:
            raise MeasuredDataError(f"{where}: [files.\"{name}\"]: unknown key(s) {', '.join(sorted(unknown))}")
        header, rows, _ = _read_csv(path)
        _check_header(path, kind, header)
        cols = _columns(path, header, rows)
        _check_values(path, kind, cols)
        start = _start(name, entry, where)
        need = ["cabin_C", "battery_C"] + (["soc"] if kind == "drive" else [])
        missing = [k for k in need if _start_key(k) not in start]
        if missing:
            raise MeasuredDataError(f"{where}: [files.\"{name}\"]: missing start state {', '.join(missing)}")
        validation = entry.get("validation", False)
        if not isinstance(validation, bool):
            raise MeasuredDataError(f"{where}: [files.\"{name}\"] validation = {validation!r}: true or false")
        n = len(rows)
        t = cols["time_s"] - cols["time_s"][0]
        rh = cols["rh_percent"] / 100.0 if "rh_percent" in cols else \
            np.full(n, float(entry.get("rh_percent", 40.0)) / 100.0)
        measured = {}
        for c, si in CHANNELS.items():
            if c in cols:
                v = cols[c]
                measured[si] = v + 273.15 if c.endswith("_C") else (v / 1000.0 if c == "fuel_g" else v)
        noise = {CHANNELS[c]: (s / 1000.0 if c == "fuel_g" else s) for c, s in noise_file.items()}
        traces.append(Trace(
            name=name, kind=kind, path=path, sha256=_sha256(path), time_s=t, ambient_K=cols["ambient_C"] + 273.15,
            solar_W_m2=cols["solar_W_m2"], relative_humidity=rh,
            speed_mps=cols["speed_kmh"] / 3.6 if "speed_kmh" in cols else np.zeros(n),
            ac=bool(cols["ac"][0]) if "ac" in cols else kind == "pulldown",
            measured=measured, start=start, noise=noise, tau_s={CHANNELS[c]: s for c, s in tau.items()},
            validation=validation))
    if targets is not None:
        traces.append(targets)
    if all(t.validation for t in traces):
        raise MeasuredDataError(f"{tests_path}: every file is held out for validation; nothing to calibrate on")
    return DataSet(folder, tuple(traces), tests_hash)


def _start_key(key: str) -> str:
    return {"cabin_C": "cabin_K", "battery_C": "battery_K", "soc": "soc"}[key]
