#pragma once
// The MPI driver of `diskcert plane` (the program diskcert-mpi; `mpirun -n K diskcert plane ...`
// starts it through diskcert): the tiles of one run handed out dynamically.
//
// Rank 0 hands out tile indices on request and computes tiles itself on a second thread (so that one
// process per core is not a core lost to dispatching); ranks 1..K-1 ask for a tile, compute it, send
// its certificate text back and ask again, until told to stop.  Rank 0 returns every tile's text in
// order; the other ranks return nullopt.  Only the main thread of each process calls MPI
// (MPI_THREAD_FUNNELED), and rank 0 polls (MPI_Iprobe, then a short sleep) rather than blocking, so
// that it does not busy-wait on the core its own tiles run on.
//
// The tiles are what `plane --tiles N --tile I` computes (deterministic shares of the columns), so a
// driven run's certificate is the merge of the same tile certificates, whatever K and the order in
// which they came back.  A tile that throws stops the hand-out; its message is rethrown on rank 0
// (std::runtime_error) once every rank has stopped.
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace diskcert::mpi {

std::optional<std::vector<std::string>> drive_tiles(int tiles, const std::function<std::string(int)>& tile);

}  // namespace diskcert::mpi
