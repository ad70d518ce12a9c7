#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, generates a scene,
# converts it to a .dacvox blob, prints what the library makes of it and renders a picture.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT="$PWD"
"$ROOT/tools/setup-debian.sh"
cmake -S "$ROOT" -B "$ROOT/build/release" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDACVOX_BUILD_TESTS=OFF >/dev/null
cmake --build "$ROOT/build/release" -j "$(nproc)"
DV="$ROOT/build/release/tools/cli/dacvox"
OUT="$ROOT/build/demo"
mkdir -p "$OUT"
"$DV" generate terrain --size 256 --seed 7 -o "$OUT/terrain.vox"
"$DV" info "$OUT/terrain.vox"
"$DV" convert "$OUT/terrain.vox" "$OUT/terrain.dacvox"
"$DV" validate "$OUT/terrain.dacvox"
"$DV" info "$OUT/terrain.dacvox"
"$DV" render "$OUT/terrain.dacvox" -o "$OUT/terrain.png" --size 960x540 --shadows
echo "wrote $OUT/terrain.png"
