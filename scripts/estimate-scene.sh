#!/usr/bin/env bash
# Run `grip estimate` for every model of the 15 that a scene's ground truth holds, and concatenate
# the results: scripts/estimate-scene.sh SCENE_DIR ENGINE OUT.csv [extra grip estimate options]
# (GRIP=PATH runs another grip binary, e.g. a saved build, instead of target/release/grip)
set -euo pipefail
scene=$1; engine=$2; out=$3; shift 3
root="$(cd "$(dirname "$0")/.." && pwd)"
grip="${GRIP:-$root/target/release/grip}"
tmp=$(mktemp -d)
ids=$(python3 -c "import json,sys; print(' '.join(sorted({str(e['obj_id']) for v in json.load(open(sys.argv[1])).values() for e in v}, key=int)))" "$scene/scene_gt.json")
for id in $ids; do
    mesh=$(ls "$root"/models/*.obj | while read -r m; do
        if head -1 "$m" | grep -q "(obj_id $id)"; then echo "$m"; fi; done)
    "$grip" estimate --scene "$scene" --mesh "$mesh" --obj-id "$id" --detections "$scene/detections.json" \
        --engine "$engine" --out "$tmp/$id.csv" "$@"
done
{ echo "scene_id,im_id,obj_id,score,R,t,time"; for f in "$tmp"/*.csv; do tail -n +2 "$f"; done; } > "$out"
rm -rf "$tmp"
