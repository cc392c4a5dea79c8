#!/usr/bin/env python3
"""Writes bench/shelf.obj, the obstacle of the collision benchmark.

A bookshelf of 7 boxes (two sides, a back, four boards), each face split
into a 3 x 3 grid of quads, so 7 * 6 * 9 * 2 = 756 triangles, and two balls
on the boards (UV spheres of 12 slices and 6 stacks: 12 * 2 cap triangles
plus 12 * 4 * 2 side triangles = 120 each), 996 triangles in all. Metres,
in the shelf's own frame: x is the depth (the open side at x = 0 faces -x),
y the width, z up from the floor at z = 0.

Run: python3 bench/make_shelf_mesh.py   (from the repository root)
"""

import math
import os

WIDTH, DEPTH, HEIGHT, THICK = 0.8, 0.35, 1.0, 0.02
GRID = 3  # quads per box face edge
BALL_SLICES, BALL_STACKS = 12, 6


class Obj:
    def __init__(self):
        self.vertices = []
        self.triangles = []

    def vertex(self, p):
        self.vertices.append(p)
        return len(self.vertices)  # OBJ indices start at 1

    def box(self, lo, hi):
        """A box as 6 faces of GRID x GRID quads (each two triangles),
        wound counter-clockwise seen from outside."""
        for axis in range(3):
            u, v = [a for a in range(3) if a != axis]
            for side in (0, 1):
                idx = {}
                for i in range(GRID + 1):
                    for j in range(GRID + 1):
                        p = [0.0, 0.0, 0.0]
                        p[axis] = hi[axis] if side else lo[axis]
                        p[u] = lo[u] + (hi[u] - lo[u]) * i / GRID
                        p[v] = lo[v] + (hi[v] - lo[v]) * j / GRID
                        idx[i, j] = self.vertex(p)
                for i in range(GRID):
                    for j in range(GRID):
                        a, b = idx[i, j], idx[i + 1, j]
                        c, d = idx[i + 1, j + 1], idx[i, j + 1]
                        # (u, v, axis) is right-handed for axis 0 and 2
                        # (and left-handed for 1): flip to face outwards.
                        outward = (side == 1) != (axis == 1)
                        if outward:
                            self.triangles += [(a, b, c), (a, c, d)]
                        else:
                            self.triangles += [(a, c, b), (a, d, c)]

    def ball(self, centre, radius):
        cx, cy, cz = centre
        top = self.vertex([cx, cy, cz + radius])
        rings = []
        for k in range(1, BALL_STACKS):
            theta = math.pi * k / BALL_STACKS
            ring = []
            for s in range(BALL_SLICES):
                phi = 2 * math.pi * s / BALL_SLICES
                ring.append(self.vertex([cx + radius * math.sin(theta) * math.cos(phi),
                                         cy + radius * math.sin(theta) * math.sin(phi),
                                         cz + radius * math.cos(theta)]))
            rings.append(ring)
        bottom = self.vertex([cx, cy, cz - radius])
        n = BALL_SLICES
        for s in range(n):
            self.triangles.append((top, rings[0][s], rings[0][(s + 1) % n]))
            self.triangles.append((bottom, rings[-1][(s + 1) % n], rings[-1][s]))
        for upper, lower in zip(rings, rings[1:]):
            for s in range(n):
                a, b = upper[s], upper[(s + 1) % n]
                c, d = lower[(s + 1) % n], lower[s]
                self.triangles += [(a, d, c), (a, c, b)]


def main():
    obj = Obj()
    w = WIDTH / 2
    obj.box([0, -w, 0], [DEPTH, -w + THICK, HEIGHT])  # side
    obj.box([0, w - THICK, 0], [DEPTH, w, HEIGHT])  # side
    obj.box([DEPTH - THICK, -w + THICK, 0], [DEPTH, w - THICK, HEIGHT])  # back
    boards = [0.0, 0.33, 0.66, HEIGHT - THICK]
    for z in boards:
        obj.box([0, -w + THICK, z], [DEPTH - THICK, w - THICK, z + THICK])
    obj.ball([0.15, -0.15, boards[1] + THICK + 0.05], 0.05)
    obj.ball([0.2, 0.2, boards[2] + THICK + 0.05], 0.05)

    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "shelf.obj")
    with open(path, "w") as f:
        f.write("# Written by bench/make_shelf_mesh.py: a bookshelf of 7 boxes and 2 balls,\n")
        f.write("# %d triangles, metres.\n" % len(obj.triangles))
        for p in obj.vertices:
            f.write("v %.6f %.6f %.6f\n" % tuple(p))
        for t in obj.triangles:
            f.write("f %d %d %d\n" % t)
    print("%s: %d vertices, %d triangles" % (path, len(obj.vertices), len(obj.triangles)))


if __name__ == "__main__":
    main()
