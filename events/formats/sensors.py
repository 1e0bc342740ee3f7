"""Which Prophesee sensor a RAW / DAT header names, and so its pixel array, for files whose
header names a camera but no geometry (older EVT 2.0 recordings, some DAT files).

The header keys that identify a camera, tried in this order:

* ``% plugin_name`` (``hal_plugin_gen3_fx3``, ``hal_plugin_imx636_evk4``, ...): the
  HAL plugin that recorded the file, named after the sensor;
* ``% system_ID`` (decimal, ``21``): the camera board's id in Prophesee's OpenEB
  (``devices/utils/device_system_id.h``: 0x15 is the CCAM3 Gen3 EVK, 0x31 the EVK3
  IMX636, ...);
* ``% sensor_generation`` / ``% generation`` (``3.1``, ``4.1``): only where a generation
  has a single pixel array (3.0 covers the Gen3 VGA and the Gen3 ATIS HVGA, 4.2 the IMX636
  HD and the IMX637 VGA, so those two say nothing).

Sensors left out because their pixel arrays could not be confirmed: the Gen1 / Gen2 ATIS,
the Gen3 ATIS HVGA (its files come from the same ``gen3`` plugin as the VGA; read one with
``resolution=(480, 360)``), the IMX637 and IMX647. A file that names one of those, or no
camera at all, gets the default and says so.
"""

from __future__ import annotations

import dataclasses
import re

__all__ = ["Sensor", "SENSORS", "sensor_from_header"]


@dataclasses.dataclass(frozen=True)
class Sensor:
    """One pixel array: ``name`` as Prophesee spells it, ``width`` x ``height`` px,
    the ``plugin`` regex that matches its HAL plugin names, the ``system_ids`` of
    boards that carry it, the unambiguous ``generations``."""

    name: str
    width: int
    height: int
    plugin: str
    system_ids: tuple[int, ...] = ()
    generations: tuple[str, ...] = ()

    @property
    def resolution(self) -> tuple[int, int]:
        return self.width, self.height


# Order matters for the plugin regexes: "gen41" before "gen4", "gen31" before "gen3".
SENSORS = (
    Sensor("IMX636 HD", 1280, 720, r"imx636", (0x31, 0x32, 0x3A)),
    Sensor("IMX646 HD", 1280, 720, r"imx646", (0x35,)),
    Sensor("GenX320", 320, 320, r"genx320", (0x40,), ("320", "320.0")),
    Sensor("Gen4.1 HD", 1280, 720, r"gen41", (0x27, 0x30), ("4.1",)),
    Sensor("Gen4 HD", 1280, 720, r"gen4(?![0-9])", (0x1A, 0x9A, 0x1E, 0x1F, 0x20, 0x2E),
           ("4", "4.0")),
    Sensor("Gen3.1 VGA", 640, 480, r"gen31", (0x1C, 0x22, 0xA2, 0x23, 0x28, 0x29), ("3.1",)),
    Sensor("Gen3 VGA", 640, 480, r"gen3(?![0-9])", (0x15,)),
)


def _by_plugin(value: str) -> Sensor | None:
    name = value.strip().lower()
    for s in SENSORS:
        if re.search(s.plugin, name):
            return s
    return None


def _by_system_id(value: str) -> Sensor | None:
    try:
        sid = int(value.strip(), 10)
    except ValueError:
        return None
    for s in SENSORS:
        if sid in s.system_ids:
            return s
    return None


def _by_generation(value: str) -> Sensor | None:
    v = value.strip()
    for s in SENSORS:
        if v in s.generations:
            return s
    return None


_LOOKUPS = (("plugin_name", _by_plugin), ("system_ID", _by_system_id),
            ("sensor_generation", _by_generation), ("generation", _by_generation))


def sensor_from_header(header):
    """``(Sensor, key, value)`` of the first header line that names a known sensor
    (keys in the module docstring's order), or None. ``header``: a
    :class:`~events.formats.header.Header`."""
    for key, lookup in _LOOKUPS:
        found = header.find(key)
        if found is not None:
            sensor = lookup(found[0])
            if sensor is not None:
                return sensor, key, found[0]
    return None
