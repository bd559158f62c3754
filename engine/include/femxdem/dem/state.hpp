#pragma once
// The mutable state of one Volume Element: a periodic cell of discs with its
// contacts and cemented bonds. Everything that influences the future of the
// simulation lives here (MuJoCo's mjData idea), so copying a VeState is a
// complete save point: the macro solver re-runs increments from a committed
// copy and gets bit-identical results.
//
// Layout: structure of arrays, one vector per field. Sizes: N discs, C
// neighbour-list pairs (candidates, touching or not), B bonds ever made.
//
// Each struct is followed by its field list, an X-macro as MuJoCo's
// mjxmacro.h: the one place that says which fields exist and in which order
// they are saved. Everything that must see every field — the checkpoint
// (state_io.cpp), resize, the neighbour list's history transfer, the
// checkpoint checks, the tests' bit-for-bit comparison and the determinism
// fingerprint — is built on these lists, through for_each_field and
// for_each_leaf below or the macros themselves. A field added to a struct
// but not to its list breaks the build (the checks at the end of this file).
// Adding a field also changes the checkpoint layout and the fingerprint:
// raise kCheckpointVersion and update kExpectedFingerprint with it
// (docs/checkpoint.md, "The VE field lists").
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "femxdem/linalg.hpp"

namespace femxdem::dem {

struct DiscArrays {
  std::vector<double> sx, sy;          // [N] reduced coordinates in the cell (x = h·s)
  std::vector<double> vx, vy;          // [N] velocity relative to the affine field [m/s]
  std::vector<double> omega;           // [N] spin relative to the affine spin [rad/s]
  std::vector<double> theta;           // [N] total rotation since the packing was made [rad]
  std::vector<double> dtheta;          // [N] total rotation during the last step [rad]
  std::vector<double> r;               // [N] radius [m]
  std::vector<double> inv_mass;        // [N] 1/m, m = ρ·π·r² per unit thickness [1/kg]
  std::vector<double> inv_inertia;     // [N] 1/I, I = m·r²/2 [1/(kg·m²)]
  std::vector<double> fx, fy, torque;  // [N] resultant of the last force evaluation
  std::vector<std::int32_t> cluster;   // [N] meso-grain id, −1 for a single disc

  std::size_t size() const { return r.size(); }
  // New discs get each field's value from the list (cluster −1, else 0).
  void resize(std::size_t n);
};

// X(element type, name, value of a new element), in checkpoint order. Every
// entry is a std::vector<element type> of length N.
#define FEMXDEM_DISC_FIELDS(X) \
  X(double, sx, 0)             \
  X(double, sy, 0)             \
  X(double, vx, 0)             \
  X(double, vy, 0)             \
  X(double, omega, 0)          \
  X(double, theta, 0)          \
  X(double, dtheta, 0)         \
  X(double, r, 0)              \
  X(double, inv_mass, 0)       \
  X(double, inv_inertia, 0)    \
  X(double, fx, 0)             \
  X(double, fy, 0)             \
  X(double, torque, 0)         \
  X(std::int32_t, cluster, -1)

// Every bond ever assigned; intact or broken. Sorted by (i, j), i < j.
struct BondArrays {
  std::vector<std::int32_t> i, j;         // [B] disc indices
  std::vector<double> pstar;              // [B] p*: strength |fn0| = p*·ā·σ3
  std::vector<std::uint8_t> strong;       // [B] 1 for a strong (meso-grain) bond, 0 for weak
  std::vector<std::uint8_t> broken;       // [B] 1 once ζ ≥ 0 was reached (irreversible)
  std::vector<std::int32_t> broken_step;  // [B] DEM step of breakage, −1 if intact

  std::size_t size() const { return i.size(); }
  // An intact bond; the fields not given get their value from the list.
  void push(std::int32_t a, std::int32_t b, double p, bool is_strong);
};

// X(element type, name, value of a new element), in checkpoint order; [B] each.
#define FEMXDEM_BOND_FIELDS(X) \
  X(std::int32_t, i, 0)        \
  X(std::int32_t, j, 0)        \
  X(double, pstar, 0)          \
  X(std::uint8_t, strong, 0)   \
  X(std::uint8_t, broken, 0)   \
  X(std::int32_t, broken_step, -1)

// Neighbour-list pairs, sorted by (i, j) with i < j. A pair is a candidate
// within the skin; it is "active" while touching or bonded.
struct ContactArrays {
  std::vector<std::int32_t> i, j;      // [C] disc indices
  std::vector<std::int32_t> shx, shy;  // [C] periodic image of j: s_j + (shx, shy)
  std::vector<std::int32_t> bond;      // [C] index of an intact bond, or −1
  std::vector<std::uint8_t> active;    // [C] 1 if the pair interacted in the last step
  std::vector<double> ft, m;           // [C] history: tangential force, rolling moment
  std::vector<double> fn;              // [C] normal force of the last step (tension < 0)
  std::vector<double> bx, by;          // [C] branch vector at the last step [m]

