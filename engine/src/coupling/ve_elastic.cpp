#include "femxdem/coupling/ve_elastic.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "femxdem/dem/contact_law.hpp"
#include "femxdem/error.hpp"

namespace femxdem {
namespace {

using Row4 = Eigen::Matrix<double, 1, 4>;

// One active contact's linearised kinematics: each of separation, slip and
// roll is (row on the six disc dofs [ux_i, uy_i, θ_i, ux_j, uy_j, θ_j]) +
// (row on flatten(ΔF)). Lever arms and normal are the committed ones.
struct ContactRows {
  Eigen::Matrix<double, 3, 6> B = Eigen::Matrix<double, 3, 6>::Zero();   // dofs
  Eigen::Matrix<double, 3, 4> G = Eigen::Matrix<double, 3, 4>::Zero();   // ΔF
  Eigen::Matrix<double, 2, 4> dl = Eigen::Matrix<double, 2, 4>::Zero();  // affine Δℓ
};

ContactRows contact_rows(const dem::VeState& st, std::size_t k) {
  const dem::ContactArrays& c = st.contacts;
  const auto i = static_cast<std::size_t>(c.i[k]), j = static_cast<std::size_t>(c.j[k]);
  const Vec2 b(c.bx[k], c.by[k]);
  const double d = b.norm();
  const Vec2 n = b / d;
  const Vec2 t(-n.y(), n.x());
  const double overlap = st.discs.r[i] + st.discs.r[j] - d;
  const double ai = st.discs.r[i] - 0.5 * overlap, aj = st.discs.r[j] - 0.5 * overlap;
  ContactRows r;
  // Δℓ = ΔF·ℓ + u_j − u_i (ℓ = h·(s_j + shift − s_i), u = h·Δs).
  for (int a = 0; a < 2; ++a) {
    r.B(0, a) = -n[a];
    r.B(0, 3 + a) = n[a];
    r.B(1, a) = -t[a];
    r.B(1, 3 + a) = t[a];
    for (int l = 0; l < 2; ++l) {
      r.G(0, fem::pair_index(a, l)) = n[a] * b[l];
      r.G(1, fem::pair_index(a, l)) = t[a] * b[l];
      r.dl(a, fem::pair_index(a, l)) = b[l];
    }
  }
  r.B(1, 2) = -ai;  // the slip at the middle of the overlap, as forces.cpp
  r.B(1, 5) = -aj;
  r.B(2, 2) = -1.0;
  r.B(2, 5) = 1.0;
  return r;
}

bool spring_active(const dem::VeState& st, std::size_t k) {
  return st.contacts.active[k] != 0;
}

}  // namespace

fem::Tangent4 contact_stiffness_operator(const dem::VeModel& model, const dem::VeState& st) {
  fem::Tangent4 C = fem::Tangent4::Zero();
  const dem::ContactArrays& c = st.contacts;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.active[k]) continue;
    const Vec2 l(c.bx[k], c.by[k]);
    const Vec2 n = l.normalized();
    const Vec2 t(-n.y(), n.x());
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        for (int kk = 0; kk < 2; ++kk)
          for (int ll = 0; ll < 2; ++ll) {
            C(fem::pair_index(i, j), fem::pair_index(kk, ll)) +=
                (model.contact.kn * n[i] * n[kk] + model.contact.kt * t[i] * t[kk]) * l[j] * l[ll];
          }
  }
  return C / st.area();
}

