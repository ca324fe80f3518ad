#!/usr/bin/env python3
"""Writes system/blockMeshDict.annulus: the channel of system/blockMeshDict with the O-grid split in two,
a circular annulus r ∈ [0.05, R1] around the cylinder (arcs on both sides, so its grid lines do not kink)
and blocks from the circle r = R1 out to the square [0.1, 0.3]², whose lines kink on the diagonals as
the single ring's do, but away from the wall.  The H-blocks are those of system/blockMeshDict.

    ./makeAnnulusDict.py > system/blockMeshDict.annulus
"""
import math

R0, R1 = 0.05, 0.08
CX = CY = 0.2
Z = 0.01
angles = [45, 85, 95, 135, 225, 265, 275, 315]           # the block edges' rays, counter-clockwise from +x
x2, x3 = CX - 0.1 / math.tan(math.radians(85)), CX + 0.1 / math.tan(math.radians(85))
xs, ys = [0, 0.1, x2, x3, 0.3, 2.2], [0, 0.1, 0.3, 0.41]

vertices, names = [], []
for j, y in enumerate(ys):
    for i, x in enumerate(xs):
        vertices.append((x, y)); names.append(f"x{i} y{j}")
def polar(r, a):
    return (CX + r * math.cos(math.radians(a)), CY + r * math.sin(math.radians(a)))
cyl = {a: len(vertices) + k for k, a in enumerate(angles)}
vertices += [polar(R0, a) for a in angles]; names += [f"cylinder {a}°" for a in angles]
mid = {a: len(vertices) + k for k, a in enumerate(angles)}
vertices += [polar(R1, a) for a in angles]; names += [f"circle r = {R1} at {a}°" for a in angles]
nv = len(vertices)
grid = lambda i, j: 6 * j + i
square = {45: grid(4, 2), 85: grid(3, 2), 95: grid(2, 2), 135: grid(1, 2),
          225: grid(1, 1), 265: grid(2, 1), 275: grid(3, 1), 315: grid(4, 1)}

def fmt(v):
    return f"{v:.15g}"
out = []
w = out.append
w("""/*--------------------------------*- C++ -*----------------------------------*\\
  dfdrl: the Schäfer–Turek 2D-2 channel meshed by OpenFOAM's blockMesh, with a circular annulus
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      blockMeshDict;
}

// Written by ../makeAnnulusDict.py; the channel, patches, H-blocks and cell counts around are those of
// system/blockMeshDict (read its header).  The O-grid between the cylinder and the square [0.1, 0.3]²
// is split at the circle r = %s: inside, eight blocks of a true annulus (arcs on both sides, 22
// cells graded 5:1 towards the wall), outside, eight blocks from the circle to the square (10 cells).
// The single ring's grid lines bend on the square's diagonals right down to the wall; here they
// are circles up to r = %s.

convertToMeters 1;

vertices
(""" % (R1, R1))
for z in (0, Z):
    for k, (v, n) in enumerate(zip(vertices, names)):
        idx = k + (nv if z else 0)
        w(f"    ({fmt(v[0])} {fmt(v[1])} {fmt(z)})".ljust(48) + f"// {idx}: {n}")
w(""");

nAround45   45;     // a side of the square: 90° of the ring
nAround40   20;     // 45°–85° and the like
nJet        5;      // a jet: 10°
nAnnulus    22;     // cylinder → circle
nOuter      10;     // circle → square
nInlet      20;     // x from 0 to 0.1
nWake       95;     // x from 0.3 to 2.2
nBelow      18;     // y from 0 to 0.1
nAbove      20;     // y from 0.3 to 0.41

blocks
(""")
around = {315: "$nAround45", 45: "$nAround40", 85: "$nJet", 95: "$nAround40", 135: "$nAround45",
          225: "$nAround40", 265: "$nJet", 275: "$nAround40"}
order = [315, 45, 85, 95, 135, 225, 265, 275]
nxt = {a: order[(k + 1) % 8] for k, a in enumerate(order)}
def hexa(a, b, c, d):
    return "hex (" + " ".join(str(v) for v in (a, b, c, d, a + nv, b + nv, c + nv, d + nv)) + ")"
