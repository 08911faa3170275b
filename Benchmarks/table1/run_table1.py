#!/usr/bin/python3
"""Table 1 of the kappa-CVT paper, reproduced on the shared meshes.

For every model and sample count N: uniform CVT, lfs CVT and kCVT (`kcvt remesh --method
uniform|lfs|kcvt --json`) and the CGAL isotropic_remeshing peer (`cgal_isotropic_peer`,
measured by `kcvt eval`). Writes, under --out (default: this folder):

  results.md               one Markdown table per model (the paper's columns, topology, times)
  results.json             every metric of every run (the raw JSON lines of kcvt)
  images/remesh_MODEL_N.png the four results side by side, non-manifold faces in red
                           (not MODEL_N.png: names that start like a mesh file look like
                           a committed copy of one)
  h_mean_vs_n.png          H_mean x 1e3 against N, one panel per model

The remeshed surfaces go to --work (default /tmp/kcvt-table1), never into the repository.
Runs with /usr/bin/python3 (standard library + matplotlib; VTK's Python modules for the
pictures) or with pvpython. Example:

  /usr/bin/python3 Benchmarks/table1/run_table1.py --kcvt build/bin/kcvt \\
      --peer build/bin/cgal_isotropic_peer
"""
import argparse
import datetime
import json
import os
import platform
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.dirname(HERE))
from common import cpu_model, git_commit  # noqa: E402

# (name shown, file, sample counts, camera azimuth, elevation and zoom of the pictures)
MODELS = [
    ("Toy Elk", "toy_elk_vmas.off", [500, 1000, 2000, 8000], -55, 20, 1.15),
    ("Fish", "fish_vhacd.off", [1000, 4000], 30, 20, 1.1),
    ("Casting", "casting_vhacd.off", [1000, 2000], 30, 35, 1.0),
    ("Turbine", "turbine_cgal.off", [800], 75, 25, 1.0),
]
QUICK = {"Toy Elk": [1000], "Turbine": [800]}
METHODS = ["uniform", "lfs", "kcvt", "cgal"]
LABEL = {"uniform": "uniform CVT", "lfs": "lfs CVT", "kcvt": "kCVT", "cgal": "CGAL isotropic"}
STAGES = [("LFSSeconds", "lfs"), ("CurvatureSeconds", "curv"),
          ("SegmentationSeconds", "seg"), ("CVTSeconds", "CVT"), ("StitchSeconds", "stitch"),
          ("PipelineSeconds", "pipeline")]


def default_tool(name):
    for d in (os.path.join(REPO, "build", "bin"), "/tmp/kb-table1/bin"):
        p = os.path.join(d, name)
        if os.path.exists(p):
            return p
    return shutil.which(name) or name


def last_json(stdout, what):
    lines = [l for l in stdout.strip().splitlines() if l.startswith("{")]
    if not lines:
        raise RuntimeError(what + ": no JSON line in the output:\n" + stdout[-2000:])
    return json.loads(lines[-1])


def run(cmd, what):
    t0 = time.monotonic()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    wall = time.monotonic() - t0
    if p.returncode != 0:
        raise RuntimeError("%s failed (status %d): %s\n%s" % (what, p.returncode, " ".join(cmd),
                                                              p.stderr[-2000:]))
    return p.stdout, wall


def stitch_messages(vtp):
    """The string array StitchMessages of a kcvt result (empty when VTK is missing)."""
    try:
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    except ImportError:
        return []
    r = vtkXMLPolyDataReader()
    r.SetFileName(vtp)
    r.Update()
    a = r.GetOutput().GetFieldData().GetAbstractArray("StitchMessages")
    return [a.GetValue(i) for i in range(a.GetNumberOfValues())] if a else []


