#include "support/dicom_writer.hpp"

#include <cstdio>
#include <random>
#include <stdexcept>

#include <gdcmDataSet.h>
#include <gdcmFileMetaInformation.h>
#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmImageHelper.h>
#include <gdcmImageReader.h>
#include <gdcmImageWriter.h>
#include <gdcmItem.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmTransferSyntax.h>
#include <gdcmWriter.h>

namespace voltra::test {
namespace {

// DICOM values have even lengths: strings are padded with a space, UIDs with a NUL.
void put(gdcm::DataSet& ds, std::uint16_t group, std::uint16_t element, gdcm::VR vr, std::string value) {
  if (value.size() % 2) value += vr == gdcm::VR::UI ? '\0' : ' ';
  gdcm::DataElement de(gdcm::Tag(group, element));
  de.SetVR(vr);
  de.SetByteValue(value.data(), gdcm::VL(std::uint32_t(value.size())));
  ds.Insert(de);
}

void putUs(gdcm::DataSet& ds, std::uint16_t group, std::uint16_t element, int value) {
  const char bytes[2] = {char(value & 0xff), char((value >> 8) & 0xff)};
  gdcm::DataElement de(gdcm::Tag(group, element));
  de.SetVR(gdcm::VR::US);
  de.SetByteValue(bytes, 2);
  ds.Insert(de);
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.10g", v);
  return text;
}

std::string numbers(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) {
    if (!out.empty()) out += '\\';
    out += number(v);
  }
  return out;
}

// A sequence of one item per data set.
void putSequence(gdcm::DataSet& ds, std::uint16_t group, std::uint16_t element,
                 const std::vector<gdcm::DataSet>& items) {
  gdcm::SmartPointer<gdcm::SequenceOfItems> sequence = new gdcm::SequenceOfItems();
  sequence->SetLengthToUndefined();
  for (const gdcm::DataSet& nested : items) {
    gdcm::Item item;
    item.SetVLToUndefined();
    item.SetNestedDataSet(nested);
    sequence->AddItem(item);
  }
  gdcm::DataElement de(gdcm::Tag(group, element));
  de.SetVR(gdcm::VR::SQ);
  de.SetValue(*sequence);
  de.SetVLToUndefined();
  ds.Insert(de);
}

std::string uid() {
  static std::mt19937_64 random{std::random_device{}()};
  std::string digits = "2.25.";
  digits += char('1' + random() % 9);
  for (int i = 1; i < 38; ++i) digits += char('0' + random() % 10);
  return digits;
}

}  // namespace

