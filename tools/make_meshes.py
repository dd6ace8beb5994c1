#!/usr/bin/env python3
"""Writes the project's low-poly agent meshes (assets/meshes/*.obj + agents.mtl).

Every mesh fits the unit box: x (forward) and y (left) in [-0.5, 0.5], z (up) in [0, 1]; the viewer
scales it to each agent's length, width and height. Two materials: "body" (white, tinted by the
agent's class colour) and "glass" / "dark" (darker tints). Run it from anywhere; it overwrites.
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "assets", "meshes")


class Mesh:
    def __init__(self):
        self.v = []
        self.faces = []  # (material, [vertex indices])

    def box(self, x0, x1, y0, y1, z0, z1, mat="body"):
        base = len(self.v)
        for x, y, z in [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
                        (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]:
            self.v.append((x, y, z))
        quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
        for q in quads:
            self.faces.append((mat, [base + i for i in q]))

    def wedge(self, x0, x1, y0, y1, z0, z1_back, z1_front, mat="body"):
        """A box whose top slopes from z1_back at x0 to z1_front at x1 (windscreens, bonnets)."""
        base = len(self.v)
        for x, y, z in [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
                        (x0, y0, z1_back), (x1, y0, z1_front), (x1, y1, z1_front), (x0, y1, z1_back)]:
            self.v.append((x, y, z))
        quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
        for q in quads:
            self.faces.append((mat, [base + i for i in q]))

    def write(self, name):
        path = os.path.join(OUT, name + ".obj")
        with open(path, "w") as f:
            f.write("# gwdebug agent mesh '%s', made by tools/make_meshes.py (unit box, x forward, z up)\n" % name)
            f.write("mtllib agents.mtl\n")
            for x, y, z in self.v:
                f.write("v %.4f %.4f %.4f\n" % (x, y, z))
            current = None
            for mat, idx in self.faces:
                if mat != current:
                    f.write("usemtl %s\n" % mat)
                    current = mat
                f.write("f %s\n" % " ".join(str(i + 1) for i in idx))


def wheels(m, xs, half_width, radius_z=0.28, thickness=0.1, length=0.16):
    for x in xs:
        for side in (-1, 1):
            y0 = side * half_width - (thickness if side > 0 else 0)
            m.box(x - length / 2, x + length / 2, y0, y0 + thickness, 0.0, radius_z, "dark")


def car():
    m = Mesh()
    m.box(-0.5, 0.5, -0.5, 0.5, 0.12, 0.45)               # body
    m.wedge(-0.28, 0.18, -0.44, 0.44, 0.45, 0.87, 0.87, "glass")  # side windows
    m.box(-0.3, 0.2, -0.45, 0.45, 0.87, 0.95)             # roof, body-coloured: seen from above
    m.wedge(0.18, 0.32, -0.44, 0.44, 0.45, 0.87, 0.5, "glass")    # windscreen
    m.wedge(-0.42, -0.28, -0.44, 0.44, 0.45, 0.55, 0.87, "glass")  # rear window
    wheels(m, [-0.32, 0.32], 0.5)
    return m


def truck():
    m = Mesh()
    m.box(-0.5, 0.22, -0.5, 0.5, 0.12, 1.0)                # cargo box
    m.box(0.25, 0.5, -0.48, 0.48, 0.12, 0.78)              # cab
    m.wedge(0.25, 0.5, -0.46, 0.46, 0.55, 0.8, 0.72, "glass")
    wheels(m, [-0.38, -0.22, 0.38], 0.5, radius_z=0.2, length=0.1)
    return m


def bus():
    m = Mesh()
    m.box(-0.5, 0.5, -0.5, 0.5, 0.1, 0.55)
    m.box(-0.5, 0.5, -0.49, 0.49, 0.55, 0.85, "glass")    # window band
    m.box(-0.5, 0.5, -0.5, 0.5, 0.85, 1.0)                 # roof
    wheels(m, [-0.3, 0.35], 0.5, radius_z=0.17, length=0.08)
    return m


def cyclist():
    m = Mesh()
    m.box(-0.45, -0.25, -0.1, 0.1, 0.0, 0.38, "dark")      # rear wheel
    m.box(0.25, 0.45, -0.1, 0.1, 0.0, 0.38, "dark")        # front wheel
    m.box(-0.3, 0.3, -0.06, 0.06, 0.3, 0.42, "dark")       # frame
    m.box(-0.15, 0.08, -0.35, 0.35, 0.42, 0.8)             # rider's body
    m.box(-0.06, 0.12, -0.2, 0.2, 0.8, 1.0)                # head
    return m


def pedestrian():
    m = Mesh()
    m.box(-0.2, 0.2, -0.35, -0.05, 0.0, 0.48, "dark")      # legs
    m.box(-0.2, 0.2, 0.05, 0.35, 0.0, 0.48, "dark")
    m.box(-0.3, 0.3, -0.5, 0.5, 0.45, 0.85)                # torso
    m.box(-0.22, 0.22, -0.25, 0.25, 0.85, 1.0)             # head
    return m


def main():
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "agents.mtl"), "w") as f:
        f.write("# materials of the gwdebug agent meshes; the viewer multiplies Kd by the class colour\n")
        f.write("newmtl body\nKd 1.0 1.0 1.0\n\nnewmtl glass\nKd 0.32 0.36 0.42\n\nnewmtl dark\nKd 0.22 0.22 0.24\n")
    for name, fn in [("car", car), ("truck", truck), ("bus", bus), ("cyclist", cyclist),
                     ("pedestrian", pedestrian)]:
        fn().write(name)
    print("wrote", os.path.normpath(OUT))


if __name__ == "__main__":
    main()
