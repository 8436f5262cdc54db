#include "mesh/cache.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <type_traits>

#include "base/atomic_file.hpp"

namespace featc::mesh {

namespace {

// Bumped whenever the layout below changes: an older cache is then ignored.
constexpr char kMagic[] = "featc-mesh-cache 6\n";

template <typename T>
void put(std::ostream& out, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.write(reinterpret_cast<const char*>(&value), sizeof value);
}

template <typename T>
void putVector(std::ostream& out, const std::vector<T>& values) {
  put<std::uint64_t>(out, values.size());
  out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(values.size() * sizeof(T)));
}

void putString(std::ostream& out, const std::string& text) {
  put<std::uint64_t>(out, text.size());
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

struct Damaged : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Reader {
 public:
  explicit Reader(std::istream& in) : in_(in) {}

  template <typename T>
  T get() {
    T value;
    in_.read(reinterpret_cast<char*>(&value), sizeof value);
    if (!in_) throw Damaged("it ends early");
    return value;
  }

  // A count no larger than the bytes left can hold, so a damaged count
  // never asks for an absurd allocation.
  std::size_t count(std::size_t elementSize) {
    auto n = get<std::uint64_t>();
    if (elementSize != 0 && n > remaining() / elementSize) throw Damaged("a count exceeds the file");
    return static_cast<std::size_t>(n);
  }

  template <typename T>
  std::vector<T> getVector() {
    std::vector<T> values(count(sizeof(T)));
    in_.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(values.size() * sizeof(T)));
    if (!in_) throw Damaged("it ends early");
    return values;
  }

  std::string getString() {
    std::string text(count(1), '\0');
    in_.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (!in_) throw Damaged("it ends early");
    return text;
  }

 private:
  std::uint64_t remaining() {
    auto here = in_.tellg();
    in_.seekg(0, std::ios::end);
    auto end = in_.tellg();
    in_.seekg(here);
    return static_cast<std::uint64_t>(end - here);
  }
  std::istream& in_;
};

void putNames(std::ostream& out, const std::vector<std::string>& names) {
  put<std::uint64_t>(out, names.size());
  for (const auto& name : names) putString(out, name);
}

void putNameLists(std::ostream& out, const std::vector<std::vector<std::string>>& lists) {
  put<std::uint64_t>(out, lists.size());
  for (const auto& names : lists) putNames(out, names);
}

void putTetMesh(std::ostream& out, const TetMesh& m) {
  putVector(out, m.points);
  putVector(out, m.nodeKind);
  std::vector<std::uint8_t> fixed(m.nodeFixed.begin(), m.nodeFixed.end());
  putVector(out, fixed);
  putVector(out, m.nodeEntity);
  putVector(out, m.tets);
  putVector(out, m.tetFeature);
  putVector(out, m.boundaryTriangles);
  putVector(out, m.triangleFace);
  putNames(out, m.featureNames);
  put<std::uint32_t>(out, m.faceCount);
  putNameLists(out, m.faceNames);
  put<double>(out, m.spacing);
  std::vector<std::string> names;
  std::vector<std::uint8_t> features;
  std::vector<double> sizes;
  for (const LocalSize& l : m.localSizes) {
    names.push_back(l.name);
    features.push_back(l.feature);
    sizes.push_back(l.size);
  }
  putNames(out, names);
  putVector(out, features);
  putVector(out, sizes);
}

void putMixed(std::ostream& out, const MixedMeshResult& r) {
  const MixedMesh& m = *r.mesh;
  putVector(out, m.points);
  putVector(out, m.tets);
  putVector(out, m.tetFeature);
  putVector(out, m.triangles);
  putVector(out, m.triangleFeature);
  putVector(out, m.segments);
  putVector(out, m.segmentFeature);
  putNames(out, m.featureNames);
  putVector(out, m.boundaryTriangles);
  putVector(out, m.boundaryFace);
  putNameLists(out, m.faceNames);
  putVector(out, m.edgeSegments);
  putVector(out, m.edgeSegmentEdge);
  putNameLists(out, m.edgeNames);
  putVector(out, m.vertexNodes);
  putVector(out, m.vertexNodeVertex);
  putNameLists(out, m.vertexNames);
  put(out, r.stats);
  put<std::uint64_t>(out, r.edgeNodes.size());
  for (const auto& nodes : r.edgeNodes) putVector(out, nodes);
  put<std::uint8_t>(out, r.solids ? 1 : 0);
  if (r.solids) putTetMesh(out, *r.solids);
}

// What the cache holds, after its settings.
enum class Kind : std::uint8_t { Tets = 0, Mixed = 1 };

void writeCache(const MeshCache& cache, std::ostream& out) {
  out.write(kMagic, sizeof kMagic - 1);
  putString(out, cache.sourcePath);
  putString(out, cache.sourceText);
  putString(out, cache.settings);
  if (const auto* tets = std::get_if<TetMesh>(&cache.mesh)) {
    put(out, Kind::Tets);
    putTetMesh(out, *tets);
  } else {
    put(out, Kind::Mixed);
    putMixed(out, std::get<MixedMeshResult>(cache.mesh));
  }
}

template <std::size_t N>
void checkIndices(const std::vector<std::array<std::uint32_t, N>>& elements, std::size_t points) {
  for (const auto& e : elements)
    for (std::uint32_t v : e)
      if (v >= points) throw Damaged("an element names a node that does not exist");
}

std::vector<std::string> getNames(Reader& r) {
  std::vector<std::string> names(r.count(sizeof(std::uint64_t)));
  for (auto& name : names) name = r.getString();
  return names;
}

std::vector<std::vector<std::string>> getNameLists(Reader& r) {
  std::vector<std::vector<std::string>> lists(r.count(sizeof(std::uint64_t)));
  for (auto& names : lists) names = getNames(r);
  return lists;
}

// Boundary triangles, named segments and nodes tagged by faces, edges and
// vertices that exist.
void checkNamed(const std::vector<std::uint32_t>& tags, const std::vector<std::vector<std::string>>& names) {
  for (std::uint32_t tag : tags)
    if (tag >= names.size()) throw Damaged("an element names a face, edge or vertex that does not exist");
}

// Faces that have names, or none at all.
void checkFaces(const std::vector<std::uint32_t>& triangleFace, const std::vector<std::vector<std::string>>& names) {
  if (!names.empty()) checkNamed(triangleFace, names);
}

template <class Elements, class Tags>
void checkTagged(const Elements& elements, const Tags& tags, std::size_t points) {
  if (elements.size() != tags.size()) throw Damaged("its arrays disagree in length");
  checkIndices(elements, points);
}

TetMesh getTetMesh(Reader& r) {
  TetMesh m;
  m.points = r.getVector<Vec3>();
  m.nodeKind = r.getVector<NodeKind>();
  auto fixed = r.getVector<std::uint8_t>();
  m.nodeFixed.assign(fixed.begin(), fixed.end());
  m.nodeEntity = r.getVector<std::uint32_t>();
  m.tets = r.getVector<Tet>();
  m.tetFeature = r.getVector<std::uint32_t>();
  m.boundaryTriangles = r.getVector<Triangle>();
  m.triangleFace = r.getVector<std::uint32_t>();
  m.featureNames = getNames(r);
  m.faceCount = r.get<std::uint32_t>();
  m.faceNames = getNameLists(r);
  m.spacing = r.get<double>();
  if (!(m.spacing > 0) || !std::isfinite(m.spacing)) throw Damaged("its node spacing is not a positive number");
  auto names = getNames(r);
  auto features = r.getVector<std::uint8_t>();
  auto sizes = r.getVector<double>();
  if (features.size() != names.size() || sizes.size() != names.size()) throw Damaged("its local sizes disagree in length");
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!(sizes[i] > 0) || !std::isfinite(sizes[i])) throw Damaged("a local size is not a positive number");
    m.localSizes.push_back({names[i], features[i] != 0, sizes[i]});
  }
  std::size_t n = m.points.size();
  if (m.nodeKind.size() != n || m.nodeFixed.size() != n || m.nodeEntity.size() != n)
    throw Damaged("its arrays disagree in length");
  for (NodeKind kind : m.nodeKind)
    if (static_cast<std::uint8_t>(kind) > static_cast<std::uint8_t>(NodeKind::Corner))
      throw Damaged("a node has an unknown kind");
  checkTagged(m.tets, m.tetFeature, n);
  checkTagged(m.boundaryTriangles, m.triangleFace, n);
  checkFaces(m.triangleFace, m.faceNames);
  return m;
}

