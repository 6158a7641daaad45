#include <iostream>

#include "cli/cli.hpp"
#include "report/provenance.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  diskcert::set_command_line(std::vector<std::string>(argv, argv + argc));  // provenance of every certificate
  const int code = diskcert::run_cli(args, std::cout, std::cerr);
  std::cout.flush();
  if (!std::cout) {  // e.g. standard output is a full disk: what was printed is incomplete
    std::cerr << "diskcert: cannot write the output (standard output failed)\n";
    return 6;
  }
  return code;
}
