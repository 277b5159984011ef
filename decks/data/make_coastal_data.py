#!/usr/bin/env python3
"""Writes the bathymetry and outline files of the coastal example decks. Run it from this
folder; the output is committed, this script says how it was made. Deterministic: no clock,
a fixed-seed generator of its own.

  bay.asc              ESRI ASCII grid, depths positive down: a 4 km x 3 km bay open to the
                       west, two islands (the paper's Figure 9 in spirit); land cells above
                       5 m are NODATA, as in masked survey grids.
  river_outline.csv    a meandering river reach, 3 km long and 120 m wide: banks tagged `bank`,
                       the upstream end `inflow`, the downstream end `outflow` (Figure 10).
  river_soundings.xyz  scattered x y z soundings of the river bed (elevations, positive up).
  archipelago.asc      a 4 km x 3.2 km grid of elevations with five islands, two narrow channels
                       (60 m and 40 m wide: three and two cells), islets of 2 x 2 cells, and a NODATA
                       land mass along the north: the shoreline is derived from the grid.
  reservoir.asc        a 16.2 km x 12 km terrain grid of 90 m cells (as SRTM comes): hills cut by a
                       dendritic valley network (a main valley and three generations of side
                       valleys, floors rising upstream), closed by a rim; flooded below 160 m it
                       is a reservoir of many arms, with islands where spurs stand out of the
                       water and inlets that end in sharp tips.
"""
import math


def write_asc(name, nx, ny, x0, y0, cell, value, nodata=-9999.0):
    """value(x, y) at cell centres; None = NODATA. Row 0 of the file is the north row."""
    with open(name, "w") as f:
        f.write("ncols %d\nnrows %d\nxllcorner %.6f\nyllcorner %.6f\ncellsize %.6f\nNODATA_value %g\n"
                % (nx, ny, x0, y0, cell, nodata))
        for j in reversed(range(ny)):
            y = y0 + (j + 0.5) * cell
            row = []
            for i in range(nx):
                v = value(x0 + (i + 0.5) * cell, y)
                row.append("%g" % nodata if v is None else "%.3f" % v)
            f.write(" ".join(row) + "\n")


def bump(x, y, cx, cy, height, radius):
    return height * math.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (2.0 * radius ** 2))


def bay_depth(x, y):
    # Seabed elevation: -30 m in the open sea (west), rising to the shore in the east and
    # towards the north and south coasts; two islands.
    e = -30.0 + 34.0 * (x / 3600.0) ** 1.5
    e += 40.0 * max(0.0, (abs(y - 1500.0) - 1050.0) / 400.0)
    e += bump(x, y, 1700.0, 1650.0, 42.0, 220.0) + bump(x, y, 2500.0, 1050.0, 36.0, 150.0)
    if e > 5.0:
        return None            # masked land
    return -e                  # depth, positive down


def river():
    length, width, amplitude, wavelength = 3000.0, 120.0, 300.0, 1500.0
    n = 120
    centre, normal = [], []
    for k in range(n + 1):
        x = length * k / n
        y = amplitude * math.sin(2.0 * math.pi * x / wavelength)
        dy = amplitude * 2.0 * math.pi / wavelength * math.cos(2.0 * math.pi * x / wavelength)
        s = math.hypot(1.0, dy)
        centre.append((x, y))
        normal.append((-dy / s, 1.0 / s))
    right = [(c[0] - 0.5 * width * nv[0], c[1] - 0.5 * width * nv[1]) for c, nv in zip(centre, normal)]
    left = [(c[0] + 0.5 * width * nv[0], c[1] + 0.5 * width * nv[1]) for c, nv in zip(centre, normal)]
    with open("river_outline.csv", "w") as f:
        f.write("x,y,tag\n")
        # Counter-clockwise: down the right bank, across the outflow, up the left bank, across
        # the inflow. The tag names the segment that starts at its vertex.
        for k, p in enumerate(right):
            f.write("%.3f,%.3f,%s\n" % (p[0], p[1], "outflow" if k == n else "bank"))
        for k, p in enumerate(reversed(left)):
            f.write("%.3f,%.3f,%s\n" % (p[0], p[1], "inflow" if k == n else "bank"))
    # Soundings: a parabolic channel 7 m deep on the centre line, 2 m at the banks; the bed falls
    # 1 m over the reach. Points scattered over a band of +-80 m around the centre line.
    state = 12345
    def uniform():
        nonlocal state
        state = (1103515245 * state + 12345) % 2 ** 31
        return state / 2 ** 31
    with open("river_soundings.xyz", "w") as f:
        f.write("# x y z (elevation, m; positive up)\n")
        for _ in range(6000):
            t, d = uniform(), (uniform() - 0.5) * 160.0
            k = min(int(t * n), n - 1)
            c, nv = centre[k], normal[k]
            x, y = c[0] + d * nv[0], c[1] + d * nv[1]
            depth = 2.0 + 5.0 * max(0.0, 1.0 - (d / 60.0) ** 2) + x / length
            f.write("%.3f %.3f %.3f\n" % (x, y, -depth))


