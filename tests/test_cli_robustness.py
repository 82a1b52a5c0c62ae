"""Output handling of the command line (issue 11, "Output handling"): an unusable --out is refused
before the simulation, results are written atomically (also on a full disk and under concurrent
runs), SIGINT/SIGTERM stop a run cleanly with its partial result, summary.json is strict JSON; and
the CLI side of impossible inputs (a cycle the vehicle cannot follow, a too coarse --dt)."""

import errno
import fcntl
import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pandas as pd
import pytest

from hevcool import cli, outputs

from cli_checks import one_line_error


def hevcool(*args, env=None, timeout=600):
    return subprocess.run([sys.executable, "-m", "hevcool", *map(str, args)], capture_output=True, text=True,
                          env=None if env is None else {**os.environ, **env}, timeout=timeout)


def strict_json(path: Path) -> dict:
    def refuse(constant):
        raise AssertionError(f"{path} holds {constant}, which is not JSON")

    return json.loads(path.read_text(), parse_constant=refuse)


@pytest.fixture
def short_cycle(tmp_path):
    path = tmp_path / "short.csv"
    path.write_text("time_s,speed_kmh\n0,0\n20,30\n60,30\n90,50\n150,50\n170,0\n180,0\n")
    return path


# -- an unusable --out -------------------------------------------------------------------------------


@pytest.fixture
def no_fmus(tmp_path):
    """An FMU folder that cannot exist: a run that got as far as building or loading FMUs fails with
    another error, so an --out error proves that --out was checked first."""
    return {"HEVCOOL_FMU_DIR": "/proc/no-such-folder/fmus"}


def test_out_that_is_a_file(tmp_path, short_cycle, no_fmus):
    (tmp_path / "taken").write_text("")
    one_line_error(hevcool("run", "--cycle", short_cycle, "--out", tmp_path / "taken", env=no_fmus),
                   f"--out {tmp_path / 'taken'} is a file, not a folder")


def test_out_below_a_file(tmp_path, short_cycle, no_fmus):
    (tmp_path / "taken").write_text("")
    one_line_error(hevcool("run", "--cycle", short_cycle, "--out", tmp_path / "taken" / "sub", env=no_fmus),
                   f"--out {tmp_path / 'taken' / 'sub'} is below the file {tmp_path / 'taken'}, not a folder")


def test_out_that_cannot_be_created(short_cycle, no_fmus):
    one_line_error(hevcool("run", "--cycle", short_cycle, "--out", "/proc/hevcool-out", env=no_fmus),
                   "--out /proc/hevcool-out: cannot write there:")


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_out_in_a_read_only_folder(tmp_path, short_cycle, no_fmus):
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o555)
    try:
        one_line_error(hevcool("compare", "--cycle", short_cycle, "--out", folder / "x", env=no_fmus),
                       "cannot write there: Permission denied")
    finally:
        folder.chmod(0o755)


def test_an_fmu_folder_that_cannot_be_made_is_a_one_line_error(tmp_path, short_cycle, no_fmus):
    one_line_error(hevcool("run", "--cycle", short_cycle, "--out", tmp_path / "run", env=no_fmus),
                   "the FMU folder /proc/no-such-folder/fmus cannot be made", "HEVCOOL_FMU_DIR")


def test_cabin_builds_its_fmu_with_the_fmu_builder(tmp_path, no_fmus):
    """``hevcool cabin`` builds the Cabin FMU itself (hevcool.fmu_builder): an FMU folder that
    cannot be made is its one-line error, not an ImportError of the builder's old name."""
    one_line_error(hevcool("cabin", "--out", tmp_path / "cabin", env=no_fmus), "the Cabin FMU could not be built",
                   "/proc/no-such-folder/fmus")


def test_compare_checks_its_subfolders_first(tmp_path, short_cycle, no_fmus):
    (tmp_path / "hot").write_text("")
    one_line_error(hevcool("compare", "--cycle", short_cycle, "--out", tmp_path, env=no_fmus),
                   f"--out {tmp_path / 'hot'} is a file")


# -- atomic writes -----------------------------------------------------------------------------------


def _run_in_process(*args) -> int:
    return cli.main(["run", *map(str, args)])


