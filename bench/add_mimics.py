#!/usr/bin/env python3
"""add_mimics.py: a URDF with mimic joints, from one without (for the compile-time and speed runs).

  add_mimics.py IN.urdf OUT.urdf [--every 4] [--seed 1]

Every `every`-th movable joint (document order) whose parent link is moved by a movable joint
becomes a mimic of that joint: <mimic joint="PARENT" multiplier="m" offset="0.05"/> with m
drawn uniformly from [-1.5, -0.05] or [0.05, 1.5] (seeded). A mimic of a mimic is not made, so
the result has no chains of mimics (the MimicJoint tests cover those). What precedes the root
element (the generator's comment) is kept, and a comment in it says how the file was made.
"""
import argparse
import random
import sys
import xml.etree.ElementTree as ET

MOVABLE = {"revolute", "continuous", "prismatic"}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("input")
    ap.add_argument("output")
    ap.add_argument("--every", type=int, default=4)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    if args.every < 1:
        sys.exit("add_mimics.py: --every must be at least 1")
    rng = random.Random(args.seed)
    try:
        tree = ET.parse(args.input, parser=ET.XMLParser(target=ET.TreeBuilder(insert_comments=True)))
    except (OSError, ET.ParseError) as e:
        sys.exit(f"add_mimics.py: {args.input}: {e}")
    robot = tree.getroot()
    joints = robot.findall("joint")
    moving_joint_of = {}  # child link -> the movable joint that moves it
    for j in joints:
        if j.get("type") in MOVABLE:
            moving_joint_of[j.find("child").get("link")] = j
    eligible, made = 0, 0
    mimics = set()
    for j in joints:
        if j.get("type") not in MOVABLE or j.find("mimic") is not None:
            continue
        parent = moving_joint_of.get(j.find("parent").get("link"))
        if parent is None or parent.get("name") in mimics:
            continue
        eligible += 1
        if eligible % args.every:
            continue
        m = rng.uniform(0.05, 1.5) * rng.choice((-1.0, 1.0))
        ET.SubElement(j, "mimic", {"joint": parent.get("name"), "multiplier": f"{m:.3f}", "offset": "0.05"})
        mimics.add(j.get("name"))
        made += 1
    robot.insert(0, ET.Comment(f" add_mimics.py --every {args.every} --seed {args.seed}: {made} mimic joints "))
    ET.indent(tree)
    # what precedes the root (the declaration, the generator's comment) as the input has it
    with open(args.input, encoding="utf-8") as f:
        text = f.read()
    prologue = text[: text.find("<robot")]
    with open(args.output, "w", encoding="utf-8") as f:
        f.write(prologue + ET.tostring(robot, encoding="unicode") + "\n")
    print(f"add_mimics.py: {made} mimic joints of {sum(1 for j in joints if j.get('type') in MOVABLE)} movable",
          file=sys.stderr)


if __name__ == "__main__":
    main()
