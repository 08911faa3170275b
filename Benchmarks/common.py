"""What the benchmark scripts share (Benchmarks/corpus/run_corpus.py,
Benchmarks/speed/run_speed.py): running a tool under /usr/bin/time with a timeout, reading
its JSON, the run's environment (commit, CPU), the default tool paths, and the public corpus
(extracting Debian's libcgal-demo meshes and picking the usable ones).

Standard library only.
"""
import json
import os
import platform
import re
import shutil
import signal
import subprocess
import tarfile
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TARBALL = "/usr/share/doc/libcgal-dev/data.tar.gz"
MIN_TRIANGLES = 200


# ---------------------------------------------------------------- running tools

def run_tool(cmd, timeout, env=None):
    """Runs cmd under /usr/bin/time in its own process group; kills the group on timeout.
    Returns a dict: rc (None on timeout), stdout, stderr, wall (s), max_rss_kb, signal."""
    with tempfile.NamedTemporaryFile(prefix="corpus-time-", suffix=".txt", delete=False) as tf:
        time_file = tf.name
    timed = ["/usr/bin/time", "-f", "%e %M", "-o", time_file] + cmd \
        if os.path.exists("/usr/bin/time") else cmd
    t0 = time.monotonic()
    p = subprocess.Popen(timed, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         universal_newlines=True, errors="replace", env=env,
                         start_new_session=True)
    timed_out = False
    try:
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        timed_out = True
        try:
            os.killpg(p.pid, signal.SIGKILL)  # the group of the process started here
        except ProcessLookupError:
            pass
        out, err = p.communicate()
    wall = time.monotonic() - t0
    res = {"rc": None if timed_out else p.returncode, "stdout": out, "stderr": err,
           "wall": wall, "max_rss_kb": None, "signal": None, "timed_out": timed_out}
    try:
        with open(time_file) as f:
            lines = [l.strip() for l in f if l.strip()]
        for l in lines:
            m = re.match(r"Command terminated by signal (\d+)", l)
            if m:
                res["signal"] = int(m.group(1))
        if lines and re.match(r"^[0-9.]+ [0-9]+$", lines[-1]):
            res["max_rss_kb"] = int(lines[-1].split()[1])
    except OSError:
        pass
    finally:
        try:
            os.unlink(time_file)
        except OSError:
            pass
    return res


def last_json(text):
    """The last line of text that is a JSON object, parsed (None when there is none)."""
    for line in reversed(text.strip().splitlines()):
        line = line.strip()
        if line.startswith("{"):
            try:
                return json.loads(line)
            except ValueError:
                return None
    return None


def last_line(text, limit=300):
    """The last line that says "error" (vorpalite logs its errors on stdout), else the last
    line, without /usr/bin/time's own message."""
    lines = [l.strip() for l in text.strip().splitlines() if l.strip()]
    lines = [l for l in lines if not l.startswith("Command ")]
    errors = [l for l in lines if "error" in l.lower()]
    return ((errors or lines or [""])[-1])[:limit]


def failure_reason(res, timeout, what):
    """Why a run_tool() result failed, in words (None when it did not)."""
    if res["timed_out"]:
        return "timeout: no result within %d s" % timeout
    if res["signal"]:
        name = {6: "SIGABRT", 9: "SIGKILL", 11: "SIGSEGV", 8: "SIGFPE"}.get(res["signal"], "")
        return "%s crashed (signal %d %s)%s" % (what, res["signal"], name,
                                                ": " + last_line(res["stderr"])
                                                if last_line(res["stderr"]) else "")
    if res["rc"] != 0:
        return "%s exit status %d: %s" % (what, res["rc"], last_line(
            res["stderr"] + "\n" + res["stdout"]) or "(no message)")
    return None


def run_remesher(cmd, out, timeout, env=None):
    """Runs one remesher that writes OUT (removed first) under run_tool(). Returns (res,
    reason): reason is None on success, else why it failed (a remesher that exits 0 but
    writes nothing fails too)."""
    if os.path.exists(out):
        os.unlink(out)
    res = run_tool(cmd, timeout, env)
    reason = failure_reason(res, timeout, os.path.basename(cmd[0]))
    if not reason and (not os.path.exists(out) or os.path.getsize(out) == 0):
        reason = "no output file (exit status 0): " + (last_line(res["stderr"]) or
                                                        last_line(res["stdout"]) or "")
    return res, reason


def measure(kcvt, reference, out, timeout, threads, extra=()):
    """`kcvt eval REFERENCE OUT --json --threads T [extra]`, the one evaluator of every
    benchmark. Returns (metrics or None, reason or None, wall seconds)."""
    ev = run_tool([kcvt, "eval", reference, out, "--json", "--threads", str(threads)] +
                  list(extra), timeout)
    reason = failure_reason(ev, timeout, "kcvt eval")
    metrics = None if reason else last_json(ev["stdout"])
    if metrics is None:
        reason = "output not measurable: " + (reason or "kcvt eval printed no JSON")
    return metrics, reason, ev["wall"]


# ---------------------------------------------------------------- the run's environment

