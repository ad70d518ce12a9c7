#!/usr/bin/env bash
# One call of the device tool (bench/device_prepare.sh filled .devbench): the driver's shader
# statistics, then side-by-side benches on the card, saved after each into $OUT/r.tgz:
#   vk.tsv        vk_shader_stats of ours (generic), SVDAG32, thesis and the vk/both sets of
#                 device_variants.txt, in 8 x 4 work groups (vk88.tsv: the same in 8 x 8: does
#                 the driver give one-warp groups other registers?)
#   v<i>.csv      ours against bench/both variant i (--variant: both shaders take turns)
#   a.csv         ours (specialised per blob), SVDAG32 and thesis on the thesis models
#   b.csv         the same on the default, --read-cost 1 and --read-cost 8 blobs of those models
#   c.csv         ours and SVDAG32 on sphere 1024 and terrain 2048 (no thesis DAC)
#   d.csv         ours on their --read-cost 8 and 64 blobs (B/), against c.csv's default blobs
#   e.csv         ours on the thesis models' --read-cost 8 blobs (no unique children) against the
#                 shared stack (variant), in the default 8 x 4 work groups
#   f.csv         the thesis models and the deep scenes in 8 x 8 work groups (--group 8x8), the
#                 shape before the twelfth session, against a.csv's and c.csv's 8 x 4
#   g<W>x<H>.csv  the same in other groups of one warp (16x2, 32x1, 4x8; 4x8 was within 2% of
#                 8x4 on an H200)
#   q.csv         with QUICK=1 only: ours, generic (variant), SVDAG32 and thesis, thesis models
. "$(dirname "$0")/device_setup.sh"
vk() { ./vk_shader_stats vk/*.spv > $R/vk.tsv 2> $R/vk.err && ./vk_shader_stats vk88/*.spv > $R/vk88.tsv 2>> $R/vk.err; }
vk || { export VK_DRIVER_FILES=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json; vk; }
cat $R/vk.err; grep -i "regist\|spill\|local\|instr" $R/vk.tsv | head -40; save
B="--gpu --cpu none --size 1920x1080 --warmup 3 --paths orbit --rays primary"
# QUICK=1 (little device time left): one run - ours specialised, the generic shader as the
# variant, SVDAG32 and thesis, side by side - then stop
if [ "${QUICK:-0}" = 1 ]; then
  timeout ${LIMIT_Q:-150} ./dacvox bench T/*.vox $B --frames 5 --variant-generic --csv $R/q.csv 2>&1 | tail -16; save
  exit 0
fi
q() { grep -v "Mrays/s$" | grep -iv "^scene\\|gltimer" | tail -4; date +%T; }
variant() { # I NAME SWITCHES
  local args
  if [ "$3" = generic ]; then args=--variant-generic; else args=$(for d in ${3//,/ }; do echo --variant $d; done); fi
  echo "== variant $1 $2 $3" | tee -a $R/variants.txt
  timeout 60 ./dacvox bench T/*.vox $B --frames 5 --no-baseline $args --csv $R/v$1.csv 2>&1 | q
  save
}
i=0
while read -r name where defs; do
  case $name in ''|'#'*) continue;; esac
  [ "$where" = vk ] && continue
  i=$((i+1)); variant $i "$name" "$defs"
  if [ $i = 1 ]; then
    timeout ${LIMIT_A:-150} ./dacvox bench T/*.vox $B --frames 8 --csv $R/a.csv 2>&1 | q; save
    timeout ${LIMIT_B:-150} ./dacvox bench R/*.dacvox $B --frames 4 --csv $R/b.csv 2>&1 | q; save
  fi
done < variants.txt
timeout ${LIMIT_C:-120} ./dacvox bench gen:sphere:1024 gen:terrain:2048 $B --frames 8 --csv $R/c.csv 2>&1 | q; save
timeout ${LIMIT_D:-60} ./dacvox bench B/*.dacvox $B --frames 8 --no-baseline --csv $R/d.csv 2>&1 | q; save
timeout ${LIMIT_E:-60} ./dacvox bench R/*_p.dacvox $B --frames 5 --no-baseline --variant DACVOX_SHARED_STACK=1 \
  --csv $R/e.csv 2>&1 | q; save
timeout ${LIMIT_F:-90} ./dacvox bench T/*.vox gen:sphere:1024 gen:terrain:2048 $B --frames 5 --group 8x8 \
  --csv $R/f.csv 2>&1 | q; save
for g in 16x2 32x1 4x8; do
  timeout ${LIMIT_G:-90} ./dacvox bench T/*.vox gen:sphere:1024 gen:terrain:2048 $B --frames 5 --group $g \
    --csv $R/g$g.csv 2>&1 | q; save
done
ls $R
