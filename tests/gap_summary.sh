#!/usr/bin/env bash
# test_gap_summary: bench/gap_summary.sh's per-encoding figures equal the geometric means of a
# real bench CSV's rows (computed here by column name), with the columns in bench's order and
# reversed, and a file that is not a bench CSV is refused.
#   tests/gap_summary.sh DACVOX OUTDIR
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cli=${1:?usage: gap_summary.sh DACVOX OUTDIR}
out=${2:?}
rm -rf "$out"
mkdir -p "$out"
"$cli" convert gen:menger:2 "$out/m_c2.dacvox" >/dev/null
"$cli" convert gen:sphere:16 "$out/s_c2.dacvox" >/dev/null
"$cli" convert gen:menger:2 "$out/m_g4.dacvox" --geometry-only --leaf 4 >/dev/null
"$cli" bench "$out"/*.dacvox --cpu 1 --size 32x24 --frames 1 --warmup 0 --paths orbit --rays primary \
  --csv "$out/gap.csv" >/dev/null 2>&1
python3 - "$out/gap.csv" "$out" <<'PY'
import csv, math, sys, collections
rows = list(csv.DictReader(open(sys.argv[1])))
ways = collections.defaultdict(list)
for r in rows:
    if r["structure"] == "ours" and float(r["ratio_ours_svdag32"]) > 0:
        ways[r["scene"].rsplit(".", 1)[0].rsplit("_", 1)[1]].append(r)
with open(sys.argv[2] + "/want.txt", "w") as f:
    f.write("%-5s %6s %10s %8s %8s %10s\n" % ("way", "models", "ours/sv", "lowest", "highest", "ours G/s"))
    for w in sorted(ways):
        r = [float(x["ratio_ours_svdag32"]) for x in ways[w]]
        g = [float(x["mrays_per_s"]) / 1000 for x in ways[w]]
        gm = lambda v: math.exp(sum(map(math.log, v)) / len(v))
        f.write("%-5s %6d %10.3f %8.3f %8.3f %10.3f\n" % (w, len(r), gm(r), min(r), max(r), gm(g)))
# the same rows with the columns in reverse order
names = list(rows[0].keys())[::-1]
with open(sys.argv[2] + "/reversed.csv", "w", newline="") as f:
    wr = csv.writer(f, lineterminator="\n")
    wr.writerow(names)
    for x in rows: wr.writerow([x[n] for n in names])
PY
grep -q "^c2 *2 " "$out/want.txt" || { echo "expected two c2 models:"; cat "$out/want.txt"; exit 1; }
bash "$root/bench/gap_summary.sh" "$out/gap.csv" > "$out/got.txt"
diff "$out/want.txt" "$out/got.txt"
bash "$root/bench/gap_summary.sh" "$out/reversed.csv" > "$out/got_reversed.txt"
diff "$out/want.txt" "$out/got_reversed.txt"
if bash "$root/bench/gap_summary.sh" "$root/README.md" >/dev/null 2>"$out/err.txt"; then
  echo "README.md accepted"; exit 1
fi
grep -q "not a bench --csv file" "$out/err.txt"
echo "gap_summary: per-encoding geometric means by column name, a non-CSV refused"
