#include "hoplab/core/signal_cleanup.hpp"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>

namespace hoplab {
namespace {

enum class Action { remove, restore, remove_unless, remove_folder, kill_group };

// A fixed table, so the handler neither allocates nor locks. A slot is free (0), being filled
// (1) or live (2); the handler acts on live slots only.
struct Slot {
  std::atomic<int> state{0};
  Action action = Action::remove;
  const std::atomic<bool>* committed = nullptr;
  pid_t group = 0;
  char path[PATH_MAX];
  char target[PATH_MAX];
};
constexpr int kSlots = 32;
Slot slots[kSlots];

// The kernel's directory entry (getdents64(2)).
struct DirectoryEntry {
  std::uint64_t inode;
  std::int64_t offset;
  unsigned short length;
  unsigned char type;
  char name[1];
};

// Unlinks the files of the folder `path`, then the folder: open and getdents64 are system calls
// a signal handler may make, where opendir may allocate.
void remove_folder(const char* path) {
  const int fd = open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    alignas(8) char buffer[4096];
    for (long n; (n = syscall(SYS_getdents64, fd, buffer, sizeof buffer)) > 0;) {
      for (long at = 0; at < n;) {
        const auto* entry = reinterpret_cast<const DirectoryEntry*>(buffer + at);
        const bool dots =
            entry->name[0] == '.' &&
            (entry->name[1] == '\0' || (entry->name[1] == '.' && entry->name[2] == '\0'));
        if (!dots) unlinkat(fd, entry->name, 0);
        at += entry->length;
      }
    }
    close(fd);
  }
  rmdir(path);
}

void undo(const Slot& slot) {
  const bool committed = slot.committed && slot.committed->load();
  switch (slot.action) {
    case Action::remove:
      unlink(slot.path);
      break;
    case Action::restore:
      if (committed)
        unlink(slot.path);
      else
        rename(slot.path, slot.target);
      break;
    case Action::remove_unless:
      if (!committed) unlink(slot.path);
      break;
    case Action::remove_folder:
      remove_folder(slot.path);
      break;
    case Action::kill_group:
      kill(-slot.group, SIGKILL);
      while (waitpid(slot.group, nullptr, 0) < 0 && errno == EINTR) {
      }
      break;
  }
}

extern "C" void on_fatal_signal(int signal_number) {
  const int saved_errno = errno;
  // The helpers first: a live one could write a temporary again after it was removed.
  for (bool helpers : {true, false})
    for (const Slot& slot : slots)
      if (slot.state.load() == 2 && (slot.action == Action::kill_group) == helpers) undo(slot);
  errno = saved_errno;
  raise(signal_number);  // SA_RESETHAND restored the default action; it runs on return
}

void install_handlers() {
  for (int signal_number : {SIGTERM, SIGHUP, SIGINT}) {
    struct sigaction current {};
    if (sigaction(signal_number, nullptr, &current) != 0 || current.sa_handler != SIG_DFL ||
        (current.sa_flags & SA_SIGINFO))
      continue;
    struct sigaction action {};
    action.sa_handler = on_fatal_signal;
    sigfillset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    sigaction(signal_number, &action, nullptr);
  }
}

int claim(Action action, const std::string& path, const std::string& target,
          const std::atomic<bool>* committed, pid_t group = 0) {
  static std::once_flag installed;
  std::call_once(installed, install_handlers);
  if (path.size() >= PATH_MAX || target.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!slots[i].state.compare_exchange_strong(expected, 1)) continue;
    Slot& slot = slots[i];
    slot.action = action;
    slot.committed = committed;
    slot.group = group;
    std::memcpy(slot.path, path.c_str(), path.size() + 1);
    std::memcpy(slot.target, target.c_str(), target.size() + 1);
    slot.state.store(2);
    return i;
  }
  return -1;  // every slot in use: this change goes unprotected
}

}  // namespace

SignalCleanup SignalCleanup::remove(const std::string& path) {
  return SignalCleanup(claim(Action::remove, path, "", nullptr));
}

SignalCleanup SignalCleanup::restore(const std::string& backup, const std::string& target,
                                     const std::atomic<bool>& committed) {
  return SignalCleanup(claim(Action::restore, backup, target, &committed));
}

SignalCleanup SignalCleanup::remove_unless(const std::string& created,
                                           const std::atomic<bool>& committed) {
  return SignalCleanup(claim(Action::remove_unless, created, "", &committed));
}

SignalCleanup SignalCleanup::remove_folder(const std::string& path) {
  return SignalCleanup(claim(Action::remove_folder, path, "", nullptr));
}

SignalCleanup SignalCleanup::kill_group(int group) {
  return SignalCleanup(claim(Action::kill_group, "", "", nullptr, group));
}

SignalCleanup& SignalCleanup::operator=(SignalCleanup&& other) noexcept {
  if (this != &other) {
    release();
    slot_ = other.slot_;
    other.slot_ = -1;
  }
  return *this;
}

void SignalCleanup::release() noexcept {
  if (slot_ >= 0) slots[slot_].state.store(0);
  slot_ = -1;
}

}  // namespace hoplab
