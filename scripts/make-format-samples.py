#!/usr/bin/env python3
"""Writes the OBJ/STL/OFF/glTF samples in data/models/formats from the course's PLY meshes.

The same mesh in every format, so the tests can compare counts, bounds and pictures with the
PLY original. Run from anywhere: python3 scripts/make-format-samples.py
"""
import base64
import json
import struct
import zlib
from pathlib import Path

MODELS = Path(__file__).resolve().parent.parent / "data" / "models"
OUT = MODELS / "formats"


def read_ascii_ply(path):
    """Vertices (x y z) and triangles of an ascii PLY whose faces are all triangles."""
    lines = path.read_text().splitlines()
    end = lines.index("end_header")
    vertices = int(next(l.split()[2] for l in lines if l.startswith("element vertex")))
    faces = int(next(l.split()[2] for l in lines if l.startswith("element face")))
    body = lines[end + 1:]
    points = [tuple(float(v) for v in line.split()[:3]) for line in body[:vertices]]
    triangles = []
    for line in body[vertices:vertices + faces]:
        words = [int(w) for w in line.split()]
        assert words[0] == 3, "the samples are made from triangle meshes"
        triangles.append(tuple(words[1:4]))
    return points, triangles


def g(value):
    """A float32 value as the shortest text that reads back the same."""
    f = struct.unpack("<f", struct.pack("<f", value))[0]
    return repr(f)


def write_obj(path, points, triangles):
    with path.open("w") as out:
        out.write("# %s as OBJ (scripts/make-format-samples.py)\no %s\n" % (path.stem, path.stem))
        for p in points:
            out.write("v %s %s %s\n" % tuple(g(c) for c in p))
        for t in triangles:
            out.write("f %d %d %d\n" % tuple(i + 1 for i in t))


def write_binary_stl(path, points, triangles):
    data = bytearray(b"binary STL of %s (scripts/make-format-samples.py)" % path.stem.encode())
    data += b"\0" * (80 - len(data))
    data += struct.pack("<I", len(triangles))
    for t in triangles:
        data += struct.pack("<3f", 0.0, 0.0, 0.0)
        for i in t:
            data += struct.pack("<3f", *points[i])
        data += b"\0\0"
    path.write_bytes(bytes(data))


def write_ascii_stl(path, points, triangles):
    with path.open("w") as out:
        out.write("solid %s\n" % path.stem)
        for t in triangles:
            out.write("  facet normal 0 0 0\n    outer loop\n")
            for i in t:
                out.write("      vertex %s %s %s\n" % tuple(g(c) for c in points[i]))
            out.write("    endloop\n  endfacet\n")
        out.write("endsolid %s\n" % path.stem)


def write_off(path, points, triangles, colors=None):
    with path.open("w") as out:
        out.write("COFF\n" if colors else "OFF\n")
        out.write("# %s (scripts/make-format-samples.py)\n" % path.stem)
        out.write("%d %d 0\n" % (len(points), len(triangles)))
        for k, p in enumerate(points):
            extra = " %d %d %d 255" % colors[k] if colors else ""
            out.write("%s %s %s%s\n" % (*(g(c) for c in p), extra))
        for t in triangles:
            out.write("3 %d %d %d\n" % t)


def gltf_document(points, triangles, uri):
    positions = b"".join(struct.pack("<3f", *p) for p in points)
    indices = b"".join(struct.pack("<3I", *t) for t in triangles)
    blob = positions + indices
    lows = [min(p[c] for p in points) for c in range(3)]
    highs = [max(p[c] for p in points) for c in range(3)]
    lows = [struct.unpack("<f", struct.pack("<f", v))[0] for v in lows]
    highs = [struct.unpack("<f", struct.pack("<f", v))[0] for v in highs]
    document = {
        "asset": {"version": "2.0", "generator": "igstudio scripts/make-format-samples.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": len(blob)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(positions), "target": 34962},
            {"buffer": 0, "byteOffset": len(positions), "byteLength": len(indices),
             "target": 34963},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(points), "type": "VEC3",
             "min": lows, "max": highs},
            {"bufferView": 1, "componentType": 5125, "count": 3 * len(triangles),
             "type": "SCALAR"},
        ],
    }
    if uri:
        document["buffers"][0]["uri"] = ("data:application/octet-stream;base64," +
                                         base64.b64encode(blob).decode())
    return document, blob


def write_gltf(path, points, triangles):
    document, _ = gltf_document(points, triangles, True)
    path.write_text(json.dumps(document, indent=1) + "\n")


