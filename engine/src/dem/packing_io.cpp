#include "femxdem/dem/packing_io.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "femxdem/error.hpp"
#include "femxdem/io/atomic_file.hpp"

namespace femxdem::dem {

namespace {

void write_packing(const VeState& st, std::ostream& out) {
  out << "# femxdem packing v1\n";
  out << "cell " << st.h(0, 0) << ' ' << st.h(0, 1) << ' ' << st.h(1, 0) << ' ' << st.h(1, 1)
      << '\n';
  out << "discs " << st.discs.size() << '\n';
  for (std::size_t i = 0; i < st.discs.size(); ++i) {
    const Vec2 x = st.h * Vec2(st.discs.sx[i], st.discs.sy[i]);
    out << x.x() << ' ' << x.y() << ' ' << st.discs.r[i] << ' ' << st.discs.cluster[i] << '\n';
  }
  out << "bonds " << st.bonds.size() << '\n';
  for (std::size_t k = 0; k < st.bonds.size(); ++k) {
    out << st.bonds.i[k] << ' ' << st.bonds.j[k] << ' ' << st.bonds.pstar[k] << ' '
        << (st.bonds.strong[k] ? "strong" : "weak") << ' '
        << (st.bonds.broken[k] ? "broken" : "intact") << '\n';
  }
}

}  // namespace

void save_packing(const VeState& st, const std::string& path) {
  AtomicFile file(path);
  write_packing(st, file.stream());
  file.commit();
}

void save_snapshot(const VeState& st, const std::string& path) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  write_packing(st, out);
  const ContactArrays& c = st.contacts;
  std::size_t active = 0;
  for (auto a : c.active) active += a;
  out << "contacts " << active << '\n';
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.active[k]) continue;
    out << c.i[k] << ' ' << c.j[k] << ' ' << c.shx[k] << ' ' << c.shy[k] << ' ' << c.fn[k] << ' '
        << c.ft[k] << ' ' << c.m[k] << ' ' << c.bond[k] << '\n';
  }
  file.commit();
}

namespace {

class LineReader {
 public:
  LineReader(std::istream& in, std::string path) : in_(in), path_(std::move(path)) {}
  // Next non-empty, non-comment line, split into a stream.
  std::istringstream next(const char* expecting) {
    std::string line;
    while (std::getline(in_, line)) {
      ++number_;
      const auto first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == '#') continue;
      return std::istringstream(line);
    }
    fail(std::string("unexpected end of file, expecting ") + expecting);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(number_) + ": " + what);
  }

 private:
  std::istream& in_;
  std::string path_;
  int number_ = 0;
};

