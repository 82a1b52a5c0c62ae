"""Drive cycles: load, validate and resample vehicle speed traces.

A cycle file is a CSV with ``#`` comment lines (provenance), a header line naming at least the
columns ``time_s`` (time in s) and ``speed_kmh`` (vehicle speed in km/h), and one row per sample.
km/h exists only in the file; :class:`DriveCycle` holds SI units (s, m/s).

>>> cyc = load_cycle("WLTC")
>>> round(cyc.distance_m / 1000, 2), cyc.duration_s
(23.27, 1800.0)

Validation (each failure raises :class:`CycleError` naming file, line, data row, column, value):

* the file exists, is UTF-8 text and has a header with ``time_s`` and ``speed_kmh``;
* every data row has as many fields as the header (a decimal comma, ``12,5``, would otherwise
  shift the columns), and a plain decimal number in both columns (``1_0`` or ``1,5`` are refused,
  not read as 10 or 1) that is finite;
* time is strictly increasing; speeds are non-negative;
* the acceleration between consecutive rows is at most :data:`MAX_ACCELERATION_MPS2` (5 m/s², about
  0.5 g) in magnitude: more than tyres transmit on a dry road, so larger values are unit errors;
* there are at least two rows.

Plausibility (a :class:`CycleWarning` naming the row and value): a trace that is implausibly gentle
in km/h but an ordinary drive in m/s (see :data:`MPS_SUSPECT_MAX_KMH`), and a cycle shorter than
:data:`MIN_MEANINGFUL_DISTANCE_M`, over which a fuel consumption per distance means little.
"""

from __future__ import annotations

import csv
import hashlib
import math
import re
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import numpy as np

from . import paths

__all__ = [
    "CycleError",
    "CycleWarning",
    "DriveCycle",
    "MAX_ACCELERATION_MPS2",
    "STANDARD_CYCLES",
    "cycles_dir",
    "load_cycle",
]

#: Largest |acceleration| in m/s² accepted between two consecutive samples of a cycle.
MAX_ACCELERATION_MPS2 = 5.0

#: A speed column whose peak is at most this (km/h as read) and whose accelerations stay below
#: MPS_SUSPECT_MAX_ACCELERATION_MPS2 is suspected to be in m/s: read as m/s it is an ordinary
#: drive (the NEDC in m/s peaks at 33.3 with 0.29 m/s² as km/h, 1.04 m/s² as m/s).
MPS_SUSPECT_MAX_KMH = 60.0
MPS_SUSPECT_MAX_ACCELERATION_MPS2 = 0.5

#: A cycle shorter than this (m) gets a warning: fuel per distance means little over it.
MIN_MEANINGFUL_DISTANCE_M = 1000.0

#: A plain decimal number (no digit separators such as ``1_0``, no decimal comma).
_DECIMAL = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")

#: Names of the cycles shipped in the repository's ``cycles/`` folder (case-insensitive).
STANDARD_CYCLES = ("NEDC", "WLTC", "PULLDOWN", "UDDS", "HWFET")

TIME_COLUMN = "time_s"
SPEED_COLUMN = "speed_kmh"
KMH_PER_MPS = 3.6


class CycleError(ValueError):
    """A drive-cycle file or name is invalid; the message names file, row and value."""


class CycleWarning(UserWarning):
    """A drive-cycle file is valid but implausible (units, length); the message names row and value."""


def cycles_dir() -> Path:
    """Folder holding the standard cycles: ``<checkout>/cycles`` (see :mod:`hevcool.paths`;
    ``HEVCOOL_ROOT`` overrides the checkout)."""
    return paths.cycles_dir()


