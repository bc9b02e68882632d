#include "io/itk_common.hpp"

#include <mutex>
#include <string>
#include <vector>

#include <unistd.h>

#include <itkOutputWindow.h>

#include "core/log.hpp"

namespace voltra::io::itkio {
namespace {

class LogOutputWindow : public itk::OutputWindow {
 public:
  ITK_DISALLOW_COPY_AND_MOVE(LogOutputWindow);
  using Self = LogOutputWindow;
  using Pointer = itk::SmartPointer<Self>;
  itkNewMacro(Self) void DisplayText(const char* text) override { log::debug("ITK: ", text); }

 protected:
  LogOutputWindow() = default;
};

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

}  // namespace

CerrCapture::CerrCapture() : previous_(std::cerr.rdbuf(buffer_.rdbuf())) {}
CerrCapture::~CerrCapture() {
  std::cerr.rdbuf(previous_);
  const std::string captured = trim(buffer_.str());
  if (!captured.empty()) log::debug("library output: ", captured);
}

StderrCapture::StderrCapture() {
  std::fflush(stderr);
  file_ = std::tmpfile();
  saved_ = file_ ? ::dup(STDERR_FILENO) : -1;
  if (saved_ >= 0) ::dup2(::fileno(file_), STDERR_FILENO);
}

StderrCapture::~StderrCapture() {
  if (saved_ < 0) {
    if (file_) std::fclose(file_);
    return;
  }
  std::fflush(stderr);
  ::dup2(saved_, STDERR_FILENO);
  ::close(saved_);
  std::rewind(file_);
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), file_)) > 0 && text.size() < (1u << 16);)
    text.append(buffer, n);
  std::fclose(file_);
  text = trim(text);
  if (!text.empty()) log::debug("library output: ", text);
}

std::string describe(const itk::ExceptionObject& error) {
  std::string text = error.GetDescription();
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    line = trim(line);
    // "ITK ERROR: NrrdImageIO(0x55..): Read: Error reading x:" -> keep what follows the object.
    for (const char* prefix : {"ITK ERROR: ", "itk::ERROR: "}) {
      if (line.rfind(prefix, 0) == 0) {
        const auto close = line.find("): ");
        line = close == std::string::npos ? line.substr(std::string(prefix).size()) : line.substr(close + 3);
      }
    }
    if (line.rfind("[nrrd] ", 0) == 0) {
      line = line.substr(7);
      const auto colon = line.find(": ");
      if (colon != std::string::npos && line.find(' ') > colon) line = line.substr(colon + 2);
    }
    line = trim(line);
    if (!line.empty() && line != "trouble" && line.back() != ':') lines.push_back(line);
  }
  if (lines.empty()) return trim(text);
  return lines.back();
}

void silenceOutputWindow() {
  static std::once_flag once;
  std::call_once(once, [] {
    auto window = LogOutputWindow::New();
    itk::OutputWindow::SetInstance(window);
  });
}

std::optional<SampleType> sampleTypeOf(itk::IOComponentEnum component) {
  using C = itk::IOComponentEnum;
  switch (component) {
    case C::UCHAR: return SampleType::kUint8;
    case C::CHAR: return SampleType::kInt8;
    case C::USHORT: return SampleType::kUint16;
    case C::SHORT: return SampleType::kInt16;
    case C::UINT: return SampleType::kUint32;
    case C::INT: return SampleType::kInt32;
    case C::FLOAT: return SampleType::kFloat32;
    case C::DOUBLE: return SampleType::kFloat64;
    default: return std::nullopt;
  }
}

std::array<std::int64_t, 3> dimsOf(const itk::ImageIOBase& io) {
  std::array<std::int64_t, 3> dims{1, 1, 1};
  for (unsigned axis = 0; axis < std::min(3u, io.GetNumberOfDimensions()); ++axis) {
    dims[axis] = std::int64_t(io.GetDimensions(axis));
  }
  return dims;
}

void setGeometry(Volume& volume, const itk::ImageIOBase& io) {
  const unsigned n = std::min(3u, io.GetNumberOfDimensions());
  glm::dvec3 spacing(1.0), centre(0.0);
  glm::dmat3 direction(1.0);
  for (unsigned axis = 0; axis < n; ++axis) {
    spacing[axis] = io.GetSpacing(axis);
    centre[axis] = io.GetOrigin(axis);
    const std::vector<double> column = io.GetDirection(axis);
    for (unsigned row = 0; row < std::min<std::size_t>(3, column.size()); ++row) direction[axis][row] = column[row];
  }
  volume.spacing = spacing;
  volume.direction = direction;
  // ITK's origin is the centre of voxel 0; voltra's is its corner.
  volume.origin = centre - direction * (0.5 * spacing);
}

}  // namespace voltra::io::itkio
