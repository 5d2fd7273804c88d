#pragma once
// The crash-safe record of an ensemble in progress (docs/OUTPUT.md): the directory FILE.h5.members/
// beside the ensemble file, holding ensemble.h5 (the slice being computed: configuration and member
// range) and one member_KKKKKK.h5 per member that ran (a failed one, stopped by a NumericalFault,
// has the attribute `failure`: it is kept and not recomputed on resume, as a member is a
// deterministic function of its configuration). Every file is written once, under a
// ".partial" name, then fsynced and renamed, so a process killed at any moment leaves complete
// files and ignorable partial ones. A lock (flock on `lock`) keeps two processes apart.
#include <string>
#include <vector>

#include "core/ensemble.hpp"
#include "core/ensemble_file.hpp"

namespace tonerdem {

class MemberStore {
 public:
  /// `output` + ".members"
  static std::string directory(const std::string& output);
  /// True when `output` has a store with a committed header (an unfinished ensemble).
  static bool exists(const std::string& output);
  /// Starts the store of a fresh run; InputError when an unfinished ensemble is there already or
  /// another process holds the lock.
  static MemberStore create(const std::string& output, const EnsembleSlice& s);
  /// Reopens the store of an interrupted run and removes its ".partial" leftovers; InputError when
  /// there is none or another process holds the lock.
  static MemberStore open(const std::string& output);
  /// A store that only commits members, for a process working for the one that created or opened
  /// it (an MPI rank); the directory is made if this process's file system lacks it.
  static MemberStore attach(const std::string& output, const EnsembleSlice& s);

  MemberStore(MemberStore&& other) noexcept;
  MemberStore& operator=(MemberStore&&) = delete;
  MemberStore(const MemberStore&) = delete;
  MemberStore& operator=(const MemberStore&) = delete;
  ~MemberStore();  ///< releases the lock

  [[nodiscard]] const EnsembleSlice& slice() const { return slice_; }
  /// The committed members, by index. A member file that cannot be read or belongs to another
  /// configuration or range is reported on stderr and removed, so that it is recomputed.
  [[nodiscard]] std::vector<MemberResult> load_finished() const;
  /// Where member k's checkpoint lives while it runs (checkpoint_KKKKKK.h5).
  [[nodiscard]] std::string checkpoint_path(std::size_t k) const;
  /// Writes member `m` durably (its file is complete once this returns).
  void commit(const MemberResult& m) const;
  /// Deletes the directory (once the ensemble file holding its members is committed).
  void remove();
  /// Deletes what a removal cut short left of the store of `output`: a directory without header.
  static void discard_leftovers(const std::string& output);

 private:
  MemberStore(std::string dir, EnsembleSlice s, int lock_fd);
  [[nodiscard]] std::string member_path(std::size_t k) const;

  std::string dir_;
  EnsembleSlice slice_;
  std::string fingerprint_;  ///< of the configuration, stamped on every member file
  int lock_fd_ = -1;
};

}  // namespace tonerdem
