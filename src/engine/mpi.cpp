#include "hoplab/engine/mpi.hpp"

#include <cstdlib>
#include <stdexcept>

#if HOPLAB_WITH_MPI
#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <vector>
#endif

namespace hoplab::mpi {

bool started_by_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

#if HOPLAB_WITH_MPI

namespace {

MPI_Comm world = MPI_COMM_NULL;  // hoplab's duplicate of MPI_COMM_WORLD
int world_rank = 0, world_size = 1, machine_size = 1;
// The ranks whose goodbye has arrived (wherever it was received: a study reads them too).
std::vector<bool> said_goodbye;

void check(int code, const char* call) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + call + " failed");
}

// Waits for a goodbye from each of `ranks` (in any order), dropping anything else still queued.
void await_goodbyes(const std::vector<bool>& ranks) {
  auto waiting = [&] {
    for (std::size_t r = 0; r < ranks.size(); ++r)
      if (ranks[r] && !said_goodbye[r]) return true;
    return false;
  };
  while (waiting()) wait();
}

void check_size(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(INT32_MAX))
    throw std::runtime_error("MPI: a message of " + std::to_string(bytes) +
                             " bytes is larger than MPI's int count");
}

}  // namespace

bool built_with_mpi() {
  return true;
}

Session::Session(int* argc, char*** argv) {
  if (!started_by_launcher()) return;
  // Open MPI spins in a blocking call unless it may yield; the user's own setting wins.
  ::setenv("OMPI_MCA_mpi_yield_when_idle", "1", 0);
  int provided = 0;
  check(MPI_Init_thread(argc, argv, MPI_THREAD_MULTIPLE, &provided), "MPI_Init_thread");
  initialised_ = true;
  if (provided < MPI_THREAD_MULTIPLE)
    throw std::runtime_error("MPI: the library gives no MPI_THREAD_MULTIPLE support");
  check(MPI_Comm_dup(MPI_COMM_WORLD, &world), "MPI_Comm_dup");
  MPI_Comm_rank(world, &world_rank);
  MPI_Comm_size(world, &world_size);
  said_goodbye.assign(static_cast<std::size_t>(world_size), false);
  MPI_Comm machine;
  check(MPI_Comm_split_type(world, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &machine),
        "MPI_Comm_split_type");
  MPI_Comm_size(machine, &machine_size);
  MPI_Comm_free(&machine);
}

Session::~Session() {
  if (initialised_) end(0);
}

void Session::end(int status) {
  if (!initialised_) return;
  initialised_ = false;
  if (status != 0 && world_size > 1) MPI_Abort(world, status);
  if (world_size > 1) {
    std::vector<bool> from(static_cast<std::size_t>(world_size), false);
    if (world_rank == 0) {
      for (int r = 1; r < world_size; ++r) send(r, kGoodbyeTag, "");
      std::fill(from.begin() + 1, from.end(), true);
    } else {
      send(0, kGoodbyeTag, "");
      from[0] = true;
    }
    await_goodbyes(from);
  }
  MPI_Comm_free(&world);
  world = MPI_COMM_NULL;
  MPI_Finalize();
}

bool active() {
  return world != MPI_COMM_NULL;
}
int rank() {
  return world_rank;
}
int size() {
  return world_size;
}
int local_size() {
  return machine_size;
}

void send(int destination, int tag, const std::string& bytes) {
  check_size(bytes.size());
  check(MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, destination, tag, world),
        "MPI_Send");
}

Message wait() {
  MPI_Message handle;
  MPI_Status status;
  check(MPI_Mprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, world, &handle, &status), "MPI_Mprobe");
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  Message message;
  message.source = status.MPI_SOURCE;
  message.tag = status.MPI_TAG;
  message.bytes.resize(static_cast<std::size_t>(count));
  check(MPI_Mrecv(message.bytes.data(), count, MPI_BYTE, &handle, MPI_STATUS_IGNORE), "MPI_Mrecv");
  if (message.tag == kGoodbyeTag) said_goodbye.at(static_cast<std::size_t>(message.source)) = true;
  return message;
}

void wake(int tag) {
  static const char nothing = 0;
  MPI_Request request;
  check(MPI_Isend(&nothing, 0, MPI_BYTE, world_rank, tag, world, &request), "MPI_Isend");
  check(MPI_Request_free(&request), "MPI_Request_free");
}

void broadcast(std::string& bytes) {
  check_size(bytes.size());
  std::uint64_t length = bytes.size();
  check(MPI_Bcast(&length, 1, MPI_UINT64_T, 0, world), "MPI_Bcast");
  check_size(length);
  bytes.resize(length);
  check(MPI_Bcast(bytes.data(), static_cast<int>(length), MPI_BYTE, 0, world), "MPI_Bcast");
}

#else  // built without MPI: one process, rank 0 of 1

bool built_with_mpi() {
  return false;
}
Session::Session(int*, char***) {}
Session::~Session() = default;
void Session::end(int) {}
bool active() {
  return false;
}
int rank() {
  return 0;
}
int size() {
  return 1;
}
int local_size() {
  return 1;
}
void send(int, int, const std::string&) {
  throw std::logic_error("hoplab: MPI send in a build without MPI");
}
Message wait() {
  throw std::logic_error("hoplab: MPI wait in a build without MPI");
}
void wake(int) {
  throw std::logic_error("hoplab: MPI wake in a build without MPI");
}
void broadcast(std::string&) {
  throw std::logic_error("hoplab: MPI broadcast in a build without MPI");
}

#endif

}  // namespace hoplab::mpi
