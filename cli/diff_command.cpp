#include "cli/args.hpp"
#include "cli/commands.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "base/number.hpp"
#include "cli/json.hpp"
#include "session/difference.hpp"
#include "cli/report.hpp"
#include "kernel/expression.hpp"

namespace featc::cli {

namespace {

using kernel::Change;
using kernel::Classification;
using kernel::Dimension;
using nlohmann::ordered_json;

constexpr std::array<Change, 4> kChanges{Change::PersistentIdentical, Change::PersistentDifferent,
                                         Change::New, Change::Old};

// The rows of Tables 5.1 and 5.2, in the thesis's order.
const std::array<Classification, 8> kTableRows{{{true, true},
                                                {false, false},
                                                {false, true},
                                                {true, false},
                                                {std::nullopt, true},
                                                {std::nullopt, false},
                                                {true, std::nullopt},
                                                {false, std::nullopt}}};

struct DiffOptions {
  std::string original, modified;
  kernel::Alignment alignment = kernel::Alignment::Origin;
  bool json = false;
  std::optional<std::string> output;
};

DiffOptions parseDiffOptions(const std::vector<std::string>& args) {
  DiffOptions o;
  std::vector<std::string> files;
  ArgReader a(args, "featc diff");
  while (a.next()) {
    if (a.is("--json")) {
      o.json = true;
    } else if (a.is("-o")) {
      o.output = a.value();
      if (!o.output->ends_with(".vtu"))
        throw UsageError{"-o: the difference is written as .vtu, not '" + *o.output + "'"};
    } else if (a.is("--align")) {
      std::string v = a.value();
      if (v != "origin" && v != "centre") throw UsageError{"--align takes 'origin' or 'centre', not '" + v + "'"};
      o.alignment = v == "origin" ? kernel::Alignment::Origin : kernel::Alignment::Centre;
    } else {
      files.push_back(a.word());
    }
  }
  if (files.size() != 2)
    throw UsageError{"'featc diff' needs ORIGINAL and MODIFIED files, got " + std::to_string(files.size())};
  o.original = files[0];
  o.modified = files[1];
  return o;
}

std::string_view presence(const kernel::FeatureDifference& d) {
  if (d.original && d.modified) return d.unchanged ? "unchanged" : "changed";
  return d.modified ? "added" : "removed";
}

// The faces whose boundary nature differs between the models.
struct ChangedFaces {
  std::size_t count = 0;
  double area = 0;
};

ChangedFaces changedFaces(const kernel::FeatureDifference& d, const Classification& c) {
  return {d.count(Dimension::Face, c), d.total(Dimension::Face, c)};
}

const Classification kToBoundary{false, true};
const Classification kToNonBoundary{true, false};

std::string_view alignmentName(kernel::Alignment a) {
  return a == kernel::Alignment::Origin ? "origin" : "centre";
}

ordered_json facesJson(const ChangedFaces& faces) {
  return {{"count", faces.count}, {"area", jsonNumber(faces.area)}};
}

ordered_json featureJson(const kernel::FeatureDifference& d, double persistentAdditive) {
  ordered_json volume = ordered_json::object();
  for (Change c : kChanges) volume[std::string(kernel::changeName(c))] = jsonNumber(d.total(Dimension::Cell, c));
  ordered_json byClass = ordered_json::object();
  for (const Classification& c : kTableRows)
    byClass[kernel::classificationName(Dimension::Cell, c)] = jsonNumber(d.total(Dimension::Cell, c));
  return {{"name", d.name},
          {"status", presence(d)},
          {"volume", volume},
          {"volume_by_classification", byClass},
          {"persistent_identical_additive", jsonNumber(persistentAdditive)},
          {"faces",
           {{"modified_to_boundary", facesJson(changedFaces(d, kToBoundary))},
            {"modified_to_non_boundary", facesJson(changedFaces(d, kToNonBoundary))}}}};
}

std::string jsonDiff(const DiffOptions& o, const session::Evaluation& modified,
                     const kernel::DifferenceModel& difference,
                     const kernel::CombinedModel& combined) {
  ordered_json features = ordered_json::array();
  for (std::size_t i = 0; i < difference.features.size(); ++i)
    features.push_back(featureJson(difference.features[i], combined.persistentAdditive[i]));
  ordered_json doc = {
      {"original", o.original},
      {"modified", o.modified},
      {"units", kernel::unitsName(modified.model.units)},
      {"alignment", alignmentName(difference.alignment)},
      {"features", features},
      {"combined",
       {{"copycells", combined.copycells.size()},
        {"newcells", combined.newcells.size()},
        {"copy_volume", jsonNumber(combined.copyVolume)},
        {"new_volume", jsonNumber(combined.newVolume)}}}};
  return doc.dump(2) + "\n";
}

std::string textDiff(const DiffOptions& o, const session::Evaluation& modified,
                     const kernel::DifferenceModel& difference,
                     const kernel::CombinedModel& combined) {
  std::ostringstream t;
  t << "difference " << o.original << " -> " << o.modified << " (aligned on each feature's "
    << (difference.alignment == kernel::Alignment::Origin ? "local origin" : "centre")
    << "; volumes in " << kernel::unitsName(modified.model.units) << "^3)\n";
  t << std::left << std::setw(16) << "feature" << std::setw(11) << "status";
  for (Change c : kChanges) t << std::setw(22) << kernel::changeName(c);
  t << "\n";
  for (const auto& d : difference.features) {
    t << std::setw(16) << d.name << std::setw(11) << presence(d);
    for (Change c : kChanges) t << std::setw(22) << formatNumber(d.total(Dimension::Cell, c));
    t << "\n";
  }
  t << "faces that changed interpretation:\n";
  bool any = false;
  for (const auto& d : difference.features) {
    ChangedFaces toBoundary = changedFaces(d, kToBoundary);
    ChangedFaces toInner = changedFaces(d, kToNonBoundary);
    if (toBoundary.count + toInner.count == 0) continue;
    any = true;
    t << "  " << d.name << ": modified to boundary " << toBoundary.count << " (area "
      << formatNumber(toBoundary.area) << "), modified to non-boundary " << toInner.count
      << " (area " << formatNumber(toInner.area) << ")\n";
  }
  if (!any) t << "  none\n";
  t << "combined modified model: " << combined.copycells.size() << " copycells (volume "
    << formatNumber(combined.copyVolume) << "), " << combined.newcells.size()
    << " newcells (volume " << formatNumber(combined.newVolume) << ")\n";
  return t.str();
}

int diff(const DiffOptions& o, std::ostream& out, std::ostream& err) {
  auto d = session::differenceOf(readScriptArgument(o.original), readScriptArgument(o.modified), o.alignment);
  err << formatDiagnostics(d.diagnostics);
  if (d.problem) err << "featc: " << d.problem->message << "\n";
  if (!d.difference || !d.combined) {
    if (o.json) {
      ordered_json doc{{"original", o.original}, {"modified", o.modified}, {"diagnostics", diagnosticsJson(d.diagnostics)}};
      if (d.problem) doc["error"] = errorJson(d.problem->code, d.problem->message);
      out << doc.dump(2) << "\n";
    }
    return kExitScriptError;
  }
  out << (o.json ? jsonDiff(o, d.modified, *d.difference, *d.combined)
                 : textDiff(o, d.modified, *d.difference, *d.combined));
  if (o.output) {
    if (auto problem = session::writeDifferenceVtu(d, *o.output)) {
      err << "featc: " << *problem << "\n";
      return kExitScriptError;
    }
    if (!o.json) out << "wrote " << *o.output << "\n";
  }
  return kExitOk;
}

}  // namespace

int runDiff(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  return diff(parseDiffOptions(args), out, err);
}

}  // namespace featc::cli
