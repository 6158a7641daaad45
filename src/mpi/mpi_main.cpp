// diskcert-mpi: `diskcert plane` and `diskcert regions` with their tiles handed out over MPI (mpi/plane_driver.hpp).  Started
// as `mpirun -n K diskcert plane ...` (diskcert, seeing an MPI launcher, executes this program with the
// same arguments) or directly as `mpirun -n K diskcert-mpi plane ...`.  Only rank 0 prints; every rank
// returns the same exit code.
#include <mpi.h>

#include <iostream>
#include <sstream>

#include "cli/cli.hpp"
#include "mpi/plane_driver.hpp"
#include "records/provenance.hpp"

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  std::vector<std::string> args(argv + 1, argv + argc);
  std::ostringstream sink;  // the other ranks' output: rank 0 speaks for the run
  std::ostream& out = rank == 0 ? std::cout : sink;
  std::ostream& err = rank == 0 ? std::cerr : sink;
  int code = 2;
  if (provided < MPI_THREAD_FUNNELED) {
    err << "diskcert-mpi: the MPI library does not provide MPI_THREAD_FUNNELED\n";
    code = 4;
  } else if (args.empty() || (args[0] != "plane" && args[0] != "regions") || (args.size() > 1 && args[1] == "merge")) {
    err << "diskcert-mpi: only `diskcert plane --region L ...` and `diskcert regions --from L1 --to L2 ...` are distributed over MPI; run other commands (and merge) without mpirun\n";
  } else {
    diskcert::set_command_line(std::vector<std::string>(argv, argv + argc));
    diskcert::set_plane_tile_driver(diskcert::mpi::drive_tiles);
    code = diskcert::run_cli(args, out, err);
    std::cout.flush();
  }
  MPI_Finalize();
  return code;
}
