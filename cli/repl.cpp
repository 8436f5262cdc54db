#include "cli/repl.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

#include "base/number.hpp"
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/mesh_report.hpp"
#include "cli/report.hpp"
#include "cli/terminal_reader.hpp"
#include "grammar/parse.hpp"
#include "kernel/expression.hpp"

namespace featc::cli {

namespace {

constexpr const char* kHelp =
    "commands:\n"
    "  show design|analysis [--values adjusted|annotated|design] [--json]\n"
    "  show design|analysis --faces [NAME]      the view's named faces (plates' edges, beams' ends),\n"
    "                                           or those of one feature or entity (Tab completes)\n"
    "  params                                   the model parameters and their values\n"
    "  set NAME = EXPR                          edit a model parameter\n"
    "  set FEATURE.ARG = EXPR                   edit a feature argument\n"
    "  set analysis FEATURE.ARG = VALUE [via NAME]\n"
    "                                           make an analysis value VALUE\n"
    "  undo | redo                              step through the edits\n"
    "  changes                                  what the edits changed in both views\n"
    "  save [--force] [FILE]                    write the edits into the script (or FILE)\n"
    "  reload                                   read the script again, re-applying the edits\n"
    "  export FILE [--view design|analysis]     write STEP, STL or BREP\n"
    "  mesh [--view design|analysis] [--nodes N | --size H] [--iterations K] [--seed S] [--uniform] [-o OUT]\n"
    "                                           mesh a view; after that every edit remeshes\n"
    "  help | quit | quit!                      quit! discards unsaved edits\n";

constexpr const char* kMeshUsage =
    "mesh [--view design|analysis] [--nodes N | --size H] [--iterations K] [--seed S] [--uniform] [-o OUT]";

std::string trim(std::string_view text) {
  auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  auto last = text.find_last_not_of(" \t\r");
  return std::string(text.substr(first, last - first + 1));
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> result;
  for (std::string w; in >> w;) result.push_back(w);
  return result;
}

struct CommandError {
  std::string message;
};

// What a command line asks of the session's loop.
enum class Next {
  Continue,
  Quit,            // quit, or the end of the input: not with unsaved edits
  QuitDiscarding,  // quit!: unsaved edits are dropped
};

class Repl {
 public:
  Repl(session::Session& session, std::ostream& out, std::ostream& err)
      : session_(session), out_(out), err_(err) {}

  // On a terminal VTM's iterations are drawn on one line of standard error
  // while a mesh or remesh runs, as featc mesh draws them; the line is
  // ended when the command is done.
  void drawProgressOnTerminal() {
    session_.setProgress([this](const mesh::IterationStats& stats) {
      drawProgress(stats);
      progressDrawn_ = true;
    });
  }

  // Runs one command line; an error is printed and the session goes on.
  Next run(const std::string& line) {
    try {
      return execute(line);
    } catch (const CommandError& e) {
      err_ << "error: " << e.message << (e.message.ends_with('\n') ? "" : "\n");
    } catch (const std::exception& e) {
      err_ << "error: " << e.what() << "\n";
    }
    failed_ = true;
    return Next::Continue;
  }

  bool failed() const { return failed_; }

  // What completes the word typed after `before`: a command, a view, a file
  // name, or a name `set` edits (in expressions too).
  std::optional<std::vector<std::string>> completions(const std::string& before) {
    auto w = words(before);
    if (w.empty()) return commandNames();
    if (w.back() == "--view") return std::vector<std::string>{"design", "analysis"};
    if (w[0] == "save" || w[0] == "export" || w.back() == "-o") return std::nullopt;
    if (w[0] == "show" && w.size() == 1) return std::vector<std::string>{"design", "analysis"};
    if (w[0] == "show" && w.back() == "--faces") return faceNames(w[1]);
    std::vector<std::string> names = session_.editTargets();
    if (w[0] == "set" && w.size() == 1) names.insert(names.begin(), "analysis");
    return names;
  }

 private:
  using Command = void (Repl::*)(const std::string&, const std::vector<std::string>&);

