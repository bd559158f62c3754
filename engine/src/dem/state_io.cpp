// A VE state in the checkpoint byte format (io/checkpoint_format.hpp),
// written and read field by field in the order of the field lists
// (dem/state.hpp), so a field added there is saved, loaded and
// length-checked with no change here. Adding one changes the layout: raise
// kCheckpointVersion (io/checkpoint_format.hpp) with it.
#include "femxdem/dem/state_io.hpp"

#include <type_traits>

#include "femxdem/dem/state.hpp"
#include "femxdem/io/checkpoint_format.hpp"

namespace femxdem::dem {

namespace {

// False, but only once T is known: the static_asserts below fire for a
// field type with no encoding, not for every use of the templates.
template <class T>
struct NoEncoding : std::false_type {};

// Arrays as a u64 count and their elements, matrices as their doubles,
// scalars as themselves: the layout docs/checkpoint.md describes.
template <class T>
void write_leaf(CheckpointWriter& w, const T& v) {
  if constexpr (is_array_field_v<T>)
    w.pod_vector(v);
  else if constexpr (std::is_same_v<T, Mat2>)
    w.matrix(v);
  else if constexpr (std::is_same_v<T, double>)
    w.f64(v);
  else if constexpr (std::is_same_v<T, std::int64_t>)
    w.i64(v);
  else
    static_assert(NoEncoding<T>::value, "a VeState field of a type with no checkpoint encoding");
}

template <class T>
void read_leaf(CheckpointReader& r, T& v) {
  if constexpr (is_array_field_v<T>)
    r.pod_vector(v);
  else if constexpr (std::is_same_v<T, Mat2>)
    r.matrix(v);
  else if constexpr (std::is_same_v<T, double>)
    v = r.f64();
  else if constexpr (std::is_same_v<T, std::int64_t>)
    v = r.i64();
  else
    static_assert(NoEncoding<T>::value, "a VeState field of a type with no checkpoint encoding");
}

// True when every array of the group has the same length (its N, B or C).
template <class S>
bool same_lengths(const S& s) {
  bool first = true, same = true;
  std::size_t n = 0;
  for_each_field(s, [&](const char*, const auto& v) {
    if constexpr (is_array_field_v<std::remove_cvref_t<decltype(v)>>) {
      if (first) n = v.size();
      same = same && v.size() == n;
      first = false;
    }
  });
  return same;
}

}  // namespace

void save_ve_state(CheckpointWriter& w, const VeState& s) {
  w.section("VEST");
  for_each_leaf([&](FieldName, const auto& v) { write_leaf(w, v); }, s);
}

void load_ve_state(CheckpointReader& r, VeState& s) {
  r.section("VEST");
  for_each_leaf([&](FieldName, auto& v) { read_leaf(r, v); }, s);
  // The arrays of one kind must agree in length.
  if (!same_lengths(s.discs)) r.fail("corrupt VE state (disc arrays of different lengths)");
  if (!same_lengths(s.bonds)) r.fail("corrupt VE state (bond arrays of different lengths)");
  if (!same_lengths(s.contacts)) r.fail("corrupt VE state (contact arrays of different lengths)");
  if (!same_lengths(s.neighbor_ref))
    r.fail("corrupt VE state (neighbour reference arrays of different lengths)");
}

}  // namespace femxdem::dem