def archipelago(x, y):
    e = -18.0 + 6.0 * math.sin(x / 700.0) * math.cos(y / 900.0)
    if y > 2900.0 + 80.0 * math.sin(x / 300.0):
        return None            # masked mainland along the north
    islands = [(900.0, 1700.0, 30.0, 260.0), (1450.0, 1700.0, 30.0, 240.0), (2600.0, 900.0, 28.0, 300.0),
               (3200.0, 2000.0, 26.0, 200.0), (2000.0, 600.0, 24.0, 160.0)]
    for cx, cy, h, r in islands:
        e += bump(x, y, cx, cy, h, r)
    # Two narrow channels: cut through the joined pair of islands at x = 1180 (60 m wide) and
    # through the mainland shore at x = 2300 (40 m wide, reaching a lagoon).
    if abs(x - 1180.0) < 30.0 and 1450.0 < y < 1950.0:
        e = -4.0
    if abs(x - 2300.0) < 20.0 and 2700.0 < y < 3100.0:
        return -3.0
    if 2250.0 < x < 2650.0 and 3000.0 < y < 3120.0:
        return -5.0            # the lagoon behind the shore
    # Islets of 2 x 2 cells, specks the deck drops with min_island_area.
    for cx, cy in ((500.0, 500.0), (3600.0, 400.0)):
        if abs(x - cx) < 15.0 and abs(y - cy) < 15.0:
            e = 2.0
    return e


def lcg(seed):
    """The fixed-seed generator of these files: uniform numbers in [0, 1)."""
    state = seed
    def uniform():
        nonlocal state
        state = (1103515245 * state + 12345) % 2 ** 31
        return state / 2 ** 31
    return uniform


def valley_network():
    """Polylines of (x, y, floor elevation) in 300 m steps: the main valley from the dam upstream
    (east), side valleys leaving their parent every few steps, each rising upstream."""
    uniform = lcg(2024)
    lines = []
    def grow(x, y, heading, floor, length, generation):
        points = [(x, y, floor)]
        for _ in range(int(length / 300.0)):
            heading += (uniform() - 0.5) * 0.45
            x += 300.0 * math.cos(heading)
            y += 300.0 * math.sin(heading)
            floor += 300.0 * (0.004 + 0.003 * uniform())
            points.append((x, y, floor))
        lines.append(points)
        if generation < 3:
            for k in range(2, len(points) - 2, 4 if generation == 0 else 5):
                if uniform() < 0.75:
                    side = 1.0 if uniform() < 0.5 else -1.0
                    grow(points[k][0], points[k][1], heading + side * (0.7 + 0.6 * uniform()), points[k][2] + 2.0,
                         length * (0.35 + 0.2 * uniform()), generation + 1)
    grow(1800.0, 6200.0, 0.05, 100.0, 13200.0, 0)
    return lines


VALLEYS = valley_network()
RESERVOIR_NX, RESERVOIR_NY, RESERVOIR_CELL = 180, 133, 90.0


def reservoir(x, y):
    e = 190.0 + 0.004 * x
    e += (18.0 * math.sin(x / 1700.0 + 1.3) * math.cos(y / 1300.0 - 0.4)
          + 9.0 * math.sin(x / 610.0 - 0.7) * math.sin(y / 830.0 + 2.1) + 4.0 * math.cos(x / 270.0 + y / 350.0))
    # A rim along the grid's edges: the lake is closed by land all round.
    edge = min(x, y, RESERVOIR_NX * RESERVOIR_CELL - x, RESERVOIR_NY * RESERVOIR_CELL - y)
    rim = 80.0 * max(0.0, 1.0 - edge / 1200.0)
    for points in VALLEYS:
        for (ax, ay, af), (bx, by, bf) in zip(points, points[1:]):
            dx, dy = bx - ax, by - ay
            t = max(0.0, min(1.0, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)))
            d = math.hypot(x - ax - t * dx, y - ay - t * dy)
            if d > 1500.0:
                continue
            # A V-shaped valley with a rounded floor, side slopes of about 0.12.
            e = min(e, af + t * (bf - af) + 0.12 * math.sqrt(d * d + 150.0 ** 2) - 18.0)
    return round(e + rim, 1)


if __name__ == "__main__":
    write_asc("bay.asc", 160, 120, 0.0, 0.0, 25.0, bay_depth)
    river()
    write_asc("archipelago.asc", 200, 160, 0.0, 0.0, 20.0, archipelago)
    write_asc("reservoir.asc", RESERVOIR_NX, RESERVOIR_NY, 0.0, 0.0, RESERVOIR_CELL, reservoir)
