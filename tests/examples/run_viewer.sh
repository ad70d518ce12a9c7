#!/usr/bin/env bash
# The viewer in scripted mode under xvfb-run: a few frames from a fixed orbit, a screenshot,
# compared with the CPU renderer of the same view (threshold and reasons: run_headless.sh);
# the same with the SVDAG32 baseline (B) against the geometry-only CPU render; and a wrong
# view must fail. Skipped (77) without xvfb-run or when no GL 4.3 context can be had.
set -euo pipefail
VIEWER="$1"; REF="$2"; WORK="$3"; CLI="${4:-}"   # CLI: the dacvox tool, optional
command -v xvfb-run >/dev/null || { echo "no xvfb-run: skipped"; exit 77; }
rm -rf "$WORK"; mkdir -p "$WORK"
export MESA_SHADER_CACHE_DIR="$WORK/mesa-cache"
# Under ASan: the GLX driver, unloaded at exit, leaves 112 bytes LeakSanitizer can only call
# "<unknown module>" (so no suppression can name them); leak checks stay on for the oracle.
VIEWER_ENV=(env "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0")
"$REF" scene "$WORK"
run() { # out.png azimuth [flags...]
  local out="$1" az="$2"; shift 2
  set +e
  xvfb-run -a "${VIEWER_ENV[@]}" "$VIEWER" "$WORK/scene.vox" --size 256x192 --frames 4 --camera "orbit:$az" --screenshot "$out" "$@" \
    >"$out.status" 2>"$out.log"
  local rc=$?
  cat "$out.log" >&2
  set -e
  if [ $rc -eq 77 ]; then echo "no OpenGL 4.3 context under xvfb: skipped"; exit 77; fi
  [ $rc -eq 0 ]
}
run "$WORK/ours_30.png" 30
"$REF" compare "$WORK/scene.vox" "$WORK/ours_30.png" 30 0.5
# The last status line: a positive rate, from the GPU timer or, where the driver's timer does not
# see the dispatch (llvmpipe), from the frame time.
mrays=$(sed -n 's/.* \([0-9.]*\) Mrays\/s (\(GPU timer\|frame time\)).*/\1/p' "$WORK/ours_30.png.status")
cat "$WORK/ours_30.png.status"
awk -v m="${mrays:-0}" 'BEGIN { exit !(m > 0) }' || { echo "viewer: no positive Mrays/s in its status line" >&2; exit 1; }
# Our shader is specialised for the blob, with the local stack, as the CLI's.
grep -q "our shader for .*DACVOX_INNER_LEVELS [0-9]*;" "$WORK/ours_30.png.log" ||
  { echo "viewer: our shader not specialised for the blob" >&2; exit 1; }
if grep -q "DACVOX_SHARED_STACK" "$WORK/ours_30.png.log"; then
  echo "viewer: our shader asks for the shared-memory stack" >&2; exit 1
fi
if [ -n "$CLI" ]; then
  "$CLI" render "$WORK/scene.vox" -o "$WORK/cli_30.png" --size 256x192 --orbit 30 --distance 1 --threads 1
  "$REF" diff "$WORK/cli_30.png" "$WORK/ours_30.png" 0.5
fi
run "$WORK/svdag32_135.png" 135 --baseline
"$REF" compare-grey "$WORK/scene.vox" "$WORK/svdag32_135.png" 135 0.5
if "$REF" compare "$WORK/scene.vox" "$WORK/ours_30.png" 40 0.5; then
  echo "negative control passed: the comparison cannot tell views apart" >&2; exit 1
fi
# The .dacvox path of the loader gives the same picture as the .vox one.
set +e
xvfb-run -a "${VIEWER_ENV[@]}" "$VIEWER" "$WORK/scene.dacvox" --size 256x192 --frames 2 --camera orbit:30 --screenshot "$WORK/blob_30.png"
rc=$?
set -e
[ $rc -eq 0 ]
"$REF" compare "$WORK/scene.dacvox" "$WORK/blob_30.png" 30 0.5
echo "viewer: screenshots match the CPU renderer"
