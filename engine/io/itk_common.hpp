// Shared by the .cpp files that use ITK (itk_reader.cpp, dicom_series.cpp); nothing else
// includes it, so ITK's headers stay inside engine/io. ITK throws itk::ExceptionObject and
// prints warnings to std::cerr: both become one-line voltra::Errors here.
#pragma once

#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include <itkImageIOBase.h>

#include "io/loaded_volume.hpp"
#include "io/sample_type.hpp"

namespace voltra::io::itkio {

// Collects what ITK and the libraries under it (MetaIO, GDCM, teem) print to std::cerr
// while it lives, so that it can go into an error message or the debug log instead of
// the user's terminal.
class CerrCapture {
 public:
  CerrCapture();
  ~CerrCapture();
  CerrCapture(const CerrCapture&) = delete;
  CerrCapture& operator=(const CerrCapture&) = delete;
  std::string text() const { return buffer_.str(); }

 private:
  std::ostringstream buffer_;
  std::streambuf* previous_;
};

// The same for libraries that write to the C stream (libminc prints every failed open there):
// file descriptor 2 goes to a temporary file while it lives, and what arrived to the debug log.
class StderrCapture {
 public:
  StderrCapture();
  ~StderrCapture();
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

 private:
  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

// The informative part of an ITK exception as one line: the object and source location
// prefixes go, teem's "[nrrd] function:" trail keeps its last (most specific) entry.
std::string describe(const itk::ExceptionObject& error);

// Routes ITK's global output window to the debug log (once per process).
void silenceOutputWindow();

std::optional<SampleType> sampleTypeOf(itk::IOComponentEnum component);

// Volume geometry from ITK (centre of voxel 0) in voltra's convention (corner of voxel 0).
void setGeometry(Volume& volume, const itk::ImageIOBase& io);

// Dimensions of the first three axes (1 for missing ones).
std::array<std::int64_t, 3> dimsOf(const itk::ImageIOBase& io);

}  // namespace voltra::io::itkio
