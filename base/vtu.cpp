#include "base/vtu.hpp"

#include <cstdint>

#include "base/atomic_file.hpp"
#include "base/text_writer.hpp"

namespace featc {

namespace {

void writeArray(TextWriter& out, const VtuArray& array) {
  bool integer = array.type == VtuArray::Type::Int32;
  out << "<DataArray type=\"" << (integer ? "Int32" : "Float64") << "\" Name=\"" << array.name << '"';
  if (array.components > 1) out << " NumberOfComponents=\"" << array.components << '"';
  out << " format=\"ascii\">\n";
  std::size_t k = 0;
  for (double v : array.values) {
    if (integer) out << static_cast<std::int64_t>(v);
    else out << v;
    out << (++k % static_cast<std::size_t>(array.components) == 0 ? '\n' : ' ');
  }
  out << "</DataArray>\n";
}

// VTK's ASCII string arrays: each string's character codes, then a 0.
void writeStrings(TextWriter& out, const VtuStrings& strings) {
  out << "<DataArray type=\"String\" Name=\"" << strings.name << "\" NumberOfTuples=\"" << strings.values.size()
      << "\" format=\"ascii\">\n";
  for (const std::string& value : strings.values) {
    for (unsigned char c : value) out << static_cast<int>(c) << ' ';
    out << "0\n";
  }
  out << "</DataArray>\n";
}

void writeData(TextWriter& out, const char* section, const std::vector<VtuArray>& arrays, const std::string& scalars,
               const std::string& vectors) {
  out << '<' << section;
  if (!scalars.empty()) out << " Scalars=\"" << scalars << '"';
  if (!vectors.empty()) out << " Vectors=\"" << vectors << '"';
  out << ">\n";
  for (const VtuArray& array : arrays) writeArray(out, array);
  out << "</" << section << ">\n";
}

void writeGrid(TextWriter& out, const VtuGrid& grid) {
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n";
  if (!grid.fieldData.empty()) {  // the dataset's, before its pieces
    out << "<FieldData>\n";
    for (const VtuStrings& strings : grid.fieldData) writeStrings(out, strings);
    out << "</FieldData>\n";
  }
  out << "<Piece NumberOfPoints=\"" << grid.points.size() << "\" NumberOfCells=\""
      << grid.types.size() << "\">\n";
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& p : grid.points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  out << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t begin = 0;
  for (std::uint32_t end : grid.offsets) {
    for (std::size_t k = begin; k < end; ++k) out << (k > begin ? " " : "") << grid.connectivity[k];
    out << '\n';
    begin = end;
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::uint32_t end : grid.offsets) out << end << '\n';
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (VtkCell type : grid.types) out << static_cast<int>(type) << '\n';
  out << "</DataArray>\n</Cells>\n";
  if (!grid.pointData.empty()) writeData(out, "PointData", grid.pointData, grid.pointScalars, grid.pointVectors);
  if (!grid.cellData.empty()) writeData(out, "CellData", grid.cellData, grid.cellScalars, "");
  out << "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace

std::optional<std::string> writeVtu(const VtuGrid& grid, const std::string& path) {
  return writeAtomically(path, [&](std::ostream& stream) {
    TextWriter out(stream);
    writeGrid(out, grid);
  });
}

}  // namespace featc
