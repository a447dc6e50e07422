#!/usr/bin/env python3
"""make_humanoid_urdf.py: a fixed-base humanoid of 44 dof written as vendors write them.

  make_humanoid_urdf.py --out FILE [--seed S]

The structure of a humanoid with hands (Talos' size): pelvis (the fixed root), two legs of
six joints (hip yaw, roll, pitch, knee, ankle pitch, roll), a torso of two, a neck of two,
two arms of seven (shoulder pitch, roll, yaw, elbow, wrist yaw, pitch, roll) and two hands
of seven finger joints (thumb three, index and middle two each); sensor frames (IMU,
cameras, foot soles) on fixed joints. As in vendor files, every joint axis is a unit
vector along x, y or z of its frame, most joint frames are only translated, and the few
rotated ones (the thumbs, the cameras) carry rpy angles rounded to five digits, 1.5708
for pi/2, which `--snap-angles` rounds back. Links have CAD-like inertias: masses and
sizes of a 1.6 m robot scaled by a seeded random factor, CoM offsets in all three axes
and small products of inertia (a valid tensor: the principal moments satisfy the
triangle inequality). bench/peers_bench times it against MuJoCo next to the random
3D tree of the same size (bench/models/tree44.urdf), whose axes and frames are general.
"""
import argparse
import math
import random

HALF_PI = "1.5708"


