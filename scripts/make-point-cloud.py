#!/usr/bin/env python3
"""Writes data/models/clouds/frog_points.ply: the vertices of the course's rana.ply as a point
cloud (vertices only, no faces: what a scanner gives), coloured by height from green to
yellow, as binary little endian with uchar colours. Run from anywhere:
python3 scripts/make-point-cloud.py
"""
import struct
from pathlib import Path

MODELS = Path(__file__).resolve().parent.parent / "data" / "models"


def main():
    lines = (MODELS / "meshes" / "rana.ply").read_text().splitlines()
    end = lines.index("end_header")
    count = int(next(l.split()[2] for l in lines if l.startswith("element vertex")))
    points = [tuple(float(v) for v in line.split()[:3]) for line in lines[end + 1:end + 1 + count]]
    low = min(p[1] for p in points)
    high = max(p[1] for p in points)
    header = (
        "ply\nformat binary_little_endian 1.0\n"
        "comment the vertices of rana.ply (the course's frog) as a cloud, coloured by height\n"
        f"element vertex {len(points)}\nproperty float x\nproperty float y\nproperty float z\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n"
    )
    body = bytearray()
    for x, y, z in points:
        t = (y - low) / (high - low) if high > low else 0.0
        colour = (int(40 + 215 * t), int(150 + 80 * t), int(60 * (1 - t)))
        body += struct.pack("<fffBBB", x, y, z, *colour)
    out = MODELS / "clouds" / "frog_points.ply"
    out.write_bytes(header.encode("ascii") + bytes(body))
    print(out, len(points), "points")


if __name__ == "__main__":
    main()
