#pragma once
// Small fixed-size types shared by the DEM and FEM code.
#include <Eigen/Dense>

namespace femxdem {
using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
}  // namespace femxdem
