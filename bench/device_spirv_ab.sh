#!/usr/bin/env bash
# One call of the device tool (bench/device_prepare.sh filled .devbench, spv/ included): every
# bench twice on one warm card, its programs compiled from GLSL (g*.csv) and loaded from the
# OpenGL SPIR-V that glslang made of the same sources (s*.csv, DACVOX_GPU_SPIRV_DIR=spv; "comp="
# counts spv/'s sources, which grows when a program had no module); saved after each into
# $OUT/r.tgz, with the NV assembly of menger's programs from SPIR-V (dump/).
#   T: thesis models, ours, SVDAG32, thesis     D: sphere 1024, terrain 2048 (default blobs)
#   B: the deep blobs, ours against DVT_NODE_IN_REGISTERS   R: thesis models, --read-cost 8
# BUDGET (seconds, default 330): no bench starts after it.
. "$(dirname "$0")/device_setup.sh"
B="--gpu --cpu none --size 1920x1080 --warmup 3 --paths orbit --rays primary --frames 5"
S=$PWD/spv
run() { # NAME SPIRV(0/1) ARGS...
  local n=$1 s=$2; shift 2
  [ $SECONDS -gt ${BUDGET:-330} ] && { echo "skip $n"; return; }
  date +%T; echo "== $n"
  if [ $s = 1 ]; then DACVOX_GPU_SPIRV_DIR=$S timeout 150 ./dacvox "$@" --csv $R/$n.csv > $R/$n.txt 2>&1
  else timeout 150 ./dacvox "$@" --csv $R/$n.csv > $R/$n.txt 2>&1; fi
  echo "rc=$? comp=$(ls $S/*.comp | wc -l)"; head -1 $R/$n.txt; save
}
run gT 0 bench T/*.vox $B
run sT 1 bench T/*.vox $B
run gD 0 bench B/sphere1024_d.dacvox B/terrain2048_d.dacvox $B
run sD 1 bench B/sphere1024_d.dacvox B/terrain2048_d.dacvox $B
run gB 0 bench B/*.dacvox $B --no-baseline --variant DVT_NODE_IN_REGISTERS
run sB 1 bench B/*.dacvox $B --no-baseline --variant DVT_NODE_IN_REGISTERS
run gR 0 bench R/*_p.dacvox $B
run sR 1 bench R/*_p.dacvox $B
mkdir -p $R/dump
DACVOX_GPU_DUMP_DIR=$R/dump DACVOX_GPU_SPIRV_DIR=$S timeout 60 ./dacvox bench T/menger.vox $B --frames 1 > /dev/null 2>&1
save; ls -la $R $R/dump; date +%T
