#!/usr/bin/env bash
# Segments the shared meshes with `kcvt segment`, renders one PNG per mesh (one colour per
# segment, like the paper's Fig. 5c,d) and writes results.md with the segment counts and the
# time of each step (median of REPEAT runs).
#   Benchmarks/segmentation/run_segmentation.sh [BUILD_DIR] [MESH_DIR]
# Needs an X display for the pictures (it uses xvfb-run when DISPLAY is unset).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
BUILD=${1:-$HERE/../../build}
MESHES=${2:-$HERE/../../../shared/data/meshes}
REPEAT=${REPEAT:-3}
KCVT="$BUILD/bin/kcvt"
RUN=""
[ -n "${DISPLAY:-}" ] || RUN="xvfb-run -a"
mkdir -p "$HERE/images"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
out="$HERE/results.md"
{
  echo "# Curvature-dominant segmentation of the shared meshes"
  echo
  echo "\`kcvt segment MESH -n 2000\` (radius cap for 2000 seeds, lfs computed by the poles),"
  echo "$(nproc) cores, $(date -u +%Y-%m-%d), commit $(git -C "$HERE" rev-parse --short HEAD)."
  echo "Seconds are medians of $REPEAT runs, all threads; peak memory of the whole kcvt process"
  echo "from /usr/bin/time (about 200 MB of it is VTK's libraries; bench_segmentation measures the"
  echo "Core step alone: about 45 MB on these meshes)."
  echo
  echo "| mesh | faces | segments | junction points | incompatible pairs | lfs s | candidates s | incompatibility s | merging s | total s | peak MB |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
} > "$out"
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
for m in toy_elk_vmas fish_vhacd casting_vhacd turbine_cgal; do
  f="$MESHES/$m.off"
  [ -f "$f" ] || { echo "skip $m (no $f)"; continue; }
  for r in $(seq "$REPEAT"); do
    /usr/bin/time -f "%M" -o "$WORK/mem.$r" $RUN "$KCVT" segment "$f" -n 2000 -o "$WORK/$m.vtp" \
      --png "$HERE/images/segments_$m.png" --json > "$WORK/log.$r"
    python3 -c 'import json, sys
d = json.loads(open(sys.argv[1]).read().splitlines()[-1])
print(" ".join(str(d[n]) for n in ("NumberOfSegments", "NumberOfJunctions", "IncompatiblePairs", "LFSSeconds",
      "CandidatesSeconds", "IncompatibilitySeconds", "MergingSeconds", "SegmentationSeconds")))' "$WORK/log.$r" > "$WORK/fields.$r"
  done
  faces=$(sed -n '2p' "$f" | awk '{print $2}')
  read -r segs junc pairs _ <<< "$(cat "$WORK/fields.1")"
  cols=()
  for k in 4 5 6 7 8; do
    cols+=("$(for r in $(seq "$REPEAT"); do awk -v k=$k '{print $k}' "$WORK/fields.$r"; done | median)")
  done
  mem=$(for r in $(seq "$REPEAT"); do echo $(( $(cat "$WORK/mem.$r" | tail -1) / 1024 )); done | median)
  printf '| %s | %s | %s | %s | %s | %.2f | %.2f | %.2f | %.2f | %.2f | %s |\n' "$m" "$faces" "$segs" "$junc" "$pairs" \
    "${cols[0]}" "${cols[1]}" "${cols[2]}" "${cols[3]}" "${cols[4]}" "$mem" >> "$out"
done
{
  echo
  for m in toy_elk_vmas fish_vhacd casting_vhacd turbine_cgal; do
    [ -f "$HERE/images/segments_$m.png" ] && echo "![$m](images/segments_$m.png)"
  done
} >> "$out"
echo "wrote $out"