VeElasticResponse relaxed_elastic_response(const dem::VeModel& model, const dem::VeState& st) {
  const dem::ContactParams& p = model.contact;
  const dem::ContactArrays& c = st.contacts;
  const std::size_t nd = st.discs.size();
  const auto ndof = static_cast<Eigen::Index>(3 * nd);
  const Eigen::Vector3d k(p.kn, p.kt, p.rolling ? p.kr : 0.0);

  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(36 * c.size() + static_cast<std::size_t>(ndof));
  Eigen::MatrixXd KdF = Eigen::MatrixXd::Zero(ndof, 4);
  fem::Tangent4 KFF = fem::Tangent4::Zero();
  VeElasticResponse out;
  std::vector<ContactRows> rows(c.size());
  for (std::size_t kc = 0; kc < c.size(); ++kc) {
    if (!spring_active(st, kc)) continue;
    ++out.springs;
    const ContactRows r = contact_rows(st, kc);
    rows[kc] = r;
    const Eigen::Matrix<double, 6, 6> Kl = r.B.transpose() * k.asDiagonal() * r.B;
    const Eigen::Matrix<double, 6, 4> Kx = r.B.transpose() * k.asDiagonal() * r.G;
    KFF += r.G.transpose() * k.asDiagonal() * r.G;
    const Eigen::Index base[2] = {3 * Eigen::Index(c.i[kc]), 3 * Eigen::Index(c.j[kc])};
    for (int a = 0; a < 6; ++a) {
      const Eigen::Index ga = base[a / 3] + a % 3;
      KdF.row(ga) += Kx.row(a);
      for (int bb = 0; bb < 6; ++bb) trip.emplace_back(ga, base[bb / 3] + bb % 3, Kl(a, bb));
    }
  }
  // A tiny diagonal spring on every dof: it removes the rigid translation of
  // the periodic cell and the mechanisms of rattlers and floppy discs (no or
  // too few contacts) from K_dd. The load K_dF·ΔF lies in the range of the
  // springs, so these modes carry none of it: they come out ~0, i.e. such a
  // disc keeps its affine place, as in the DEM.
  const double r2 = 0.25 * model.mean_diameter * model.mean_diameter;
  for (Eigen::Index a = 0; a < ndof; ++a)
    trip.emplace_back(a, a, 1e-10 * p.kn * (a % 3 == 2 ? r2 : 1.0));
  Eigen::SparseMatrix<double> Kdd(ndof, ndof);
  Kdd.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(Kdd);
  if (ldlt.info() != Eigen::Success)
    throw SimulationError("relaxed elastic operator: the VE's contact stiffness did not factorise");
  const Eigen::MatrixXd U = ldlt.solve(-KdF);  // [dofs × 4] relaxed disc motion per ΔF

  const double inv_area = 1.0 / st.area();
  fem::Tangent4 C = (KFF + KdF.transpose() * U) * inv_area;

  // The stress's first-order change with the geometry, at the committed
  // forces: each contact force turns with its normal (Δn = t·(t·Δℓ)/d), the
  // branch it is multiplied by stretches (F ⊗ Δℓ), and the area changes
  // (σ·tr ΔF). These make a rigid rotation rotate σ (Δσ = Wσ − σW) instead
  // of leaving it unchanged. What is neglected is the same geometry in the
  // equilibrium of the discs (the geometric stiffness fn/d, ft/d of turning
  // contact forces, and the lever arms' change with the overlap): relative
  // to the springs it is of order fn/(kn·d) = overlap/d, small in a stiff
  // packing, and it would make K_dd unsymmetric for a second-order gain.
  fem::Tangent4 Cg = fem::Tangent4::Zero();
  Mat2 sigma_c = Mat2::Zero();
  out.separation.assign(c.size(), Eigen::Vector4d::Zero());
  out.slip.assign(c.size(), Eigen::Vector4d::Zero());
  out.roll.assign(c.size(), Eigen::Vector4d::Zero());
  for (std::size_t kc = 0; kc < c.size(); ++kc) {
    const auto i = static_cast<Eigen::Index>(c.i[kc]), j = static_cast<Eigen::Index>(c.j[kc]);
    Eigen::Matrix<double, 6, 4> Ul;
    Ul.topRows(3) = U.middleRows(3 * i, 3);
    Ul.bottomRows(3) = U.middleRows(3 * j, 3);
    ContactRows r = spring_active(st, kc) ? rows[kc] : contact_rows(st, kc);
    const Eigen::Matrix<double, 3, 4> kin = r.G + r.B * Ul;
    out.separation[kc] = kin.row(0).transpose();
    out.slip[kc] = kin.row(1).transpose();
    out.roll[kc] = kin.row(2).transpose();
    if (!spring_active(st, kc)) continue;
    const Vec2 b(c.bx[kc], c.by[kc]);
    const double d = b.norm();
    const Vec2 n = b / d, t(-n.y(), n.x());
    const Vec2 force = -c.fn[kc] * n + c.ft[kc] * t;  // on disc i
    const Vec2 turn = -c.fn[kc] * t - c.ft[kc] * n;   // its change per unit rotation of n
    const Eigen::Matrix<double, 2, 4> dl =
        r.dl + U.middleRows(3 * j, 2) - U.middleRows(3 * i, 2);  // Δℓ per ΔF
    const Row4 tdl = t.transpose() * dl / d;                     // rotation of n per ΔF
    for (int a = 0; a < 2; ++a)
      for (int l = 0; l < 2; ++l)
        Cg.row(fem::pair_index(a, l)) += turn[a] * b[l] * tdl + force[a] * dl.row(l);
    sigma_c += force * b.transpose();
  }
  sigma_c *= inv_area;
  Cg *= inv_area;
  for (int a = 0; a < 2; ++a)
    for (int l = 0; l < 2; ++l) {
      Cg(fem::pair_index(a, l), 0) -= sigma_c(a, l);
      Cg(fem::pair_index(a, l), 3) -= sigma_c(a, l);
    }
  C += Cg;
  // The material reports the symmetric part of σ.
  const Eigen::Matrix<double, 1, 4> shear = 0.5 * (C.row(1) + C.row(2));
  C.row(1) = shear;
  C.row(2) = shear;
  out.C = C;
  out.disc_u.resize(nd);
  for (std::size_t a = 0; a < nd; ++a) out.disc_u[a] = U.middleRows(3 * Eigen::Index(a), 2);
  return out;
}

