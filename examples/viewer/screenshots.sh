#!/usr/bin/env bash
# Regenerates the README's viewer screenshots (docs/img/viewer_*.png) from generated scenes
# (the shared corpus' files may not be redistributed, even as pictures), under xvfb-run:
#   examples/viewer/screenshots.sh BUILD_DIR      (a build with -DDACVOX_BUILD_EXAMPLES=ON)
set -euo pipefail
BUILD="$1"
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
VIEWER="$BUILD/examples/dacvox_viewer"
REF="$BUILD/examples/tests/render_reference"
WORK="$BUILD/screenshots"
OUT="$ROOT/docs/img"
mkdir -p "$WORK" "$OUT"
export MESA_SHADER_CACHE_DIR="$WORK/mesa-cache"
shot() { # name kind size azimuth [viewer flags]
  local name="$1" kind="$2" size="$3" az="$4"; shift 4
  mkdir -p "$WORK/$name"
  "$REF" scene "$WORK/$name" "$kind" "$size"
  xvfb-run -a "$VIEWER" "$WORK/$name/scene.dacvox" --size 384x288 --frames 2 --camera "orbit:$az" \
    --screenshot "$OUT/viewer_$name.png" "$@"
}
shot terrain terrain 128 35:35:0.55
shot menger menger 3 25:25:0.6
shot menger_svdag32 menger 3 25:25:0.6 --baseline
ls -l "$OUT"/viewer_*.png
