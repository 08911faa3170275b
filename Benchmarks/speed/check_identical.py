#!/usr/bin/env python3
"""Guard for speed work (issue 14): a change must not alter any output byte.

Runs `kcvt remesh M -n N -o OUT.off --no-eval --json --threads T` for a fixed set of meshes,
N in --n and T in --threads, and compares every .off with the one a reference kcvt wrote.

    # once, with a frozen build of the starting point (its libraries beside it):
    python3 Benchmarks/speed/check_identical.py --kcvt /tmp/base/kcvt --out /tmp/ref
    # after each change:
    python3 Benchmarks/speed/check_identical.py --kcvt build/bin/kcvt --out /tmp/new \
        --ref /tmp/ref

The binary's folder goes first on LD_LIBRARY_PATH so that a copied kcvt finds its copied
libraries (kcvt has a RUNPATH, which LD_LIBRARY_PATH overrides). Prints per run the user+sys
CPU seconds (/usr/bin/time) and, with --perf, the `perf stat -e instructions` count; writes
them to OUT/times.json. Exit status 1 when an output differs or a run fails.
"""

import argparse
import concurrent.futures
import filecmp
import json
import os
import pathlib
import re
import subprocess
import sys

CORPUS = "/tmp/cdata/data/meshes"
SHARED = "/work/shared/data/meshes"
MESHES = [
    ("elk", f"{SHARED}/toy_elk_vmas.off"),
    ("man", f"{CORPUS}/man.off"),
    ("camel", f"{CORPUS}/camel.off"),
    ("dragon", f"{CORPUS}/ChineseDragon-10kv.off"),
    ("relephant", f"{CORPUS}/refined_elephant.off"),
    ("armadillo", f"{CORPUS}/armadillo.off"),
    ("bunny", f"{CORPUS}/bunny00.off"),
    ("fandisk", f"{CORPUS}/fandisk.off"),
    ("shark", f"{CORPUS}/mech-holes-shark.off"),
    ("lion", f"{CORPUS}/lion.off"),
    ("cheese", f"{CORPUS}/cheese.off"),
    ("blade", f"{SHARED}/blade_cgal_open.off"),
]


def run_one(kcvt, mesh, n, threads, out, perf):
    off = out / f"{mesh[0]}_{n}_t{threads}.off"
    env = dict(os.environ)
    env["LD_LIBRARY_PATH"] = str(pathlib.Path(kcvt).resolve().parent) + ":" + env.get(
        "LD_LIBRARY_PATH", "")
    cmd = [kcvt, "remesh", mesh[1], "-n", str(n), "-o", str(off), "--no-eval", "--json",
           "--threads", str(threads)]
    timed = ["/usr/bin/time", "-f", "TIME %U %S %e"]
    if perf:
        timed += ["perf", "stat", "-x", ",", "-e", "instructions:u"]
    p = subprocess.run(timed + cmd, env=env, capture_output=True, text=True)
    rec = {"mesh": mesh[0], "n": n, "threads": threads, "rc": p.returncode, "off": str(off)}
    m = re.search(r"TIME ([\d.]+) ([\d.]+) ([\d.]+)", p.stderr)
    if m:
        rec["cpu"] = float(m.group(1)) + float(m.group(2))
        rec["wall"] = float(m.group(3))
    m = re.search(r"^(\d+),,instructions", p.stderr, re.M)
    if m:
        rec["instructions"] = int(m.group(1))
    try:
        rec["json"] = json.loads(p.stdout[p.stdout.index("{"):])
    except ValueError:
        rec["stdout"] = p.stdout[-500:]
        rec["stderr"] = p.stderr[-500:]
    return rec


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kcvt", required=True)
    ap.add_argument("--out", required=True, type=pathlib.Path)
    ap.add_argument("--ref", type=pathlib.Path, help="folder of a reference run to compare")
    ap.add_argument("--n", default="1000,3000")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--meshes", default="", help="comma-separated names (default: all)")
    ap.add_argument("--jobs", type=int, default=2, help="runs at once")
    ap.add_argument("--perf", action="store_true", help="count instructions with perf stat")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    wanted = set(filter(None, a.meshes.split(",")))
    meshes = [m for m in MESHES if not wanted or m[0] in wanted]
    jobs = [(m, int(n), int(t)) for m in meshes for n in a.n.split(",")
            for t in a.threads.split(",")]
    bad = 0
    recs = []
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as ex:
        futs = [ex.submit(run_one, a.kcvt, m, n, t, a.out, a.perf) for m, n, t in jobs]
        for f in futs:
            r = f.result()
            status = "ok" if r["rc"] == 0 else f"FAILED rc={r['rc']}"
            if r["rc"] == 0 and a.ref:
                ref = a.ref / pathlib.Path(r["off"]).name
                same = ref.exists() and filecmp.cmp(ref, r["off"], shallow=False)
                status = "identical" if same else "DIFFERENT"
                if not same:
                    bad += 1
            elif r["rc"] != 0:
                bad += 1
            r["status"] = status
            recs.append(r)
            print(f"{r['mesh']:10s} N={r['n']:5d} T={r['threads']} cpu={r.get('cpu', -1):7.2f}s"
                  f" wall={r.get('wall', -1):6.2f}s instr={r.get('instructions', 0) / 1e9:7.2f}G"
                  f"  {status}", flush=True)
    (a.out / "times.json").write_text(json.dumps(recs, indent=1))
    print(f"{len(recs)} runs, {bad} different or failed; cpu total "
          f"{sum(r.get('cpu', 0) for r in recs):.1f}s")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
