#include <iostream>

#include "session/heap.hpp"
#include "cli/commands.hpp"

int main(int argc, char** argv) {
  featc::session::setUpHeapForMeshing();
  std::vector<std::string> args(argv + 1, argv + argc);
  return featc::cli::runFeatc(args, std::cout, std::cerr);
}
