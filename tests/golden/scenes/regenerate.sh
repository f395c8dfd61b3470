#!/bin/sh
# Rewrite the scene goldens from the current build (after an intended
# change to the scene program, the rasteriser or the PNG writer):
#   tests/golden/scenes/regenerate.sh [path/to/psxgte]
set -e
cd "$(dirname "$0")/../../.."
psxgte=${1:-./build/psxgte}
for scene in examples/scenes/*.scene; do
  name=$(basename "$scene" .scene)
  "$psxgte" scene "$scene" --trace "tests/golden/scenes/$name.trace" \
    --image "tests/golden/scenes/$name.png"
  echo "$name"
done
