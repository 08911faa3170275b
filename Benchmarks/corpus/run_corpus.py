#!/usr/bin/env python3
"""The public-corpus benchmark (issue 11): every usable mesh of Debian's libcgal-demo data
through kCVT, uniform CVT, CGAL isotropic remeshing and geogram, measured by one evaluator.

1. Extracts `data/meshes/` of /usr/share/doc/libcgal-dev/data.tar.gz into --work.
2. Picks the usable meshes with `kcvt eval M M --json`: readable by kcvt, manifold (no
   non-manifold edge or vertex), orientable, and at least 200 triangles. Every other file is
   listed with the reason it was left out.
3. Runs each usable mesh at every N (default 1000 and 3000) through
     kcvt     `kcvt remesh M -n N -o OUT.vtp --threads T --json` (the defaults)
     uniform  the same with `--method uniform` (one CVT, the raw restricted Delaunay
              triangulation)
     cgal     `cgal_isotropic_peer M N OUT.off` (CGAL 5.5 isotropic_remeshing, 5 iterations,
              the edge length tuned by full runs until V is within 2% of N)
     geogram  `vorpalite M OUT.obj pts=N remesh:anisotropy=0` with OMP_NUM_THREADS=T
   and measures every output with `kcvt eval M OUT --json` (the same evaluator for all).
   Every remesh runs under /usr/bin/time (whole-process wall time, peak RSS) with a
   wall-clock timeout; a tool that fails, times out or writes nothing is a row with the
   reason, never a silent skip.
4. Writes results.md (one row per mesh and method, then the summaries), results.json
   (everything) and, for every kCVT result that is not homeomorphic, a 400x300 picture in
   images/ (non-manifold faces red, boundary edges blue; render_failure.py, VTK).

Standard library only; the pictures are drawn by render_failure.py in a separate process
(/usr/bin/python3 with Debian's VTK modules, or pvpython) under xvfb-run -a when there is no
DISPLAY. The remeshed surfaces and one JSON per run stay in --work, never in the
repository. Example (see README.md):

  python3 Benchmarks/corpus/run_corpus.py                      # everything, ~1 h on 2 cores
  python3 Benchmarks/corpus/run_corpus.py --n 1000 --meshes cow,elk --methods kcvt,geogram \\
      --out /tmp/corpus-quick
"""
import argparse
import concurrent.futures
import datetime
import json
import os
import platform
import re
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from common import (MIN_TRIANGLES, TARBALL, cpu_model, default_tool,  # noqa: E402
                    default_vorpalite, extract, git_commit, last_json, measure,
                    failure_reason, require_executables, run_remesher, run_tool,
                    safe, select)

METHODS = ["kcvt", "uniform", "cgal", "geogram"]
LABEL = {"kcvt": "κCVT", "uniform": "uniform CVT", "cgal": "CGAL isotropic",
         "geogram": "geogram"}
V_TOLERANCE = 0.02
Q_MIN, THETA_MIN = 0.30, 15.0
IMAGE_SIZE = "400x300"
# kcvt counters worth showing next to a failure (when the result has them)
KCVT_COUNTERS = ["PieceTopologyMismatches", "OpenHoles", "FallbackHoles", "EmptyPieces",
                 "BowtiesSplit", "LoopSeeds", "RetrySeeds", "MinimumSamples"]


# ---------------------------------------------------------------- one run

def command(args, mesh, n, method, out):
    env = None
    if method in ("kcvt", "uniform"):
        cmd = [args.kcvt, "remesh", mesh["Path"], "-n", str(n), "-o", out, "--threads",
               str(args.threads), "--json"] + (["--method", "uniform"] if method == "uniform"
                                               else [])
    elif method == "cgal":
        cmd = [args.peer, mesh["PeerInput"], str(n), out]
    else:
        cmd = [args.vorpalite, mesh["PeerInput"], out, "pts=%d" % n, "remesh:anisotropy=0"]
        env = dict(os.environ, OMP_NUM_THREADS=str(args.threads))
    return cmd, env


