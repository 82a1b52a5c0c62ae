"""Outputs of ``hevcool annual``: ``annual.json``, ``trips.csv``, ``annual.png`` and the printed
summary (l, l/100 km, °C and % appear only here and in the files)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..outputs import json_text, write_files  # noqa: E402
from .method import AnnualResult  # noqa: E402

__all__ = ["summary_text", "write_outputs"]

_MONTHS = ("Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec")
TRIP_COLUMNS = ("month", "day", "hour", "ambient_C", "solar_W_m2", "rh_percent", "ac", "distance_km",
                "baseline_l_per_100km", "penalty_l_per_100km", "fuel_l_per_100km", "penalty_percent",
                "fuel_l", "cooling_fuel_l")


def plot_annual(result: AnnualResult, path: Path) -> None:
    """Monthly cooling fuel (bars) with the monthly penalty, and a month x trip-hour heat map of
    the mean cooling penalty (% of the baseline fuel)."""
    s, trips = result.summary, result.trips
    fig, (ax, hm) = plt.subplots(1, 2, figsize=(13, 4.8), gridspec_kw={"width_ratios": [3, 2]})
    months = [m["month"] for m in s["monthly"]]
    ax.bar([_MONTHS[m - 1] for m in months], [m["cooling_fuel_l"] for m in s["monthly"]], color="tab:blue")
    ax.set_ylabel("cooling fuel in l")
    twin = ax.twinx()
    twin.plot([_MONTHS[m - 1] for m in months], [m["cooling_penalty_percent"] for m in s["monthly"]],
              "o-", color="tab:red")
    twin.set_ylabel("cooling penalty in % of the baseline fuel", color="tab:red")
    twin.set_ylim(bottom=0.0)
    ax.set_title(f"{s['annual_cooling_fuel_l']:.1f} l a year for cooling, "
                 f"+{s['cooling_penalty_percent']:.2f} % over the A/C-off baseline")
    ax.grid(axis="y", alpha=0.3)
    table = trips.pivot_table(index="hour", columns="month", values="penalty_percent", aggfunc="mean")
    table = table.reindex(index=s["trip_start_hours"], columns=range(1, 13))   # a row per trip hour, even
    known = table.to_numpy()[np.isfinite(table.to_numpy())]                    # when every run failed
    image = hm.imshow(table.to_numpy(), aspect="auto", cmap="YlOrRd", vmin=0.0, origin="lower",
                      vmax=max(float(known.max()), 1e-9) if known.size else 1.0)
    hm.set_xticks(range(12), [m[0] for m in _MONTHS])
    hm.set_yticks(range(len(table.index)), [f"{h:02d}:00" for h in table.index])
    hm.set_xlabel("month")
    hm.set_ylabel("trip start (local standard time)")
    hm.set_title("mean cooling penalty of a trip, %")
    for (i, j), value in np.ndenumerate(table.to_numpy()):
        if np.isfinite(value):
            label = f"{value:.0f}" if value >= 9.5 else "0" if abs(value) < 0.05 else f"{value:.1f}"
            hm.text(j, i, label, ha="center", va="center", fontsize=7)
    fig.colorbar(image, ax=hm)
    loc = s["location"]
    fig.suptitle(f"{loc['name']}, {loc['state']} ({s['weather_format']}): {s['trips']} trips of "
                 f"{s['trip_cycle']}, {s['annual_distance_km']:.0f} km a year")
    fig.tight_layout()
    fig.savefig(path, dpi=100, format="png")
    plt.close(fig)


def write_outputs(result: AnnualResult, out_dir: Path) -> dict[str, Path]:
    """Write ``annual.json`` (strict JSON), ``trips.csv`` and ``annual.png`` into ``out_dir``,
    atomically and together (:func:`hevcool.outputs.write_files`, ``annual.json`` last)."""
    text = json_text(result.summary)
    columns = [*TRIP_COLUMNS, *(c for c in result.trips.columns if c.startswith("comfort_"))]
    writers = {"trips.csv": lambda p: result.trips[columns].to_csv(p, index=False, float_format="%.6g"),
               "annual.png": lambda p: plot_annual(result, p),
               "annual.json": lambda p: p.write_text(text, encoding="utf-8")}
    write_files(out_dir, writers, last="annual.json")
    return {"json": out_dir / "annual.json", "csv": out_dir / "trips.csv", "png": out_dir / "annual.png"}


def _per_100km(litres: float, km: float) -> str:
    return f"{100 * litres / km:.2f} l/100 km" if km > 0 else "no trip with a result"


def summary_text(result: AnnualResult) -> str:
    s = result.summary
    loc, check = s["location"], s["interpolation_check"]
    hours = ", ".join(f"{h:02d}:00" for h in s["trip_start_hours"])
    lines = [
        f"{loc['name']}, {loc['state']} ({s['weather_format']}, {s['weather_file']})",
        f"  {s['trips']} trips of {s['trip_cycle']} ({s['trip_distance_km']:.2f} km each, starting {hours}), "
        f"{s['annual_distance_km']:.0f} km; {s['trips_with_ac']} warm enough for the A/C",
        f"  annual fuel {s['annual_fuel_l']:.1f} l ({_per_100km(s['annual_fuel_l'], s['annual_distance_km'])}), "
        f"of it cooling {s['annual_cooling_fuel_l']:.1f} l: +{s['cooling_penalty_percent']:.2f} % over the "
        f"A/C-off baseline ({s['annual_baseline_fuel_l']:.1f} l)",
    ]
    if s["monthly"]:
        top = max(s["monthly"], key=lambda m: m["cooling_fuel_l"])
        lines.append(f"  most cooling in {_MONTHS[top['month'] - 1]}: {top['cooling_fuel_l']:.2f} l "
                     f"(+{top['cooling_penalty_percent']:.1f} %)")
    comfort = s.get("comfort")
    if comfort and "ppd_minutes" in comfort:
        c = comfort["ppd_minutes"]
        error = "" if c["check_error_percent"] is None else \
            f"; the check's trips {c['check_error_percent']:+.1f} % from their direct runs"
        lines.append(f"  comfort: {c['annual_sum']:.0f} PPD-min over the {comfort['trips']} trips with the A/C, "
                     f"{c['mean_per_trip']:.1f} a trip{error}")
    if check.get("trips_run"):
        verdict = "passed" if check["passed"] else "NOT passed"
        lines.append(f"  interpolation check: {check['trips_run']} trips run directly; estimated error of the "
                     f"annual cooling fuel {check['estimated_annual_error_l']:.2f} l "
                     f"({check['estimated_annual_error_percent']:+.1f} ± {check['standard_error_percent']:.1f} %, limit "
                     f"{check['limit_percent']:g} %, or {check['floor_percent_of_fuel']:g} % of the fuel: "
                     f"{check['estimated_annual_error_percent_of_fuel']:.3f} %): {verdict}")
    else:
        verdict = ": NOT passed" if check.get("passed") is False else ""
        lines.append(f"  interpolation check: {check.get('note', 'not run')}{verdict}")
    grid = s["grid"]
    lines.append(f"  grid: {grid['runs']} runs" + (f", {len(grid['runs_failed'])} failed" if grid["runs_failed"] else ""))
    for failure in grid["runs_failed"][:5]:
        lines.append(f"    failed: {failure}")
    for name, report in s["missing_data"].items():
        lines.append(f"  missing data: {report['hours']} hours without {name} ({report['interpolated_in_time']} "
                     f"interpolated in time, {report['from_monthly_mean_day']} from the month's mean day; "
                     f"first {', '.join(report['first'])})")
    for note in s["weather_notes"]:
        lines.append(f"  note: {note}")
    if not s["complete"]:
        lines.append(f"  INCOMPLETE: {s['trips_missing']} trips have no result (a grid run they need failed)")
    return "\n".join(lines)
