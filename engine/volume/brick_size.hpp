// Choosing the brick size of a scene ("brick_size": "auto"). Bricks trade two costs of a
// ray: samples in the parts of bricks that empty-space skipping cannot leave out, which
// small bricks keep low, and brick crossings (a page-table lookup, the walk's arithmetic,
// and on average half a batch of fetches cut short at the face), which large bricks keep
// few. For parallel rays both are integrals over the volume: the samples all rays take in
// a box are its volume over the step (per unit of image area), and the rays that enter a
// box, averaged over view directions, are its mean projected area, (ab + bc + ca) / 2 for
// an a x b x c box. The choice minimises
//   cost(B) = sum over resident bricks of occupied volume / step
//           + kCrossingCost * sum over resident bricks of mean projected area
//           + kEmptyCrossingCost * the same over the other bricks,
// with the crossing costs measured in samples (see brick_size.cpp).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "volume/bricking.hpp"
#include "volume/empty_space.hpp"

namespace voltra {

struct BrickSizeEstimate {
  int brickSize = 32;
  double sampleVolume = 0.0;       // voxels^3 of resident occupancy boxes, clipped to the volume
  double crossingArea = 0.0;       // voxels^2: mean projected area summed over every brick
  double emptyCrossingArea = 0.0;  // the part of crossingArea over bricks that are not resident
  double residentTexels = 0.0;     // atlas texels of the resident slots, aprons included
  double cost = 0.0;               // in samples per unit of image area
  bool withinMemory = true;        // residentTexels within the limit of brick_size.cpp
};

struct BrickSizeChoice {
  int brickSize = 32;
  std::vector<BrickSizeEstimate> candidates;  // smallest first
  BrickPlan smallestPlan;                     // the plan of 32^3 bricks, the caller's when it is the choice
};

// Candidates are the powers of two from 32 up to the first that holds the volume's
// longest side (at most 256). `skipping` as the raycaster will run it; `cells` at a cell
// size dividing 32.
BrickSizeChoice chooseBrickSize(glm::ivec3 volumeDims, int apron, const CellRanges& cells, const SkipCriteria& criteria,
                                bool skipping, double step);

}  // namespace voltra
