#!/usr/bin/env bash
# Fills .devbench/ (git-ignored) for one call of the device tool (../.library/device): a
# Release CLI with its libpng/libz (and bench/cuda_trace_prep), the 13 thesis models from
# ../shared/corpus/thesis, each also as a default, a --read-cost 1 and a --read-cost 8 blob
# (R/) and encoded seven ways for bench/device_gap.sh (G/), bench/cuda_trace's files for five
# scenes (cuda/), the deep scenes (sphere 1024, terrain 2048) in B/ as default, --read-cost 8
# and 64 blobs, vk_shader_stats and the SPIR-V of every switch that bench/device_ab.sh times,
# and in spv/ the OpenGL SPIR-V of bench/device_spirv_ab.sh's programs. Then, on the card
# (carry .gl and .devbench):
#   cd .devbench && bash device_ab.sh        (or: bash device_gap.sh, bash device_spirv_ab.sh)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
d=$root/.devbench
# .devbench travels as a carried path, so git must ignore it (and .gl, the device README's GL loaders)
ex=$(cd "$root" && realpath -m "$(git rev-parse --git-path info/exclude)")
for p in /.devbench/ /.gl/; do grep -qxF "$p" "$ex" 2>/dev/null || echo "$p" >>"$ex"; done
cmake -S "$root" -B "$root/build-rel" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDACVOX_BUILD_TESTS=OFF \
  -DDACVOX_BUILD_BENCH=ON -DDACVOX_OSMESA_INCLUDE_DIR=OFF -DDACVOX_OSMESA_LIBRARY=OFF \
  -DDACVOX_BUILD_EXAMPLES=OFF -DDACVOX_BUILD_PYTHON=OFF >/dev/null
cmake --build "$root/build-rel" >/dev/null
mkdir -p "$d/lib" "$d/T" "$d/R"
cp "$root/build-rel/tools/cli/dacvox" "$root/bench/device_ab.sh" "$root/bench/device_setup.sh" "$d/"
cp "$root/bench/device_variants.txt" "$d/variants.txt"
cp -L /lib/x86_64-linux-gnu/libpng16.so.16 /lib/x86_64-linux-gnu/libz.so.1 "$d/lib/"
cp "$root/../shared/corpus/thesis/"*.vox "$d/T/"
for m in "$d"/T/*.vox; do
  b=$(basename "$m" .vox)
  "$d/dacvox" convert "$m" "$d/R/${b}_d.dacvox" >/dev/null
  "$d/dacvox" convert "$m" "$d/R/${b}_p.dacvox" --read-cost 8 >/dev/null
  "$d/dacvox" convert "$m" "$d/R/${b}_1.dacvox" --read-cost 1 >/dev/null
done
mkdir -p "$d/B"
for rc in d 8 64; do
  opt=(); [ $rc = d ] || opt=(--read-cost $rc)
  "$d/dacvox" convert gen:sphere:1024 "$d/B/sphere1024_$rc.dacvox" "${opt[@]}" >/dev/null
  "$d/dacvox" convert gen:terrain:2048 "$d/B/terrain2048_$rc.dacvox" "${opt[@]}" >/dev/null
done
# G/: each thesis model encoded seven ways, for bench/device_gap.sh (which names them)
rm -rf "$d/G"; mkdir -p "$d/G"
for m in "$d"/T/*.vox; do
  b=$(basename "$m" .vox)
  while read -r tag opts; do
    "$d/dacvox" convert "$m" "$d/G/${b}_$tag.dacvox" $opts >/dev/null
  done <<'WAYS'
c2
c2p --read-cost 8
c2x --read-cost 64
g2 --geometry-only
g4 --geometry-only --leaf 4
g4p --geometry-only --leaf 4 --read-cost 8
g4x --geometry-only --leaf 4 --read-cost 64
WAYS
done
# cuda/: bench/cuda_trace's files (bench/cuda_trace_prep) for a few scenes
rm -rf "$d/cuda"
for s in menger castle monu3 teapot; do
  mkdir -p "$d/cuda/$s" && "$root/build-rel/bench/cuda_trace_prep" "$d/T/$s.vox" "$d/cuda/$s" >/dev/null
done
mkdir -p "$d/cuda/sphere1024" &&
  "$root/build-rel/bench/cuda_trace_prep" gen:sphere:1024 "$d/cuda/sphere1024" >/dev/null
cp "$root/bench/device_gap.sh" "$root/bench/gap_summary.sh" "$d/"
# The OpenGL SPIR-V of every program bench/device_spirv_ab.sh makes: its benches run once here
# (any GL; tiny frames) to collect their sources, which glslang compiles (bench/gl_spirv.sh).
rm -rf "$d/spv"; mkdir -p "$d/spv"
(cd "$d" && export DACVOX_GPU_SPIRV_DIR="$d/spv" MESA_SHADER_CACHE_DIR="$root/build-rel/mesa-cache" &&
  S="--gpu --cpu none --size 64x48 --warmup 0 --paths orbit --rays primary --frames 1" &&
  ./dacvox bench T/*.vox $S && ./dacvox bench R/*_p.dacvox $S && ./dacvox bench B/*_d.dacvox $S &&
  ./dacvox bench B/*.dacvox $S --no-baseline --variant DVT_NODE_IN_REGISTERS) >/dev/null 2>&1
"$root/bench/gl_spirv.sh" "$d/spv"
cp "$root/bench/device_spirv_ab.sh" "$d/"
cc -std=c99 -O2 -Wall -o "$d/vk_shader_stats" "$root/bench/vk_shader_stats.c" -lvulkan
# vk/ in the CLI's 8 x 4 work groups, vk88/ in the 8 x 8 ones used before the twelfth session
rm -rf "$d/vk" "$d/vk88"
vkset=$(awk '$1 !~ /^#/ && NF == 3 && $2 != "bench" {print $1 "=" $3}' "$root/bench/device_variants.txt")
"$root/bench/vk_shader_stats.sh" "$d/vk" $vkset >/dev/null
VK_GROUP="8 8" "$root/bench/vk_shader_stats.sh" "$d/vk88" $vkset >/dev/null
rm -f "$d"/vk*/*.comp "$d"/vk*/*.log "$d"/vk*/main.glsl
du -sh "$d"
