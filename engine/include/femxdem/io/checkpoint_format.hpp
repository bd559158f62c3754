#pragma once
// The binary format of checkpoint files (docs/checkpoint.md): header
// layout, checksum, and the little-endian writer and reader every module
// serialises its state with. Knows nothing of what the state is.
//
// A checkpoint holds everything that changes during a biaxial run: the
// BiaxialRun (FemState with coordinates and displacements, TangentState with
// every point's AEO and the peak flags, the history rows, the counters, and
// the record of what the output files hold) and the material's committed
// state (Material::save). What is derived from the scene (mesh, DOF map,
// initial geometry, the prepared VE's model) is rebuilt from the scene on
// resume; the scene fingerprint makes sure it is the same scene.
//
// File layout (all integers and doubles little-endian; doubles are the 8
// bytes of the IEEE-754 value, copied with memcpy, so restart is bit-exact;
// the program refuses to build on a big-endian machine):
//
//   offset  size  field
//   0       8     magic "FXDMCKPT"
//   8       4     u32 format version (kCheckpointVersion)
//   12      8     u64 scene fingerprint (FNV-1a 64 of the resolved scene JSON text)
//   20      8     u64 payload size P
//   28      P     payload (sections, see run/checkpoint.cpp)
//   28 + P  8     u64 FNV-1a 64 checksum of bytes [0, 28 + P)
//
// Written atomically (temporary file in the same folder, then rename), so a
// kill leaves either the previous checkpoint or the new one. A file that is
// not a checkpoint, of another format version, truncated, with a bad
// checksum, or of another scene is refused with an InputError naming the
// file and the reason.
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "femxdem/linalg.hpp"

static_assert(std::endian::native == std::endian::little,
              "checkpoint files are little-endian; this machine is not");

namespace femxdem {

inline constexpr char kCheckpointMagic[8] = {'F', 'X', 'D', 'M', 'C', 'K', 'P', 'T'};
inline constexpr std::uint32_t kCheckpointVersion =
    3;  // 2: macro.csv work counters; 3: the path check and the AEO freeze rule

// FNV-1a, 64 bit, over n bytes, continuing from `h` (the offset basis by default).
std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h = 0xcbf29ce484222325ull);

// Appends little-endian binary values to a byte string.
class CheckpointWriter {
 public:
  void u8(std::uint8_t v) { raw(&v, 1); }
  void u32(std::uint32_t v) { raw(&v, 4); }
  void u64(std::uint64_t v) { raw(&v, 8); }
  void i32(std::int32_t v) { raw(&v, 4); }
  void i64(std::int64_t v) { raw(&v, 8); }
  void f64(double v) { raw(&v, 8); }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void str(const std::string& s);
  // A 4-character section tag: the reader checks it, so a reader and a
  // writer that disagree fail loudly instead of reading garbage.
  void section(const char (&tag)[5]) { raw(tag, 4); }
  template <class T>
  void pod_vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    u64(v.size());
    if (!v.empty()) raw(v.data(), v.size() * sizeof(T));
  }
  // A fixed-size Eigen matrix (Mat2, Vec2, Tangent4, ShapeGrads), column-major doubles.
  template <class M>
  void matrix(const M& m) {
    static_assert(M::SizeAtCompileTime > 0);
    raw(m.data(), sizeof(double) * M::SizeAtCompileTime);
  }
  template <class M>
  void matrices(const std::vector<M>& v) {
    u64(v.size());
    for (const M& m : v) matrix(m);
  }
  void vector(const Eigen::VectorXd& v);
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Reads what CheckpointWriter wrote. Every read checks the remaining size;
// running past the end or a wrong section tag throws InputError naming
// `where` (the file).
class CheckpointReader {
 public:
  CheckpointReader(const char* data, std::size_t size, std::string where)
      : p_(data), end_(data + size), where_(std::move(where)) {}
  std::uint8_t u8() {
    std::uint8_t v;
    raw(&v, 1);
    return v;
  }
  std::uint32_t u32() {
    std::uint32_t v;
    raw(&v, 4);
    return v;
  }
  std::uint64_t u64() {
    std::uint64_t v;
    raw(&v, 8);
    return v;
  }
  std::int32_t i32() {
    std::int32_t v;
    raw(&v, 4);
    return v;
  }
  std::int64_t i64() {
    std::int64_t v;
    raw(&v, 8);
    return v;
  }
  double f64() {
    double v;
    raw(&v, 8);
    return v;
  }
  bool boolean();
  std::string str();
  void section(const char (&tag)[5]);
  // An optional section: if the next tag is `tag`, reads it and returns
  // true; otherwise reads nothing (a writer that adds a section only when
  // it has something for it keeps the files without it unchanged).
  bool optional_section(const char (&tag)[5]);
  template <class T>
  void pod_vector(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::uint64_t n = count(sizeof(T));
    v.resize(n);
    if (n) raw(v.data(), n * sizeof(T));
  }
  template <class M>
  void matrix(M& m) {
    raw(m.data(), sizeof(double) * M::SizeAtCompileTime);
  }
  template <class M>
  void matrices(std::vector<M>& v) {
    const std::uint64_t n = count(sizeof(double) * M::SizeAtCompileTime);
    v.resize(n);
    for (M& m : v) matrix(m);
  }
  void vector(Eigen::VectorXd& v);
  void raw(void* out, std::size_t n);
  bool at_end() const { return p_ == end_; }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }
  // Throws InputError("<where>: <what>").
  [[noreturn]] void fail(const std::string& what) const;
  const std::string& where() const { return where_; }
  // Reads an element count and checks that count × element_size bytes
  // remain, before anything is allocated for them: a forged count is a
  // refusal naming the file, not gigabytes allocated. For records of
  // varying size, element_size is the fewest bytes one can take.
  std::uint64_t count(std::size_t element_size);

 private:
  const char* p_;
  const char* end_;
  std::string where_;
};

}  // namespace femxdem
