#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "cli/cli.hpp"
#include "records/provenance.hpp"

namespace {

// The number of processes an MPI launcher started, from its environment (Open MPI's mpirun:
// OMPI_COMM_WORLD_SIZE; MPICH's hydra: PMI_SIZE; Slurm's srun with PMI or PMIx: SLURM_NTASKS beside
// PMI_RANK or PMIX_RANK), or 1: not started by one, or a value that is not a plain positive integer.
long launched_processes() {
  const auto count = [](const char* name) -> long {
    const char* v = std::getenv(name);
    if (!v || !*v) return 1;
    char* end = nullptr;
    errno = 0;
    const long n = std::strtol(v, &end, 10);
    return (errno == 0 && *end == '\0' && n >= 1) ? n : 1;
  };
  long n = std::max(count("OMPI_COMM_WORLD_SIZE"), count("PMI_SIZE"));
  if (std::getenv("PMI_RANK") || std::getenv("PMIX_RANK")) n = std::max(n, count("SLURM_NTASKS"));
  return n;
}

// Started by an MPI launcher with more than one process (a single process runs the plane on its threads,
// with the same certificate) for a whole `plane` or `regions` run (not one --tile of it, not merge): the tiles are
// then handed out by diskcert-mpi, the program beside this one, which is executed in this process with
// the same arguments.  Returns only if that is not the case; exits 2 if it is and there is no MPI driver.
void hand_over_to_mpi_driver(char** argv, const std::vector<std::string>& args) {
  if (launched_processes() < 2) return;
  if (args.empty() || (args[0] != "plane" && args[0] != "regions") || (args.size() > 1 && args[1] == "merge")) return;
  for (const auto& a : args)
    if (a == "--tile" || a == "--help" || a == "-h") return;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path driver = self.parent_path() / "diskcert-mpi";
  if (!ec && std::filesystem::exists(driver)) {
    execv(driver.c_str(), argv);
    std::cerr << "diskcert: cannot start " << driver.string() << ": " << std::strerror(errno) << "\n";
    std::exit(4);
  }
  std::cerr << "diskcert " << args[0] << ": started by an MPI launcher, but this build has no MPI driver (diskcert-mpi: Open MPI was not found when "
               "cmake configured the build; install libopenmpi-dev openmpi-bin and configure again), or run the tiles with --tiles N --tile I\n";
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  hand_over_to_mpi_driver(argv, args);
  diskcert::set_command_line(std::vector<std::string>(argv, argv + argc));  // provenance of every certificate
  const int code = diskcert::run_cli(args, std::cout, std::cerr);
  std::cout.flush();
  if (!std::cout) {  // e.g. standard output is a full disk: what was printed is incomplete
    std::cerr << "diskcert: cannot write the output (standard output failed)\n";
    return 6;
  }
  return code;
}
