#!/usr/bin/env python3
"""derivative_ops.py: emitted operation counts of the dynamics and their derivatives, and their growth.

  derivative_ops.py --generator BUILD/mbgen-generator --make-chain BUILD/bench/make_chain_urdf
                    --source SRC --work DIR --out RESULTS.json

Runs `mbgen-generator generate` on chinup14, the benchmarks' 7-dof 3D arm
(bench/models/arm7.urdf), the vendor-like arm with the KUKA LBR iiwa 14's layout
(bench/models/arm7_iiwa.urdf, as given and with --snap-angles 1e-4), planar chains (bench/make_chain_urdf, as the benchmarks' chain32)
and random 3D serial chains with general axes (shared/tools/random-urdf.py --seed N --dof N,
no prismatic or fixed joints) of N = 8, 16, 32, and records the operation counts of
inverse_dynamics, forward_dynamics, inverse_dynamics_derivatives,
forward_dynamics_derivatives and regressor from the umbrella header's banner.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

RANDOM_URDF = "/work/shared/tools/random-urdf.py"
SIZES = [8, 16, 32]
FUNCTIONS = ["inverse_dynamics", "forward_dynamics", "inverse_dynamics_derivatives", "forward_dynamics_derivatives",
             "regressor"]
OPS = re.compile(r"^//\s+(\w+): (\d+) add, (\d+) mul, (\d+) div, (\d+) trig, (\d+) sqrt$")


def op_counts(header):
    ops = {}
    with open(header) as f:
        for line in f:
            if not line.startswith("//"):
                break
            m = OPS.match(line.strip())
            if m and m.group(1) in FUNCTIONS:
                add, mul, div, trig, sqrt = (int(x) for x in m.groups()[1:])
                ops[m.group(1)] = {"add": add, "mul": mul, "div": div, "trig": trig, "sqrt": sqrt}
    return ops


def generate(args, kind, name, model, dof, options=()):
    out = os.path.join(args.work, "gen")
    subprocess.run([args.generator, "generate", model, "--out", out, "--name", name, "--params", "numeric",
                    "--templates", os.path.join(args.source, "templates")] + list(options),
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    row = {"kind": kind, "name": name, "dof": dof, "ops": op_counts(os.path.join(out, name + ".hpp"))}
    print("derivative_ops: %-10s %2d dof  %s" % (name, dof, " ".join(
        "%s=%d" % (f, row["ops"][f]["add"] + row["ops"][f]["mul"] + row["ops"][f]["div"]) for f in FUNCTIONS)),
        file=sys.stderr)
    return row


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--generator", required=True)
    ap.add_argument("--make-chain", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(os.path.join(args.work, "gen"))
    rows = [generate(args, "chinup14", "chinup14", os.path.join(args.source, "models", "chinup14.yaml"), 14),
            generate(args, "7-dof 3D arm", "arm7", os.path.join(args.source, "bench", "models", "arm7.urdf"), 7)]
    iiwa = os.path.join(args.source, "bench", "models", "arm7_iiwa.urdf")
    rows.append(generate(args, "vendor-like 7-dof arm", "arm7_iiwa", iiwa, 7))
    rows.append(generate(args, "vendor-like 7-dof arm", "arm7_iiwa_snap", iiwa, 7, ["--snap-angles", "1e-4"]))
    for n in SIZES:
        urdf = os.path.join(args.work, "chain%d.urdf" % n)
        subprocess.run([args.make_chain, str(n), urdf], check=True)
        rows.append(generate(args, "planar chain", "chain%d" % n, urdf, n))
    for n in SIZES:
        urdf = os.path.join(args.work, "chain3d%d.urdf" % n)
        subprocess.run([sys.executable, RANDOM_URDF, "--seed", str(n), "--dof", str(n), "--prismatic-fraction", "0",
                        "--fixed-fraction", "0", "--states", "0", "--out", urdf], check=True)
        rows.append(generate(args, "random 3D chain", "chain3d%d" % n, urdf, n))
    json.dump({"sizes": SIZES, "rows": rows}, open(args.out, "w"), indent=1)


if __name__ == "__main__":
    main()
