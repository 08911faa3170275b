#!/usr/bin/env bash
# Tests of the kcvt command line: help, every reader and writer, every bad-input message,
# welding of triangle soups.
# usage: test_kcvt_cli.sh KCVT WORKDIR
set -u
KCVT=$1
WORK=$2
DATA=$(cd "$(dirname "$0")/../Data" && pwd)
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
failures=0
passed=0
check() { # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then passed=$((passed + 1)); else echo "FAILED: $name"; failures=$((failures + 1)); fi
}
# run EXPECTED_STATUS CMD... : runs, keeps stdout/stderr in out.txt/err.txt
run() {
  local want=$1; shift
  "$@" >out.txt 2>err.txt
  local got=$?
  if [ "$got" != "$want" ]; then
    echo "status $got instead of $want for: $*"; cat err.txt; return 1
  fi
}
has() { grep -q -- "$1" "$2" || { echo "missing '$1' in $2:"; cat "$2"; return 1; }; }

# An octahedron (closed, genus 0), and a finer octahedron-like sphere made by the tool itself.
cat > octa.off <<'END_OF_OFF'
OFF
6 8 0
1 0 0
-1 0 0
0 1 0
0 -1 0
0 0 1
0 0 -1
3 0 2 4
3 2 1 4
3 1 3 4
3 3 0 4
3 2 0 5
3 1 2 5
3 3 1 5
3 0 3 5
END_OF_OFF

check "help" run 0 "$KCVT" --help
check "help lists eval" has "eval REFERENCE RESULT" out.txt
check "no arguments is a usage error" run 2 "$KCVT"
check "eval help" run 0 "$KCVT" eval --help
check "eval help documents --json" has "--json" out.txt
check "remesh help" run 0 "$KCVT" remesh --help
check "remesh help documents --no-eval" has "--no-eval" out.txt
check "version" run 0 "$KCVT" --version

# Against itself: no error, homeomorphic, zero distance.
check "eval self" run 0 "$KCVT" eval octa.off octa.off
check "eval self errors=0" grep -Eq "^errors +0$" out.txt
check "eval self homeomorphic" grep -Eq "^Homeomorphic +1$" out.txt
check "eval self H_max=0" awk '$1=="H_max" && $2 < 1e-12 {ok=1} END {exit !ok}' out.txt
check "eval self chi=2" grep -Eq "^EulerCharacteristic +2$" out.txt
check "eval json" run 0 "$KCVT" eval octa.off octa.off --json
check "eval json is one object" python3 -c 'import json; d = json.load(open("out.txt")); assert d["H_max"] < 1e-12 and d["errors"] == 0 and d["Homeomorphic"] == 1'
# The octahedron's 12 edges are sharp (their faces' normals 70.5 deg apart): at the default
# angle (40) they are measured, at 80 none is.
check "eval: feature edges" python3 -c 'import json; d = json.load(open("out.txt")); assert d["FeatureEdges"] == 12 and d["FeatureDistance_max"] < 1e-12 and d["FeatureDistance_mean"] < 1e-12, d'
check "eval help documents --feature-angle" bash -c '"$0" eval --help | grep -q -- "--feature-angle"' "$KCVT"
check "eval --feature-angle 80" run 0 "$KCVT" eval octa.off octa.off --json --feature-angle 80
check "eval --feature-angle 80: no feature edge" python3 -c 'import json; d = json.load(open("out.txt")); assert d["FeatureEdges"] == 0 and d["FeatureDistance_mean"] == 0, d'
check "eval --feature-angle out of range" run 2 "$KCVT" eval octa.off octa.off --feature-angle 200
# Creases given as lines: two edges of the octahedron as one polyline (a legacy VTK file),
# kept with the detection off; the polyline's three points are vertices of the output.
cat > octa_lines.vtk <<'END_OF_VTK'
# vtk DataFile Version 3.0
two edges
ASCII
DATASET POLYDATA
POINTS 3 double
1 0 0 0 1 0 -1 0 0
LINES 1 4
3 0 1 2
END_OF_VTK
check "remesh help documents --features" bash -c '"$0" remesh --help | grep -q -- "--features FILE"' "$KCVT"
check "remesh --no-features --features" run 0 "$KCVT" remesh octa.off -n 60 -o octa_f.off --json --threads 2 --no-features --features octa_lines.vtk
check "remesh --features: the line's vertices" python3 -c 'import json; d = json.loads(open("out.txt").read().splitlines()[-1]); assert d["DualFeatureVertices"] >= 3 and d["Homeomorphic"] == 1, d'
check "remesh --features reads .vtp/.vtk only" run 1 "$KCVT" remesh octa.off -n 60 -o octa_f.off --features octa.off
check "remesh --features: the message" has "feature lines are read from .vtp or .vtk" err.txt
check "convert octa to .vtk" run 0 "$KCVT" convert octa.off octa_tris.vtk
check "remesh --features without line cells" run 1 "$KCVT" remesh octa.off -n 60 -o octa_f.off --features octa_tris.vtk
check "remesh --features without line cells: the message" has "no line cells" err.txt
check "remesh --feature-angle out of range" run 2 "$KCVT" remesh octa.off -n 60 -o octa_f.off --feature-angle 200