def git_commit():
    try:
        sha = subprocess.check_output(["git", "-C", REPO, "rev-parse", "--short", "HEAD"],
                                      universal_newlines=True).strip()
        dirty = subprocess.check_output(["git", "-C", REPO, "status", "--porcelain",
                                         "--untracked-files=no"], universal_newlines=True)
        return sha + (" (with uncommitted changes)" if dirty.strip() else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def default_tool(name):
    """build/bin/NAME of this repository, else NAME on the PATH."""
    p = os.path.join(REPO, "build", "bin", name)
    return p if os.path.exists(p) else (shutil.which(name) or p)


def default_vorpalite():
    """../shared/tools/geogram/vorpalite next to the repository or any folder above it
    (worktrees sit deeper than the main clone), else vorpalite on the PATH."""
    d = REPO
    while True:
        p = os.path.join(os.path.dirname(d), "shared", "tools", "geogram", "vorpalite")
        if os.path.exists(p):
            return p
        if os.path.dirname(d) == d:
            return shutil.which("vorpalite") or "vorpalite"
        d = os.path.dirname(d)


def require_executables(tools):
    """Exits with a message naming the first of tools that is not an executable file."""
    for tool in tools:
        if not (os.path.isfile(tool) and os.access(tool, os.X_OK)):
            raise SystemExit("%s: not an executable (see --kcvt, --peer, --vorpalite)" % tool)


# ---------------------------------------------------------------- the corpus

def extract(tarball, work):
    """data/meshes/ of the libcgal-demo tarball, extracted once into WORK/data."""
    dest = os.path.join(work, "data")
    meshes = os.path.join(dest, "data", "meshes")
    if not os.path.isdir(meshes):
        os.makedirs(dest, exist_ok=True)
        with tarfile.open(tarball) as tar:
            members = [m for m in tar.getmembers()
                       if m.name.startswith("data/meshes/") and m.isfile()
                       and ".." not in m.name.split("/")]
            tar.extractall(dest, members=members)
    return meshes


def off_needs_conversion(path):
    """True unless PATH is a plain OFF file of triangles without comments (what the CGAL
    peer's reader and vorpalite both read); COFF, comments, polygons and the other formats
    are handed to the peers as the OFF `kcvt convert` writes."""
    try:
        with open(path, "r", errors="replace") as f:
            if "#" in f.read():  # vorpalite stops at a comment ("unrecognized header")
                return True
            f.seek(0)
            lines = (l.split() for l in f)
            lines = (l for l in lines if l)
            first = next(lines)
            if first[0] != "OFF":
                return True
            counts = first[1:] or next(lines)
            nv, nf = int(counts[0]), int(counts[1])
            for _ in range(nv):
                next(lines)
            for _ in range(nf):
                if next(lines)[0] != "3":
                    return True
            return False
    except (OSError, ValueError, IndexError, StopIteration):
        return True


def classify(args, path):
    """The selection rule: one `kcvt eval M M --json`. Returns (usable, reason, metrics).
    args: kcvt, threads, timeout."""
    res = run_tool([args.kcvt, "eval", path, path, "--json", "--samples-per-face", "1",
                    "--threads", str(args.threads)], args.timeout)
    reason = failure_reason(res, args.timeout, "kcvt eval")
    if reason:
        return False, "kcvt cannot read it: " + reason, None
    m = last_json(res["stdout"])
    if m is None:
        return False, "kcvt eval printed no JSON", None
    if m.get("NonManifoldEdges", 0) or m.get("NonManifoldVertices", 0) or m.get("errors", 0):
        return False, "not manifold: %d non-manifold edges, %d non-manifold vertices" % (
            m.get("NonManifoldEdges", 0), m.get("NonManifoldVertices", 0)), m
    if not m.get("Orientable", 0):
        return False, "not orientable", m
    if m.get("Faces", 0) < MIN_TRIANGLES:
        return False, "only %d triangles (< %d)" % (m.get("Faces", 0), MIN_TRIANGLES), m
    return True, "", m


def safe(name):
    return re.sub(r"[^A-Za-z0-9_.-]", "_", name)


def select(args, folder):
    """Every file of FOLDER classified (cached in WORK/select, reused with args.reuse), the
    usable ones with "PeerInput": a plain triangle OFF the peers read (converted by
    `kcvt convert` into WORK/inputs when needed). args: kcvt, threads, timeout, work, reuse
    and meshes (a set of names; empty = all). Returns (usable, skipped)."""
    files = sorted(f for f in os.listdir(folder) if os.path.isfile(os.path.join(folder, f)))
    stems = [os.path.splitext(f)[0] for f in files]
    cache_dir = os.path.join(args.work, "select")
    os.makedirs(cache_dir, exist_ok=True)
    usable, skipped = [], []
    for f in files:
        stem = os.path.splitext(f)[0]
        key = stem if stems.count(stem) == 1 else f  # pig.off and pig.stl both exist
        if args.meshes and not ({key, stem, f} & args.meshes):
            continue
        path = os.path.join(folder, f)
        cache = os.path.join(cache_dir, f + ".json")
        if args.reuse and os.path.exists(cache):
            with open(cache) as c:
                entry = json.load(c)
        else:
            ok, reason, m = classify(args, path)
            entry = {"Mesh": key, "File": f, "Usable": ok, "Reason": reason, "Input": m}
            with open(cache, "w") as c:
                json.dump(entry, c)
        entry["Path"] = path
        (usable if entry["Usable"] else skipped).append(entry)
        print("select %-32s %s" % (f, "usable" if entry["Usable"] else entry["Reason"]),
              flush=True)
    inputs = os.path.join(args.work, "inputs")
    os.makedirs(inputs, exist_ok=True)
    for e in usable:  # the peers read plain triangle OFF; kcvt and its evaluator read M
        e["PeerInput"] = e["Path"]
        if off_needs_conversion(e["Path"]):
            conv = os.path.join(inputs, safe(e["Mesh"]) + ".off")
            if not (args.reuse and os.path.exists(conv)):
                res = run_tool([args.kcvt, "convert", e["Path"], conv], args.timeout)
                if failure_reason(res, args.timeout, "kcvt convert"):
                    conv = e["Path"]
            e["PeerInput"] = conv
    return usable, skipped
