#!/usr/bin/env python3
"""Writes the textured `fxr raster` test data: floor.tris, a floor plane of 32 triangles
receding from w = 1 to w = 8 (vertex colours warm near, cool far), checker.png, an 8x8
checkerboard with one red texel at (0, 0), and checker64.png, 64x64 texels in 4x4 squares (for
the mipmaps). Run it here to regenerate both (the tests' golden
hashes then change deliberately)."""
import struct
import zlib


def write_png(path, width, height, pixel):
    rows = b"".join(b"\0" + bytes(c for x in range(width) for c in pixel(x, y)) for y in range(height))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows, 9))
                + chunk(b"IEND", b""))


def checker(x, y):
    if x == 0 and y == 0:
        return (255, 0, 0)
    return (230, 230, 230) if (x + y) % 2 == 0 else (40, 60, 160)


def floor_vertex(x, z):
    width, height, focal, eye_height = 240, 160, 120.0, 0.6
    sx = width / 2 + focal * x / z
    sy = height * 0.3 + focal * eye_height / z
    near = (8.0 - z) / 7.0  # 1 near, 0 far
    r, g, b = 255, 150 + 105 * near, 120 + 135 * (1 - near)
    u = (x + 1) / 2 * 4
    v = (8 - z) / 7 * 8
    return f"{sx:.4f} {sy:.4f} 0.5 {z:.4f} {r:.1f} {g:.1f} {b:.1f} {u:.5f} {v:.5f}"


def checker64(x, y):
    return (230, 230, 230) if (x // 4 + y // 4) % 2 == 0 else (40, 60, 160)


def main():
    write_png("checker.png", 8, 8, checker)
    write_png("checker64.png", 64, 64, checker64)
    lines = ["# floor plane, 4 x 4 quads: x y z w r g b u v per vertex (make_floor.py)"]
    n = 4
    for i in range(n):
        for j in range(n):
            x0, x1 = -1 + 2 * i / n, -1 + 2 * (i + 1) / n
            z0, z1 = 1 + 7 * j / n, 1 + 7 * (j + 1) / n
            a, b, c, d = floor_vertex(x0, z0), floor_vertex(x1, z0), floor_vertex(x1, z1), floor_vertex(x0, z1)
            lines.append(" ".join([a, b, c]))
            lines.append(" ".join([a, c, d]))
    with open("floor.tris", "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