  static const std::map<std::string, Command>& commands() {
    static const std::map<std::string, Command> table{
        {"show", &Repl::show},       {"params", &Repl::params},   {"set", &Repl::set},
        {"undo", &Repl::undo},       {"redo", &Repl::redo},       {"changes", &Repl::changes},
        {"save", &Repl::save},       {"reload", &Repl::reload},   {"export", &Repl::exportTo},
        {"mesh", &Repl::mesh},       {"help", &Repl::help}};
    return table;
  }

  static std::vector<std::string> commandNames() {
    std::vector<std::string> names{"quit", "quit!", "exit"};
    for (const auto& [name, command] : commands()) names.push_back(name);
    return names;
  }

  Next execute(const std::string& line) {
    auto w = words(line);
    if (w.empty() || w[0][0] == '#') return Next::Continue;
    const std::string& command = w[0];
    if (command == "quit" || command == "exit") return Next::Quit;
    if (command == "quit!") return Next::QuitDiscarding;
    auto it = commands().find(command);
    if (it == commands().end()) throw CommandError{"unknown command '" + command + "' (try 'help')"};
    (this->*it->second)(line, w);
    return Next::Continue;
  }

  // A view the current state cannot derive (a script with errors) is
  // refused with those errors.
  void requireView(session::View view) const {
    if (session_.hasView(view)) return;
    throw CommandError{std::string("the ") + (view == session::View::Design ? "design" : "analysis") +
                       " view cannot be derived; the script's errors:\n" +
                       formatDiagnostics(session::diagnosticsOf(session_.current(), view))};
  }

  // The names `show VIEW --faces` takes, from the view's shape (built for
  // it when the view can be derived).
  std::vector<std::string> faceNames(const std::string& name) {
    session::View view = name == "analysis" ? session::View::Analysis : session::View::Design;
    if (!session_.hasView(view)) return {};
    const session::Evaluation& e = session_.withShape(view);
    const auto& shape = view == session::View::Analysis ? e.analysisShape : e.design;
    return shape ? entityNames(*shape) : std::vector<std::string>{};
  }

  void show(const std::string&, const std::vector<std::string>& w) {
    if (w.size() < 2 || (w[1] != "design" && w[1] != "analysis"))
      throw CommandError{"show design|analysis [--values adjusted|annotated|design] [--json]"};
    session::View view = w[1] == "design" ? session::View::Design : session::View::Analysis;
    Values values = Values::Adjusted;
    bool json = false;
    std::optional<std::string> faces;
    for (std::size_t i = 2; i < w.size(); ++i) {
      if (w[i] == "--faces") {
        faces = i + 1 < w.size() && w[i + 1].rfind("--", 0) != 0 ? w[++i] : "";
      } else if (w[i] == "--json") {
        json = true;
      } else if (w[i] == "--values" && i + 1 < w.size()) {
        static const std::map<std::string, Values> names{
            {"adjusted", Values::Adjusted}, {"annotated", Values::Annotated}, {"design", Values::Design}};
        auto it = names.find(w[++i]);
        if (it == names.end()) throw CommandError{"--values takes adjusted, annotated or design"};
        values = it->second;
      } else {
        throw CommandError{"unknown option '" + w[i] + "' for show"};
      }
    }
    requireView(view);
    const session::Evaluation& e = session_.withShape(view);
    if (faces) {
      if (json) throw CommandError{"--faces is for the text report: --json lists each feature's faces"};
      const auto& shape = view == session::View::Design ? e.design : e.analysisShape;
      if (!shape) throw CommandError{"the view's geometry could not be built"};
      if (!faces->empty() && !selects(entityNames(*shape), *faces))
        throw CommandError{"no face, edge or end point of the " + w[1] + " view is named '" + *faces + "'"};
      out_ << facesReport(*shape, view, e.model.units, *faces);
      return;
    }
    out_ << (json ? jsonReport(e, view) : textReport(e, view, values));
  }


