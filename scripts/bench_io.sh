#!/usr/bin/env bash
# Load benchmark (docs/io.md "Load time and memory"): `voltra info --json` on each dataset
# of ../shared/data, one process per file, printing load time, the volume's size in memory
# and the growth of peak resident memory during the load. Usage: scripts/bench_io.sh [voltra]
set -euo pipefail
cd "$(dirname "$0")/.."
voltra=${1:-build/apps/voltra/voltra}
data=../shared/data
printf '%-30s %-34s %12s %10s %12s %8s\n' dataset format voxels load_ms "volume MiB" "peak/vol"
for file in frog/frogtissue.mhd brainmask.mgz MNI152_2009_template.nii.gz shear.nii.gz LIDC2.vti FLAIR.nrrd walnut/walnut.vvd \
            hydrogen.vti ironProt.vtk mha.mha nucleon/nucleon.nrrd enh.dcm; do
  "$voltra" info --json "$data/$file" | python3 -c '
import json, sys
info = json.load(sys.stdin)
size = info["memory_bytes"]
print("%-30s %-34s %12d %10.1f %12.1f %8.2f" % (sys.argv[1], info["format"][:34], info["voxels"], info["load_ms"],
      size / 2**20, info["peak_rss_growth_bytes"] / size))' "$file"
done