namespace {

// |f| − limit of a frictional limit; ≥ 0 at the limit.
double excess(double f, double limit) {
  return std::fabs(f) - limit;
}

}  // namespace

InelasticReason elastic_increment(const dem::VeModel& model, const dem::VeState& st,
                                  const VeElasticResponse& resp, const Mat2& dF, double safety,
                                  double tolerance) {
  const dem::ContactParams& p = model.contact;
  const dem::ContactArrays& c = st.contacts;
  const Eigen::Vector4d f = safety * flatten(dF);
  // The stress the predicted sliding, rolling, opening and closing events
  // would leave wrong, allowed up to tolerance·σ3 (the first such event
  // names the reason when the sum exceeds it).
  const double allowed = tolerance * model.sigma3 * st.area();
  double carried = 0;
  InelasticReason first_slip = InelasticReason::None;
  const auto slip = [&](double e, double lever, InelasticReason why) {
    carried += e * lever;
    if (first_slip == InelasticReason::None) first_slip = why;
    return carried > allowed;
  };
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double ds = resp.separation[k].dot(f);
    const std::int32_t bond = p.bonds ? c.bond[k] : -1;
    if (!c.active[k] && bond < 0) {
      const double gap =
          std::hypot(c.bx[k], c.by[k]) - (st.discs.r[static_cast<std::size_t>(c.i[k])] +
                                          st.discs.r[static_cast<std::size_t>(c.j[k])]);
      // Closing: the force the new contact would carry is missed.
      if (-ds >= gap &&
          slip(p.kn * (-ds - gap), std::hypot(c.bx[k], c.by[k]), InelasticReason::Closes))
        return first_slip;
      continue;
    }
    const double fn = c.fn[k] - p.kn * ds;
    const double ft = c.ft[k] + p.kt * resp.slip[k].dot(f);
    const double m = p.rolling ? c.m[k] + p.kr * resp.roll[k].dot(f) : 0.0;
    if (bond >= 0) {
      const double strength = st.bonds.pstar[static_cast<std::size_t>(bond)] * p.strength_scale;
      const double z = dem::bond_zeta(p, strength, fn, ft, m);
      const double z0 = dem::bond_zeta(p, strength, c.fn[k], c.ft[k], c.m[k]);
      if (!std::isfinite(z) || (z >= 0 && z > z0)) return InelasticReason::BondFails;
      continue;
    }
    if (fn <= 0) {
      // Opening: the (tensile) force it would go on carrying is wrong.
      if (slip(-fn + std::fabs(ft), std::hypot(c.bx[k], c.by[k]), InelasticReason::Opens) ||
          slip(std::fabs(m), 2.0, InelasticReason::Opens))
        return first_slip;
      continue;
    }
    const double e = excess(ft, p.mu * fn), e0 = excess(c.ft[k], p.mu * c.fn[k]);
    if (e >= 0 && e > e0 && slip(e, std::hypot(c.bx[k], c.by[k]), InelasticReason::Sliding))
      return first_slip;
    if (p.rolling) {
      const double er = excess(m, p.mu_r * fn), er0 = excess(c.m[k], p.mu_r * c.fn[k]);
      if (er >= 0 && er > er0 && slip(er, 2.0, InelasticReason::Rolling)) return first_slip;
    }
  }
  // The neighbour list must stay valid over the predicted motion, as the
  // DEM step checks it (dem/step.cpp): otherwise a pair it does not hold
  // could close unseen.
  const dem::NeighborReference& ref = st.neighbor_ref;
  if (ref.sx.size() != st.discs.size()) return InelasticReason::Skin;
  double max_d = 0;
  for (std::size_t a = 0; a < st.discs.size(); ++a) {
    const Vec2 since(st.discs.sx[a] - ref.sx[a], st.discs.sy[a] - ref.sy[a]);
    const Vec2 u = st.h * since + resp.disc_u[a] * f;
    max_d = std::max(max_d, u.norm());
  }
  const Mat2 h_new = (Mat2::Identity() + safety * dF) * st.h;
  const double stretch = (h_new * ref.h.inverse() - Mat2::Identity()).norm();
  if (2.0 * max_d + stretch * (2.0 * model.r_max + ref.skin) >= ref.skin)
    return InelasticReason::Skin;
  return InelasticReason::None;
}

}  // namespace femxdem
