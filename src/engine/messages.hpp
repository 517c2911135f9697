#pragma once
// The messages of a study across MPI ranks (private to src/engine; distributed_study.hpp), each
// a struct with its own codec. A decoder throws CodecError for bytes that are not its message.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "study_state.hpp"

namespace hoplab::engine::messages {

// Tags (mpi::kGoodbyeTag is 1).
enum Tag : int {
  kHello = 2,   // rank -> 0: it joins the study
  kReport = 3,  // rank -> 0: finished tasks, and a request for more
  kWork = 4,    // 0 -> rank: tasks
  kStop = 5,    // 0 -> rank: the study stops
  kDone = 6,    // 0 -> rank: the study is over; its result follows by broadcast, or is here
  kWake = 7,    // a rank -> itself: a worker thread has news for the dispatcher
};

struct Hello {
  std::uint64_t sequence = 0;     // the how-manieth distributed study of the rank
  std::uint64_t fingerprint = 0;  // of the study's identity
};

// A task as a report names it: its cell, stage and part (its input stays on rank 0).
struct Finished {
  CellTask task;
  TaskResult result;
};

struct Report {
  std::uint32_t wanted = 0;  // tasks asked for (0: none)
  bool final = false;        // the rank's workers are done: its last report
  bool interrupted = false;  // a worker stopped at Ctrl-C
  std::string fatal;         // an error that is no cell's
  std::vector<Finished> results;
};

struct Work {
  bool no_more = false;  // no tasks after these
  std::vector<CellTask> tasks;
};

struct Stop {
  bool abandon = false;  // Ctrl-C: abandon the tasks being computed; else finish them
};

struct Done {
  bool broadcast = true;  // the result comes by mpi::broadcast
  std::string result;     // else: its bytes (cell_codec::write_study)
};

std::string encode(const Hello& message);
std::string encode(const Report& message);
std::string encode(const Work& message);
std::string encode(const Stop& message);
std::string encode(const Done& message);
Hello decode_hello(std::string_view bytes);
Report decode_report(std::string_view bytes);
Work decode_work(std::string_view bytes);
Stop decode_stop(std::string_view bytes);
Done decode_done(std::string_view bytes);

}  // namespace hoplab::engine::messages
