#include "io/vdb_reader.hpp"

#include <mutex>

#include <openvdb/openvdb.h>

#include "core/error.hpp"
#include "io/volume_limits.hpp"

namespace voltra::io {
namespace {

void initialize() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

template <typename Grid>
void densify(const Grid& grid, const openvdb::CoordBBox& box, Volume& volume) {
  auto out = volume.as<float>();
  const openvdb::Coord lo = box.min();
  const glm::ivec3 dims = volume.dims();
  std::fill(out.begin(), out.end(), static_cast<float>(grid.background()));
  for (auto it = grid.cbeginValueOn(); it; ++it) {
    const float value = static_cast<float>(*it);
    if (it.isVoxelValue()) {
      const openvdb::Coord c = it.getCoord() - lo;
      out[volume.index(c.x(), c.y(), c.z())] = value;
      continue;
    }
    openvdb::CoordBBox tile;
    it.getBoundingBox(tile);
    tile.intersect(box);
    for (int z = tile.min().z(); z <= tile.max().z(); ++z) {
      for (int y = tile.min().y(); y <= tile.max().y(); ++y) {
        for (int x = tile.min().x(); x <= tile.max().x(); ++x) {
          out[volume.index(x - lo.x(), y - lo.y(), z - lo.z())] = value;
        }
      }
    }
  }
  (void)dims;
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
    if (*options.component >= int(names.size())) fail(where, "volume.component ", *options.component, " is out of range: ", names.size(), " scalar grids");
    name = names[std::size_t(*options.component)];
  } else if (names.size() == 1) {
    name = names.front();
  } else if (std::find(names.begin(), names.end(), "density") != names.end()) {
    name = "density";
  } else {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "\"" : ", \"") + n + "\"";
    fail(where, names.size(), " scalar grids (", list, "); choose one with volume.component (0 to ", names.size() - 1, ")");
  }
  const openvdb::GridBase::Ptr base = vdb.readGrid(name);
  vdb.close();
  const openvdb::math::Transform& transform = base->transform();
  if (!transform.isLinear()) fail(where, "grid \"", name, "\" has a non-linear (frustum) transform, which voltra does not read");
  const openvdb::CoordBBox box = base->evalActiveVoxelBoundingBox();
  if (box.empty()) fail(where, "grid \"", name, "\" has no active voxels");
  const openvdb::Coord size = box.dim();
  Volume volume = allocateVolume(file, {size.x(), size.y(), size.z()}, VoxelType::kFloat32);
  if (auto grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base)) {
    densify(*grid, box, volume);
  } else {
    densify(*openvdb::gridPtrCast<openvdb::DoubleGrid>(base), box, volume);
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
  loaded.info.notes.push_back(concat("grid \"", name, "\", ", base->activeVoxelCount(), " active voxels, densified over their bounding box [",
                                     box.min().x(), " ", box.min().y(), " ", box.min().z(), "]..[", box.max().x(), " ", box.max().y(),
                                     " ", box.max().z(), "]"));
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
  const auto values = volume.as<float>();
  for (int z = 0; z < dims.z; ++z) {
    for (int y = 0; y < dims.y; ++y) {
      for (int x = 0; x < dims.x; ++x) {
        const float v = values[volume.index(x, y, z)];
        if (v != background) accessor.setValue(openvdb::Coord(x, y, z), v);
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
