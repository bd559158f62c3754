#include "femxdem/fem/mesh.hpp"

#include <string>

#include "femxdem/error.hpp"

namespace femxdem::fem {

namespace {

// First node index of node row r (see the numbering in mesh.hpp).
int row_start(int nx, int r) {
  const int pair = r / 2;  // complete (even + odd) row pairs below r
  return pair * (3 * nx + 2) + ((r % 2) ? 2 * nx + 1 : 0);
}

}  // namespace

int mesh_node_index(const Mesh& mesh, int row, int i) { return row_start(mesh.nx, row) + i; }

int mesh_base_anchor(const Mesh& mesh) { return mesh_node_index(mesh, 0, mesh.nx); }

Mesh make_structured_mesh(double width, double height, int nx, int ny) {
  if (!(width > 0)) throw InputError("mesh width must be > 0, got " + std::to_string(width));
  if (!(height > 0)) throw InputError("mesh height must be > 0, got " + std::to_string(height));
  if (nx < 1 || nx > 1000) throw InputError("mesh nx must be in [1, 1000], got " + std::to_string(nx));
  if (ny < 1 || ny > 1000) throw InputError("mesh ny must be in [1, 1000], got " + std::to_string(ny));

  Mesh m;
  m.nx = nx;
  m.ny = ny;
  m.width = width;
  m.height = height;
  const double dx = width / nx, dy = height / ny;
  for (int r = 0; r <= 2 * ny; ++r) {
    const double y = (r == 2 * ny) ? height : 0.5 * dy * r;  // exact top edge
    if (r % 2 == 0) {
      for (int i = 0; i <= 2 * nx; ++i) {
        const double x = (i == 2 * nx) ? width : 0.5 * dx * i;
        m.x0.emplace_back(x, y);
      }
    } else {
      for (int i = 0; i <= nx; ++i) m.x0.emplace_back(i == nx ? width : dx * i, y);
    }
  }

  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int b = row_start(nx, 2 * j), mrow = row_start(nx, 2 * j + 1), t = row_start(nx, 2 * j + 2);
      m.elements.push_back(Element{b + 2 * i, b + 2 * i + 2, t + 2 * i + 2, t + 2 * i,  // corners
                                   b + 2 * i + 1, mrow + i + 1, t + 2 * i + 1, mrow + i});
    }
  }

  for (int i = 0; i <= 2 * nx; ++i) {
    m.base.push_back(row_start(nx, 0) + i);
    m.top.push_back(row_start(nx, 2 * ny) + i);
  }
  for (int r = 0; r <= 2 * ny; ++r) {
    m.left.push_back(row_start(nx, r));
    m.right.push_back(row_start(nx, r) + ((r % 2) ? nx : 2 * nx));
  }
  for (int j = 0; j < ny; ++j) {
    const Element& l = m.elements[mesh_element_index(m, 0, j)];
    const Element& r = m.elements[mesh_element_index(m, nx - 1, j)];
    m.left_edges.push_back(Edge3{l[3], l[7], l[0]});   // downwards
    m.right_edges.push_back(Edge3{r[1], r[5], r[2]});  // upwards
  }
  return m;
}

Eigen::Matrix<double, 8, 2> element_coordinates(const std::vector<Vec2>& x, const Element& el) {
  Eigen::Matrix<double, 8, 2> xe;
  for (int a = 0; a < 8; ++a) xe.row(a) = x[el[a]].transpose();
  return xe;
}

}  // namespace femxdem::fem
