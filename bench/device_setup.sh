# Sourced first by the card scripts (bench/device_ab.sh, bench/device_spirv_ab.sh) from
# .devbench, where bench/device_prepare.sh copies it: the GL loaders unpacked (the device
# tool's .gl), the CLI's libraries, the results folder $R with save() packing it into
# $OUT/r.tgz, and the card's name and driver in $R/card.txt.
cd "$(dirname "${BASH_SOURCE[1]}")"
for f in ../.gl/*.deb; do dpkg -x "$f" /; done; ldconfig
export LD_LIBRARY_PATH=$PWD/lib MESA_SHADER_CACHE_DIR=/tmp/mc
R=/tmp/res; rm -rf $R; mkdir -p $R
save() { (cd $R && tar czf "$OUT/r.tgz" .); }
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv > $R/card.txt 2>&1; cat $R/card.txt
