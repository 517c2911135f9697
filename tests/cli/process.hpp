#pragma once
// Runs the built hoplab as a child process, feeding stdin and capturing stdout and stderr.
#include <signal.h>

#include <string>
#include <vector>

namespace hoplab::test {

struct ProcessResult {
  int exit_code = -1;  // exit status, or 128 + signal when killed
  std::string out, err;
};

struct ProcessOptions {
  std::string input;              // written to stdin, then stdin is closed
  double sigint_after = -1;       // seconds after start to send the signal (< 0: never)
  int signal_number = SIGINT;     // the signal sent then
  std::string signal_on_output;   // if set, the clock starts when stdout first contains it
  std::string signal_on_file;     // if set, the clock starts when this file exists
  bool signal_group = false;      // send the signal to hoplab's own process group, as a
                                  // terminal's Ctrl-C does (hoplab then leads a new group)
  std::string working_directory;  // empty: the test's own
  std::vector<std::string> env;   // extra NAME=VALUE entries
  double hold_stdin = 0;          // seconds stdin stays open after `input` (a REPL waiting)
  std::string input_after_hold;   // written when the hold ends, then stdin is closed
  std::string program;            // the executable; empty: the built hoplab (args follow it)
};

// Runs hoplab (or options.program, such as mpirun) with `args`.
ProcessResult run_hoplab(const std::vector<std::string>& args, const ProcessOptions& options = {});

}  // namespace hoplab::test