def write_glb(path, points, triangles):
    document, blob = gltf_document(points, triangles, False)
    text = json.dumps(document, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    blob += b"\0" * (-len(blob) % 4)
    body = (struct.pack("<I4s", len(text), b"JSON") + text +
            struct.pack("<I4s", len(blob), b"BIN\0") + blob)
    path.write_bytes(struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body)


# A unit cube with one texture square per face: OBJ with the course's chess.jpg as map_Kd.
CUBE_CORNERS = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
CUBE_QUADS = [(0, 4, 6, 2), (1, 3, 7, 5), (0, 1, 5, 4), (2, 6, 7, 3), (0, 2, 3, 1), (4, 5, 7, 6)]


def write_cube_obj(path, material_lines, use_lines):
    with path.open("w") as out:
        out.write("# a cube, one quad per face (scripts/make-format-samples.py)\n")
        out.write("mtllib %s.mtl\n" % path.stem)
        for p in CUBE_CORNERS:
            out.write("v %d %d %d\n" % p)
        out.write("vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n")
        for k, quad in enumerate(CUBE_QUADS):
            a, b, c = (CUBE_CORNERS[i] for i in quad[:3])
            u = [b[j] - a[j] for j in range(3)]
            v = [c[j] - a[j] for j in range(3)]
            normal = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
            if sum(normal[j] * a[j] for j in range(3)) < 0:  # counter-clockwise from outside
                quad = tuple(reversed(quad))
            out.write(use_lines[k])
            # Negative (relative) texture indices, as some exporters write them.
            out.write("f %d/-4 %d/-3 %d/-2 %d/-1\n" % tuple(i + 1 for i in quad))
    (path.with_suffix(".mtl")).write_text(material_lines)


def write_png(path, width, height, pixel):
    """An RGB PNG; pixel(x, y) gives (r, g, b), rows from the top."""
    rows = b"".join(b"\0" + bytes(c for x in range(width) for c in pixel(x, y))
                    for y in range(height))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    path.write_bytes(b"\x89PNG\r\n\x1a\n" +
                     chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
                     chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


def write_textured_quad_gltf(path, image):
    """A unit quad in the XY plane facing +Z, its base colour texture the image beside it."""
    positions = struct.pack("<12f", -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0)
    uvs = struct.pack("<8f", 0, 1, 1, 1, 1, 0, 0, 0)  # glTF's v runs down the image
    indices = struct.pack("<6H", 0, 1, 2, 0, 2, 3)
    blob = positions + uvs + indices
    document = {
        "asset": {"version": "2.0", "generator": "igstudio scripts/make-format-samples.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1},
                                    "indices": 2, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        "textures": [{"source": 0}],
        "images": [{"uri": image}],
        "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," +
                     base64.b64encode(blob).decode()}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 48},
            {"buffer": 0, "byteOffset": 48, "byteLength": 32},
            {"buffer": 0, "byteOffset": 80, "byteLength": 12},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [-1, -1, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"},
        ],
    }
    path.write_text(json.dumps(document, indent=1) + "\n")


def main():
    OUT.mkdir(exist_ok=True)
    ant = read_ascii_ply(MODELS / "meshes" / "ant.ply")
    write_obj(OUT / "ant.obj", *ant)
    write_binary_stl(OUT / "ant.stl", *ant)
    write_off(OUT / "ant.off", *ant)
    write_gltf(OUT / "ant.gltf", *ant)
    write_glb(OUT / "ant.glb", *ant)
    ico = read_ascii_ply(MODELS / "meshes" / "icosahedron_ascii.ply")
    write_ascii_stl(OUT / "icosahedron_ascii.stl", *ico)
    colors = [((k * 40) % 256, (k * 90) % 256, (k * 150) % 256) for k in range(len(ico[0]))]
    write_off(OUT / "icosahedron_colors.off", *ico, colors=colors)
    write_cube_obj(OUT / "chess_cube.obj",
                   "newmtl chess\nKd 1 1 1\nmap_Kd ../textures/chess.jpg\n",
                   ["usemtl chess\n"] + [""] * 5)
    write_cube_obj(OUT / "kd_cube.obj",
                   "newmtl red\nKd 0.8 0.1 0.1\n\nnewmtl blue\nKd 0.1 0.2 0.9\n",
                   ["usemtl red\n", "", "", "usemtl blue\n", "", ""])
    # Red in the top-left quarter, so a flipped texture shows.
    write_png(OUT / "quarters.png", 8, 8,
              lambda x, y: (220, 30, 30) if x < 4 and y < 4 else
              (30, 30, 220) if x >= 4 and y >= 4 else (240, 240, 240))
    write_textured_quad_gltf(OUT / "quarters_quad.gltf", "quarters.png")


if __name__ == "__main__":
    main()