  std::size_t size() const { return i.size(); }
  // New pairs get each field's value from the list (all 0).
  void resize(std::size_t n);
};

// The contact fields in two parts, each X(element type, name, value of a new
// element), [C] each. The pair itself — which discs, which periodic image,
// which bond — is worked out afresh by every neighbour-list rebuild, which
// must set each of these fields (neighbors.cpp counts them):
#define FEMXDEM_CONTACT_PAIR_FIELDS(X) \
  X(std::int32_t, i, 0)                \
  X(std::int32_t, j, 0)                \
  X(std::int32_t, shx, 0)              \
  X(std::int32_t, shy, 0)              \
  X(std::int32_t, bond, 0)
// What a pair carries from one step to the next: a rebuild copies it to the
// new list for a pair listed before, and starts a new pair from the values
// here (then its branch vector from the geometry).
#define FEMXDEM_CONTACT_HISTORY_FIELDS(X) \
  X(std::uint8_t, active, 0)              \
  X(double, ft, 0)                        \
  X(double, m, 0)                         \
  X(double, fn, 0)                        \
  X(double, bx, 0)                        \
  X(double, by, 0)
// All of them, in checkpoint order.
#define FEMXDEM_CONTACT_FIELDS(X) FEMXDEM_CONTACT_PAIR_FIELDS(X) FEMXDEM_CONTACT_HISTORY_FIELDS(X)

// Where the discs and the cell were when the neighbour list was built.
struct NeighborReference {
  std::vector<double> sx, sy;  // [N] reduced coordinates at build time
  Mat2 h = Mat2::Identity();   // cell at build time
  double skin = 0;             // skin used for that build [m]
};

// X(type, name), in checkpoint order.
#define FEMXDEM_NEIGHBOR_REF_FIELDS(X) \
  X(std::vector<double>, sx)           \
  X(std::vector<double>, sy)           \
  X(Mat2, h)                           \
  X(double, skin)

struct VeState {
  Mat2 h = Mat2::Identity();         // cell: columns are the two edge vectors [m]
  Mat2 h_origin = Mat2::Identity();  // cell when loading began (strain reference)
  DiscArrays discs;
  BondArrays bonds;
  ContactArrays contacts;
  NeighborReference neighbor_ref;
  Mat2 stress = Mat2::Zero();  // Love–Weber Cauchy stress of the last step, tension > 0 [Pa]
  Mat2 affine_stiffness =
      Mat2::Zero();  // (1/A)Σ kn·n_a²·b_b²: (0,0), (1,1) normal, (0,1) shear; for the servo
  std::int64_t step = 0;      // DEM steps taken since the packing was made
  std::int64_t rebuilds = 0;  // neighbour-list rebuilds (a performance counter)

