#include <algorithm>
#include <cstdio>
#include <sstream>

#include "base/number.hpp"
#include "cli/report.hpp"

namespace featc::cli {

namespace {

std::string formatValue(double v) { return formatNumber(v, 10); }

std::string formatPoint(const Vec3& p) {
  return "(" + formatValue(p[0]) + ", " + formatValue(p[1]) + ", " + formatValue(p[2]) + ")";
}

// Where the local axes point in the world, e.g. "+y -x +z"; "-" for none.
std::string formatRotation(const Rotation& r) {
  if (r == kIdentity) return "-";
  std::string text;
  for (int local = 0; local < 3; ++local)
    for (int world = 0; world < 3; ++world)
      if (r[world][local])
        text += std::string(local ? " " : "") + (r[world][local] > 0 ? "+" : "-") +
                "xyz"[world];
  return text;
}

// Columns padded to their widest cell.
std::string formatTable(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) {
      width.resize(std::max(width.size(), row.size()));
      width[c] = std::max(width[c], row[c].size());
    }
  std::ostringstream out;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c)
      line += c + 1 < row.size() ? row[c] + std::string(width[c] - row[c].size() + 2, ' ') : row[c];
    out << line << "\n";
  }
  return out.str();
}

std::string formatDims(const kernel::Feature& f) {
  std::string text;
  for (const auto& a : f.args) text += (text.empty() ? "" : " ") + a.name + "=" + formatValue(a.value);
  return text;
}

// The adjustments that change the dimension along local `axis`.
std::string formatDeltas(const views::AnalysisFeature& a, int axis) {
  std::string text;
  for (const auto& adj : a.adjustments) {
    if (kernel::localAxisOf(adj.face) == axis) text += std::string(adj.delta > 0 ? "+" : "") + formatValue(adj.delta);
  }
  return text;
}

std::string formatAnalysisDims(const kernel::Feature& f, const views::AnalysisFeature& a,
                               Values values) {
  if (values == Values::Design) return formatDims(f);
  auto adjusted = views::analysisDims(f, a);
  std::string text;
  for (std::size_t i = 0; i < f.args.size(); ++i) {
    const auto& arg = f.args[i];
    int axis = arg.name == "width" || arg.name == "radius" ? 0 : arg.name == "length" ? 1 : 2;
    std::string value = formatValue(adjusted[i].second);
    if (values == Values::Annotated) {
      std::string deltas = arg.name == "radius" ? "" : formatDeltas(a, axis);
      value = deltas.empty() ? formatValue(arg.value) : formatValue(arg.value) + deltas;
    } else if (adjusted[i].second == 0) {
      value = "0 (" + formatValue(arg.value) + " dropped)";
    }
    text += (text.empty() ? "" : " ") + arg.name + "=" + value;
  }
  return text;
}

// The statement text of a constraint, as the user wrote it.
std::string constraintText(const kernel::Constraint& c) {
  std::string_view line = c.range.file->lineText(c.range.begin.line);
  std::size_t from = c.range.begin.col - 1;
  std::size_t to = c.range.end.line == c.range.begin.line ? c.range.end.col : line.size();
  return std::string(line.substr(from, to - from));
}

std::string formatAdjustments(const session::Evaluation& e) {
  std::vector<std::vector<std::string>> rows{{"face", "delta", "because of", "at"}};
  for (std::uint32_t i = 0; i < e.model.features.size(); ++i)
    for (const auto& adj : e.analysis.features[i].adjustments) {
      const auto& c = e.model.constraint(adj.constraint);
      rows.push_back({e.model.features[i].name + "." + std::string(kernel::entityName(adj.face)),
                      std::string(adj.delta > 0 ? "+" : "") + formatValue(adj.delta) +
                          (adj.delta > 0 ? " extension" : " retraction"),
                      constraintText(c), formatLocation(c.range)});
    }
  if (rows.size() == 1) return "\nno adjustments\n";
  return "\nadjustments\n" + formatTable(rows);
}

std::string formatAbstraction(const kernel::Feature& f, const views::FeatureAbstraction& a) {
  std::string text(views::abstractionName(a.kind));
  if (a.kind == views::Abstraction::Plate) text += " (drop " + views::dimensionName(f, a.axis) + ")";
  if (a.kind == views::Abstraction::Beam) text += " (along " + views::dimensionName(f, a.axis) + ")";
  return text;
}

}  // namespace

