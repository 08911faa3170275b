#!/usr/bin/env python3
"""The feature benchmark (issue 12): how far the remeshers leave the sharp creases of CAD
meshes, measured by one evaluator.

1. The CAD meshes: fandisk, part, pinion, joint, anchor and couplingdown of Debian's
   libcgal-demo data (data/meshes/ of /usr/share/doc/libcgal-dev/data.tar.gz, extracted
   into --work), and the shared casting_vhacd, rocker-arm_vhacd and blade_cgal_open
   (../shared/data/meshes) when present.
2. Each at every N (default 1000 and 3000) through
     kcvt            `kcvt remesh M -n N -o OUT.vtp --threads T --no-eval` (the defaults;
                     --no-eval: the same remesh, measured below like the others)
     geogram         `vorpalite M OUT.obj pts=N remesh:anisotropy=0`, OMP_NUM_THREADS=T
     cgal            `cgal_isotropic_peer M N OUT.off` (nothing protected)
     cgal-protected  `cgal_isotropic_peer M N OUT.off --protect-sharp A` (the sharp edges
                     at A degrees as edge_is_constrained_map)
3. Measures every output with `kcvt eval M OUT --json --feature-angle A` and writes
   results.md (Homeomorphic, V, H_mean, Q_min, FeatureDistance_mean/max per mesh, N and
   method, then the medians) and results.json (every value).

Standard library only. The remeshes and one JSON per run stay in --work (--reuse takes a
run whose command has not changed from there). Example (see README.md):

  python3 Benchmarks/features/run_features.py --kcvt /tmp/features-frozen/bin/kcvt \\
      --peer /tmp/features-frozen/bin/cgal_isotropic_peer
"""
import argparse
import datetime
import json
import os
import shutil
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from common import (TARBALL, cpu_model, default_tool, default_vorpalite,  # noqa: E402
                    extract, git_commit, last_json, measure, off_needs_conversion,
                    require_executables, run_remesher, run_tool, safe)

METHODS = ["kcvt", "geogram", "cgal", "cgal-protected"]
LABEL = {"kcvt": "κCVT", "geogram": "geogram", "cgal": "CGAL isotropic",
         "cgal-protected": "CGAL protected"}
EXT = {"kcvt": ".vtp", "geogram": ".obj", "cgal": ".off", "cgal-protected": ".off"}
CGAL_MESHES = ["fandisk", "part", "pinion", "joint", "anchor", "couplingdown"]
SHARED_MESHES = {"casting": "casting_vhacd.off", "rocker-arm": "rocker-arm_vhacd.off",
                 "blade": "blade_cgal_open.off"}


def shared_folder():
    """../shared/data/meshes beside the repository or a folder above it (worktrees)."""
    d = os.path.dirname(HERE)
    while os.path.dirname(d) != d:
        d = os.path.dirname(d)
        p = os.path.join(d, "shared", "data", "meshes")
        if os.path.isdir(p):
            return p
    return None


def meshes(args):
    folder = extract(args.data, args.work)
    found = [(name, os.path.join(folder, name + ".off")) for name in CGAL_MESHES]
    shared = args.shared or shared_folder()
    for name, f in SHARED_MESHES.items():
        if shared and os.path.exists(os.path.join(shared, f)):
            found.append((name, os.path.join(shared, f)))
    if args.meshes:
        found = [m for m in found if m[0] in args.meshes]
    out = []
    inputs = os.path.join(args.work, "inputs")
    os.makedirs(inputs, exist_ok=True)
    for name, path in found:
        peer_input = path  # the peers read plain triangle OFF
        if off_needs_conversion(path):
            peer_input = os.path.join(inputs, safe(name) + ".off")
            if not (args.reuse and os.path.exists(peer_input)):
                run_tool([args.kcvt, "convert", path, peer_input], args.timeout)
        out.append({"Mesh": name, "Path": path, "PeerInput": peer_input})
    return out


def command(args, mesh, n, method, out):
    if method == "kcvt":
        return [args.kcvt, "remesh", mesh["Path"], "-n", str(n), "-o", out, "--threads",
                str(args.threads), "--no-eval", "--json"], None
    if method == "geogram":
        return [args.vorpalite, mesh["PeerInput"], out, "pts=%d" % n,
                "remesh:anisotropy=0"], dict(os.environ, OMP_NUM_THREADS=str(args.threads))
    extra = ["--protect-sharp", str(args.feature_angle)] if method == "cgal-protected" else []
    return [args.peer, mesh["PeerInput"], str(n), out] + extra, None


