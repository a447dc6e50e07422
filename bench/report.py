#!/usr/bin/env python3
"""report.py: bench/results/*.json -> bench/RESULTS.md (ratio tables, scaling, targets).

  report.py --results bench/results --out bench/RESULTS.md [--readme README.md]

With --readme, the block between the README's "<!-- bench-summary:begin -->" and
"<!-- bench-summary:end -->" lines is replaced by the chinup14 speed-up table.

Times are Google Benchmark's per-iteration CPU time (the thread's own CPU clock, so
less disturbed than wall time when other builds share the cores); every cell is the
median over the repetitions, with the coefficient of variation (stdev / mean) of the
repetitions in brackets. ratio = mbgen time / peer time; speed-up = peer / mbgen.
"""
import argparse
import json
import math
import os
import statistics
import subprocess
from collections import defaultdict

QUANTITIES = [("ID", "inverse dynamics tau(q, qd, qdd)"), ("M", "mass matrix M(q)"),
              ("V", "Coriolis/centrifugal V(q, qd)"), ("G", "gravity G(q)"),
              ("FD", "forward dynamics qdd(q, qd, tau)")]
PARTS = [("TRIG/%s/sincos", "sin and cos of every hinge"),
         ("TRIG/%s/eigen_array", "the same with Eigen array sin, cos (no heap)"), ("SOLVE/%s/ldlt", "Eigen::LDLT factor + solve of M"),
         ("SOLVE/%s/llt", "Eigen::LLT factor + solve of M")]
MODELS = ["leg3", "arm3d", "chinup14", "chain2", "chain4", "chain8", "chain16", "chain32", "tree44", "humanoid44"]
PEERS = [("kdl", "KDL"), ("kdl_id_columns", "KDL n x ID"), ("mujoco", "MuJoCo full"),
         ("mujoco_rne", "MuJoCo kin+RNE"), ("rnea", "numeric RNEA")]


def load_bench(path):
    data = json.load(open(path))
    runs = defaultdict(list)
    for b in data["benchmarks"]:
        if b.get("run_type") == "iteration":
            scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
            runs[b.get("run_name", b["name"])].append(b["cpu_time"] * scale)
    return data["context"], {k: (statistics.median(v), cv(v)) for k, v in runs.items()}


def cv(v):
    return statistics.stdev(v) / statistics.mean(v) if len(v) > 1 else float("nan")


def ns(t):
    return "%.0f" % t if t >= 100 else "%.1f" % t


def cell(stat):
    return "%s (%.1f %%)" % (ns(stat[0]), 100 * stat[1])


