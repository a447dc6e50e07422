#!/usr/bin/env python3
"""gen_scaling.py: generator scaling of `mbgen generate` and compile time of its output.

  gen_scaling.py --mbgen BUILD/mbgen --make-chain BUILD/bench/make_chain_urdf
                 --inprocess BUILD/bench/generate_inprocess
                 --source SRC --work DIR --out RESULTS.json [--reps 3]

For each model (planar chains N = 2..128, random 3D trees from
/work/shared/tools/random-urdf.py, chinup14 numeric and symbolic) it runs
`mbgen generate` REPS times, each as its own child process, and records wall time,
user + system CPU time and peak resident memory (ru_maxrss of that child, from
os.wait4), and the emitted operation counts parsed from the banner's
"Operation counts" lines. For the planar chains it also times the same work inside one
process (bench/generate_inprocess.cpp: load, derive, CSE, emit in memory; no process start,
library loading or file writes), and, with --eom, only what SymPy's KanesMethod forms
(M and the bias V + G, derived and emitted as one C++ body): the SymPy comparison uses both. It then times `g++ -O2 -c` of a tiny translation unit that
instantiates the four functions of chinup14 (and of chain32) with double.
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

RANDOM_URDF = "/work/shared/tools/random-urdf.py"
CHAINS = [2, 3, 4, 6, 8, 10, 12, 16, 20, 24, 32, 48, 64]  # mbgen generate takes at most 64 dof
TREES = [4, 8, 16, 32, 64]
INPROCESS_MAX = 32  # chains timed in-process too (for the SymPy table)
INPROCESS_REPS = 7
OPS = re.compile(r"^//\s+(\w+): (\d+) add, (\d+) mul, (\d+) div, (\d+) trig, (\d+) sqrt$")


def run_child(cmd):
    """Wall seconds, CPU seconds and peak RSS (KiB) of one child process."""
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    err = proc.stderr.read().decode()
    proc.stderr.close()
    if proc.returncode != 0:
        sys.exit("gen_scaling: %s failed:\n%s" % (" ".join(cmd), err))
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss


def op_counts(header):
    ops = {}
    with open(header) as f:
        for line in f:
            if not line.startswith("//"):
                break
            m = OPS.match(line.strip())
            if m:
                add, mul, div, trig, sqrt = (int(x) for x in m.groups()[1:])
                ops[m.group(1)] = {"add": add, "mul": mul, "div": div, "trig": trig, "sqrt": sqrt}
    return ops


def measure(args, kind, name, model, dof, params="numeric"):
    out = os.path.join(args.work, "gen")
    cmd = [args.mbgen, "generate", model, "--out", out, "--name", name, "--params", params]
    runs = [run_child(cmd) for _ in range(args.reps)]
    row = {"kind": kind, "name": name, "dof": dof, "params": params,
           "wall_s": [r[0] for r in runs], "cpu_s": [r[1] for r in runs], "maxrss_kib": [r[2] for r in runs],
           "ops": op_counts(os.path.join(out, name + ".hpp"))}
    print("gen_scaling: %-14s %3d dof  %.3f s  %6d KiB" % (name, dof, statistics.median(row["wall_s"]),
                                                          max(row["maxrss_kib"])), file=sys.stderr)
    return row


def compile_time(args, include_dir, model, reps):
    tu = os.path.join(args.work, "compile_%s.cpp" % model)
    with open(tu, "w") as f:
        f.write('#include "%s.hpp"\n' % model)
        f.write("namespace m = mbgen::models::%s;\n" % model)
        f.write("using V = Eigen::Matrix<double, m::kDof, 1>;\n")
        f.write("using B = Eigen::MatrixBase<V>;\n")
        f.write("template Eigen::Matrix<double, m::kDof, m::kDof> m::mass_matrix<V>(const B&);\n")
        f.write("template V m::coriolis<V, V>(const B&, const B&);\n")
        f.write("template V m::gravity<V>(const B&);\n")
        f.write("template V m::inverse_dynamics<V, V, V>(const B&, const B&, const B&);\n")
    cmd = ["g++", "-std=c++17", "-O2", "-I", include_dir, "-I", "/usr/include/eigen3", "-c", tu,
           "-o", os.path.join(args.work, "compile_%s.o" % model)]
    runs = [run_child(cmd) for _ in range(reps)]
    return {"model": model, "flags": "-std=c++17 -O2", "compiler": compiler_version(),
            "wall_s": [r[0] for r in runs], "cpu_s": [r[1] for r in runs], "maxrss_kib": [r[2] for r in runs]}


def compiler_version():
    return subprocess.run(["g++", "--version"], capture_output=True, text=True).stdout.splitlines()[0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mbgen", required=True)
    ap.add_argument("--make-chain", required=True)
    ap.add_argument("--inprocess", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--reps", type=int, default=3)
    args = ap.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(os.path.join(args.work, "gen"))
    rows = []
    for n in CHAINS:
        urdf = os.path.join(args.work, "chain%d.urdf" % n)
        subprocess.run([args.make_chain, str(n), urdf], check=True)
        row = measure(args, "planar chain", "chain%d" % n, urdf, n)
        if n <= INPROCESS_MAX:
            out = subprocess.run([args.inprocess, urdf, str(INPROCESS_REPS)], check=True, capture_output=True, text=True)
            timing = json.loads(out.stdout)
            row["inprocess_s"], row["inprocess_cpu_s"] = timing["seconds"], timing["cpu_seconds"]
            out = subprocess.run([args.inprocess, urdf, str(INPROCESS_REPS), "--eom"], check=True, capture_output=True,
                                 text=True)
            timing = json.loads(out.stdout)
            row["eom_inprocess_s"], row["eom_inprocess_cpu_s"] = timing["seconds"], timing["cpu_seconds"]
            print("gen_scaling: %-14s %3d dof  %.4f s in-process (%.4f s CPU)" % (
                row["name"], n, statistics.median(row["inprocess_s"]), statistics.median(row["inprocess_cpu_s"])),
                file=sys.stderr)
        rows.append(row)
    for n in TREES:
        urdf = os.path.join(args.work, "tree%d.urdf" % n)
        subprocess.run([sys.executable, RANDOM_URDF, "--seed", str(n), "--dof", str(n), "--branches", str(n // 4),
                        "--out", urdf, "--states", "1"], check=True, stdout=subprocess.DEVNULL)
        rows.append(measure(args, "random 3D tree", "tree%d" % n, urdf, n))
    chinup = os.path.join(args.source, "models", "chinup14.yaml")
    rows.append(measure(args, "chinup14", "chinup14", chinup, 14))
    rows.append(measure(args, "chinup14", "chinup14_sym", chinup, 14, "symbolic"))
    compiles = [compile_time(args, os.path.join(args.source, "generated"), "chinup14", args.reps),
                compile_time(args, os.path.join(args.work, "gen"), "chain32", args.reps)]
    for c in compiles:
        print("gen_scaling: g++ -O2 %s: %.2f s" % (c["model"], statistics.median(c["wall_s"])), file=sys.stderr)
    with open(args.out, "w") as f:
        json.dump({"generate": rows, "compile": compiles,
                   "trees": "random-urdf.py --seed N --dof N --branches N/4 (3D, 20 % prismatic, 25 % fixed)"},
                  f, indent=1)


if __name__ == "__main__":
    main()
