#include "cli/calculix_results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "base/atomic_file.hpp"

namespace featc::cli {

namespace {

// The .frd's fixed-width fields (long format): a record key in columns 1-3,
// then an I10 number and values in E12.5 fields that may touch each other
// ("-1.2E+00-3.4E-01"), so they are cut by column, never split on blanks.
constexpr std::size_t kNumberColumn = 3, kNumberWidth = 10, kValueWidth = 12;

bool isRecord(const std::string& line, const char* key) { return line.compare(0, 3, key) == 0; }

std::optional<double> field(const std::string& line, std::size_t k) {
  std::size_t begin = kNumberColumn + kNumberWidth + k * kValueWidth;
  if (line.size() < begin + kValueWidth) return std::nullopt;
  std::string text = line.substr(begin, kValueWidth);
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return std::nullopt;
  return v;
}

std::optional<std::uint32_t> recordNumber(const std::string& line) {
  if (line.size() < kNumberColumn + kNumberWidth) return std::nullopt;
  std::string text = line.substr(kNumberColumn, kNumberWidth);
  char* end = nullptr;
  long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || v <= 0) return std::nullopt;
  return static_cast<std::uint32_t>(v);
}

class FrdReader {
 public:
  FrdReader(std::istream& in, FrdResults& r) : in_(in), r_(r) {}

  // An empty string on success, else what is wrong at which line.
  std::string read() {
    std::string line;
    while (next(line)) {
      if (line.compare(0, 6, "    2C") == 0) {
        if (auto problem = readNodes()) return *problem;
      } else if (line.compare(0, 6, "    3C") == 0) {
        if (auto problem = readElements()) return *problem;
      } else if (isRecord(line, " -4")) {
        std::istringstream words(line.substr(3));
        std::string name;
        int components = 0;
        words >> name >> components;
        if (auto problem = readResult(name)) return *problem;
      }
    }
    if (r_.nodeNumbers.empty()) return "it has no nodes";
    return "";
  }

 private:
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++lineNumber_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }

  std::string at() const { return "line " + std::to_string(lineNumber_); }

  std::optional<std::string> readNodes() {
    std::string line;
    while (next(line) && !isRecord(line, " -3")) {
      auto number = recordNumber(line);
      auto x = field(line, 0), y = field(line, 1), z = field(line, 2);
      if (!isRecord(line, " -1") || !number || !x || !y || !z) return "a node record is malformed at " + at();
      r_.nodeIndex[*number] = r_.nodeNumbers.size();
      r_.nodeNumbers.push_back(*number);
      r_.points.push_back({*x, *y, *z});
    }
    return std::nullopt;
  }

  std::optional<std::string> readElements() {
    std::string line;
    while (next(line) && !isRecord(line, " -3")) {
      std::istringstream words(line.substr(3));
      if (isRecord(line, " -1")) {
        FrdElement e;
        if (!(words >> e.number >> e.type)) return "an element record is malformed at " + at();
        r_.elements.push_back(e);
      } else if (isRecord(line, " -2") && !r_.elements.empty()) {
        for (std::uint32_t n; words >> n;) r_.elements.back().nodes.push_back(n);
      } else {
        return "an element record is malformed at " + at();
      }
    }
    return std::nullopt;
  }

  // A nodal result block: its -5 component lines, then a -1 line per node.
  // Only DISP (3 values) and STRESS (6) are kept; a later block of the same
  // name replaces an earlier one (the last increment is the result).
  std::optional<std::string> readResult(const std::string& name) {
    std::size_t count = name == "DISP" ? 3 : name == "STRESS" ? 6 : 0;
    std::vector<Vec3> displacement;
    std::vector<std::array<double, 6>> stress;
    if (count == 3) displacement.assign(r_.nodeNumbers.size(), {0, 0, 0});
    if (count == 6) stress.assign(r_.nodeNumbers.size(), {0, 0, 0, 0, 0, 0});
    std::string line;
    while (next(line) && !isRecord(line, " -3")) {
      if (count == 0 || !isRecord(line, " -1")) continue;
      auto number = recordNumber(line);
      auto index = number ? r_.nodeIndex.find(*number) : r_.nodeIndex.end();
      if (index == r_.nodeIndex.end()) return "a " + name + " value of an unknown node at " + at();
      for (std::size_t k = 0; k < count; ++k) {
        auto v = field(line, k);
        if (!v) return "a " + name + " value is malformed at " + at();
        if (count == 3) displacement[index->second][k] = *v;
        else stress[index->second][k] = *v;
      }
    }
    if (count == 3) r_.displacement = std::move(displacement);
    if (count == 6) r_.stress = std::move(stress);
    return std::nullopt;
  }

  std::istream& in_;
  FrdResults& r_;
  std::size_t lineNumber_ = 0;
};

}  // namespace

