#pragma once
/// A results folder replaced as one set (docs/errors.md "Output folders"): a run writes into a
/// fresh sibling staging folder and commit() moves it into place with rename(2), so the folder
/// never mixes the files of two runs (new tables beside older pictures) and a failed run leaves
/// the previous results untouched. A lock file beside the folder (flock) refuses a second run on
/// the same folder while one is in progress; the kernel releases it when the process exits.
#include <filesystem>

namespace wdt {

class StagedOutputDir {
 public:
  /// Checks that dir can be written before any work is done, takes the lock and creates the
  /// staging folder. Throws Error (one line naming the folder and the option) when dir is empty,
  /// is a file, holds the current folder, is a non-empty folder without `marker` (a file every
  /// earlier run wrote: only such a folder, or an empty one, may be replaced), its parent cannot
  /// be written, or another process holds the lock.
  explicit StagedOutputDir(std::filesystem::path dir, const char* marker, const char* option = "--out");
  /// Removes the staging folder unless committed; releases the lock.
  ~StagedOutputDir();
  StagedOutputDir(const StagedOutputDir&) = delete;
  StagedOutputDir& operator=(const StagedOutputDir&) = delete;

  /// Where the run writes its files.
  const std::filesystem::path& staging() const { return staging_; }
  /// The final folder.
  const std::filesystem::path& path() const { return dir_; }
  /// Moves the staging folder into place: the previous folder (if any) is renamed aside first and
  /// removed only after the new one is in place; on failure it is put back. Throws Error.
  void commit();

 private:
  std::filesystem::path dir_, staging_, lock_file_;
  int lock_fd_ = -1;
  bool committed_ = false;
};

}  // namespace wdt
