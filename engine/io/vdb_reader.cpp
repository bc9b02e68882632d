#include "io/vdb_reader.hpp"

#include <algorithm>
#include <mutex>
#include <vector>

#include <openvdb/openvdb.h>

#include "core/error.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

void initialize() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

// Active voxels and tiles of the grid, over its active bounding box, into a sparse
// volume: inactive space stays constant blocks (the background) and costs no voxel storage.
template <typename Grid>
void copyActive(const Grid& grid, const openvdb::CoordBBox& box, Volume& volume) {
  const openvdb::Coord lo = box.min();
  for (auto it = grid.cbeginValueOn(); it; ++it) {
    const float value = static_cast<float>(*it);
    if (it.isVoxelValue()) {
      const openvdb::Coord c = it.getCoord() - lo;
      volume.setSparseValue({c.x(), c.y(), c.z()}, value);
      continue;
    }
    openvdb::CoordBBox tile;
    it.getBoundingBox(tile);
    tile.intersect(box);
    if (tile.empty()) continue;
    const openvdb::Coord first = tile.min() - lo;
    const openvdb::Coord last = tile.max() - lo;
    volume.fillSparseBox({first.x(), first.y(), first.z()}, {last.x() + 1, last.y() + 1, last.z() + 1}, value);
  }
}

// The block table is what a sparse volume costs before any voxel is stored.
void checkBlockTable(const std::filesystem::path& file, const openvdb::Coord& size) {
  const double bytes = Volume::sparseTableBytes({size.x(), size.y(), size.z()});
  if (bytes > double(availableMemoryBytes()) / 2.0) {
    fail("OpenVDB file ", quoted(file), ": its active voxels span ", size.x(), "x", size.y(), "x", size.z(),
         " voxels, whose table of ", Volume::kSparseBlock, "^3 blocks alone needs ", bytes / double(1 << 20),
         " MiB, more than half the memory available");
  }
}

LoadedVolume read(const std::filesystem::path& file, const ReadOptions& options) {
  initialize();
  const std::string where = concat("OpenVDB file ", quoted(file), ": ");
  openvdb::io::File vdb(file.string());
  vdb.open(false);
  std::vector<std::string> names;
  for (auto it = vdb.beginName(); it != vdb.endName(); ++it) {
    const auto meta = vdb.readGridMetadata(it.gridName());
    if (meta->isType<openvdb::FloatGrid>() || meta->isType<openvdb::DoubleGrid>()) names.push_back(it.gridName());
  }
  if (names.empty()) fail(where, "no float or double grid in it");
  std::string name;
  if (options.component) {
    if (*options.component >= int(names.size()))
      fail(where, "volume.component ", *options.component, " is out of range: ", names.size(), " scalar grids");
    name = names[std::size_t(*options.component)];
  } else if (names.size() == 1) {
    name = names.front();
  } else if (std::find(names.begin(), names.end(), "density") != names.end()) {
    name = "density";
  } else {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "\"" : ", \"") + n + "\"";
    fail(where, names.size(), " scalar grids (", list, "); choose one with volume.component (0 to ", names.size() - 1,
         ")");
  }
  const openvdb::GridBase::Ptr base = vdb.readGrid(name);
  vdb.close();
  const openvdb::math::Transform& transform = base->transform();
  if (!transform.isLinear())
    fail(where, "grid \"", name, "\" has a non-linear (frustum) transform, which voltra does not read");
  const openvdb::CoordBBox box = base->evalActiveVoxelBoundingBox();
  if (box.empty()) fail(where, "grid \"", name, "\" has no active voxels");
  const openvdb::Coord size = box.dim();
  checkBlockTable(file, size);
  const auto floatGrid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
  const auto doubleGrid = openvdb::gridPtrCast<openvdb::DoubleGrid>(base);
  const float background = floatGrid ? floatGrid->background() : static_cast<float>(doubleGrid->background());
  Volume volume = Volume::sparse({size.x(), size.y(), size.z()}, background);
  if (floatGrid) {
    copyActive(*floatGrid, box, volume);
  } else {
    copyActive(*doubleGrid, box, volume);
  }
  // Index -> world: VDB voxel centres sit at integer coordinates.
  const openvdb::Vec3d zero = transform.indexToWorld(openvdb::Vec3d(box.min().x(), box.min().y(), box.min().z()));
  glm::dmat3 a;
  for (int axis = 0; axis < 3; ++axis) {
    openvdb::Vec3d step(box.min().x(), box.min().y(), box.min().z());
    step[axis] += 1.0;
    const openvdb::Vec3d w = transform.indexToWorld(step) - zero;
    a[axis] = glm::dvec3(w.x(), w.y(), w.z());
    volume.spacing[axis] = glm::length(a[axis]);
    if (!(volume.spacing[axis] > 0.0)) fail(where, "the grid's transform is degenerate");
    volume.direction[axis] = a[axis] / volume.spacing[axis];
  }
  volume.origin = glm::dvec3(zero.x(), zero.y(), zero.z()) - a * glm::dvec3(0.5);
  LoadedVolume loaded{std::move(volume), 0, {}};
  loaded.info.format = "OpenVDB";
  loaded.info.fileType = base->isType<openvdb::FloatGrid>() ? "float32" : "float64";
  loaded.info.components = int(names.size());
  loaded.info.component = int(std::find(names.begin(), names.end(), name) - names.begin());
  loaded.info.notes.push_back(
      concat("grid \"", name, "\", ", base->activeVoxelCount(), " active voxels, read sparsely (",
             loaded.volume.storedBlockCount(), " blocks stored) over their bounding box [", box.min().x(), " ",
             box.min().y(), " ", box.min().z(), "]..[", box.max().x(), " ", box.max().y(), " ", box.max().z(), "]"));
  return loaded;
}

}  // namespace