def run_case(args, mesh, stem, n, method):
    """One remesh, with its metrics; cached in WORK/STEM_N_METHOD.json when --reuse."""
    cache = os.path.join(args.work, "%s_%d_%s.json" % (stem, n, method))
    if args.reuse and os.path.exists(cache):
        with open(cache) as f:
            return json.load(f)
    if method == "cgal":
        out = os.path.join(args.work, "%s_%d_%s.off" % (stem, n, method))
        stdout, wall = run([args.peer, mesh, str(n), out], "peer")
        peer = last_json(stdout, "peer")
        ev_out, ev_wall = run([args.kcvt, "eval", mesh, out, "--json", "--threads",
                               str(args.threads)], "kcvt eval")
        r = last_json(ev_out, "kcvt eval")
        r.update({"PeerTargetEdgeLength": peer["TargetEdgeLength"], "PeerRuns": peer["Runs"],
                  "PipelineSeconds": peer["RemeshSeconds"],
                  "PeerTotalSeconds": peer["TotalSeconds"], "WallSeconds": wall,
                  "EvalWallSeconds": ev_wall})
    else:
        out = os.path.join(args.work, "%s_%d_%s.vtp" % (stem, n, method))
        cmd = [args.kcvt, "remesh", mesh, "-n", str(n), "-o", out, "--method", method,
               "--json", "--threads", str(args.threads)]
        stdout, wall = run(cmd, "kcvt remesh")
        r = last_json(stdout, "kcvt remesh")
        r["WallSeconds"] = wall
        if method == "kcvt":
            r["StitchMessages"] = stitch_messages(out)
    r["File"] = out
    with open(cache, "w") as f:
        json.dump(r, f)
    return r


def fmt(v, digits):
    return "-" if v is None else ("%.*f" % (digits, v))


def seconds(r, key):
    v = r.get(key)
    return "-" if v is None else "%.2f" % v