# Every writer, read back: same surface (distance 0, same counts).
for ext in vtp vtk ply obj off stl; do
  check "convert to .$ext" run 0 "$KCVT" convert octa.off "octa_out.$ext"
  check "no partial file left for .$ext" bash -c "! ls -a | grep -q kcvt-partial"
  check "read back .$ext" run 0 "$KCVT" eval octa.off "octa_out.$ext"
  check ".$ext round trip H_max=0" awk '$1=="H_max" && $2 < 1e-12 {ok=1} END {exit !ok}' out.txt
  check ".$ext round trip faces" grep -Eq "^Faces +8$" out.txt
  check ".$ext round trip vertices" grep -Eq "^Vertices +6$" out.txt
done
check "vtp is written inline (not appended)" bash -c '! grep -q "format=\"appended\"" octa_out.vtp'
{
  printf '# vtk DataFile Version 3.0\noctahedron\nASCII\nDATASET POLYDATA\nPOINTS 6 float\n'
  sed -n '3,8p' octa.off
  printf 'POLYGONS 8 32\n'
  sed -n '9,16p' octa.off
} > octa_legacy.vtk
check "legacy .vtk is read" run 0 "$KCVT" eval octa.off octa_legacy.vtk
check "legacy .vtk same surface" awk '$1=="H_max" && $2 < 1e-12 {ok=1} END {exit !ok}' out.txt
check "extension must match exactly" run 1 "$KCVT" eval octa.off octa.vt

# Polygons are triangulated with a warning.
printf 'OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n' > quad.off
check "quad input" run 0 "$KCVT" convert quad.off quad_out.off
check "quad warning" has "triangulated" err.txt
check "quad became 2 triangles" grep -q "2 triangles" out.txt

