#!/usr/bin/env bash
# The wide BVHs and their SIMD kernels against Embree 3 on the same rays (issue: CPU SIMD
# traversal): for each scene and ray kind, bvh4 and bvh8 `simd`, `packet` on primary rays and
# `stream` on diffuse rays,
# each `bench --reference embree --packets` (rtcIntersect1 and rtcIntersect8 in the same run), then
# a table of Mrays/s, same-run ratios, build seconds and per-ray tests. Release build in build/.
#   scripts/measure-wide.sh [THREADS] [REPEAT]      (default 1 thread, best of 5)
set -euo pipefail
cd "$(dirname "$0")/.."
THREADS=${1:-1}
REPEAT=${2:-5}
BIN=build/bin/accelscope
S=../shared/scenes
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
SCENES=(
    "sponza|$S/architectural/dabrovic-sponza/sponza.obj|"
    "sponza-inside|$S/architectural/dabrovic-sponza/sponza.obj|-12,3,0,12,5,0,70"
    "bunny|$S/scanned/stanford-bunny.obj|"
    "dragon|$S/scanned/dragon_vrip.ply|"
    "teapot-stadium|procedural:teapot-stadium:200000|"
    "armadillo|$S/scanned/armadillo.off|"
    "engine|$S/gltf/2CylinderEngine.glb|"
)
n=0
for entry in "${SCENES[@]}"; do
    IFS='|' read -r name scene camera <<<"$entry"
    [ "${scene#procedural:}" != "$scene" ] || [ -f "$scene" ] || continue
    for rays in primary diffuse; do
        runs=("bvh4 simd" "bvh8 simd")
        [ "$rays" = primary ] && runs+=("bvh4 packet" "bvh8 packet")
        [ "$rays" = diffuse ] && runs+=("bvh4 stream" "bvh8 stream")
        for run in "${runs[@]}"; do
            read -r structure traversal <<<"$run"
            n=$((n + 1))
            "$BIN" bench "$scene" --structure "$structure" --traversal "$traversal" \
                --rays "$rays" --width 640 --height 400 --threads "$THREADS" --repeat "$REPEAT" \
                ${camera:+--camera "$camera"} --reference embree --packets \
                --json "$OUT/$n.json" >/dev/null 2>&1 || echo "failed: $name $rays $run" >&2
            echo "$name" >"$OUT/$n.name"
        done
    done
done
python3 - "$OUT" "$n" <<'PY'
import json, sys
out, n = sys.argv[1], int(sys.argv[2])
print(f"{'scene':15} {'rays':8} {'ours':12} {'kernel':16} {'Mrays/s':>8} {'e1':>7} {'e8':>7} "
      f"{'/e1':>6} {'/e8':>6} {'agree':>6} {'build':>7} {'e.build':>7} {'box/ray':>7} {'tri/ray':>7}")
for i in range(1, n + 1):
    try:
        j = json.load(open(f"{out}/{i}.json"))
    except OSError:
        continue
    name = open(f"{out}/{i}.name").read().strip()
    r = j["reference"]
    e1, e8 = r["mrays_per_s"], r.get("mrays_per_s_packet8", 0.0)
    print(f"{name:15} {j['rays_kind']:8} {j['structure'] + ' ' + j['traversal']:12} "
          f"{j['kernel'][:16]:16} {j['mrays_per_s']:8.2f} {e1:7.2f} {e8:7.2f} "
          f"{j['mrays_per_s'] / e1:6.3f} {j['mrays_per_s'] / e8 if e8 else 0:6.3f} "
          f"{j['agreement']:6.4f} {j['build_seconds']:7.3f} {r['build_seconds']:7.3f} "
          f"{j['box_tests_per_ray']:7.2f} {j['prim_tests_per_ray']:7.2f}")
PY
