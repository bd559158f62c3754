#include "femxdem/analysis/element_series.hpp"

#include <algorithm>

namespace femxdem::analysis {

Envelope element_envelope(const RunData& r, const std::string& column, int e) {
  std::vector<std::vector<double>> samples;
  for (std::size_t s = 0; s < r.steps.size(); ++s) {
    const auto& v = r.at(column, s);
    samples.emplace_back(v.begin() + 4 * e, v.begin() + 4 * e + 4);
  }
  return envelope(samples);
}

Envelope elements_envelope(const RunData& r, const std::string& column,
                           const std::vector<int>& els) {
  std::vector<std::vector<double>> samples;
  for (std::size_t s = 0; s < r.steps.size(); ++s) {
    const std::vector<double> m = r.element_mean(column, s);
    std::vector<double> pick;
    for (int e : els) pick.push_back(m[static_cast<std::size_t>(e)]);
    samples.push_back(pick);
  }
  return envelope(samples);
}

std::vector<double> elements_sum(const RunData& r, const std::string& column,
                                 const std::vector<int>& els) {
  std::vector<double> out;
  for (std::size_t s = 0; s < r.steps.size(); ++s) {
    const auto& v = r.at(column, s);
    double sum = 0;
    for (int e : els)
      for (int q = 0; q < 4; ++q)
        sum += v[4 * static_cast<std::size_t>(e) + static_cast<std::size_t>(q)];
    out.push_back(sum);
  }
  return out;
}

std::vector<int> band_or(const Band& b, int fallback) {
  return b.empty() ? std::vector<int>{fallback} : b.elements;
}

std::vector<int> outside_elements(const RunData& r, const std::vector<int>& els) {
  std::vector<int> out;
  for (int e = 0; e < r.elements; ++e)
    if (std::find(els.begin(), els.end(), e) == els.end()) out.push_back(e);
  return out;
}

}  // namespace femxdem::analysis
