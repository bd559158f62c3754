// The VeState field lists (dem/state.hpp) in use: every listed field goes
// through the checkpoint and back, is compared by state_differences, is
// length-checked on load, resized with its group, and — for the contact
// history — carried over by a neighbour-list rebuild. Each test walks the
// lists, so it covers a field the day it is added; each would fail if a
// consumer went back to a hand-written list and missed one.
#include <catch2/catch.hpp>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "dem_test_helpers.hpp"
#include "femxdem/dem/state_io.hpp"
#include "femxdem/error.hpp"
#include "femxdem/io/checkpoint_format.hpp"

using namespace dem_test;
using femxdem::CheckpointReader;
using femxdem::CheckpointWriter;

namespace {

// Group lengths all different (N = 5 discs, B = 3 bonds, C = 4 pairs), so
// an array in the wrong group would not pass the length checks.
std::size_t group_length(std::string_view group) {
  if (group == "bonds") return 3;
  if (group == "contacts") return 4;
  return 5;  // discs, neighbor_ref
}

// Every leaf of a state set to values of its own, none of them a default.
dem::VeState filled_state() {
  dem::VeState s;
  int k = 1;
  dem::for_each_leaf(
      [&](dem::FieldName name, auto& v) {
        using T = std::remove_cvref_t<decltype(v)>;
        if constexpr (dem::is_array_field_v<T>) {
          v.resize(group_length(name.group));
          for (auto& e : v) e = static_cast<typename T::value_type>(k++);
        } else if constexpr (std::is_same_v<T, Mat2>) {
          for (int i = 0; i < 4; ++i) v.data()[i] = 0.25 * k++;
        } else {
          v = static_cast<T>(k++);
        }
      },
      s);
  return s;
}

std::string saved(const dem::VeState& s) {
  CheckpointWriter w;
  dem::save_ve_state(w, s);
  return w.bytes();
}

dem::VeState loaded(const std::string& bytes) {
  CheckpointReader r(bytes.data(), bytes.size(), "test");
  dem::VeState s;
  dem::load_ve_state(r, s);
  CHECK(r.at_end());
  return s;
}

// The names of every leaf, in list order.
std::vector<std::string> leaf_names() {
  std::vector<std::string> names;
  dem::VeState s;
  dem::for_each_leaf([&](dem::FieldName name, const auto&) { names.push_back(name.str()); }, s);
  return names;
}

// Calls f(leaf) on the leaf called `which` of s.
template <class F>
void on_leaf(dem::VeState& s, const std::string& which, F&& f) {
  dem::for_each_leaf(
      [&](dem::FieldName name, auto& v) {
        if (name.str() == which) f(v);
      },
      s);
}

// Flips the lowest bit of the first byte of a leaf's value.
template <class T>
void flip_a_bit(T& v) {
  unsigned char* p;
  if constexpr (dem::is_array_field_v<T>)
    p = reinterpret_cast<unsigned char*>(v.data());
  else if constexpr (std::is_same_v<T, Mat2>)
    p = reinterpret_cast<unsigned char*>(v.data());
  else
    p = reinterpret_cast<unsigned char*>(&v);
  p[0] ^= 1;
}

}  // namespace

TEST_CASE("every listed VeState field round-trips through save/load and is compared",
          "[dem][state]") {
  const dem::VeState s = filled_state();
  const std::string bytes = saved(s);
  CHECK(state_differences(s, loaded(bytes)) == "");
  CHECK(saved(loaded(bytes)) == bytes);

  const std::vector<std::string> names = leaf_names();
  REQUIRE(names.size() > 30);
  for (const std::string& name : names) {
    CAPTURE(name);
    dem::VeState changed = s;
    on_leaf(changed, name, [](auto& v) { flip_a_bit(v); });
    // state_differences sees exactly that field ...
    CHECK(state_differences(s, changed) == name + " ");
    // ... the checkpoint holds it ...
    const std::string changed_bytes = saved(changed);
    CHECK(changed_bytes != bytes);
    CHECK(changed_bytes.size() == bytes.size());
    // ... and loading gives it back.
    CHECK(state_differences(changed, loaded(changed_bytes)) == "");
  }
}

