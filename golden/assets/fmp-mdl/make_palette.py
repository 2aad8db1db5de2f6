#!/usr/bin/env python3
"""Writes ramps.lmp, the project's own 256-colour palette for Quake I MDL skins.

A Quake MDL skin holds 8-bit indices into the game's palette (gfx/palette.lmp), which is not free,
so the goldens paint their skins with this one instead: 16 rows of 16 entries, index = 16 * row +
column. Row 0 is a grey ramp from black to white; rows 1 to 15 are ramps of one hue each (24
degrees apart, starting at red), dark at column 0 and bright at column 15. Neighbouring indices
thus differ a little in brightness and indices 16 apart differ in hue, so a picture painted with
it shows which index each texel holds. It does not imitate Quake's palette.

The file is 768 bytes, R G B per entry (the form `mmm --palette` and a scene's `md2.palette`
read). Run it from anywhere: `python3 golden/assets/fmp-mdl/make_palette.py`; the output is
checked in. Only integer arithmetic is used, so it is the same bytes everywhere.
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def hue_ramp(row, column):
    """Entry `column` of hue row `row` (1..15): hue (row - 1) * 24 degrees, saturation 2/3, and a
    value rising from 88/255 to 255/255 along the row (HSV to RGB, in integers)."""
    hue = (row - 1) * 24  # degrees
    value = 88 + (column * 167) // 15  # 88 .. 255
    low = value // 3  # value * (1 - saturation), saturation 2/3
    sector, within = divmod(hue, 60)
    rising = low + (value - low) * within // 60
    falling = value - (value - low) * within // 60
    return [
        (value, rising, low),
        (falling, value, low),
        (low, value, rising),
        (low, falling, value),
        (rising, low, value),
        (value, low, falling),
    ][sector]


def palette():
    entries = []
    for index in range(256):
        row, column = divmod(index, 16)
        entries.append((column * 17,) * 3 if row == 0 else hue_ramp(row, column))
    return entries


def main():
    data = bytes(channel for entry in palette() for channel in entry)
    assert len(data) == 768
    with open(os.path.join(HERE, "ramps.lmp"), "wb") as f:
        f.write(data)


if __name__ == "__main__":
    main()