w("    // the annulus: x1 from the cylinder out to the circle, x2 counter-clockwise")
for a in order:
    b = nxt[a]
    w(f"    {hexa(cyl[a], mid[a], mid[b], cyl[b])} ($nAnnulus {around[a]} 1) simpleGrading (5 1 1)  // {a}°–{b}°")
w("\n    // from the circle out to the square")
for a in order:
    b = nxt[a]
    w(f"    {hexa(mid[a], square[a], square[b], mid[b])} ($nOuter {around[a]} 1) simpleGrading (1 1 1)  // {a}°–{b}°")
hblocks = [
    ("upstream of the ring: finer towards x = 0.1", None),
    ((0, 0, 1, 1), "($nInlet $nBelow 1)    simpleGrading (0.5 0.5 1)"),
    ((0, 1, 1, 2), "($nInlet $nAround45 1) simpleGrading (0.5 1 1)"),
    ((0, 2, 1, 3), "($nInlet $nAbove 1)    simpleGrading (0.5 2 1)"),
    ("below and above the ring: finer towards the square", None),
    ((1, 0, 2, 1), "($nAround40 $nBelow 1) simpleGrading (1 0.5 1)"),
    ((2, 0, 3, 1), "($nJet $nBelow 1)      simpleGrading (1 0.5 1)"),
    ((3, 0, 4, 1), "($nAround40 $nBelow 1) simpleGrading (1 0.5 1)"),
    ((1, 2, 2, 3), "($nAround40 $nAbove 1) simpleGrading (1 2 1)"),
    ((2, 2, 3, 3), "($nJet $nAbove 1)      simpleGrading (1 2 1)"),
    ((3, 2, 4, 3), "($nAround40 $nAbove 1) simpleGrading (1 2 1)"),
    ("the wake: coarser downstream", None),
    ((4, 0, 5, 1), "($nWake $nBelow 1)    simpleGrading (12 0.5 1)"),
    ((4, 1, 5, 2), "($nWake $nAround45 1) simpleGrading (12 1 1)"),
    ((4, 2, 5, 3), "($nWake $nAbove 1)    simpleGrading (12 2 1)"),
]
for spec, cells in hblocks:
    if cells is None:
        w(f"\n    // {spec}")
        continue
    i0, j0, i1, j1 = spec
    w(f"    {hexa(grid(i0, j0), grid(i1, j0), grid(i1, j1), grid(i0, j1))} {cells}")
w(""");

// Arcs through the point halfway between their ends: the cylinder and the circle r = %s.
edges
(""" % R1)
for z, off in ((0, 0), (Z, nv)):
    for r, ids in ((R0, cyl), (R1, mid)):
        for a in order:
            b = nxt[a]
            m = (a + b + (360 if b < a else 0)) / 2
            p = polar(r, m)
            w(f"    arc {ids[a] + off} {ids[b] + off} ({fmt(p[0])} {fmt(p[1])} {fmt(z)})")
w(""");

// Faces are listed with their normals pointing out of the fluid.
boundary
(""")
def face(a, b):  # a wall face from vertex a to b (z = 0) and back along z = Z
    return f"({a} {b} {b + nv} {a + nv})"
patches = [
    ("inlet", "patch", [face(grid(0, 1), grid(0, 0)), face(grid(0, 2), grid(0, 1)), face(grid(0, 3), grid(0, 2))]),
    ("outlet", "patch", [face(grid(5, 0), grid(5, 1)), face(grid(5, 1), grid(5, 2)), face(grid(5, 2), grid(5, 3))]),
    ("walls", "wall", [face(grid(i, 0), grid(i + 1, 0)) for i in range(5)] +
                      [face(grid(i + 1, 3), grid(i, 3)) for i in range(5)]),
    ("cylinder", "wall", [face(cyl[nxt[a]], cyl[a]) for a in order if a not in (85, 265)]),
    ("jet1", "wall", [face(cyl[95], cyl[85])]),
    ("jet2", "wall", [face(cyl[275], cyl[265])]),
]
for name, kind, faces in patches:
    w(f"    {name}\n    {{\n        type {kind};\n        faces ({' '.join(faces)});\n    }}")
w(""");

// Every face not listed above: the front (z = 0) and back (z = 0.01) planes of the 2D mesh.
defaultPatch
{
    name frontAndBack;
    type empty;
}

mergePatchPairs ();

// ************************************************************************* //""")
print("\n".join(out))
