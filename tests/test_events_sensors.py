"""A header that names its camera but no geometry: the sensor table, and where every
reader's resolution came from (``resolution_source``, ``events info``)."""
import json

import numpy as np
import pytest

import events
from events import EventArray, write_events
from events.__main__ import main
from events.formats.header import read_header
from events.formats.sensors import SENSORS, sensor_from_header

EVT2_WORDS = np.array([0x8 << 28, 1 << 28 | 600 << 11 | 470], "<u4")  # TIME_HIGH, ON (600, 470)


def raw(header: str, words=EVT2_WORDS) -> bytes:
    return header.encode() + words.tobytes()


def header_of(text: str):
    import io

    return read_header(io.BytesIO(text.encode()), "h.raw")


@pytest.mark.parametrize("line, sensor", [
    ("% plugin_name hal_plugin_gen3_fx3", "Gen3 VGA"),
    ("% plugin_name hal_plugin_gen31_evk3", "Gen3.1 VGA"),
    ("% plugin_name hal_plugin_gen41_evk2", "Gen4.1 HD"),
    ("% plugin_name hal_plugin_gen4_fx3", "Gen4 HD"),
    ("% plugin_name hal_plugin_imx636_evk4", "IMX636 HD"),
    ("% plugin_name hal_plugin_genx320_cx3", "GenX320"),
    ("% system_ID 21", "Gen3 VGA"),          # 0x15, CCAM3 Gen3 EVK
    ("% system_ID 49", "IMX636 HD"),         # 0x31, EVK3 IMX636
    ("% system_ID 40", "Gen3.1 VGA"),        # 0x28, EVK3 Gen3.1 EVT3
    ("% system_ID 64", "GenX320"),
    ("% sensor_generation 4.1", "Gen4.1 HD"),
    ("% generation 3.1", "Gen3.1 VGA"),
])
def test_sensor_table_lookups(line, sensor):
    found = sensor_from_header(header_of(line + "\n% evt 2.0\n"))
    assert found is not None and found[0].name == sensor


@pytest.mark.parametrize("line", ["% plugin_name hal_plugin_prophesee", "% system_ID 52",
                                  "% generation 4.2", "% generation 3.0", "% system_ID 0x15",
                                  "% camera_integrator_name Prophesee"])
def test_ambiguous_or_unknown_cameras_name_no_sensor(line):
    assert sensor_from_header(header_of(line + "\n")) is None


def test_plugin_name_wins_over_system_id():
    found = sensor_from_header(header_of("% system_ID 49\n% plugin_name hal_plugin_gen3_fx3\n"))
    assert found[0].name == "Gen3 VGA" and found[1] == "plugin_name"


def test_table_sizes():
    sizes = {s.name: s.resolution for s in SENSORS}
    assert sizes["Gen3 VGA"] == sizes["Gen3.1 VGA"] == (640, 480)
    assert sizes["Gen4 HD"] == sizes["Gen4.1 HD"] == sizes["IMX636 HD"] == (1280, 720)
    assert sizes["GenX320"] == (320, 320)


@pytest.mark.parametrize("header, size, kind, text", [
    ("% evt 2.0\n% plugin_name hal_plugin_gen3_fx3\n", (640, 480), "sensor",
     "from the sensor table (Gen3 VGA), by plugin_name hal_plugin_gen3_fx3"),
    ("% evt 2.0\n% geometry 800x600\n% plugin_name hal_plugin_gen3_fx3\n", (800, 600), "header",
     "from the header (% geometry 800x600)"),
    ("% format EVT2;height=500;width=700\n% system_ID 21\n", (700, 500), "header",
     "from the header (% format ...;width=;height=)"),
    ("% evt 2.0\n% serial_number 1\n", (1280, 720), "default", "by default (the EVK4's 1280 x 720"),
])
def test_raw_resolution_and_its_source(header, size, kind, text):
    rec = events.decode_bytes(raw(header), name="r.raw")
    assert (rec.width, rec.height) == size
    assert rec.resolution_source.kind == kind
    assert rec.resolution_source.describe().startswith(text)
    opt = events.decode_bytes(raw(header), name="r.raw", resolution=(1024, 768))
    assert (opt.width, opt.height) == (1024, 768) and opt.resolution_source.kind == "option"


def test_dat_without_width_height_uses_the_sensor_table(tmp_path):
    head = b"% Data file containing CD events\n% Version 2\n% plugin_name hal_plugin_gen31_fx3\n"
    rec_ = np.array([[5, 600 | 470 << 14 | 1 << 28]], "<u4")
    rec = events.decode_bytes(head + bytes((0x0C, 8)) + rec_.tobytes(), name="d.dat")
    assert (rec.width, rec.height) == (640, 480) and rec.resolution_source.sensor == "Gen3.1 VGA"
    assert rec.events.x.tolist() == [600] and rec.stats.anomalies == 0


def test_table_formats_say_metadata_or_extent(tmp_path):
    ev = EventArray.from_arrays([1, 2], [3, 9], [4, 5], [1, 0], 64, 48)
    write_events(tmp_path / "a.npz", ev)
    assert events.read_recording(tmp_path / "a.npz").resolution_source.kind == "metadata"
    (tmp_path / "b.csv").write_text("1,3,4,1\n2,9,5,0\n")
    rec = events.read_recording(tmp_path / "b.csv")
    assert (rec.width, rec.height) == (10, 6) and rec.resolution_source.kind == "extent"


def test_info_prints_source_and_extent(tmp_path, capsys):
    path = tmp_path / "gen3.raw"
    path.write_bytes(raw("% evt 2.0\n% plugin_name hal_plugin_gen3_fx3\n"))
    assert main(["info", str(path)]) == 0
    out = capsys.readouterr().out
    assert "resolution:  640 x 480 from the sensor table (Gen3 VGA), by plugin_name " \
           "hal_plugin_gen3_fx3" in out
    assert "extent:      x 600..600, y 470..470 (1 x 1 px)" in out
    assert main(["info", str(path), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["resolution_source"]["sensor"] == "Gen3 VGA"
    assert d["extent"] == {"x_min": 600, "x_max": 600, "y_min": 470, "y_max": 470}
    # An event beyond the implied sensor is counted, and --resolution fixes it.
    path.write_bytes(raw("% evt 2.0\n% plugin_name hal_plugin_gen3_fx3\n",
                         np.array([0x8 << 28, 1 << 28 | 700 << 11 | 3], "<u4")))
    assert main(["info", str(path)]) == 0
    assert "out_of_bounds=1" in capsys.readouterr().out
    assert main(["info", str(path), "--resolution", "1280x720"]) == 0
    out = capsys.readouterr().out
    assert "1280 x 720 from the option" in out and "anomalies:   none" in out


def test_convert_takes_resolution(tmp_path, capsys):
    path = tmp_path / "old.raw"
    path.write_bytes(raw("% evt 2.0\n% serial_number 1\n"))
    assert main(["convert", str(path), str(tmp_path / "o.npz"), "--resolution", "640x480"]) == 0
    capsys.readouterr()
    ev = events.read_events(tmp_path / "o.npz")
    assert (ev.width, ev.height) == (640, 480) and ev.x.tolist() == [600]
