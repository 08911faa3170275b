#!/usr/bin/env python3
"""The speed benchmark (issue 14): `kcvt remesh --no-eval` against geogram's vorpalite, side by
side in the same run, medians of 3, with κCVT's per-stage breakdown and the peak RSS of both.

Cases (defaults):
  - the Toy Elk (../shared/data/meshes/toy_elk_vmas.off) at N = 2000 and 8000;
  - the 10 largest usable meshes of Debian's libcgal-demo corpus at N = 1000 (usable as in
    Benchmarks/corpus: `kcvt eval M M` reads it, manifold, orientable, >= 200 triangles;
    only the largest --candidates files by size are classified);
  - with --big, bunny00 Loop-subdivided twice (1.2M faces, made here in pure Python) at
    N = 100000 (minutes per run: off by default).

Every case runs --reps times (default 3), kcvt and vorpalite alternately:
  kcvt       `kcvt remesh M -n N -o OUT.off --no-eval --json --threads 0` (all cores)
  geogram    `vorpalite M OUT.obj pts=N remesh:anisotropy=0` (OpenMP, all cores)
under /usr/bin/time (whole-process wall time, peak RSS). results.md gives the medians and the
ratios against the issue's targets, results.json every run. Standard library only. With
--with-eval, kcvt runs without --no-eval (for a kcvt that has no such option) and its
QualitySeconds is reported and subtracted in the "without metrics" column.

  python3 Benchmarks/speed/run_speed.py                 # ~10 min on 2 busy cores
  python3 Benchmarks/speed/run_speed.py --cases elk --reps 1 --out /tmp/speed-quick
"""
import argparse
import datetime
import json
import os
import platform
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from common import (REPO, TARBALL, cpu_model, default_tool, default_vorpalite,  # noqa: E402
                    extract, failure_reason, git_commit, last_json, require_executables,
                    run_tool, safe, select)

STAGES = [("LFSSeconds", "lfs"), ("CurvatureSeconds", "curvature"),
          ("SegmentationSeconds", "segmentation"), ("CandidatesSeconds", "seg: candidates"),
          ("IncompatibilitySeconds", "seg: incompatibility"), ("MergingSeconds", "seg: merging"),
          ("CVTSeconds", "CVT"), ("StitchSeconds", "stitch"), ("DualSeconds", "dual"),
          ("DualRefinementSeconds", "dual: refinement"), ("FitSeconds", "fit"),
          ("AimAttempts", "attempts"), ("AimSeconds", "re-runs"),
          ("QualitySeconds", "metrics"), ("PipelineSeconds", "pipeline")]
ELK = "toy_elk_vmas.off"


def shared_meshes():
    d = REPO
    while os.path.dirname(d) != d:
        p = os.path.join(os.path.dirname(d), "shared", "data", "meshes")
        if os.path.isdir(p):
            return p
        d = os.path.dirname(d)
    return os.path.join(os.path.dirname(REPO), "shared", "data", "meshes")


# ---------------------------------------------------------------- the 1.2M-face input

def read_off(path):
    with open(path) as f:
        words = f.read().split()
    if words[0] != "OFF":
        raise ValueError("%s: not a plain OFF file" % path)
    nv, nf = int(words[1]), int(words[2])
    pos = 4
    pts = [tuple(float(x) for x in words[pos + 3 * i:pos + 3 * i + 3]) for i in range(nv)]
    pos += 3 * nv
    faces = []
    for _ in range(nf):
        n = int(words[pos])
        if n != 3:
            raise ValueError("%s: a face with %d corners" % (path, n))
        faces.append((int(words[pos + 1]), int(words[pos + 2]), int(words[pos + 3])))
        pos += 4
    return pts, faces