def run_case(args, mesh, n, method):
    folder = os.path.join(args.work, "runs", str(n), method)
    os.makedirs(folder, exist_ok=True)
    ext = {"kcvt": ".vtp", "uniform": ".vtp", "cgal": ".off", "geogram": ".obj"}[method]
    out = os.path.join(folder, safe(mesh["Mesh"]) + ext)
    cache = os.path.join(folder, safe(mesh["Mesh"]) + ".json")
    cmd, env = command(args, mesh, n, method, out)
    if args.reuse and os.path.exists(cache):
        with open(cache) as f:
            row = json.load(f)
        if row.get("Command") == " ".join(cmd):
            return row
    row = {"Mesh": mesh["Mesh"], "File": mesh["File"], "N": n, "Method": method,
           "Command": " ".join(cmd), "Output": out, "Status": "ok", "Reason": "",
           "Metrics": None, "Tool": None}
    res, reason = run_remesher(cmd, out, args.timeout, env)
    row.update({"WallSeconds": res["wall"], "MaxRSSKB": res["max_rss_kb"],
                "ExitStatus": res["rc"]})
    if method in ("kcvt", "uniform", "cgal"):
        row["Tool"] = last_json(res["stdout"])
    if method == "geogram":
        row["Tool"] = geogram_log(res["stdout"] + res["stderr"])
    if reason:
        row.update({"Status": "failed", "Reason": reason,
                    "StderrTail": res["stderr"][-1500:]})
    else:
        metrics, ereason, row["EvalWallSeconds"] = measure(args.kcvt, mesh["Path"], out,
                                                           args.timeout, args.threads)
        if metrics is None:
            row.update({"Status": "failed", "Reason": ereason})
        else:
            row["Metrics"] = metrics
            if method in ("kcvt", "uniform") and row["Tool"] and \
                    "Homeomorphic" in row["Tool"] and \
                    row["Tool"]["Homeomorphic"] != metrics.get("Homeomorphic"):
                row["SelfReportDisagrees"] = True
    with open(cache, "w") as f:
        json.dump(row, f)
    return row


def geogram_log(text):
    """What vorpalite's log says it did to the surface: border edges of the input, after its
    pre-processing (hole filling, pre:max_hole_area) and of the result; holes found;
    components removed (pre/post:min_comp_area)."""
    info = {}
    pre, _, post = text.partition("=[remeshing]=")
    sizes = re.findall(r"nb_v:(\d+) nb_e:\d+ nb_f:(\d+) nb_b:(\d+)", pre)
    if sizes:
        info["InputBorderEdges"] = int(sizes[0][2])
        info["PreprocessedBorderEdges"] = int(sizes[-1][2])
    sizes = re.findall(r"nb_v:(\d+) nb_e:\d+ nb_f:(\d+) nb_b:(\d+)", post)
    if sizes:
        info["OutputVertices"], info["OutputFaces"], info["OutputBorderEdges"] = (
            int(sizes[-1][0]), int(sizes[-1][1]), int(sizes[-1][2]))
    found = re.findall(r"Found (\d+) holes", pre)
    if found:
        info["HolesFound"] = sum(int(x) for x in found)
    for part, key in ((pre, "ComponentsRemovedBefore"), (post, "ComponentsRemovedAfter")):
        removed = re.findall(r"Removed (\d+) connected components", part)
        if removed:
            info[key] = sum(int(x) for x in removed)
    return info


# ---------------------------------------------------------------- judging a row

def homeo(r):
    return bool(r["Metrics"] and r["Metrics"].get("Homeomorphic"))


def v_ok(r):
    return homeo(r) and abs(r["Metrics"]["Vertices"] - r["N"]) <= V_TOLERANCE * r["N"]


def q_ok(r):
    m = r["Metrics"]
    return homeo(r) and m["Q_min"] >= Q_MIN and m["theta_min"] >= THETA_MIN


def defects(r):
    """What makes a row not homeomorphic, in words."""
    if r["Status"] != "ok":
        return [r["Reason"]]
    m = r["Metrics"]
    d = []
    if m.get("errors"):
        d.append("%d errors (%d nm edges, %d nm vertices)" % (
            m["errors"], m.get("NonManifoldEdges", 0), m.get("NonManifoldVertices", 0)))
    if not m.get("Orientable", 1):
        d.append("not orientable")
    for key, name in (("Components", "components"), ("BoundaryLoops", "loops"),
                      ("EulerCharacteristic", "χ")):
        if m.get(key) != m.get("Reference" + key):
            d.append("%s %s/%s" % (name, m.get(key), m.get("Reference" + key)))
    return d or ["(Homeomorphic 0 with matching counts)"]