# Bad input: one line naming the file and the problem, status 1, no output file.
check "missing file" run 1 "$KCVT" eval octa.off nothere.off
check "missing file message" has "nothere.off: no such file" err.txt
check "one line" bash -c '[ "$(wc -l < err.txt)" = 1 ]'
check "unknown extension" run 1 "$KCVT" eval octa.off mesh.xyz
check "unknown extension message" has "unknown extension '.xyz'" err.txt
: > empty.off
check "empty file" run 1 "$KCVT" eval octa.off empty.off
check "empty file message" has "empty.off: empty file" err.txt
printf 'OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n' > nofaces.off
check "no triangles" run 1 "$KCVT" eval octa.off nofaces.off
check "no triangles message" has "nofaces.off: the mesh has no triangles" err.txt
printf 'OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n' > nan.off
check "NaN coordinates" run 1 "$KCVT" eval octa.off nan.off
check "NaN message" has "nan.off: point 1 has a NaN" err.txt
printf 'garbage\n' > garbage.vtp
check "unreadable vtp" run 1 "$KCVT" eval octa.off garbage.vtp
check "unreadable vtp message" has "garbage.vtp: cannot read the file" err.txt
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n' > truncated.off
check "truncated off" run 1 "$KCVT" convert truncated.off t.vtp
check "truncated message" has "truncated" err.txt
check "no output on failure" bash -c '[ ! -e t.vtp ]'
# The OFF family (DESIGN §17): COFF keeps its colours as the point array Colors, binary OFF,
# comments glued to numbers.
sed '1s/OFF/COFF/' octa.off | awk 'NR>=3 && NR<=8 {print $0, "255 128 0 255"; next} {print}' > octa_coff.off
check "COFF is read" run 0 "$KCVT" convert octa_coff.off octa_coff.vtp
check "COFF colours are the point array Colors (RGBA bytes)" grep -q 'type="UInt8" Name="Colors" NumberOfComponents="4"' octa_coff.vtp
python3 -c '
import struct
P = [(1,0,0),(-1,0,0),(0,1,0),(0,-1,0),(0,0,1),(0,0,-1)]
F = [(0,2,4),(2,1,4),(1,3,4),(3,0,4),(2,0,5),(1,2,5),(3,1,5),(0,3,5)]
b = b"OFF BINARY\n" + struct.pack(">3i", 6, 8, 0) + b"".join(struct.pack(">3f", *p) for p in P)
b += b"".join(struct.pack(">5i", 3, *f, 0) for f in F)
open("octa_bin.off", "wb").write(b)'
check "binary OFF is read" run 0 "$KCVT" eval octa.off octa_bin.off
check "binary OFF is the same surface" awk '$1=="H_max" && $2 < 1e-7 {ok=1} END {exit !ok}' out.txt
printf '# colours\nCOFF\n3 1 0\n0 0 0 1 0 0#red\n1 0 0 0 1 0 # green\n0 1 0 0 0 1\n3 0 1 2 #face\n' > glued.off
check "comments glued to numbers" run 0 "$KCVT" convert glued.off glued_out.off

# Lying headers fail at once with one line, whatever the format (DESIGN §17).
printf 'OFF\n999999999 1 0\n0 0 0\n1 0 0\n\n' > lie.off
check "lying OFF header" run 1 "$KCVT" eval lie.off lie.off
check "lying OFF header message" bash -c '[ "$(cat err.txt)" = "kcvt: error: lie.off: truncated OFF file (the header says 999999999 vertices; the file holds at most 2)" ]'
printf 'ply\nformat ascii 1.0\nelement vertex 999999999\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n' > lie.ply
check "lying PLY header" run 1 "$KCVT" convert lie.ply lie_out.off
check "lying PLY header message" has "lie.ply: truncated PLY file (the header says 999999999 vertices; the file holds at most 1)" err.txt
check "one line for the PLY header" bash -c '[ "$(wc -l < err.txt)" = 1 ]'
printf '# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 999999999 float\n0 0 0\n' > lie.vtk
check "lying VTK header" run 1 "$KCVT" convert lie.vtk lie_out.off
check "lying VTK header message" has "lie.vtk: truncated VTK file (the header says 999999999 points in POINTS" err.txt
python3 -c 'import struct; open("lie.stl", "wb").write(bytes(80) + struct.pack("<I", 999999999) + bytes(50))'
check "lying STL header" run 1 "$KCVT" convert lie.stl lie_out.off
check "lying STL header message" has "lie.stl: truncated STL file (the header says 999999999 triangles; the file holds at most 1)" err.txt
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n' > badindex.ply
check "PLY index out of range" run 1 "$KCVT" convert badindex.ply bad_out.off
check "PLY index message" has "badindex.ply: bad PLY file (face 0 refers to vertex 7 of 3)" err.txt

