#!/usr/bin/env python3
"""Writes the scene files of the seed's five test suites (Table 1) to
data/reproduce/: each suite is 15 configurations of one rectangular source
(1 m x 0.6 m, radiance 100 W/(m^2 sr)) and one rectangular receiver. The
paper gives no coordinates; these are chosen so that, as in the paper, the
first and last configurations of each suite are dominated by tails (the
source is far off the receiver, or nearly edge-on to it).

  python3 scripts/make_reproduce_scenes.py      (from the repository root)
"""
import json
import math
import os

OUT = os.path.join(os.path.dirname(__file__), "..", "data", "reproduce")
N = 15


def rect(center, u, v, hu, hv):
    """Counter-clockwise seen from the side u x v points to."""
    c = [center[i] for i in range(3)]
    pts = []
    for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        pts.append([round(c[i] + su * hu * u[i] + sv * hv * v[i], 12) for i in range(3)])
    return pts


def source(center, facing_down=True):
    # Facing -z: counter-clockwise seen from below means u x v = -z.
    return rect(center, (0, 1, 0), (1, 0, 0), 0.3, 0.5) if facing_down else None


def rotated_floor(angle, shift=(0.0, 0.0, 0.0)):
    """A 4 m x 3 m receiver facing +z, rotated by `angle` about the y axis."""
    ca, sa = math.cos(angle), math.sin(angle)
    u = (ca, 0.0, -sa)
    v = (0.0, 1.0, 0.0)
    return rect(shift, u, v, 2.0, 1.5)


def scene(name, lamp, receiver):
    return {
        "isolux": 1,
        "units": "radiometric",
        "surfaces": [
            {"name": "source", "vertices": lamp, "emission": 100.0},
            {"name": "receiver", "vertices": receiver, "reflectance": 0.5},
        ],
    }


def suites():
    t = [k / (N - 1) for k in range(N)]
    # 1: the source moves across a horizontally opposing plane in one direction.
    yield "suite1", [scene("s1", source((-3.5 + 7.0 * x, 0.2, 1.2)), rotated_floor(0.0)) for x in t]
    # 2: it moves in all three directions.
    yield "suite2", [
        scene("s2", source((-3.0 + 6.0 * x, -2.2 + 4.4 * x, 0.5 + 2.0 * x)), rotated_floor(0.0))
        for x in t
    ]
    # 3: a vertical receiver (facing +x, in the plane x = 0) and a horizontal
    # source moving away from it in one direction (never crossing its plane:
    # the source's near edge starts 5 cm in front of the wall).
    wall = rect((0.0, 0.0, 1.5), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), 2.0, 1.5)
    yield "suite3", [scene("s3", source((0.55 + 4.0 * x, 0.3, 2.6)), wall) for x in t]
    # 4: the receiver slowly rotates towards the source (which stands off to
    # the side): from facing away to facing it.
    yield "suite4", [
        scene("s4", source((3.0, 0.2, 1.0)), rotated_floor(-1.2 + 2.4 * x)) for x in t
    ]
    # 5: a rotated plane (30 degrees) moves under the source.
    yield "suite5", [
        scene("s5", source((0.0, 0.2, 1.5)), rotated_floor(math.radians(30), (-4.0 + 8.0 * x, 0.0, 0.0)))
        for x in t
    ]


def main():
    for name, configs in suites():
        folder = os.path.join(OUT, name)
        os.makedirs(folder, exist_ok=True)
        for k, s in enumerate(configs, 1):
            with open(os.path.join(folder, "config%02d.json" % k), "w") as f:
                json.dump(s, f, indent=1)
                f.write("\n")


if __name__ == "__main__":
    main()