// A token of the file as a message shows it: bytes that are not printable
// ASCII as \xNN, at most 40 of them, so that a binary file given as a
// packing does not write its bytes to the terminal.
std::string shown(const std::string& t) {
  std::string out;
  for (std::size_t k = 0; k < t.size() && k < 40; ++k) {
    const auto c = static_cast<unsigned char>(t[k]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  if (t.size() > 40) out += "...";
  return out;
}

// Fields beyond the expected ones (or the fraction of a count read as an
// integer) are errors, not silently dropped.
void expect_end(LineReader& rd, std::istringstream& line) {
  std::string extra;
  if (line >> extra) rd.fail("unexpected '" + shown(extra) + "' after the expected fields");
}

// One field of a line, named for messages. Numbers are read as text first,
// so that "nan", "inf" or 1e999 are reported as what they are, not as a
// line that "needs" its fields.
std::string field(LineReader& rd, std::istringstream& line, const char* name, const char* shape) {
  std::string t;
  if (!(line >> t)) rd.fail(std::string("missing ") + name + ": the line needs " + shape);
  return t;
}

double real_field(LineReader& rd, std::istringstream& line, const char* name, const char* shape) {
  const std::string t = field(rd, line, name, shape);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0')
    rd.fail(std::string(name) + " '" + shown(t) + "' is not a number (the line needs " + shape +
            ")");
  if (!std::isfinite(v))  // "inf", "nan", or 1e999 (strtod gives inf)
    rd.fail(std::string(name) + " '" + shown(t) + "' is not a finite number");
  return v;
}

long integer_field(LineReader& rd, std::istringstream& line, const char* name, const char* shape) {
  const std::string t = field(rd, line, name, shape);
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(t.c_str(), &end, 10);
  if (end == t.c_str() || *end != '\0')
    rd.fail(std::string(name) + " '" + shown(t) + "' is not an integer (the line needs " + shape +
            ")");
  if (errno == ERANGE || v < INT32_MIN || v > INT32_MAX)
    rd.fail(std::string(name) + " '" + shown(t) + "' is out of range");
  return v;
}

void expect_keyword(LineReader& rd, std::istringstream& line, const char* keyword) {
  std::string word;
  line >> word;
  if (word != keyword)
    rd.fail(std::string("expected '") + keyword + "', found '" + shown(word) + "'");
}

}  // namespace

namespace {

VeState read_packing(LineReader& rd) {
  VeState st;
  {
    auto line = rd.next("'cell h00 h01 h10 h11'");
    expect_keyword(rd, line, "cell");
    const char* shape = "four numbers, 'cell h00 h01 h10 h11'";
    const double a = real_field(rd, line, "h00", shape), b = real_field(rd, line, "h01", shape),
                 c = real_field(rd, line, "h10", shape), d = real_field(rd, line, "h11", shape);
    expect_end(rd, line);
    st.h << a, b, c, d;
    if (!st.h.allFinite() || st.h.determinant() <= 0) {
      rd.fail("cell matrix must be finite with a positive determinant");
    }
  }
  long n = 0;
  {
    auto line = rd.next("'discs N'");
    expect_keyword(rd, line, "discs");
    n = integer_field(rd, line, "disc count N", "'discs N'");
    if (n < 2 || n > 100000)
      rd.fail("discs N: N = " + std::to_string(n) + " is out of range [2, 100000]");
    expect_end(rd, line);
  }
  st.discs.resize(static_cast<std::size_t>(n));
  const Mat2 g = st.h.inverse();
  // A radius is checked against the cell, so that a wrong one is named here
  // and not later as a time scale of sigma3 and dem.density: a disc wider
  // than the cell overlaps its own periodic image, and one a million times
  // smaller than the cell has a mass whose square underflows (r = 1e-200).
  const double width = st.h.determinant() / std::max(st.h.col(0).norm(), st.h.col(1).norm());
  const double r_lo = 1e-6 * width, r_hi = 0.5 * width;
  for (long i = 0; i < n; ++i) {
    auto line = rd.next("a disc line 'x y r cluster'");
    const char* shape = "a disc line 'x y r cluster'";
    const double x = real_field(rd, line, "disc position x", shape);
    const double y = real_field(rd, line, "disc position y", shape);
    const double r = real_field(rd, line, "disc radius r", shape);
    const long cluster = integer_field(rd, line, "cluster id", shape);
    expect_end(rd, line);
    if (!(r > 0)) rd.fail("disc radius must be in (0, inf)");
    if (r < r_lo || r > r_hi) {
      std::ostringstream msg;
      msg << "disc radius r = " << r << " m is out of range [" << r_lo << ", " << r_hi
          << "] m: from a millionth of the cell's smaller width (" << width
          << " m) to half of it (a disc must fit in its periodic cell)";
      rd.fail(msg.str());
    }
    if (cluster < -1 || cluster >= n)
      rd.fail("cluster id must be -1 (single disc) or in [0, N = " + std::to_string(n) + ")");
    const Vec2 s = g * Vec2(x, y);
    const auto k = static_cast<std::size_t>(i);
    st.discs.sx[k] = s.x();
    st.discs.sy[k] = s.y();
    st.discs.r[k] = r;
    st.discs.cluster[k] = cluster;
  }
  long nb = 0;
  {
    auto line = rd.next("'bonds B'");
    expect_keyword(rd, line, "bonds");
    nb = integer_field(rd, line, "bond count B", "'bonds B'");
    // A disc has a handful of neighbours: more bonds than 10 per disc cannot be.
    if (nb < 0 || nb > 10 * n)
      rd.fail("bonds B: B must be in [0, 10 N = " + std::to_string(10 * n) + "]");
    expect_end(rd, line);
  }
  std::int64_t last_key = -1;
  for (long k = 0; k < nb; ++k) {
    auto line = rd.next("a bond line 'i j pstar weak|strong intact|broken'");
    const char* shape = "a bond line 'i j pstar weak|strong intact|broken'";
    const long i = integer_field(rd, line, "bond disc i", shape);
    const long j = integer_field(rd, line, "bond disc j", shape);
    const double p = real_field(rd, line, "bond pstar", shape);
    const std::string kind = field(rd, line, "bond class", shape);
    const std::string status = field(rd, line, "bond state", shape);
    expect_end(rd, line);
    if (i < 0 || j < 0 || i >= n || j >= n || i >= j) rd.fail("bond needs 0 <= i < j < N");
    if (!(p >= 0) || !std::isfinite(p)) rd.fail("bond pstar must be in [0, inf)");
    if (kind != "weak" && kind != "strong") rd.fail("bond class must be 'weak' or 'strong'");
    if (status != "intact" && status != "broken")
      rd.fail("bond state must be 'intact' or 'broken'");
    const std::int64_t key = i * n + j;
    if (key <= last_key) rd.fail("bonds must be sorted by (i, j) without duplicates");
    last_key = key;
    st.bonds.push(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), p, kind == "strong");
    st.bonds.broken.back() = status == "broken";
  }
  st.h_origin = st.h;
  return st;
}

// A folder or a device (/dev/zero) is no packing; it is refused by name
// before it is opened.
void check_regular_file(const std::string& path, const char* what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status))
    throw InputError(std::string(what) + " " + path + ": cannot be opened (no such file)");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(std::string(what) + " " + path + ": is " +
                     (std::filesystem::is_directory(status) ? "a folder" : "not a regular file") +
                     ", not a " + what);
}

}  // namespace

