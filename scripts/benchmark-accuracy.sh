#!/usr/bin/env bash
# The accuracy benchmark of docs/accuracy.md: for each setting (occluded, dark) a generated scene of
# 21 images x 5 objects over the 15 models (105 instances, every model 7 times, plus false
# positives), stage 2 with the fixed and the float engine for each seed, `grip eval` of both per
# seed (the table, split by visibility, the plot, and every instance's errors), and the fixed-minus-
# float gaps over the seeds (scripts/seed-gaps.py).
# Usage: [SEEDS="1 2 3"] [ESTIMATE_ARGS="--likelihood paper"] scripts/benchmark-accuracy.sh [OUT_DIR]
#   (ESTIMATE_ARGS: further grip estimate options for every run, e.g. another likelihood rule)
#   (default seed 1, out target/bench-accuracy; about 20 minutes per seed on two cores)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/target/bench-accuracy}"
seeds="${SEEDS:-1}"
cd "$root"
cargo build --release -q -p grip-cli
grip="$root/target/release/grip"
mkdir -p "$out"
# the scene folder of a setting (BOP scene id 1 occluded, 2 dark)
scene_of() { if [ "$1" = occluded ]; then echo "$out/$1/000001"; else echo "$out/$1/000002"; fi; }
for preset in occluded dark; do
    rm -rf "${out:?}/$preset"
    "$grip" scene --out "$(scene_of "$preset")" --preset "$preset" --models all --per-image 5 --images 21 --seed 2024
done
for seed in $seeds; do
    for preset in occluded dark; do
        scene=$(scene_of "$preset")
        for engine in fixed float; do
            start=$(date +%s)
            # shellcheck disable=SC2086 # ESTIMATE_ARGS is a list of options
            bash scripts/estimate-scene.sh "$scene" "$engine" "$out/$preset/$engine-s$seed.csv" --seed "$seed" \
                ${ESTIMATE_ARGS:-} > "$out/$preset/$engine-s$seed.log"
            echo "$preset $engine seed $seed: $(( $(date +%s) - start )) s"
        done
        "$grip" eval --scene "$scene" --results "$out/$preset/fixed-s$seed.csv" --results "$out/$preset/float-s$seed.csv" \
            --label fixed --label float --plot "$out/$preset/accuracy-s$seed.png" \
            --instances "$out/$preset/instances-s$seed.csv" | tee "$out/$preset/eval-s$seed.txt"
    done
done
python3 scripts/seed-gaps.py "$out"
