// The VE view's read-out (frame/ve_pick.hpp).
#include "femxdem/frame/ve_pick.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace femxdem::frame {

VeReadout ve_readout(const VeFrame& f, const dem::VeState& s, V2 world) {
  VeReadout out;
  const Disc* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Disc& d : f.discs) {
    const double dx = world.x - d.c.x, dy = world.y - d.c.y;
    const double dist = std::hypot(dx, dy);
    if (dist <= d.r && dist < best_d) best = &d, best_d = dist;
  }
  if (!best || best->index < 0 || static_cast<std::size_t>(best->index) >= s.discs.size())
    return out;
  out.hit = true;
  out.disc = best->index;
  out.radius = best->r;
  const auto& ct = s.contacts;
  const double cx = world.x - best->c.x, cy = world.y - best->c.y;
  const bool central = best_d < 0.3 * best->r;
  double best_score = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < ct.size(); ++k) {
    if (!ct.active[k] || (ct.i[k] != out.disc && ct.j[k] != out.disc)) continue;
    ++out.contacts;
    // The branch vector from i to j's image, seen from the hovered disc.
    const auto i = static_cast<std::size_t>(ct.i[k]), j = static_cast<std::size_t>(ct.j[k]);
    const Vec2 b = s.h * (Vec2(s.discs.sx[j] + ct.shx[k], s.discs.sy[j] + ct.shy[k]) -
                          Vec2(s.discs.sx[i], s.discs.sy[i]));
    const double sign = ct.i[k] == out.disc ? 1.0 : -1.0;
    const double score = central ? std::fabs(ct.fn[k])
                                 : sign * (b.x() * cx + b.y() * cy) / (b.norm() * best_d + 1e-300);
    if (score > best_score) best_score = score, out.contact = static_cast<std::int32_t>(k);
  }
  const auto& bd = s.bonds;
  for (std::size_t k = 0; k < bd.size(); ++k)
    if (bd.broken[k] && (bd.i[k] == out.disc || bd.j[k] == out.disc)) ++out.broken_bonds;
  if (out.contact >= 0) {
    const auto k = static_cast<std::size_t>(out.contact);
    out.i = ct.i[k];
    out.j = ct.j[k];
    out.fn = ct.fn[k];
    out.ft = ct.ft[k];
    if (ct.bond[k] >= 0) {
      out.bond = bd.strong[static_cast<std::size_t>(ct.bond[k])] ? "strong bond" : "weak bond";
    } else {
      out.bond = "no bond";
      for (std::size_t b = 0; b < bd.size(); ++b)
        if (bd.broken[b] &&
            ((bd.i[b] == out.i && bd.j[b] == out.j) || (bd.i[b] == out.j && bd.j[b] == out.i)))
          out.bond = "broken bond";
    }
  }
  return out;
}

std::string ve_readout_text(const VeReadout& r) {
  if (!r.hit) return "";
  char line[256];
  if (r.contact < 0) {
    std::snprintf(line, sizeof line, "disc %d r %.4g m: no force-carrying contact, %d broken bonds",
                  r.disc, r.radius, r.broken_bonds);
  } else {
    std::snprintf(line, sizeof line,
                  "disc %d r %.4g m, %d contacts, %d broken bonds; contact %d-%d fn %.6g N "
                  "ft %.6g N %s",
                  r.disc, r.radius, r.contacts, r.broken_bonds, r.i, r.j, r.fn, r.ft,
                  r.bond.c_str());
  }
  return line;
}

}  // namespace femxdem::frame
