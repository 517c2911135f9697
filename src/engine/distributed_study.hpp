#pragma once
// A study across MPI ranks (private to src/engine). Rank 0 holds the StudyState: its own
// workers take tasks (whole cells, or a staged study's tasks) from it, and a dispatcher thread
// answers the other ranks, which ask for tasks as their queues run short (as many as their
// workers take in about 50 ms, judged by the tasks they finished: a batch of quick SLIP cells,
// or one ODE-leg task per worker, so a task that costs 100 times more than the others never
// waits in one rank's queue while another rank idles), send back their results, and receive
// the whole result at the end, by one broadcast. Nothing polls: each rank's dispatcher sleeps in
// mpi::wait() until a message comes, from another rank or from its own workers (a finished
// task, a stop, the workers done), which wake it with a message to their own rank. Every
// message has its own codec (messages.hpp).
// A rank asking while every task left waits for a stage still being computed is answered when
// that stage's tasks are ready. Every message carries the study's sequence number in the script
// and a fingerprint of its identity, so ranks whose scripts went different ways stop with an
// error instead of waiting for each other.
#include <cstdint>
#include <functional>

#include "study_state.hpp"

namespace hoplab::engine {

struct StudyTicket {
  std::uint64_t sequence = 0;     // the how-manieth distributed study of this process
  std::uint64_t fingerprint = 0;  // of the study's identity
};

// Rank 0: runs the local workers on `state` and serves the other ranks until every cell is
// done or the study stops, then sends each rank the result. `tick` as in compute_cells.
StudyResult lead_study(const Study& study, StudyState& state, int workers,
                       const StudyTicket& ticket, const std::function<void()>& tick);

// Any other rank: computes the cells rank 0 sends and returns the result rank 0 gathered.
StudyResult join_study(const Study& study, int workers, const StudyTicket& ticket);

}  // namespace hoplab::engine