def inertia_block(rng, mass, size):
    """A CAD-like inertia of a box of `size` (m) and `mass`, slightly rotated."""
    a, b, c = size
    ixx = mass * (b * b + c * c) / 12.0
    iyy = mass * (a * a + c * c) / 12.0
    izz = mass * (a * a + b * b) / 12.0
    # a small rotation of the principal axes: products a few per cent of the moments
    th = [rng.uniform(-0.15, 0.15) for _ in range(3)]
    cx, sx, cy, sy, cz, sz = (math.cos(th[0]), math.sin(th[0]), math.cos(th[1]), math.sin(th[1]),
                              math.cos(th[2]), math.sin(th[2]))
    r = [[cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx],
         [sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx],
         [-sy, cy * sx, cy * cx]]
    d = [ixx, iyy, izz]
    i = [[sum(r[p][k] * d[k] * r[q][k] for k in range(3)) for q in range(3)] for p in range(3)]
    com = [rng.uniform(-0.3, 0.3) * s for s in size]
    return mass, com, i


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--seed", type=int, default=44)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    links, joints = [], []

    def link(name, mass, size):
        scale = rng.uniform(0.9, 1.1)
        links.append((name, inertia_block(rng, mass * scale, [s * scale for s in size])))

    def joint(name, kind, parent, child, xyz, axis="0 0 1", rpy="0 0 0", limit=(-2.0, 2.0)):
        joints.append((name, kind, parent, child, xyz, rpy, axis, limit))

    link("pelvis", 10.0, (0.25, 0.3, 0.15))
    link("imu_link", 0.05, (0.03, 0.03, 0.01))
    joint("imu_joint", "fixed", "pelvis", "imu_link", "0.02 0 0.05")
    axes = {"x": "1 0 0", "y": "0 1 0", "z": "0 0 1"}
    for side, sign in (("left", 1), ("right", -1)):
        leg = [("hip_yaw", "z", "0 %g -0.08" % (0.09 * sign), (0.1, 0.1, 0.1), 1.5),
               ("hip_roll", "x", "0 0 -0.04", (0.12, 0.1, 0.1), 1.8),
               ("hip_pitch", "y", "0 0 -0.06", (0.14, 0.14, 0.38), 6.0),
               ("knee", "y", "0.02 0 -0.38", (0.12, 0.12, 0.34), 3.5),
               ("ankle_pitch", "y", "-0.01 0 -0.34", (0.08, 0.08, 0.06), 0.8),
               ("ankle_roll", "x", "0 0 -0.03", (0.22, 0.12, 0.05), 1.3)]
        parent = "pelvis"
        for name, ax, xyz, size, mass in leg:
            child = "%s_%s_link" % (side, name)
            link(child, mass, size)
            joint("%s_%s" % (side, name), "revolute", parent, child, xyz, axes[ax])
            parent = child
        link("%s_sole_link" % side, 0.01, (0.01, 0.01, 0.01))
        joint("%s_sole_joint" % side, "fixed", parent, "%s_sole_link" % side, "0.03 0 -0.05")
    torso = [("torso_yaw", "z", "0 0 0.12", (0.15, 0.2, 0.1), 3.0),
             ("torso_pitch", "y", "0 0 0.08", (0.25, 0.32, 0.4), 15.0)]
    parent = "pelvis"
    for name, ax, xyz, size, mass in torso:
        link(name + "_link", mass, size)
        joint(name, "revolute", parent, name + "_link", xyz, axes[ax])
        parent = name + "_link"
    chest = parent
    link("neck_yaw_link", 0.6, (0.06, 0.06, 0.08))
    joint("neck_yaw", "revolute", chest, "neck_yaw_link", "0 0 0.42", axes["z"])
    link("head_link", 2.5, (0.18, 0.16, 0.2))
    joint("neck_pitch", "revolute", "neck_yaw_link", "head_link", "0 0 0.06", axes["y"])
    link("camera_link", 0.2, (0.04, 0.12, 0.04))
    joint("camera_joint", "fixed", "head_link", "camera_link", "0.08 0 0.06")
    link("camera_optical_frame", 0.001, (0.01, 0.01, 0.01))
    joint("camera_optical_joint", "fixed", "camera_link", "camera_optical_frame", "0 0 0",
          rpy="-%s 0 -%s" % (HALF_PI, HALF_PI))
    for side, sign in (("left", 1), ("right", -1)):
        arm = [("shoulder_pitch", "y", "0 %g 0.3" % (0.2 * sign), (0.1, 0.1, 0.1), 1.4),
               ("shoulder_roll", "x", "0 %g 0" % (0.04 * sign), (0.1, 0.1, 0.12), 1.2),
               ("shoulder_yaw", "z", "0 0 -0.12", (0.08, 0.08, 0.22), 1.6),
               ("elbow", "y", "0.02 0 -0.2", (0.08, 0.08, 0.22), 1.1),
               ("wrist_yaw", "z", "-0.02 0 -0.22", (0.06, 0.06, 0.08), 0.6),
               ("wrist_pitch", "y", "0 0 -0.06", (0.05, 0.05, 0.04), 0.3),
               ("wrist_roll", "x", "0 0 -0.04", (0.08, 0.04, 0.1), 0.5)]
        parent = chest
        for name, ax, xyz, size, mass in arm:
            child = "%s_%s_link" % (side, name)
            link(child, mass, size)
            joint("%s_%s" % (side, name), "revolute", parent, child, xyz, axes[ax])
            parent = child
        palm = parent
        fingers = [("thumb", [("z", "0.02 %g -0.04" % (0.02 * sign)), ("y", "0.02 0 0"), ("y", "0.025 0 0")],
                    "0 0 %s%s" % ("" if sign > 0 else "-", HALF_PI)),
                   ("index", [("y", "0.01 0.015 -0.09"), ("y", "0 0 -0.03")], "0 0 0"),
                   ("middle", [("y", "0.01 -0.015 -0.09"), ("y", "0 0 -0.03")], "0 0 0")]
        for finger, segments, base_rpy in fingers:
            parent = palm
            for k, (ax, xyz) in enumerate(segments):
                child = "%s_%s_%d_link" % (side, finger, k + 1)
                link(child, 0.03, (0.015, 0.015, 0.03))
                joint("%s_%s_%d" % (side, finger, k + 1), "revolute", parent, child, xyz, axes[ax],
                      rpy=base_rpy if k == 0 else "0 0 0", limit=(-0.2, 1.5))
                parent = child
    dof = sum(1 for j in joints if j[1] != "fixed")
    assert dof == 44, dof

    out = ['<?xml version="1.0"?>',
           "<!-- make_humanoid_urdf.py --seed %d: fixed-base humanoid, %d dof, axes along x/y/z, rpy 1.5708 = pi/2 rounded -->"
           % (args.seed, dof),
           '<robot name="humanoid44">']
    for name, (mass, com, i) in links:
        out += ['  <link name="%s">' % name, "    <inertial>",
                '      <origin xyz="%.6g %.6g %.6g" rpy="0 0 0"/>' % tuple(com),
                '      <mass value="%.6g"/>' % mass,
                '      <inertia ixx="%.6g" ixy="%.6g" ixz="%.6g" iyy="%.6g" iyz="%.6g" izz="%.6g"/>'
                % (i[0][0], i[0][1], i[0][2], i[1][1], i[1][2], i[2][2]),
                "    </inertial>", "  </link>"]
    for name, kind, parent, child, xyz, rpy, axis, limit in joints:
        out += ['  <joint name="%s" type="%s">' % (name, kind), '    <origin xyz="%s" rpy="%s"/>' % (xyz, rpy),
                '    <parent link="%s"/>' % parent, '    <child link="%s"/>' % child]
        if kind != "fixed":
            out += ['    <axis xyz="%s"/>' % axis,
                    '    <limit lower="%g" upper="%g" effort="100" velocity="5"/>' % limit]
        out.append("  </joint>")
    out.append("</robot>")
    with open(args.out, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