def run_case(args, mesh, n, method):
    folder = os.path.join(args.work, "runs", str(n), method)
    os.makedirs(folder, exist_ok=True)
    out = os.path.join(folder, safe(mesh["Mesh"]) + EXT[method])
    cache = os.path.join(folder, safe(mesh["Mesh"]) + ".json")
    cmd, env = command(args, mesh, n, method, out)
    eval_extra = ["--feature-angle", str(args.feature_angle)]
    if args.reuse and os.path.exists(cache):
        with open(cache) as f:
            row = json.load(f)
        if row.get("Command") == " ".join(cmd) and row.get("EvalOptions") == eval_extra:
            return row
    row = {"Mesh": mesh["Mesh"], "N": n, "Method": method, "Command": " ".join(cmd),
           "EvalOptions": eval_extra, "Output": out, "Status": "ok", "Reason": "",
           "Metrics": None, "Tool": None}
    res, reason = run_remesher(cmd, out, args.timeout, env)
    row.update({"WallSeconds": res["wall"], "Tool": last_json(res["stdout"])})
    if not reason:
        row["Metrics"], reason, row["EvalWallSeconds"] = measure(
            args.kcvt, mesh["Path"], out, args.timeout, args.threads, eval_extra)
    if reason:
        row.update({"Status": "failed", "Reason": reason, "StderrTail": res["stderr"][-800:]})
    with open(cache, "w") as f:
        json.dump(row, f)
    print("%-12s N=%-5d %-15s %s %.1f s" % (mesh["Mesh"], n, method, row["Status"],
                                           res["wall"]), flush=True)
    return row


# ---------------------------------------------------------------- the report

def fmt(v, scale=1.0, digits=3):
    return "—" if v is None else ("%.*f" % (digits, v * scale))


def row_line(r):
    m = r["Metrics"]
    if not m:
        return "| %s | %s | failed: %s | | | | | |" % (r["Mesh"], LABEL[r["Method"]],
                                                       r["Reason"][:80].replace("|", "/"))
    return "| %s | %s | %s | %d | %s | %s | %s | %s |" % (
        r["Mesh"], LABEL[r["Method"]], "yes" if m.get("Homeomorphic") else "**no**",
        m.get("Vertices", 0), fmt(m.get("H_mean"), 1e3), fmt(m.get("Q_min"), 1, 2),
        fmt(m.get("FeatureDistance_mean"), 1e3, 2), fmt(m.get("FeatureDistance_max"), 1e3, 2))


def medians(rows, n, methods):
    """Median FeatureDistance_mean and H_mean per method over the meshes every method
    measured at this N."""
    got = {}
    for r in rows:
        if r["N"] == n and r["Metrics"]:
            got.setdefault(r["Mesh"], {})[r["Method"]] = r["Metrics"]
    common = [mesh for mesh, by in got.items() if all(m in by for m in methods)]
    lines = ["", "Medians over the %d meshes every method measured (×1e3 of the diagonal):"
             % len(common), "", "| method | FeatureDistance_mean | FeatureDistance_max | "
             "H_mean | Q_min |", "|---|---|---|---|---|"]
    for method in methods:
        if not common:
            break
        vals = [got[mesh][method] for mesh in common]

        def med(key):
            return statistics.median(v.get(key, 0) for v in vals)
        lines.append("| %s | %s | %s | %s | %s |" % (
            LABEL[method], fmt(med("FeatureDistance_mean"), 1e3, 2),
            fmt(med("FeatureDistance_max"), 1e3, 2), fmt(med("H_mean"), 1e3),
            fmt(med("Q_min"), 1, 2)))
    return lines


def write_report(args, meshes_used, rows):
    methods = [m for m in METHODS if m in args.methods]
    lines = ["# Feature benchmark: distance from the sharp creases to the remesh", "",
             "Generated by `Benchmarks/features/run_features.py` on %s (commit %s, %s, %d "
             "threads; kcvt `%s`). Feature edges: dihedral angle deviation above %g°." % (
                 datetime.date.today().isoformat(), git_commit(), cpu_model(), args.threads,
                 args.kcvt, args.feature_angle), "",
             "H_mean and FeatureDistance_* ×1e3 of the reference's bounding-box diagonal; "
             "FeatureDistance_mean is length-weighted along the reference's sharp edges "
             "(DESIGN §21.2).", "",
             "Reference sharp edges (`FeatureEdges`): " + ", ".join(
                 "%s %s" % (m["Mesh"], feature_edges(rows, m["Mesh"])) for m in meshes_used)]
    for n in args.n:
        lines += ["", "## N = %d" % n, "",
                  "| mesh | method | Homeomorphic | V | H_mean | Q_min | FeatureDistance_mean"
                  " | FeatureDistance_max |", "|---|---|---|---|---|---|---|---|"]
        for mesh in meshes_used:
            for method in methods:
                lines += [row_line(r) for r in rows
                          if r["N"] == n and r["Mesh"] == mesh["Mesh"] and r["Method"] == method]
        lines += medians(rows, n, methods)
    with open(os.path.join(args.out, "results.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump({"feature_angle": args.feature_angle, "threads": args.threads,
                   "rows": rows}, f, indent=1, sort_keys=True)