LoadedVolume readVdb(const std::filesystem::path& file, const ReadOptions& options) {
  requireFile(file);
  try {
    return read(file, options);
  } catch (const openvdb::Exception& error) {
    fail("OpenVDB file ", quoted(file), ": ", error.what());
  } catch (const std::ios_base::failure& error) {
    fail("OpenVDB file ", quoted(file), ": read failed (", error.what(), "; truncated?)");
  } catch (const std::bad_alloc&) {
    fail("OpenVDB file ", quoted(file), ": out of memory (corrupt grid?)");
  }
}

void writeVdb(const Volume& volume, const std::filesystem::path& file, float background) {
  if (volume.type() != VoxelType::kFloat32) fail("writeVdb: only float32 volumes");
  initialize();
  auto grid = openvdb::FloatGrid::create(background);
  grid->setName("density");
  grid->setGridClass(openvdb::GRID_FOG_VOLUME);
  auto accessor = grid->getAccessor();
  const glm::ivec3 dims = volume.dims();
  // A sparse volume visits only its non-constant blocks, voxel by voxel, and fills its
  // constant blocks that differ from the background as boxes; a dense one every voxel.
  const int block = volume.isSparse() ? Volume::kSparseBlock : std::max({dims.x, dims.y, dims.z});
  std::vector<float> values;
  for (int bz = 0; bz < dims.z; bz += block) {
    for (int by = 0; by < dims.y; by += block) {
      for (int bx = 0; bx < dims.x; bx += block) {
        const glm::ivec3 lo(bx, by, bz);
        const glm::ivec3 size = glm::min(lo + block, dims) - lo;
        const ValueRange range = volume.rawRangeOfBox(lo, lo + size - 1);
        if (volume.isSparse() && range.min == range.max) {
          if (float(range.min) != background) {
            grid->fill(openvdb::CoordBBox(openvdb::Coord(lo.x, lo.y, lo.z),
                                          openvdb::Coord(lo.x + size.x - 1, lo.y + size.y - 1, lo.z + size.z - 1)),
                       float(range.min), true);
          }
          continue;
        }
        values.resize(std::size_t(size.x) * size.y * size.z);
        volume.readRawBox(lo, size, values);
        std::size_t i = 0;
        for (int z = 0; z < size.z; ++z) {
          for (int y = 0; y < size.y; ++y) {
            for (int x = 0; x < size.x; ++x, ++i) {
              if (values[i] != background) accessor.setValue(openvdb::Coord(lo.x + x, lo.y + y, lo.z + z), values[i]);
            }
          }
        }
      }
    }
  }
  // Row-vector convention: world = index * M, so M's rows are the index axes.
  const glm::dmat3 a = volume.indexToWorld();
  const glm::dvec3 centre0 = volume.origin + a * glm::dvec3(0.5);
  openvdb::Mat4d m = openvdb::Mat4d::identity();
  for (int axis = 0; axis < 3; ++axis) {
    for (int c = 0; c < 3; ++c) m(axis, c) = a[axis][c];
  }
  for (int c = 0; c < 3; ++c) m(3, c) = centre0[c];
  grid->setTransform(openvdb::math::Transform::createLinearTransform(m));
  try {
    openvdb::io::File out(file.string());
    out.write({grid});
    out.close();
  } catch (const openvdb::Exception& error) {
    fail("cannot write OpenVDB file ", quoted(file), ": ", error.what());
  }
}

}  // namespace voltra::io