  // Values with the digits an edit keeps (session/session.cpp), so that a
  // solved value reads as it is saved.
  void params(const std::string&, const std::vector<std::string>&) {
    requireView(session::View::Design);
    for (const auto& p : session_.current().model.params)
      out_ << p.name << " = " << formatNumber(p.value, session::kEditDigits) << "\n";
  }

  void set(const std::string& line, const std::vector<std::string>& w) {
    std::string rest = trim(line.substr(line.find("set") + 3));
    bool analysis = w.size() > 1 && w[1] == "analysis";
    if (analysis) rest = trim(rest.substr(std::string("analysis").size()));
    auto eq = rest.find('=');
    if (eq == std::string::npos || trim(rest.substr(0, eq)).empty())
      throw CommandError{analysis ? "set analysis FEATURE.ARG = VALUE [via NAME]"
                                  : "set NAME = EXPR, or set FEATURE.ARG = EXPR"};
    std::string target = trim(rest.substr(0, eq));
    std::string value = trim(rest.substr(eq + 1));
    bool hadErrors = !session_.loaded();
    if (analysis) {
      setAnalysis(target, value);
    } else {
      session::EditOutcome outcome = session_.setDesign(target, value);
      if (!outcome.applied) throw CommandError{rejectionText(outcome)};
      out_ << target << " = " << value << "\n";
      if (!session_.loaded()) err_ << "the script still has errors:\n" << formatDiagnostics(outcome.diagnostics);
      else if (hadErrors) out_ << "the script has no errors now\n";
    }
    remeshAfterEdit();
  }

  void setAnalysis(const std::string& target, std::string value) {
    std::optional<std::string> via;
    auto words = featc::cli::words(value);
    if (words.size() >= 2 && words[words.size() - 2] == "via") {
      // The value is what comes before the word "via" that precedes the
      // last word: a name may hold "via" too (`via via_h`).
      via = words.back();
      std::string before = trim(value.substr(0, value.rfind(*via)));
      value = trim(before.substr(0, before.size() - std::string("via").size()));
    }
    auto source = std::make_shared<const SourceFile>(SourceFile{"set analysis " + target, value});
    auto parsed = grammar::parseExpression(source);
    if (parsed.diagnostics.hasErrors()) throw CommandError{formatDiagnostics(parsed.diagnostics)};
    Diagnostics diagnostics;
    auto number = kernel::evaluate(session_.current().model, *parsed.expr, diagnostics);
    if (!number) throw CommandError{formatDiagnostics(diagnostics)};
    session::EditOutcome outcome = session_.setAnalysis(target, *number, via);
    if (!outcome.applied) throw CommandError{rejectionText(outcome)};
    out_ << analysisEditText(target, *number, *outcome.solution) << "\n";
  }

  void undo(const std::string&, const std::vector<std::string>&) {
    auto steps = session_.undo();
    if (!steps) throw CommandError{"nothing to undo"};
    out_ << "undone: " << stepsText(*steps, /*undone=*/true) << "\n";
    remeshAfterEdit();
  }

  void redo(const std::string&, const std::vector<std::string>&) {
    auto steps = session_.redo();
    if (!steps) throw CommandError{"nothing to redo"};
    out_ << "redone: " << stepsText(*steps, /*undone=*/false) << "\n";
    remeshAfterEdit();
  }

  void changes(const std::string&, const std::vector<std::string>&) { out_ << changesText(session_.changes()); }

  void save(const std::string&, const std::vector<std::string>& w) {
    std::optional<std::string> path;
    bool force = false;
    for (std::size_t i = 1; i < w.size(); ++i) {
      if (w[i] == "--force") force = true;
      else if (!path) path = w[i];
      else throw CommandError{"save [--force] [FILE]"};
    }
    session::SaveOutcome outcome = session_.save(path, force);
    if (outcome.conflict) throw CommandError{conflictText(*outcome.conflict)};
    if (outcome.problem) throw CommandError{*outcome.problem};
    out_ << "saved " << path.value_or(session_.current().source->path) << "\n";
  }

