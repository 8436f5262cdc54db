// Runs CalculiX (`ccx`, Debian's calculix-ccx) on a deck written beside its
// results, and tells a failed run apart from a good one by the solver's own
// words: its exit status, its *ERROR lines, a missing .frd.
#pragma once

#include <filesystem>
#include <string>

namespace featc::solve {

struct CalculixRun {
  bool ok = false;
  std::string message;  // why the run failed, in the solver's words where it gave any
  std::filesystem::path frd;  // the results, when ok
  std::filesystem::path log;  // ccx's standard output and error, kept either way
  double seconds = 0;         // wall time of the run
};

// Runs `executable -i JOB` in the deck's directory (JOB: the deck's name
// without .inp), output to JOB.log there. An earlier run's results (JOB.frd,
// .dat, .sta, .cvg) are removed first, so that a failed run never leaves old
// results to be read as its own.
CalculixRun runCalculix(const std::filesystem::path& deck, const std::string& executable = "ccx");

}  // namespace featc::solve
