#include "mesh/writers.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <ostream>
#include <string_view>

#include "base/atomic_file.hpp"
#include "base/text_writer.hpp"
#include "base/vtu.hpp"

namespace featc::mesh {

namespace {

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

Box3 boxOf(const std::vector<Vec3>& points) {
  Box3 box;
  if (points.empty()) return box;
  box.min = box.max = points[0];
  for (const Vec3& p : points)
    for (int j = 0; j < 3; ++j) {
      box.min[j] = std::min(box.min[j], p[j]);
      box.max[j] = std::max(box.max[j], p[j]);
    }
  return box;
}

// Element indices grouped by tag, tags ascending.
std::map<std::uint32_t, std::vector<std::size_t>> groupBy(const std::vector<std::uint32_t>& tags) {
  std::map<std::uint32_t, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < tags.size(); ++i) groups[tags[i]].push_back(i);
  return groups;
}

std::string featureName(const std::vector<std::string>& names, std::uint32_t feature) {
  return feature < names.size() ? names[feature] : "feature_" + std::to_string(feature);
}

// The elements of one kind (tets, triangles or segments) in their array
// order, each with its tag: a feature or a design face.
struct ElementBlock {
  int dimension = 3;
  std::size_t nodesPer = 4;
  std::vector<const std::uint32_t*> elements;  // each points at its node indices
  const std::vector<std::uint32_t>* tags = nullptr;  // per element
  std::function<std::string(std::uint32_t)> name;    // of a tag
};

template <std::size_t N>
ElementBlock blockOf(const std::vector<std::array<std::uint32_t, N>>& elements, const std::vector<std::uint32_t>& tags,
                     int dimension, std::function<std::string(std::uint32_t)> name) {
  ElementBlock b{dimension, N, {}, &tags, std::move(name)};
  for (const auto& e : elements) b.elements.push_back(e.data());
  return b;
}

int mshElementType(const ElementBlock& b) { return b.nodesPer == 4 ? 4 : b.nodesPer == 3 ? 2 : 1; }

// MSH 4.1: a Gmsh entity and physical group (tag + 1) per tag of each block,
// physical names block by block, entities by dimension, every node in one
// block of the first entity.
void writeMsh(const std::vector<Vec3>& points, const std::vector<ElementBlock>& blocks, TextWriter& out) {
  std::vector<std::map<std::uint32_t, std::vector<std::size_t>>> groups;
  for (const auto& b : blocks) groups.push_back(groupBy(*b.tags));
  Box3 box = boxOf(points);
  std::size_t entities = 0;
  std::array<std::size_t, 4> perDimension{};
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    entities += groups[i].size();
    perDimension[blocks[i].dimension] += groups[i].size();
  }
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  out << "$PhysicalNames\n" << entities << "\n";
  for (std::size_t i = 0; i < blocks.size(); ++i)
    for (const auto& [tag, members] : groups[i])
      out << blocks[i].dimension << ' ' << tag + 1 << " \"" << blocks[i].name(tag) << "\"\n";
  out << "$EndPhysicalNames\n";
  out << "$Entities\n0 " << perDimension[1] << ' ' << perDimension[2] << ' ' << perDimension[3] << "\n";
  for (int dimension = 1; dimension <= 3; ++dimension)
    for (std::size_t i = 0; i < blocks.size(); ++i)
      if (blocks[i].dimension == dimension)
        for (const auto& [tag, members] : groups[i])  // one physical tag, no bounding entities listed
          out << tag + 1 << ' ' << box.min[0] << ' ' << box.min[1] << ' ' << box.min[2] << ' ' << box.max[0] << ' '
              << box.max[1] << ' ' << box.max[2] << " 1 " << tag + 1 << " 0\n";
  out << "$EndEntities\n";
  std::size_t n = points.size();
  int nodeDimension = 3;
  std::uint32_t nodeEntity = 1;
  for (std::size_t i = 0; i < blocks.size(); ++i)
    if (!groups[i].empty()) {
      nodeDimension = blocks[i].dimension;
      nodeEntity = groups[i].begin()->first + 1;
      break;
    }
  out << "$Nodes\n1 " << n << " 1 " << n << "\n" << nodeDimension << ' ' << nodeEntity << " 0 " << n << "\n";
  for (std::size_t i = 0; i < n; ++i) out << i + 1 << "\n";
  for (const Vec3& p : points) out << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
  out << "$EndNodes\n";
  std::size_t elements = 0;
  for (const auto& b : blocks) elements += b.elements.size();
  out << "$Elements\n" << entities << ' ' << elements << " 1 " << elements << "\n";
  std::size_t number = 1;
  for (std::size_t i = 0; i < blocks.size(); ++i)
    for (const auto& [tag, members] : groups[i]) {
      out << blocks[i].dimension << ' ' << tag + 1 << ' ' << mshElementType(blocks[i]) << ' ' << members.size()
          << "\n";
      for (std::size_t m : members) {
        out << number++;
        for (std::size_t k = 0; k < blocks[i].nodesPer; ++k) out << ' ' << blocks[i].elements[m][k] + 1;
        out << "\n";
      }
    }
  out << "$EndElements\n";
}

