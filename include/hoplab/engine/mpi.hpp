#pragma once
// MPI for studies that outgrow one machine. When hoplab is built with MPI (CMake HOPLAB_MPI,
// Debian's Open MPI) and started by an MPI launcher (mpirun, or srun --mpi=pmix), every rank
// runs the same script and the cell engine (engine/cell_engine.hpp) hands the cells of each
// study to the ranks. Started any other way, or built without MPI, the process is rank 0 of 1
// and nothing here calls MPI, so hoplab runs as usual.
//
// Messages are bytes on hoplab's own communicator (a duplicate of MPI_COMM_WORLD). MPI runs with
// MPI_THREAD_MULTIPLE: a rank's dispatcher thread blocks in wait() for the next message while
// its worker threads wake it with a message to the rank itself (wake()), so nothing polls.
// Open MPI's blocking calls spin on the CPU unless told to yield: a Session sets its
// mpi_yield_when_idle (OMPI_MCA_mpi_yield_when_idle=1, unless the environment says otherwise),
// so a rank that waits gives its core to the workers.
#include <string>

namespace hoplab::mpi {

// True when this executable was built with MPI.
bool built_with_mpi();
// True when an MPI launcher started this process: Open MPI's mpirun (OMPI_COMM_WORLD_SIZE), a
// PMIx launcher such as srun --mpi=pmix (PMIX_RANK) or a PMI-2 one (PMI_RANK).
bool started_by_launcher();

// Tag of the goodbye message a rank sends when its script ends (Session::end); the engine
// reports it as a rank that left without taking part in a study.
inline constexpr int kGoodbyeTag = 1;

// MPI for the lifetime of the process, initialised when built_with_mpi() and
// started_by_launcher(); otherwise it does nothing.
class Session {
 public:
  Session(int* argc, char*** argv);
  ~Session();  // end(0) unless end() was called
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Ends MPI with the process's exit status. 0: a goodbye to the other ranks (rank 0 to every
  // rank, every other rank to rank 0), then MPI_Finalize. Any other status: MPI_Abort with it,
  // so a rank that failed never leaves the others waiting for it in a study.
  void end(int status);

 private:
  bool initialised_ = false;
};

bool active();     // MPI is initialised (a Session started it)
int rank();        // this process's rank; 0 without MPI
int size();        // the number of ranks; 1 without MPI
int local_size();  // ranks on this machine (MPI_COMM_TYPE_SHARED); 1 without MPI

struct Message {
  int source = 0;
  int tag = 0;
  std::string bytes;
};

// Sends `bytes` to rank `destination` (blocking until the buffer can be reused).
void send(int destination, int tag, const std::string& bytes);
// Waits for the next message from any rank (this one included), however long it takes.
Message wait();
// Sends this rank a message of no bytes with `tag` and returns at once: another thread's wait()
// receives it. Safe from any thread.
void wake(int tag);
// Every rank gets rank 0's `bytes` (MPI_Bcast of the length, then of the bytes). Collective:
// every rank calls it, at the same point of the same study.
void broadcast(std::string& bytes);

}  // namespace hoplab::mpi
