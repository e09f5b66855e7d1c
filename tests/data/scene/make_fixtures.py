"""Writes the scene test fixtures: one small room in three mesh formats.

Room: floor 4 x 3 m (z in [-0.1, 0]), walls 0.2 m thick outside [0,4]x[0,3], 2.5 m high,
ceiling slab, and a 0.5 x 0.5 m pillar at [1.75,2.25]x[1.25,1.75]. tests/scene/*_test.cpp
computes the expected floor grid from these numbers in closed form.
  room.obj/.mtl  materials named wall_paint / floor_tile / ceiling_tile / pillar_wood (mapped by a map file)
  room.ply       no materials (assigned by rule)
  room.gltf      y-up, one material-less mesh, embedded buffer
Run: python3 make_fixtures.py (deterministic output).
"""
import base64
import json
import struct

BOXES = [  # (lo, hi, material)
    ((-0.2, -0.2, -0.1), (4.2, 3.2, 0.0), "floor_tile"),
    ((-0.2, -0.2, 2.5), (4.2, 3.2, 2.6), "ceiling_tile"),
    ((-0.2, -0.2, 0.0), (0.0, 3.2, 2.5), "wall_paint"),
    ((4.0, -0.2, 0.0), (4.2, 3.2, 2.5), "wall_paint"),
    ((0.0, -0.2, 0.0), (4.0, 0.0, 2.5), "wall_paint"),
    ((0.0, 3.0, 0.0), (4.0, 3.2, 2.5), "wall_paint"),
    ((1.75, 1.25, 0.0), (2.25, 1.75, 2.5), "pillar_wood"),
]
QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]


def box(lo, hi):
    verts = [((hi[0] if i & 1 else lo[0]), (hi[1] if i & 2 else lo[1]), (hi[2] if i & 4 else lo[2])) for i in range(8)]
    tris = []
    for q in QUADS:
        tris += [(q[0], q[1], q[2]), (q[0], q[2], q[3])]
    return verts, tris


def main():
    with open("room.mtl", "w") as f:
        for name in ["floor_tile", "ceiling_tile", "wall_paint", "pillar_wood"]:
            f.write(f"newmtl {name}\nKd 0.8 0.8 0.8\n\n")
    verts, tris, mats = [], [], []
    for lo, hi, m in BOXES:
        v, t = box(lo, hi)
        base = len(verts)
        verts += v
        tris += [tuple(base + i for i in tri) for tri in t]
        mats += [m] * len(t)
    with open("room.obj", "w") as f:
        f.write("# WDT scene fixture (make_fixtures.py)\nmtllib room.mtl\n")
        for v in verts:
            f.write("v %.3f %.3f %.3f\n" % v)
        cur = None
        for t, m in zip(tris, mats):
            if m != cur:
                f.write(f"usemtl {m}\n")
                cur = m
            f.write("f %d %d %d\n" % tuple(i + 1 for i in t))
    with open("room.ply", "w") as f:
        f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
                "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % (len(verts), len(tris)))
        for v in verts:
            f.write("%.3f %.3f %.3f\n" % v)
        for t in tris:
            f.write("3 %d %d %d\n" % t)
    # glTF is y-up: file (x, y, z) = world (x, z, -y).
    fverts = [(x, z, -y) for (x, y, z) in verts]
    vbytes = b"".join(struct.pack("<3f", *v) for v in fverts)
    ibytes = b"".join(struct.pack("<3I", *t) for t in tris)
    buf = vbytes + ibytes
    lo = [min(v[i] for v in fverts) for i in range(3)]
    hi = [max(v[i] for v in fverts) for i in range(3)]
    gltf = {
        "asset": {"version": "2.0", "generator": "wdt make_fixtures.py"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
        "buffers": [{"byteLength": len(buf),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(vbytes), "target": 34962},
                        {"buffer": 0, "byteOffset": len(vbytes), "byteLength": len(ibytes), "target": 34963}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(fverts), "type": "VEC3", "min": lo, "max": hi},
                      {"bufferView": 1, "componentType": 5125, "count": 3 * len(tris), "type": "SCALAR"}],
    }
    with open("room.gltf", "w") as f:
        json.dump(gltf, f, indent=1)


if __name__ == "__main__":
    main()
