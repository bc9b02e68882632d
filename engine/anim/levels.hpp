// Attributes quantised to integer levels (transitions D3), the basis of staggering: level q
// of an attribute is bin q of its value; only bins from the lowest to the highest occupied
// one count, so the normalised attribute a = q / (Q - 1) spans the values that occur
// (Table 5.2's "highest value occurring"). Also each level's count and attained value range,
// from which the splat list's level offsets and the raycaster's thresholds are taken.
#pragma once

#include <cstdint>
#include <vector>

#include "anim/voxel_attributes.hpp"
#include "scene/scene_enums.hpp"
#include "volume/volume.hpp"

namespace voltra::anim {

// Bin of a value in [0, 1] among `bins` equal bins; 1 falls into the last one.
int binOf(double unit, int bins);

// The attribute's value: grid coordinate, windowed intensity or world gradient magnitude.
double attributeValue(const AnimatedVoxel& voxel, DelayAttribute attribute);

// Bins an attribute is quantised to: the volume's size along a coordinate, else `bins`.
int binCountOf(const VoxelAttributes& attributes, DelayAttribute attribute, int bins);

// The bin of a voxel's attribute: its coordinate, the bin of the windowed intensity, or of
// m / m_max (all voxels in bin 0 when m_max = 0).
int binOfVoxel(const AnimatedVoxel& voxel, DelayAttribute attribute, int binCount, double gradientMax);

struct LevelTable {
  DelayAttribute attribute = DelayAttribute::kZ;
  int binCount = 0;                     // B
  int firstBin = 0;                     // q_min, the lowest occupied bin
  std::vector<uint32_t> levelOfVoxel;   // per animated voxel: bin - q_min
  std::vector<uint64_t> counts;         // per level: Q = counts.size() = q_max - q_min + 1 (0 without voxels)
  std::vector<ValueRange> valueRanges;  // per level: attained min and max (min > max when empty)

  int levelCount() const { return int(counts.size()); }
  // D3: a = q / (Q - 1); 0 when there is one level.
  double normalized(int level) const { return levelCount() > 1 ? double(level) / double(levelCount() - 1) : 0.0; }
};

// Fails for a bin count outside [1, 65536] (named as the key `bins`).
LevelTable quantize(const VoxelAttributes& attributes, DelayAttribute attribute, int bins);

}  // namespace voltra::anim
