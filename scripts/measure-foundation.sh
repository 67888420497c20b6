#!/usr/bin/env bash
# Reproduces the foundation issue's measurements (Release build in build/): build seconds and
# SAH cost of every builder, primary and diffuse Mrays/s with 1 and 2 threads against Embree,
# bytes per triangle and peak RSS. Needs ../shared/scenes. Prints one line per run; JSON files
# go to ${OUT:-/tmp/accelscope-measure}.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/bin/accelscope
OUT=${OUT:-/tmp/accelscope-measure}
mkdir -p "$OUT"
SCENES=${SCENES:-"../shared/scenes/architectural/dabrovic-sponza/sponza.obj ../shared/scenes/scanned/dragon_vrip.ply"}
for scene in $SCENES; do
  name=$(basename "$scene")
  for b in median-spatial median-object sweep-sah binned-sah; do
    for t in 1 2; do
      $BIN build "$scene" --builder "$b" --threads "$t" --json "$OUT/build-$name-$b-$t.json" > /dev/null
      python3 - "$OUT/build-$name-$b-$t.json" "$t" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(f"build {j['scene'].split('/')[-1]:14s} {j['builder']:15s} threads {sys.argv[2]} "
      f"{j['build_seconds']:.3f} s  SAH {j['sah_cost']:.2f}  {j['bytes_per_triangle']:.1f} B/tri  "
      f"peak RSS {j['peak_rss_bytes']/2**20:.0f} MiB")
PY
    done
  done
  for rays in primary diffuse; do
    for t in 1 2; do
      $BIN bench "$scene" --rays "$rays" --threads "$t" --reference embree --packets \
        --json "$OUT/bench-$name-$rays-$t.json" > /dev/null
      python3 - "$OUT/bench-$name-$rays-$t.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
r = j["reference"]
print(f"bench {j['scene'].split('/')[-1]:14s} {j['rays_kind']:8s} threads {j['threads']} "
      f"ours {j['mrays_per_s']:.2f} Mrays/s  embree-1 {r['mrays_per_s']:.2f}  "
      f"embree-8 {r.get('mrays_per_s_packet8', float('nan')):.2f}  ratio {j['ratio']:.2f}  "
      f"agreement {j['agreement']:.6f}  box/ray {j['box_tests_per_ray']:.1f}  "
      f"prim/ray {j['prim_tests_per_ray']:.2f}  hits {j['hits']}")
PY
    done
  done
done
