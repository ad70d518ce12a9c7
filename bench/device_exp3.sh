#!/usr/bin/env bash
. "$(dirname "$0")/device_setup.sh"
export DVT_EXP_GROUP_W=8 DVT_EXP_GROUP_H=4
B="--gpu --cpu none --size 1920x1080 --warmup 3 --paths orbit --rays primary --frames 5"
run() { local n=$1; shift; [ $SECONDS -gt ${BUDGET:-400} ] && { echo "skip $n"; return; }
  echo "== $n $(date +%T)"; timeout 150 ./dacvox "$@" --csv $R/$n.csv > $R/$n.txt 2>&1; echo "rc=$?"; save; }
run dl bench B/*.dacvox $B --no-baseline --variant DACVOX_SHARED_STACK=0
run ds bench B/*.dacvox $B --no-baseline --variant DACVOX_SHARED_STACK=1
run tl bench T/*.vox $B --no-baseline --variant DACVOX_SHARED_STACK=0
run rp bench R/*_p.dacvox $B
run all bench T/*.vox B/sphere1024_d.dacvox B/terrain2048_d.dacvox --gpu --cpu none --size 1920x1080 --warmup 3 --paths orbit,approach,random --rays primary,shadow --frames 4
ls $R; date +%T
