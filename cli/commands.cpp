#include "cli/commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "session/evaluation.hpp"
#include "session/solving.hpp"
#include "cli/args.hpp"
#include "cli/json.hpp"
#include "cli/repl.hpp"
#include "cli/report.hpp"
#include "grammar/parse.hpp"

namespace featc::cli {

namespace {

long long integerArg(const std::string& flag, const std::string& text, long long lo, long long hi) {
  char* end = nullptr;
  errno = 0;
  long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < lo || v > hi)
    throw UsageError{flag + " takes an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
                         ", not '" + text + "'"};
  return v;
}

double positiveArg(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v > 0) || !std::isfinite(v))
    throw UsageError{flag + " takes a positive number, not '" + text + "'"};
  return v;
}


// Each command's usage, printed by `featc COMMAND --help`; all of them by `featc --help`.
const std::vector<std::pair<std::string, std::string>> kUsages{
    {"check", "featc check FILE\n"},
    {"run",
     "featc run FILE [--view design|analysis] [--json | --faces] [--set NAME=VALUE ...]\n"
     "                      [-o OUT.step|OUT.stl|OUT.brep]\n"
     "                      [--mesh [--solve] [-o OUT.inp] [-o OUT.vtu]]   (with --view analysis)\n"},
    {"mesh",
     "featc mesh FILE [--view design|analysis] [--nodes N | --size H] [--iterations K]\n"
     "                       [--seed S] [--uniform] [--from OLD.feat | --full]\n"
     "                       -o OUT.msh|OUT.vtu|OUT.mesh [--report OUT.svg] [--json]\n"},
    {"diff", "featc diff ORIGINAL.feat MODIFIED.feat [--align origin|centre] [--json] [-o DIFF.vtu]\n"},
    {"repl", "featc repl FILE\n"},
};

std::string usage() {
  std::string text;
  for (const auto& [command, line] : kUsages) text += (text.empty() ? "usage: " : "       ") + line;
  return text + "       featc --help | --version | COMMAND --help\n";
}

const std::string* usageOf(const std::string& command) {
  for (const auto& [name, line] : kUsages)
    if (name == command) return &line;
  return nullptr;
}

bool asksForHelp(const std::vector<std::string>& args) {
  return std::any_of(args.begin() + 1, args.end(), [](const std::string& a) { return a == "--help" || a == "-h"; });
}

struct Options {
  std::string command;
  std::string file;
  session::View view = session::View::Design;
  bool json = false;
  bool faces = false;             // --faces: the view's named faces (and plates' edges, beams' ends)
  std::vector<std::string> sets;  // NAME=VALUE, as given
  std::vector<std::string> outputs;  // -o OUT.step|.stl|.brep, each written
  bool mesh = false;                  // --mesh: the analysis view's CalculiX deck
  SolveArgs solve;                    // --solve, -o OUT.inp, -o OUT.vtu
};

bool hasExtension(const std::string& path, const char* extension) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == extension;
}

Options parseOptions(const std::vector<std::string>& args) {
  Options o;
  o.command = args.at(0);
  bool isRun = o.command == "run";
  ArgReader a(args, "featc " + o.command, 1);
  while (a.next()) {
    if (isRun && a.is("--view")) {
      o.view = viewNamed(a.value());
    } else if (isRun && a.is("--json")) {
      o.json = true;
    } else if (isRun && a.is("--faces")) {
      o.faces = true;
    } else if (isRun && a.is("--set")) {
      o.sets.push_back(a.value());
    } else if (isRun && a.is("-o")) {
      std::string path = a.value();
      std::optional<std::string>& solveOutput = hasExtension(path, ".inp") ? o.solve.deck : o.solve.vtu;
      if (!hasExtension(path, ".inp") && !hasExtension(path, ".vtu")) {
        o.outputs.push_back(path);
      } else if (solveOutput) {
        throw UsageError{"-o " + path + ": a second " + (hasExtension(path, ".inp") ? "deck" : "results VTU") +
                         " (the first is '" + *solveOutput + "')"};
      } else {
        solveOutput = path;
      }
    } else if (isRun && a.is("--mesh")) {
      o.mesh = true;
    } else if (isRun && a.is("--solve")) {
      o.solve.solve = true;
    } else {
      a.file(o.file);
    }
  }
  if (o.file.empty()) throw UsageError{"'featc " + o.command + "' needs a FILE"};
  o.solve.json = o.json;
  if ((o.solve.solve || o.solve.deck || o.solve.vtu) && !o.mesh)
    throw UsageError{"--solve, -o OUT.inp and -o OUT.vtu go with --mesh"};
  if (o.solve.vtu && !o.solve.solve) throw UsageError{"-o OUT.vtu holds results: it needs --solve"};
  if (o.mesh && o.view != session::View::Analysis) throw UsageError{"--mesh meshes the analysis view: add --view analysis"};
  if (o.faces && o.json) throw UsageError{"--faces is for the text report: --json lists each feature's faces"};
  return o;
}

// --set NAME=VALUE: VALUE is an expression, NAME a parameter or FEATURE.ARG
// of the script.
std::vector<kernel::Override> parseOverrides(const std::vector<std::string>& sets,
                                                  const grammar::Script& script,
                                                  std::ostream& err) {
  std::vector<kernel::Override> overrides;
  for (const auto& set : sets) {
    auto eq = set.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError{"--set takes NAME=VALUE, not '" + set + "'"};
    std::string name = set.substr(0, eq);
    if (!kernel::findOverrideTarget(script, name))
      throw UsageError{"--set: the script has no parameter or feature argument '" + name + "'"};
    auto source = std::make_shared<const SourceFile>(SourceFile{"--set " + name, set.substr(eq + 1)});
    auto parsed = grammar::parseExpression(source);
    if (parsed.diagnostics.hasErrors()) {
      err << formatDiagnostics(parsed.diagnostics);
      throw UsageError{"--set " + name + ": the value is not an expression"};
    }
    overrides.push_back({name, parsed.expr});
  }
  return overrides;
}