  void reload(const std::string&, const std::vector<std::string>& w) {
    if (w.size() != 1) throw CommandError{"reload takes no arguments"};
    session::ReloadOutcome outcome = session_.reload();
    if (!outcome.reloaded) throw CommandError{rejectionText({false, outcome.problem, outcome.diagnostics, {}})};
    err_ << formatDiagnostics(outcome.diagnostics);
    out_ << reloadText(session_.current().source->path, outcome);
    remeshAfterEdit();
  }

  void exportTo(const std::string&, const std::vector<std::string>& w) {
    if (w.size() != 2 && !(w.size() == 4 && w[2] == "--view"))
      throw CommandError{"export FILE [--view design|analysis]"};
    session::View view = session::View::Design;
    try {
      if (w.size() == 4) view = viewNamed(w[3]);
    } catch (const UsageError& e) {
      throw CommandError{e.message};
    }
    requireView(view);
    if (auto problem = session::exportView(session_.withShape(view), view, w[1])) throw CommandError{*problem};
    if (auto omitted = session::exportOmissions(session_.current(), view, w[1])) out_ << "warning: " << *omitted << "\n";
    out_ << "wrote " << w[1] << "\n";
  }

  void mesh(const std::string&, const std::vector<std::string>& w) {
    session::MeshRequest request;
    std::optional<std::string> output;
    session::View view = session::View::Design;
    ArgReader args(w, "mesh", 1);
    try {
      while (args.next()) {
        if (readMeshFlag(args, request)) continue;
        if (!args.hasValue() || (!args.is("--view") && !args.is("-o"))) throw CommandError{kMeshUsage};
        if (args.is("--view")) view = viewNamed(args.value());
        else output = args.value();
      }
    } catch (const UsageError& e) {
      throw CommandError{e.message};
    }
    session::MeshOutcome outcome = session_.meshCurrent(request, output, view);
    endProgressLine();
    std::string text = meshOutcomeText(outcome, session_.current().source->path);
    if (!outcome.applied) throw CommandError{text};
    out_ << text;
  }

  // Once a mesh exists every edit remeshes it (thesis chapter 6).
  void remeshAfterEdit() {
    if (!session_.hasMesh()) return;
    session::MeshOutcome outcome = session_.remeshCurrent();
    endProgressLine();
    std::string text = meshOutcomeText(outcome, session_.current().source->path);
    if (!outcome.applied) throw CommandError{text};
    out_ << text;
  }

  void endProgressLine() {
    if (progressDrawn_) std::fputs("\n", stderr);
    progressDrawn_ = false;
  }

  void help(const std::string&, const std::vector<std::string>&) { out_ << kHelp; }

