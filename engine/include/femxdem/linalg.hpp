#pragma once
// Small fixed-size types shared by the DEM and FEM code. Only <Eigen/Core>:
// the types and their arithmetic. A unit that inverts, factorises or takes a
// determinant includes the Eigen module it uses (<Eigen/Dense>, <Eigen/LU>).
#include <Eigen/Core>

namespace femxdem {
using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
}  // namespace femxdem
