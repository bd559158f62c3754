#include "femxdem/fem/output_vtk.hpp"

#include <sstream>

#include "femxdem/error.hpp"
#include "femxdem/io/atomic_file.hpp"

namespace femxdem::fem {

namespace {

void write_text_file_atomic(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.stream() << content;
  f.commit();
}

constexpr int kVtkQuadraticQuad = 23;
constexpr int kVtkVertex = 1;

void write_fields(std::ostream& o, const char* tag, const std::vector<VtkField>& fields,
                  std::size_t count) {
  o << "      <" << tag << ">\n";
  for (const VtkField& f : fields) {
    if (f.values.size() != count * static_cast<std::size_t>(f.components))
      throw SimulationError("VTK field '" + f.name + "' has the wrong number of values");
    o << "        <DataArray type=\"Float64\" Name=\"" << f.name << "\" NumberOfComponents=\""
      << f.components << "\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < f.values.size(); ++k)
      o << (k % 9 ? " " : "\n          ") << f.values[k];
    o << "\n        </DataArray>\n";
  }
  o << "      </" << tag << ">\n";
}

void write_points(std::ostream& o, const std::vector<Vec2>& x) {
  o << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" "
       "format=\"ascii\">\n";
  for (const Vec2& p : x) o << "          " << p.x() << ' ' << p.y() << " 0\n";
  o << "        </DataArray>\n      </Points>\n";
}

void write_cells(std::ostream& o, const std::vector<std::vector<int>>& conn, int type) {
  o << "      <Cells>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& c : conn) {
    o << "         ";
    for (int n : c) o << ' ' << n;
    o << '\n';
  }
  o << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
       "format=\"ascii\">\n         ";
  std::size_t off = 0;
  for (const auto& c : conn) o << ' ' << (off += c.size());
  o << "\n        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" "
       "format=\"ascii\">\n         ";
  for (std::size_t k = 0; k < conn.size(); ++k) o << ' ' << type;
  o << "\n        </DataArray>\n      </Cells>\n";
}

std::string header() {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
         "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n";
}

}  // namespace

void write_mesh_vtu(const std::string& path, const Mesh& mesh, const std::vector<Vec2>& x,
                    const std::vector<VtkField>& point_fields,
                    const std::vector<VtkField>& cell_fields) {
  std::ostringstream o;
  o.precision(12);
  o << header() << "    <Piece NumberOfPoints=\"" << x.size() << "\" NumberOfCells=\""
    << mesh.element_count() << "\">\n";
  write_fields(o, "PointData", point_fields, x.size());
  write_fields(o, "CellData", cell_fields, mesh.elements.size());
  write_points(o, x);
  std::vector<std::vector<int>> conn;
  for (const Element& el : mesh.elements) conn.emplace_back(el.begin(), el.end());
  write_cells(o, conn, kVtkQuadraticQuad);
  o << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  write_text_file_atomic(path, o.str());
}

void write_points_vtu(const std::string& path, const std::vector<Vec2>& points,
                      const std::vector<VtkField>& fields) {
  std::ostringstream o;
  o.precision(12);
  o << header() << "    <Piece NumberOfPoints=\"" << points.size() << "\" NumberOfCells=\""
    << points.size() << "\">\n";
  write_fields(o, "PointData", fields, points.size());
  write_points(o, points);
  std::vector<std::vector<int>> conn;
  for (std::size_t k = 0; k < points.size(); ++k) conn.push_back({static_cast<int>(k)});
  write_cells(o, conn, kVtkVertex);
  o << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  write_text_file_atomic(path, o.str());
}

void write_pvd(const std::string& path,
               const std::vector<std::pair<double, std::string>>& entries) {
  std::ostringstream o;
  o.precision(12);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n"
       "  <Collection>\n";
  for (const auto& [t, file] : entries)
    o << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
  o << "  </Collection>\n</VTKFile>\n";
  write_text_file_atomic(path, o.str());
}

}  // namespace femxdem::fem
