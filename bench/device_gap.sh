#!/usr/bin/env bash
# One call of the device tool: where our blob's gap to SVDAG32 lies, and the paths confirmed.
# bench/device_prepare.sh fills .devbench (G/: each thesis model encoded seven ways; cuda/: the
# files of bench/cuda_trace for a few scenes). On the card (carry .gl and .devbench):
#   cd .devbench && bash device_gap.sh; bash gap_summary.sh /tmp/res/gap_*.csv
# Results, saved after each step into $OUT/r.tgz:
#   gap_c.csv  the colour G/ blobs, each against its own SVDAG32 side by side (orbit, primary
#              rays), gap_g.csv the geometry-only ones. Per model:
#              c2 the default blob, c2p --read-cost 8, c2x --read-cost 64 (colour, 2^3 leaves);
#              g2 --geometry-only, g4 --geometry-only --leaf 4 (SVDAG32's leaves and no colour),
#              g4p and g4x the same with --read-cost 8 and 64 (plain pointers, no unique children:
#              what is left is the rank directory and the packed pointers)
#   cuda.txt   nvcc's build of the same traversal source in 8 x 4 blocks (bench/cuda_trace.sh)
#   paths.csv  every path and ray kind, thesis models and the two deep scenes
# STEPS="gap cuda paths" (the default) picks the steps, e.g. STEPS=paths for a second call.
. "$(dirname "$0")/device_setup.sh"
B="--gpu --cpu none --size 1920x1080 --warmup 3"
q() { grep -v "Mrays/s$" | grep -iv "^scene\\|gltimer" | tail -4; date +%T; }
steps=" ${STEPS:-gap cuda paths} "
if [[ $steps == *" gap "* ]]; then
  # two runs: bench takes at most 64 scenes
  timeout ${LIMIT_GAP:-120} ./dacvox bench G/*_c2.dacvox G/*_c2p.dacvox G/*_c2x.dacvox $B --paths orbit \
    --rays primary --frames 5 --csv $R/gap_c.csv 2>&1 | q; save
  timeout ${LIMIT_GAP:-120} ./dacvox bench G/*_g2.dacvox G/*_g4.dacvox G/*_g4p.dacvox G/*_g4x.dacvox $B \
    --paths orbit --rays primary --frames 5 --csv $R/gap_g.csv 2>&1 | q; save
fi
if [[ $steps == *" cuda "* ]] && command -v nvcc >/dev/null; then
  for d in cuda/*/; do
    echo "== $d" >> $R/cuda.txt
    timeout ${LIMIT_CUDA:-60} bash ../bench/cuda_trace.sh "$d" >> $R/cuda.txt 2>&1
  done
  cat $R/cuda.txt; save
fi
if [[ $steps == *" paths "* ]]; then
  timeout ${LIMIT_PATHS:-240} ./dacvox bench T/*.vox gen:sphere:1024 gen:terrain:2048 $B --frames 4 \
    --csv $R/paths.csv 2>&1 | q; save
fi
ls $R
