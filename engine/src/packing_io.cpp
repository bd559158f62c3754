#include "femxdem/packing_io.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "femxdem/atomic_file.hpp"
#include "femxdem/error.hpp"

namespace femxdem {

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

// Fields beyond the expected ones (or the fraction of a count read as an
// integer) are errors, not silently dropped.
void expect_end(LineReader& rd, std::istringstream& line) {
  std::string extra;
  if (line >> extra) rd.fail("unexpected '" + extra + "' after the expected fields");
}

void expect_keyword(LineReader& rd, std::istringstream& line, const char* keyword) {
  std::string word;
  line >> word;
  if (word != keyword) rd.fail(std::string("expected '") + keyword + "', found '" + word + "'");
}

}  // namespace

namespace {

VeState read_packing(LineReader& rd) {
  VeState st;
  {
    auto line = rd.next("'cell h00 h01 h10 h11'");
    expect_keyword(rd, line, "cell");
    double a, b, c, d;
    if (!(line >> a >> b >> c >> d)) rd.fail("cell needs four numbers h00 h01 h10 h11");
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
    if (!(line >> n) || n < 2 || n > 100000) rd.fail("discs N: N out of range [2, 100000]");
    expect_end(rd, line);
  }
  st.discs.resize(static_cast<std::size_t>(n));
  const Mat2 g = st.h.inverse();
  for (long i = 0; i < n; ++i) {
    auto line = rd.next("a disc line 'x y r cluster'");
    double x, y, r;
    int cluster;
    if (!(line >> x >> y >> r >> cluster)) rd.fail("disc line needs 'x y r cluster'");
    expect_end(rd, line);
    if (!std::isfinite(x) || !std::isfinite(y)) rd.fail("disc position must be finite");
    if (!(r > 0) || !std::isfinite(r)) rd.fail("disc radius must be in (0, inf)");
    if (cluster < -1) rd.fail("cluster id must be -1 (single disc) or >= 0");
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
    if (!(line >> nb) || nb < 0) rd.fail("bonds B: B must be >= 0");
    expect_end(rd, line);
  }
  std::int64_t last_key = -1;
  for (long k = 0; k < nb; ++k) {
    auto line = rd.next("a bond line 'i j pstar weak|strong intact|broken'");
    long i, j;
    double p;
    std::string kind, status;
    if (!(line >> i >> j >> p >> kind >> status)) {
      rd.fail("bond line needs 'i j pstar weak|strong intact|broken'");
    }
    expect_end(rd, line);
    if (i < 0 || j < 0 || i >= n || j >= n || i >= j) rd.fail("bond needs 0 <= i < j < N");
    if (!(p >= 0) || !std::isfinite(p)) rd.fail("bond pstar must be in [0, inf)");
    if (kind != "weak" && kind != "strong") rd.fail("bond class must be 'weak' or 'strong'");
    if (status != "intact" && status != "broken") rd.fail("bond state must be 'intact' or 'broken'");
    const std::int64_t key = i * n + j;
    if (key <= last_key) rd.fail("bonds must be sorted by (i, j) without duplicates");
    last_key = key;
    st.bonds.push(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), p, kind == "strong");
    st.bonds.broken.back() = status == "broken";
  }
  st.h_origin = st.h;
  return st;
}

}  // namespace

VeState load_packing(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("packing file " + path + ": cannot be opened (missing?)");
  LineReader rd(in, path);
  return read_packing(rd);
}

VeState load_snapshot(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("snapshot file " + path + ": cannot be opened (missing?)");
  LineReader rd(in, path);
  VeState st = read_packing(rd);
  const long n = static_cast<long>(st.discs.size()), nb = static_cast<long>(st.bonds.size());
  long nc = 0;
  {
    auto line = rd.next("'contacts C'");
    expect_keyword(rd, line, "contacts");
    if (!(line >> nc) || nc < 0) rd.fail("contacts C: C must be >= 0");
    expect_end(rd, line);
  }
  ContactArrays& c = st.contacts;
  c.resize(static_cast<std::size_t>(nc));
  for (long k = 0; k < nc; ++k) {
    auto line = rd.next("a contact line 'i j shx shy fn ft m bond'");
    long i, j, bond;
    int shx, shy;
    double fn, ft, m;
    if (!(line >> i >> j >> shx >> shy >> fn >> ft >> m >> bond))
      rd.fail("contact line needs 'i j shx shy fn ft m bond'");
    expect_end(rd, line);
    if (i < 0 || j < 0 || i >= n || j >= n) rd.fail("contact needs 0 <= i, j < N");
    if (bond < -1 || bond >= nb) rd.fail("contact bond must be -1 or a bond index");
    if (!std::isfinite(fn) || !std::isfinite(ft) || !std::isfinite(m))
      rd.fail("contact forces must be finite");
    const auto q = static_cast<std::size_t>(k);
    c.i[q] = static_cast<std::int32_t>(i);
    c.j[q] = static_cast<std::int32_t>(j);
    c.shx[q] = shx;
    c.shy[q] = shy;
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

}  // namespace femxdem