def test_a_full_disk_is_a_clear_error_and_keeps_the_previous_result(tmp_path, short_cycle, monkeypatch, capsys):
    out = tmp_path / "out"
    assert _run_in_process("--cycle", short_cycle, "--ambient", 25, "--out", out) == 0
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    assert set(before) == {"summary.json", "timeseries.csv", "report.png"}

    def full_disk(self, path, *args, **kwargs):
        Path(path).write_text("time_s,dt_s\n0,")  # half a file, then the disk is full
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(pd.DataFrame, "to_csv", full_disk)
    capsys.readouterr()
    assert _run_in_process("--cycle", short_cycle, "--ambient", 35, "--out", out) == 1
    err = capsys.readouterr().err.strip()
    assert err == (f"hevcool: error: cannot write the results to {out}: No space left on device; "
                   f"the files there are unchanged")
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before, "the previous result is intact"


def test_a_real_full_disk(tmp_path, short_cycle):
    """The same on a 64 kB tmpfs (needs the right to mount: root outside a restricted container)."""
    disk = tmp_path / "disk"
    disk.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(disk)], capture_output=True).returncode:
        pytest.skip("cannot mount a tmpfs here")
    try:
        (disk / "summary.json").write_text('{"complete": true}\n')
        run = hevcool("run", "--cycle", short_cycle, "--out", disk)
        one_line_error(run, f"cannot write the results to {disk}: No space left on device; the files there are "
                            f"unchanged")
        assert sorted(p.name for p in disk.iterdir()) == ["summary.json"]
        assert (disk / "summary.json").read_text() == '{"complete": true}\n'
    finally:
        subprocess.run(["umount", str(disk)], check=True)


