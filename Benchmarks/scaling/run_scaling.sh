#!/usr/bin/env bash
# Speed-up of 2 threads over 1 and of 2 MPI ranks over 1 for a kappa-CVT remesh at N = 8000
# (Toy Elk and fish), with the peak memory of each rank; writes results.md (medians of
# REPEAT runs).   Benchmarks/scaling/run_scaling.sh [BUILD_DIR] [MESH_DIR]
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
BUILD=${1:-$HERE/../../build}
MESHES=${2:-$HERE/../../../shared/data/meshes}
REPEAT=${REPEAT:-3}
N=${N:-8000}
PLUGIN="$BUILD/lib/paraview-5.11/plugins/KappaCVT/KappaCVT.so"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
field() { python3 -c 'import json, sys; print(json.loads(sys.argv[1])[sys.argv[2]])' "$1" "$2"; }

out="$HERE/results.md"
{
  echo "# Scaling of a kappa-CVT remesh (N = $N)"
  echo
  echo "$(nproc) cores, $(date -u +%Y-%m-%d), commit $(git -C "$HERE" rev-parse --short HEAD); medians of $REPEAT runs."
  echo "Threads: \`kcvt remesh --threads T\` (stage times from the remesher). Ranks:"
  echo "\`mpirun -np R pvbatch remesh_mpi.py\` with 1 thread per rank; peak RSS per rank (MB)."
  echo
  echo "| mesh | run | pipeline s | lfs s | curvature s | segmentation s | cvt s | stitch s | quality s | speed-up | peak MB per rank | homeomorphic |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
} > "$out"
for m in toy_elk_vmas fish_vhacd; do
  f="$MESHES/$m.off"
  [ -f "$f" ] || continue
  base=""
  for run in "threads 1" "threads 2" "ranks 1" "ranks 2"; do
    set -- $run
    : > "$WORK/rows"
    for r in $(seq "$REPEAT"); do
      if [ "$1" = threads ]; then
        /usr/bin/time -f "%M" -o "$WORK/mem.0" "$BUILD/bin/kcvt" remesh "$f" -n "$N" -o "$WORK/o.off" --threads "$2" --json 2>/dev/null | tail -1 > "$WORK/row"
        mem=$(( $(tail -1 "$WORK/mem.0") / 1024 ))
      else
        rm -f "$WORK"/mem.*
        mpirun --allow-run-as-root --oversubscribe -np "$2" sh -c \
          "/usr/bin/time -f %M -o $WORK/mem.\${OMPI_COMM_WORLD_RANK:-0} pvbatch $HERE/remesh_mpi.py $PLUGIN $f $N 1" 2>/dev/null \
          | grep '^RESULT ' | sed 's/^RESULT //' > "$WORK/row"
        mem=$(for k in "$WORK"/mem.*; do echo $(( $(tail -1 "$k") / 1024 )); done | paste -sd/)
      fi
      echo "$(cat "$WORK/row")|$mem" >> "$WORK/rows"
    done
    cols=()
    for k in PipelineSeconds LFSSeconds CurvatureSeconds SegmentationSeconds CVTSeconds StitchSeconds QualitySeconds; do
      cols+=("$(while IFS='|' read -r row mem; do field "$row" $k; done < "$WORK/rows" | median)")
    done
    homeo=$(head -1 "$WORK/rows" | cut -d'|' -f1)
    homeo=$(field "$homeo" Homeomorphic)
    mem=$(head -1 "$WORK/rows" | cut -d'|' -f2)
    [ -n "$base" ] && [ "$2" = 1 ] && base=""
    [ -z "$base" ] && base=${cols[0]}
    speedup=$(python3 -c "print(f'{$base / ${cols[0]}:.2f}')")
    printf '| %s | %s %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %s | %s | %s |\n' "$m" "$1" "$2" \
      "${cols[@]}" "$speedup" "$mem" "$homeo" >> "$out"
  done
done
echo "wrote $out"
