#include "app/mpi_ranks.h"

#include <cstdlib>

#ifdef NASGRASP_WITH_MPI
#include <mpi.h>
#endif

namespace nasgrasp::app {
namespace {
bool started = false;
MpiRanks current;
}  // namespace

const MpiRanks& CurrentMpiRanks() { return current; }

MpiRanks StartMpi(int* argc, char*** argv) {
  MpiRanks ranks;
#ifdef NASGRASP_WITH_MPI
  if (std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr && std::getenv("PMI_SIZE") == nullptr) return ranks;
  MPI_Init(argc, argv);
  started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &ranks.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks.size);
  current = ranks;
#else
  (void)argc;
  (void)argv;
#endif
  return ranks;
}

void MpiBarrier() {
#ifdef NASGRASP_WITH_MPI
  if (started) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

void AbortMpi(int code) {
#ifdef NASGRASP_WITH_MPI
  if (started && current.size > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  (void)code;
}

void StopMpi() {
#ifdef NASGRASP_WITH_MPI
  if (started) MPI_Finalize();
  started = false;
#endif
}

}  // namespace nasgrasp::app
