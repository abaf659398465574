#!/usr/bin/env python3
"""Writes the seed corpus (corpus/<target>/seed_*). Run from anywhere; rerun after changing
an input layout. Findings saved by run_fuzzers.sh go next to the seeds as crash_* files
once fixed, so every build replays them."""
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def write(target, name, data):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, "seed_" + name), "wb") as f:
        f.write(data)


# triangle_list: byte 0 = subpixel bits selector (b % 5 + 4), then text
write("triangle_list", "basic", b"\x04" + b"# one triangle\n0 0 0.5 255 0 0  10 0 0.5 0 255 0  0 10 0.5 0 0 255\n")
write("triangle_list", "decimals", b"\x00" + b"1.5 2.25 0 0 0 0 1e1 -3.125 1 255 255 255 .5 7. 0.25 1 2 3\r\n\n# c\n")
write("triangle_list", "bad_count", b"\x02" + b"1 2 3\n")
write("triangle_list", "guard", b"\x03" + b"-2048 2047.99 0 0 0 0 2047 -2048 1 0 0 0 0 0 0 0 0 0\n")
write("triangle_list", "bad_bits", b"\xff" + b"0 0 0 0 0 0 1 0 0 0 0 0 0 1 0 0 0 0\n")

# scene_file: byte 0 = band height selector, then JSON
for name in ("house.json", "spotlight.json", "torus-2304.json"):
    with open(os.path.join(ROOT, "tools", "scene", "examples", name), "rb") as f:
        write("scene_file", name.replace(".json", ""), b"\x07" + f.read())
write("scene_file", "small", b"\x02" + b'{"width": 32, "height": 24, "shading": "phong", "perspective_correct": true,'
      b' "objects": [{"mesh": {"type": "icosphere", "subdivisions": 1}, "translation": [0, 0, -1]},'
      b' {"mesh": {"type": "torus", "segments": [8, 6]}, "spin": {"axis": [0, 1, 0], "degrees_per_frame": 3}}]}')
write("scene_file", "budget", b"\x00" + b'{"objects": [{"mesh": {"type": "plane", "segments": [200, 200]}}]}')
write("scene_file", "mesh_file", b"\x00" + b'{"objects": [{"mesh": "missing.obj", "crease_angle": 30}]}')

# mesh_import: byte 0 = format (0 obj, 1 stl, 2 ply), byte 1 = crease angle, then the file
with open(os.path.join(ROOT, "tools", "scene", "examples", "meshes", "house.obj"), "rb") as f:
    write("mesh_import", "house_obj", b"\x00\x1e" + f.read())