def machine_line():
    model, cores = "unknown", os.cpu_count()
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            model = line.split(":", 1)[1].strip()
            break
    gxx = subprocess.run(["g++", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    physical = "?"
    for line in open("/proc/cpuinfo"):
        if line.startswith("cpu cores"):
            physical = line.split(":", 1)[1].strip()
            break
    return "%s (/proc/cpuinfo model name), %d logical CPUs, %s cores per package; %s" % (model, cores, physical, gxx)


def ratio_tables(out, times, variant):
    for q, title in QUANTITIES:
        rows = []
        peers = [p for p in PEERS if any("%s/%s/%s" % (q, m, p[0]) in times for m in MODELS)]
        head = "| model | mbgen ns (cv) | " + " | ".join("%s ns (cv) | ratio / speed-up" % p[1] for p in peers) + " |"
        for m in MODELS:
            for impl, label in (("mbgen", ""), ("mbgen_sym", " (params symbolic)"), ("mbgen_sleef", " (SLEEF sin/cos)"),
                                ("mbgen_avx2", " (-mavx2, std::sin/cos: SLEEF's control)"),
                                ("mbgen_tu", " (own translation unit, default flags: control)"),
                                ("mbgen_snap", " (--snap-angles 1e-4)")):
                mine = times.get("%s/%s/%s" % (q, m, impl))
                if not mine:
                    continue
                cells = [m + label, cell(mine)]
                for p, _ in peers:
                    other = times.get("%s/%s/%s" % (q, m, p))
                    cells += [cell(other), "%.3f / %.1fx" % (mine[0] / other[0], other[0] / mine[0])] if other else ["n/a", "n/a"]
                rows.append("| " + " | ".join(cells) + " |")
        if not rows:
            continue
        out.append("\n#### %s: %s (%s)\n" % (q, title, variant))
        out.append(head)
        out.append("|" + "---|" * (2 + 2 * len(peers)))
        out.extend(rows)
    out.append("\n#### Parts of the generated functions' cost, fixed-size Eigen (%s)\n" % variant)
    out.append("| model | mbgen ID ns | " + " | ".join("%s ns (cv)" % p[1] for p in PARTS) + " |")
    out.append("|" + "---|" * (2 + len(PARTS)))
    for m in MODELS:
        if ("ID/%s/mbgen" % m) in times:
            out.append("| %s | %s | " % (m, cell(times["ID/%s/mbgen" % m])) +
                       " | ".join(cell(times[p[0] % m]) if (p[0] % m) in times else "n/a" for p in PARTS) + " |")


def fit_exponent(ns_, ts):
    xs, ys = [math.log(n) for n in ns_], [math.log(t) for t in ts]
    mx, my = statistics.mean(xs), statistics.mean(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def flops(o):
    return o["add"] + o["mul"] + o["div"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--results", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--readme")
    args = ap.parse_args()
    r = args.results
    out = ["# mbgen benchmarks", "", "Written by `scripts/bench` (bench/report.py); do not edit by hand.", ""]
    out.append("Machine: " + machine_line() + ".")
    versions = os.path.join(r, "versions.txt")
    if os.path.exists(versions):
        out.append("Packages: " + "; ".join(l.strip() for l in open(versions) if l.strip()) + ".")
    variants = {}
    for v in ("O2", "O3native"):
        path = os.path.join(r, "peers_%s.json" % v)
        if os.path.exists(path):
            ctx, times = load_bench(path)
            flags = open(os.path.join(r, "flags_%s.txt" % v)).read().strip().replace("\n", "; ")
            load = open(os.path.join(r, "load_%s.txt" % v)).read().strip().replace("\n", " -> ")
            variants[v] = (ctx, times, flags, load)
    out.append("\n" + open(os.path.join(os.path.dirname(__file__), "RESULTS.notes.md")).read().strip() + "\n")
    for v, (ctx, times, flags, load) in variants.items():
        reps = max(1, ctx.get("num_cpus", 0))
        out.append("\n### Peers, build %s\n" % v)
        out.append("Flags: `%s`. Google Benchmark library build type %s, %d CPUs at %s MHz. "
                   "Load average (start -> end): %s." % (flags, ctx.get("library_build_type", "?"), reps,
                                                          ctx.get("mhz_per_cpu", "?"), load))
        ratio_tables(out, times, v)
    scaling(out, r)
    targets(out, r, variants)
    derivatives(out, r)
    compile_functions(out, r)
    open(args.out, "w").write("\n".join(out) + "\n")
    if args.readme:
        readme_summary(args.readme, variants)


def readme_summary(path, variants):
    """The chinup14 speed-ups (peer time / mbgen time) into the README's marked block."""
    begin, end = "<!-- bench-summary:begin -->", "<!-- bench-summary:end -->"
    text = open(path).read()
    if begin not in text or end not in text:
        raise SystemExit("report.py: %s has no %s ... %s block" % (path, begin, end))
    rows = ["", "| chinup14, build | quantity | mbgen ns | vs KDL | vs MuJoCo (full pipeline) | vs mbgen numeric RNEA/CRBA |",
            "|---|---|---|---|---|---|"]
    for v, (_, t, _, _) in variants.items():
        for impl, label in (("mbgen", ""), ("mbgen_sleef", ", SLEEF sin/cos")):
            for q in ("ID", "M", "FD"):
                mine = t.get("%s/chinup14/%s" % (q, impl))
                if not mine:
                    continue
                def speedup(peer):
                    other = t.get("%s/chinup14/%s" % (q, peer))
                    return "%.1fx" % (other[0] / mine[0]) if other else "n/a"
                kdl = speedup("kdl")
                if kdl == "n/a" and ("%s/chinup14/kdl_id_columns" % q) in t:
                    kdl = speedup("kdl_id_columns") + " (n KDL ID calls)"
                rows.append("| %s%s | %s | %s | %s | %s | %s |" % (v, label, q, ns(mine[0]), kdl, speedup("mujoco"), speedup("rnea")))
    rows.append("")
    rows.append("Speed-up = peer time / mbgen time, medians of CPU time in one run of `scripts/bench`; every peer's "
                "result is cross-checked against mbgen's first. Details, all models, noise and generator scaling: "
                "`bench/RESULTS.md`.")
    rows.append("")
    a = text.index(begin) + len(begin)
    b = text.index(end)
    open(path, "w").write(text[:a] + "\n".join(rows) + text[b:])


def scaling(out, r):
    g = json.load(open(os.path.join(r, "gen_scaling.json")))
    out.append("\n### Generator scaling (`mbgen generate`, -O2 build, median of %d runs)\n" % len(g["generate"][0]["wall_s"]))
    out.append("Trees: " + g["trees"] + ". Flops = add + mul + div from the banner; trig counted apart.\n")
    out.append("| model | dof | wall s | CPU s | peak RSS MiB | ID flops | ID flops/dof | ID trig | M flops | M flops / n^2 | V flops | G flops |")
    out.append("|" + "---|" * 12)
    for row in g["generate"]:
        o, n = row["ops"], row["dof"]
        label = row["name"] + (" (symbolic)" if row["params"] == "symbolic" else "")
        out.append("| %s | %d | %.3f | %.3f | %.1f | %d | %.1f | %d | %d | %.2f | %d | %d |" % (
            label, n, statistics.median(row["wall_s"]), statistics.median(row["cpu_s"]),
            max(row["maxrss_kib"]) / 1024, flops(o["inverse_dynamics"]), flops(o["inverse_dynamics"]) / n,
            o["inverse_dynamics"]["trig"], flops(o["mass_matrix"]), flops(o["mass_matrix"]) / n ** 2,
            flops(o["coriolis"]), flops(o["gravity"])))
    out.append("\n| compile (tiny TU instantiating M, V, G, ID with double) | flags | wall s (median) | peak RSS MiB |")
    out.append("|---|---|---|---|")
    for c in g["compile"]:
        out.append("| %s.hpp | `g++ %s` (%s) | %.2f | %.0f |" % (c["model"], c["flags"], c["compiler"],
                                                                   statistics.median(c["wall_s"]), max(c["maxrss_kib"]) / 1024))
    s = json.load(open(os.path.join(r, "sympy_kane.json")))
    chains = [row for row in g["generate"] if row["kind"] == "planar chain"]
    gen = {row["dof"]: statistics.median(row["wall_s"]) for row in chains}
    ip_cpu = {row["dof"]: statistics.median(row["inprocess_cpu_s"]) for row in chains if "inprocess_cpu_s" in row}
    eom_cpu = {row["dof"]: statistics.median(row["eom_inprocess_cpu_s"]) for row in chains if "eom_inprocess_cpu_s" in row}
    version = next((x["sympy"] for x in s if x.get("sympy")), "?")
    out.append("\n### SymPy %s KanesMethod on the same planar chains\n" % version)
    out.append("Both sides are timed inside their process, in CPU time (the cores are shared, as for the peer tables): "
               "SymPy after `import sympy` (frames, points, bodies, `kanes_equations`: the mass matrix and the "
               "forcing vector, no code generation; one run), mbgen after start-up (bench/generate_inprocess.cpp, "
               "median of 7). \"EoM\" is the same equations: load the URDF, derive M and the bias V + G (minus the "
               "forcing) and emit them as C++; the speed-up is SymPy / mbgen EoM. \"all headers\" is everything "
               "`mbgen generate` emits (M, V, G, ID, bias, forward dynamics with its unrolled L^T D L, Kane's a, b, c, "
               "f, every body's kinematics and Jacobians). The whole `mbgen generate` process (start-up, shared "
               "libraries, file writes; wall) is shown for reference.\n")
    out.append("| N | SymPy CPU s | mbgen EoM CPU s | speed-up (EoM) | mbgen all headers CPU s | SymPy / all headers | "
               "whole `mbgen generate` process wall s |")
    out.append("|---|---|---|---|---|---|---|")
    for x in s:
        n = x["n"]
        sc = x.get("cpu_seconds") if x["seconds"] is not None else None
        cells = [str(n), "> %g (stopped)" % x["timeout"] if x["seconds"] is None else ("%.2f" % sc if sc else "?"),
                 f4(eom_cpu.get(n)), "%.0fx" % (sc / eom_cpu[n]) if sc and n in eom_cpu else "",
                 f4(ip_cpu.get(n)), "%.0fx" % (sc / ip_cpu[n]) if sc and n in ip_cpu else "",
                 "%.3f" % gen[n] if n in gen else "?"]
        out.append("| " + " | ".join(cells) + " |")

def f4(v):
    return "%.4f" % v if v is not None else "?"


def targets(out, r, variants):
    g = json.load(open(os.path.join(r, "gen_scaling.json")))
    rows = {(row["name"]): row for row in g["generate"]}
    s = json.load(open(os.path.join(r, "sympy_kane.json")))
    out.append("\n### Targets\n")
    out.append("| target | measured | holds |")
    out.append("|---|---|---|")
    for v, (_, t, _, _) in variants.items():
        def sp(q, peer, m="chinup14"):
            a, b = t.get("%s/%s/mbgen" % (q, m)), t.get("%s/%s/%s" % (q, m, peer))
            return b[0] / a[0] if a and b else None
        for q in ("ID", "M"):
            k = sp(q, "kdl")
            if k is None and q == "M":
                alt = sp("M", "kdl_id_columns")
                out.append("| [%s] chinup14 M >= 10x KDL | KDL 1.5 has no mass matrix for trees (ChainDynParam needs a chain); "
                           "vs n KDL tree-RNE calls: %.1fx | n/a |" % (v, alt))
            else:
                out.append("| [%s] chinup14 %s >= 10x KDL | %.1fx | %s |" % (v, q, k, "yes" if k >= 10 else "**no**"))
            mj = sp(q, "mujoco")
            out.append("| [%s] chinup14 %s >= 3x MuJoCo full pipeline | %.1fx | %s |" % (v, q, mj, "yes" if mj >= 3 else "**no**"))
            rn = sp(q, "rnea")
            out.append("| [%s] chinup14 %s >= 3x numeric RNEA | %s | %s |" % (
                v, q, "%.1fx" % rn if rn else "runtime/mbgen/rnea.hpp not on this branch", ("yes" if rn >= 3 else "**no**") if rn else "pending"))
        for impl, label in (("mbgen", "default headers"), ("mbgen_sleef", "MBGEN_USE_SLEEF")):
            for q in ("ID", "M"):
                mine = t.get("%s/chinup14/%s" % (q, impl))
                peers = [t.get("%s/chinup14/%s" % (q, p)) for p in ("kdl", "kdl_id_columns", "mujoco", "rnea")]
                peers = [p for p in peers if p]
                if not mine or not peers:
                    continue
                worst = min(p[0] / mine[0] for p in peers)
                out.append("| [%s] stretch: chinup14 %s >= 10x every peer (%s) | smallest speed-up %.1fx | %s |" % (
                    v, q, label, worst, "yes" if worst >= 10 else "**no**"))
    # issue 18: large trees against MuJoCo's full pipeline (mj_inverse, CRB + fullM, mj_forward),
    # from their own run of peers_bench (results/peers_large.json)
    large = os.path.join(r, "peers_large.json")
    if os.path.exists(large):
        _, t = load_bench(large)
        flags = open(os.path.join(r, "flags_large.txt")).read().strip()
        load = open(os.path.join(r, "load_large.txt")).read().strip().replace("\n", " -> ")
        for m in ("tree44", "humanoid44"):
            for impl, label in (("mbgen", ""), ("mbgen_snap", " (--snap-angles)"), ("mbgen_sleef", " (MBGEN_USE_SLEEF, -mavx2)"),
                                ("mbgen_avx2", " (-mavx2 without SLEEF: control)"),
                                ("mbgen_tu", " (own translation unit, default flags: control)")):
                for q, goal in (("ID", 10), ("M", 5), ("FD", 5)):
                    a, b = t.get("%s/%s/%s" % (q, m, impl)), t.get("%s/%s/mujoco" % (q, m))
                    if not a or not b:
                        continue
                    x = b[0] / a[0]
                    out.append("| [large] %s%s %s >= %dx MuJoCo full pipeline | %.1fx (%.2f vs %.2f us) | %s |" % (
                        m, label, q, goal, x, a[0] / 1e3, b[0] / 1e3, "yes" if x >= goal else "**no**"))
        out.append("| [large] (the run) | %s; load %s | |" % (flags, load))
    chains = sorted((row for row in g["generate"] if row["kind"] == "planar chain"), key=lambda x: x["dof"])
    worst = max(flops(c["ops"]["inverse_dynamics"]) / c["dof"] for c in chains)
    out.append("| emitted ID <= 40 flops/dof, planar chains | max %.1f (trig not counted) | %s |" % (worst, "yes" if worst <= 40 else "**no**"))
    big = [c for c in chains if c["dof"] >= 16]
    excess = [(flops(c["ops"]["mass_matrix"]) - 2 * c["dof"] ** 2) / c["dof"] for c in big]
    out.append("| M <= 2 n^2 + O(n) ops, planar chains | (M flops - 2 n^2) / n for n = %s: %s | %s |" % (
        ", ".join(str(c["dof"]) for c in big), ", ".join("%.1f" % e for e in excess),
        "yes" if max(excess) <= 1.5 * min(excess) + 10 else "**no** (excess grows faster than n)"))
    c14 = statistics.median(rows["chinup14"]["wall_s"])
    out.append("| generation <= 2 s, chinup14 | %.3f s | %s |" % (c14, "yes" if c14 <= 2 else "**no**"))
    c32 = statistics.median(rows["chain32"]["wall_s"])
    out.append("| generation <= 30 s, 32-link chain | %.3f s | %s |" % (c32, "yes" if c32 <= 30 else "**no**"))
    tail = [c for c in chains if c["dof"] >= 16]
    e = fit_exponent([c["dof"] for c in tail], [statistics.median(c["wall_s"]) for c in tail])
    trees = [row for row in g["generate"] if row["kind"] == "random 3D tree" and row["dof"] >= 16]
    et = fit_exponent([c["dof"] for c in trees], [statistics.median(c["wall_s"]) for c in trees])
    out.append("| generation growth <= quadratic | log-log slope of wall time: chains n = 16..%d: %.2f; 3D trees n = 16..%d: %.2f | %s |" % (
        max(c["dof"] for c in tail), e, max(c["dof"] for c in trees), et, "yes" if max(e, et) <= 2.0 else "**no**"))
    eom_cpu = {c["dof"]: statistics.median(c["eom_inprocess_cpu_s"]) for c in chains if "eom_inprocess_cpu_s" in c}
    ip_cpu = {c["dof"]: statistics.median(c["inprocess_cpu_s"]) for c in chains if "inprocess_cpu_s" in c}
    cpu = [x for x in s if x["seconds"] and x.get("cpu_seconds") and x["n"] >= 6]
    sy = [(x["n"], x["cpu_seconds"] / eom_cpu[x["n"]]) for x in cpu if x["n"] in eom_cpu]
    sa = [(x["n"], x["cpu_seconds"] / ip_cpu[x["n"]]) for x in cpu if x["n"] in ip_cpu]
    if sy:
        out.append("| >= 100x faster than SymPy for N >= 6 (same EoM, in-process CPU time) | %s (all headers: %s) | %s |" % (
            ", ".join("N=%d: %.0fx" % p for p in sy), ", ".join("N=%d: %.0fx" % p for p in sa),
            "yes" if min(p[1] for p in sy) >= 100 else "**no**"))
    comp = statistics.median(g["compile"][0]["wall_s"])
    out.append("| chinup14 header compiles <= 10 s at -O2 | %.2f s | %s |" % (comp, "yes" if comp <= 10 else "**no**"))
    # issue 18: every function of every model measured by compile_functions.py, CPU s where recorded
    rows = []
    for f in sorted(x for x in os.listdir(r) if x.startswith("compile_functions_") and x.endswith(".json")):
        rows += json.load(open(os.path.join(r, f)))["rows"]
    if rows:
        worst = max(rows, key=lambda x: x.get("cpu_s", x["wall_s"]))
        rss = max(rows, key=lambda x: x["rss_mib"])
        ok = worst.get("cpu_s", worst["wall_s"]) <= 20 and rss["rss_mib"] <= 1024
        out.append("| [large] every function of %s compiles <= 20 s and <= 1 GB at -O2 (one per TU) | "
                   "slowest %s %s %.1f s CPU, largest %s %s %.0f MiB | %s |" % (
                       ", ".join(sorted(set(x["model"] for x in rows))), worst["model"], worst["function"],
                       worst.get("cpu_s", worst["wall_s"]), rss["model"], rss["function"], rss["rss_mib"],
                       "yes" if ok else "**no**"))


DERIVATIVE_MODELS = [("chinup14", "chinup14 (14 dof tree)"), ("arm7", "7-dof 3D arm"),
                     ("arm7_iiwa", "vendor-like arm7 (iiwa layout: axes along z, rpy 1.5708)"),
                     ("arm7_iiwa_snap", "vendor-like arm7 (iiwa layout, --snap-angles 1e-4)"),
                     ("chain32", "chain32 (32-dof planar)"), ("tree28", "tree28 (28-dof 3D tree: loop form, no AutoDiff)")]
# how the targets name a model (arm7, the random arm the targets were first judged on, keeps its name)
TARGET_LABELS = {"arm7_iiwa": "vendor-like arm7 (iiwa layout)",
                 "arm7_iiwa_snap": "vendor-like arm7 (iiwa layout, --snap-angles 1e-4)"}
# (model, quantity, limit in ns) of issue 16, on this machine at -O2
DERIVATIVE_TARGETS = [("chinup14", "dID", 1000), ("chinup14", "dFD", 2500), ("arm7", "dID", 1000), ("arm7", "dFD", 2000),
                      ("arm7_iiwa", "dID", 1000), ("arm7_iiwa", "dFD", 2000),
                      ("arm7_iiwa_snap", "dID", 1000), ("arm7_iiwa_snap", "dFD", 2000)]


def compile_functions(out, r):
    """Each emitted function compiled alone (compile_functions.py), against issue 18's 20 s and 1 GB."""
    files = sorted(f for f in os.listdir(r) if f.startswith("compile_functions_") and f.endswith(".json"))
    if not files:
        return
    out.append("\n### Compile time of each emitted function (`bench/compile_functions.py`)\n")
    out.append("One translation unit per function of the default forms (`--derivatives auto`, `--dynamics auto`), "
               "instantiated with double, `g++ -std=c++17 -O2 -c`: wall s, CPU s (user + system, what an idle "
               "machine's wall time would be; the target is judged on it where recorded) and the compiler's peak "
               "RSS; about 2-5 s of each is parsing the whole umbrella header. Target (issue 18): every function "
               "<= 20 s and <= 1 GB.\n")
    for f in files:
        data = json.load(open(os.path.join(r, f)))
        rows = data["rows"]
        for model in dict.fromkeys(row["model"] for row in rows):
            load = ", ".join("%.2f" % x for x in data["load"])
            if "load_start" in data:
                load = "%s at the start, %s at the end" % (", ".join("%.2f" % x for x in data["load_start"]), load)
            out.append("%s (`%s`, load average of the file's run %s):\n" % (model, data["compiler"], load))
            out.append("| function | flops | wall s | CPU s | peak RSS MiB | <= 20 s and <= 1 GB |")
            out.append("|---|---|---|---|---|---|")
            for row in rows:
                if row["model"] != model:
                    continue
                seconds = row.get("cpu_s", row["wall_s"])
                ok = seconds <= 20 and row["rss_mib"] <= 1024
                out.append("| %s | %d | %.2f | %s | %.0f | %s |" % (
                    row["function"], row["flops"], row["wall_s"], "%.2f" % row["cpu_s"] if "cpu_s" in row else "-",
                    row["rss_mib"], "yes" if ok else "**no**"))
            out.append("")


def derivatives(out, r):
    """The derivatives table (derivatives_bench, -O2) and the emitted op counts with their growth."""
    path = os.path.join(r, "derivatives_O2.json")
    if os.path.exists(path):
        ctx, t = load_bench(path)
        flags = open(os.path.join(r, "flags_derivatives_O2.txt")).read().strip().replace("\n", "; ")
        load = open(os.path.join(r, "load_derivatives_O2.txt")).read().strip().replace("\n", " -> ")
        out.append("\n### Derivatives of the dynamics (derivatives_bench, -O2)\n")
        out.append("`bench/derivatives_bench`: d tau / d(q, qd) (\"dID\", both matrices) and d qdd / d(q, qd, tau) "
                   "(\"dFD\", with qdd and M^-1) by (a) the emitted `inverse_dynamics_derivatives` / "
                   "`forward_dynamics_derivatives`, (b) central differences of the emitted `inverse_dynamics` / "
                   "`forward_dynamics` (h = cbrt(eps) (1 + |x_k|), 4 n resp. 6 n calls), (c) forward-mode "
                   "`Eigen::AutoDiffScalar` with fixed-size derivative vectors (2 n resp. 3 n directions, one pass) "
                   "through the same functions, (d) MuJoCo 2.2.2 `mjd_transitionFD` (centered, eps 1e-6: the "
                   "Jacobians of one Euler step, from which d qdd / d(q, qd, tau) follow; one motor per joint for "
                   "ctrl = tau; MuJoCo has no inverse-dynamics derivative in 2.2.2, so no dID entry). Same process, "
                   "16 seeded states cycled, every method cross-checked against the emitted matrices before timing "
                   "(see `results/derivatives_O2.txt`). Cells: median CPU ns of the repetitions (cv); ratio = "
                   "method / emitted.\n")
        out.append("Flags: `%s`. Load average (start -> end): %s.\n" % (flags, load))
        out.append("| model | ID ns | FD ns | dID emitted ns | dID / ID | dID central diff. ns (ratio) | "
                   "dID AutoDiff ns (ratio) | dFD emitted ns | dFD / FD | dFD central diff. ns (ratio) | "
                   "dFD AutoDiff ns (ratio) | dFD MuJoCo mjd_transitionFD ns (ratio) |")
        out.append("|" + "---|" * 12)
        for m, label in DERIVATIVE_MODELS:
            g = lambda k: t.get("%s/%s/%s" % (k.split(":")[0], m, k.split(":")[1]))
            i, f, di, df = g("ID:emitted"), g("FD:emitted"), g("dID:emitted"), g("dFD:emitted")
            if not di:
                continue
            def vs(stat, base):
                return "%s (%.1fx)" % (cell(stat), stat[0] / base[0]) if stat else "n/a"
            out.append("| %s | %s | %s | %s | %.1f | %s | %s | %s | %.1f | %s | %s | %s |" % (
                label, cell(i), cell(f), cell(di), di[0] / i[0], vs(g("dID:central_differences"), di),
                vs(g("dID:autodiff"), di), cell(df), df[0] / f[0], vs(g("dFD:central_differences"), df),
                vs(g("dFD:autodiff"), df), vs(g("dFD:mujoco_transitionFD"), df)))
        out.append("\n| target (issue 16, -O2) | measured | holds |")
        out.append("|---|---|---|")
        for m, q, limit in DERIVATIVE_TARGETS:
            mine = t.get("%s/%s/emitted" % (q, m))
            if mine:
                out.append("| %s %s <= %.1f us | %.3f us | %s |" % (TARGET_LABELS.get(m, m), q, limit / 1000, mine[0] / 1000,
                                                                  "yes" if mine[0] <= limit else "**no**"))
        for m, _ in DERIVATIVE_MODELS:
            for q in ("dID", "dFD"):
                mine = t.get("%s/%s/emitted" % (q, m))
                fd, ad = t.get("%s/%s/central_differences" % (q, m)), t.get("%s/%s/autodiff" % (q, m))
                if mine and fd:
                    out.append("| %s %s >= 10x faster than central differences | %.1fx | %s |" % (
                        TARGET_LABELS.get(m, m), q, fd[0] / mine[0], "yes" if fd[0] >= 10 * mine[0] else "**no**"))
                if mine and ad:
                    out.append("| %s %s >= 5x faster than AutoDiff | %.1fx | %s |" % (
                        TARGET_LABELS.get(m, m), q, ad[0] / mine[0], "yes" if ad[0] >= 5 * mine[0] else "**no**"))
    path = os.path.join(r, "derivative_ops.json")
    if not os.path.exists(path):
        return
    d = json.load(open(path))
    fns = [("inverse_dynamics", "ID"), ("forward_dynamics", "FD"), ("inverse_dynamics_derivatives", "dID"),
           ("forward_dynamics_derivatives", "dFD"), ("regressor", "Y")]
    out.append("\n### Emitted operation counts of the derivatives (`bench/derivative_ops.py`)\n")
    out.append("Flops = add + mul + div from the header banner (trig apart: the sin and cos of the hinges, shared by "
               "all functions). Planar chains as the benchmarks' (`make_chain_urdf`), 3D chains from "
               "`random-urdf.py --seed N --dof N` without prismatic or fixed joints (general axes). For N above "
               "20 dof on chains the forward dynamics (and its derivatives) are loops, counted for the tree.\n")
    out.append("| model | dof | " + " | ".join("%s flops" % l for _, l in fns) + " | trig | dID / ID | dFD / FD |")
    out.append("|" + "---|" * (len(fns) + 5))
    for row in d["rows"]:
        o = row["ops"]
        out.append("| %s | %d | %s | %d | %.1f | %.1f |" % (
            row["name"], row["dof"], " | ".join(str(flops(o[f])) for f, _ in fns), o["inverse_dynamics"]["trig"],
            flops(o["inverse_dynamics_derivatives"]) / flops(o["inverse_dynamics"]),
            flops(o["forward_dynamics_derivatives"]) / flops(o["forward_dynamics"])))
    out.append("\nGrowth: log-log slope of flops against N over N = %s.\n" % ", ".join(str(n) for n in d["sizes"]))
    out.append("| family | " + " | ".join(l for _, l in fns) + " |")
    out.append("|" + "---|" * (len(fns) + 1))
    for kind in ("planar chain", "random 3D chain"):
        rows = sorted((x for x in d["rows"] if x["kind"] == kind), key=lambda x: x["dof"])
        out.append("| %s | %s |" % (kind, " | ".join("%.2f" % fit_exponent([x["dof"] for x in rows],
                                                                           [flops(x["ops"][f]) for x in rows])
                                                     for f, _ in fns)))


if __name__ == "__main__":
    main()