def loop_subdivide(pts, faces):
    """One step of Loop subdivision (Warren's weights; boundary edges: midpoints, boundary
    vertices: 3/4 v + 1/8 of their two boundary neighbours)."""
    edge_faces = {}
    for f, (a, b, c) in enumerate(faces):
        for u, v, w in ((a, b, c), (b, c, a), (c, a, b)):
            edge_faces.setdefault((min(u, v), max(u, v)), []).append(w)
    nbrs = [set() for _ in pts]
    boundary = [[] for _ in pts]
    edge_id = {}
    new_pts = []
    for (u, v), opp in edge_faces.items():
        nbrs[u].add(v)
        nbrs[v].add(u)
        pu, pv = pts[u], pts[v]
        if len(opp) == 2:
            pa, pb = pts[opp[0]], pts[opp[1]]
            p = tuple(0.375 * (pu[i] + pv[i]) + 0.125 * (pa[i] + pb[i]) for i in range(3))
        else:
            boundary[u].append(v)
            boundary[v].append(u)
            p = tuple(0.5 * (pu[i] + pv[i]) for i in range(3))
        edge_id[(u, v)] = len(pts) + len(new_pts)
        new_pts.append(p)
    moved = []
    for v, p in enumerate(pts):
        if len(boundary[v]) == 2:
            a, b = pts[boundary[v][0]], pts[boundary[v][1]]
            moved.append(tuple(0.75 * p[i] + 0.125 * (a[i] + b[i]) for i in range(3)))
            continue
        n = len(nbrs[v])
        if n == 0 or boundary[v]:
            moved.append(p)
            continue
        beta = 3.0 / 16 if n == 3 else 3.0 / (8 * n)
        s = [sum(pts[w][i] for w in nbrs[v]) for i in range(3)]
        moved.append(tuple((1 - n * beta) * p[i] + beta * s[i] for i in range(3)))
    out = []
    for a, b, c in faces:
        ab, bc, ca = (edge_id[(min(x, y), max(x, y))] for x, y in ((a, b), (b, c), (c, a)))
        out += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return moved + new_pts, out


def big_input(args, corpus):
    path = os.path.join(args.work, "bunny00_loop2.off")
    if os.path.exists(path):
        return path
    print("making %s (bunny00 Loop-subdivided twice; a few minutes)" % path, flush=True)
    pts, faces = read_off(os.path.join(corpus, "bunny00.off"))
    for _ in range(2):
        pts, faces = loop_subdivide(pts, faces)
    tmp = path + ".partial"
    with open(tmp, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(pts), len(faces)))
        f.writelines("%.17g %.17g %.17g\n" % p for p in pts)
        f.writelines("3 %d %d %d\n" % t for t in faces)
    os.replace(tmp, path)
    return path


# ---------------------------------------------------------------- runs

def run_kcvt(args, case, rep, method="kcvt"):
    """kcvt remesh (method "kcvt"), or the --baseline kcvt with its metrics on ("baseline")."""
    out = os.path.join(args.work, "runs", "%s_%d_%s_%d.off" % (safe(case["Name"]), case["N"],
                                                               method, rep))
    baseline = method == "baseline"
    cmd = [args.baseline if baseline else args.kcvt, "remesh", case["Path"], "-n",
           str(case["N"]), "-o", out, "--json", "--threads", "0"] + (
               [] if args.with_eval or baseline else ["--no-eval"])
    res = run_tool(cmd, args.timeout)
    row = {"Method": method, "Rep": rep, "Command": " ".join(cmd), "WallSeconds": res["wall"],
           "MaxRSSKB": res["max_rss_kb"], "Reason": failure_reason(res, args.timeout, "kcvt")}
    tool = last_json(res["stdout"]) or {}
    row["Stages"] = {k: tool[k] for k, _ in STAGES if k in tool}
    for k in ("Homeomorphic", "NumberOfSegments", "NumberOfSeeds", "IncompatiblePairs"):
        row[k] = tool.get(k)
    if not row["Reason"] and not tool:
        row["Reason"] = "kcvt printed no JSON"
    return row


