#!/usr/bin/env bash
# The bundled examples (README, first set-up command): they need no input files.
#   bash examples/run-example.sh FISHBONE_BINARY OUTPUT_DIR
set -euo pipefail
fishbone=${1:?usage: run-example.sh FISHBONE_BINARY OUTPUT_DIR}
out=${2:?usage: run-example.sh FISHBONE_BINARY OUTPUT_DIR}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

# A real aliased part: every crease of the remeshed fandisk found and sharpened in one run.
"$fishbone" run "$here/repair_part.fish" --allow-path "$here/../data" --out "$out"
# Anti-aliasing: a blended edge of a randomly sampled box resampled on a feature-aligned grid.
"$fishbone" run "$here/anti_alias.fish" --out "$out"
# Feature modeling: the same edge rounded with a fillet of radius 0.25 (LANGUAGE.md's script).
"$fishbone" run "$here/round.fish" --out "$out" --timings
echo "example: the outputs (meshes, pictures, metrics) are in $out/"
