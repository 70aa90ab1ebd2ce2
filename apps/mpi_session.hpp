#pragma once
// MPI for `auvplan experiment`, optional at build time (AUVPLAN_HAVE_MPI) and at
// run time: MPI is initialised only when the process was started by an MPI
// launcher (mpirun sets OMPI_COMM_WORLD_SIZE, PMIx PMIX_RANK, MPICH PMI_RANK);
// otherwise this is a single process of rank 0 of 1.

#include <string>

namespace auvplan::cli {

/// True when an MPI launcher started this process.
bool launched_by_mpi();

class MpiSession {
 public:
  /// Initialises MPI when launched by an MPI launcher. Throws ConfigError when it
  /// was launched with more than one process but built without MPI.
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool active() const noexcept { return active_; }
  int rank() const noexcept { return rank_; }
  int size() const noexcept { return size_; }
  /// The sum of `value` over all ranks, known to every rank (a barrier as well).
  long long sum(long long value) const;
  /// "[rank r/K] " when there are several ranks, else "".
  std::string prefix() const;

 private:
  bool active_ = false;
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace auvplan::cli