# ---------------------------------------------------------------- report

def fmt(v, digits):
    return "-" if v is None else "%.*f" % (digits, v)


def out_in(m, key):
    a, b = m.get(key), m.get("Reference" + key)
    s = "%s/%s" % (a, b)
    return s if a == b else "**%s**" % s


def row_line(r, inputs):
    m = r["Metrics"]
    faces = inputs[r["Mesh"]]["Input"]["Faces"]
    if m is None:
        return "| %s | %d | %s | **failed** | - | - | - | - | - | - | - | - | %s | %s |" % (
            r["Mesh"], faces, LABEL[r["Method"]], fmt(r.get("WallSeconds"), 2),
            r["Reason"].replace("|", "/")[:160])
    return "| %s | %d | %s | %s | %d | %d | %s | %s | %s | %s | %s | %s | %s | |" % (
        r["Mesh"], faces, LABEL[r["Method"]], "yes" if homeo(r) else "**no**",
        m["Vertices"], m["errors"], out_in(m, "EulerCharacteristic"), out_in(m, "Components"),
        out_in(m, "BoundaryLoops"), fmt(1e3 * m["H_mean"], 3), fmt(m["Q_min"], 3),
        fmt(m["theta_min"], 1), fmt(r.get("WallSeconds"), 2))


def kcvt_seconds_without_metrics(r):
    t = r.get("Tool") or {}
    if r.get("WallSeconds") is None:
        return None
    return r["WallSeconds"] - (t.get("QualitySeconds") or 0.0)


def summary(rows, n, methods, n_meshes):
    lines = ["| N = %d (%d meshes) | results | homeomorphic | homeo, \\|V−N\\| ≤ 2%% | homeo, "
             "Q_min ≥ 0.30, θ_min ≥ 15° | all three | failed runs | total s |" % (n, n_meshes),
             "|---|---|---|---|---|---|---|---|"]
    for meth in methods:
        rs = [r for r in rows if r["Method"] == meth]
        if not rs:
            continue
        total = sum(r.get("WallSeconds") or 0 for r in rs)
        tcell = "%.0f" % total
        if meth == "kcvt" or meth == "uniform":
            tcell += " (%.0f without its own metrics)" % sum(
                kcvt_seconds_without_metrics(r) or 0 for r in rs)
        lines.append("| %s | %d | %d | %d | %d | %d | %d | %s |" % (
            LABEL[meth], sum(1 for r in rs if r["Metrics"]), sum(map(homeo, rs)),
            sum(map(v_ok, rs)), sum(map(q_ok, rs)),
            sum(1 for r in rs if v_ok(r) and q_ok(r)),
            sum(1 for r in rs if r["Status"] != "ok"), tcell))
    return lines


def ratio_lines(by_key, n, methods, inputs):
    pairs = [(a, b) for a, b in (("kcvt", "geogram"), ("uniform", "geogram"), ("cgal", "geogram"),
                                 ("kcvt", "cgal"), ("kcvt", "uniform"))
             if a in methods and b in methods]
    lines = ["| N = %d: H_mean ratio | closed meshes: median (count) | open meshes: median (count)"
             " | all: median (count) |" % n, "|---|---|---|---|"]
    out = {}
    for a, b in pairs:
        cells = []
        for kind in ("closed", "open", "all"):
            rs = []
            for mesh in inputs.values():
                ra, rb = by_key.get((mesh["Mesh"], n, a)), by_key.get((mesh["Mesh"], n, b))
                if not (ra and rb and homeo(ra) and homeo(rb)):
                    continue
                is_open = mesh["Input"].get("BoundaryLoops", 0) > 0
                if kind != "all" and is_open != (kind == "open"):
                    continue
                if rb["Metrics"]["H_mean"] > 0:
                    rs.append(ra["Metrics"]["H_mean"] / rb["Metrics"]["H_mean"])
            med = statistics.median(rs) if rs else None
            out["%s/%s %s" % (a, b, kind)] = {"median": med, "count": len(rs),
                                              "min": min(rs) if rs else None,
                                              "max": max(rs) if rs else None}
            cells.append("%s (%d)" % (fmt(med, 2), len(rs)))
        lines.append("| %s / %s | %s |" % (LABEL[a], LABEL[b], " | ".join(cells)))
    return lines, out


