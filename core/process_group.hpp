#pragma once
// The processes an ensemble runs on: this one alone (SingleProcess) or the ranks of an MPI job
// (apps/mpi/). The calls are collective: every rank makes them, in the same order.
#include <string>
#include <vector>

namespace tonerdem {

class ProcessGroup {
 public:
  virtual ~ProcessGroup() = default;
  [[nodiscard]] virtual int rank() const = 0;
  [[nodiscard]] virtual int size() const = 0;
  /// Rank 0's `text`, on every rank.
  virtual std::string broadcast(const std::string& text) = 0;
  /// Every rank's `local` values concatenated in rank order, on rank 0 (empty on the others).
  virtual std::vector<double> gather(const std::vector<double>& local) = 0;
  /// True on every rank when `flag` is true on any.
  virtual bool any(bool flag) = 0;
};

class SingleProcess final : public ProcessGroup {
 public:
  [[nodiscard]] int rank() const override { return 0; }
  [[nodiscard]] int size() const override { return 1; }
  std::string broadcast(const std::string& text) override { return text; }
  std::vector<double> gather(const std::vector<double>& local) override { return local; }
  bool any(bool flag) override { return flag; }
};

}  // namespace tonerdem
