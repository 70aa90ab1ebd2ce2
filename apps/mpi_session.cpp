#include "mpi_session.hpp"

#include <cstdlib>

#include "auvplan/core/error.hpp"

#ifdef AUVPLAN_HAVE_MPI
#include <mpi.h>
#endif

namespace auvplan::cli {

#ifndef AUVPLAN_HAVE_MPI
namespace {
int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}
}  // namespace
#endif

bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK");
}

MpiSession::MpiSession() {
  if (!launched_by_mpi()) return;
#ifdef AUVPLAN_HAVE_MPI
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  active_ = true;
#else
  if (env_int("OMPI_COMM_WORLD_SIZE", env_int("PMI_SIZE", 1)) > 1)
    throw ConfigError(
        "experiment: started by an MPI launcher, but this auvplan was built without MPI; rebuild "
        "with "
        "libopenmpi-dev installed, or run it without mpirun");
#endif
}

MpiSession::~MpiSession() {
#ifdef AUVPLAN_HAVE_MPI
  if (active_) MPI_Finalize();
#endif
}

long long MpiSession::sum(long long value) const {
#ifdef AUVPLAN_HAVE_MPI
  if (active_) {
    long long total = 0;
    MPI_Allreduce(&value, &total, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    return total;
  }
#endif
  return value;
}

std::string MpiSession::prefix() const {
  return size_ > 1 ? "[rank " + std::to_string(rank_) + "/" + std::to_string(size_) + "] " : "";
}

}  // namespace auvplan::cli