std::optional<FrdResults> readFrd(const std::string& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot read '" + path + "'";
    return std::nullopt;
  }
  FrdResults r;
  std::string problem = FrdReader(in, r).read();
  if (problem.empty() && r.displacement.empty()) problem = "it has no displacements (DISP)";
  if (!problem.empty()) {
    error = "'" + path + "' is not a CalculiX result file as expected: " + problem;
    return std::nullopt;
  }
  return r;
}

double vonMises(const std::array<double, 6>& s) {
  double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

std::vector<FeatureResult> featureResults(const FrdResults& r, const std::vector<std::uint32_t>& elementFeature,
                                          const std::vector<std::string>& featureNames) {
  std::map<std::uint32_t, FeatureResult> byFeature;
  for (const auto& e : r.elements) {
    if (e.number == 0 || e.number > elementFeature.size()) continue;
    std::uint32_t f = elementFeature[e.number - 1];
    auto& result = byFeature[f];
    result.feature = featureNames.at(f);
    for (std::uint32_t n : e.nodes) {
      auto index = r.nodeIndex.find(n);
      if (index == r.nodeIndex.end()) continue;
      result.maxDisplacement = std::max(result.maxDisplacement, norm(r.displacement[index->second]));
      if (!r.stress.empty()) result.maxVonMises = std::max(result.maxVonMises, vonMises(r.stress[index->second]));
    }
  }
  std::vector<FeatureResult> results;
  for (auto& [f, result] : byFeature) results.push_back(result);
  return results;
}

namespace {

// VTK's cell type of an .frd element type and where each of its nodes goes:
// VTK orders a quadratic wedge's and brick's mid-edge nodes bottom, top,
// vertical; the .frd bottom, vertical, top. And a VTK wedge's first triangle
// faces away from its second, where CalculiX's faces towards it (measured),
// so a wedge's triangles are walked the other way round.
struct VtkCell {
  int type = 0;
  std::vector<int> order;  // VTK node k is .frd node order[k]
};

std::optional<VtkCell> vtkCell(int frdType) {
  auto identity = [](int n) {
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i;
    return order;
  };
  switch (frdType) {
    case 1: return VtkCell{12, identity(8)};   // 8-node brick
    case 2: return VtkCell{13, {0, 2, 1, 3, 5, 4}};
    case 3: return VtkCell{10, identity(4)};   // 4-node tet
    case 4: return VtkCell{25, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 16, 17, 18, 19, 12, 13, 14, 15}};
    case 5: return VtkCell{26, {0, 2, 1, 3, 5, 4, 8, 7, 6, 14, 13, 12, 9, 11, 10}};
    case 6: return VtkCell{24, identity(10)};  // 10-node tet, same order
    case 7: return VtkCell{5, identity(3)};    // 3-node triangle
    case 8: return VtkCell{22, identity(6)};   // 6-node triangle
    case 11: return VtkCell{3, identity(2)};   // 2-node line
    case 12: return VtkCell{21, identity(3)};  // 3-node line: ends, then the middle
    default: return std::nullopt;
  }
}

}  // namespace

std::optional<std::string> writeResultsVtu(const FrdResults& r, const std::vector<std::uint32_t>& elementFeature,
                                           const std::string& path) {
  std::vector<const FrdElement*> cells;
  std::vector<VtkCell> types;
  for (const auto& e : r.elements) {
    auto cell = vtkCell(e.type);
    if (!cell || cell->order.size() != e.nodes.size() || e.number == 0 || e.number > elementFeature.size())
      continue;
    cells.push_back(&e);
    types.push_back(*cell);
  }
  std::ostringstream out;
  out.precision(9);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << r.points.size() << "\" NumberOfCells=\"" << cells.size()
      << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : r.points) out << p[0] << " " << p[1] << " " << p[2] << "\n";
  out << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < cells.size(); ++c) {
    for (int k : types[c].order) out << r.nodeIndex.at(cells[c]->nodes[k]) << " ";
    out << "\n";
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t offset = 0;
  for (const auto& t : types) out << (offset += t.order.size()) << "\n";
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (const auto& t : types) out << t.type << "\n";
  out << "</DataArray>\n</Cells>\n<PointData Vectors=\"displacement\" Scalars=\"von_mises\">\n"
      << "<DataArray type=\"Float64\" Name=\"displacement\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& u : r.displacement) out << u[0] << " " << u[1] << " " << u[2] << "\n";
  out << "</DataArray>\n";
  if (!r.stress.empty()) {
    out << "<DataArray type=\"Float64\" Name=\"von_mises\" format=\"ascii\">\n";
    for (const auto& s : r.stress) out << vonMises(s) << "\n";
    out << "</DataArray>\n";
  }
  out << "</PointData>\n<CellData Scalars=\"feature\">\n<DataArray type=\"Int32\" Name=\"feature\" format=\"ascii\">\n";
  for (const auto* c : cells) out << elementFeature[c->number - 1] << "\n";
  out << "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return writeAtomically(path, [&](std::ostream& file) { file << out.str(); });
}

}  // namespace featc::cli