# VTK's reasons in one line: the first sentence, no object dump (DESIGN §17).
printf 'garbage\n' > garbage.ply
check "garbage ply" run 1 "$KCVT" eval octa.off garbage.ply
check "garbage ply message" has "garbage.ply: not a PLY file" err.txt
check "garbage ply: one line" bash -c '[ "$(wc -l < err.txt)" = 1 ]'
check "garbage vtp: one line" run 1 "$KCVT" convert garbage.vtp g_out.off
check "garbage vtp: VTK's reason" has "garbage.vtp: cannot read the file (Error parsing XML in stream at line 1" err.txt
check "garbage vtp: no object dump" bash -c '[ "$(wc -l < err.txt)" = 1 ] && ! grep -q "0x\|vtkInformation\|Modified Time" err.txt'
printf '# vtk DataFile Version 9.9\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n' > badversion.vtk
check "bad legacy version" run 1 "$KCVT" convert badversion.vtk bv_out.off
check "bad legacy version: one line" bash -c '[ "$(wc -l < err.txt)" = 1 ]'

check "unwritable output" run 1 "$KCVT" convert octa.off /nonexistent-dir/o.vtp
check "unwritable output message" has "cannot write" err.txt
check "bad output extension" run 1 "$KCVT" convert octa.off o.xyz
check "unknown command" run 2 "$KCVT" frobnicate
check "unknown option" run 2 "$KCVT" eval --bogus octa.off octa.off
check "bad number" run 2 "$KCVT" eval octa.off octa.off --threads many

# Welding (DESIGN §18): a torus (640 vertices, 1280 triangles) as an STL file, a PLY soup
# (read in single precision: H_max ~1e-8 against the OFF)
# (every triangle its own vertices) and an OBJ split at every corner (a texture coordinate
# and a normal per corner) remeshes as the torus itself, homeomorphic at N +- 2%.
check "make the soups" run 0 python3 "$DATA/make_soup.py" torus
for ext in stl ply obj; do
  check "remesh the .$ext soup" run 0 "$KCVT" remesh torus.$ext -n 400 -o torus_$ext.vtp --json --threads 2
  check ".$ext soup: homeomorphic, 400 vertices +- 2%" python3 -c 'import json; d = json.loads(open("out.txt").read().splitlines()[-1]); assert d["Homeomorphic"] == 1 and abs(d["Vertices"] - 400) <= 8 and d["ReferenceEulerCharacteristic"] == 0 and d["ReferenceComponents"] == 1, d'
done
check "obj: one info line for the weld" has "kcvt: info: torus.obj: welded 3200 coincident points" err.txt
check "obj: normals and texture coordinates carried over" bash -c 'grep -q "Name=\"Normals\"" torus_obj.vtp && grep -q "Name=\"TCoords\"" torus_obj.vtp'
check "eval of a soup" run 0 "$KCVT" eval torus.off torus.ply
check "eval of a soup: same surface" python3 -c 'rows = dict(l.split()[:2] for l in open("out.txt")); assert rows["Homeomorphic"] == "1" and float(rows["H_max"]) < 1e-6 and rows["WeldedPoints"] == "3200" and rows["ReferenceWeldedPoints"] == "0", rows'
check "eval of a soup: info line" has "kcvt: info: torus.ply: welded 3200 coincident points" err.txt
check "eval of a soup: no info line for the clean file" bash -c '! grep -q "torus.off: welded" err.txt'
check "segment a soup" run 0 "$KCVT" segment torus.ply -n 400 -o torus_seg.vtp
check "segment a soup: info line" has "torus.ply: welded 3200" err.txt
check "remesh into .vtk keeps the arrays" run 0 "$KCVT" remesh torus.obj -n 300 -o torus.vtk --quiet
check ".vtk has the normals" grep -aq "Normals" torus.vtk
check "--weld-tolerance" run 0 "$KCVT" eval torus.off torus.stl --weld-tolerance 1e-6
check "--weld-tolerance out of range" run 2 "$KCVT" eval torus.off torus.stl --weld-tolerance 2

