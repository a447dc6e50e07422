#!/usr/bin/env python3
"""sympy_kane.py: time SymPy's KanesMethod on the planar chains of the benchmarks.

  sympy_kane.py N              one chain: prints {"n": N, "seconds": WALL, "cpu_seconds": CPU,
                               "sympy": VERSION}
  sympy_kane.py --sweep OUT.json [--limit SECONDS] [--max N]
                               N = 2, 3, 4, 6, 8, 10, 12, 16, ... each in a fresh process,
                               stopping after the first N that exceeds the limit (default 60 s)

The chain is bench/chain_model.cpp's: link k (1-based) of length 0.3 + 0.01 k along +x,
mass 1 + 0.05 k, CoM at mid-length, principal inertias (core, rod + core, rod + core) with
rod = m l^2 / 12 and core = 1e-3 m, hinges about +y, gravity -9.81 along -z, numeric
parameters (as `mbgen generate --params numeric`). Timed: building the frames, points and
bodies and KanesMethod.kanes_equations (which forms the mass matrix and forcing vector).
Not timed and not done: code generation (mbgen's figure includes CSE and emission).
"""
import json
import subprocess
import sys
import time


def kane_chain(n):
    import sympy as sp
    from sympy.physics import mechanics as me

    q = me.dynamicsymbols("q1:%d" % (n + 1))
    u = me.dynamicsymbols("u1:%d" % (n + 1))
    frame_n = me.ReferenceFrame("N")
    origin = me.Point("O")
    origin.set_vel(frame_n, 0)
    bodies, loads = [], []
    parent_frame, joint, prev_length = frame_n, origin, 0.0
    for k in range(1, n + 1):
        length, mass = 0.3 + 0.01 * k, 1.0 + 0.05 * k
        rod, core = mass * length * length / 12.0, 1e-3 * mass
        frame = parent_frame.orientnew("A%d" % k, "Axis", [q[k - 1], parent_frame.y])
        frame.set_ang_vel(parent_frame, u[k - 1] * parent_frame.y)
        previous = joint
        joint = previous.locatenew("P%d" % k, prev_length * parent_frame.x)
        if k == 1:
            joint.set_vel(frame_n, 0)
        else:
            joint.v2pt_theory(previous, frame_n, parent_frame)
        com = joint.locatenew("C%d" % k, 0.5 * length * frame.x)
        com.v2pt_theory(joint, frame_n, frame)
        inertia = me.inertia(frame, core, rod + core, rod + core)
        bodies.append(me.RigidBody("B%d" % k, com, frame, sp.Float(mass), (inertia, com)))
        loads.append((com, -9.81 * mass * frame_n.z))
        parent_frame, prev_length = frame, length
    kd = [q[i].diff() - u[i] for i in range(n)]
    kane = me.KanesMethod(frame_n, q_ind=q, u_ind=u, kd_eqs=kd)
    kane.kanes_equations(bodies, loads)
    return kane.mass_matrix, kane.forcing


def one(n):
    import sympy
    import sympy.physics.mechanics  # noqa: F401  (import time is not derivation time)
    start, cpu = time.perf_counter(), time.process_time()
    kane_chain(n)
    print(json.dumps({"n": n, "seconds": time.perf_counter() - start, "cpu_seconds": time.process_time() - cpu,
                      "sympy": sympy.__version__}))


def sweep(out, limit, max_n):
    rows = []
    n_values = [2, 3, 4, 6, 8, 10, 12, 16, 20, 24, 32]
    for n in [v for v in n_values if v <= max_n]:
        try:
            r = subprocess.run([sys.executable, __file__, str(n)], capture_output=True, text=True,
                               timeout=limit, check=True)
            rows.append(json.loads(r.stdout))
            print("sympy KanesMethod N=%d: %.3f s wall, %.3f s CPU" % (n, rows[-1]["seconds"], rows[-1]["cpu_seconds"]),
                  file=sys.stderr)
        except subprocess.TimeoutExpired:
            rows.append({"n": n, "seconds": None, "timeout": limit})
            print("sympy KanesMethod N=%d: over %g s, stopping" % (n, limit), file=sys.stderr)
            break
    with open(out, "w") as f:
        json.dump(rows, f, indent=1)


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "--sweep":
        args = sys.argv[2:]
        limit = float(args[args.index("--limit") + 1]) if "--limit" in args else 60.0
        max_n = int(args[args.index("--max") + 1]) if "--max" in args else 32
        sweep(args[0], limit, max_n)
    elif len(sys.argv) == 2:
        one(int(sys.argv[1]))
    else:
        sys.exit(__doc__)
