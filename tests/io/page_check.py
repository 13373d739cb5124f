#!/usr/bin/env python3
"""Checks on the animated pages' screenshots, for test_animation.sh.

  page_check.py project CSV T CAMERA LOOK FOV W H   -> "px py" where the run's reflector CM at
                                                      time T projects in a W x H picture
  page_check.py farthest CSV CAMERA LOOK FOV W H  -> "k t px py": the row whose projection is
                                                      farthest from the first row's
  page_check.py pixel PNG X Y                       -> "r g b" of the pixel (x right, y down)
  page_check.py near PNG X Y R                      -> the most magenta pixel's distance from
                                                      (X, Y) within R pixels, or -1
  page_check.py extent PNG KIND                     -> "x0 y0 x1 y1 n": the box of the pixels of
                                                      KIND (lit: not black, blue: the movie's
                                                      surface, gold: the movie's beam) and their
                                                      count, or "-1 -1 -1 -1 0"
  page_check.py differ PNG1 PNG2                    -> how many pixels differ by more than 24 in
                                                      a channel

The projection is a pinhole camera at CAMERA looking at LOOK with +Z up and a vertical field
of view FOV (deg), computed here from the run's own rows, independent of the page."""
import math
import struct
import sys
import zlib


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour in (2, 6) and interlace == 0, "unsupported PNG"
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(height):
        ftype, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if ftype == 1:
                line[x] = (line[x] + a) & 255
            elif ftype == 2:
                line[x] = (line[x] + b) & 255
            elif ftype == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif ftype == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, bpp, rows


def pixel(img, x, y):
    width, height, bpp, rows = img
    return tuple(rows[y][x * bpp:x * bpp + 3])


def magenta(rgb):
    r, g, b = rgb
    return r > 200 and b > 200 and g < 80


KINDS = {
    "lit": lambda r, g, b: max(r, g, b) > 40,
    "blue": lambda r, g, b: b > r + 50 and b > g + 20,
    "gold": lambda r, g, b: r > 150 and g > 110 and b < 90 and r > b + 90,
}


def extent(img, kind):
    width, height, bpp, rows = img
    test, box, n = KINDS[kind], [width, height, -1, -1], 0
    for y in range(height):
        line = rows[y]
        for x in range(width):
            if test(line[x * bpp], line[x * bpp + 1], line[x * bpp + 2]):
                n += 1
                box = [min(box[0], x), min(box[1], y), max(box[2], x), max(box[3], y)]
    return box + [n] if n else [-1, -1, -1, -1, 0]


def row_at(csv, t):
    with open(csv) as f:
        head = f.readline().strip().split(",")
        ix, iy, iz, it = (head.index(n) for n in ("refl_x_m", "refl_y_m", "refl_z_m", "time_s"))
        best = None
        for line in f:
            v = [float(s) for s in line.split(",")]
            if best is None or abs(v[it] - t) < abs(best[0] - t):
                best = (v[it], v[ix], v[iy], v[iz])
    return best[1:]


def rows(csv):
    with open(csv) as f:
        head = f.readline().strip().split(",")
        ix, iy, iz, it = (head.index(n) for n in ("refl_x_m", "refl_y_m", "refl_z_m", "time_s"))
        for line in f:
            v = [float(s) for s in line.split(",")]
            yield v[it], (v[ix], v[iy], v[iz])


def project(p, cam, look, fov, w, h):
    sub = lambda a, b: [a[i] - b[i] for i in range(3)]
    dot = lambda a, b: sum(a[i] * b[i] for i in range(3))
    cross = lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    unit = lambda a: [c / math.sqrt(dot(a, a)) for c in a]
    fwd = unit(sub(look, cam))
    right = unit(cross(fwd, [0, 0, 1]))
    up = cross(right, fwd)
    d = sub(p, cam)
    x, y, z = dot(d, right), dot(d, up), dot(d, fwd)
    f = 1 / math.tan(math.radians(fov) / 2)
    ndc_x, ndc_y = f * x / z / (w / h), f * y / z
    return (ndc_x + 1) / 2 * w, (1 - ndc_y) / 2 * h


def main(argv):
    nums = lambda s: [float(c) for c in s.split(",")]
    if argv[1] == "project":
        p = row_at(argv[2], float(argv[3]))
        px, py = project(p, nums(argv[4]), nums(argv[5]), float(argv[6]), int(argv[7]), int(argv[8]))
        print("%d %d" % (round(px - 0.5), round(py - 0.5)))
    elif argv[1] == "farthest":
        cam = (nums(argv[3]), nums(argv[4]), float(argv[5]), int(argv[6]), int(argv[7]))
        best, first = None, None
        for k, (t, p) in enumerate(rows(argv[2])):
            px, py = project(p, *cam)
            if first is None:
                first = (px, py)
            d = math.hypot(px - first[0], py - first[1])
            if best is None or d > best[0]:
                best = (d, k, t, px, py)
        print("%d %.10g %d %d" % (best[1], best[2], round(best[3] - 0.5), round(best[4] - 0.5)))
    elif argv[1] == "pixel":
        print("%d %d %d" % pixel(read_png(argv[2]), int(argv[3]), int(argv[4])))
    elif argv[1] == "near":
        img = read_png(argv[2])
        x0, y0, r = int(argv[3]), int(argv[4]), int(argv[5])
        best = -1
        for y in range(max(0, y0 - r), min(img[1], y0 + r + 1)):
            for x in range(max(0, x0 - r), min(img[0], x0 + r + 1)):
                d = math.hypot(x - x0, y - y0)
                if d <= r and magenta(pixel(img, x, y)) and (best < 0 or d < best):
                    best = d
        print("%.1f" % best)
    elif argv[1] == "extent":
        print("%d %d %d %d %d" % tuple(extent(read_png(argv[2]), argv[3])))
    elif argv[1] == "differ":
        a, b = read_png(argv[2]), read_png(argv[3])
        assert a[:2] == b[:2], "pictures of different sizes"
        n = 0
        for y in range(a[1]):
            for x in range(a[0]):
                if max(abs(p - q) for p, q in zip(pixel(a, x, y), pixel(b, x, y))) > 24:
                    n += 1
        print(n)


if __name__ == "__main__":
    main(sys.argv)
