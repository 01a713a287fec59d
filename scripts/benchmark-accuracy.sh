#!/usr/bin/env bash
# The accuracy benchmark of docs/results.md: for each setting (occluded, dark) a generated scene of
# 21 images x 5 objects over the 15 models (105 instances, every model 7 times, plus false
# positives), stage 2 with the fixed and the float engine, and `grip eval` of both (the table, split
# by visibility, the plot, and every instance's errors in instances.csv).
# Usage: scripts/benchmark-accuracy.sh [OUT_DIR]   (default target/bench-accuracy; ~20 min)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/target/bench-accuracy}"
cd "$root"
cargo build --release -q -p grip-cli
grip="$root/target/release/grip"
mkdir -p "$out"
for preset in occluded dark; do
    id=$([ "$preset" = occluded ] && echo 000001 || echo 000002)
    scene="$out/$preset/$id"
    rm -rf "$out/$preset"
    "$grip" scene --out "$scene" --preset "$preset" --models all --per-image 5 --images 21 --seed 2024
    for engine in fixed float; do
        start=$(date +%s)
        bash scripts/estimate-scene.sh "$scene" "$engine" "$out/$preset/$engine.csv" > "$out/$preset/$engine.log"
        echo "$preset $engine: $(( $(date +%s) - start )) s"
    done
    "$grip" eval --scene "$scene" --results "$out/$preset/fixed.csv" --results "$out/$preset/float.csv" \
        --plot "$out/$preset/accuracy.png" --instances "$out/$preset/instances.csv" | tee "$out/$preset/eval.txt"
done
