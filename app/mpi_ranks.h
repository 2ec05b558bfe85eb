#pragma once
// MPI, when the binary was built with it and started by mpirun: the rank and the rank count, a
// barrier, and start/stop. Without MPI (or outside mpirun) one rank of one.

namespace nasgrasp::app {

struct MpiRanks {
  int rank = 0, size = 1;
  bool active() const { return size > 1; }
};

/// Initialises MPI when started under mpirun (OMPI_COMM_WORLD_SIZE or PMI_SIZE set) and built with it.
MpiRanks StartMpi(int* argc, char*** argv);
void MpiBarrier();
/// What StartMpi returned.
const MpiRanks& CurrentMpiRanks();
void StopMpi();
/// Ends every rank (a rank that failed must not leave the others waiting at a barrier).
void AbortMpi(int code);

}  // namespace nasgrasp::app
