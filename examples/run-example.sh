#!/usr/bin/env bash
# The bundled example (README, first set-up command): needs no input files.
#   bash examples/run-example.sh FISHBONE_BINARY OUTPUT_DIR
set -euo pipefail
fishbone=${1:?usage: run-example.sh FISHBONE_BINARY OUTPUT_DIR}
out=${2:?usage: run-example.sh FISHBONE_BINARY OUTPUT_DIR}
mkdir -p "$out"

# A box with rolling-ball blends, sampled at random as a scanner would: normal noise all along
# the blends. Measure it and look at it under specular shading.
"$fishbone" generate blend_box --faces 20000 --sampling random --seed 7 -o "$out/box_random.obj"
"$fishbone" generate blend_box --faces 20000 --sampling aligned -o "$out/box_aligned.obj"
for name in box_random box_aligned; do
  "$fishbone" metrics "$out/$name.obj" --json > "$out/$name.json"
  "$fishbone" render "$out/$name.obj" -o "$out/$name.png"
done
echo "example: wrote $out/box_random.{obj,json,png} and $out/box_aligned.{obj,json,png}"
