#include "solve/results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "base/vtu.hpp"

namespace featc::solve {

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
    if (auto problem = checkElementNodes()) return *problem;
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

  // The nodes, before any results: a result block holds a value for each
  // node read before it.
  std::optional<std::string> readNodes() {
    if (!r_.displacement.empty() || !r_.stress.empty()) return "nodes follow results at " + at();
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
      bool element = isRecord(line, " -1"), nodes = isRecord(line, " -2") && !r_.elements.empty();
      if (!element && !nodes) return "an element record is malformed at " + at();
      std::istringstream words(line.substr(3));  // after the record's key
      if (element) {
        FrdElement e;
        if (!(words >> e.number >> e.type)) return "an element record is malformed at " + at();
        r_.elements.push_back(e);
      } else {
        for (std::uint32_t n; words >> n;) r_.elements.back().nodes.push_back(n);
      }
    }
    return std::nullopt;
  }

  // Every element's nodes among the nodes, which the results VTU looks up.
  std::optional<std::string> checkElementNodes() const {
    for (const FrdElement& e : r_.elements)
      for (std::uint32_t n : e.nodes)
        if (!r_.nodeIndex.count(n))
          return "element " + std::to_string(e.number) + " names node " + std::to_string(n) + ", which it does not list";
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
  auto results = readFrd(in, error);
  if (!results) error = "'" + path + "' is not a CalculiX result file as expected: " + error;
  return results;
}

std::optional<FrdResults> readFrd(std::istream& in, std::string& error) {
  FrdResults r;
  std::string problem = FrdReader(in, r).read();
  if (problem.empty() && r.displacement.empty()) problem = "it has no displacements (DISP)";
  if (!problem.empty()) {
    error = problem;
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
struct CellOrder {
  VtkCell type;
  std::vector<int> order;  // VTK node k is .frd node order[k]
};

std::optional<CellOrder> cellOrder(int frdType) {
  auto identity = [](int n) {
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i;
    return order;
  };
  switch (frdType) {
    case 1: return CellOrder{VtkCell::Hexahedron, identity(8)};
    case 2: return CellOrder{VtkCell::Wedge, {0, 2, 1, 3, 5, 4}};
    case 3: return CellOrder{VtkCell::Tetra, identity(4)};
    case 4:
      return CellOrder{VtkCell::QuadraticHexahedron,
                       {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 16, 17, 18, 19, 12, 13, 14, 15}};
    case 5: return CellOrder{VtkCell::QuadraticWedge, {0, 2, 1, 3, 5, 4, 8, 7, 6, 14, 13, 12, 9, 11, 10}};
    case 6: return CellOrder{VtkCell::QuadraticTetra, identity(10)};  // same order
    case 7: return CellOrder{VtkCell::Triangle, identity(3)};
    case 8: return CellOrder{VtkCell::QuadraticTriangle, identity(6)};
    case 11: return CellOrder{VtkCell::Line, identity(2)};
    case 12: return CellOrder{VtkCell::QuadraticLine, identity(3)};  // ends, then the middle
    default: return std::nullopt;
  }
}

}  // namespace

std::optional<std::string> writeResultsVtu(const FrdResults& r, const std::vector<std::uint32_t>& elementFeature,
                                           const std::string& path) {
  VtuGrid grid;
  grid.points = r.points;
  VtuArray feature{"feature", VtuArray::Type::Int32, 1, {}};
  for (const auto& e : r.elements) {
    auto cell = cellOrder(e.type);
    if (!cell || cell->order.size() != e.nodes.size() || e.number == 0 || e.number > elementFeature.size())
      continue;
    std::vector<std::uint32_t> nodes;
    for (int k : cell->order) nodes.push_back(static_cast<std::uint32_t>(r.nodeIndex.at(e.nodes[k])));
    grid.addCell(cell->type, nodes.begin(), nodes.end());
    feature.values.push_back(elementFeature[e.number - 1]);
  }
  VtuArray displacement{"displacement", VtuArray::Type::Float64, 3, {}};
  for (const auto& u : r.displacement) displacement.values.insert(displacement.values.end(), u.begin(), u.end());
  grid.pointData.push_back(std::move(displacement));
  grid.pointVectors = "displacement";
  if (!r.stress.empty()) {
    VtuArray mises{"von_mises", VtuArray::Type::Float64, 1, {}};
    for (const auto& s : r.stress) mises.values.push_back(vonMises(s));
    grid.pointData.push_back(std::move(mises));
    grid.pointScalars = "von_mises";
  }
  grid.cellData.push_back(std::move(feature));
  grid.cellScalars = "feature";
  return writeVtu(grid, path);
}

}  // namespace featc::solve