MixedMeshResult getMixed(Reader& r) {
  MixedMesh m;
  m.points = r.getVector<Vec3>();
  m.tets = r.getVector<Tet>();
  m.tetFeature = r.getVector<std::uint32_t>();
  m.triangles = r.getVector<Triangle>();
  m.triangleFeature = r.getVector<std::uint32_t>();
  m.segments = r.getVector<Segment>();
  m.segmentFeature = r.getVector<std::uint32_t>();
  m.featureNames = getNames(r);
  m.boundaryTriangles = r.getVector<Triangle>();
  m.boundaryFace = r.getVector<std::uint32_t>();
  m.faceNames = getNameLists(r);
  m.edgeSegments = r.getVector<Segment>();
  m.edgeSegmentEdge = r.getVector<std::uint32_t>();
  m.edgeNames = getNameLists(r);
  m.vertexNodes = r.getVector<std::array<std::uint32_t, 1>>();
  m.vertexNodeVertex = r.getVector<std::uint32_t>();
  m.vertexNames = getNameLists(r);
  std::size_t n = m.points.size();
  checkTagged(m.tets, m.tetFeature, n);
  checkTagged(m.triangles, m.triangleFeature, n);
  checkTagged(m.segments, m.segmentFeature, n);
  checkTagged(m.boundaryTriangles, m.boundaryFace, n);
  checkFaces(m.boundaryFace, m.faceNames);
  checkTagged(m.edgeSegments, m.edgeSegmentEdge, n);
  checkTagged(m.vertexNodes, m.vertexNodeVertex, n);
  checkNamed(m.edgeSegmentEdge, m.edgeNames);
  checkNamed(m.vertexNodeVertex, m.vertexNames);
  MixedMeshResult result;
  result.stats = r.get<MixedMeshStats>();
  if (!(result.stats.spacing > 0) || !std::isfinite(result.stats.spacing))
    throw Damaged("its element size is not a positive number");
  result.edgeNodes.resize(r.count(sizeof(std::uint64_t)));
  for (auto& nodes : result.edgeNodes) {
    nodes = r.getVector<std::uint32_t>();
    for (std::uint32_t v : nodes)
      if (v >= n) throw Damaged("an edge names a node that does not exist");
  }
  if (r.get<std::uint8_t>() != 0) {
    result.solids = getTetMesh(r);
    // The solids' nodes are the first of the mixed mesh's.
    if (result.solids->points.size() > n) throw Damaged("its solids have more nodes than the mesh");
  }
  result.mesh = std::move(m);
  return result;
}