TEST_CASE("load_ve_state refuses a group whose arrays differ in length", "[dem][state]") {
  const dem::VeState s = filled_state();
  for (const std::string& name : leaf_names()) {
    bool is_array = false;
    dem::VeState cut = s;
    on_leaf(cut, name, [&](auto& v) {
      if constexpr (dem::is_array_field_v<std::remove_cvref_t<decltype(v)>>) {
        v.pop_back();
        is_array = true;
      }
    });
    if (!is_array) continue;
    CAPTURE(name);
    const std::string bytes = saved(cut);
    CheckpointReader r(bytes.data(), bytes.size(), "test");
    dem::VeState back;
    CHECK_THROWS_WITH(dem::load_ve_state(r, back), Catch::Contains("of different lengths"));
  }
}

TEST_CASE("resize and push give every field of a group the new length", "[dem][state]") {
  dem::VeState s = filled_state();
  s.discs.resize(8);
  s.contacts.resize(9);
  s.bonds.push(0, 1, 0.5, false);
  dem::for_each_leaf(
      [&](dem::FieldName name, const auto& v) {
        if constexpr (dem::is_array_field_v<std::remove_cvref_t<decltype(v)>>) {
          CAPTURE(name.str());
          if (name.group == "discs") CHECK(v.size() == 8);
          if (name.group == "contacts") CHECK(v.size() == 9);
          if (name.group == "bonds") CHECK(v.size() == 4);
        }
      },
      s);
  // New elements get their list values.
  CHECK(s.discs.cluster.back() == -1);
  CHECK(s.discs.r.back() == 0);
  CHECK(s.bonds.broken.back() == 0);
  CHECK(s.bonds.broken_step.back() == -1);
  CHECK(s.contacts.bond.back() == 0);
}

TEST_CASE("a neighbour-list rebuild carries every contact history field over", "[dem][state]") {
  const double r = 0.5e-3;
  dem::VeState st = hex_lattice(6, 6, 2 * r * (1 - 2e-4), r);
  dem::DemSettings settings;
  settings.bonds = false;
  const dem::VeModel model = dem::make_ve_model(settings, st.discs);
  rebuild(model, st);
  REQUIRE(st.contacts.size() > 4);
  // A value of its own in each history field of each pair.
  for (std::size_t k = 0; k < st.contacts.size(); ++k) {
    int v = 1;
#define SET_HISTORY_(type, name, fill) st.contacts.name[k] = static_cast<type>(v++);
    FEMXDEM_CONTACT_HISTORY_FIELDS(SET_HISTORY_)
#undef SET_HISTORY_
  }
  // Every other pair dropped from the list (every field of it): the rebuild
  // finds those again as new pairs.
  dem::for_each_field(st.contacts, [](const char*, auto& v) {
    std::size_t kept = 0;
    for (std::size_t k = 0; k < v.size(); k += 2) v[kept++] = v[k];
    v.resize(kept);
  });
  const dem::ContactArrays before = st.contacts;

  rebuild(model, st);
  REQUIRE(st.contacts.size() > before.size());
  std::size_t carried = 0;
  for (std::size_t k = 0; k < st.contacts.size(); ++k) {
    CAPTURE(k);
    std::size_t q = 0;
    while (q < before.size() &&
           (before.i[q] != st.contacts.i[k] || before.j[q] != st.contacts.j[k]))
      ++q;
    if (q < before.size()) {
      // Listed before: the whole history carries over.
      ++carried;
#define CHECK_CARRIED_(type, name, fill) CHECK(st.contacts.name[k] == before.name[q]);
      FEMXDEM_CONTACT_HISTORY_FIELDS(CHECK_CARRIED_)
#undef CHECK_CARRIED_
    } else {
      // New: the list's values, and the current branch vector.
#define CHECK_STARTED_(type, name, fill)                                  \
  if (std::string_view(#name) != "bx" && std::string_view(#name) != "by") \
    CHECK(st.contacts.name[k] == type{fill});
      FEMXDEM_CONTACT_HISTORY_FIELDS(CHECK_STARTED_)
#undef CHECK_STARTED_
      const Vec2 b = branch(st, k);
      CHECK(st.contacts.bx[k] == Approx(b.x()).margin(1e-15));
      CHECK(st.contacts.by[k] == Approx(b.y()).margin(1e-15));
    }
  }
  CHECK(carried == before.size());
}
