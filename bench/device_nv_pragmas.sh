#!/usr/bin/env bash
# EXPERIMENT, one call of the device tool (bench/device_prepare.sh filled .devbench): NVIDIA's
# GLSL compiler options (#pragma optionNV, switches DVT_NV_* in glsl/dacvox.glsl) timed side by
# side as --variant of our blob's shader (p_<option>.csv: ours/var), on the thesis models and the
# deep default blobs; then the option with the lowest geometric mean of ours/var in every
# structure's shader (DVT_EXP_ALL_DEFINES) against a plain run (all.csv, plain.csv); then the
# 4-level thesis models' --read-cost 8 and default blobs against the local stack and the node in
# registers (q4_*.csv). BUDGET (seconds, default 480): no bench starts after it.
. "$(dirname "$0")/device_setup.sh"
B="--gpu --cpu none --size 1920x1080 --warmup 3 --paths orbit --rays primary --frames 5"
S="T/*.vox B/sphere1024_d.dacvox B/terrain2048_d.dacvox"
run() { # NAME ARGS...
  local n=$1; shift
  [ $SECONDS -gt ${BUDGET:-480} ] && { echo "skip $n"; return; }
  echo "== $n $(date +%T)"
  timeout 90 ./dacvox "$@" --csv $R/$n.csv > $R/$n.txt 2>&1; echo "rc=$?"; save
}
gm() { awk -F, '$2 == "ours" && $20 > 0 { s += log($20); n++ } END { if (n) printf "%.4f\n", exp(s / n); else print 9 }' "$1"; }
for v in UNROLL_ALL UNROLL_NONE IFCVT_ALL IFCVT_NONE STRICT FASTMATH INLINE_NONE; do
  run p_$v bench $S $B --no-baseline --variant DVT_NV_$v
  [ -f $R/p_$v.csv ] && echo "$v $(gm $R/p_$v.csv)" | tee -a $R/gm.txt
done
best=$(sort -k2 -g $R/gm.txt | head -1 | cut -d' ' -f1)
echo "best: $best"
run plain bench $S $B
DVT_EXP_ALL_DEFINES="#define DVT_NV_$best
" run all bench $S $B
P="R/castle_p.dacvox R/chr_knight_p.dacvox R/deer_p.dacvox R/T-Rex_p.dacvox"
D="R/castle_d.dacvox R/chr_knight_d.dacvox R/deer_d.dacvox R/T-Rex_d.dacvox"
run q4_pl bench $P $B --no-baseline --variant DACVOX_SHARED_STACK=0
run q4_pr bench $P $B --no-baseline --variant DVT_NODE_IN_REGISTERS
run q4_dl bench $D $B --no-baseline --variant DACVOX_SHARED_STACK=0
ls $R; date +%T
