#!/usr/bin/env bash
# The headless example's PNG against the CPU renderer of the same view, from two azimuths,
# for the .dacvox it reads; a wrong view (10 degrees off) must fail the same comparison.
# Threshold: mean |GPU - CPU| <= 0.5 per channel (0..255). The shader repeats the CPU's float
# operations (precise, no fused multiply-add) over the same traversal, so the images should be
# equal but for a few pixels whose ray grazes an edge; any error in camera, palette or shading
# moves the mean by several units (the negative control prints how far).
set -euo pipefail
HEADLESS="$1"; REF="$2"; WORK="$3"; CLI="${4:-}"   # CLI: the dacvox tool, optional
rm -rf "$WORK"; mkdir -p "$WORK"
export MESA_SHADER_CACHE_DIR="$WORK/mesa-cache"
"$REF" scene "$WORK"
for az in 30 135; do
  set +e
  "$HEADLESS" "$WORK/scene.dacvox" "$WORK/headless_$az.png" 256 192 "$az"
  rc=$?
  set -e
  if [ $rc -eq 77 ]; then echo "no OpenGL 4.3 context: skipped"; exit 77; fi
  [ $rc -eq 0 ]
  "$REF" compare "$WORK/scene.dacvox" "$WORK/headless_$az.png" "$az" 0.5 "$WORK/cpu_$az.png"
  if [ -n "$CLI" ]; then
    "$CLI" render "$WORK/scene.dacvox" -o "$WORK/cli_$az.png" --size 256x192 --orbit "$az" --distance 1 --threads 1
    "$REF" diff "$WORK/cli_$az.png" "$WORK/headless_$az.png" 0.5
  fi
done
if "$REF" compare "$WORK/scene.dacvox" "$WORK/headless_30.png" 40 0.5; then
  echo "negative control passed: the comparison cannot tell views apart" >&2; exit 1
fi
echo "headless: GPU images match the CPU renderer"
