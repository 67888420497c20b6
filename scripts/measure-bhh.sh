#!/usr/bin/env bash
# Issue 5's table: SAH cost, build seconds and primary / diffuse Mrays/s (BVH stack traversal) of
# binned SAH, sweep SAH, spatial median, median + BHH13, binned + BHH13, BHH15 sequential and
# parallel on the shared scenes. Builds and tracing on one thread (`bench --threads 1`), K_T = K_I
# = 1, max leaf 4; best of 2 timed tracing passes after a warm-up. BHH15 parallel is built once
# more with 2 threads (`build --threads 2`) for its parallel build time.
# Usage: scripts/measure-bhh.sh [WIDTH HEIGHT]   (default 640 400 rays per batch)
# Runs about 10 minutes on the 2-core development machine. Prints a markdown table.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/bin/accelscope
S=../shared/scenes
W=${1:-640}
H=${2:-400}
scenes=("$S/scanned/stanford-bunny.obj" "$S/scanned/dragon_vrip_res2.ply" "$S/scanned/dragon_vrip.ply"
        "$S/architectural/dabrovic-sponza/sponza.obj" "$S/scanned/armadillo.off"
        "$S/gltf/2CylinderEngine.glb")
trees=("binned-sah|--builder binned-sah" "sweep-sah|--builder sweep-sah"
       "median-spatial|--builder median-spatial"
       "median+BHH13|--builder insertion-opt --from median-spatial"
       "binned+BHH13|--builder insertion-opt --from binned-sah"
       "BHH15 seq|--builder incremental" "BHH15 par|--builder incremental --parallel")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| scene | tree | build s (1 thr) | SAH cost | cost / binned | primary Mrays/s | diffuse Mrays/s | note |"
echo "|---|---|---:|---:|---:|---:|---:|---|"
for scene in "${scenes[@]}"; do
    rm -f "$tmp/binned.cost"
    for entry in "${trees[@]}"; do
        name=${entry%%|*}
        args=${entry#*|}
        for rays in primary diffuse; do
            # shellcheck disable=SC2086
            "$BIN" bench "$scene" $args --rays $rays --threads 1 --repeat 2 --width "$W" \
                --height "$H" --json "$tmp/$rays.json" > /dev/null
        done
        note=""
        if [[ $name == "BHH15 par" ]]; then
            # shellcheck disable=SC2086
            "$BIN" build "$scene" $args --threads 2 --json "$tmp/par.json" > /dev/null
            note=$(python3 -c "import json,sys; j=json.load(open(sys.argv[1])); \
print(f\"2 threads: {j['build_seconds']:.3f} s\")" "$tmp/par.json")
        fi
        python3 - "$scene" "$name" "$tmp" "$note" <<'PY'
import json, os, sys
scene, name, tmp, note = sys.argv[1:]
p = json.load(open(os.path.join(tmp, "primary.json")))
d = json.load(open(os.path.join(tmp, "diffuse.json")))
cost = p["stats"]["sah_cost"]
ref_path = os.path.join(tmp, "binned.cost")
if name == "binned-sah":
    open(ref_path, "w").write(str(cost))
ref = float(open(ref_path).read())
print(f"| {os.path.basename(scene)} | {name} | {p['build_seconds']:.3f} | {cost:.2f} | "
      f"{cost / ref:.3f} | {p['mrays_per_s']:.3f} | {d['mrays_per_s']:.3f} | {note} |")
PY
    done
done
