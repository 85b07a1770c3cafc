#!/usr/bin/env bash
# Regenerates the maps bundled under maps/ with kinonav's own polygon-world generator.
# tests/map/PolygonWorldGeneratorTest.cpp (BundledMaps) checks that the files match these commands.
# usage: scripts/make-maps.sh [BUILD_DIR]   (default build/)
set -euo pipefail
cd "$(dirname "$0")/.."
kinonav="./${1:-build}/kinonav"
"$kinonav" make-map --seed 1 --size 30 --out maps/polygon_world_30m.yaml --png maps/polygon_world_30m.png
"$kinonav" make-map --seed 2 --size 20 --out maps/polygon_world_20m.yaml
"$kinonav" make-map --seed 3 --size 30 --obstacles 65 --max-radius 2.4 --min-gap 0.9 --out maps/polygon_world_30m_dense.yaml
