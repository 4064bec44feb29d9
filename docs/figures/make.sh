#!/usr/bin/env bash
# The pictures of the paper's feature-modeling figures (7, 8, 10) in docs/images/: each script
# here is run into a scratch folder and its meshes rendered at a size fit for the docs.
#   bash docs/figures/make.sh [FISHBONE_BINARY]   (default: build/cli/fishbone)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
fishbone=${1:-$here/../../build/cli/fishbone}
images=$here/../images
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

render() {  # mesh view...
  local mesh=$1; shift
  "$fishbone" render "$scratch/$mesh.obj" -o "$images/$mesh.png" --width 480 --height 360 --view "$@"
}
for script in fig7_round fig10_three_arc fig8_sharpen; do
  "$fishbone" run "$here/$script.fish" --out "$scratch" --quiet > /dev/null
done
for mesh in fig7_before fig7_resampled fig7_rounded fig10_three_arc; do render $mesh 0.8 -0.5 1.5; done
for mesh in fig8_before fig8_sharpened; do render $mesh 1 1.2 0.35; done
