// Mutations of a finished run folder's files (docs/reliability.md, "Journal
// damage"): its record journals (steps.bin, ve_paths.bin) damaged, or forged
// with their checksums recomputed so that the checks of what a record holds
// are what refuses them; and its CSV outputs with a cell made non-finite.
#include <cstring>
#include <limits>
#include <sstream>

#include "fuzz.hpp"

namespace femxdem::fuzz {

namespace {

std::uint64_t fnv1a64(const char* p, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t k = 0; k < n; ++k) {
    h ^= static_cast<unsigned char>(p[k]);
    h *= 0x100000001b3ull;
  }
  return h;
}

template <class T>
T get(const std::string& b, std::size_t at) {
  T v{};
  if (at + sizeof v <= b.size()) std::memcpy(&v, &b[at], sizeof v);
  return v;
}
template <class T>
void put(std::string& b, std::size_t at, T v) {
  if (at + sizeof v <= b.size()) std::memcpy(&b[at], &v, sizeof v);
}

// Where each record's payload is (io/record_journal.cpp): after the header
// (magic, u32 version, kind as u64 length + bytes, u64 fingerprint, u64
// checksum), records "RECD", u64 n, n bytes, u64 FNV-1a of the payload.
struct Record {
  std::size_t at = 0, size = 0;  // payload offset and size
};
std::vector<Record> records_of(const std::string& b) {
  std::vector<Record> out;
  std::size_t p = 12 + 8 + static_cast<std::size_t>(get<std::uint64_t>(b, 12)) + 16;
  while (p + 12 <= b.size() && std::memcmp(&b[p], "RECD", 4) == 0) {
    const auto n = static_cast<std::size_t>(get<std::uint64_t>(b, p + 4));
    if (n > b.size() || p + 12 + n + 8 > b.size()) break;
    out.push_back({p + 12, n});
    p += 12 + n + 8;
  }
  return out;
}

}  // namespace

std::string mutate_journal(const std::string& bytes, Rng& rng, std::string& what, bool& damage) {
  std::string b = bytes;
  const std::vector<Record> recs = records_of(b);
  damage = false;
  if (recs.empty()) {
    what = "no record to mutate";
    return b;
  }
  const std::size_t k = pick(rng, recs.size());
  const Record r = recs[k];
  auto reseal = [&]() { put(b, r.at + r.size, fnv1a64(&b[r.at], r.size)); };
  const std::string in = "record " + std::to_string(k) + " (" + std::to_string(r.size) + " bytes)";
  if (r.size < 16) {
    what = in + ": too short to mutate";
    return b;
  }
  switch (pick(rng, 6)) {
    case 0: {  // damage: the checksum no longer matches, in a finished run's folder
      const int n = 1 + static_cast<int>(pick(rng, 3));
      for (int j = 0; j < n; ++j)
        b[r.at + pick(rng, r.size)] ^= static_cast<char>(1u << pick(rng, 8));
      what = in + ": " + std::to_string(n) + " bits flipped, checksum kept (damage)";
      damage = true;
      return b;
    }
    case 1: {  // cut inside a record: a torn tail where none can be
      const std::size_t at = r.at + pick(rng, r.size);
      what = in + ": the file cut at byte " + std::to_string(at) + " (inside the record)";
      damage = true;
      return b.substr(0, at);
    }
    case 2: {
      const int n = 1 + static_cast<int>(pick(rng, 3));
      for (int j = 0; j < n; ++j)
        b[r.at + pick(rng, r.size)] ^= static_cast<char>(1u << pick(rng, 8));
      reseal();
      what = in + ": " + std::to_string(n) + " bits flipped, checksum recomputed";
      return b;
    }
    case 3: {  // a count: any 8 bytes read as one
      const std::uint64_t counts[] = {0, 1, 1ull << 32, 1ull << 40, 1ull << 61, ~0ull, rng()};
      const std::size_t at = r.at + pick(rng, r.size - 8);
      const std::uint64_t v = counts[pick(rng, std::size(counts))];
      put(b, at, v);
      reseal();
      what = in + ": u64 at +" + std::to_string(at - r.at) + " = " + std::to_string(v) +
             ", checksum recomputed";
      return b;
    }
    case 4: {  // an index
      const std::int32_t ints[] = {-1, 0, 1 << 20, std::numeric_limits<std::int32_t>::max(),
                                   std::numeric_limits<std::int32_t>::min()};
      const std::size_t at = r.at + pick(rng, r.size - 4);
      const std::int32_t v = ints[pick(rng, std::size(ints))];
      put(b, at, v);
      reseal();
      what = in + ": i32 at +" + std::to_string(at - r.at) + " = " + std::to_string(v) +
             ", checksum recomputed";
      return b;
    }
    default: {  // a value
      const double vals[] = {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(), -1e300, 1e300, 5e-324};
      const std::size_t at = r.at + pick(rng, r.size - 8);
      const double v = vals[pick(rng, std::size(vals))];
      put(b, at, v);
      reseal();
      what = in + ": double at +" + std::to_string(at - r.at) + " = " + std::to_string(v) +
             ", checksum recomputed";
      return b;
    }
  }
}

std::string mutate_csv(const std::string& text, Rng& rng, std::string& what, bool& non_finite) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  non_finite = false;
  if (lines.size() < 2) {
    what = "no row to mutate";
    return text;
  }
  const std::size_t row = 1 + pick(rng, lines.size() - 1);
  std::vector<std::string> cells;
  std::stringstream ss(lines[row]);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  if (cells.empty()) {
    what = "an empty row";
    return text;
  }
  const std::size_t col = pick(rng, cells.size());
  // Non-finite numbers, which a run never writes, and text, which a
  // numeric column reads as missing.
  static const char* values[] = {"nan", "NaN", "inf", "-inf", "1e999", "-nan", "x", ""};
  const std::size_t v = pick(rng, std::size(values));
  non_finite = v < 6;
  what = "line " + std::to_string(row + 1) + ", column " + std::to_string(col + 1) + " '" +
         cells[col] + "' -> '" + values[v] + "'";
  cells[col] = values[v];
  std::string joined;
  for (std::size_t c = 0; c < cells.size(); ++c) joined += (c ? "," : "") + cells[c];
  lines[row] = joined;
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

}  // namespace femxdem::fuzz