long packing_disc_count(const std::string& path) {
  check_regular_file(path, "packing file");
  std::ifstream in(path);
  LineReader rd(in, path);
  (void)rd.next("'cell h00 h01 h10 h11'");
  auto line = rd.next("'discs N'");
  expect_keyword(rd, line, "discs");
  return integer_field(rd, line, "disc count N", "'discs N'");
}

VeState load_packing(const std::string& path) {
  check_regular_file(path, "packing file");
  std::ifstream in(path);
  if (!in) throw InputError("packing file " + path + ": cannot be opened (missing?)");
  LineReader rd(in, path);
  return read_packing(rd);
}

VeState load_snapshot(const std::string& path) {
  check_regular_file(path, "snapshot file");
  std::ifstream in(path);
  if (!in) throw InputError("snapshot file " + path + ": cannot be opened (missing?)");
  LineReader rd(in, path);
  VeState st = read_packing(rd);
  const long n = static_cast<long>(st.discs.size()), nb = static_cast<long>(st.bonds.size());
  long nc = 0;
  {
    auto line = rd.next("'contacts C'");
    expect_keyword(rd, line, "contacts");
    nc = integer_field(rd, line, "contact count C", "'contacts C'");
    if (nc < 0 || nc > 10 * n)
      rd.fail("contacts C: C must be in [0, 10 N = " + std::to_string(10 * n) + "]");
    expect_end(rd, line);
  }
  ContactArrays& c = st.contacts;
  c.resize(static_cast<std::size_t>(nc));
  for (long k = 0; k < nc; ++k) {
    auto line = rd.next("a contact line 'i j shx shy fn ft m bond'");
    const char* shape = "a contact line 'i j shx shy fn ft m bond'";
    const long i = integer_field(rd, line, "contact disc i", shape);
    const long j = integer_field(rd, line, "contact disc j", shape);
    const long shx = integer_field(rd, line, "contact image shx", shape);
    const long shy = integer_field(rd, line, "contact image shy", shape);
    const double fn = real_field(rd, line, "contact force fn", shape);
    const double ft = real_field(rd, line, "contact force ft", shape);
    const double m = real_field(rd, line, "contact moment m", shape);
    const long bond = integer_field(rd, line, "contact bond", shape);
    expect_end(rd, line);
    if (i < 0 || j < 0 || i >= n || j >= n) rd.fail("contact needs 0 <= i, j < N");
    if (bond < -1 || bond >= nb) rd.fail("contact bond must be -1 or a bond index");
    if (std::abs(shx) > 2 || std::abs(shy) > 2)
      rd.fail("contact image shx, shy must be in [-2, 2] (a nearest periodic image)");
    const auto q = static_cast<std::size_t>(k);
    c.i[q] = static_cast<std::int32_t>(i);
    c.j[q] = static_cast<std::int32_t>(j);
    c.shx[q] = static_cast<std::int32_t>(shx);
    c.shy[q] = static_cast<std::int32_t>(shy);
    c.fn[q] = fn;
    c.ft[q] = ft;
    c.m[q] = m;
    c.bond[q] = static_cast<std::int32_t>(bond);
    c.active[q] = 1;
    const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
    const Vec2 branch =
        st.h * Vec2(st.discs.sx[b] + shx - st.discs.sx[a], st.discs.sy[b] + shy - st.discs.sy[a]);
    c.bx[q] = branch.x();
    c.by[q] = branch.y();
  }
  return st;
}

}  // namespace femxdem::dem