def defect_tally(rows, n, methods):
    kinds = ["no result", "non-manifold", "components differ", "loops: fewer", "loops: more",
             "χ differs"]
    lines = ["| N = %d: why not homeomorphic | %s |" % (n, " | ".join(kinds)),
             "|---|" + "---|" * len(kinds)]
    for meth in methods:
        rs = [r for r in rows if r["Method"] == meth and not homeo(r)]
        c = dict.fromkeys(kinds, 0)
        for r in rs:
            m = r["Metrics"]
            if m is None:
                c["no result"] += 1
                continue
            c["non-manifold"] += bool(m.get("errors"))
            c["components differ"] += m["Components"] != m["ReferenceComponents"]
            c["loops: fewer"] += m["BoundaryLoops"] < m["ReferenceBoundaryLoops"]
            c["loops: more"] += m["BoundaryLoops"] > m["ReferenceBoundaryLoops"]
            c["χ differs"] += m["EulerCharacteristic"] != m["ReferenceEulerCharacteristic"]
        lines.append("| %s (%d) | %s |" % (LABEL[meth], len(rs),
                                            " | ".join(str(c[k]) for k in kinds)))
    return lines


def border_tally(rows, n, methods):
    """Open meshes: results whose border vertices all lie on the input's border
    (BorderVerticesOff of kcvt eval), and the κCVT ones that have some off it."""
    lines = ["| N = %d, open meshes | results | all border vertices on the input's border |"
             " largest BorderDistance_max ×1e3 |" % n, "|---|---|---|---|"]
    for meth in methods:
        rs = [r for r in rows if r["Method"] == meth and r["Metrics"]
              and r["Metrics"].get("ReferenceBoundaryEdges")]
        measured = [r for r in rs if "BorderVerticesOff" in r["Metrics"]]
        if not measured:
            lines.append("| %s | %d | – (measured by an older kcvt eval) | – |" % (LABEL[meth], len(rs)))
            continue
        on = sum(1 for r in measured if r["Metrics"]["BorderVerticesOff"] == 0)
        worst = max(r["Metrics"].get("BorderDistance_max", 0) for r in measured)
        lines.append("| %s | %d | %d | %s |" % (LABEL[meth], len(rs), on, fmt(worst * 1e3, 2)))
    off = ["%s (%d, %s)" % (r["Mesh"], r["Metrics"]["BorderVerticesOff"],
                            fmt(r["Metrics"].get("BorderDistance_max", 0) * 1e3, 2))
           for r in rows if r["Method"] == "kcvt" and r["Metrics"]
           and r["Metrics"].get("BorderVerticesOff")]
    lines += ["", "κCVT results with border vertices off the input's border (count, largest "
              "distance ×1e3): %s." % (", ".join(off) or "none")]
    return lines


def failure_list(rows, n, args):
    lines = []
    for r in rows:
        if r["Method"] != "kcvt" or homeo(r):
            continue
        extra = []
        t = r.get("Tool") or {}
        for k in KCVT_COUNTERS:
            if t.get(k):
                extra.append("%s %s" % (k, t[k]))
        m = r["Metrics"]
        head = "- **%s** (N = %d): %s" % (r["Mesh"], n, "; ".join(defects(r)))
        if m:
            head += "; V %d, %d boundary edges (input %d)" % (
                m["Vertices"], m["BoundaryEdges"], m["ReferenceBoundaryEdges"])
        if extra:
            head += "; " + ", ".join(extra)
        msgs = r.get("StitchMessages") or []
        if msgs:
            head += ". StitchMessages: " + "; ".join(msgs[:3]) + (
                " (+%d more)" % (len(msgs) - 3) if len(msgs) > 3 else "")
        if r.get("Image"):
            head += " [picture](%s)" % os.path.relpath(r["Image"], args.out)
        lines.append(head + ".")
    return lines or ["- none"]