void writeMultiFrameDicom(const std::filesystem::path& file, const MultiFrameDicom& d) {
  const std::size_t expected =
      std::size_t(d.columns) * std::size_t(d.rows) * std::size_t(d.frames) * std::size_t(d.bitsAllocated / 8);
  if (d.pixels.size() != expected) throw std::runtime_error("writeMultiFrameDicom: wrong number of pixel bytes");
  const bool dose = d.doseGridScaling > 0.0;
  gdcm::Writer writer;
  writer.SetFileName(file.string().c_str());
  gdcm::DataSet& ds = writer.GetFile().GetDataSet();
  put(ds, 0x0008, 0x0016, gdcm::VR::UI, dose ? "1.2.840.10008.5.1.4.1.1.481.2" : "1.2.840.10008.5.1.4.1.1.4.1");
  put(ds, 0x0008, 0x0018, gdcm::VR::UI, uid());
  put(ds, 0x0008, 0x0060, gdcm::VR::CS, dose ? "RTDOSE" : "MR");
  put(ds, 0x0020, 0x000d, gdcm::VR::UI, uid());
  put(ds, 0x0020, 0x000e, gdcm::VR::UI, uid());
  put(ds, 0x0020, 0x0052, gdcm::VR::UI, uid());
  putUs(ds, 0x0028, 0x0002, 1);
  put(ds, 0x0028, 0x0004, gdcm::VR::CS, "MONOCHROME2");
  put(ds, 0x0028, 0x0008, gdcm::VR::IS, std::to_string(d.frames));
  putUs(ds, 0x0028, 0x0010, d.rows);
  putUs(ds, 0x0028, 0x0011, d.columns);
  putUs(ds, 0x0028, 0x0100, d.bitsAllocated);
  putUs(ds, 0x0028, 0x0101, d.bitsStored);
  putUs(ds, 0x0028, 0x0102, d.bitsStored - 1);
  putUs(ds, 0x0028, 0x0103, d.isSigned ? 1 : 0);
  const std::string orientation = numbers({1, 0, 0, 0, 1, 0});
  const std::string spacing = numbers({d.pixelSpacing.y, d.pixelSpacing.x});  // row spacing first
  if (dose) {
    put(ds, 0x0020, 0x0032, gdcm::VR::DS, numbers({d.firstPosition.x, d.firstPosition.y, d.firstPosition.z}));
    put(ds, 0x0020, 0x0037, gdcm::VR::DS, orientation);
    put(ds, 0x0028, 0x0030, gdcm::VR::DS, spacing);
    std::string offsets;
    for (int f = 0; f < d.frames; ++f) {
      if (f) offsets += '\\';
      offsets += number(f * d.frameSpacing);
    }
    put(ds, 0x3004, 0x000c, gdcm::VR::DS, offsets);
    const char pointer[4] = {0x04, 0x30, 0x0c, 0x00};  // (3004,000C) as an AT value
    gdcm::DataElement at(gdcm::Tag(0x0028, 0x0009));
    at.SetVR(gdcm::VR::AT);
    at.SetByteValue(pointer, 4);
    ds.Insert(at);
    put(ds, 0x3004, 0x0002, gdcm::VR::CS, "GY");
    put(ds, 0x3004, 0x0004, gdcm::VR::CS, "PHYSICAL");
    put(ds, 0x3004, 0x000a, gdcm::VR::CS, "PLAN");
    put(ds, 0x3004, 0x000e, gdcm::VR::DS, number(d.doseGridScaling));
  } else {
    gdcm::DataSet measures, plane;
    put(measures, 0x0028, 0x0030, gdcm::VR::DS, spacing);
    put(measures, 0x0018, 0x0050, gdcm::VR::DS, number(d.frameSpacing));
    put(measures, 0x0018, 0x0088, gdcm::VR::DS, number(d.frameSpacing));
    put(plane, 0x0020, 0x0037, gdcm::VR::DS, orientation);
    gdcm::DataSet shared;
    putSequence(shared, 0x0028, 0x9110, {measures});
    putSequence(shared, 0x0020, 0x9116, {plane});
    putSequence(ds, 0x5200, 0x9229, {shared});
    std::vector<gdcm::DataSet> perFrame;
    for (int f = 0; f < d.frames; ++f) {
      gdcm::DataSet position, transformation, group;
      const glm::dvec3 p = d.firstPosition + glm::dvec3(0, 0, f * d.frameSpacing);
      put(position, 0x0020, 0x0032, gdcm::VR::DS, numbers({p.x, p.y, p.z}));
      putSequence(group, 0x0020, 0x9113, {position});
      const glm::dvec2 r = d.frameRescale.empty() ? glm::dvec2(1, 0) : d.frameRescale.at(std::size_t(f));
      put(transformation, 0x0028, 0x1052, gdcm::VR::DS, number(r.y));
      put(transformation, 0x0028, 0x1053, gdcm::VR::DS, number(r.x));
      put(transformation, 0x0028, 0x1054, gdcm::VR::LO, "US");
      putSequence(group, 0x0028, 0x9145, {transformation});
      perFrame.push_back(group);
    }
    putSequence(ds, 0x5200, 0x9230, perFrame);
  }
  gdcm::DataElement pixels(gdcm::Tag(0x7fe0, 0x0010));
  pixels.SetVR(d.bitsAllocated == 8 ? gdcm::VR::OB : gdcm::VR::OW);
  pixels.SetByteValue(reinterpret_cast<const char*>(d.pixels.data()), gdcm::VL(std::uint32_t(d.pixels.size())));
  ds.Insert(pixels);
  writer.GetFile().GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
  if (!writer.Write()) throw std::runtime_error("GDCM could not write " + file.string());
}

void compressDicomRle(const std::filesystem::path& from, const std::filesystem::path& to) {
  // ITK's DICOM reader switches this global on, and with it GDCM reads an RT Dose's slope from
  // Rescale Slope (absent: 1) and writes that over Dose Grid Scaling.
  const bool force = gdcm::ImageHelper::GetForceRescaleInterceptSlope();
  gdcm::ImageHelper::SetForceRescaleInterceptSlope(false);
  struct Restore {
    bool value;
    ~Restore() { gdcm::ImageHelper::SetForceRescaleInterceptSlope(value); }
  } restore{force};
  gdcm::ImageReader reader;
  reader.SetFileName(from.string().c_str());
  if (!reader.Read()) throw std::runtime_error("GDCM could not read " + from.string());
  gdcm::ImageChangeTransferSyntax change;
  change.SetTransferSyntax(gdcm::TransferSyntax::RLELossless);
  change.SetInput(reader.GetImage());
  if (!change.Change()) throw std::runtime_error("GDCM could not RLE-encode " + from.string());
  gdcm::ImageWriter writer;
  writer.SetFileName(to.string().c_str());
  writer.SetFile(reader.GetFile());
  writer.SetImage(change.GetOutput());
  if (!writer.Write()) throw std::runtime_error("GDCM could not write " + to.string());
}

}  // namespace voltra::test
