# libFuzzer targets for every parser voltra writes itself (docs/io.md "Fuzzing"). Built by
# scripts/fuzz.sh with clang: -DVOLTRA_FUZZ=ON instruments everything for coverage,
# AddressSanitizer and UBSan; each target links libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VOLTRA_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
endif()
set(VOLTRA_FUZZ_TARGETS
  fuzz_base64 fuzz_dicom_pixel_data fuzz_inflate fuzz_mgh_header fuzz_nifti_header fuzz_nrrd_location fuzz_raw_sidecar
  fuzz_slc fuzz_vti fuzz_vtk_legacy fuzz_vtkjs_index fuzz_vvd)
foreach(target ${VOLTRA_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE voltra_io_formats)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(voltra_fuzz DEPENDS ${VOLTRA_FUZZ_TARGETS})
