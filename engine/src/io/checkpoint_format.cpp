#include "femxdem/io/checkpoint_format.hpp"

#include <string>

#include "femxdem/error.hpp"

namespace femxdem {

std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < n; ++k) {
    h ^= p[k];
    h *= 0x100000001b3ull;
  }
  return h;
}

// ---------------------------------------------------------------- writer/reader

void CheckpointWriter::str(const std::string& s) {
  u64(s.size());
  raw(s.data(), s.size());
}

void CheckpointWriter::vector(const Eigen::VectorXd& v) {
  u64(static_cast<std::uint64_t>(v.size()));
  if (v.size()) raw(v.data(), sizeof(double) * static_cast<std::size_t>(v.size()));
}

void CheckpointReader::fail(const std::string& what) const {
  throw InputError(where_ + ": " + what);
}

void CheckpointReader::raw(void* out, std::size_t n) {
  if (remaining() < n)
    fail("truncated payload (wanted " + std::to_string(n) + " more bytes, " +
         std::to_string(remaining()) + " left)");
  std::memcpy(out, p_, n);
  p_ += n;
}

bool CheckpointReader::boolean() {
  const std::uint8_t v = u8();
  if (v > 1) fail("corrupt payload (boolean byte " + std::to_string(v) + ")");
  return v == 1;
}

std::uint64_t CheckpointReader::count(std::size_t element_size) {
  const std::uint64_t n = u64();
  if (element_size > 0 && n > remaining() / element_size)
    fail("corrupt payload (an array of " + std::to_string(n) + " elements does not fit in the " +
         std::to_string(remaining()) + " bytes left)");
  return n;
}

std::string CheckpointReader::str() {
  const std::uint64_t n = count(1);
  std::string s(n, '\0');
  if (n) raw(s.data(), n);
  return s;
}

void CheckpointReader::section(const char (&tag)[5]) {
  char got[4];
  raw(got, 4);
  if (std::memcmp(got, tag, 4) != 0)
    fail(std::string("corrupt payload (expected section '") + tag + "', found '" +
         std::string(got, 4) + "')");
}

bool CheckpointReader::optional_section(const char (&tag)[5]) {
  if (remaining() < 4 || std::memcmp(p_, tag, 4) != 0) return false;
  p_ += 4;
  return true;
}

void CheckpointReader::vector(Eigen::VectorXd& v) {
  const std::uint64_t n = count(sizeof(double));
  v.resize(static_cast<Eigen::Index>(n));
  if (n) raw(v.data(), sizeof(double) * n);
}

}  // namespace femxdem
