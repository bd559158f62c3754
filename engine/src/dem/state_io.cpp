// A VE state in the checkpoint byte format (io/checkpoint_format.hpp).
#include "femxdem/dem/state_io.hpp"

#include "femxdem/dem/state.hpp"
#include "femxdem/io/checkpoint_format.hpp"

namespace femxdem::dem {

// A field added to one of these structs must be added to save_ve_state and
// load_ve_state too (and kCheckpointVersion raised): these break the build
// until the sizes are updated here.
static_assert(sizeof(DiscArrays) == 14 * sizeof(std::vector<double>),
              "DiscArrays changed: update state_io.cpp");
static_assert(sizeof(BondArrays) == 6 * sizeof(std::vector<double>),
              "BondArrays changed: update state_io.cpp");
static_assert(sizeof(ContactArrays) == 11 * sizeof(std::vector<double>),
              "ContactArrays changed: update state_io.cpp");

void save_ve_state(CheckpointWriter& w, const VeState& s) {
  w.section("VEST");
  w.matrix(s.h);
  w.matrix(s.h_origin);
  const DiscArrays& d = s.discs;
  for (const auto* v : {&d.sx, &d.sy, &d.vx, &d.vy, &d.omega, &d.theta, &d.dtheta, &d.r,
                        &d.inv_mass, &d.inv_inertia, &d.fx, &d.fy, &d.torque})
    w.pod_vector(*v);
  w.pod_vector(d.cluster);
  const BondArrays& b = s.bonds;
  w.pod_vector(b.i);
  w.pod_vector(b.j);
  w.pod_vector(b.pstar);
  w.pod_vector(b.strong);
  w.pod_vector(b.broken);
  w.pod_vector(b.broken_step);
  const ContactArrays& c = s.contacts;
  w.pod_vector(c.i);
  w.pod_vector(c.j);
  w.pod_vector(c.shx);
  w.pod_vector(c.shy);
  w.pod_vector(c.bond);
  w.pod_vector(c.active);
  w.pod_vector(c.ft);
  w.pod_vector(c.m);
  w.pod_vector(c.fn);
  w.pod_vector(c.bx);
  w.pod_vector(c.by);
  w.pod_vector(s.neighbor_ref.sx);
  w.pod_vector(s.neighbor_ref.sy);
  w.matrix(s.neighbor_ref.h);
  w.f64(s.neighbor_ref.skin);
  w.matrix(s.stress);
  w.matrix(s.affine_stiffness);
  w.i64(s.step);
  w.i64(s.rebuilds);
}

void load_ve_state(CheckpointReader& r, VeState& s) {
  r.section("VEST");
  r.matrix(s.h);
  r.matrix(s.h_origin);
  DiscArrays& d = s.discs;
  for (auto* v : {&d.sx, &d.sy, &d.vx, &d.vy, &d.omega, &d.theta, &d.dtheta, &d.r, &d.inv_mass,
                  &d.inv_inertia, &d.fx, &d.fy, &d.torque})
    r.pod_vector(*v);
  r.pod_vector(d.cluster);
  BondArrays& b = s.bonds;
  r.pod_vector(b.i);
  r.pod_vector(b.j);
  r.pod_vector(b.pstar);
  r.pod_vector(b.strong);
  r.pod_vector(b.broken);
  r.pod_vector(b.broken_step);
  ContactArrays& c = s.contacts;
  r.pod_vector(c.i);
  r.pod_vector(c.j);
  r.pod_vector(c.shx);
  r.pod_vector(c.shy);
  r.pod_vector(c.bond);
  r.pod_vector(c.active);
  r.pod_vector(c.ft);
  r.pod_vector(c.m);
  r.pod_vector(c.fn);
  r.pod_vector(c.bx);
  r.pod_vector(c.by);
  r.pod_vector(s.neighbor_ref.sx);
  r.pod_vector(s.neighbor_ref.sy);
  r.matrix(s.neighbor_ref.h);
  s.neighbor_ref.skin = r.f64();
  r.matrix(s.stress);
  r.matrix(s.affine_stiffness);
  s.step = r.i64();
  s.rebuilds = r.i64();
  // The arrays of one kind must agree in length.
  const std::size_t n = d.r.size();
  for (const auto* v : {&d.sx, &d.sy, &d.vx, &d.vy, &d.omega, &d.theta, &d.dtheta, &d.inv_mass,
                        &d.inv_inertia, &d.fx, &d.fy, &d.torque})
    if (v->size() != n) r.fail("corrupt VE state (disc arrays of different lengths)");
  if (d.cluster.size() != n) r.fail("corrupt VE state (disc arrays of different lengths)");
  const std::size_t nb = b.i.size();
  if (b.j.size() != nb || b.pstar.size() != nb || b.strong.size() != nb || b.broken.size() != nb ||
      b.broken_step.size() != nb)
    r.fail("corrupt VE state (bond arrays of different lengths)");
  const std::size_t nc = c.i.size();
  for (std::size_t len : {c.j.size(), c.shx.size(), c.shy.size(), c.bond.size(), c.active.size(),
                          c.ft.size(), c.m.size(), c.fn.size(), c.bx.size(), c.by.size()})
    if (len != nc) r.fail("corrupt VE state (contact arrays of different lengths)");
  if (s.neighbor_ref.sx.size() != s.neighbor_ref.sy.size())
    r.fail("corrupt VE state (neighbour reference arrays of different lengths)");
}

}  // namespace femxdem::dem
