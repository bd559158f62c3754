#pragma once
// ASCII VTK XML files for ParaView: the deformed Q8 mesh as
// VTK_QUADRATIC_QUAD cells (our local node order is VTK's), a point cloud of
// Gauss points as VTK_VERTEX cells, and .pvd series files. Every file is
// written atomically (femxdem/atomic_file.hpp).
#include <string>
#include <utility>
#include <vector>

#include "femxdem/fem/mesh.hpp"

namespace femxdem::fem {

// A named field: 1 or 3 components per entry (values stored entry-major).
struct VtkField {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

// Mesh at coordinates x, with point fields (one entry per node) and cell
// fields (one entry per element).
void write_mesh_vtu(const std::string& path, const Mesh& mesh, const std::vector<Vec2>& x,
                    const std::vector<VtkField>& point_fields, const std::vector<VtkField>& cell_fields);

// Points (e.g. Gauss points) with one entry per point in each field.
void write_points_vtu(const std::string& path, const std::vector<Vec2>& points,
                      const std::vector<VtkField>& fields);

// Series of (time, file relative to the .pvd) pairs.
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& entries);

}  // namespace femxdem::fem