// Tets: the volume-length ratio; triangles: triangleQuality; segments: 1.
double cellQuality(const std::vector<Vec3>& points, const ElementBlock& b, const std::uint32_t* e) {
  if (b.nodesPer == 4) return volumeLengthRatio(points[e[0]], points[e[1]], points[e[2]], points[e[3]]);
  if (b.nodesPer == 3) return triangleQuality(points[e[0]], points[e[1]], points[e[2]]);
  return 1;
}

VtkCell vtkCellOf(const ElementBlock& b) {
  return b.nodesPer == 4 ? VtkCell::Tetra : b.nodesPer == 3 ? VtkCell::Triangle : VtkCell::Line;
}

// VTU: the blocks' cells in order, cell data `feature` (the tag) and `quality`.
VtuGrid vtuGridOf(const std::vector<Vec3>& points, const std::vector<ElementBlock>& blocks) {
  VtuGrid grid;
  grid.points = points;
  VtuArray feature{"feature", VtuArray::Type::Int32, 1, {}}, quality{"quality", VtuArray::Type::Float64, 1, {}};
  for (const auto& b : blocks) {
    for (const std::uint32_t* e : b.elements) {
      grid.addCell(vtkCellOf(b), e, e + b.nodesPer);
      quality.values.push_back(cellQuality(points, b, e));
    }
    for (std::uint32_t tag : *b.tags) feature.values.push_back(tag);
  }
  grid.cellData = {std::move(feature), std::move(quality)};
  grid.cellScalars = "quality";
  return grid;
}

// Medit: Edges (only when there are segments), Triangles, Tetrahedra, each
// element with ref tag + 1.
void writeMedit(const std::vector<Vec3>& points, const std::vector<ElementBlock>& blocks, TextWriter& out) {
  out << "MeshVersionFormatted 2\nDimension 3\nVertices\n" << points.size() << "\n";
  for (const Vec3& p : points) out << p[0] << ' ' << p[1] << ' ' << p[2] << " 0\n";
  for (std::size_t nodesPer : {2, 3, 4}) {
    std::size_t count = 0;
    for (const auto& b : blocks)
      if (b.nodesPer == nodesPer) count += b.elements.size();
    if (count == 0 && nodesPer == 2) continue;
    out << (nodesPer == 2 ? "Edges" : nodesPer == 3 ? "Triangles" : "Tetrahedra") << "\n" << count << "\n";
    for (const auto& b : blocks)
      if (b.nodesPer == nodesPer)
        for (std::size_t i = 0; i < b.elements.size(); ++i) {
          for (std::size_t k = 0; k < nodesPer; ++k) out << b.elements[i][k] + 1 << ' ';
          out << (*b.tags)[i] + 1 << "\n";
        }
  }
  out << "End\n";
}

