"""The unfolded OBJ of the cut_graph program read back by meshio, an independent reader whose model
is one UV per vertex (the `vt` as point data): its points, triangles and UVs against the report.

Usage: test_cut_graph_meshio.py CUT_GRAPH OUTPUT_DIR MESH...

The PLY output is not read here: meshio 5 reads no face list property but vertex_indices, and the PLY
has the per-corner UVs as one (test_cut_graph_formats reads it with assimp).
"""

import json
import os
import subprocess
import sys

import meshio
import numpy


def seam_copies_of(obj):
    """The vertex (0-based) that each seam copy of the OBJ copies, from its "# seam copies of:" line."""
    tag = "# seam copies of:"
    with open(obj) as f:
        for line in f:
            if line.startswith(tag):
                return [int(word) - 1 for word in line[len(tag):].split()]
    return []


def check(program, output_directory, mesh):
    name = os.path.splitext(os.path.basename(mesh))[0]
    obj = os.path.join(output_directory, "meshio_" + name + ".obj")
    report_path = os.path.join(output_directory, "meshio_" + name + ".json")
    subprocess.run([program, mesh, "--quiet", "-o", obj, "--report", report_path], check=True)
    with open(report_path) as f:
        report = json.load(f)
    unfolded = meshio.read(obj)
    failures = []

    def expect(condition, message):
        if not condition:
            failures.append(name + ": " + message)

    disk = report["disk"]
    triangles = [block.data for block in unfolded.cells if block.type == "triangle"]
    expect(len(unfolded.cells) == len(triangles) == 1, "one block of triangles, not %s" % unfolded.cells)
    expect(len(unfolded.points) == disk["vertices"],
           "%d points, the disk has %d vertices" % (len(unfolded.points), disk["vertices"]))
    faces = sum(len(t) for t in triangles)
    expect(faces == disk["faces"], "%d triangles, the disk has %d faces" % (faces, disk["faces"]))
    # The first points are the refined surface's vertices, the others copies of seam vertices, each at
    # the position of the vertex that the "# seam copies of:" line names.
    refined = report["input"]["vertices"] + report["cut_graph"]["refined_vertices_added"]
    copy_of = seam_copies_of(obj)
    expect(len(unfolded.points) == refined + len(copy_of),
           "%d points, the refined surface has %d vertices and the seam %d copies"
           % (len(unfolded.points), refined, len(copy_of)))
    if len(unfolded.points) == refined + len(copy_of) and copy_of:
        moved = numpy.abs(unfolded.points[refined:] - unfolded.points[numpy.array(copy_of)]).max()
        expect(moved == 0.0, "a seam copy is %g away from its vertex" % moved)
    uv = unfolded.point_data.get("obj:vt")
    expect(uv is not None and uv.shape == (len(unfolded.points), 2), "one UV per point")
    if uv is not None and triangles:
        expect(uv.min() >= 0.0 and uv.max() <= 1.0, "UVs in [0, 1]^2: [%g, %g]" % (uv.min(), uv.max()))
        # Every triangle counter-clockwise in UV: the report's flipped_triangles is 0.
        a, b, c = (uv[triangles[0][:, k]] for k in range(3))
        signed = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
        flipped = int((signed <= 0).sum())
        expect(flipped == report["parameterization"]["flipped_triangles"],
               "%d triangles flipped in UV, the report says %d" % (flipped, report["parameterization"]["flipped_triangles"]))
    print("%s: %d points, %d triangles read by meshio %s" % (name, len(unfolded.points), faces, meshio.__version__))
    return failures


def main():
    program, output_directory, meshes = sys.argv[1], sys.argv[2], sys.argv[3:]
    failures = [failure for mesh in meshes for failure in check(program, output_directory, mesh)]
    for failure in failures:
        print("FAILED: " + failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