def peer_notes(rows, n, inputs):
    """Facts about the peers' behaviour that matter when reading their counts."""
    notes = []
    geo = [r for r in rows if r["Method"] == "geogram"]
    if geo:
        opened = [r for r in geo if r["Metrics"] and inputs[r["Mesh"]]["Input"]["BoundaryLoops"]]
        filled = [r for r in opened
                  if r["Metrics"]["BoundaryLoops"] < r["Metrics"]["ReferenceBoundaryLoops"]]
        closed_all = [r for r in filled if r["Metrics"]["BoundaryLoops"] == 0]
        lost = [r for r in geo if r["Metrics"] and
                r["Metrics"]["Components"] < r["Metrics"]["ReferenceComponents"]]
        genus = [r for r in geo if r["Metrics"] and not inputs[r["Mesh"]]["Input"]["BoundaryLoops"]
                 and r["Metrics"]["Components"] == r["Metrics"]["ReferenceComponents"]
                 and r["Metrics"]["EulerCharacteristic"]
                 != r["Metrics"]["ReferenceEulerCharacteristic"]]
        cut = [r for r in geo if homeo(r) and (r.get("Tool") or {}).get("ComponentsRemovedAfter")]
        notes.append("- geogram is counted homeomorphic on %d meshes where its post-processing "
                     "removed small components of the remesh (parts of the surface are missing; "
                     "H_max ×1e3 given): %s." % (len(cut), ", ".join(
                         "%s (%d removed, H_max %.0f)" % (
                             r["Mesh"], r["Tool"]["ComponentsRemovedAfter"],
                             1e3 * r["Metrics"]["H_max"]) for r in cut) or "none"))
        failed = [r for r in geo if r["Status"] != "ok"]
        vdev = [r for r in geo if r["Metrics"] and
                abs(r["Metrics"]["Vertices"] - n) > V_TOLERANCE * n]
        notes.append("- geogram filled boundary loops on %d of the %d open meshes it remeshed "
                     "(all loops closed on %d): %s." % (
                         len(filled), len(opened), len(closed_all),
                         ", ".join("%s %d→%d" % (r["Mesh"],
                                                  r["Metrics"]["ReferenceBoundaryLoops"],
                                                  r["Metrics"]["BoundaryLoops"])
                                   for r in filled) or "none"))
        notes.append("- geogram dropped components on %d meshes: %s." % (
            len(lost), ", ".join("%s %d→%d" % (r["Mesh"], r["Metrics"]["ReferenceComponents"],
                                               r["Metrics"]["Components"]) for r in lost)
            or "none"))
        notes.append("- geogram changed χ on %d closed meshes with the right component count "
                     "(handles closed or opened): %s." % (
                         len(genus), ", ".join("%s %d→%d" % (
                             r["Mesh"], r["Metrics"]["ReferenceEulerCharacteristic"],
                             r["Metrics"]["EulerCharacteristic"]) for r in genus) or "none"))
        notes.append("- geogram gave no usable result on %d: %s." % (
            len(failed), "; ".join("%s (%s)" % (r["Mesh"], r["Reason"][:120]) for r in failed)
            or "none"))
        notes.append("- geogram's V is more than 2%% off N on %d results (its repair adds or "
                     "removes vertices): %s." % (len(vdev), ", ".join(
                         "%s %d" % (r["Mesh"], r["Metrics"]["Vertices"]) for r in vdev[:30])
                         + (" ..." if len(vdev) > 30 else "") or "none"))
    cg = [r for r in rows if r["Method"] == "cgal"]
    if cg:
        vdev = [r for r in cg if r["Metrics"] and abs(r["Metrics"]["Vertices"] - n) > V_TOLERANCE * n]
        nh = [r for r in cg if not homeo(r)]
        notes.append("- CGAL isotropic missed |V−N| ≤ 2%% on %d results (the tuning stops "
                     "after 10 runs or when V(L) jumps): %s." % (
                         len(vdev), ", ".join("%s %d" % (r["Mesh"], r["Metrics"]["Vertices"])
                                              for r in vdev[:40])
                         + (" ..." if len(vdev) > 40 else "") or "none"))
        notes.append("- CGAL isotropic not homeomorphic on %d: %s." % (
            len(nh), "; ".join("%s (%s)" % (r["Mesh"], ", ".join(defects(r))[:120])
                               for r in nh) or "none"))
    for meth in ("kcvt", "uniform"):
        dis = [r["Mesh"] for r in rows if r["Method"] == meth and r.get("SelfReportDisagrees")]
        if dis:
            notes.append("- %s: the remesher's own Homeomorphic differs from `kcvt eval` on %s."
                         % (LABEL[meth], ", ".join(dis)))
    return notes


