#pragma once
// The ranks of an MPI job as a ProcessGroup (built with TONERDEM_MPI only). MPI calls come from
// the main thread only, outside the ranks' oneTBB arenas (MPI_THREAD_FUNNELED).
#include "core/process_group.hpp"

namespace tonerdem::cli {

/// True when an MPI launcher (mpirun, mpiexec, srun) started this process.
bool launched_by_mpi();

/// Initializes MPI on construction and finalizes it on destruction.
class MpiProcessGroup final : public ProcessGroup {
 public:
  MpiProcessGroup();
  ~MpiProcessGroup() override;
  MpiProcessGroup(const MpiProcessGroup&) = delete;
  MpiProcessGroup& operator=(const MpiProcessGroup&) = delete;

  [[nodiscard]] int rank() const override { return rank_; }
  [[nodiscard]] int size() const override { return size_; }
  std::string broadcast(const std::string& text) override;
  std::vector<double> gather(const std::vector<double>& local) override;
  bool any(bool flag) override;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace tonerdem::cli
