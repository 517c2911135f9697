#pragma once
// What a fatal signal must not leave behind. Output files are written under temporary names
// (.NAME.tmp-XXXXXX) and then renamed into place (core/atomic_file.hpp); SIGTERM or SIGHUP
// would end the process before the code that removes them runs. Each pending change is
// registered here while it is pending, and a handler undoes them all (unlink and rename on a
// fixed table: async-signal-safe), then re-raises the signal with its default action, so the
// process still dies of it and its parent sees that.
//
// The handlers are installed on the first registration, for SIGTERM and SIGHUP (and SIGINT),
// each only while its disposition is the default: an ignored signal (nohup) stays ignored, and
// the Lua runtime's own SIGINT handler (Ctrl-C stops a run, unwinding through the same cleanup)
// is left alone. SIGKILL (kill -9) cannot be caught: it can leave .NAME.tmp-XXXXXX files, never
// a half-written target.
#include <atomic>
#include <string>

namespace hoplab {

// One registered undo action; forgotten when this is destroyed or released.
class SignalCleanup {
 public:
  SignalCleanup() = default;
  // At a signal: unlink(path) (a temporary file).
  static SignalCleanup remove(const std::string& path);
  // At a signal: rename(backup, target) while `committed` is false (the target's old content
  // goes back), unlink(backup) once it is true. `committed` must outlive the entry.
  static SignalCleanup restore(const std::string& backup, const std::string& target,
                               const std::atomic<bool>& committed);
  // At a signal: unlink(created) while `committed` is false (a target that did not exist).
  static SignalCleanup remove_unless(const std::string& created,
                                     const std::atomic<bool>& committed);

  // At a signal: unlink every file in the folder `path` (one level: a helper's private folder),
  // then rmdir(path).
  static SignalCleanup remove_folder(const std::string& path);
  // At a signal: kill(-group, SIGKILL), then waitpid(group): a helper program that leads its
  // own process group.
  static SignalCleanup kill_group(int group);

  ~SignalCleanup() { release(); }
  SignalCleanup(SignalCleanup&& other) noexcept : slot_(other.slot_) { other.slot_ = -1; }
  SignalCleanup& operator=(SignalCleanup&& other) noexcept;
  SignalCleanup(const SignalCleanup&) = delete;
  SignalCleanup& operator=(const SignalCleanup&) = delete;

  void release() noexcept;  // forget the action (the change is done or undone)

 private:
  explicit SignalCleanup(int slot) : slot_(slot) {}
  int slot_ = -1;  // -1: nothing registered (also when the table was full or a path too long)
};

}  // namespace hoplab
