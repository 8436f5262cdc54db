#include <cstdio>
#include <sstream>

#include "cli/report.hpp"

namespace featc::cli {

namespace {

std::string formatValue(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v == 0 ? 0.0 : v);
  return buffer;
}

std::string formatPoint(const kernel::Vec3& p) {
  return "(" + formatValue(p[0]) + ", " + formatValue(p[1]) + ", " + formatValue(p[2]) + ")";
}

// Where the local axes point in the world, e.g. "+y -x +z"; "-" for none.
std::string formatRotation(const kernel::Rotation& r) {
  if (r == kernel::kIdentity) return "-";
  std::string text;
  for (int local = 0; local < 3; ++local)
    for (int world = 0; world < 3; ++world)
      if (r[world][local])
        text += std::string(local ? " " : "") + (r[world][local] > 0 ? "+" : "-") +
                "xyz"[world];
  return text;
}

std::string formatDims(const kernel::Feature& f) {
  std::string text;
  for (const auto& a : f.args) text += (text.empty() ? "" : " ") + a.name + "=" + formatValue(a.value);
  return text;
}

std::string formatAbstraction(const kernel::Feature& f, const views::FeatureAbstraction& a) {
  std::string text(views::abstractionName(a.kind));
  if (a.kind == views::Abstraction::Plate) text += " (drop " + views::dimensionName(f, a.axis) + ")";
  if (a.kind == views::Abstraction::Beam) text += " (along " + views::dimensionName(f, a.axis) + ")";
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

}  // namespace

std::string textReport(const Evaluation& e, View view) {
  std::ostringstream out;
  std::string units(kernel::unitsName(e.model.units));
  out << e.source->path << ": " << (view == View::Design ? "design" : "analysis") << " view, "
      << e.model.features.size() << " features, units " << units << "\n\n";
  std::vector<std::string> header{"feature", "kind", "nature", "origin", "axes"};
  if (view == View::Analysis) header.push_back("abstraction");
  header.push_back("dims");
  std::vector<std::vector<std::string>> rows{header};
  for (std::uint32_t i = 0; i < e.model.features.size(); ++i) {
    const auto& f = e.model.features[i];
    const auto& frame = e.placement.frames[i];
    std::vector<std::string> row{f.name, std::string(kernel::kindName(f.kind)),
                                 f.nature() == kernel::Nature::Additive ? "add" : "subtract",
                                 formatPoint(frame.origin), formatRotation(frame.rotation)};
    if (view == View::Analysis) row.push_back(formatAbstraction(f, e.abstraction.features[i]));
    row.push_back(formatDims(f));
    rows.push_back(row);
  }
  out << formatTable(rows);
  if (e.design)
    out << "\nvolume " << formatValue(e.design->volume()) << " " << units << "^3, area "
        << formatValue(e.design->area()) << " " << units << "^2\n";
  return out.str();
}

std::string formatDiagnostics(const Diagnostics& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics.all()) text += formatDiagnostic(d);
  return text;
}

}  // namespace featc::cli