@dataclass(frozen=True)
class DriveCycle:
    """A vehicle speed trace in SI units.

    Attributes:
        name: cycle name (standard name or file stem).
        time_s: sample times in s, strictly increasing.
        speed_mps: vehicle speed in m/s at each sample, >= 0.
        source: file the cycle was read from ('' if built in memory).
        header: the ``#`` comment lines of the file (provenance), without the ``#``.
    """

    name: str
    time_s: np.ndarray
    speed_mps: np.ndarray
    source: str = ""
    header: tuple[str, ...] = field(default=(), repr=False)

    def __post_init__(self) -> None:
        t = np.asarray(self.time_s, dtype=float)
        v = np.asarray(self.speed_mps, dtype=float)
        if t.ndim != 1 or t.shape != v.shape or t.size < 2:
            raise CycleError(f"cycle {self.name!r}: time_s and speed_mps must be 1-D arrays of "
                             f"equal length >= 2 (got shapes {t.shape} and {v.shape})")
        t.setflags(write=False)
        v.setflags(write=False)
        object.__setattr__(self, "time_s", t)
        object.__setattr__(self, "speed_mps", v)

    @property
    def speed_kmh(self) -> np.ndarray:
        """Vehicle speed in km/h (for display only)."""
        return self.speed_mps * KMH_PER_MPS

    @property
    def duration_s(self) -> float:
        """Time from the first to the last sample, s."""
        return float(self.time_s[-1] - self.time_s[0])

    @property
    def distance_m(self) -> float:
        """Distance driven, m: trapezoidal integral of the speed (exact for linear ramps)."""
        v, t = self.speed_mps, self.time_s
        return float(np.sum(0.5 * (v[1:] + v[:-1]) * np.diff(t)))

    @property
    def max_speed_mps(self) -> float:
        """Largest speed in the trace, m/s."""
        return float(self.speed_mps.max())

    @property
    def mean_speed_mps(self) -> float:
        """Distance divided by duration, m/s."""
        return self.distance_m / self.duration_s

    @property
    def acceleration_mps2(self) -> np.ndarray:
        """Acceleration of each interval between samples (length n-1), m/s²."""
        return np.diff(self.speed_mps) / np.diff(self.time_s)

    def resample(self, dt_s: float) -> "DriveCycle":
        """Linear interpolation onto ``t0, t0 + dt_s, ...`` up to the last sample time.

        The last sample is included when the duration is a multiple of ``dt_s`` (to 1e-9 s);
        otherwise the new trace ends at the last grid point before it.
        """
        dt_s = float(dt_s)
        if not (math.isfinite(dt_s) and dt_s > 0.0):
            raise CycleError(f"cycle {self.name!r}: resampling step dt_s = {dt_s!r} must be > 0")
        n = int(math.floor(self.duration_s / dt_s + 1e-9)) + 1
        if n < 2:
            raise CycleError(f"cycle {self.name!r}: dt_s = {dt_s} s is longer than the "
                             f"cycle ({self.duration_s} s)")
        t_new = self.time_s[0] + dt_s * np.arange(n)
        v_new = np.interp(t_new, self.time_s, self.speed_mps)
        return DriveCycle(self.name, t_new, v_new, self.source, self.header)

    def head(self, duration_s: float) -> "DriveCycle":
        """The first ``duration_s`` seconds of the cycle (samples with t - t0 <= duration_s)."""
        keep = self.time_s - self.time_s[0] <= duration_s + 1e-9
        return DriveCycle(self.name, self.time_s[keep], self.speed_mps[keep],
                          self.source, self.header)


def _resolve(name_or_path: str | Path) -> tuple[str, Path]:
    if isinstance(name_or_path, str) and name_or_path.upper() in STANDARD_CYCLES:
        name = name_or_path.upper()
        return name, cycles_dir() / f"{name}.csv"
    path = Path(name_or_path)
    if not path.is_file():
        if isinstance(name_or_path, str) and path.suffix == "" and not path.exists():
            raise CycleError(f"unknown cycle {str(name_or_path)!r}: not one of "
                             f"{', '.join(STANDARD_CYCLES)} and no such file")
        raise CycleError(f"cycle file not found: {path}")
    return path.stem, path


def _number(text: str, path: Path, line: int, row: int, column: str) -> float:
    where = f"{path}, line {line} (data row {row})"
    text = text.strip()
    try:
        x = float(text)
    except ValueError:
        raise CycleError(f"{where}: {column} = {text!r} is not a number") from None
    if not math.isfinite(x):
        raise CycleError(f"{where}: {column} = {text!r} is not a finite number")
    if not _DECIMAL.fullmatch(text):  # float() also reads '1_0' as 10 and non-ASCII digits
        raise CycleError(f"{where}: {column} = {text!r} is not a plain decimal number "
                         f"(digits, one '.', optional exponent)")
    return x


