#!/usr/bin/env bash
. "$(dirname "$0")/device_setup.sh"
export DVT_EXP_GROUP_W=8 DVT_EXP_GROUP_H=4
B="--gpu --cpu none --size 1920x1080 --warmup 3 --paths orbit --rays primary --frames 5"
L="--define DACVOX_SHARED_STACK=0"
run() { local n=$1; shift; [ $SECONDS -gt ${BUDGET:-330} ] && { echo "skip $n"; return; }
  echo "== $n $(date +%T)"; timeout 150 ./dacvox "$@" --csv $R/$n.csv > $R/$n.txt 2>&1; echo "rc=$?"; save; }
run tr bench T/*.vox R/*_p.dacvox $B $L
run b bench B/*.dacvox $B $L
DVT_EXP_GROUP_W=4 DVT_EXP_GROUP_H=8 run t48 bench T/*.vox B/sphere1024_d.dacvox B/terrain2048_d.dacvox $B $L
DVT_EXP_GROUP_W=8 DVT_EXP_GROUP_H=8 run t88 bench T/*.vox B/sphere1024_d.dacvox B/terrain2048_d.dacvox $B $L
run all bench T/*.vox B/sphere1024_d.dacvox B/terrain2048_d.dacvox --gpu --cpu none --size 1920x1080 --warmup 3 --paths orbit,approach,random --rays primary,shadow --frames 4 $L
ls $R; date +%T
