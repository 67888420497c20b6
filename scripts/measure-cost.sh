#!/usr/bin/env bash
# The cost lab's figures (issue 17): `accelscope sweep` on Sponza, the 871k dragon, the armadillo
# and the 2CylinderEngine, primary and diffuse rays, over the BVH's (binned SAH) leaf size and
# K_T, the kd-tree's empty bonus and K_T and the grid's density; prints per sweep the
# correlations of SAH and of (1 - w) SAH + w EPO (best w) with the measured time per ray, and the
# best setting's speed-up over the defaults; then a K_T sweep across kinds (BVH, BVH4, BVH8,
# kd-tree; the grid's defaults) per scene: whether SAH ranks the kinds as the rays do (pooled
# correlation) and which kind is fastest. Usage: scripts/measure-cost.sh [BUILD_DIR] [OUT_DIR]
# (ACROSS_ONLY=1: only the sweeps across kinds).
set -euo pipefail
BIN=${1:-build}/bin/accelscope
OUT=${2:-$(mktemp -d)}
mkdir -p "$OUT"
S=$(cd "$(dirname "$0")/../.." && pwd)/shared/scenes
SCENES=(
    "sponza|$S/architectural/dabrovic-sponza/sponza.obj"
    "dragon|$S/scanned/dragon_vrip.ply"
    "armadillo|$S/scanned/armadillo.off"
    "engine|$S/gltf/2CylinderEngine.glb"
)
SWEEPS=(
    "bvh|max-leaf=1:16:6"
    "bvh|kt=0.25:4:5:log"
    "kdtree|empty-bonus=0:0.9:4"
    "kdtree|kt=0.25:4:5:log"
    "grid|lambda=0.5:16:6:log"
)
printf "%-10s %-8s %-8s %-22s %8s %8s %8s %6s %8s  %s\n" scene rays kind param "sah r" \
    "epo r" "mix r" w speedup best
for entry in "${SCENES[@]}"; do
    [ "${ACROSS_ONLY:-0}" = 1 ] && break
    IFS='|' read -r name scene <<<"$entry"
    [ -f "$scene" ] || { echo "missing $scene" >&2; continue; }
    for rays in primary diffuse; do
        for sw in "${SWEEPS[@]}"; do
            IFS='|' read -r kind param <<<"$sw"
            json="$OUT/$name-$rays-$kind-${param%%=*}.json"
            "$BIN" sweep "$scene" --structure "$kind" --param "$param" --rays "$rays" \
                --width 320 --height 200 --repeat 5 --threads 2 --json "$json" >/dev/null \
                2>"$OUT/err" || { echo "failed: $name $rays $kind $param" >&2; continue; }
            python3 - "$json" "$name" "$rays" "$kind" "$param" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
c = j["correlations"]
f = lambda v: "-" if v is None else f"{v:.3f}"
b = j["best"] or {}
best = ", ".join(f"{k}={v:g}" for k, v in (b.get("params") or {}).items())
print(f"{sys.argv[2]:10} {sys.argv[3]:8} {sys.argv[4]:8} {sys.argv[5]:22} "
      f"{f(c['sah']['pearson']):>8} {f(c['epo']['pearson']):>8} {f(c['combined']['pearson']):>8} "
      f"{c['combined']['w']:6.2f} {b.get('speedup_over_defaults', 0):8.3f}  {best}")
PY
        done
    done
done
printf "\n%-10s %-8s %8s %8s  %-28s %8s  %s\n" scene rays "sah r" "sah rho" "fastest kind" \
    "speedup" "per-kind defaults ns/ray"
for entry in "${SCENES[@]}"; do
    IFS='|' read -r name scene <<<"$entry"
    [ -f "$scene" ] || continue
    for rays in primary diffuse; do
        json="$OUT/$name-$rays-kinds.json"
        "$BIN" sweep "$scene" --kinds bvh,bvh4,bvh8,kdtree,grid --param kt=0.25:4:5:log \
            --rays "$rays" --width 320 --height 200 --repeat 5 --threads 2 --no-epo \
            --json "$json" >/dev/null 2>"$OUT/err" ||
            { echo "failed: $name $rays across kinds" >&2; continue; }
        python3 - "$json" "$name" "$rays" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
c = j["correlations"]["sah"]
f = lambda v: "-" if v is None else f"{v:.3f}"
b = j["best"] or {}
best = f"{b.get('structure', '-')} " + ", ".join(f"{k}={v:g}" for k, v in (b.get("params") or {}).items())
defaults = ", ".join(f"{k['structure']} {k['defaults']['ns_per_ray']:.0f}" for k in j["kinds"])
print(f"{sys.argv[2]:10} {sys.argv[3]:8} {f(c['pearson']):>8} {f(c['spearman']):>8}  {best:28} "
      f"{b.get('speedup_over_fastest_defaults', 0):8.3f}  {defaults}")
PY
    done
done
echo "JSON in $OUT"