def _plausibility(path: Path, times: tuple[float, ...], speeds_kmh: tuple[float, ...], lines: tuple[int, ...]) -> None:
    """Warn about a speed column that looks like m/s and about a cycle too short for l/100 km."""
    t, v = np.asarray(times), np.asarray(speeds_kmh)
    i_max = int(np.argmax(v))
    a_max = float(np.max(np.abs(np.diff(v) / KMH_PER_MPS / np.diff(t))))
    if 0.0 < v[i_max] <= MPS_SUSPECT_MAX_KMH and a_max <= MPS_SUSPECT_MAX_ACCELERATION_MPS2 \
            and t[-1] - t[0] >= 60.0:
        warnings.warn(f"{path}, line {lines[i_max]} (data row {i_max + 1}): {SPEED_COLUMN} peaks at "
                      f"{v[i_max]:g} with accelerations of at most {a_max:.2g} m/s², a very gentle "
                      f"drive in km/h; if the column is in m/s (a peak of {v[i_max] * KMH_PER_MPS:.0f} "
                      f"km/h and {a_max * KMH_PER_MPS:.2g} m/s²), convert it to km/h",
                      CycleWarning, stacklevel=3)
    distance = float(np.sum(0.5 * (v[1:] + v[:-1]) * np.diff(t))) / KMH_PER_MPS
    if 0.0 < distance < MIN_MEANINGFUL_DISTANCE_M:
        warnings.warn(f"{path}: {len(t)} data rows, {t[-1] - t[0]:g} s and {distance:.0f} m: over less "
                      f"than {MIN_MEANINGFUL_DISTANCE_M / 1000:g} km a fuel consumption per distance "
                      f"(l/100 km) means little (the engine may not even start)",
                      CycleWarning, stacklevel=3)


class _Rows(NamedTuple):
    """A cycle file's validated contents (immutable)."""

    header: tuple[str, ...]     #: the ``#`` comment lines before the header, without the ``#``
    time_s: tuple[float, ...]
    speed_kmh: tuple[float, ...]
    lines: tuple[int, ...]      #: line number of each data row


#: the cycle file last parsed at each path in this process, with what it was parsed from and for:
#: ((SHA-256 of the text, largest acceleration), its rows). A sweep or a calibration loads the
#: same cycle for every case; the rows are immutable, and a changed file is parsed afresh.
_PARSED: dict[str, tuple[tuple[str, float], _Rows]] = {}


def load_cycle(name_or_path: str | Path, *,
               max_acceleration_mps2: float = MAX_ACCELERATION_MPS2) -> DriveCycle:
    """Load a standard cycle by name (``NEDC``, ``WLTC``, ``PULLDOWN``, ``UDDS``, ``HWFET``) or a
    CSV file by path.

    Args:
        name_or_path: standard cycle name (case-insensitive) or path to a CSV file with columns
            ``time_s`` (s) and ``speed_kmh`` (km/h).
        max_acceleration_mps2: largest accepted |acceleration| between consecutive rows, m/s².

    Returns:
        The validated cycle in SI units.

    Raises:
        CycleError: the file is missing or invalid; the message names file, line, data row
            (1-based, counting data rows only), column and value.
    """
    if not isinstance(name_or_path, (str, Path)):
        raise TypeError(f"load_cycle: name_or_path = {name_or_path!r} is a {type(name_or_path).__name__}, "
                        f"not a cycle name or a CSV path")
    name, path = _resolve(name_or_path)
    try:
        text = path.read_text(encoding="utf-8-sig")  # a spreadsheet's byte-order mark is no header text
    except (OSError, UnicodeDecodeError) as exc:
        raise CycleError(f"cannot read cycle file {path}: {exc}") from None
    parsed_from = (hashlib.sha256(text.encode()).hexdigest(), max_acceleration_mps2)
    kept = _PARSED.get(str(path))
    if kept is not None and kept[0] == parsed_from:
        rows = kept[1]
    else:
        rows = _parse(text, path, max_acceleration_mps2)
        _PARSED[str(path)] = (parsed_from, rows)
    _plausibility(path, rows.time_s, rows.speed_kmh, rows.lines)
    return DriveCycle(
        name=name,
        time_s=np.asarray(rows.time_s),
        speed_mps=np.asarray(rows.speed_kmh) / KMH_PER_MPS,
        source=str(path),
        header=rows.header,
    )