MeshCache readCache(std::istream& in) {
  char magic[sizeof kMagic - 1];
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, kMagic, sizeof magic) != 0)
    throw Damaged("it is not a featc mesh cache of this version");
  Reader r(in);
  MeshCache cache;
  cache.sourcePath = r.getString();
  cache.sourceText = r.getString();
  cache.settings = r.getString();
  switch (r.get<Kind>()) {
    case Kind::Tets: cache.mesh = getTetMesh(r); break;
    case Kind::Mixed: cache.mesh = getMixed(r); break;
    default: throw Damaged("it holds an unknown kind of mesh");
  }
  if (in.peek() != std::char_traits<char>::eof()) throw Damaged("it has bytes past its end");
  return cache;
}

}  // namespace

std::string meshCachePath(const std::string& output) { return output + ".featc-cache"; }

std::optional<std::string> writeMeshCache(const MeshCache& cache, const std::string& path) {
  return writeAtomically(path, [&](std::ostream& out) { writeCache(cache, out); });
}

std::variant<MeshCache, std::string> readMeshCache(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "there is no mesh cache '" + path + "'";
  auto read = readMeshCache(in);
  if (auto* problem = std::get_if<std::string>(&read))
    return "the mesh cache '" + path + "' cannot be used: " + *problem;
  return read;
}

std::variant<MeshCache, std::string> readMeshCache(std::istream& in) {
  try {
    return readCache(in);
  } catch (const Damaged& damage) {
    return damage.what();
  }
}

}  // namespace featc::mesh