int check(const Options& o, std::ostream& out, std::ostream& err) {
  auto source = readScriptArgument(o.file);
  auto e = session::evaluateScript(source, {.overrides = {}, .buildGeometry = false});
  Diagnostics diagnostics = session::diagnosticsOf(e, session::View::Analysis);
  if (e.analysed) {
    diagnostics.appendAsWarnings(session::missingForSolve(e), "for --solve: ");
    diagnostics.sortByLocation();
  }
  err << formatDiagnostics(diagnostics);
  if (diagnostics.hasErrors()) return kExitScriptError;
  out << o.file << ": ok, " << e.model.features.size() << " features, "
      << e.model.constraints.size() << " constraints\n";
  return kExitOk;
}

int run(const Options& o, std::ostream& out, std::ostream& err) {
  auto source = readScriptArgument(o.file);
  for (const std::string& output : o.outputs)
    if (!kernel::exportFormatFor(output))
      throw UsageError{"-o: unknown format of '" + output + "' (use .step, .stl or .brep)"};
  // Checked against the parsed script before anything else, so that a
  // misspelt --set is a usage error, not a script error.
  auto overrides = parseOverrides(o.sets, grammar::parseScript(source).script, err);
  auto e = session::evaluateScript(source, {.overrides = overrides, .buildGeometry = false});
  if (o.view == session::View::Design ? e.placed : e.analysed) session::viewShape(e, o.view);
  Diagnostics diagnostics = session::diagnosticsOf(e, o.view);
  // With --mesh the document is printed once the mesh (and results) are there.
  if (!o.json)
    err << formatDiagnostics(diagnostics);
  else if (!o.mesh || diagnostics.hasErrors())
    out << jsonReport(e, o.view);
  if (diagnostics.hasErrors()) return kExitScriptError;
  if (!o.json) out << textReport(e, o.view);
  const auto& shape = o.view == session::View::Design ? e.design : e.analysisShape;
  if (o.faces && shape) out << facesReport(*shape, o.view, e.model.units);
  for (const std::string& output : o.outputs) {
    if (auto omitted = session::exportOmissions(e, o.view, output)) err << "featc: warning: " << *omitted << "\n";
    if (auto problem = session::exportView(e, o.view, output)) {
      err << "featc: " << *problem << "\n";
      return kExitScriptError;
    }
    if (!o.json) out << "wrote " << output << "\n";
  }
  if (o.mesh) return meshAnalysisAndSolve(e, o.solve, out, err);
  return kExitOk;
}

}  // namespace

bool readMeshFlag(ArgReader& args, session::MeshRequest& request) {
  std::string flag = args.current();
  if (flag == "--nodes") {
    request.nodes = static_cast<std::size_t>(integerArg(flag, args.value(), 8, 100000000));
  } else if (flag == "--size") {
    request.size = positiveArg(flag, args.value());
  } else if (flag == "--iterations") {
    request.iterations = static_cast<int>(integerArg(flag, args.value(), 0, 1000));
  } else if (flag == "--seed") {
    request.seed = static_cast<std::uint32_t>(integerArg(flag, args.value(), 0, 4294967295LL));
  } else if (flag == "--graded" || flag == "--uniform") {
    request.graded = flag == "--graded";
  } else {
    return false;
  }
  if (request.nodes && request.size) throw UsageError{"--nodes and --size exclude each other"};
  return true;
}

session::View viewNamed(const std::string& name) {
  if (name != "design" && name != "analysis")
    throw UsageError{"--view takes 'design' or 'analysis', not '" + name + "'"};
  return name == "design" ? session::View::Design : session::View::Analysis;
}

std::shared_ptr<const SourceFile> readScriptArgument(const std::string& path) {
  std::string error;
  auto source = session::readScriptFile(path, error);
  if (!source) throw UsageError{error};
  return *source;
}

int runFeatc(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    err << usage();
    return kExitUsage;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    out << usage();
    return kExitOk;
  }
  if (args[0] == "--version") {
    out << "featc " FEATC_VERSION "\n";
    return kExitOk;
  }
  const std::string* commandUsage = usageOf(args[0]);
  if (commandUsage && asksForHelp(args)) {
    out << "usage: " << *commandUsage;
    return kExitOk;
  }
  try {
    if (!commandUsage) throw UsageError{"unknown command '" + args[0] + "'"};
    if (args[0] == "mesh") return runMesh({args.begin() + 1, args.end()}, out, err);
    if (args[0] == "diff") return runDiff({args.begin() + 1, args.end()}, out, err);
    if (args[0] == "repl") {
      if (args.size() != 2) throw UsageError{"'featc repl' takes one FILE"};
      return runRepl(args[1], std::cin, out, err, ::isatty(STDIN_FILENO) != 0);
    }
    Options o = parseOptions(args);
    return o.command == "check" ? check(o, out, err) : run(o, out, err);
  } catch (const UsageError& e) {
    // One line and where to look, not the whole usage text.
    err << "featc: " << e.message << "\n"
        << "Try 'featc " << (commandUsage ? args[0] + " " : std::string()) << "--help'.\n";
    if (std::find(args.begin(), args.end(), "--json") != args.end())
      out << nlohmann::ordered_json{{"error", errorJson("usage", e.message)}}.dump(2) << "\n";
    return kExitUsage;
  }
}

}  // namespace featc::cli