# The paper's case: a thin slab (1 x 1 x 0.05) with 300 samples. Uniform CVT breaks the
# topology (cells straddle the two sheets); kappa-CVT separates the sheets and stays
# homeomorphic.
python3 "$DATA/make_slab.py" slab.off 0.05 0.025
check "uniform CVT on the slab" run 0 "$KCVT" remesh slab.off -n 300 -o slab_uniform.off --method uniform --json
tail -n 1 out.txt > fit.json
check "uniform CVT breaks the slab's topology" python3 -c 'import json; d = json.loads(open("out.txt").read().splitlines()[-1]); assert d["Homeomorphic"] == 0, d'
check "a wrong result is not silent" has "warning: slab_uniform.off is not homeomorphic to slab.off:" err.txt
check "the warning names what differs" grep -Eq "non-manifold|components|Euler characteristic|boundary loops" err.txt
check "--strict: status 3 for a wrong result" run 3 "$KCVT" remesh slab.off -n 300 -o slab_strict.off --method uniform --strict --quiet
check "--strict still writes the result" test -s slab_strict.off
for n in 300 1000; do
  # At 1000 the rim is its own segment and a corner of the other sheet rides along with a
  # sheet: the stitcher drops the stray bit of that piece's remesh and closes over it.
  check "kcvt on the slab, $n samples" run 0 "$KCVT" remesh slab.off -n $n -o slab_kcvt.off --json
  check "kcvt at $n: no warning" bash -c '! grep -q "warning" err.txt'
  check "kcvt keeps the slab's topology at $n" python3 -c 'import json; d = json.loads(open("out.txt").read().splitlines()[-1]); assert d["Homeomorphic"] == 1 and d["errors"] == 0 and d["EulerCharacteristic"] == 2 and d["Q_min"] > 0.3, d'
done
# --no-eval: the same remesh (on another thread count too), without the metrics of
# vtkRemeshQuality; the stage timings and the remesher's own topology check stay.
check "kcvt on the slab, measured" run 0 "$KCVT" remesh slab.off -n 300 -o slab_eval.off --json --threads 2
tail -n 1 out.txt > eval.json
check "--no-eval" run 0 "$KCVT" remesh slab.off -n 300 -o slab_noeval.off --json --no-eval --threads 1
check "--no-eval: the same remesh" cmp -s slab_eval.off slab_noeval.off
check "--no-eval: no metric in the JSON" python3 -c 'import json
d = json.loads(open("out.txt").read().splitlines()[-1])
e = json.loads(open("eval.json").read())
metrics = ["H_mean", "H_RMS", "H_max", "H_mean_WS", "Q_min", "Q_ave", "theta_min", "theta_min_ave", "errors", "QualitySeconds", "ReferenceDiagonal"]
assert all(k in e for k in metrics), e
assert not any(k in d for k in metrics), d
assert d["Homeomorphic"] == 1 and d["SegmentationSeconds"] > 0 and d["CVTSeconds"] > 0 and d["PipelineSeconds"] > 0, d
assert d["NumberOfSegments"] == e["NumberOfSegments"] and d["EulerCharacteristic"] == e["EulerCharacteristic"], (d, e)'
check "--no-eval: table" run 0 "$KCVT" remesh slab.off -n 300 -o slab_noeval.vtp --no-eval
check "--no-eval: no metric line" bash -c '! grep -Eq "^(H_mean|Q_min|theta_min|errors) " out.txt && grep -Eq "^SegmentationSeconds " out.txt'
check "--no-eval: no quality arrays" bash -c 'grep -q "Name=\"SegmentId\"" slab_noeval.vtp && ! grep -Eq "Name=\"(Quality|MinAngle|NonManifold)\"" slab_noeval.vtp'
# The surface fit (the default) gives a lower H_mean than --no-fit with the same number of
# faces; --fixed-count keeps the paper's seed count (no loop or retry seeds).
check "uniform CVT without the surface fit" run 0 "$KCVT" remesh slab.off -n 300 -o slab_nofit.off --method uniform --json --no-fit
check "--no-fit: no fit, larger H_mean" python3 -c 'import json
d = json.loads(open("out.txt").read().splitlines()[-1])
assert "FitSeconds" not in d, d
fit = json.loads(open("fit.json").read())
assert fit["FitSeconds"] > 0 and fit["Faces"] == d["Faces"] and fit["H_mean"] < d["H_mean"], (fit["H_mean"], d["H_mean"])'
check "kcvt with the paper's fixed seed count" run 0 "$KCVT" remesh slab.off -n 300 -o slab_fixed.off --json --fixed-count
check "--fixed-count adds no seeds" python3 -c 'import json; d = json.loads(open("out.txt").read().splitlines()[-1]); assert d["NumberOfSeeds"] == 300 and d["LoopSeeds"] == 0 and d["RetrySeeds"] == 0, d'