def model_table(rows):
    head = ("| N | method | errors | H_mean x1e3 | H_RMS x1e3 | Q_min | Q_ave | θ_min | θ_min,ave "
            "| homeo | V out | χ out/in | " + " | ".join(s for _, s in STAGES) + " | wall s |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    for n, method, r in rows:
        if method == "cgal":
            stage_cells = ["-"] * (len(STAGES) - 1) + [seconds(r, "PipelineSeconds")]
            wall = "%.2f (%d runs)" % (r["PeerTotalSeconds"], r["PeerRuns"])
        else:
            stage_cells = [seconds(r, k) for k, _ in STAGES]
            wall = "%.2f" % r["WallSeconds"]
        homeo = "yes" if r.get("Homeomorphic") else "**no**"
        lines.append("| %d | %s | %d | %s | %s | %s | %s | %s | %s | %s | %d | %d/%d | %s | %s |" % (
            n, LABEL[method], r["errors"], fmt(1e3 * r["H_mean"], 3), fmt(1e3 * r["H_RMS"], 3),
            fmt(r["Q_min"], 3), fmt(r["Q_ave"], 3), fmt(r["theta_min"], 1),
            fmt(r["theta_min_ave"], 1), homeo, r["Vertices"], r["EulerCharacteristic"],
            r["ReferenceEulerCharacteristic"], " | ".join(stage_cells), wall))
    return "\n".join(lines)


def topology_notes(rows):
    notes = []
    for n, method, r in rows:
        if r.get("Homeomorphic"):
            continue
        what = ["%d errors" % r["errors"]]
        for key, name in (("BoundaryEdges", "boundary edges"), ("Components", "components")):
            if key in r and r[key] != r.get("Reference" + key):
                what.append("%d %s (input %d)" % (r[key], name, r["Reference" + key]))
        if method == "kcvt":
            for key in ("OpenHoles", "EmptyPieces", "FallbackHoles", "BowtiesSplit"):
                if r.get(key):
                    what.append("%s %d" % (key, r[key]))
            msgs = r.get("StitchMessages") or []
            if msgs:
                what.append("StitchMessages: " + "; ".join(msgs[:6]) +
                            (" (+%d more)" % (len(msgs) - 6) if len(msgs) > 6 else ""))
        notes.append("- N = %d, %s: %s." % (n, LABEL[method], ", ".join(what)))
    return notes


def render(args, model, stem, n, results, view):
    images = os.path.join(args.out, "images")
    os.makedirs(images, exist_ok=True)
    png = os.path.join(images, "remesh_%s_%d.png" % (stem, n))
    cmd = [sys.executable, os.path.join(HERE, "render_panels.py"), png, "1600x450"] + [
        str(v) for v in view]
    for m in METHODS:
        r = results[m]
        cmd += [r["File"], "%s\nV %d, errors %d%s" % (LABEL[m], r["Vertices"], r["errors"],
                                                        "" if r.get("Homeomorphic")
                                                        else ", not homeomorphic")]
    if not os.environ.get("DISPLAY"):
        if not shutil.which("xvfb-run"):
            print("  (no DISPLAY and no xvfb-run: no picture)")
            return None
        cmd = ["xvfb-run", "-a"] + cmd
    stdout, _ = run(cmd, "render_panels.py")
    for line, m in zip(stdout.strip().splitlines(), METHODS):
        counted = int(line.split()[-1])
        if counted != results[m]["errors"]:
            print("  warning: %s %d %s: %d red faces, kcvt says %d errors" % (
                model, n, m, counted, results[m]["errors"]))
    return png


def plot(args, table):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import matplotlib.ticker
    except ImportError:
        print("no matplotlib: no plot")
        return None
    models = [m for m in MODELS if m[0] in table]
    fig, axes = plt.subplots(1, len(models), figsize=(4.0 * len(models), 3.8), squeeze=False)
    style = {"uniform": ("tab:blue", "o"), "lfs": ("tab:orange", "s"),
             "kcvt": ("tab:green", "D"), "cgal": ("tab:gray", "^")}
    for ax, (name, _, _, _, _, _) in zip(axes[0], models):
        rows = table[name]
        for m in METHODS:
            pts = sorted((n, r) for n, mm, r in rows if mm == m)
            ns = [n for n, _ in pts]
            hs = [1e3 * r["H_mean"] for _, r in pts]
            color, marker = style[m]
            ax.plot(ns, hs, color=color, marker=None, lw=1.2, label=LABEL[m])
            for n, r in pts:  # filled: homeomorphic to the input; hollow: not
                ok = bool(r.get("Homeomorphic"))
                ax.plot([n], [1e3 * r["H_mean"]], marker=marker, color=color, ms=6,
                        mfc=color if ok else "white", mew=1.4)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ns = sorted({n for n, _, _ in rows})
        ax.set_xticks(ns)
        ax.set_xticklabels([str(n) for n in ns])
        ax.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
        ax.yaxis.set_major_locator(matplotlib.ticker.LogLocator(subs=(1.0, 1.5, 2.0, 3.0, 5.0, 7.0)))
        ax.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_title(name)
        ax.set_xlabel("N (samples)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("H_mean x 1e3 (of bbox diagonal)")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(METHODS), fontsize=9,
               title="filled marker: homeomorphic to the input, hollow: not",
               title_fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.14, 1, 1))
    png = os.path.join(args.out, "h_mean_vs_n.png")
    fig.savefig(png, dpi=100)
    return png


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--kcvt", default=default_tool("kcvt"), help="the kcvt executable")
    ap.add_argument("--peer", default=default_tool("cgal_isotropic_peer"),
                    help="the cgal_isotropic_peer executable")
    ap.add_argument("--meshes", default=os.path.join(os.path.dirname(REPO), "shared", "data",
                                                     "meshes"),
                    help="folder with toy_elk_vmas.off, fish_vhacd.off, ...")
    ap.add_argument("--out", default=HERE, help="where results.md, images/ and the plot go")
    ap.add_argument("--work", default="/tmp/kcvt-table1",
                    help="scratch folder for the remeshed surfaces (not the repository)")
    ap.add_argument("--quick", action="store_true",
                    help="smoke run: Toy Elk at 1000 and Turbine at 800 only")
    ap.add_argument("--threads", type=int, default=0, help="kcvt --threads (0 = all cores)")
    ap.add_argument("--reuse", action="store_true",
                    help="reuse the cached results in --work (only re-render and rewrite)")
    ap.add_argument("--no-images", action="store_true", help="skip the pictures")
    ap.add_argument("--note", default="", help="a line added to the header of results.md "
                    "(e.g. how the kcvt tested was built)")
    args = ap.parse_args()
    for tool in (args.kcvt, args.peer):
        if not (os.path.isfile(tool) and os.access(tool, os.X_OK)):
            sys.exit("%s: not an executable (give --kcvt / --peer)" % tool)
    os.makedirs(args.work, exist_ok=True)
    os.makedirs(args.out, exist_ok=True)

    started = datetime.datetime.now(datetime.timezone.utc)
    t0 = time.monotonic()
    table, images, everything = {}, {}, []
    for name, fname, counts, *view in MODELS:
        if args.quick:
            if name not in QUICK:
                continue
            counts = QUICK[name]
        mesh = os.path.join(args.meshes, fname)
        if not os.path.exists(mesh):
            sys.exit(mesh + ": missing (give --meshes)")
        stem = os.path.splitext(fname)[0]
        table[name] = []
        for n in counts:
            results = {}
            for m in METHODS:
                t = time.monotonic()
                r = run_case(args, mesh, stem, n, m)
                results[m] = r
                table[name].append((n, m, r))
                everything.append(dict(r, Model=name, MeshFile=fname, N=n, Method=m))
                print("%-8s %5d %-8s errors %4d  H_mean %.3f  homeo %d  V %d  (%.1f s)" % (
                    name, n, m, r["errors"], 1e3 * r["H_mean"], r.get("Homeomorphic", 0),
                    r["Vertices"], time.monotonic() - t), flush=True)
            if not args.no_images:
                png = render(args, name, stem, n, results, view)
                if png:
                    images.setdefault(name, []).append((n, png))
    elapsed = time.monotonic() - t0
    plot_png = plot(args, table)

    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump(everything, f, indent=1)
    kcvt_version = subprocess.run([args.kcvt, "--version"], stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, universal_newlines=True).stdout
    md = ["# Table 1, reproduced", "",
          "Generated by `Benchmarks/table1/run_table1.py`%s; see README.md for the columns." % (
              " --quick" if args.quick else ""), "",
          "- date: %s" % started.strftime("%Y-%m-%d %H:%M UTC"),
          "- machine: %s, nproc = %d (%s, Python %s)" % (
              cpu_model(), os.cpu_count() or 0, platform.platform(), platform.python_version()),
          "- repository HEAD at run time: %s" % git_commit(),
          "- kcvt: `%s`%s, `--threads %d`; defaults otherwise (5 Lloyd + 30 L-BFGS, seed 1)" % (
              args.kcvt, (" (" + kcvt_version.strip().splitlines()[0] + ")")
              if kcvt_version.strip() and "unknown" not in kcvt_version.lower() else "",
              args.threads),
          "- CGAL peer: `%s` (isotropic_remeshing, 5 iterations, nothing protected, edge "
          "length tuned to N within 2%%)" % args.peer,
          "- meshes: `%s`" % args.meshes,
          ] + (["- note: " + args.note] if args.note else []) + [
          "- whole run: %.0f s (%s)" % (elapsed, "cached results reused from --work, "
                                        "pictures redrawn" if args.reuse
                                        else "remeshing, metrics and pictures"), "",
          "H is the one-way distance input → output over the input's bounding-box diagonal, "
          "×10³. Times in seconds: kcvt's per-stage field data (`pipeline` = the whole remesh, "
          "without the metrics); for the CGAL peer `pipeline` is the chosen "
          "isotropic_remeshing run and `wall` the tuning runs together. "
          "The machine is shared: times are indicative.", ""]
    for name, fname, *_ in MODELS:
        if name not in table:
            continue
        md += ["## %s (`%s`)" % (name, fname), "", model_table(table[name]), ""]
        notes = topology_notes(table[name])
        if notes:
            md += ["Not homeomorphic to the input:", ""] + notes + [""]
        for n, png in images.get(name, []):
            md.append("![%s, N = %d](%s)" % (name, n, os.path.relpath(png, args.out)))
        md.append("")
    if plot_png:
        md += ["## H_mean against N", "", "![H_mean vs N](%s)" % os.path.relpath(plot_png, args.out),
               ""]
    with open(os.path.join(args.out, "results.md"), "w") as f:
        f.write("\n".join(md))
    print("wrote %s (%.0f s)" % (os.path.join(args.out, "results.md"), elapsed))


if __name__ == "__main__":
    main()
