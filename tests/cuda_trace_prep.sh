#!/usr/bin/env bash
# test_cuda_trace_prep: bench/cuda_trace_prep writes what bench/cuda_trace.cu reads - the blob
# exactly as `dacvox convert` writes it, a level table of 20 x 16 words, a non-empty SVDAG32,
# 12 floats per frame, and the blob's specialisation as nvcc flags (those `dacvox info` prints) -
# and refuses a bad frame count.
#   tests/cuda_trace_prep.sh PREP DACVOX OUTDIR
set -euo pipefail
prep=${1:?usage: cuda_trace_prep.sh PREP DACVOX OUTDIR}
cli=${2:?}
out=${3:?}
rm -rf "$out"
mkdir -p "$out/p"
"$prep" gen:menger:2 "$out/p" 64 48 3
"$cli" convert gen:menger:2 "$out/blob.dacvox" >/dev/null
cmp "$out/p/ours.bin" "$out/blob.dacvox"
size() { stat -c %s "$1"; }
[ "$(size "$out/p/levels.bin")" = $((20 * 16 * 4)) ] || { echo "levels.bin: $(size "$out/p/levels.bin") bytes"; exit 1; }
[ "$(size "$out/p/frames.bin")" = $((3 * 48)) ] || { echo "frames.bin: $(size "$out/p/frames.bin") bytes"; exit 1; }
[ -s "$out/p/svdag32.bin" ] || { echo "svdag32.bin is empty"; exit 1; }
[ "$(cat "$out/p/info.txt")" = "64 48 3" ] || { echo "info.txt: $(cat "$out/p/info.txt")"; exit 1; }
want=$("$cli" info "$out/blob.dacvox" | sed -n 's/^glsl defines: *//p' | sed 's/, /\n/g' | sed 's/^\([A-Z_]*\) \(.*\)$/-D\1=\2/' | tr '\n' ' ')
[ "$(cat "$out/p/ours.defines")" = "$want" ] || { echo "ours.defines '$(cat "$out/p/ours.defines")', want '$want'"; exit 1; }
grep -qx -- "-DDACVOX_INNER_LEVELS=[0-9]*" "$out/p/svdag32.defines" || { echo "svdag32.defines: $(cat "$out/p/svdag32.defines")"; exit 1; }
if "$prep" gen:menger:2 "$out/p" 64 48 0 2>/dev/null; then echo "0 frames accepted"; exit 1; fi
echo "cuda_trace_prep: the files bench/cuda_trace.cu reads"
