#!/usr/bin/env bash
# Issue 4's table: build time, cost and primary / diffuse Mrays/s of every kd-tree traversal, the
# grid and the BVH (stack traversal) on the shared scenes, one thread, best of 3 after a warm-up.
# Usage: scripts/measure-structures.sh [WIDTH HEIGHT]   (default 640 400 rays per batch)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/bin/accelscope
S=../shared/scenes
W=${1:-640}
H=${2:-400}
scenes=("$S/architectural/dabrovic-sponza/sponza.obj" "$S/scanned/stanford-bunny.obj"
        "$S/scanned/dragon_vrip.ply" "procedural:teapot-stadium")
runs=("bvh stack" "kdtree sequential" "kdtree recursive" "kdtree restart" "kdtree push-down"
      "kdtree ropes" "grid dda")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf "%-16s %-8s %-11s %9s %9s %10s %10s %9s %9s\n" scene structure traversal build_s cost \
    primary diffuse box/ray steps/ray
for scene in "${scenes[@]}"; do
    for run in "${runs[@]}"; do
        set -- $run
        for rays in primary diffuse; do
            "$BIN" bench "$scene" --structure "$1" --traversal "$2" --rays $rays --threads 1 \
                --repeat 3 --width "$W" --height "$H" --json "$tmp/$rays.json" > /dev/null
        done
        python3 - "$scene" "$1" "$2" "$tmp" <<'PY'
import json, os, sys
scene, kind, trav, tmp = sys.argv[1:]
p = json.load(open(os.path.join(tmp, "primary.json")))
d = json.load(open(os.path.join(tmp, "diffuse.json")))
print(f"{os.path.basename(scene)[:16]:<16} {kind:<8} {trav:<11} {p['build_seconds']:9.3f} "
      f"{p['stats']['sah_cost']:9.2f} {p['mrays_per_s']:10.3f} {d['mrays_per_s']:10.3f} "
      f"{p['box_tests_per_ray']:9.2f} {p['steps_per_ray']:9.2f}")
PY
    done
done