def _parse(text: str, path: Path, max_acceleration_mps2: float) -> _Rows:
    """The rows of a cycle file's ``text``, validated (CycleError naming line, row, column, value)."""
    header_lines: list[str] = []
    columns: list[str] | None = None
    i_time = i_speed = -1
    times: list[float] = []
    speeds_kmh: list[float] = []
    rows_lines: list[int] = []

    for line_no, raw in enumerate(text.splitlines(), start=1):
        stripped = raw.strip()
        if not stripped:
            continue
        if stripped.startswith("#"):
            if columns is None:
                header_lines.append(stripped[1:].strip())
            continue
        fields = next(csv.reader([stripped]))
        if columns is None:
            columns = [f.strip() for f in fields]
            if TIME_COLUMN not in columns or SPEED_COLUMN not in columns:
                hint = (" (the file seems to use ';' as separator: hevcool reads comma-separated "
                        "files with '.' as decimal point)" if ";" in stripped else "")
                raise CycleError(f"{path}, line {line_no}: header must contain the columns "
                                 f"{TIME_COLUMN!r} and {SPEED_COLUMN!r} (time in s, speed in "
                                 f"km/h); found {columns}{hint}")
            i_time, i_speed = columns.index(TIME_COLUMN), columns.index(SPEED_COLUMN)
            continue
        row = len(times) + 1
        while len(fields) > len(columns) and not fields[-1].strip():
            fields.pop()  # trailing empty fields (a spreadsheet's trailing comma)
        if len(fields) > len(columns):
            raise CycleError(f"{path}, line {line_no} (data row {row}): {len(fields)} fields but "
                             f"the header has {len(columns)} columns {columns}: {stripped!r} (a "
                             f"decimal comma? use '.' for decimals in a comma-separated file)")
        if len(fields) <= max(i_time, i_speed):
            raise CycleError(f"{path}, line {line_no} (data row {row}): expected "
                             f"{len(columns)} columns {columns}, found {len(fields)}: {stripped!r}")
        t = _number(fields[i_time], path, line_no, row, TIME_COLUMN)
        v = _number(fields[i_speed], path, line_no, row, SPEED_COLUMN)
        if v < 0.0:
            raise CycleError(f"{path}, line {line_no} (data row {row}): {SPEED_COLUMN} = "
                             f"{fields[i_speed].strip()} is negative (speeds must be >= 0 km/h)")
        if times:
            t_prev = times[-1]
            if t <= t_prev:
                raise CycleError(f"{path}, line {line_no} (data row {row}): {TIME_COLUMN} = "
                                 f"{fields[i_time].strip()} does not increase (previous row: "
                                 f"{t_prev:g} s); time must be strictly increasing")
            a = (v - speeds_kmh[-1]) / KMH_PER_MPS / (t - t_prev)
            if abs(a) > max_acceleration_mps2:
                raise CycleError(
                    f"{path}, line {line_no} (data row {row}): {SPEED_COLUMN} = "
                    f"{fields[i_speed].strip()} gives an acceleration of {a:.3g} m/s² from the "
                    f"previous row ({speeds_kmh[-1]:g} km/h at {t_prev:g} s to {v:g} km/h at "
                    f"{t:g} s); |a| must be <= {max_acceleration_mps2:g} m/s²")
        times.append(t)
        speeds_kmh.append(v)
        rows_lines.append(line_no)

    if columns is None:
        raise CycleError(f"{path}: no header line found (expected '{TIME_COLUMN},{SPEED_COLUMN}')")
    if len(times) < 2:
        raise CycleError(f"{path}: a cycle needs at least 2 data rows, found {len(times)}")
    return _Rows(tuple(header_lines), tuple(times), tuple(speeds_kmh), tuple(rows_lines))
