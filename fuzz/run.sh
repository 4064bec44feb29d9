#!/usr/bin/env bash
# Runs the libFuzzer targets of fuzz/ (docs/fuzzing.md), each for SECONDS, on a corpus seeded from
# the examples, the test scripts, the bad-input corpus and data/.
#   bash fuzz/run.sh BUILD_DIR SECONDS [TARGET...]
# FUZZ_OPTIONS adds libFuzzer options to every run (for instance -entropic=0).
# BUILD_DIR is a build configured with -DCMAKE_CXX_COMPILER=clang++ -DFISHBONE_FUZZ=ON (the
# targets are built here). Findings (crash-*, timeout-*, oom-*) are left in BUILD_DIR/findings/,
# each target's whole output in BUILD_DIR/TARGET.log; the exit status is 1 when a target found one.
set -euo pipefail
build=${1:?usage: fuzz/run.sh BUILD_DIR SECONDS [TARGET...]}
seconds=${2:?usage: fuzz/run.sh BUILD_DIR SECONDS [TARGET...]}
shift 2
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_script fuzz_mesh_obj fuzz_mesh_off fuzz_mesh_ply fuzz_mesh_stl fuzz_parameter_sets)
fi
cmake --build "$build" -j2 --target fuzz

seed() {  # seed TARGET FILES...: copies the files that exist into the target's corpus
  local corpus=$build/corpus/$1
  shift
  mkdir -p "$corpus"
  for file in "$@"; do
    if [ -f "$file" ]; then cp "$file" "$corpus/seed-$(basename "$file")"; fi
  done
}
seed fuzz_script "$root"/examples/*.fish "$root"/tests/lang_scripts/*.fish \
  "$root"/tests/lang_scripts/modules/*.fish "$root"/tests/bad_inputs/scripts/*.fish \
  "$root"/stdlib/*.fish
for format in obj off ply stl; do
  seed fuzz_mesh_$format "$root"/tests/bad_inputs/meshes/*.$format "$root"/data/part.off
done
seed fuzz_parameter_sets "$root"/tests/bad_inputs/params/*.json

mkdir -p "$build/findings"
failed=()
for target in "${targets[@]}"; do
  echo "== $target: $seconds s"
  status=0
  "$build/fuzz/$target" "$build/corpus/$target" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="$build/findings/$target-" \
    -print_final_stats=1 ${FUZZ_OPTIONS:-} > "$build/$target.log" 2>&1 || status=$?
  grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss|==[0-9]+==|SUMMARY|Done)|cov:" \
    "$build/$target.log" | tail -4 || true
  if [ "$status" -ne 0 ]; then failed+=("$target"); fi
done
if ((${#failed[@]})); then
  echo "fuzz: findings in ${failed[*]} (inputs in $build/findings/, logs in $build/TARGET.log)" >&2
  exit 1
fi
echo "fuzz: no finding"
