#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang (ASan + UBSan) in ./build-fuzz and runs
# each for SECONDS (default 60), seeded from ../shared/data. A crash stops the script and
# leaves its input in build-fuzz/crashes/. Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
data=../shared/data
mkdir -p build-fuzz
log=build-fuzz/build.log
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVOLTRA_FUZZ=ON -DVOLTRA_BUILD_TESTS=OFF \
  > "$log" 2>&1 || { cat "$log"; exit 1; }
cmake --build build-fuzz -j"$(nproc)" --target voltra_fuzz >> "$log" 2>&1 || { tail -50 "$log"; exit 1; }

corpus=build-fuzz/corpus
mkdir -p build-fuzz/crashes
seed() {  # seed TARGET NAME < bytes
  mkdir -p "$corpus/$1"
  cat > "$corpus/$1/$2"
}
gzip -dc "$data/shear.nii.gz" | head -c 352 | seed fuzz_nifti_header shear || true
gzip -dc "$data/MNI152_2009_template.nii.gz" | head -c 352 | seed fuzz_nifti_header mni || true
gzip -dc "$data/brainmask.mgz" | head -c 284 | seed fuzz_mgh_header brainmask || true
head -c 400 "$data/FLAIR.nrrd" | seed fuzz_nrrd_location flair
seed fuzz_nrrd_location nucleon < "$data/nucleon/nucleon.nrrd"
seed fuzz_vtkjs_index lidc < "$data/LIDC2.vti/index.json"
head -c 1200 "$data/walnut/walnut.vvd" | sed -n '1,20p' | seed fuzz_vvd walnut-head
printf '%s' '<VoreenData><Volumes><Volume><RawData filename="v.raw" format="uint16" x="2" y="3" z="4"/><MetaData><MetaItem name="Spacing"><value x="1" y="1" z="2"/></MetaItem></MetaData></Volume></Volumes></VoreenData>' \
  | seed fuzz_vvd small
printf '%s' '{"dims": [4, 4, 4], "type": "uint16", "spacing": [1, 1, 2], "origin": [0, 0, 0], "endianness": "big", "header_bytes": 8, "components": 1, "direction": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "modality": "CT"}' \
  | seed fuzz_raw_sidecar full
printf '%s' '<VTKFile type="ImageData" byte_order="LittleEndian" header_type="UInt32" compressor="vtkZLibDataCompressor"><ImageData WholeExtent="0 1 0 1 0 0" Origin="0 0 0" Spacing="1 1 1"><Piece Extent="0 1 0 1 0 0"><PointData Scalars="s"><DataArray type="UInt8" Name="s" format="binary">AQAAAAAAAAAEAAAADAAAAA==eJxjYmZhBQAAHQAL</DataArray></PointData></Piece></ImageData></VTKFile>' \
  | seed fuzz_vti zlib
printf '%s' '<VTKFile type="ImageData"><ImageData WholeExtent="0 2 0 0 0 0"><Piece><PointData><DataArray type="Float32" format="ascii">1 2.5 -3</DataArray></PointData></Piece></ImageData></VTKFile>' \
  | seed fuzz_vti ascii
printf 'aGVsbG8=aGk=' | seed fuzz_base64 runs
printf '\x04\x78\x9c\x63\x60\x60\x60\x00\x00\x00\x04\x00\x01' | seed fuzz_inflate small
head -c 98100 "$data/enh.dcm" | tail -c 2000 | seed fuzz_dicom_pixel_data enh-tail
head -c 400 "$data/ironProt.vtk" | seed fuzz_vtk_legacy iron-head
printf '# vtk DataFile Version 2.0\n \nASCII\n  \nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 2 1\nSPACING 1 1 1\nORIGIN 0 0 0\nDIRECTION 0 1 0 -1 0 0 0 0 1\nPOINT_DATA 6\nFIELD f 1\nw 1 6 int\n1 2 3 4 5 6\nVECTORS v float\n0 0 0 1 1 1 2 2 2 3 3 3 4 4 4 5 5 5\nSCALARS s short 1\nLOOKUP_TABLE default\n1 2 3\n4 5 6\n' \
  | seed fuzz_vtk_legacy ascii
printf '11111\n4 2 2\n8\n1 1 1\n1\n0\n0\n1\n1 1 X...8 X\x04\x07\x84\x01\x02\x03\x04\x0010 X\x88\x01\x02\x03\x04\x05\x06\x07\x08\x00' \
  | seed fuzz_slc rle
printf '%s' '<VTKFile type="PImageData"><PImageData WholeExtent="0 1 0 1 0 1" Origin="0 0 0" Spacing="1 1 1"><Piece Extent="0 1 0 1 0 0" Source="a.vti"/><Piece Extent="0 1 0 1 1 1" Source="b.vti"/></PImageData></VTKFile>' \
  | seed fuzz_vti pvti

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_base64 fuzz_dicom_pixel_data fuzz_inflate fuzz_mgh_header fuzz_nifti_header fuzz_nrrd_location
           fuzz_raw_sidecar fuzz_slc fuzz_vti fuzz_vtk_legacy fuzz_vtkjs_index fuzz_vvd)
fi
for target in "${targets[@]}"; do
  mkdir -p "$corpus/$target"
  echo "== $target (${seconds} s)"
  ./build-fuzz/fuzz/"$target" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix=build-fuzz/crashes/"$target"- -print_final_stats=1 "$corpus/$target" 2>&1 \
    | grep -E "^#[0-9]+ +DONE|stat::number_of_executed_units|ERROR|SUMMARY|crash-|leak-|timeout-" || true
  if ls build-fuzz/crashes/"$target"-* > /dev/null 2>&1; then
    echo "$target: found a failing input in build-fuzz/crashes/" >&2
    exit 1
  fi
done