# Remeshing and the size fields, on Debian's libcgal-demo elk (3290 triangles, genus 1).
if tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz data/meshes/elk.off 2>/dev/null; then
  ELK=data/meshes/elk.off
  check "remesh help" run 0 "$KCVT" remesh --help
  check "remesh uniform" run 0 "$KCVT" remesh "$ELK" -n 300 -o elk300.off --threads 2 --json --method uniform
  check "remesh wrote the file" test -s elk300.off
  check "remesh metrics are JSON with 300 vertices" python3 -c 'import json; d = json.loads(open("out.txt").read().splitlines()[-1]); assert d["Vertices"] == 300 and d["NumberOfSeeds"] == 300 and d["H_mean"] > 0'
  check "remesh output reads back" run 0 "$KCVT" eval "$ELK" elk300.off
  check "remesh output has 300 vertices" grep -Eq "^Vertices +300$" out.txt
  check "remesh is deterministic" bash -c "\"$KCVT\" remesh $ELK -n 300 -o again.off --threads 1 --quiet --method uniform && cmp -s elk300.off again.off"
  check "remesh kcvt (the default)" run 0 "$KCVT" remesh "$ELK" -n 1000 -o elk_kcvt.vtp --json
  check "kcvt reports its segments" python3 -c 'import json; d = json.loads(open("out.txt").read().splitlines()[-1]); assert d["Method"] == 0 and d["NumberOfSegments"] >= 2, d'
  check "kcvt output keeps SegmentId" grep -q 'Name="SegmentId"' elk_kcvt.vtp
  check "kcvt is deterministic across threads" bash -c "\"$KCVT\" remesh $ELK -n 500 -o k1.off --threads 1 --quiet && \"$KCVT\" remesh $ELK -n 500 -o k2.off --threads 2 --quiet && cmp -s k1.off k2.off"
  check "remesh --png without a display is a clear error" run 1 env -u DISPLAY "$KCVT" remesh "$ELK" -n 500 -o k.off --png k.png
  check "png error names xvfb-run" has "xvfb-run" err.txt
  check "no output when the picture cannot be made" bash -c '[ ! -e k.off ]'
  if command -v xvfb-run >/dev/null; then
    check "remesh --png under xvfb-run" run 0 xvfb-run -a "$KCVT" remesh "$ELK" -n 500 -o k.off --png k.png --quiet
    check "png written" python3 -c 'import struct; d = open("k.png", "rb").read(); assert d[:8] == b"\x89PNG\r\n\x1a\n"; w, h = struct.unpack(">II", d[16:24]); assert (w, h) == (1200, 900)'
    check "segment --png" run 0 xvfb-run -a "$KCVT" segment "$ELK" -n 1000 -o s.vtp --png s.png
    check "segment png written" test -s s.png
  fi
  check "remesh lfs" run 0 "$KCVT" remesh "$ELK" -n 300 -o elk_lfs.vtp --method lfs --quiet
  check "remesh lfs wrote the file" test -s elk_lfs.vtp
  check "remesh needs -n" run 2 "$KCVT" remesh "$ELK" -o x.off
  check "remesh -n too small" run 2 "$KCVT" remesh "$ELK" -n 2 -o x.off
  check "remesh needs -o" run 2 "$KCVT" remesh "$ELK" -n 100
  check "remesh bad method" run 2 "$KCVT" remesh "$ELK" -n 100 -o x.off --method magic
  check "remesh missing input" run 1 "$KCVT" remesh nothere.off -n 100 -o x.off
  # A coarse input takes any N (DESIGN §19): 8 triangles into 1000 vertices.
  check "remesh a coarse input far above its size" run 0 "$KCVT" remesh octa.off -n 1000 -o octa1000.off --threads 2
  check "coarse input refined" grep -Eq "^RefinedInput +1$" out.txt
  check "coarse input homeomorphic" grep -Eq "^Homeomorphic +1$" out.txt
  check "coarse input V within 5%" awk '$1=="Vertices" && $2 >= 950 && $2 <= 1050 {ok=1} END {exit !ok}' out.txt
  check "remesh -n above 10^7" run 2 "$KCVT" remesh octa.off -n 10000001 -o x.off
  # Two tetrahedra sharing an edge: refused with the counts and the hint, or repaired.
  cat > two_tets.off <<'END_OF_OFF'
