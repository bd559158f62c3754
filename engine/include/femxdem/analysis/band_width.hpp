#pragma once
// A band's width from the strain profile across it (docs/analysis.md
// "Band width from the profile"; issue 34 item 2): the full width at half
// maximum (FWHM) of a Gauss-point field along lines normal to the band.
//
// Band::width (area / length of the band's elements) can only take values
// the mesh sets; this measure reads the field between the Gauss points, so
// a band narrower than an element is reported only if the field is.
//
// The field between the points: in each element, the bilinear function of
// the parent coordinates (ξ, η) through its four 2×2 Gauss values (the
// usual extrapolation of Gauss-point results; exact for a field bilinear in
// (ξ, η)). It is not smoothed across elements: smoothing would widen a band
// one element wide, which is what the measure must be able to show.
//
// The lines: one through the centroid of each element of the band's main
// segment, at the band's angle + 90°, clipped to the nodes' bounding box,
// sampled every cell / 20 (cell = √(area / elements)), the centroid being
// a sample; samples outside every element are gaps. On each line: the
// maximum over the samples inside the main segment's elements (a reflected
// part of the band elsewhere on the line is not this band), then from it
// outward on either side the first sample at or below half that maximum,
// the crossing placed by linear interpolation between it and the sample
// before. A line is valid when its maximum is positive and both crossings
// are found before a gap or the line's end. The width is the median of the
// valid lines' widths (the mean of the middle two for an even count); with
// fewer than 2 valid lines it is NaN and `reason` says why.
//
// The half maximum is taken from zero, not from a baseline: the field meant
// is a non-negative increment (width_fwhm_at) that is near zero outside a
// band, and a field that stays above half its maximum across the specimen
// (a homogeneous one) has no width.
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "femxdem/analysis/band.hpp"
#include "femxdem/linalg.hpp"

namespace femxdem::analysis {

struct RunData;

struct FwhmWidth {
  // [m] the median FWHM over the valid lines; NaN when not measured.
  double width = std::numeric_limits<double>::quiet_NaN();
  int lines = 0;       // valid lines (both crossings found)
  int tried = 0;       // lines drawn (one per main-segment element)
  std::string reason;  // why width is NaN; empty when it is measured
};

// The FWHM of gauss_value (4 per element, element e owning [4e, 4e + 4), in
// the order of fem::kGauss2x2) across `band` (its main segment and angle)
// on the Q8 mesh (nodes at the field's configuration, connectivity in the
// local order of fem/mesh.hpp). InputError on mismatched sizes.
FwhmWidth band_width_fwhm(const std::vector<Vec2>& nodes,
                          const std::vector<std::array<std::int32_t, 8>>& elements,
                          const std::vector<double>& gauss_value, const Band& band);

// The field width_fwhm is measured on at output step s: the equivalent
// deviatoric strain √(⅔ e′:e′) (fem::equivalent_deviatoric_strain, the
// invariant of gauss.csv's eps_invariant and so of the band detector) of the
// strain increment since the previous output step, e(s) − e(s − 1) from
// gauss.csv's e11, e22, e12 (e(s) itself at the first output step).
std::vector<double> strain_increment_invariant(const RunData& run, std::size_t s);

// band_width_fwhm of strain_increment_invariant at output step s across
// `band` (band_at(run, s)), on the nodes of that step's mesh file; NaN with a
// reason when the step has no mesh file or gauss.csv no strain columns.
FwhmWidth width_fwhm_at(const RunData& run, std::size_t s, const Band& band);

}  // namespace femxdem::analysis
