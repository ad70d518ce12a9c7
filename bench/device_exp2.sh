#!/usr/bin/env bash
# EXPERIMENT, one call of the device tool (bench/device_prepare.sh filled .devbench): the shared
# stack's array sized for more levels than a blob has (DVT_EXP_STACK_LEVELS, ours/var in s<N>.csv)
# and the work group's shape for every structure (DVT_EXP_GROUP_W x _H, g<W>x<H>.csv: ours/SVDAG32
# per run). BUDGET (seconds, default 400): no bench starts after it.
. "$(dirname "$0")/device_setup.sh"
B="--gpu --cpu none --size 1920x1080 --warmup 3 --paths orbit --rays primary --frames 5"
run() { # NAME ARGS...
  local n=$1; shift
  [ $SECONDS -gt ${BUDGET:-400} ] && { echo "skip $n"; return; }
  echo "== $n $(date +%T)"
  timeout 90 ./dacvox "$@" --csv $R/$n.csv > $R/$n.txt 2>&1; echo "rc=$?"; save
}
gm() { awk -F, -v c=$2 '$2 == "ours" && $c > 0 { s += log($c); n++ } END { if (n) printf "%.4f\n", exp(s / n); else print 9 }' "$1"; }
for l in 8 16; do
  run s$l bench T/*.vox $B --no-baseline --variant DVT_EXP_STACK_LEVELS=$l
  echo "stack $l ours/var $(gm $R/s$l.csv 20)" | tee -a $R/gm.txt
done
for g in 8x8 16x4 8x4 16x8 32x4 16x16; do
  DVT_EXP_GROUP_W=${g%x*} DVT_EXP_GROUP_H=${g#*x} run g$g bench T/*.vox B/sphere1024_d.dacvox B/terrain2048_d.dacvox $B
  echo "group $g ours/sv $(gm $R/g$g.csv 16)" | tee -a $R/gm.txt
done
ls $R; date +%T