OFF
6 8 0
0 0 0
1 0 0
0.5 1 0
0.5 0.5 1
0.5 -1 0
0.5 -0.5 -1
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
3 0 1 4
3 0 5 1
3 0 4 5
3 1 5 4
END_OF_OFF
  check "non-manifold input refused" run 1 "$KCVT" remesh two_tets.off -n 200 -o x.off --quiet
  check "non-manifold message has the counts" has "1 non-manifold edges, 0 non-manifold vertices" err.txt
  check "non-manifold message has the hint" has "kcvt --repair" err.txt
  check "no output on remesh failure" bash -c '[ ! -e x.off ]'
  check "remesh --repair" run 0 "$KCVT" remesh two_tets.off -n 200 -o tets200.off --repair --threads 2
  check "repair counts reported" grep -Eq "^RepairNonManifoldEdges +1$" out.txt
  check "repaired remesh homeomorphic to the repaired input" grep -Eq "^Homeomorphic +1$" out.txt
  check "eval against the broken input is not homeomorphic" run 0 "$KCVT" eval two_tets.off tets200.off
  check "eval broken: Homeomorphic 0" grep -Eq "^Homeomorphic +0$" out.txt
  check "eval --repair" run 0 "$KCVT" eval two_tets.off tets200.off --repair
  check "eval --repair: Homeomorphic 1" grep -Eq "^Homeomorphic +1$" out.txt
  check "eval --repair prints the counts" grep -Eq "^RepairDuplicatedVertices +2$" out.txt
  check "lfs" run 0 "$KCVT" lfs "$ELK" -o elk_lfs_field.vtp
  check "lfs output has the LFS array" grep -q 'Name="LFS"' elk_lfs_field.vtp
  check "lfs wants .vtp" run 2 "$KCVT" lfs "$ELK" -o elk.off
  check "curvature" run 0 "$KCVT" curvature "$ELK" -o elk_curv.vtp
  check "curvature output has KappaMax" grep -q 'Name="KappaMax"' elk_curv.vtp
  check "segment" run 0 "$KCVT" segment "$ELK" -n 1000 -o elk_seg.vtp --threads 2
  check "segment output has SegmentId" grep -q 'Name="SegmentId"' elk_seg.vtp
  check "segment says how many segments" has " segments (SegmentId)" out.txt
  check "segment bad -n" run 2 "$KCVT" segment "$ELK" -n 1 -o elk_seg.vtp
else
  echo "libcgal-demo data missing: remesh tests not run"
  failures=$((failures + 1))
fi

echo "$passed passed, $failures failed"
[ "$failures" = 0 ]
