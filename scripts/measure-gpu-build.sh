#!/usr/bin/env bash
# GPU BVH build times (issue 18): the 871k dragon and a procedural 10M-triangle soup built with
# the CPU's lbvh and binned-sah and with gpu-lbvh (compute passes) and gpu-sah (VBHH13's task
# pool); on llvmpipe without a GPU, for information. Prints per build the wall time, the GPU
# passes' time and Mtri/s, the SAH cost, and for gpu-lbvh whether its tree equals lbvh's, for
# gpu-sah its cost over binned-sah's and the pool's task records and worker dispatches. Then
# DACRT through the same pool (bench --traversal dacrt --device gpu) on the dragon's primary and
# diffuse rays: its Mrays/s against the GPU BVH stack kernel on the same rays, in the same run.
# Usage: scripts/measure-gpu-build.sh [BUILD_DIR] (THREADS=N: CPU threads, default all;
# DACRT_SIZE=WxH: the image, default 1280x800; DACRT_ONLY=1: skip the builds).
set -euo pipefail
BIN=${1:-build}/bin/accelscope
S=$(cd "$(dirname "$0")/../.." && pwd)/shared/scenes
OUT=$(mktemp -d)
SCENES=("dragon|$S/scanned/dragon_vrip.ply" "soup-10M|procedural:soup:10000000")
printf "%-10s %-11s %9s %9s %9s %10s  %s\n" scene builder "wall s" "gpu s" "Mtri/s" "SAH" note
if [ -z "${DACRT_ONLY:-}" ]; then
for entry in "${SCENES[@]}"; do
    IFS='|' read -r name scene <<<"$entry"
    case "$scene" in procedural:*) ;; *) [ -f "$scene" ] || { echo "missing $scene" >&2; continue; } ;; esac
    for b in lbvh binned-sah gpu-lbvh gpu-sah; do
        json="$OUT/$name-$b.json"
        "$BIN" build "$scene" --builder "$b" ${THREADS:+--threads $THREADS} --json "$json" \
            >/dev/null 2>"$OUT/err" || { echo "failed: $name $b: $(cat "$OUT/err")" >&2; continue; }
        python3 - "$json" "$name" "$b" "$OUT/$name-lbvh.json" "$OUT/$name-binned-sah.json" <<'PY'
import json, os, sys
j = json.load(open(sys.argv[1]))
g = j.get("gpu", {})
n = j["triangles"]
wall = j["build_seconds"]
gpu_s = g.get("seconds", 0.0)
mtri = n / (gpu_s if gpu_s > 0 else wall) * 1e-6
note = ""
if g:
    note = f"timed by {g['timed_by']}, {g['dispatches']} dispatches, upload {g['upload_seconds']:.3f} s"
    if "pool_tasks" in g and g["pool_tasks"]:
        note += f"; {g['pool_tasks']} tasks over {g['pool_rounds']} worker dispatches"
        if os.path.exists(sys.argv[5]):
            ref = json.load(open(sys.argv[5]))["sah_cost"]
            note += f"; SAH {j['sah_cost'] / ref:.4f}x binned-sah's"
    elif os.path.exists(sys.argv[4]):
        l = json.load(open(sys.argv[4]))
        same = l["nodes"] == j["nodes"] and abs(l["sah_cost"] - j["sah_cost"]) <= 1e-9 * l["sah_cost"]
        note += "; tree " + ("equals lbvh's" if same else f"differs from lbvh's (SAH {l['sah_cost']:.4f})")
print(f"{sys.argv[2]:10} {sys.argv[3]:11} {wall:9.3f} {gpu_s:9.4f} {mtri:9.1f} {j['sah_cost']:10.4f}  {note}")
PY
    done
done
fi

SIZE=${DACRT_SIZE:-1280x800}
DRAGON=$S/scanned/dragon_vrip.ply
if [ -f "$DRAGON" ]; then
    printf "\n%-10s %-8s %11s %11s %8s %9s %8s  %s\n" scene rays "dacrt Mr/s" "stack Mr/s" ratio cells batches agreement
    for rays in primary diffuse; do
        json="$OUT/dacrt-$rays.json"
        "$BIN" bench "$DRAGON" --traversal dacrt --device gpu --rays "$rays" --width "${SIZE%x*}" \
            --height "${SIZE#*x}" --repeat 3 ${THREADS:+--threads $THREADS} --json "$json" \
            >/dev/null 2>"$OUT/err" || { echo "failed: dacrt $rays: $(cat "$OUT/err")" >&2; continue; }
        python3 - "$json" "$rays" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
d = j["dacrt"]
print(f"{'dragon':10} {sys.argv[2]:8} {j['mrays_per_s']:11.3f} {j['gpu_kernel']['mrays_per_s']:11.3f} "
      f"{j['dacrt_over_kernel']:8.3f} {d['tasks']:9d} {d['batches']:8d}  {j['agreement_cpu']:.6f} "
      f"({d['box_tests'] / j['rays']:.1f} cell, {d['prim_tests'] / j['rays']:.1f} triangle tests per ray; {j['gpu_renderer']})")
PY
    done
fi
