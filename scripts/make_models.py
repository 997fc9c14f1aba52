#!/usr/bin/env python3
"""Writes the renderer's meshes into models/ (Wavefront OBJ, unit sizes).

Every mesh is made at unit size; the renderer scales it to the sizes of the
recording's geometry, so the picture always matches the physics. Units, origin
and axes of each file: models/README.md. Run from anywhere:

    python3 scripts/make_models.py

The output is deterministic (fixed segment counts, fixed number format).
"""
import math
import os

MODELS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "models")


class Obj:
    def __init__(self, comment):
        self.comment = comment
        self.v, self.vn, self.f = [], [], []

    def vertex(self, p, n):
        self.v.append(p)
        self.vn.append(n)
        return len(self.v)  # OBJ indices start at 1

    def quad(self, corners, n):
        i = [self.vertex(p, n) for p in corners]
        self.f.append((i[0], i[1], i[2]))
        self.f.append((i[0], i[2], i[3]))

    def write(self, name):
        fmt = lambda xs: " ".join("%.6f" % (0.0 if abs(x) < 5e-7 else x) for x in xs)
        with open(os.path.join(MODELS, name), "w", newline="\n") as out:
            out.write("# %s\n# Written by scripts/make_models.py; see models/README.md.\n" % self.comment)
            for p in self.v:
                out.write("v %s\n" % fmt(p))
            for n in self.vn:
                out.write("vn %s\n" % fmt(n))
            for a, b, c in self.f:
                out.write("f %d//%d %d//%d %d//%d\n" % (a, a, b, b, c, c))


def box(obj, lo, hi):
    """An axis-aligned box with flat faces, wound counter-clockwise seen from outside."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    obj.quad([(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)], (0, 0, 1))
    obj.quad([(x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0)], (0, 0, -1))
    obj.quad([(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)], (0, -1, 0))
    obj.quad([(x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0)], (0, 1, 0))
    obj.quad([(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)], (-1, 0, 0))
    obj.quad([(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)], (1, 0, 0))


def cylinder(obj, radius, z0, z1, segments, bottom=True):
    """A closed cylinder about the z axis: smooth sides, flat caps."""
    ring = [(math.cos(2 * math.pi * k / segments), math.sin(2 * math.pi * k / segments)) for k in range(segments)]
    for k in range(segments):
        (c0, s0), (c1, s1) = ring[k], ring[(k + 1) % segments]
        a = obj.vertex((radius * c0, radius * s0, z0), (c0, s0, 0))
        b = obj.vertex((radius * c1, radius * s1, z0), (c1, s1, 0))
        c = obj.vertex((radius * c1, radius * s1, z1), (c1, s1, 0))
        d = obj.vertex((radius * c0, radius * s0, z1), (c0, s0, 0))
        obj.f += [(a, b, c), (a, c, d)]
    disc(obj, radius, z1, segments, up=True)
    if bottom:
        disc(obj, radius, z0, segments, up=False)


def disc(obj, radius, z, segments, up=True):
    centre = obj.vertex((0, 0, z), (0, 0, 1 if up else -1))
    rim = [obj.vertex((radius * math.cos(2 * math.pi * k / segments), radius * math.sin(2 * math.pi * k / segments), z),
                      (0, 0, 1 if up else -1)) for k in range(segments)]
    for k in range(segments):
        a, b = rim[k], rim[(k + 1) % segments]
        obj.f.append((centre, a, b) if up else (centre, b, a))


def main():
    os.makedirs(MODELS, exist_ok=True)

    table = Obj("Table slab: x in [-0.5, 0.5], y in [0, 1], z in [-1, 0]; the playing surface is z = 0.")
    box(table, (-0.5, 0.0, -1.0), (0.5, 1.0, 0.0))
    table.write("table.obj")

    hole = Obj("One air hole: a disc of radius 1 in the plane z = 0, facing +z.")
    disc(hole, 1.0, 0.0, 12)
    hole.write("air_hole.obj")

    puck = Obj("Puck: a cylinder of radius 1 about z, from z = 0 (the table) to z = 1 (its top).")
    cylinder(puck, 1.0, 0.0, 1.0, 48)
    puck.write("puck.obj")

    mark = Obj("Puck mark: a bar on the puck's top from the centre toward +x (spin angle 0), z in [1, 1.08].")
    box(mark, (0.0, -0.14, 1.0), (0.9, 0.14, 1.08))
    mark.write("puck_mark.obj")

    arm = Obj("Arm: x in [0, 1] pivot to tip along the inner face, y in [-1, 0] behind the face, z in [0, 1].")
    box(arm, (0.0, -1.0, 0.0), (1.0, 0.0, 1.0))
    arm.write("arm.obj")

    pivot = Obj("Pivot shaft: a cylinder of radius 1 about z, z in [0, 1].")
    cylinder(pivot, 1.0, 0.0, 1.0, 24)
    pivot.write("pivot.obj")

    motor = Obj("Motor: a can of radius 1 about z, z in [0, 1], with a boss of radius 0.35 up to z = 1.2.")
    cylinder(motor, 1.0, 0.0, 1.0, 32)
    cylinder(motor, 0.35, 1.0, 1.2, 16, bottom=False)
    motor.write("motor.obj")


if __name__ == "__main__":
    main()
