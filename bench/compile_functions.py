#!/usr/bin/env python3
"""compile_functions.py: compile time and memory of every emitted function, one at a time.

  compile_functions.py --generator BUILD/mbgen-generator --source SRC --work DIR --out RESULTS.json
                       [--model NAME=FILE ...] [--jobs 1]

For each model (default: a random 3D tree of 64 dof from shared/tools/random-urdf.py, the
largest mbgen generates, and chinup14) it runs `mbgen-generator generate` with its default
forms (--derivatives auto), then for every function the umbrella header's banner lists writes a
translation unit that instantiates that function alone with double and times `g++ -std=c++17
-O2 -c` on it: wall seconds and peak resident memory of the compiler (ru_maxrss of the child,
from os.wait4) and its CPU seconds (user + system: on a loaded machine, what an idle one's wall time
would be). The issue's target: every function <= 20 s and <= 1 GB at -O2 on this machine.
Progress on stderr, results as JSON.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time

RANDOM_URDF = "/work/shared/tools/random-urdf.py"
OPS = re.compile(r"^//\s+(\w+): (\d+) add, (\d+) mul, (\d+) div, (\d+) trig, (\d+) sqrt$")
# the arguments of each emitted function (constraint functions are not generated here)
ARGS = {
    "mass_matrix": "q", "coriolis": "q, qd", "gravity": "q", "inverse_dynamics": "q, qd, qdd", "bias": "q, qd",
    "forward_dynamics": "q, qd, tau", "kane_a": "q", "kane_b": "q, qd", "kane_c": "q, qd", "kane_f": "q",
    "body_poses": "q", "com_positions": "q", "angular_velocities": "q, qd", "com_velocities": "q, qd",
    "angular_accelerations": "q, qd, qdd", "com_accelerations": "q, qd, qdd", "com_jacobians": "q",
    "angular_jacobians": "q", "inverse_dynamics_directional": "q, qd, qdd, dq, dqd",
    "inverse_dynamics_from_parameters": "q, qd, qdd, pi", "inverse_dynamics_derivatives": "q, qd, qdd",
    "forward_dynamics_derivatives": "q, qd, tau", "regressor": "q, qd, qdd", "inertial_parameters": "",
}


def run_child(cmd):
    """Wall seconds, peak RSS (KiB) and CPU seconds (user + system) of one child process;
    raises on failure. On a loaded machine the CPU time is what an idle one's wall time would be."""
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    err = proc.stderr.read().decode()
    if status != 0:
        raise RuntimeError("%s failed:\n%s" % (" ".join(cmd), err[-2000:]))
    return wall, usage.ru_maxrss, usage.ru_utime + usage.ru_stime


def functions(umbrella):
    found = []
    for line in open(umbrella):
        m = OPS.match(line.strip())
        if m:
            found.append((m.group(1), sum(int(m.group(i)) for i in (2, 3, 4))))
    return found


def translation_unit(name, function):
    params = ", ".join("const V& %s" % a for a in ARGS[function].split(", ") if a and a != "pi")
    if "pi" in ARGS[function]:
        params += ", const Eigen::Matrix<double, m::kInertialParameters, 1>& pi"
    return ('#include "%s.hpp"\nnamespace m = mbgen::models::%s;\nusing V = Eigen::Matrix<double, m::kDof, 1>;\n'
            "auto f(%s) { return m::%s(%s); }\n" % (name, name, params, function, ARGS[function]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--generator", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--model", action="append", default=[], help="NAME=FILE (default: tree64 and chinup14)")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    models = [m.split("=", 1) for m in args.model]
    if not models:
        tree = os.path.join(args.work, "tree64.urdf")
        subprocess.run([sys.executable, RANDOM_URDF, "--seed", "7", "--dof", "64", "--branches", "4",
                        "--prismatic-fraction", "0.1", "--states", "0", "--out", tree], check=True,
                       stdout=subprocess.DEVNULL)
        models = [("tree64", tree), ("chinup14", os.path.join(args.source, "models", "chinup14.yaml"))]
    load_start = os.getloadavg()
    compiler = subprocess.run(["g++", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    rows = []
    for name, path in models:
        out = os.path.join(args.work, "gen_" + name)
        shutil.rmtree(out, ignore_errors=True)
        gen_wall, gen_rss, gen_cpu = run_child([args.generator, "generate", path, "--out", out, "--name", name])
        include = os.path.join(out)
        for function, flops in functions(os.path.join(out, name + ".hpp")):
            if function not in ARGS:
                continue
            tu = os.path.join(args.work, "%s_%s.cpp" % (name, function))
            open(tu, "w").write(translation_unit(name, function))
            wall, rss, cpu = run_child(["g++", "-std=c++17", "-O2", "-I", include, "-isystem", "/usr/include/eigen3",
                                   "-c", tu, "-o", os.path.join(args.work, "out.o")])
            rows.append({"model": name, "function": function, "flops": flops, "wall_s": round(wall, 2),
                         "cpu_s": round(cpu, 2), "rss_mib": round(rss / 1024.0, 1)})
            print("compile_functions: %-10s %-34s %8d flops %7.2f s (cpu %.2f s) %7.1f MiB" % (
                name, function, flops, wall, cpu, rss / 1024.0), file=sys.stderr)
        rows.append({"model": name, "function": "(mbgen generate)", "flops": 0, "wall_s": round(gen_wall, 2),
                     "cpu_s": round(gen_cpu, 2), "rss_mib": round(gen_rss / 1024.0, 1)})
    json.dump({"compiler": compiler, "flags": "-std=c++17 -O2", "load_start": load_start, "load": os.getloadavg(),
               "rows": rows},
              open(args.out, "w"), indent=1)


if __name__ == "__main__":
    main()
