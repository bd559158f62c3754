#pragma once
// Non-coaxiality of stress and strain increment (paper eqs. 17–19).
#include "femxdem/linalg.hpp"

namespace femxdem {

// Angle of the major (most compressive) principal direction of a symmetric
// 2D tensor given tension positive, measured from the x axis, in (−90°, 90°].
double major_compression_direction_deg(const Mat2& tensor);

// β = θσ − θε (eq. 19): the major principal direction of the Cauchy stress
// minus that of the strain increment, wrapped into (−90°, 90°]. Both
// tensors tension positive. Equivalent to eqs. 17–18 (tan 2θ = 2T13/(T33 −
// T11) in the paper's axes), with atan2 picking the major direction so the
// branch near ±45° is never confused. 0 when either tensor is isotropic.
double non_coaxiality_deg(const Mat2& stress, const Mat2& strain_increment);

}  // namespace femxdem
