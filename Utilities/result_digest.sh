#!/usr/bin/env bash
# Digests of the remeshes of a fixed set of cases, to check that a change leaves the
# results bit-identical (a refactoring must): run it on the build before and after, and
# compare the two listings.
#   Utilities/result_digest.sh BUILD_DIR [OUT_DIR]
# Needs ../shared/data/meshes (KAPPACVT_MESHES overrides). Prints "case sha256 V F".
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=$(cd "${1:?usage: result_digest.sh BUILD_DIR [OUT_DIR]}" && pwd)
OUT=${2:-$(mktemp -d)}
MESHES=${KAPPACVT_MESHES:-$ROOT/../shared/data/meshes}
KCVT="$BUILD/bin/kcvt"
mkdir -p "$OUT"
# name  mesh  N  extra options
CASES=(
  "elk1000        toy_elk_vmas 1000"
  "elk500fixed    toy_elk_vmas 500  --fixed-count"
  "casting1000    casting_vhacd 1000"
  "turbine800     turbine_cgal 800"
  "fish1000       fish_vhacd 1000"
  "elk2000uniform toy_elk_vmas 2000 --method uniform"
  "fish1000lfs    fish_vhacd 1000 --method lfs"
  "elk1000nofit   toy_elk_vmas 1000 --no-fit --no-relax"
)
for c in "${CASES[@]}"; do
  read -r name mesh n extra <<<"$c"
  # shellcheck disable=SC2086
  "$KCVT" remesh "$MESHES/$mesh.off" -n "$n" -o "$OUT/$name.off" --threads 2 $extra \
    >"$OUT/$name.log" 2>&1 || { echo "$name FAILED (see $OUT/$name.log)"; continue; }
  read -r v f _ < <(sed -n 2p "$OUT/$name.off")
  echo "$name $(sha256sum "$OUT/$name.off" | cut -c1-16) $v $f"
done