  // det h written out (Eigen's 2×2 determinant, the same products in the
  // same order) so this header needs only <Eigen/Core>.
  double area() const { return std::abs(h(0, 0) * h(1, 1) - h(1, 0) * h(0, 1)); }
};

// X(type, name), in checkpoint order; the four groups have lists of their own.
#define FEMXDEM_VE_STATE_FIELDS(X)   \
  X(Mat2, h)                         \
  X(Mat2, h_origin)                  \
  X(DiscArrays, discs)               \
  X(BondArrays, bonds)               \
  X(ContactArrays, contacts)         \
  X(NeighborReference, neighbor_ref) \
  X(Mat2, stress)                    \
  X(Mat2, affine_stiffness)          \
  X(std::int64_t, step)              \
  X(std::int64_t, rebuilds)

// ---- visiting the fields ---------------------------------------------------

// FieldList<S> is the list of S as code: its names, and visit(f, s...)
// calling f(name, s.field...) for each field in list order, on one or more
// structs of the same type at once (one to save, two to compare or copy).
template <class S>
struct FieldList;  // defined for the five structs above only

#define FEMXDEM_FIELD_NAME_(type, name, ...) #name,
#define FEMXDEM_FIELD_VISIT_(type, name, ...) f(#name, s.name...);
#define FEMXDEM_FIELD_LIST_(S, LIST)                                                            \
  template <>                                                                                   \
  struct FieldList<S> {                                                                         \
    static constexpr auto names = std::to_array<std::string_view>({LIST(FEMXDEM_FIELD_NAME_)}); \
    template <class F, class... T>                                                              \
    static void visit(F& f, T&... s) {                                                          \
      LIST(FEMXDEM_FIELD_VISIT_)                                                                \
    }                                                                                           \
  };
FEMXDEM_FIELD_LIST_(DiscArrays, FEMXDEM_DISC_FIELDS)
FEMXDEM_FIELD_LIST_(BondArrays, FEMXDEM_BOND_FIELDS)
FEMXDEM_FIELD_LIST_(ContactArrays, FEMXDEM_CONTACT_FIELDS)
FEMXDEM_FIELD_LIST_(NeighborReference, FEMXDEM_NEIGHBOR_REF_FIELDS)
FEMXDEM_FIELD_LIST_(VeState, FEMXDEM_VE_STATE_FIELDS)
#undef FEMXDEM_FIELD_LIST_
#undef FEMXDEM_FIELD_VISIT_
#undef FEMXDEM_FIELD_NAME_

template <class S>
concept HasFieldList = requires {
  FieldList<std::remove_const_t<S>>::names;
};

// f(name, field) for each field of s; f(name, field_of_a, field_of_b) for
// two structs of one type (const or not).
template <HasFieldList S, class F>
void for_each_field(S& s, F&& f) {
  FieldList<std::remove_const_t<S>>::visit(f, s);
}
template <HasFieldList S, HasFieldList T, class F>
requires std::is_same_v<std::remove_const_t<S>, std::remove_const_t<T>>
void for_each_field(S& a, T& b, F&& f) {
  FieldList<std::remove_const_t<S>>::visit(f, a, b);
}

// True for the fields that are arrays (std::vector), false for matrices and scalars.
template <class T>
inline constexpr bool is_array_field_v = false;
template <class T, class A>
inline constexpr bool is_array_field_v<std::vector<T, A>> = true;

// The name of a VeState leaf: group "discs" and name "sx"; the group is
// empty for VeState's own fields ("h", "step").
struct FieldName {
  std::string_view group, name;
  std::string str() const {
    return group.empty() ? std::string(name) : std::string(group) + "." + std::string(name);
  }
};

// f(FieldName, leaf...) for every leaf of one or more VeStates, in
// checkpoint order: VeState's own matrices and counters, and every field of
// its four groups in their place. A leaf is a std::vector, a Mat2 or a scalar.
template <class F, class... S>
void for_each_leaf(F&& f, S&... s) {
  static_assert((std::is_same_v<std::remove_const_t<S>, VeState> && ...),
                "for_each_leaf visits VeStates");
  auto field = [&f]<class M, class... More>(const char* name, M& m, More&... more) {
    if constexpr (HasFieldList<M>) {
      auto leaf = [&f, name](const char* leaf_name, auto&... l) {
        f(FieldName{name, leaf_name}, l...);
      };
      FieldList<std::remove_const_t<M>>::visit(leaf, m, more...);
    } else {
      f(FieldName{{}, name}, m, more...);
    }
  };
  FieldList<VeState>::visit(field, s...);
}

// ---- the compile-time check: each list names exactly its struct's fields ----
//
// For each struct: (1) every listed name is a field of the listed type (the
// type checks below); (2) the list has as many entries as the struct has
// fields, counted as the largest number of initialisers the aggregate
// accepts (Boost.PFR's technique); (3) no name is listed twice. Together:
// the list is exactly the set of the struct's fields, so a field added to a
// struct and not to its list, a list entry removed, or a field's type
// changed in one place only fails to compile, naming the struct.
//
// What it cannot catch: the list's order is the checkpoint order, and the
// struct's order is not checked against it, so a reordered list compiles
// (and silently changes the checkpoint layout: the determinism fingerprint
// test, tests/unit/run_fingerprint_test.cpp, which hashes in list order,
// fails instead). Nor does it know what a field means: whether a new
// contact field belongs to the pair or to the history part, whether its
// value needs a range check in run/checkpoint_checks.cpp, or whether it
// should be state at all (a cache that need not be saved still has to be
// listed, and is then saved and compared). And it needs the structs to stay
// aggregates of plain fields (no constructors, base classes, private or
// C-array fields: a C array would count as one initialiser per element).
namespace detail {

struct AnyField {
  template <class T>
  operator T() const;  // never defined: only used unevaluated, converts to any field type
};

template <class S, std::size_t... I>
constexpr bool accepts_initialisers(std::index_sequence<I...>) {
  return requires {
    S{(static_cast<void>(I), AnyField{})...};
  };
}

template <class S, std::size_t N = 0>
constexpr std::size_t field_count() {
  if constexpr (accepts_initialisers<S>(std::make_index_sequence<N + 1>{}))
    return field_count<S, N + 1>();
  else
    return N;
}

template <std::size_t N>
constexpr bool distinct(const std::array<std::string_view, N>& names) {
  for (std::size_t a = 0; a < N; ++a)
    for (std::size_t b = a + 1; b < N; ++b)
      if (names[a] == names[b]) return false;
  return true;
}

template <class S>
constexpr bool lists_every_field() {
  static_assert(std::is_aggregate_v<S>, "the field-list check needs an aggregate");
  return field_count<S>() == FieldList<S>::names.size() && distinct(FieldList<S>::names);
}

}  // namespace detail

static_assert(detail::lists_every_field<DiscArrays>(),
              "DiscArrays' fields and FEMXDEM_DISC_FIELDS differ: list every field once");
static_assert(detail::lists_every_field<BondArrays>(),
              "BondArrays' fields and FEMXDEM_BOND_FIELDS differ: list every field once");
static_assert(detail::lists_every_field<ContactArrays>(),
              "ContactArrays' fields and FEMXDEM_CONTACT_*_FIELDS differ: list every field once");
static_assert(detail::lists_every_field<NeighborReference>(),
              "NeighborReference's fields and FEMXDEM_NEIGHBOR_REF_FIELDS differ: list every "
              "field once");
static_assert(detail::lists_every_field<VeState>(),
              "VeState's fields and FEMXDEM_VE_STATE_FIELDS differ: list every field once");

#define FEMXDEM_CHECK_ARRAY_(S, type, name)                           \
  static_assert(std::is_same_v<decltype(S::name), std::vector<type>>, \
                #S "::" #name " is not the std::vector<" #type "> its list says");
#define FEMXDEM_CHECK_DISC_(type, name, fill) FEMXDEM_CHECK_ARRAY_(DiscArrays, type, name)
#define FEMXDEM_CHECK_BOND_(type, name, fill) FEMXDEM_CHECK_ARRAY_(BondArrays, type, name)
#define FEMXDEM_CHECK_CONTACT_(type, name, fill) FEMXDEM_CHECK_ARRAY_(ContactArrays, type, name)
#define FEMXDEM_CHECK_FIELD_(S, type, name)              \
  static_assert(std::is_same_v<decltype(S::name), type>, \
                #S "::" #name " is not the " #type " its list says");
#define FEMXDEM_CHECK_REF_(type, name) FEMXDEM_CHECK_FIELD_(NeighborReference, type, name)
#define FEMXDEM_CHECK_STATE_(type, name) FEMXDEM_CHECK_FIELD_(VeState, type, name)
FEMXDEM_DISC_FIELDS(FEMXDEM_CHECK_DISC_)
FEMXDEM_BOND_FIELDS(FEMXDEM_CHECK_BOND_)
FEMXDEM_CONTACT_FIELDS(FEMXDEM_CHECK_CONTACT_)
FEMXDEM_NEIGHBOR_REF_FIELDS(FEMXDEM_CHECK_REF_)
FEMXDEM_VE_STATE_FIELDS(FEMXDEM_CHECK_STATE_)
#undef FEMXDEM_CHECK_STATE_
#undef FEMXDEM_CHECK_REF_
#undef FEMXDEM_CHECK_FIELD_
#undef FEMXDEM_CHECK_CONTACT_
#undef FEMXDEM_CHECK_BOND_
#undef FEMXDEM_CHECK_DISC_
#undef FEMXDEM_CHECK_ARRAY_

}  // namespace femxdem::dem
