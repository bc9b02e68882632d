# io/: file formats. The only place the I/O libraries (ITK, GDCM, OpenVDB, OpenImageIO,
# zlib, tinyxml2, FFmpeg's libav*) are included; they are PRIVATE, so nothing above sees
# their headers. No Vulkan.

# The formats voltra parses itself (raw + sidecar, NIfTI, MGH, legacy VTK, VTK XML, VTK SLC,
# vtk.js, Voreen) and the shared decoding pieces: zlib, tinyxml2 and nlohmann_json only, so
# that the fuzz targets (fuzz/) build them without ITK.
add_library(voltra_io_formats STATIC
  base64.cpp byte_stream.cpp dicom_check.cpp mgh_reader.cpp nifti_header.cpp nifti_reader.cpp nrrd_check.cpp
  raw_reader.cpp raw_sidecar.cpp read_options.cpp sample_type.cpp slc_reader.cpp volume_limits.cpp vti_reader.cpp
  vtk_legacy_reader.cpp vtkjs_reader.cpp vvd_reader.cpp)
target_link_libraries(voltra_io_formats PUBLIC voltra_volume
  PRIVATE nlohmann_json::nlohmann_json tinyxml2::tinyxml2 ZLIB::ZLIB)

# The library readers (ITK and GDCM, OpenVDB, OpenImageIO) and the dispatch. ITK and
# OpenVDB headers compile slowly: they are confined to these few files.
add_library(voltra_io STATIC
  dicom_frames.cpp dicom_series.cpp image_stack_reader.cpp image_writer.cpp itk_common.cpp itk_reader.cpp memory_probe.cpp
  polyline_csv.cpp polyline_reader.cpp polyline_vtk.cpp vdb_reader.cpp video_writer.cpp volume_format.cpp volume_source.cpp)
target_link_libraries(voltra_io
  PUBLIC voltra_volume voltra_scene voltra_io_formats
  PRIVATE PkgConfig::OpenImageIO PkgConfig::LibAV ${VOLTRA_ITK_LIBRARIES} gdcmMSFF gdcmDSED gdcmCommon OpenVDB::openvdb)
# GDCM itself for dicom_frames.cpp, which reads DICOM headers without ITK.
target_include_directories(voltra_io SYSTEM PRIVATE ${ITK_INCLUDE_DIRS} ${ITKGDCM_INCLUDE_DIRS})
