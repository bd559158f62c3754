#pragma once
// One value of a field table (fem/biaxial.hpp's FEMXDEM_MACRO_RECORD_FIELDS)
// in checkpoint format, by its C++ type: how the checkpoint and the step
// journal write a MacroRecord field without naming its type, so that the
// table alone says what goes on disk.
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

#include "femxdem/io/checkpoint_format.hpp"

namespace femxdem {

inline void put_value(CheckpointWriter& w, int v) {
  w.i32(v);
}
inline void put_value(CheckpointWriter& w, std::int64_t v) {
  w.i64(v);
}
inline void put_value(CheckpointWriter& w, double v) {
  w.f64(v);
}
inline void put_value(CheckpointWriter& w, bool v) {
  w.boolean(v);
}
inline void put_value(CheckpointWriter& w, const std::string& v) {
  w.str(v);
}
inline void get_value(CheckpointReader& r, int& v) {
  v = r.i32();
}
inline void get_value(CheckpointReader& r, std::int64_t& v) {
  v = r.i64();
}
inline void get_value(CheckpointReader& r, double& v) {
  v = r.f64();
}
inline void get_value(CheckpointReader& r, bool& v) {
  v = r.boolean();
}
inline void get_value(CheckpointReader& r, std::string& v) {
  v = r.str();
}

// The bytes a value of a fixed-size type takes on disk.
template <class T>
constexpr std::size_t value_bytes() {
  if constexpr (std::is_same_v<T, bool>)
    return 1;
  else
    return sizeof(T);
}

}  // namespace femxdem
