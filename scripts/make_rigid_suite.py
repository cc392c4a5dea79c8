#!/usr/bin/python3
"""Writes qmp's rigid-body benchmark suite into benchmarks/rigid/<problem>/.

Each problem is a robot mesh and a world mesh (binary STL), an OMPL.app
problem file (problem.cfg) and the same problem in qmp's YAML (problem.yaml,
with robot.urdf). Every robot mesh is modelled off its origin on purpose:
OMPL.app, and qmp reading a .cfg, move the mean of its vertices to the body
origin; the URDF undoes the offset with its collision origin, so that both
forms put the body at the same poses. Uses only the Python standard library.

    /usr/bin/python3 scripts/make_rigid_suite.py [OUT_DIR]
"""
import math
import os
import struct
import sys

# ---------------------------------------------------------------- geometry


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])


def box(lo, hi):
    """An axis-aligned box, 12 triangles wound outward."""
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
         (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    f = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
         (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]
    return [(v[a], v[b], v[c]) for a, b, c in f]


def sweep(sections, closed):
    """Joins cross-sections (equal-length loops of points) into a tube;
    closed: the last joins the first, else both ends are capped (fans)."""
    tris = []
    n = len(sections[0])
    count = len(sections) if closed else len(sections) - 1
    for i in range(count):
        a, b = sections[i], sections[(i + 1) % len(sections)]
        for k in range(n):
            k1 = (k + 1) % n
            tris.append((a[k], b[k], b[k1]))
            tris.append((a[k], b[k1], a[k1]))
    if not closed:
        for sec, flip in ((sections[0], True), (sections[-1], False)):
            c = tuple(sum(p[j] for p in sec) / n for j in range(3))
            for k in range(n):
                t = (c, sec[k], sec[(k + 1) % n])
                tris.append((t[0], t[2], t[1]) if flip else t)
    return orient_outward(tris)


def orient_outward(tris):
    """Flips every triangle if the signed volume is negative."""
    vol = sum(a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
              a[2] * (b[0] * c[1] - b[1] * c[0]) for a, b, c in tris)
    return tris if vol > 0 else [(a, c, b) for a, b, c in tris]


def circle_frame(t):
    """Two unit vectors perpendicular to the direction t."""
    t = tuple(x / norm(t) for x in t)
    up = (0.0, 0.0, 1.0) if abs(t[2]) < 0.9 else (1.0, 0.0, 0.0)
    u = cross(t, up)
    u = tuple(x / norm(u) for x in u)
    return u, cross(t, u)


def tube(path, radius, sides, closed=False):
    """A tube of `radius` along the polyline `path`."""
    sections = []
    m = len(path)
    for i in range(m):
        if closed:
            t = sub(path[(i + 1) % m], path[i - 1])
        else:
            t = sub(path[min(i + 1, m - 1)], path[max(i - 1, 0)])
        u, w = circle_frame(t)
        sections.append([tuple(path[i][j] + radius * (math.cos(2 * math.pi * k / sides) * u[j] +
                                                      math.sin(2 * math.pi * k / sides) * w[j])
                               for j in range(3)) for k in range(sides)])
    return sweep(sections, closed)


def arc(centre, radius, a0, a1, steps, plane="xy"):
    """Points on a circular arc from angle a0 to a1 (radians)."""
    pts = []
    for i in range(steps + 1):
        a = a0 + (a1 - a0) * i / steps
        c, s = radius * math.cos(a), radius * math.sin(a)
        d = {"xy": (c, s, 0.0), "xz": (c, 0.0, s), "yz": (0.0, c, s)}[plane]
        pts.append(tuple(centre[j] + d[j] for j in range(3)))
    return pts


def moved(tris, offset):
    return [tuple(tuple(p[j] + offset[j] for j in range(3)) for p in t) for t in tris]


def wall_with_hole(axis, at, thickness, lo, hi, hole_lo, hole_hi):
    """A wall across `axis` (0, 1 or 2) at `at`, spanning lo..hi on the other
    two axes, with a rectangular hole hole_lo..hole_hi: four boxes."""
    u, v = [a for a in range(3) if a != axis]
    parts = [((lo[0], lo[1]), (hi[0], hole_lo[1])), ((lo[0], hole_hi[1]), (hi[0], hi[1])),
             ((lo[0], hole_lo[1]), (hole_lo[0], hole_hi[1])),
             ((hole_hi[0], hole_lo[1]), (hi[0], hole_hi[1]))]
    tris = []
    for (a0, b0), (a1, b1) in parts:
        if a1 <= a0 or b1 <= b0:
            continue
        p, q = [0.0] * 3, [0.0] * 3
        p[axis], q[axis] = at - thickness / 2, at + thickness / 2
        p[u], q[u], p[v], q[v] = a0, a1, b0, b1
        tris += box(tuple(p), tuple(q))
    return tris


# ---------------------------------------------------------------- files

def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def write_stl(path, tris):
    with open(path, "wb") as out:
        out.write(b"qmp rigid-body suite".ljust(80, b" "))
        out.write(struct.pack("<I", len(tris)))
        for a, b, c in tris:
            n = cross(sub(b, a), sub(c, a))
            length = norm(n) or 1.0
            out.write(struct.pack("<3f", *(x / length for x in n)))
            for p in (a, b, c):
                out.write(struct.pack("<3f", *p))
            out.write(b"\0\0")


def omplapp_centre(tris):
    """The mean of the vertices as OMPL.app's import keeps them: one vertex
    per distinct (position, face normal), in single precision; normals equal
    to 1e-5 count as one (assimp's JoinIdenticalVertices tolerance, here as
    a rounding, which is the same for the coplanar faces these meshes have)."""
    seen = set()
    for a, b, c in tris:
        n = cross(sub(b, a), sub(c, a))
        length = norm(n) or 1.0
        key_n = tuple(round(f32(x / length), 4) + 0.0 for x in n)
        for p in (a, b, c):
            seen.add((tuple(f32(x) for x in p), key_n))
    total = [0.0, 0.0, 0.0]
    for p, _ in seen:
        for j in range(3):
            total[j] += p[j]
    return tuple(t / len(seen) for t in total)


def axis_angle(rpy):
    """URDF rpy (R = Rz Ry Rx) as an axis and an angle."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = (math.cos(r / 2), math.sin(r / 2), math.cos(p / 2), math.sin(p / 2),
                              math.cos(y / 2), math.sin(y / 2))
    w = cr * cp * cy + sr * sp * sy
    x = sr * cp * cy - cr * sp * sy
    yq = cr * sp * cy + sr * cp * sy
    z = cr * cp * sy - sr * sp * cy
    s = math.sqrt(x * x + yq * yq + z * z)
    if s < 1e-12:
        return (0.0, 0.0, 1.0), 0.0
    return (x / s, yq / s, z / s), 2 * math.atan2(s, w)


def g(x):
    return repr(round(x, 9))


def write_problem(folder, name, note, robot, world, start, goal, bounds, planar=False):
    """start, goal: (xyz, rpy) of the body (its vertex mean at the origin);
    planar: (x, y, theta)."""
    os.makedirs(folder, exist_ok=True)
    write_stl(os.path.join(folder, "robot.stl"), robot)
    write_stl(os.path.join(folder, "world.stl"), world)
    c = omplapp_centre(robot)
    if planar:
        c = (c[0], c[1], 0.0)
    lines = ["; " + line for line in note] + ["[problem]", "name=" + name, "robot=robot.stl",
                                               "world=world.stl"]
    for key, state in (("start", start), ("goal", goal)):
        if planar:
            lines += ["%s.x=%s" % (key, g(state[0])), "%s.y=%s" % (key, g(state[1])),
                      "%s.theta=%s" % (key, g(state[2]))]
        else:
            (axis, angle) = axis_angle(state[1])
            lines += ["%s.%s=%s" % (key, k, g(v)) for k, v in zip("xyz", state[0])]
            lines += ["%s.axis.%s=%s" % (key, k, g(v)) for k, v in zip("xyz", axis)]
            lines.append("%s.theta=%s" % (key, g(angle)))
    axes = "xy" if planar else "xyz"
    for i, k in enumerate(axes):
        lines += ["volume.min.%s=%s" % (k, g(bounds[0][i])), "volume.max.%s=%s" % (k, g(bounds[1][i]))]
    lines += ["", "[benchmark]", "time_limit=60", "run_count=10", "", "[planner]"]
    lines += [p + "=" for p in ("qmp", "prm", "rrtconnect", "kpiece", "est", "qrrt")]
    with open(os.path.join(folder, "problem.cfg"), "w") as out:
        out.write("\n".join(lines) + "\n")

    with open(os.path.join(folder, "robot.urdf"), "w") as out:
        out.write('<?xml version="1.0"?>\n<!-- The robot of problem.cfg: its mesh moved so that '
                  'the mean of its vertices\n     is the body origin, as OMPL.app moves it. -->\n'
                  '<robot name="%s">\n  <link name="body">\n    <collision>\n'
                  '      <origin xyz="%s %s %s"/>\n'
                  '      <geometry><mesh filename="robot.stl"/></geometry>\n'
                  '    </collision>\n  </link>\n</robot>\n' % (name, g(-c[0]), g(-c[1]), g(-c[2])))
    y = ["# " + line for line in note]
    y += ["# The same problem as problem.cfg (written by scripts/make_rigid_suite.py).",
          "name: " + name, "robot:", "  urdf: robot.urdf",
          "  base: %s" % ("planar" if planar else "floating"),
          "  bounds: {min: [%s], max: [%s]}" % (", ".join(g(v) for v in bounds[0][:len(axes)]),
                                                ", ".join(g(v) for v in bounds[1][:len(axes)])),
          "levels: auto", "world:", "  - mesh: world.stl", "    name: world"]
    for key, state in (("start", start), ("goal", goal)):
        if planar:
            y.append("%s:\n  base: {x: %s, y: %s, theta: %s}" % (key, g(state[0]), g(state[1]),
                                                                  g(state[2])))
        else:
            y.append("%s:\n  base: {xyz: [%s], rpy: [%s]}" % (
                key, ", ".join(g(v) for v in state[0]), ", ".join(g(v) for v in state[1])))
    y += ["planner:", "  name: qmp", "  time_limit: 60", "benchmark:", "  time_limit: 60",
          "  run_count: 10", "  planners: [qmp, prm, rrtconnect, kpiece, est, qrrt]"]
    with open(os.path.join(folder, "problem.yaml"), "w") as out:
        out.write("\n".join(y) + "\n")
    return len(robot), len(world)


# ---------------------------------------------------------------- problems
# Robot meshes are shifted by OFF (OFF_2D in the plane) when written.
OFF = (1.3, -0.7, 0.45)
OFF_2D = (0.9, -1.4, 0.0)


def twisted_plate():
    """A plate 1.0 x 0.5 x 0.04, twisted a quarter turn along its length,
    through a slot 0.64 x 0.16 in a wall 0.1 thick: it passes screwing."""
    sections = []
    for i in range(17):
        x = -0.5 + i / 16.0
        a = 0.5 * math.pi * i / 16.0
        c, s = math.cos(a), math.sin(a)
        rect = [(-0.25, -0.02), (0.25, -0.02), (0.25, 0.02), (-0.25, 0.02)]
        sections.append([(x, c * u - s * v, s * u + c * v) for u, v in rect])
    robot = moved(sweep(sections, False), OFF)
    world = wall_with_hole(0, 0.0, 0.1, (-2.0, -2.0), (2.0, 2.0), (-0.32, -0.08), (0.32, 0.08))
    return dict(note=["A plate twisted a quarter turn along its length passes a slot",
                      "0.64 x 0.16 in a wall 0.1 thick, screwing (turning about its long",
                      "axis as it goes)."],
                robot=robot, world=world, start=((1.2, 0.0, 0.0), (0.0, 0.0, 0.0)),
                goal=((-1.2, 0.3, 0.2), (0.0, 0.0, 0.0)),
                bounds=((-2.0, -1.0, -1.0), (2.0, 1.0, 1.0)))


def interlocked_tubes():
    """A C-shaped tube (a ring with a 26 degree gap, 0.125 clear) hooked
    through a closed ring of tube 0.1 thick; it comes off only through its gap."""
    R, r = 0.5, 0.05
    c_path = arc((0.0, 0.0, 0.0), R, math.radians(13), math.radians(347), 40, "xy")
    robot = moved(tube(c_path, r, 8), OFF)
    # The ring lies in the plane y = 0, through the C's hole, around its tube at x = -R.
    ring = arc((-R, 0.0, 0.0), R, 0.0, 2 * math.pi, 40, "xz")[:-1]
    world = tube(ring, r, 8, closed=True)
    return dict(note=["Two interlocked curved tubes pulled apart: a C-shaped tube (a ring",
                      "with a 26 degree gap, 0.125 clear) hooked through a closed ring of",
                      "tube 0.1 thick comes off only through its gap."],
                robot=robot, world=world, start=((0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
                goal=((1.6, 0.0, 0.8), (0.0, 0.0, 0.0)),
                bounds=((-2.2, -1.5, -1.5), (2.2, 1.5, 1.5)))


def ring_on_pole():
    """A ring threaded on a bent pole, taken off its free end."""
    robot = moved(tube(arc((0.0, 0.0, 0.0), 0.22, 0.0, 2 * math.pi, 32, "xy")[:-1], 0.035, 8,
                       closed=True), OFF)
    pole = [(0.0, 0.0, -1.0), (0.0, 0.0, 0.2)]
    pole += arc((0.5, 0.0, 0.2), 0.5, math.pi, math.pi / 2, 8, "xz")[1:]
    pole += [(1.3, 0.0, 0.7)]
    world = tube(pole, 0.05, 8) + box((-0.8, -0.8, -1.1), (0.8, 0.8, -0.95))
    return dict(note=["A ring threaded on a bent pole (standing on a base plate) is taken",
                      "off the pole's free end, round the bend."],
                robot=robot, world=world, start=((0.0, 0.0, -0.5), (0.0, 0.0, 0.0)),
                goal=((1.9, 0.0, 1.2), (0.0, 0.0, 0.0)),
                bounds=((-1.2, -1.2, -0.9), (2.4, 1.2, 1.6)))


def rod_corridor():
    """A rod 1.6 long through a corridor (0.8 wide, 0.8 high) with a right-angle bend."""
    robot = moved(box((-0.8, -0.05, -0.05), (0.8, 0.05, 0.05)), OFF)
    t, h = 0.1, 0.8
    walls = [
        box((-3.0, -0.4 - t, -t), (0.4 + t, -0.4, h + t)),   # outer wall of the first leg
        box((-3.0, 0.4, -t), (-0.4, 0.4 + t, h + t)),         # inner wall of the first leg
        box((0.4, -0.4 - t, -t), (0.4 + t, 3.0, h + t)),      # outer wall of the second leg
        box((-0.4 - t, 0.4, -t), (-0.4, 3.0, h + t)),         # inner wall of the second leg
        box((-3.0, -0.5, -t), (0.5, 0.5, 0.0)),               # floor of the first leg
        box((-0.5, 0.5, -t), (0.5, 3.0, 0.0)),                # floor of the second leg
        box((-3.0, -0.5, h), (0.5, 0.5, h + t)),              # ceiling
        box((-0.5, 0.5, h), (0.5, 3.0, h + t)),
    ]
    world = [tri for w in walls for tri in w]
    return dict(note=["A rod 1.6 long through a closed corridor 0.8 wide and 0.8 high with a",
                      "right-angle bend: it turns the corner tilted."],
                robot=robot, world=world, start=((-2.0, 0.0, 0.4), (0.0, 0.0, 0.0)),
                goal=((0.0, 2.2, 0.4), (0.0, 0.0, math.pi / 2)),
                bounds=((-2.8, -0.4, 0.0), (0.4, 2.8, 0.8)))


def cage():
    """An L-shaped body escapes a closed box cage through a small window."""
    robot = moved(box((-0.3, -0.05, -0.05), (0.3, 0.05, 0.05)) +
                  box((0.2, 0.05, -0.05), (0.3, 0.4, 0.05)), OFF)
    s, t = 0.6, 0.05  # half the inner side, wall thickness
    world = (wall_with_hole(0, s + t / 2, t, (-s - t, -s - t), (s + t, s + t), (-0.12, -0.12),
                            (0.12, 0.12)) +
             box((-s - t, -s - t, -s - t), (-s, s + t, s + t)) +
             box((-s, -s - t, -s - t), (s, -s, s + t)) + box((-s, s, -s - t), (s, s + t, s + t)) +
             box((-s, -s, -s - t), (s, s, -s)) + box((-s, -s, s), (s, s, s + t)))
    return dict(note=["An L-shaped body (arms 0.6 and 0.4, 0.1 thick) escapes a closed cage",
                      "(1.2 inside) through a square window 0.24 wide: long arm first."],
                robot=robot, world=world, start=((-0.1, -0.1, 0.0), (0.0, 0.0, 0.0)),
                goal=((1.4, 0.0, 0.0), (0.0, 0.0, 0.0)),
                bounds=((-0.7, -0.7, -0.7), (1.8, 0.7, 0.7)))


def house():
    """Four rooms (2 x 2 m, 1 m high) joined by doors; a table-like body
    goes from one room to the diagonally opposite one."""
    top = box((-0.3, -0.2, 0.15), (0.3, 0.2, 0.2))
    legs = [box((x - 0.025, y - 0.025, -0.2), (x + 0.025, y + 0.025, 0.15))
            for x in (-0.25, 0.25) for y in (-0.15, 0.15)]
    robot = moved(top + [tri for leg in legs for tri in leg], OFF)
    t, h = 0.1, 1.0
    door = ((-0.3, 0.0), (0.3, 0.75))  # 0.6 wide, 0.75 high, on the wall's other axes
    parts = [box((-2 - t, -2 - t, -t), (2 + t, 2 + t, 0.0)), box((-2 - t, -2 - t, h), (2 + t, 2 + t, h + t)),
             box((-2 - t, -2 - t, 0), (-2, 2 + t, h)), box((2, -2 - t, 0), (2 + t, 2 + t, h)),
             box((-2, -2 - t, 0), (2, -2, h)), box((-2, 2, 0), (2, 2 + t, h))]
    # Interior walls: x = 0 (doors at y = -1 and y = 1) and y = 0 (a door at x = -1 only).
    parts.append(wall_with_hole(0, 0.0, t, (-2, 0.0), (-0.05, h), (-1.3, 0.0), (-0.7, 0.75)))
    parts.append(wall_with_hole(0, 0.0, t, (0.05, 0.0), (2, h), (0.7, 0.0), (1.3, 0.75)))
    parts.append(box((-0.05, -0.05, 0.0), (0.05, 0.05, h)))
    parts.append(wall_with_hole(1, 0.0, t, (-2, 0.0), (-0.05, h), (-1.3, 0.0), (-0.7, 0.75)))
    parts.append(box((0.05, -0.05, 0.0), (2, 0.05, h)))
    del door
    world = [tri for p in parts for tri in p]
    return dict(note=["A house of four rooms (2 x 2 m, 1 m high) joined by three doors",
                      "(0.6 x 0.75): a table-like body goes from the room at (1, -1) to",
                      "the room at (1, 1), through the two other rooms."],
                robot=robot, world=world, start=((1.0, -1.0, 0.3), (0.0, 0.0, 0.0)),
                goal=((1.0, 1.0, 0.3), (0.0, 0.0, 0.0)),
                bounds=((-1.9, -1.9, 0.2), (1.9, 1.9, 0.8)))


def cubicles():
    """An office floor of cubicles (partitions 1.2 high under a 2 m ceiling);
    a box-like body flies from one cubicle to the far one."""
    robot = moved(box((-0.35, -0.2, -0.15), (0.35, 0.2, 0.15)) +
                  box((0.25, -0.2, 0.15), (0.35, 0.2, 0.45)), OFF)
    t = 0.05
    parts = [box((-3.1, -3.1, -0.1), (3.1, 3.1, 0.0)), box((-3.1, -3.1, 2.0), (3.1, 3.1, 2.1))]
    for x in (-3.0, -1.0, 1.0, 3.0):  # partitions along y, with an opening at y in [-0.3, 0.3]
        parts.append(box((x - t, -3.0, 0.0), (x + t, -0.3, 1.2)))
        parts.append(box((x - t, 0.3, 0.0), (x + t, 3.0, 1.2)))
    for y in (-3.0, 0.0, 3.0):  # partitions along x, closed
        parts.append(box((-3.0, y - t, 0.0), (3.0, y + t, 1.2)))
    world = [tri for p in parts for tri in p]
    return dict(note=["Cubicles: six 2 x 3 m cubicles (partitions 1.2 high, 2 m ceiling);",
                      "a body 0.7 x 0.4 x 0.6 flies from one corner cubicle to the far one,",
                      "through openings or over the partitions."],
                robot=robot, world=world, start=((-2.0, -1.5, 0.5), (0.0, 0.0, 0.0)),
                goal=((2.0, 1.5, 0.5), (0.0, 0.0, 1.0)),
                bounds=((-2.9, -2.9, 0.2), (2.9, 2.9, 1.8)))


def maze_2d():
    """An SE(2) maze: an L-shaped body through a serpentine of corridors 0.8 wide."""
    robot = moved(box((-0.35, -0.08, -0.1), (0.35, 0.08, 0.1)) +
                  box((0.19, 0.08, -0.1), (0.35, 0.4, 0.1)), OFF_2D)
    t = 0.1
    parts = [box((-2.6, -2.6, -0.3), (2.6, -2.5, 0.3)), box((-2.6, 2.5, -0.3), (2.6, 2.6, 0.3)),
             box((-2.6, -2.5, -0.3), (-2.5, 2.5, 0.3)), box((2.5, -2.5, -0.3), (2.6, 2.5, 0.3))]
    # Walls across x at y = -1.5, -0.5, 0.5, 1.5, with a 0.9 gap at alternate ends.
    for i, y in enumerate((-1.5, -0.5, 0.5, 1.5)):
        if i % 2 == 0:
            parts.append(box((-2.5, y - t / 2, -0.3), (1.6, y + t / 2, 0.3)))
        else:
            parts.append(box((-1.6, y - t / 2, -0.3), (2.5, y + t / 2, 0.3)))
    world = [tri for p in parts for tri in p]
    return dict(note=["A 2-D maze (SE(2)): an L-shaped body (0.7 x 0.48) through a",
                      "serpentine of five corridors 0.9 wide, gaps 0.9 at alternate ends."],
                robot=robot, world=world, start=(-1.8, -2.0, 0.0), goal=(1.8, 2.0, math.pi),
                bounds=((-2.4, -2.4), (2.4, 2.4)), planar=True)


PROBLEMS = [("twisted_plate", twisted_plate), ("interlocked_tubes", interlocked_tubes),
            ("ring_on_pole", ring_on_pole), ("rod_corridor", rod_corridor), ("cage", cage),
            ("house", house), ("cubicles", cubicles), ("maze_2d", maze_2d)]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "benchmarks", "rigid")
    for name, make in PROBLEMS:
        p = make()
        planar = p.pop("planar", False)
        bounds = p.pop("bounds")
        r, w = write_problem(os.path.join(out, name), name, p["note"], p["robot"], p["world"],
                             p["start"], p["goal"], bounds, planar)
        print("%-18s robot %5d triangles, world %5d triangles" % (name, r, w))


if __name__ == "__main__":
    main()