// One bar chart: `bins` over [lo, hi] at (x, y) in a w×h box.
template <std::size_t N>
void svgHistogram(std::ostream& out, const std::array<std::size_t, N>& bins, double lo, double hi,
                  const std::string& label, double x, double y, double w, double h) {
  std::size_t peak = std::max<std::size_t>(1, *std::max_element(bins.begin(), bins.end()));
  double barWidth = w / N;
  out << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h
      << "\" fill=\"none\" stroke=\"#888\"/>\n";
  for (std::size_t i = 0; i < N; ++i) {
    double barHeight = h * static_cast<double>(bins[i]) / static_cast<double>(peak);
    out << "<rect x=\"" << x + i * barWidth + 1 << "\" y=\"" << y + h - barHeight << "\" width=\"" << barWidth - 2
        << "\" height=\"" << barHeight << "\" fill=\"#4a7ab5\"><title>" << bins[i] << "</title></rect>\n";
  }
  for (int tick = 0; tick <= 4; ++tick) {
    double value = lo + (hi - lo) * tick / 4.0;
    out << "<text x=\"" << x + w * tick / 4.0 << "\" y=\"" << y + h + 16 << "\" font-size=\"12\" text-anchor=\"middle\">"
        << value << "</text>\n";
  }
  out << "<text x=\"" << x + w / 2 << "\" y=\"" << y + h + 34 << "\" font-size=\"13\" text-anchor=\"middle\">" << label
      << "</text>\n<text x=\"" << x << "\" y=\"" << y - 6 << "\" font-size=\"11\">max " << peak << " elements</text>\n";
}

std::optional<std::string> writeBlocks(const std::vector<Vec3>& points, const std::vector<ElementBlock>& blocks,
                                       const std::string& path, MeshFormat format) {
  if (format == MeshFormat::Vtu) return writeVtu(vtuGridOf(points, blocks), path);
  return writeAtomically(path, [&](std::ostream& stream) {
    TextWriter out(stream);
    if (format == MeshFormat::Msh) writeMsh(points, blocks, out);
    else writeMedit(points, blocks, out);
  });
}

}  // namespace

std::optional<MeshFormat> meshFormatFor(const std::string& path) {
  std::string extension = lowercase(std::filesystem::path(path).extension().string());
  if (extension == ".msh") return MeshFormat::Msh;
  if (extension == ".vtu") return MeshFormat::Vtu;
  if (extension == ".mesh") return MeshFormat::Medit;
  return std::nullopt;
}

std::optional<std::string> writeMesh(const TetMesh& mesh, const std::string& path, MeshFormat format) {
  auto feature = [&](std::uint32_t f) { return featureName(mesh.featureNames, f); };
  std::vector<ElementBlock> blocks{blockOf(mesh.tets, mesh.tetFeature, 3, feature)};
  // The VTU of a tet mesh holds its tets only; the others add the boundary
  // triangles by design face.
  if (format != MeshFormat::Vtu)
    blocks.push_back(blockOf(mesh.boundaryTriangles, mesh.triangleFace, 2,
                             [](std::uint32_t face) { return "face_" + std::to_string(face); }));
  return writeBlocks(mesh.points, blocks, path, format);
}

// One block per element kind, each element tagged by its feature.
std::optional<std::string> writeMesh(const MixedMesh& mesh, const std::string& path, MeshFormat format) {
  auto feature = [&](std::uint32_t f) { return featureName(mesh.featureNames, f); };
  std::vector<ElementBlock> blocks{blockOf(mesh.tets, mesh.tetFeature, 3, feature),
                                   blockOf(mesh.triangles, mesh.triangleFeature, 2, feature),
                                   blockOf(mesh.segments, mesh.segmentFeature, 1, feature)};
  return writeBlocks(mesh.points, blocks, path, format);
}

std::optional<std::string> writeQualitySvg(const QualityReport& q, const std::string& title, const std::string& path) {
  return writeAtomically(path, [&](std::ostream& out) {
    out.precision(4);
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"860\" height=\"360\" font-family=\"sans-serif\">\n"
        << "<rect width=\"860\" height=\"360\" fill=\"white\"/>\n"
        << "<text x=\"20\" y=\"24\" font-size=\"15\">" << title << ": " << q.elements << " tets, q min " << q.qMin
        << ", 1st percentile " << q.qP1 << ", mean " << q.qMean << ", dihedral " << q.dihedralMin << "&#176; .. "
        << q.dihedralMax << "&#176;</text>\n";
    svgHistogram(out, q.qHistogram, 0.0, 1.0, "volume-length ratio", 40, 60, 360, 230);
    svgHistogram(out, q.dihedralHistogram, 0.0, 180.0, "min and max dihedral angle (degrees)", 460, 60, 360, 230);
    out << "</svg>\n";
  });
}

}  // namespace featc::mesh