def test_write_files_removes_the_summary_first_and_renames_it_last(tmp_path, monkeypatch):
    """A commit that dies half-way leaves no summary beside files of another run."""
    (tmp_path / "summary.json").write_text('{"complete": true}')
    (tmp_path / "timeseries.csv").write_text("old")
    replaced = []
    real_replace = os.replace

    def dying_replace(src, dst):
        if replaced:
            raise OSError(errno.EIO, "simulated crash")
        replaced.append(Path(dst).name)
        real_replace(src, dst)

    monkeypatch.setattr(outputs.os, "replace", dying_replace)
    writers = {"summary.json": lambda p: p.write_text('{"complete": true, "run": 2}'),
               "timeseries.csv": lambda p: p.write_text("new"), "report.png": lambda p: p.write_bytes(b"png")}
    with pytest.raises(outputs.OutputError, match="the files there are incomplete"):
        outputs.write_files(tmp_path, writers, last="summary.json")
    assert replaced == ["timeseries.csv"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["timeseries.csv"]


def test_concurrent_commits_are_serialised(tmp_path):
    """A commit waits for the lock on the folder, which another writer holds."""
    (tmp_path / "a.csv").write_text("old")
    lock = os.open(tmp_path, os.O_RDONLY)
    fcntl.flock(lock, fcntl.LOCK_EX)
    writer = threading.Thread(target=outputs.write_files,
                              args=(tmp_path, {"a.csv": lambda p: p.write_text("new")}))
    writer.start()
    time.sleep(0.3)
    assert (tmp_path / "a.csv").read_text() == "old", "nothing is replaced while another commit holds the lock"
    os.close(lock)
    writer.join(10)
    assert (tmp_path / "a.csv").read_text() == "new"
    assert [p.name for p in tmp_path.iterdir()] == ["a.csv"]


def test_two_concurrent_runs_leave_one_consistent_result(tmp_path, short_cycle):
    out = tmp_path / "out"
    other = tmp_path / "other.csv"
    other.write_text("time_s,speed_kmh\n0,0\n30,60\n150,60\n180,0\n")
    runs = [subprocess.Popen([sys.executable, "-m", "hevcool", "run", "--cycle", str(cycle), "--out", str(out)],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            for cycle in (short_cycle, other)]
    for run in runs:
        assert run.wait(600) == 0, run.stderr.read()
    summary = strict_json(out / "summary.json")
    df = pd.read_csv(out / "timeseries.csv")
    assert summary["complete"] is True
    assert summary["distance_km"] == pytest.approx(df["distance_m"].iloc[-1] / 1000.0, rel=1e-12)
    assert sorted(p.name for p in out.iterdir()) == ["report.png", "summary.json", "timeseries.csv"]


# -- SIGINT and SIGTERM ------------------------------------------------------------------------------


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_stops_a_run_cleanly(signum, tmp_path):
    """Stopped in the middle of the WLTC: no traceback, exit status 128 + signal, the partial
    result written and marked incomplete, no extracted FMU left in the temporary folder."""
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    out = tmp_path / "out"
    run = subprocess.Popen([sys.executable, "-m", "hevcool", "run", "--cycle", "WLTC", "--out", str(out)],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           env={**os.environ, "TMPDIR": str(tmp)})
    deadline = time.monotonic() + 120
    while len(list(tmp.iterdir())) < 2 and run.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)  # both FMUs extracted: the run starts its loop
    time.sleep(0.3)
    run.send_signal(signum)
    _, err = run.communicate(timeout=120)
    assert run.returncode == 128 + signum, err
    assert "Traceback" not in err
    name = signal.Signals(signum).name
    assert err.strip().startswith("hevcool: the run stopped at t = ") and f"interrupted by {name}" in err
    assert err.strip().endswith(f"the results up to then are in {out} (complete: false)")
    summary = strict_json(out / "summary.json")
    df = pd.read_csv(out / "timeseries.csv")
    assert summary["complete"] is False and 0 < len(df) < 1800
    assert list(tmp.iterdir()) == [], "the extracted FMUs are removed"
    assert not [p for p in out.iterdir() if p.name.startswith(".")], "no temporary files are left"


# -- strict JSON, warnings ---------------------------------------------------------------------------


def test_summary_json_is_strict_json(tmp_path):
    """A run that stands still has no fuel per distance: null, not NaN."""
    idle = tmp_path / "idle.csv"
    idle.write_text("time_s,speed_kmh\n0,0\n120,0\n")
    run = hevcool("run", "--cycle", idle, "--out", tmp_path / "out")
    assert run.returncode == 0, run.stderr
    summary = strict_json(tmp_path / "out" / "summary.json")
    assert summary["distance_km"] == 0.0 and summary["fuel_l_per_100km"] is None
    assert "no l/100 km" in run.stdout


def test_a_cycle_the_vehicle_cannot_follow_is_warned(tmp_path):
    fast = tmp_path / "fast.csv"
    fast.write_text("time_s,speed_kmh\n0,0\n10,0\n44.7,500\n120,500\n")
    run = hevcool("run", "--cycle", fast, "--out", tmp_path / "out")
    assert run.returncode == 0 and "Traceback" not in run.stderr
    warning = [line for line in run.stderr.splitlines() if line.startswith("hevcool: warning:")
               and "did not follow" in line]      # (such a drive also leaves the validated range)
    assert len(warning) == 1 and "the vehicle did not follow cycle fast" in warning[0], run.stderr
    summary = strict_json(tmp_path / "out" / "summary.json")
    assert summary["follows_cycle"] is False and summary["speed_error_max_kmh"] > 200
    assert summary["complete"] is True


def test_cycle_warnings_are_one_line(tmp_path):
    tiny = tmp_path / "tiny.csv"
    tiny.write_text("time_s,speed_kmh\n0,0\n1,10\n2,0\n")
    run = hevcool("run", "--cycle", tiny, "--out", tmp_path / "out")
    assert run.returncode == 0, run.stderr
    assert run.stderr.strip() == (f"hevcool: warning: {tiny}: 3 data rows, 2 s and 3 m: over less than 1 km a "
                                  f"fuel consumption per distance (l/100 km) means little (the engine may not even "
                                  f"start)")


def test_a_too_coarse_step_is_refused(tmp_path):
    one_line_error(hevcool("run", "--cycle", "NEDC", "--dt", 7, "--out", tmp_path),
                   "dt_s = 7 s is too coarse for cycle 'NEDC'", "km instead of 11.01 km")


def test_options_of_the_wrong_kind_are_one_line_errors(tmp_path):
    one_line_error(hevcool("run", "--cycle", "NEDC", "--dt", "nan", "--out", tmp_path), "dt_s = nan must be > 0")


def test_sweep_out_that_is_a_file(tmp_path):
    (tmp_path / "taken").write_text("")
    run = hevcool("sweep", "--ambient", "25", "--out", tmp_path / "taken")
    assert run.returncode == 2 and "Traceback" not in run.stderr
    assert run.stderr.strip() == (f"hevcool sweep: error: sweep output folder {tmp_path / 'taken' / 'cases'} is "
                                  f"below the file {tmp_path / 'taken'}, not a folder")


# -- issue 19: side paths without tracebacks -----------------------------------------------------------


@pytest.mark.parametrize("option, value, fragment", [
    ("--dt", "nan", "RunOptions: dt_s = nan must be > 0 s"),
    ("--tolerance", "2", "tolerance 2 is not in (0, 1)")])
def test_pulldown_bad_numerics_are_one_line_errors(tmp_path, no_fmus, option, value, fragment):
    """Before: a raw ValueError traceback from RunOptions."""
    one_line_error(hevcool("pulldown", option, value, "--out", tmp_path / "out", env=no_fmus), fragment)


@pytest.mark.parametrize("command", ["run", "sensitivity"])
def test_an_out_name_too_long_for_the_file_system(tmp_path, no_fmus, command):
    """Before: OSError ENAMETOOLONG from Path.exists() with a traceback."""
    out = tmp_path / ("a" * 300)
    one_line_error(hevcool(command, "--out", out, env=no_fmus), f"--out {out}: cannot write there: File name too long")


def test_sensitivity_refuses_an_unusable_out_before_its_runs(tmp_path, no_fmus):
    """Before: the runs went ahead and OutputError ended them with a traceback."""
    (tmp_path / "taken").write_text("")
    one_line_error(hevcool("sensitivity", "--out", tmp_path / "taken", env=no_fmus),
                   f"--out {tmp_path / 'taken'} is a file, not a folder")


def test_output_into_a_closed_pipe(tmp_path, short_cycle):
    """``hevcool run ... | true``: the result is written, one line on stderr, exit 141 (before: a
    BrokenPipeError traceback, exit 1)."""
    read, write = os.pipe()
    os.close(read)                                   # the reader is gone before anything is printed
    run = subprocess.run([sys.executable, "-m", "hevcool", "run", "--cycle", str(short_cycle), "--ambient", "25",
                          "--out", str(tmp_path / "out")], stdout=write, stderr=subprocess.PIPE, text=True,
                         timeout=600)
    os.close(write)
    assert run.returncode == 141, run.stderr
    assert run.stderr.strip() == "hevcool: standard output was closed before all was printed (broken pipe)"
    assert strict_json(tmp_path / "out" / "summary.json")["complete"] is True


# -- issue 19: interrupts ------------------------------------------------------------------------------


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_after_the_run_still_writes_the_finished_result(signum, tmp_path, short_cycle, monkeypatch, capsys):
    """The signal arrives after the simulation finished, while its outputs are being prepared:
    the finished result is written (complete), then the command stops with 128 + signal. Before:
    the outputs were lost."""
    real = cli._write_run

    def signalled(result, out):
        os.kill(os.getpid(), signum)                 # between the end of the run and the writing
        real(result, out)

    monkeypatch.setattr(cli, "_write_run", signalled)
    out = tmp_path / "out"
    assert _run_in_process("--cycle", short_cycle, "--ambient", 25, "--out", out) == 128 + signum
    err = capsys.readouterr().err.strip()
    assert err == f"hevcool: interrupted after the run; its results are in {out}"
    assert strict_json(out / "summary.json")["complete"] is True
    assert sorted(p.name for p in out.iterdir()) == ["report.png", "summary.json", "timeseries.csv"]


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_during_start_up_is_one_line(signum, tmp_path):
    """SIGTERM or Ctrl-C while the command line imports numpy, pandas and the models (before: exit
    -15 without a word, or a KeyboardInterrupt traceback)."""
    run = subprocess.Popen([sys.executable, "-m", "hevcool", "run", "--out", str(tmp_path / "out")],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(0.25)                                 # python is up, the imports are under way
    run.send_signal(signum)
    _, err = run.communicate(timeout=120)
    assert run.returncode == 128 + signum, err
    assert "Traceback" not in err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and signal.Signals(signum).name in lines[0], err


# -- issue 19: results beyond the models' range ----------------------------------------------------


def test_a_run_beyond_the_validated_range_says_so(tmp_path, short_cycle):
    """60 °C, 1500 W/m², a saturated sun soak: the battery starts at about 85 °C, beyond the 65 °C
    its models were validated for (before: reported as complete without a word)."""
    run = hevcool("run", "--cycle", short_cycle, "--ambient", 60, "--solar", 1500, "--soak", "sun",
                  "--soak-hours", "saturation", "--out", tmp_path / "hot")
    assert run.returncode == 0, run.stderr
    warnings = [line for line in run.stderr.splitlines() if line.startswith("hevcool: warning: ")]
    assert len(warnings) >= 1 and "the battery starts at" in warnings[0], run.stderr
    assert "outside the -40..65 °C its models were validated for" in warnings[0]
    summary = strict_json(tmp_path / "hot" / "summary.json")
    assert summary["within_validated_range"] is False and summary["complete"] is True
    assert any(w.startswith("the battery starts at 8") for w in summary["warnings"])
    mild = hevcool("run", "--cycle", short_cycle, "--ambient", 25, "--out", tmp_path / "mild")
    assert mild.returncode == 0 and "warning" not in mild.stderr, mild.stderr
    summary = strict_json(tmp_path / "mild" / "summary.json")
    assert summary["within_validated_range"] is True and summary["warnings"] == []


def test_an_energy_balance_off_by_more_than_half_a_percent_is_a_warning():
    from hevcool.cosim import range_warnings

    balance = {"residual_J": 1.0, "fuel_energy_J": 1e6, "hv_aux_loads_J": 1e5, "lv_aux_loads_J": 1e4,
               "thermal_loads_residual_J": 0.0, "battery_cabin_heat_residual_J": 0.0, "battery_to_cabin_heat_J": 0.0,
               "vent_air_residual_J": 1.37e3, "vent_air_exchanged_J": 1e5}
    summary = {"battery_start_C": 40.0, "cabin_start_C": 50.0, "energy_balance": balance}
    assert range_warnings(summary) == ["the vent air energy balance is off by 1.37 % (more than 0.5 %)"]
    balance["vent_air_residual_J"] = 4e2
    assert range_warnings(summary) == []


# -- issue 19: absurd but finite values -------------------------------------------------------------


def test_a_step_that_would_take_days_is_refused_and_a_long_one_announced(tmp_path, no_fmus):
    one_line_error(hevcool("run", "--dt", "1e-5", "--out", tmp_path / "out", env=no_fmus),
                   "dt_s = 1e-05 s on cycle 'WLTC' (1800 s) makes 1.8e+08 communication steps, more than 2e+06")
    run = hevcool("annual", "--dt", "1e-5", "--out", tmp_path / "annual", env=no_fmus)
    assert run.returncode == 2 and "makes 1.8e+08 communication steps" in run.stderr, run.stderr
    from hevcool.cosim import RunOptions, estimated_wall_s
    from hevcool.cycles import load_cycle

    assert estimated_wall_s(load_cycle("WLTC"), RunOptions(dt_s=0.001)) > cli.LONG_RUN_S


def test_run_announces_a_long_run_before_it_starts(short_cycle, monkeypatch, capsys, tmp_path):
    monkeypatch.setattr(cli, "LONG_RUN_S", 1e-3)
    assert _run_in_process("--cycle", short_cycle, "--ambient", 25, "--out", tmp_path / "out") == 0
    err = capsys.readouterr().err
    assert err.startswith("hevcool: warning: 180 s of cycle short at --dt 1 s will take about "), err


def test_sweep_refuses_a_vehicle_value_before_any_case_runs(tmp_path):
    """Before: each case ran and failed on its own ("failed: VehicleFileError ..."), exit 1."""
    run = hevcool("sweep", "--vehicle", "vehicle.test_mass_kg=-5,2000", "--ambient", "25", "--out", tmp_path / "s")
    assert run.returncode == 2 and "Traceback" not in run.stderr, run.stderr
    assert run.stderr.strip().startswith("hevcool sweep: error: --vehicle vehicle.test_mass_kg=-5: ")
    assert "test_mass_kg = -5.0: must be >= 500" in run.stderr
    assert not (tmp_path / "s" / "cases").exists()


def test_a_signal_whose_raise_was_swallowed_still_stops_the_command(capsys):
    """Python ignores an exception raised in a weakref callback (the import system's module locks
    run one), so the handler's Interrupted can vanish while the command imports; a nested
    installation keeps the signal and the next check stops (before: the run went on to exit 0)."""
    import weakref

    from hevcool.interrupts import Interrupted, Signals

    signals = Signals()
    with signals.installed():
        class Target:
            pass

        handler = signal.getsignal(signal.SIGTERM)
        target = Target()
        kept = weakref.ref(target, lambda ref: handler(signal.SIGTERM, None))  # noqa: F841
        del target                       # the callback's Interrupted is printed and ignored
        assert signals.received == signal.SIGTERM
        with signals.installed():
            with pytest.raises(Interrupted) as caught:
                signals.check()
    assert caught.value.exit_code == 143
    assert "Traceback" not in capsys.readouterr().err   # no "Exception ignored" report for it
    with signals.installed():            # a new outermost installation starts afresh
        signals.check()