def run_geogram(args, case, rep):
    out = os.path.join(args.work, "runs", "%s_%d_geogram_%d.obj" % (safe(case["Name"]), case["N"],
                                                                    rep))
    cmd = [args.vorpalite, case["PeerInput"], out, "pts=%d" % case["N"], "remesh:anisotropy=0"]
    res = run_tool(cmd, args.timeout)
    reason = failure_reason(res, args.timeout, "vorpalite")
    if not reason and not os.path.exists(out):
        reason = "vorpalite wrote no file"
    return {"Method": "geogram", "Rep": rep, "Command": " ".join(cmd), "WallSeconds": res["wall"],
            "MaxRSSKB": res["max_rss_kb"], "Reason": reason}


def median(rows, get):
    vals = [get(r) for r in rows if not r["Reason"] and get(r) is not None]
    return statistics.median(vals) if vals else None


def run_baseline(args, case, rep):
    return run_kcvt(args, case, rep, "baseline")


def summarize(case):
    s = {}
    for meth in ("kcvt", "geogram", "baseline"):
        rows = [r for r in case["Runs"] if r["Method"] == meth]
        s[meth] = {"WallSeconds": median(rows, lambda r: r["WallSeconds"]),
                   "MaxRSSMB": median(rows, lambda r: r["MaxRSSKB"] and r["MaxRSSKB"] / 1024.0),
                   "Failed": sum(1 for r in rows if r["Reason"]),
                   "Reasons": sorted({r["Reason"] for r in rows if r["Reason"]})}
    for meth in ("kcvt", "baseline"):
        k = [r for r in case["Runs"] if r["Method"] == meth]
        s[meth]["Stages"] = {key: median(k, lambda r, key=key: r["Stages"].get(key))
                             for key, _ in STAGES}
        q = s[meth]["Stages"].get("QualitySeconds")
        w = s[meth]["WallSeconds"]
        s[meth]["WallWithoutMetrics"] = None if w is None else w - (q or 0.0)
        s[meth]["Homeomorphic"] = [r["Homeomorphic"] for r in k]
        s[meth]["NumberOfSegments"] = k[0]["NumberOfSegments"] if k else None
    g = s["geogram"]["WallSeconds"]
    w = s["kcvt"]["WallWithoutMetrics"]
    s["Ratio"] = (w / g) if (g and w is not None) else None
    return s


# ---------------------------------------------------------------- report

def fmt(v, digits=2):
    return "-" if v is None else "%.*f" % (digits, v)