def render_failures(args, rows):
    images = os.path.join(args.out, "images")
    renderer = os.path.join(HERE, "render_failure.py")
    for r in rows:
        if r["Method"] != "kcvt" or homeo(r) or not r["Metrics"]:
            continue
        png = os.path.join(images, "kcvt_%s_%d.png" % (safe(r["Mesh"]), r["N"]))
        m = r["Metrics"]
        label = "%s, N = %d: V %d, errors %d\nchi %d/%d, comp %d/%d, loops %d/%d" % (
            r["Mesh"], r["N"], m["Vertices"], m["errors"], m["EulerCharacteristic"],
            m["ReferenceEulerCharacteristic"], m["Components"], m["ReferenceComponents"],
            m["BoundaryLoops"], m["ReferenceBoundaryLoops"])
        cmd = [args.vtk_python, renderer, png, IMAGE_SIZE, r["Output"], label]
        if not os.environ.get("DISPLAY"):
            cmd = ["xvfb-run", "-a"] + cmd
        os.makedirs(images, exist_ok=True)
        res = run_tool(cmd, args.timeout)
        reason = failure_reason(res, args.timeout, "render_failure.py")
        if reason or not os.path.exists(png):
            print("  picture of %s %d failed: %s" % (r["Mesh"], r["N"], reason), flush=True)
            continue
        r["Image"] = png
        for line in res["stdout"].splitlines():
            if line.startswith("red "):
                r["RedFaces"] = int(line.split()[1])
                if r["RedFaces"] != m["errors"]:
                    print("  warning: %s %d: %d red faces, kcvt eval says %d errors" % (
                        r["Mesh"], r["N"], r["RedFaces"], m["errors"]), flush=True)
            elif line.startswith("messages "):
                r["StitchMessages"] = json.loads(line[len("messages "):])


