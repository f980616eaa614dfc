"""Finding the glove among the serial ports: by its USB serial number, or by USB vendor and product id.

The reference firmware (``firmware``) runs on a Teensy 4.0 in "Serial" USB mode, which enumerates as
VID 0x16C0 / PID 0x0483 (the ids PJRC assigns to every Teensy USB-serial device) with the product string
"Glove Rehab IMU glove". The USB serial number is the Teensy's own (derived from its chip id), and the
firmware sends the same string as the glove serial number in its hello, so a glove seen once is found again
under whatever port name it comes back as.
"""

from __future__ import annotations

from serial.tools import list_ports

REFERENCE_VID = 0x16C0
REFERENCE_PID = 0x0483
REFERENCE_PRODUCT = "Glove Rehab"


def comports() -> list:
    """The serial ports of this computer (``serial.tools.list_ports.comports``; tests replace this)."""
    return list(list_ports.comports())


def find_glove_ports(
    serial_number: str | None = None, vid: int = REFERENCE_VID, pid: int = REFERENCE_PID
) -> list[str]:
    """Device paths of the ports that may be the glove, the likeliest first.

    Parameters
    ----------
    serial_number : when given, only the port whose USB serial number matches (whatever its VID/PID: a
        glove rebuilt around another board keeps its identity).
    vid, pid : otherwise, ports with these USB ids; those whose product string names the glove first.
    """
    ports = comports()
    if serial_number:
        matches = [p for p in ports if p.serial_number == serial_number]
    else:
        matches = [p for p in ports if p.vid == vid and p.pid == pid]
    matches.sort(key=lambda p: (REFERENCE_PRODUCT not in (p.product or ""), p.device))
    return [p.device for p in matches]