std::string textReport(const session::Evaluation& e, session::View view, Values values) {
  std::ostringstream out;
  std::string units(kernel::unitsName(e.model.units));
  out << e.source->path << ": " << (view == session::View::Design ? "design" : "analysis") << " view, "
      << e.model.features.size() << " features, units " << units << "\n\n";
  std::vector<std::string> header{"feature", "kind", "nature", "origin", "axes"};
  if (view == session::View::Analysis) header.push_back("abstraction");
  header.push_back("dims");
  std::vector<std::vector<std::string>> rows{header};
  for (std::uint32_t i = 0; i < e.model.features.size(); ++i) {
    const auto& f = e.model.features[i];
    const auto& frame = e.placement.frames[i];
    std::vector<std::string> row{f.name, std::string(kernel::kindName(f.kind)),
                                 f.nature() == kernel::Nature::Additive ? "add" : "subtract",
                                 formatPoint(frame.origin), formatRotation(frame.rotation)};
    if (view == session::View::Analysis) row.push_back(formatAbstraction(f, e.abstraction.features[i]));
    row.push_back(view == session::View::Analysis && e.analysed
                      ? formatAnalysisDims(f, e.analysis.features[i], values)
                      : formatDims(f));
    rows.push_back(row);
  }
  out << formatTable(rows);
  if (view == session::View::Analysis && e.analysed) out << formatAdjustments(e);
  const auto& shape = view == session::View::Design ? e.design : e.analysisShape;
  if (shape)
    out << "\nvolume " << formatValue(shape->volume()) << " " << units << "^3, area "
        << formatValue(shape->area()) << " " << units << "^2\n";
  return out.str();
}

std::string joinedNames(const std::vector<std::string>& names) {
  if (names.empty()) return "(unnamed)";
  std::string text = names[0];
  for (std::size_t i = 1; i < names.size(); ++i) text += (i == 1 ? " = " : ", ") + names[i];
  return text;
}

bool selects(const std::vector<std::string>& names, const std::string& only) {
  if (only.empty()) return true;
  return std::any_of(names.begin(), names.end(), [&](const std::string& n) {
    std::string entity = n.substr(0, n.find('#'));
    return entity == only || entity.substr(0, entity.find('.')) == only;
  });
}

std::vector<std::string> entityNames(const kernel::Solid& shape) {
  std::vector<std::string> names;
  auto add = [&](const std::vector<std::string>& list) {
    for (const auto& n : list) names.push_back(n.substr(0, n.find('#')));
  };
  for (const auto& face : shape.faces()) add(face.names);
  for (const auto& edge : shape.namedEdges()) add(edge.names);
  for (const auto& point : shape.namedPoints()) add(point.names);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::string facesReport(const kernel::Solid& shape, session::View view, kernel::Units units,
                        const std::string& only) {
  std::string u(kernel::unitsName(units));
  std::vector<std::vector<std::string>> rows;
  for (const kernel::NamedFace& face : shape.faces()) {
    if (view == session::View::Analysis && face.names.empty()) continue;  // a plate's mid-surface
    if (!selects(face.names, only)) continue;
    rows.push_back({joinedNames(face.names), formatValue(face.area), formatPoint(face.centroid),
                    face.normal ? formatPoint(*face.normal) : "curved"});
  }
  std::sort(rows.begin(), rows.end());
  rows.insert(rows.begin(), {"face", "area (" + u + "^2)", "centroid", "normal"});
  std::string report = view == session::View::Design ? "\nfaces of the design view\n"
                                                     : "\nfaces of the analysis view's solids\n";
  report += rows.size() > 1 ? formatTable(rows) : "none\n";
  if (view == session::View::Design) return report;
  rows.clear();
  for (const kernel::NamedEdge& edge : shape.namedEdges())
    if (selects(edge.names, only))
      rows.push_back({joinedNames(edge.names), formatValue(edge.length), formatPoint(edge.start), formatPoint(edge.end)});
  std::sort(rows.begin(), rows.end());
  rows.insert(rows.begin(), {"edge", "length (" + u + ")", "from", "to"});
  report += "\nedges of the analysis view's plates\n" + (rows.size() > 1 ? formatTable(rows) : "none\n");
  rows.clear();
  for (const kernel::NamedPoint& point : shape.namedPoints())
    if (selects(point.names, only))
      rows.push_back({joinedNames(point.names), formatPoint(point.point)});
  std::sort(rows.begin(), rows.end());
  rows.insert(rows.begin(), {"end point", "at"});
  return report + "\nend points of the analysis view's beams\n" + (rows.size() > 1 ? formatTable(rows) : "none\n");
}

}  // namespace featc::cli
