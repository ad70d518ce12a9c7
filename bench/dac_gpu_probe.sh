#!/bin/sh
# Builds and runs bench/dac_gpu_probe.cu on a machine with nvcc (run from the repo root).
# The device readers are generated from the C reference readers, not copied by hand.
set -e
out=${OUT:-/tmp}/dac_gpu_probe
mkdir -p "$out"
{
  sed -n '/^uint32_t dv_dac_desc_width/,/^}/p' libdacvox/dac.c
  sed -n '/^static uint32_t read_field/,$p' libdacvox/dac_read.c
  sed -n '/^void dv_rank_mask_and_base/,/^}/p' libdacvox/rank.c
} | sed -e 's/^static uint32_t/__device__ static uint32_t/' \
        -e 's/^uint32_t dv_/__device__ uint32_t gpu_/' \
        -e 's/^void dv_/__device__ void gpu_/' \
        -e 's/dv_dac_desc_width(/gpu_dac_desc_width(/g' \
        -e 's/dv_popcount32(/__popc(/g' > "$out/dac_gpu_mirror.inc"
for f in dac dac_plan dac_read dac_validate rank util; do
  gcc -O2 -std=c99 -Iinclude -Ilibdacvox -DDACVOX_STATIC -c libdacvox/$f.c -o "$out/$f.o"
done
nvcc -O3 -std=c++17 -arch=sm_90 -Iinclude -Ilibdacvox -I"$out" bench/dac_gpu_probe.cu "$out"/*.o -o "$out/probe"
"$out/probe" "$@"
