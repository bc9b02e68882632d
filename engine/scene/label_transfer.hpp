// How a label map is shown: a categorical colour per label, steps halfway between labels,
// so that no label's colour runs into another's, and label 0 (the background) clear.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "volume/transfer_function.hpp"

namespace voltra {

// Kelly's twenty-two colours of maximum contrast (K. L. Kelly, "Twenty-two colors of
// maximum contrast", Color Engineering 3(6), 1965) in his order, without his first two,
// white and black (the grey ramp's ends: they would read as data and as background), in
// the sRGB values commonly tabulated for them.
constexpr int kLabelPaletteSize = 20;
glm::dvec3 labelColour(int rank);  // rank modulo the palette's size

// Opacity per voxel unit of every label but 0: opaque, so a label's surface shows its
// colour alone, unblended with the labels behind it.
constexpr double kLabelOpacity = 1.0;

// The window [first - 1/2, last + 1/2] of the sorted distinct `labels`: each label is the
// middle of its own interval, the steps lie halfway between neighbours.
glm::dvec2 labelWindow(const std::vector<double>& labels);

// Over labelWindow(labels): the n-th non-zero label in `labels` (sorted, distinct, at least
// one) takes labelColour(n) at kLabelOpacity, constant up to the steps halfway to its
// neighbours; label 0 is transparent, in the colour of the label after it, so that no
// colour steps where nothing shows.
TransferFunction labelTransferFunction(const std::vector<double>& labels);

// The table size at which each label's interval holds the table entries its value reads
// (at least two on each side), for tables of at least `minimum` and at most `maximum` entries.
int labelTableSize(const std::vector<double>& labels, int minimum, int maximum);

}  // namespace voltra