PICTURE_MESHES = ("fandisk", "part")


def render_pictures(args, rows):
    """images/NAME_N.png per mesh of PICTURE_MESHES at the first N: the four remeshes side by
    side (Benchmarks/table1/render_panels.py, one camera; non-manifold faces red)."""
    n = args.n[0]
    renderer = os.path.join(HERE, "..", "table1", "render_panels.py")
    images = os.path.join(args.out, "images")
    for mesh in PICTURE_MESHES:
        panels = []
        for method in METHODS:
            r = next((x for x in rows if x["N"] == n and x["Mesh"] == mesh and
                      x["Method"] == method and x["Metrics"]), None)
            if r is None:
                continue
            path = r["Output"]
            if path.endswith(".obj"):  # geogram: the panels read .off and .vtp
                off = path[:-4] + ".off"
                run_tool([args.kcvt, "convert", path, off], args.timeout)
                path = off
            m = r["Metrics"]
            panels += [path, "%s: V %d, Q_min %.2f\nfeature distance %.2f e-3" % (
                LABEL[method].replace("κ", "kappa-"), m.get("Vertices", 0), m.get("Q_min", 0),
                1e3 * m.get("FeatureDistance_mean", 0))]
        if not panels:
            continue
        os.makedirs(images, exist_ok=True)
        png = os.path.join(images, "%s_%d.png" % (mesh, n))
        cmd = [args.vtk_python, renderer, png, "1600x450", "30", "25", "1.0"] + panels
        if not os.environ.get("DISPLAY"):
            if not shutil.which("xvfb-run"):
                print("  (no DISPLAY and no xvfb-run: no picture)")
                return
            cmd = ["xvfb-run", "-a"] + cmd
        res = run_tool(cmd, args.timeout)
        print("  picture %s: %s" % (png, "ok" if os.path.exists(png) else res["stderr"][-300:]),
              flush=True)


def feature_edges(rows, mesh):
    for r in rows:
        if r["Mesh"] == mesh and r["Metrics"] and "FeatureEdges" in r["Metrics"]:
            return "%d" % r["Metrics"]["FeatureEdges"]
    return "?"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--kcvt", default=default_tool("kcvt"))
    ap.add_argument("--peer", default=default_tool("cgal_isotropic_peer"))
    ap.add_argument("--vorpalite", default=default_vorpalite())
    ap.add_argument("--data", default=TARBALL, help="the libcgal-demo data tarball")
    ap.add_argument("--shared", default=None, help="the shared meshes folder")
    ap.add_argument("--work", default="/tmp/kcvt-features", help="scratch folder")
    ap.add_argument("--out", default=HERE, help="where results.md and results.json go")
    ap.add_argument("--n", default="1000,3000", help="sample counts, comma-separated")
    ap.add_argument("--methods", default=",".join(METHODS))
    ap.add_argument("--meshes", default="", help="names, comma-separated (default: all)")
    ap.add_argument("--feature-angle", type=float, default=40.0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--timeout", type=int, default=600, help="per run, seconds")
    ap.add_argument("--reuse", action="store_true", help="reuse runs cached in --work")
    ap.add_argument("--vtk-python", default="/usr/bin/python3",
                    help="a Python with VTK's modules, for the pictures")
    ap.add_argument("--no-pictures", action="store_true")
    args = ap.parse_args()
    args.n = [int(x) for x in args.n.split(",") if x]
    args.methods = [m for m in args.methods.split(",") if m]
    args.meshes = set(m for m in args.meshes.split(",") if m)
    unknown = [m for m in args.methods if m not in METHODS]
    if unknown:
        raise SystemExit("unknown methods: " + ", ".join(unknown))
    require_executables([args.kcvt] + ([args.peer] if {"cgal", "cgal-protected"} &
                                       set(args.methods) else []) +
                        ([args.vorpalite] if "geogram" in args.methods else []))
    os.makedirs(args.work, exist_ok=True)
    used = meshes(args)
    rows = []
    for n in args.n:
        for mesh in used:
            for method in args.methods:
                rows.append(run_case(args, mesh, n, method))
                write_report(args, used, rows)
    if not args.no_pictures:
        render_pictures(args, rows)


if __name__ == "__main__":
    main()