write("mesh_import", "tetra_obj", b"\x00\x00v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
write("mesh_import", "quad_obj", b"\x00\xb4v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nl 1 3\np 2\n")
write("mesh_import", "ascii_stl", b"\x01\x3csolid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
      b"vertex 0 1 0\nendloop\nendfacet\nendsolid t\n")
tri = struct.pack("<12f", 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0) + b"\x00\x00"
write("mesh_import", "binary_stl", b"\x01\x00" + b"\x00" * 80 + struct.pack("<I", 2) + tri + tri)
write("mesh_import", "ascii_ply", b"\x02\x2dply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
      b"property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
      b"end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
write("mesh_import", "binary_ply", b"\x02\x00ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
      b"property float x\nproperty float y\nproperty float z\nelement face 1\n"
      b"property list uchar int vertex_indices\nend_header\n"
      + struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + b"\x03" + struct.pack("<3i", 0, 1, 2))
write("mesh_import", "tristrips_ply", b"\x02\x00ply\nformat binary_big_endian 1.0\nelement vertex 5\n"
      b"property float x\nproperty float y\nproperty float z\nproperty uchar confidence\n"
      b"element tristrips 1\nproperty list int int vertex_indices\nend_header\n"
      + b"".join(struct.pack(">3fB", x, y, 0, 7) for x, y in ((0, 0), (1, 0), (0, 1), (1, 1), (0, 2)))
      + struct.pack(">8i", 7, 0, 1, 2, 3, -1, 2, 4))
write("mesh_import", "ascii_strips_ply", b"\x02\x3cply\nformat ascii 1.0\ncomment c\nelement vertex 4\n"
      b"property double x\nproperty double y\nproperty double z\nelement tristrips 1\n"
      b"property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n5 0 1 2 2 3\n")

# mipi_dbi_firmware: 0xFF = header added by the target
MAGIC = b"MIPI DBI" + b"\x00" * 7 + b"\x01"
write("mipi_dbi_firmware", "st7789", MAGIC + b"\x01\x00\x00\x01\x96\x11\x00\x00\x01\x78\x3a\x01\x55\x36\x01\x00\x29\x00")
write("mipi_dbi_firmware", "headerless", b"\xff\x11\x00\x00\x01\x05\x2a\x04\x00\x00\x00\xef")
write("mipi_dbi_firmware", "truncated", MAGIC + b"\x2a\x04\x00")
write("mipi_dbi_firmware", "bad_version", b"MIPI DBI" + b"\x00" * 7 + b"\x02\x11\x00")


# panel_emulator: module byte, then ops (0 cmd, 1 data, 2 pin, 3 time)
def cmd(c, *params):
    out = bytes([0, 1, c])
    if params:
        out += bytes([1, len(params)]) + bytes(params)
    return out


def wait_ms(ms):  # op 3: (op >> 2) << shift ns
    return bytes([3 | (63 << 2), 21]) * max(1, ms // 132)  # 63 << 21 ns ~ 132 ms


def dcs_frame(w, h, pixel_bytes):
    s = bytes([2 | 4, 0]) + wait_ms(1) + bytes([2 | 4 | 8, 0]) + wait_ms(130)  # reset pulse
    s += cmd(0x11) + wait_ms(130) + cmd(0x3A, 0x55) + cmd(0x36, 0x00) + cmd(0x29)
    s += cmd(0x2A, 0, 0, 0, w - 1) + cmd(0x2B, 0, 0, 0, h - 1) + cmd(0x2C)
    s += bytes([1, len(pixel_bytes)]) + pixel_bytes
    return s


for module in range(13):
    write("panel_emulator", "module%02d" % module, bytes([module]) + dcs_frame(4, 4, bytes(range(32))))
write("panel_emulator", "backlight", bytes([0x80]) + bytes([2 | 8]) + dcs_frame(2, 2, b"\xf8\x00" * 4))
write("panel_emulator", "garbage", bytes([5]) + bytes(range(256)))

# gud_protocol: flags, descriptor (bit 0: built from 9 bytes), replies with 12-bit lengths
def reply(b):
    return struct.pack("<H", len(b)) + b


mode = struct.pack("<I8HI", 6000, 64, 70, 72, 80, 48, 50, 52, 60, 1 << 10)
desc = struct.pack("<IBIBIIIII", 0x1D50614D, 1, 0, 1, 0, 1, 320, 1, 240)
props = struct.pack("<HQ", 1, 2)
write("gud_protocol", "parsed", b"\x00" + desc + reply(b"\x40\x80\x99") + reply(props) +
      reply(b"\x00\x01\x00\x00\x00") + reply(mode * 2) + b"\x00")
write("gud_protocol", "built", b"\x01" + b"\x01" + struct.pack("<I", 1 << 20) + struct.pack("<HHBB", 320, 240, 0, 0)
      + reply(b"\x50") + reply(b"") + reply(b"\x07\x00\x00\x00\x00") + reply(mode) + b"\x01")
write("gud_protocol", "short", b"\x02" + desc[:28] + reply(b"\x01" * 40) + reply(props[:7]) + reply(b"") + reply(mode[:20]))


# raster_core: case, subpixel flag, w, h, band, then the case's bytes
def i32(v):
    return struct.pack("<i", v)


def near(v):  # coordinate(): selector byte != 0 mod 4, then a u32 offset
    return b"\x01" + struct.pack("<I", v)


def vertex(x, y, z, r, g, b):
    return near(x) + near(y) + i32(z) + struct.pack("<3H", r, g, b)


tris = vertex(8 << 8, 8 << 8, 1 << 29, 65280, 0, 0) + vertex(40 << 8, 12 << 8, 1 << 28, 0, 65280, 0) + \
    vertex(20 << 8, 30 << 8, 1 << 27, 0, 0, 65280)
far = b"\x00" + i32(-(1 << 31)) + b"\x00" + i32((1 << 31) - 1) + i32(0) + b"\x00" * 6
write("raster_core", "screen", bytes([0, 1, 40, 30, 7, 0x03, 0]) + tris + tris[:20] + far * 2)
write("raster_core", "screen_gray4", bytes([0, 0, 33, 21, 4, 0x47, 1]) + tris * 2)
clip = b""
for x, y, z, w in ((0, 0, 0, 1 << 16), (3 << 16, 0, 0, 1 << 16), (0, 3 << 16, -(2 << 16), 1 << 16),
                   (-(1 << 31), 5, 7, -1), ((1 << 31) - 1, 1 << 20, 1 << 30, 1)):
    clip += b"\x01" + i32(x) + i32(y) + i32(z) + i32(w) + struct.pack("<3H", 65280, 32768, 0)
write("raster_core", "clipped", bytes([1, 1, 47, 39, 5, 0x04]) + clip + bytes([0, 1, 2, 0, 2, 3, 4, 1, 0, 2, 4, 3]))
write("raster_core", "fan", bytes([2, 1, 40, 30, 3]) + struct.pack("<6I", 100, 200, 300, 400, 5000, 6000) +
      bytes([6]) + struct.pack("<6I", 1000, 20000, 3, 77777, 123456, 999))
write("raster_core", "fan_s4", bytes([2, 0, 17, 9, 1]) + struct.pack("<6I", 0, 0, 0, 0, 0, 0) + bytes([0]))
write("raster_core", "grid", bytes([3, 1, 48, 40, 8]) + struct.pack("<4I", 30, 40, 50, 60) + bytes([5, 4]) +
      struct.pack("<40I", *range(1, 41)) + bytes(range(20)))


# raster_core case 5 (first byte 0xE8..0xEF): state, gray4 flag, clear colour, then per
# triangle a mode byte (bit 2: an alpha-test byte follows) and three vertices each with an alpha
def blended(mode, alphas, test=None):
    t = bytes([mode]) + (bytes([test]) if test is not None else b"")
    corners = ((8 << 8, 8 << 8, 1 << 29, 65280, 0, 0), (40 << 8, 12 << 8, 1 << 28, 0, 65280, 0),
               (20 << 8, 30 << 8, 1 << 27, 0, 0, 65280))
    for c, a in zip(corners, alphas):
        t += vertex(*c) + bytes([a])
    return t


layers = blended(0, (255, 255, 255)) + blended(1, (128, 30, 250)) + blended(2, (200, 200, 10)) + \
    blended(3, (9, 9, 9)) + blended(5, (0, 128, 255), 100)
write("raster_core", "blended", bytes([0xE8, 1, 40, 30, 7, 0x03, 0, 20, 90, 200]) + layers)
write("raster_core", "blended_gray4_s4", bytes([0xE9, 0, 33, 21, 3, 0x43, 1, 255, 255, 255]) + layers)

# run_config: the config file's bytes
write("run_config", "pi_st7789", "# pi-st7789.conf\ndisplay = st7789\nspi = /dev/spidev0.0\nspi-mode = 0\n"
      "speed = 62500000\ndc = gpiochip0:24\nreset = gpiochip0:25\nbacklight = gpiochip0:18\n"
      "backlight-active-low = false\nrotate = 90\n")
write("run_config", "usb", "display = gud\nusb = 1d50:614d\r\n\n  # indented comment\n")
write("run_config", "errors", "display = st7789\ndisplay = ili9341\nspeed = fast\nfrob = 1\nno equals\n")

# mipi_dbi_loader: byte 0 even = the rest as a .bin file, odd = as mipi-dbi-cmd text
write("mipi_dbi_loader", "bin_st7789", b"\x00" + MAGIC + b"\x01\x00\x00\x01\x96\x11\x00\x00\x01\x78\x3a\x01\x55"
      b"\x36\x01\x00\x29\x00")
write("mipi_dbi_loader", "bin_truncated", b"\x02" + MAGIC + b"\x2a\x04\x00")
write("mipi_dbi_loader", "text", b"\x01# st7789\ncommand 0x11\ndelay 120\ncommand 0x3a 0x55\n"
      b"command 0x36 0x60\ncommand 0x2a 0 0 0 239\ncommand 0x29\n")
write("mipi_dbi_loader", "text_bad", b"\x03command 0x100\ndelay 300\nfrob\n")

# image_file: byte 0 even = the rest as a PNG, odd = as a PGM/PPM. Real frames are bigger than
# 8 KiB, so the seeds are too (this target runs with a 1 MiB -max_len).
def png(width, height, color_type, depth, rows, palette=None):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    raw = b"".join(b"\x00" + r for r in rows)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, depth, color_type, 0, 0, 0))
    if palette:
        out += chunk(b"PLTE", palette)
    return out + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


gradient = [bytes(c for x in range(96) for c in (x * 255 // 95, y * 255 // 63, (x * y) & 255)) for y in range(64)]
write("image_file", "png_rgb8", b"\x00" + png(96, 64, 2, 8, gradient))
write("image_file", "png_grey16", b"\x02" + png(20, 12, 0, 16, [struct.pack(">20H", *((x * 3000 + y) for x in range(20)))
                                                                   for y in range(12)]))
write("image_file", "png_palette", b"\x04" + png(16, 16, 3, 4, [bytes(((2 * x) << 4 | (2 * x + 1)) & 255 for x in range(8))
                                                                for _ in range(16)],
                                                 palette=bytes(range(48))))
write("image_file", "ppm_frame", b"\x01" + b"P6\n64 48\n255\n" + bytes((x * y) & 255 for y in range(48) for x in range(64 * 3)))
write("image_file", "pgm16", b"\x03" + b"P5 16 16 65535\n" + struct.pack(">256H", *(i * 257 for i in range(256))))
write("image_file", "ppm_claims_more", b"\x05" + b"P6\n8192 8192\n65535\n" + bytes(20))

# gltf_import: byte 0 = format (even gltf, odd glb), then the file
GLTF_TRI = ('{"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],'
            ' "meshes": [{"primitives": [{"attributes": {"POSITION": 0}%s}]}], "buffers": [%s],'
            ' "bufferViews": [{"buffer": 0, "byteLength": %d}%s],'
            ' "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",'
            ' "min": [0, 0, 0], "max": [1, 1, 0]}%s]}')
_tri = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
_uri = '{"byteLength": 36, "uri": "data:application/octet-stream;base64,%s"}' % __import__("base64").b64encode(_tri).decode()
write("gltf_import", "triangle", b"\x00" + (GLTF_TRI % ("", _uri, 36, "", "")).encode())
_idx = struct.pack("<3H", 0, 1, 2) + b"\0\0"
_both = _tri + _idx
_uri2 = '{"byteLength": 44, "uri": "data:application/octet-stream;base64,%s"}' % __import__("base64").b64encode(_both).decode()
write("gltf_import", "indexed", b"\x02" + (GLTF_TRI % (', "indices": 1', _uri2, 36,
      ', {"buffer": 0, "byteOffset": 36, "byteLength": 6}',
      ', {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}')).encode())
_json = (GLTF_TRI % ("", '{"byteLength": 36}', 36, "", "")).encode()
_json += b" " * (-len(_json) % 4)
_glb = b"glTF" + struct.pack("<II", 2, 28 + len(_json) + 36) + struct.pack("<I", len(_json)) + b"JSON" + _json
_glb += struct.pack("<I", 36) + b"BIN\0" + _tri
write("gltf_import", "triangle_glb", b"\x01" + _glb)
write("gltf_import", "draco", b"\x00" + (GLTF_TRI % ("", _uri, 36, "", "")).replace(
      '"asset"', '"extensionsRequired": ["KHR_draco_mesh_compression"], "asset"').encode())
write("gltf_import", "huge_count", b"\x00" + (GLTF_TRI % ("", _uri, 36, "", "")).replace(
      '"count": 3', '"count": 4000000000').encode())
write("gltf_import", "strip", b"\x00" + (GLTF_TRI % (', "mode": 5', _uri, 36, "", "")).encode())

# scene_file: colour models and a mesh's static placement
write("scene_file", "colours_placement", b"\x03" + b'{"width": 32, "height": 24, "clear_colour": {"hsv": [210, 0.5, 0.8]},'
      b' "ambient_intensity": {"cmy": [0.75, 0.5, 0]},'
      b' "lights": [{"type": "point", "position": [0, 2, 2], "intensity": {"cmyk": [0.5, 0, 1, 0.5]}}],'
      b' "objects": [{"mesh": {"type": "cube", "size": 3}, "pivot": "centre", "fit": 1,'
      b' "rotation": [{"axis": "x", "degrees": -90}, {"axis": "y", "degrees": 30}],'
      b' "material": {"diffuse": {"hsv": [30, 1, 1]}, "specular": {"rgb": [1, 1, 1]}}}]}')