  session::Session& session_;
  std::ostream& out_;
  std::ostream& err_;
  bool progressDrawn_ = false;
  bool failed_ = false;
};

std::string unsavedEditsText(const std::string& script) {
  return "the edits are not saved: 'save' writes them into " + script + ", 'quit!' discards them";
}

// From a stream, a quit (or the end of the input) with unsaved edits fails,
// the script untouched: nothing a script of commands did is dropped
// unnoticed. A script of commands that failed somewhere fails as a whole,
// once all of it ran.
int runFromStream(Repl& repl, const session::Session& session, std::istream& in, std::ostream& out,
                  std::ostream& err) {
  Next next = Next::Continue;
  // Flushed after every command: a program driving the session through a
  // pipe gets each answer before it sends the next command.
  for (std::string line; next == Next::Continue && std::getline(in, line); out.flush()) next = repl.run(line);
  if (next != Next::QuitDiscarding && session.hasUnsavedEdits()) {
    err << "error: " << unsavedEditsText(session.current().source->path) << "\n";
    return kExitScriptError;
  }
  return repl.failed() ? kExitScriptError : kExitOk;
}

// At a terminal Ctrl-D is a quit, which asks before it drops unsaved edits;
// Ctrl-C cancels the line being typed, or the mesh being made. The person
// saw each error as it came: the exit code is 0.
int runAtTerminal(Repl& repl, session::Session& session, std::ostream& out, std::ostream& err) {
  TerminalReader reader(historyFile(), [&repl](const std::string& before) { return repl.completions(before); });
  if (reader.historyProblem()) err << "warning: " << *reader.historyProblem() << "\n";
  session.setInterruption(&TerminalReader::interrupted);
  out << "featc repl on " << session.current().source->path << " ('help' lists the commands)\n";
  for (std::string line;;) {
    out.flush();
    TerminalReader::Read read = reader.next("featc> ", line);
    if (read == TerminalReader::Read::Cancelled) continue;
    if (read == TerminalReader::Read::End) out << "\n";
    Next next = read == TerminalReader::Read::End ? Next::Quit : repl.run(line);
    if (next == Next::QuitDiscarding) break;
    if (next == Next::Quit &&
        (!session.hasUnsavedEdits() || reader.confirm("the edits are not saved; quit anyway?")))
      break;
  }
  return kExitOk;
}

}  // namespace

std::string rejectionText(const session::EditOutcome& outcome) {
  if (outcome.diagnostics.all().empty()) return outcome.problem;
  return outcome.problem + (outcome.problem.empty() ? "" : "\n") + formatDiagnostics(outcome.diagnostics);
}

std::string analysisEditText(const std::string& target, double value, const session::AnalysisSolution& solution) {
  return "analysis " + target + " = " + formatNumber(value) + " by " + solution.designTarget + " = " +
         formatNumber(solution.designValue, session::kEditDigits) + " (" + (solution.exact ? "exact" : "nlopt") +
         ", " + std::to_string(solution.evaluations) + " derivations)";
}

namespace {

std::string analysisValueText(const session::AnalysisValue& v) {
  return formatNumber(v.value, session::kEditDigits) + (v.dropped ? " (dropped)" : "");
}

}  // namespace

std::string changesText(const std::vector<session::Change>& changes) {
  std::string text;
  for (const auto& c : changes) {
    std::string design =
        formatNumber(c.designBefore, session::kEditDigits) + " -> " + formatNumber(c.designAfter, session::kEditDigits);
    if (c.parameter) {
      text += "  param " + c.name + ": " + design + "\n";
      continue;
    }
    text += "  " + c.name + ": design " + design;
    if (c.analysisBefore && c.analysisAfter)
      text += ", analysis " + analysisValueText(*c.analysisBefore) + " -> " + analysisValueText(*c.analysisAfter);
    text += "\n";
  }
  return text.empty() ? "no changes\n" : text;
}

namespace {

// A line of a conflict, quoted, or where a text ends before it.
std::string conflictLine(const std::optional<std::string>& line) {
  return line ? "'" + *line + "'" : "the end of the file";
}

}  // namespace

std::string conflictText(const session::SaveConflict& conflict) {
  return "'" + conflict.path + "' was changed by another editor since the REPL read it (line " +
         std::to_string(conflict.line) + ": " + conflictLine(conflict.diskLine) + " on disk, " +
         conflictLine(conflict.readLine) + " when read); nothing was written. 'save --force' overwrites that "
         "change, 'reload' reads it and re-applies this session's edits, 'save FILE' writes elsewhere";
}

std::string reloadText(const std::string& script, const session::ReloadOutcome& outcome) {
  std::string text = "reloaded " + script;
  for (std::size_t i = 0; i < outcome.reapplied.size(); ++i)
    text += (i == 0 ? "; re-applied " : ", ") + outcome.reapplied[i];
  text += "\n";
  using Reason = session::UnappliedEdit::Reason;
  for (const auto& edit : outcome.unapplied) {
    text += "not re-applied: " + edit.target + " = " + edit.expression + " (";
    switch (edit.reason) {
      case Reason::Gone: text += "the script has no '" + edit.target + "' now)\n"; break;
      case Reason::ChangedOnDisk: text += "the other editor made it " + edit.now + ")\n"; break;
      case Reason::Errors: text += "it gives the errors below)\n" + formatDiagnostics(edit.diagnostics); break;
    }
  }
  return text;
}

std::string stepsText(const std::vector<session::Step>& steps, bool undone) {
  std::string text;
  for (const auto& step : steps) {
    std::string edit = step.target + " = " + (undone ? step.from : step.to);
    std::string other = undone ? "now " + step.to : "was " + step.from;
    text += (text.empty() ? "" : "; ") + edit + " (" + other + ")";
  }
  return text;
}

namespace {

// After a remesh: what it reused, or that the view moved to the other
// mesher; the mesh's size and quality, and the last full mesh's time.
std::string remeshReport(const session::MeshOutcome& o) {
  std::ostringstream message;
  message.precision(4);
  const mesh::RemeshStats& remesh = o.tets ? o.tets->remesh : o.mixed->remesh;
  double seconds = o.tets ? o.tets->stats.seconds : o.mixed->stats.seconds;
  if (o.remeshed) message << remeshSummary(remesh);
  else
    message << "meshed from scratch (the analysis view has " << (o.tets ? "no plates or beams" : "plates or beams")
            << " now) in " << seconds << " s\n";
  if (o.tets) {
    const mesh::QualityReport& q = o.tets->quality;
    message << "  " << o.tets->mesh->points.size() << " nodes, " << o.tets->mesh->tets.size() << " tets, q min "
            << q.qMin << " mean " << q.qMean;
  } else {
    const mesh::MixedMesh& m = *o.mixed->mesh;
    message << "  " << m.points.size() << " nodes, " << m.tets.size() << " tets, " << m.triangles.size()
            << " triangles, " << m.segments.size() << " segments, triangle q min " << o.mixed->stats.triangleQMin
            << " mean " << o.mixed->stats.triangleQMean;
  }
  message << "; the last full mesh took " << o.fullSeconds << " s\n";
  return message.str();
}

}  // namespace

std::string meshOutcomeText(const session::MeshOutcome& o, const std::string& script) {
  if (o.cancelled)
    return o.afterEdit ? "the remesh was cancelled; the edit stays, and the next remesh starts from the last mesh"
                       : "the mesh was cancelled; the kept mesh is as it was";
  std::string failed = o.afterEdit ? "the remesh failed: " : "";
  if (!o.applied) {
    if (o.refusal) return failed + o.refusal->message;
    if (o.failure) return failed + failureText(*o.failure);
    return o.problem;
  }
  std::string text = o.afterEdit ? remeshReport(o) : o.tets ? meshSummary(script, *o.tets)
                                                            : mixedMeshSummary(script, *o.mixed);
  if (o.wrote) text += "wrote " + *o.wrote + "\n";
  if (o.cacheWarning)
    text += "warning: " + *o.cacheWarning + " (the next featc mesh of " + *o.wrote + " meshes from scratch)\n";
  return text;
}

int runRepl(const std::string& path, std::istream& in, std::ostream& out, std::ostream& err,
            bool interactive) {
  std::string error;
  auto source = session::readScriptFile(path, error);
  if (!source) {
    err << "featc: " << error << "\n";
    return kExitUsage;
  }
  session::Session session(*source);
  err << formatDiagnostics(session::diagnosticsOf(session.current(), session::View::Analysis));
  if (!session.parsed()) {
    // `set` replaces the expressions of a parsed script; a syntax error can
    // lie anywhere (a missing ';'), so it is fixed in an editor.
    err << "featc: " << path << " has syntax errors; the REPL edits a script that parses: fix them in an editor\n";
    return kExitScriptError;
  }
  if (!session.loaded())
    err << "note: 'set' can repair the errors above; a view that has errors is not shown, exported or meshed\n";

  Repl repl(session, out, err);
  if (!interactive) return runFromStream(repl, session, in, out, err);
  if (::isatty(STDERR_FILENO)) repl.drawProgressOnTerminal();
  return runAtTerminal(repl, session, out, err);
}

}  // namespace featc::cli
