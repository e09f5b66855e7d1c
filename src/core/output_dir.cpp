#include "wdt/core/output_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>
#include <vector>

#include "wdt/core/error.hpp"

namespace wdt {

namespace fs = std::filesystem;

namespace {
// "<parent>/.<name>.<what>.<pid>": hidden, beside the folder (same file system, so rename works).
fs::path sibling(const fs::path& dir, const std::string& what) {
  return dir.parent_path() / ("." + dir.filename().string() + "." + what + "." + std::to_string(::getpid()));
}
}  // namespace

StagedOutputDir::StagedOutputDir(fs::path dir, const char* marker, const char* option) {
  if (dir.empty()) throw Error("", option, "must not be empty (give a folder)");
  // "results/latest/" has an empty filename; the folder is the part before the slash.
  dir = fs::absolute(dir).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();
  if (dir == dir.root_path())
    throw Error(dir.string(), option, "cannot use the root folder as the output folder");
  dir_ = dir;
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec))
    throw Error(dir_.string(), option, "exists and is not a folder");
  // The folder is replaced as a whole: never one that holds the current folder or other files.
  const fs::path cwd = fs::current_path(ec);
  const auto rel = cwd.lexically_relative(dir_);
  if (!ec && !rel.empty() && *rel.begin() != "..")
    throw Error(dir_.string(), option, "holds the current folder; give a results folder of its own");
  if (fs::is_directory(dir_, ec) && !fs::is_empty(dir_, ec) && !fs::exists(dir_ / marker, ec))
    throw Error(dir_.string(), option,
                std::string("exists and holds other files (no ") + marker +
                    "); it would be replaced as a whole: give a new folder or an earlier results folder");
  fs::create_directories(dir_.parent_path(), ec);
  if (ec) throw Error(dir_.parent_path().string(), option, "cannot create the folder: " + ec.message());

  lock_file_ = dir_.parent_path() / ("." + dir_.filename().string() + ".lock");
  lock_fd_ = ::open(lock_file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    throw Error(dir_.parent_path().string(), option,
                std::string("cannot be written: ") + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (err == EWOULDBLOCK)
      throw Error(dir_.string(), option,
                  "in use by another run (lock " + lock_file_.filename().string() + ")");
    throw Error(lock_file_.string(), option, std::string("cannot lock: ") + std::strerror(err));
  }
  // Holding the lock, no other run uses the siblings: what is there was left by a killed run.
  const std::string prefix = "." + dir_.filename().string() + ".";
  std::vector<fs::path> stale_old;
  for (const auto& e : fs::directory_iterator(dir_.parent_path(), ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(prefix + "staging.", 0) == 0) fs::remove_all(e.path(), ec);
    if (n.rfind(prefix + "old.", 0) == 0) stale_old.push_back(e.path());
  }
  for (const fs::path& old : stale_old) {
    // Killed between the two renames of commit(): the previous results go back into place.
    if (!fs::exists(dir_, ec))
      fs::rename(old, dir_, ec);
    else
      fs::remove_all(old, ec);
  }
  staging_ = sibling(dir_, "staging");
  if (!fs::create_directory(staging_, ec) || ec) {
    const std::string why = ec ? ec.message() : "already exists";
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw Error(dir_.parent_path().string(), option, "cannot be written: " + why);
  }
}

StagedOutputDir::~StagedOutputDir() {
  std::error_code ec;
  if (!committed_ && !staging_.empty()) fs::remove_all(staging_, ec);
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock
}

void StagedOutputDir::commit() {
  std::error_code ec;
  const fs::path old = sibling(dir_, "old");
  const bool had_previous = fs::exists(dir_, ec);
  if (had_previous) {
    fs::remove_all(old, ec);
    fs::rename(dir_, old, ec);
    if (ec) throw Error(dir_.string(), "", "cannot move the previous results aside: " + ec.message());
  }
  fs::rename(staging_, dir_, ec);
  if (ec) {
    const std::string why = ec.message();
    if (had_previous) fs::rename(old, dir_, ec);  // put the previous results back
    throw Error(dir_.string(), "", "cannot move the new results into place: " + why);
  }
  committed_ = true;
  if (had_previous) fs::remove_all(old, ec);
}

}  // namespace wdt
