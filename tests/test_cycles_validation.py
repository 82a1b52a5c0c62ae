"""Unit-confused and implausible cycle files (issue 11, "Impossible or unit-confused inputs"):
each is refused with a CycleError or warned with a CycleWarning naming the row and value."""

import warnings

import numpy as np
import pytest

from hevcool.cycles import CycleError, CycleWarning, load_cycle


def _file(tmp_path, text, name="cycle.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.mark.parametrize("text, message", [
    # '12,5' (a decimal comma) was read as 12 with an ignored extra column
    ("time_s,speed_kmh\n0,0\n10,12,5\n20,0\n",
     r"line 3 \(data row 2\): 3 fields but the header has 2 columns .*'10,12,5' \(a decimal comma\?"),
    # Python's float() reads '1_0' as 10
    ("time_s,speed_kmh\n0,0\n1,1_0\n", r"line 3 \(data row 2\): speed_kmh = '1_0' is not a plain decimal number"),
    ("time_s,speed_kmh\n0,0\n1_0,5\n", r"time_s = '1_0' is not a plain decimal number"),
    ("time_s,speed_kmh\n0,0\n1,\u0661\u0662\n", r"speed_kmh = '\u0661\u0662' is not a plain decimal number"),
    ("time_s;speed_kmh\n0;0\n1;12,5\n", r"the file seems to use ';' as separator"),
])
def test_refused(tmp_path, text, message):
    with pytest.raises(CycleError, match=message):
        load_cycle(_file(tmp_path, text))


def test_plain_numbers_and_a_trailing_comma_are_accepted(tmp_path):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        cycle = load_cycle(_file(tmp_path, "time_s,speed_kmh\n0,0,\n10,+21.6e0,\n1200,.5e1,\n1210,0,\n"))
    assert cycle.speed_kmh.tolist() == pytest.approx([0.0, 21.6, 5.0, 0.0])


def test_a_speed_column_in_m_per_s_is_warned(tmp_path):
    nedc = load_cycle("NEDC")
    text = "time_s,speed_kmh\n" + "".join(f"{t:g},{v:.4f}\n" for t, v in zip(nedc.time_s, nedc.speed_mps))
    with pytest.warns(CycleWarning, match=r"line \d+ \(data row \d+\): speed_kmh peaks at 33.3333 .* if the column "
                                          r"is in m/s \(a peak of 120 km/h"):
        load_cycle(_file(tmp_path, text))


@pytest.mark.parametrize("name", ["NEDC", "WLTC", "PULLDOWN"])
def test_the_standard_cycles_give_no_warning(name):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_cycle(name)


def test_a_gentle_but_fast_drive_is_not_mistaken_for_m_per_s(tmp_path):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_cycle(_file(tmp_path, "time_s,speed_kmh\n0,0\n120,100\n1200,100\n1320,0\n"))


def test_a_very_short_cycle_is_warned(tmp_path):
    """A 3-row cycle was reported as 0.00 l/100 km without comment."""
    with pytest.warns(CycleWarning, match=r"3 data rows, 2 s and 3 m: over less than 1 km a fuel consumption per "
                                          r"distance \(l/100 km\) means little"):
        load_cycle(_file(tmp_path, "time_s,speed_kmh\n0,0\n1,10\n2,0\n"))


def test_resampling_keeps_the_distance():
    """The distance lost at large steps comes from the powertrain (tests/test_api_validation.py),
    not from the resampling: linear interpolation keeps it within 0.4 % up to 10 s."""
    for name in ("NEDC", "WLTC"):
        cycle = load_cycle(name)
        for dt in (0.1, 2.0, 7.0, 10.0):
            assert cycle.resample(dt).distance_m == pytest.approx(cycle.distance_m, rel=0.004)
    assert np.all(np.diff(load_cycle("NEDC").resample(7.0).time_s) == 7.0)


def test_a_byte_order_mark_is_not_part_of_the_header(tmp_path):
    path = tmp_path / "excel.csv"
    path.write_bytes("time_s,speed_kmh\n0,0\n60,40\n120,40\n180,0\n".encode("utf-8-sig"))
    assert load_cycle(path).max_speed_mps * 3.6 == pytest.approx(40.0)


def test_a_file_loaded_again_is_read_again(tmp_path):
    """Loading a cycle again (once per case of a sweep) gives the same cycle and the same warnings;
    the file changed at the same path is validated afresh."""
    path = _file(tmp_path, "time_s,speed_kmh\n0,0\n1,10\n2,0\n")
    for _ in range(2):
        with pytest.warns(CycleWarning, match="3 data rows, 2 s and 3 m"):
            cycle = load_cycle(path)
        assert cycle.time_s.tolist() == [0.0, 1.0, 2.0] and cycle.speed_kmh.tolist() == pytest.approx([0.0, 10.0, 0.0])
    path.write_text("time_s,speed_kmh\n0,0\n1,100\n2,0\n")
    with pytest.raises(CycleError, match=r"line 3 \(data row 2\): speed_kmh = 100 gives an acceleration of 27.8 m/s²"):
        load_cycle(path)
