#!/usr/bin/env bash
# The bundled example (README, first set-up command): needs no input files.
#   bash examples/run-example.sh FISHBONE_BINARY OUTPUT_DIR
set -euo pipefail
fishbone=${1:?usage: run-example.sh FISHBONE_BINARY OUTPUT_DIR}
out=${2:?usage: run-example.sh FISHBONE_BINARY OUTPUT_DIR}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

"$fishbone" run "$here/anti_alias.fish" --out "$out" --timings
echo "example: the outputs are in $out/"
