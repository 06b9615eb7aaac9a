// Writing a file all at once: the text goes to a temporary file beside the
// target, which is renamed over it only when complete, so a failure never
// leaves half a file behind.
//
// Temporaries are named TARGET.tmp.<pid>.<counter> and created exclusively,
// so two processes (or two calls) writing the same target never share one.
// Every live temporary is in a small registry: the signal handlers of
// install_temporary_cleanup() and remove_live_temporaries() (for an
// out-of-memory or time-limit exit) unlink them with async-signal-safe
// calls only.
#pragma once

#include <fstream>
#include <string>

namespace psp {

// Throws std::runtime_error (naming the path) when the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& contents);

// mkdir -p: creates the directory and its missing parents; throws
// std::runtime_error naming the one that cannot be made.
void make_directories(const std::string& path);

// A temporary file beside `target`, open for writing (for output that is
// streamed while it is computed, like a certificate). commit() closes it,
// checks that every write succeeded and renames it over the target; the
// destructor removes it when it was not committed (an exception, a failed
// certification), so an abandoned temporary never stays behind.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& target);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  std::ofstream& stream() { return out_; }
  const std::string& path() const { return tmp_; }
  const std::string& target() const { return target_; }
  // Throws std::runtime_error naming the target when a write or the rename failed
  // (the temporary is removed then).
  void commit();
  // Removes the temporary now (idempotent).
  void discard() noexcept;

 private:
  std::string target_, tmp_;
  std::ofstream out_;
  int slot_ = -1;  // in the registry, or -1
  bool done_ = false;
};

// Renames several finished temporaries into place while holding an exclusive
// flock on `dir`, so concurrent writers of the same files leave one writer's
// complete set, not a mix (e.g. two `psp build --certify DIR`).
void commit_together(const std::string& dir, TemporaryFile* const* files, int count);

// SIGINT, SIGTERM and SIGHUP (unless ignored when the program started):
// unlink every live temporary, then die of the signal with the default
// action (the shell sees 128 + signal). Call once, early in main.
void install_temporary_cleanup();

// Unlinks every live temporary; async-signal-safe (for handlers and
// _exit paths).
void remove_live_temporaries() noexcept;

}  // namespace psp