def write_report(args, env, usable, skipped, rows, done_ns):
    inputs = {m["Mesh"]: m for m in usable}
    by_key = {(r["Mesh"], r["N"], r["Method"]): r for r in rows}
    closed = sum(1 for m in usable if not m["Input"].get("BoundaryLoops"))
    md = ["# Public corpus: κCVT, uniform CVT, CGAL isotropic remeshing and geogram", "",
          "Generated by `Benchmarks/corpus/run_corpus.py` (see README.md). Every output is "
          "measured by `kcvt eval M OUT --json`.", "",
          "- date: %s; whole run %s" % (env["Started"], env["Elapsed"]),
          "- machine: %s, nproc = %d (%s, Python %s); load average %s at the start, %s at "
          "the end (the machine is shared: times are indicative)" % (
              env["CPU"], os.cpu_count() or 0, platform.platform(), platform.python_version(),
              env["LoadStart"], env["LoadEnd"]),
          "- repository HEAD at run time: %s" % env["Commit"],
          "- kcvt: `%s`, `--threads %d`, defaults otherwise; CGAL peer: `%s`; geogram: `%s` "
          "with OMP_NUM_THREADS=%d" % (args.kcvt, args.threads, args.peer, args.vorpalite,
                                       args.threads),
          "- N: %s; methods: %s; per-run timeout %d s; %d job(s) at a time" % (
              ", ".join(map(str, done_ns)), ", ".join(LABEL[m] for m in args.methods),
              args.timeout, args.jobs)] + (["- note: " + args.note] if args.note else []) + [
          "",
          "## The meshes", "",
          "%s, `data/meshes/`: %d files. **%d usable** (%d closed, %d open): `kcvt eval M M "
          "--json` reads the file and reports no non-manifold edge or vertex, Orientable 1 "
          "and at least %d triangles (Faces). Left out:" % (
              args.data, len(usable) + len(skipped), len(usable), closed, len(usable) - closed,
              MIN_TRIANGLES), ""]
    for s in skipped:
        md.append("- %s: %s" % (s["File"], s["Reason"]))
    conv = [m["File"] for m in usable if m["PeerInput"] != m["Path"]]
    md += ["", "The peers (CGAL, geogram) read plain triangle OFF; these %d were handed to them "
           "as the OFF `kcvt convert` writes (comments, colours, polygons or another format; "
           "vorpalite rejects an OFF file that starts with a comment): %s." % (
               len(conv), ", ".join(conv) or "none"), ""]
    everything = {"Environment": env, "Selection": {
        "Rule": "kcvt eval M M --json: readable, NonManifoldEdges = NonManifoldVertices = 0, "
                "Orientable = 1, Faces >= %d" % MIN_TRIANGLES,
        "Usable": [{k: v for k, v in m.items()} for m in usable],
        "Skipped": skipped}, "Runs": rows, "Summary": {}}
    md += ["## Summary", "",
           "*homeomorphic*: manifold, orientable, and the input's components, boundary loops "
           "and Euler characteristic (`Homeomorphic` of `kcvt eval`). *total s*: the sum of "
           "the whole-process wall times of the remeshes (κCVT and uniform CVT include the "
           "metrics `kcvt remesh` computes itself; the figure without them subtracts its "
           "`QualitySeconds`; geogram's include its file I/O and repair; CGAL's all its tuning "
           "runs). The `kcvt eval` runs of the benchmark are not counted.", ""]
    for n in done_ns:
        rs = [r for r in rows if r["N"] == n]
        md += summary(rs, n, args.methods, len(usable)) + [""]
        lines, ratios = ratio_lines(by_key, n, args.methods, inputs)
        md += ["Median H_mean ratio on the meshes where both are homeomorphic:", ""] + lines + [""]
        md += defect_tally(rs, n, args.methods) + [""]
        md += border_tally(rs, n, args.methods) + [""]
        everything["Summary"][str(n)] = {"Ratios": ratios, "Methods": {
            meth: {"Results": sum(1 for r in rs if r["Method"] == meth and r["Metrics"]),
                   "Homeomorphic": sum(homeo(r) for r in rs if r["Method"] == meth),
                   "HomeomorphicVWithin2pc": sum(v_ok(r) for r in rs if r["Method"] == meth),
                   "HomeomorphicQuality": sum(q_ok(r) for r in rs if r["Method"] == meth),
                   "HomeomorphicVAndQuality": sum(v_ok(r) and q_ok(r) for r in rs
                                                  if r["Method"] == meth),
                   "Failed": sum(r["Status"] != "ok" for r in rs if r["Method"] == meth),
                   "TotalWallSeconds": sum(r.get("WallSeconds") or 0 for r in rs
                                           if r["Method"] == meth)}
            for meth in args.methods}}
    for n in done_ns:
        rs = [r for r in rows if r["N"] == n]
        if "kcvt" in args.methods:
            md += ["## κCVT results that are not homeomorphic, N = %d" % n, "",
                   "Defects as result/input; *errors* = faces touching a non-manifold edge or "
                   "vertex (red in the pictures; boundary edges are blue)."
                   "", ""] + failure_list(rs, n, args) + [""]
        notes = peer_notes(rs, n, inputs)
        if notes:
            md += ["## The peers at N = %d" % n, ""] + notes + [""]
    for n in done_ns:
        rs = sorted((r for r in rows if r["N"] == n),
                    key=lambda r: (r["Mesh"].lower(), METHODS.index(r["Method"])))
        md += ["## All results, N = %d" % n, "",
               "χ, components and boundary loops as result/input, in bold where they differ. "
               "H_mean: mean distance input → result over the input's bounding-box diagonal, "
               "×10³. s: whole-process wall time of the remesh.", "",
               "| mesh | F in | method | homeo | V | errors | χ | components | loops | "
               "H_mean ×1e3 | Q_min | θ_min | s | failure |",
               "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        md += [row_line(r, inputs) for r in rs] + [""]
    with open(os.path.join(args.out, "results.md"), "w") as f:
        f.write("\n".join(md))
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump(everything, f, indent=1, sort_keys=True)


# ---------------------------------------------------------------- main

def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--kcvt", default=default_tool("kcvt"))
    ap.add_argument("--peer", default=default_tool("cgal_isotropic_peer"),
                    help="the CGAL isotropic remeshing driver (Benchmarks/cgal_isotropic_peer.cpp)")
    ap.add_argument("--vorpalite", default=default_vorpalite())
    ap.add_argument("--data", default=TARBALL, help="the libcgal-demo data tarball")
    ap.add_argument("--work", default="/tmp/kcvt-corpus",
                    help="scratch folder: the extracted meshes, the outputs, one JSON per run")
    ap.add_argument("--out", default=HERE, help="where results.md, results.json, images/ go")
    ap.add_argument("--n", default="1000,3000", help="sample counts, comma-separated")
    ap.add_argument("--methods", default=",".join(METHODS),
                    help="comma-separated subset of " + ",".join(METHODS))
    ap.add_argument("--meshes", default="", help="only these meshes (names or file names)")
    ap.add_argument("--jobs", type=int, default=1,
                    help="runs at a time (default 1: the times stay comparable on 2 cores)")
    ap.add_argument("--threads", type=int, default=2, help="threads of kcvt and geogram")
    ap.add_argument("--timeout", type=int, default=300, help="wall-clock limit per run (s)")
    ap.add_argument("--reuse", action="store_true",
                    help="take the selections and runs cached in --work; run only what is missing")
    ap.add_argument("--no-images", action="store_true", help="no pictures")
    ap.add_argument("--vtk-python", default="/usr/bin/python3",
                    help="the Python with VTK that draws the pictures (default /usr/bin/python3)")
    ap.add_argument("--note", default="", help="a line for the header of results.md")
    args = ap.parse_args()
    args.ns = [int(x) for x in args.n.split(",") if x.strip()]
    args.methods = [m.strip() for m in args.methods.split(",") if m.strip()]
    bad = [m for m in args.methods if m not in METHODS]
    if bad:
        sys.exit("unknown method(s) %s; choose from %s" % (", ".join(bad), ", ".join(METHODS)))
    args.meshes = {m.strip() for m in args.meshes.split(",") if m.strip()}
    need = [args.kcvt] + ([args.peer] if "cgal" in args.methods else []) + (
        [args.vorpalite] if "geogram" in args.methods else [])
    require_executables(need)
    if not os.path.exists(args.data):
        sys.exit("%s: missing (Debian package libcgal-demo; or give --data)" % args.data)
    os.makedirs(args.work, exist_ok=True)
    os.makedirs(args.out, exist_ok=True)

    started = datetime.datetime.now(datetime.timezone.utc)
    t0 = time.monotonic()
    env = {"Started": started.strftime("%Y-%m-%d %H:%M UTC"), "Commit": git_commit(),
           "CPU": cpu_model(), "LoadStart": "%.1f" % os.getloadavg()[0],
           "Args": {k: (sorted(v) if isinstance(v, set) else v) for k, v in vars(args).items()}}
    folder = extract(args.data, args.work)
    usable, skipped = select(args, folder)
    print("%d usable meshes, %d left out" % (len(usable), len(skipped)), flush=True)
    rows, done = [], []
    for n in args.ns:
        jobs = [(m, n, meth) for m in usable for meth in args.methods]
        results = {}
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            futures = {pool.submit(run_case, args, *j): j for j in jobs}
            for k, fut in enumerate(concurrent.futures.as_completed(futures)):
                m, _, meth = futures[fut]
                r = fut.result()
                results[(m["Mesh"], meth)] = r
                mm = r["Metrics"]
                print("[%d/%d] N %d %-28s %-8s %s (%.1f s)" % (
                    k + 1, len(jobs), n, m["Mesh"], meth,
                    ("homeo %d V %d errors %d chi %d/%d" % (
                        mm["Homeomorphic"], mm["Vertices"], mm["errors"],
                        mm["EulerCharacteristic"], mm["ReferenceEulerCharacteristic"]))
                    if mm else "FAILED " + r["Reason"][:100], r.get("WallSeconds") or 0),
                    flush=True)
        nrows = [results[(m["Mesh"], meth)] for m in usable for meth in args.methods]
        if not args.no_images:
            render_failures(args, nrows)
        rows += nrows
        done.append(n)
        env["Elapsed"] = "%.0f s%s" % (time.monotonic() - t0,
                                       " (runs cached by --reuse not re-timed)"
                                       if args.reuse else "")
        env["LoadEnd"] = "%.1f" % os.getloadavg()[0]
        write_report(args, env, usable, skipped, rows, done)
        print("wrote %s (N = %s done, %.0f s)" % (os.path.join(args.out, "results.md"),
                                                   ",".join(map(str, done)),
                                                   time.monotonic() - t0), flush=True)


if __name__ == "__main__":
    main()
