#include "exact/core/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace psp {

namespace {

// The registry of live temporaries. Fixed slots, so that a signal handler can
// walk it without locks or allocation: a slot is claimed (state 1), filled,
// then published (state 2); the handler only reads published slots. A path
// that does not fit, or a 65th live temporary, is simply not registered (it
// is still removed on errors, only not on a signal).
constexpr int kSlots = 64;
constexpr size_t kPathMax = 4096;
struct Slot {
  std::atomic<int> state{0};
  char path[kPathMax];
};
Slot g_slots[kSlots];
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

int register_temporary(const std::string& path) {
  if (path.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!g_slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(2);
    return i;
  }
  return -1;
}

void unregister_temporary(int slot) {
  if (slot >= 0) g_slots[slot].state.store(0);
}

std::atomic<unsigned long> g_counter{0};

// Signals are blocked while a temporary is created and registered, so that a
// handler never misses a file that exists.
class BlockSignals {
 public:
  BlockSignals() {
    sigset_t s;
    sigemptyset(&s);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&s, sig);
    pthread_sigmask(SIG_BLOCK, &s, &old_);
  }
  ~BlockSignals() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

 private:
  sigset_t old_;
};

extern "C" void remove_temporaries_and_die(int sig) {
  const int saved = errno;
  remove_live_temporaries();
  errno = saved;
  // SA_RESETHAND restored the default action: dying of the same signal
  // gives the parent the usual 128 + signal status.
  raise(sig);
}

}  // namespace

void remove_live_temporaries() noexcept {
  for (auto& s : g_slots)
    if (s.state.load() == 2) ::unlink(s.path);
}

void install_temporary_cleanup() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old;
    if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;  // nohup, `cmd &`
    struct sigaction a;
    std::memset(&a, 0, sizeof a);
    a.sa_handler = remove_temporaries_and_die;
    sigemptyset(&a.sa_mask);
    a.sa_flags = SA_RESETHAND;
    sigaction(sig, &a, nullptr);
  }
}

TemporaryFile::TemporaryFile(const std::string& target) : target_(target) {
  const std::string base = target + ".tmp." + std::to_string(::getpid()) + ".";
  {
    BlockSignals blocked;
    bool created = false;
    // O_EXCL: a stale file of a dead process with our pid is skipped, not reused.
    for (int attempt = 0; attempt < 1000 && !created; ++attempt) {
      tmp_ = base + std::to_string(g_counter++);
      const int fd = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd < 0 && errno != EEXIST) throw std::runtime_error(target + ": cannot create the file");
      if (fd < 0) continue;
      ::close(fd);
      slot_ = register_temporary(tmp_);
      created = true;
    }
    if (!created) throw std::runtime_error(target + ": cannot create a temporary file beside it");
  }
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    discard();
    throw std::runtime_error(target + ": cannot create the file");
  }
}

TemporaryFile::~TemporaryFile() { discard(); }

void TemporaryFile::discard() noexcept {
  if (done_) return;
  done_ = true;
  if (out_.is_open()) out_.close();
  ::unlink(tmp_.c_str());
  unregister_temporary(slot_);
}

namespace {
void close_and_check(TemporaryFile& f) {
  if (f.stream().is_open()) {
    f.stream().flush();
    f.stream().close();
  }
  if (!f.stream()) {
    const std::string target = f.target();
    f.discard();
    throw std::runtime_error(target + ": write failed");
  }
}
}  // namespace

void TemporaryFile::commit() {
  close_and_check(*this);
  if (std::rename(tmp_.c_str(), target_.c_str()) != 0) {
    discard();
    throw std::runtime_error(target_ + ": cannot move the finished file into place");
  }
  done_ = true;
  unregister_temporary(slot_);
}

void commit_together(const std::string& dir, TemporaryFile* const* files, int count) {
  // Every write is checked before anything is renamed: all or nothing.
  for (int i = 0; i < count; ++i) close_and_check(*files[i]);
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) ::flock(fd, LOCK_EX);  // released by close
  try {
    for (int i = 0; i < count; ++i) files[i]->commit();
  } catch (...) {
    if (fd >= 0) ::close(fd);
    throw;
  }
  if (fd >= 0) ::close(fd);
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  TemporaryFile f(path);
  f.stream() << contents;
  f.commit();
}

void make_directories(const std::string& path) {
  for (size_t at = 1; at <= path.size(); ++at) {
    if (at < path.size() && path[at] != '/') continue;
    const std::string prefix = path.substr(0, at);
    struct stat st;
    if (::stat(prefix.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) throw std::runtime_error(prefix + ": exists and is not a directory");
      continue;
    }
    if (::mkdir(prefix.c_str(), 0777) != 0 && errno != EEXIST)
      throw std::runtime_error(prefix + ": cannot create the directory");
  }
}

}  // namespace psp
