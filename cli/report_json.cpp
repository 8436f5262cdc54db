#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli/json.hpp"
#include "cli/report.hpp"

namespace featc::cli {

namespace {

using nlohmann::ordered_json;


ordered_json vec(const Vec3& v) { return {jsonNumber(v[0]), jsonNumber(v[1]), jsonNumber(v[2])}; }

ordered_json designDims(const kernel::Feature& f) {
  ordered_json d = ordered_json::object();
  for (const auto& a : f.args) d[a.name] = jsonNumber(a.value);
  return d;
}

ordered_json analysisDimsJson(const kernel::Feature& f, const views::AnalysisFeature& a) {
  ordered_json d = ordered_json::object();
  for (const auto& [name, value] : views::analysisDims(f, a)) d[name] = jsonNumber(value);
  return d;
}

ordered_json boxJson(const Box3& box) { return {vec(box.min), vec(box.max)}; }

ordered_json adjustmentsJson(const session::Evaluation& e, const views::AnalysisFeature& a) {
  ordered_json list = ordered_json::array();
  for (const auto& adj : a.adjustments)
    list.push_back({{"face", kernel::entityName(adj.face)},
                    {"delta", jsonNumber(adj.delta)},
                    {"constraint", formatLocation(e.model.constraint(adj.constraint).range)}});
  return list;
}

// The names of `names` other than the n-th: what an entity coincides with.
ordered_json otherNames(const std::vector<std::string>& names, std::size_t n) {
  ordered_json also = ordered_json::array();
  for (std::size_t m = 0; m < names.size(); ++m)
    if (m != n) also.push_back(names[m]);
  return also;
}

// A view's BRep faces that come from feature `id`, each under its name from
// this feature, with the names it also carries from others.
ordered_json facesJson(const kernel::Solid& shape, kernel::FeatureId id) {
  ordered_json list = ordered_json::array();
  for (const kernel::NamedFace& face : shape.faces())
    for (std::size_t n = 0; n < face.names.size(); ++n) {
      if (face.features[n] != id) continue;
      ordered_json j{{"name", face.names[n]}, {"area", jsonNumber(face.area)}, {"centroid", vec(face.centroid)}};
      if (face.normal) j["normal"] = vec(*face.normal);
      if (auto also = otherNames(face.names, n); !also.empty()) j["coincides_with"] = also;
      list.push_back(j);
    }
  return list;
}

// The analysis BRep's named edges of the feature named `feature` (a plate's).
ordered_json edgesJson(const kernel::Solid& shape, const std::string& feature) {
  ordered_json list = ordered_json::array();
  for (const kernel::NamedEdge& edge : shape.namedEdges())
    for (std::size_t n = 0; n < edge.names.size(); ++n) {
      if (!selects({edge.names[n]}, feature)) continue;
      ordered_json j{{"name", edge.names[n]}, {"length", jsonNumber(edge.length)}, {"from", vec(edge.start)},
                     {"to", vec(edge.end)}};
      if (auto also = otherNames(edge.names, n); !also.empty()) j["coincides_with"] = also;
      list.push_back(j);
    }
  return list;
}

// The analysis BRep's named points of the feature named `feature` (a beam's ends).
ordered_json endsJson(const kernel::Solid& shape, const std::string& feature) {
  ordered_json list = ordered_json::array();
  for (const kernel::NamedPoint& point : shape.namedPoints())
    for (std::size_t n = 0; n < point.names.size(); ++n)
      if (selects({point.names[n]}, feature)) list.push_back({{"name", point.names[n]}, {"at", vec(point.point)}});
  return list;
}

ordered_json featureJson(const session::Evaluation& e, kernel::FeatureId id, session::View view) {
  const kernel::Feature& f = e.model.feature(id);
  const Frame& frame = e.placement.frame(id);
  ordered_json j;
  j["name"] = f.name;
  j["kind"] = kernel::kindName(f.kind);
  j["shape"] = kernel::shapeName(f.shape());
  j["nature"] = f.nature() == kernel::Nature::Additive ? "add" : "subtract";
  const auto& chosen = e.abstraction.features[id.v];
  auto abstraction = view == session::View::Analysis ? chosen.kind : views::Abstraction::Solid;
  j["abstraction"] = views::abstractionName(abstraction);
  if (abstraction == views::Abstraction::Plate) j["drop"] = views::dimensionName(f, chosen.axis);
  if (abstraction == views::Abstraction::Beam) j["along"] = views::dimensionName(f, chosen.axis);
  bool analysed = view == session::View::Analysis && e.analysed;
  j["dims"] = analysed ? analysisDimsJson(f, e.analysis.feature(id)) : designDims(f);
  if (analysed) j["design_dims"] = designDims(f);
  j["origin"] = vec(frame.origin);
  ordered_json rotation = ordered_json::array();
  for (const auto& row : frame.rotation) rotation.push_back({row[0], row[1], row[2]});
  j["rotation"] = rotation;
  j["bbox"] = boxJson(analysed ? worldBox(e.analysis.feature(id).local, frame)
                               : kernel::worldBox(f, frame));
  j["adjustments"] =
      analysed ? adjustmentsJson(e, e.analysis.feature(id)) : ordered_json::array();
  if (view == session::View::Design && e.design) j["faces"] = facesJson(*e.design, id);
  if (analysed && e.analysisShape) {
    j["faces"] = facesJson(*e.analysisShape, id);
    if (abstraction == views::Abstraction::Plate) j["edges"] = edgesJson(*e.analysisShape, f.name);
    if (abstraction == views::Abstraction::Beam) j["ends"] = endsJson(*e.analysisShape, f.name);
  }
  return j;
}

ordered_json entityJson(const session::Evaluation& e, const views::ResolvedEntity& at) {
  return {{"feature", e.model.feature(at.feature).name},
          {"entity", kernel::entityName(at.entity)},
          {"role", views::entityRoleName(at.role)}};
}

// Materials, supports and loads as the analysis view resolved them.
void addAnalysisFeatures(const session::Evaluation& e, ordered_json& doc) {
  const auto& af = e.analysisFeatures;
  ordered_json materials = ordered_json::array();
  for (const auto& m : af.materials) {
    ordered_json j{{"name", m.name}, {"E", jsonNumber(m.youngsModulus)}, {"nu", jsonNumber(m.poissonsRatio)}};
    if (m.density) j["density"] = jsonNumber(*m.density);
    ordered_json users = ordered_json::array();
    for (std::size_t f = 0; f < af.materialOf.size(); ++f)
      if (af.materialOf[f] && &af.materials[*af.materialOf[f]] == &m)
        users.push_back(e.model.features[f].name);
    j["features"] = users;
    materials.push_back(j);
  }
  doc["materials"] = materials;
  ordered_json supports = ordered_json::array();
  for (const auto& s : af.supports) supports.push_back(entityJson(e, s.at));
  doc["supports"] = supports;
  ordered_json loads = ordered_json::array();
  for (const auto& l : af.loads) {
    ordered_json j = entityJson(e, l.at);
    if (l.kind == views::Load::Kind::Pressure)
      j["pressure"] = jsonNumber(l.pressure);
    else
      j["force"] = vec(l.force);
    loads.push_back(j);
  }
  doc["loads"] = loads;
}

}  // namespace

std::string jsonReport(const session::Evaluation& e, session::View view) {
  ordered_json doc;
  doc["file"] = e.source->path;
  doc["view"] = view == session::View::Design ? "design" : "analysis";
  doc["units"] = kernel::unitsName(e.model.units);
  ordered_json params = ordered_json::object();
  ordered_json features = ordered_json::array();
  if (e.placed) {
    for (const auto& p : e.model.params) params[p.name] = jsonNumber(p.value);
    for (std::uint32_t i = 0; i < e.model.features.size(); ++i)
      features.push_back(featureJson(e, kernel::FeatureId{i}, view));
  }
  doc["params"] = params;
  doc["features"] = features;
  if (view == session::View::Analysis && e.analysed) addAnalysisFeatures(e, doc);
  const auto& shape = view == session::View::Design ? e.design : e.analysisShape;
  if (shape) {
    doc["volume"] = jsonNumber(shape->volume());
    doc["area"] = jsonNumber(shape->area());
  }
  doc["diagnostics"] = diagnosticsJson(session::diagnosticsOf(e, view));
  return doc.dump(2) + "\n";
}

}  // namespace featc::cli
