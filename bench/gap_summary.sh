#!/usr/bin/env bash
# Summary of bench/device_gap.sh's gap_*.csv: per encoding (the blob name's suffix after the
# last "_": c2, c2p, c2x, g2, g4, g4p, g4x), ours / SVDAG32 over the thesis models - geometric
# mean, lowest, highest - and ours' geometric mean G rays/s, over our rows that have an SVDAG32
# row beside them. Columns are found by their names in each file's header (bench --csv).
#   bench/gap_summary.sh gap_c.csv gap_g.csv
set -euo pipefail
awk -F, 'FNR == 1 {
    scene = ratio = rate = who = 0
    for (i = 1; i <= NF; i++) {
      if ($i == "scene") scene = i
      if ($i == "structure") who = i
      if ($i == "mrays_per_s") rate = i
      if ($i == "ratio_ours_svdag32") ratio = i
    }
    if (!scene || !who || !rate || !ratio) {
      print FILENAME ": not a bench --csv file" > "/dev/stderr"
      bad = 1
      exit 1
    }
    next
  }
  $who == "ours" && $ratio > 0 { # 0: no SVDAG32 row beside it (--no-baseline)
    n = split($scene, part, "_"); way = part[n]; sub(/\.dacvox$/, "", way)
    r = $ratio + 0; g = $rate / 1000
    cnt[way]++; lr[way] += log(r); lg[way] += log(g)
    if (!(way in lo) || r < lo[way]) lo[way] = r
    if (!(way in hi) || r > hi[way]) hi[way] = r
  }
  END {
    if (bad) exit 1
    printf "%-5s %6s %10s %8s %8s %10s\n", "way", "models", "ours/sv", "lowest", "highest", "ours G/s"
    for (w in cnt)
      printf "%-5s %6d %10.3f %8.3f %8.3f %10.3f\n", w, cnt[w], exp(lr[w] / cnt[w]), lo[w], hi[w],
             exp(lg[w] / cnt[w])
  }' "$@" | { read -r h; echo "$h"; sort; }