def write_report(args, env, cases):
    md = ["# Speed: `kcvt remesh --no-eval` against geogram's vorpalite", "",
          "Generated by `Benchmarks/speed/run_speed.py` (see README.md). Medians of %d runs, "
          "kcvt and vorpalite alternately, both on all cores." % args.reps, "",
          "- date: %s; whole run %s" % (env["Started"], env["Elapsed"]),
          "- machine: %s, nproc = %d (%s, Python %s); load average %s at the start, %s at the "
          "end (the machine is shared: times are indicative, compare the two columns of one "
          "row)" % (env["CPU"], os.cpu_count() or 0, platform.platform(),
                    platform.python_version(), env["LoadStart"], env["LoadEnd"]),
          "- repository HEAD at run time: %s" % env["Commit"],
          "- kcvt: `%s remesh M -n N -o OUT.off --json --threads 0%s`; geogram: `%s M OUT.obj "
          "pts=N remesh:anisotropy=0`" % (args.kcvt, "" if args.with_eval else " --no-eval",
                                          args.vorpalite)] + (
              ["- note: " + args.note] if args.note else []) + [""]
    md += ["## Wall time and peak memory", "",
           "s: whole-process wall time (/usr/bin/time), MB: peak RSS. *ratio*: κCVT (without "
           "its metrics when they ran) / geogram; the issue's target is at most 1.0.", "",
           "| mesh | F in | N | κCVT s | geogram s | ratio | κCVT MB | geogram MB | segments "
           "| homeomorphic (κCVT, per run) |" + (" baseline s | baseline MB |" if args.baseline
                                                 else ""),
           "|---|---|---|---|---|---|---|---|---|---|" + ("---|---|" if args.baseline else "")]
    for c in cases:
        s = c["Summary"]
        md.append("| %s | %d | %d | %s | %s | %s | %s | %s | %s | %s |" % (
            c["Name"], c["Faces"], c["N"], fmt(s["kcvt"]["WallWithoutMetrics"]),
            fmt(s["geogram"]["WallSeconds"]), fmt(s["Ratio"]), fmt(s["kcvt"]["MaxRSSMB"], 0),
            fmt(s["geogram"]["MaxRSSMB"], 0), s["kcvt"]["NumberOfSegments"],
            " ".join(str(h) for h in s["kcvt"]["Homeomorphic"])) + (
                " %s | %s |" % (fmt(s["baseline"]["WallWithoutMetrics"]),
                                fmt(s["baseline"]["MaxRSSMB"], 0)) if args.baseline else ""))
    md += [""]
    if args.baseline:
        md += ["*baseline*: `%s` (with its metrics on; their QualitySeconds is subtracted), run "
               "alternately with the others." % args.baseline, ""]
    corpus = [c for c in cases if c["Group"] == "corpus"]
    if corpus:
        ks = sum(c["Summary"]["kcvt"]["WallWithoutMetrics"] or 0 for c in corpus)
        gs = sum(c["Summary"]["geogram"]["WallSeconds"] or 0 for c in corpus)
        md += ["The %d corpus meshes at N = 1000: κCVT %.1f s, geogram %.1f s in all, ratio %s "
               "(target: at most 1.0)." % (len(corpus), ks, gs, fmt(ks / gs if gs else None)),
               ""]
    md += ["## κCVT per stage (medians, s)", "",
           "The stages' own timers (`--json`); *seg:* rows are parts of the segmentation.", "",
           "| mesh | N | " + " | ".join(label for _, label in STAGES) + " |",
           "|---|---|" + "---|" * len(STAGES)]
    for c in cases:
        for meth in ("kcvt", "baseline") if args.baseline else ("kcvt",):
            st = c["Summary"][meth]["Stages"]
            md.append("| %s%s | %d | %s |" % (
                c["Name"], " (baseline)" if meth == "baseline" else "", c["N"],
                " | ".join(fmt(st.get(k)) for k, _ in STAGES)))
    failed = [(c, r) for c in cases for r in c["Runs"] if r["Reason"]]
    if failed:
        md += ["", "## Failed runs", ""] + ["- %s N = %d, %s run %d: %s" % (
            c["Name"], c["N"], r["Method"], r["Rep"], r["Reason"]) for c, r in failed]
    with open(os.path.join(args.out, "results.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump({"Environment": env, "Cases": cases}, f, indent=1, sort_keys=True)


# ---------------------------------------------------------------- main

def corpus_cases(args):
    folder = extract(args.data, args.work)
    files = sorted((f for f in os.listdir(folder) if os.path.isfile(os.path.join(folder, f))),
                   key=lambda f: -os.path.getsize(os.path.join(folder, f)))
    stems = {os.path.splitext(f)[0] for f in files[:args.candidates]}
    sel = argparse.Namespace(kcvt=args.kcvt, threads=0, timeout=args.timeout, work=args.work,
                             reuse=True, meshes=stems)
    usable, _ = select(sel, folder)
    usable.sort(key=lambda e: -e["Input"]["Faces"])
    return [{"Name": e["Mesh"], "Group": "corpus", "Path": e["Path"], "PeerInput": e["PeerInput"],
             "Faces": e["Input"]["Faces"], "N": args.corpus_n} for e in usable[:args.largest]]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--kcvt", default=default_tool("kcvt"))
    ap.add_argument("--vorpalite", default=default_vorpalite())
    ap.add_argument("--meshes", default=shared_meshes(), help="folder of toy_elk_vmas.off")
    ap.add_argument("--data", default=TARBALL, help="the libcgal-demo data tarball")
    ap.add_argument("--work", default="/tmp/kcvt-speed", help="scratch folder (outputs, corpus)")
    ap.add_argument("--out", default=HERE, help="where results.md and results.json go")
    ap.add_argument("--cases", default="elk,corpus", help="elk, corpus (comma-separated)")
    ap.add_argument("--elk-n", default="2000,8000", help="sample counts of the Toy Elk")
    ap.add_argument("--corpus-n", type=int, default=1000)
    ap.add_argument("--largest", type=int, default=10, help="how many corpus meshes")
    ap.add_argument("--candidates", type=int, default=25,
                    help="corpus files classified, the largest by size")
    ap.add_argument("--big", action="store_true",
                    help="also bunny00 Loop-subdivided twice (1.2M faces) at N = 100000")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--baseline", default="",
                    help="another kcvt to run alternately (e.g. a build of main), metrics on")
    ap.add_argument("--with-eval", action="store_true",
                    help="run kcvt without --no-eval (its QualitySeconds is subtracted)")
    ap.add_argument("--timeout", type=int, default=1800, help="wall-clock limit per run (s)")
    ap.add_argument("--note", default="", help="a line for the header of results.md")
    args = ap.parse_args()
    require_executables([args.kcvt, args.vorpalite] + ([args.baseline] if args.baseline else []))
    wanted = {c.strip() for c in args.cases.split(",") if c.strip()}
    os.makedirs(os.path.join(args.work, "runs"), exist_ok=True)
    os.makedirs(args.out, exist_ok=True)
    started = datetime.datetime.now(datetime.timezone.utc)
    t0 = time.monotonic()
    env = {"Started": started.strftime("%Y-%m-%d %H:%M UTC"), "Commit": git_commit(),
           "CPU": cpu_model(), "LoadStart": "%.1f" % os.getloadavg()[0],
           "Args": vars(args)}
    cases = []
    if "elk" in wanted:
        elk = os.path.join(args.meshes, ELK)
        if not os.path.exists(elk):
            sys.exit("%s: missing (see --meshes)" % elk)
        faces = read_off(elk)[1]
        cases += [{"Name": "Toy Elk", "Group": "elk", "Path": elk, "PeerInput": elk,
                   "Faces": len(faces), "N": int(n)} for n in args.elk_n.split(",") if n.strip()]
    if "corpus" in wanted or args.big:
        if not os.path.exists(args.data):
            sys.exit("%s: missing (Debian package libcgal-demo; or give --data)" % args.data)
    if "corpus" in wanted:
        cases += corpus_cases(args)
    if args.big:
        big = big_input(args, extract(args.data, args.work))
        cases.append({"Name": "bunny00 Loop x2", "Group": "big", "Path": big, "PeerInput": big,
                      "Faces": 16 * 75408, "N": 100000})
    for c in cases:
        c["Runs"] = []
        for rep in range(1, args.reps + 1):
            for run in (run_kcvt, run_geogram) + ((run_baseline,) if args.baseline else ()):
                r = run(args, c, rep)
                c["Runs"].append(r)
                print("%-22s N %-6d %-8s run %d: %.2f s, %s MB%s" % (
                    c["Name"], c["N"], r["Method"], rep, r["WallSeconds"],
                    fmt(r["MaxRSSKB"] and r["MaxRSSKB"] / 1024.0, 0),
                    (" FAILED: " + r["Reason"]) if r["Reason"] else ""), flush=True)
        c["Summary"] = summarize(c)
        env["Elapsed"] = "%.0f s" % (time.monotonic() - t0)
        env["LoadEnd"] = "%.1f" % os.getloadavg()[0]
        write_report(args, env, [x for x in cases if "Summary" in x])
    print("wrote %s" % os.path.join(args.out, "results.md"), flush=True)


if __name__ == "__main__":
    main()
