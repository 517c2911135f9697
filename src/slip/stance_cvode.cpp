// Reference stance path: SUNDIALS CVODE (Adams-Moulton, Newton with a dense linear solver) with
// its root finding (CVodeRootInit) for the lift-off, fall and reversal events. The CVODE memory
// is the workspace of this object and is re-initialised for every stance.
#include <cmath>
#include <stdexcept>

#include "hoplab/slip/stance.hpp"
#include "stance_events.hpp"
#include "sundials_handles.hpp"

namespace hoplab {
namespace {

int cvode_rhs(sunrealtype, N_Vector y, N_Vector ydot, void* user_data) {
  const auto& p = *static_cast<const StanceProblem*>(user_data);
  StanceState s, ds;
  const sunrealtype* in = N_VGetArrayPointer(y);
  for (int i = 0; i < 4; ++i) s[i] = in[i];
  stance_rhs(p, s, ds);
  sunrealtype* out = N_VGetArrayPointer(ydot);
  for (int i = 0; i < 4; ++i) out[i] = ds[i];
  return 0;
}

int cvode_roots(sunrealtype, N_Vector y, sunrealtype* gout, void* user_data) {
  const auto& p = *static_cast<const StanceProblem*>(user_data);
  StanceState s;
  const sunrealtype* in = N_VGetArrayPointer(y);
  for (int i = 0; i < 4; ++i) s[i] = in[i];
  for (int i = 0; i < 3; ++i) gout[i] = stance_events::value(stance_events::all[i], p, s);
  return 0;
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("CVODE: ") + what + " failed");
}

class CvodeStance final : public StanceIntegrator {
 public:
  CvodeStance() {
    SUNContext context = nullptr;
    check(SUNContext_Create(nullptr, &context), "SUNContext_Create");
    context_.reset(context);
    y_.reset(N_VNew_Serial(4, context));
    matrix_.reset(SUNDenseMatrix(4, 4, context));
    if (!y_ || !matrix_) throw std::runtime_error("CVODE: out of memory");
    solver_.reset(SUNLinSol_Dense(y_.get(), matrix_.get(), context));
    memory_.reset(CVodeCreate(CV_ADAMS, context));
    if (!solver_ || !memory_) throw std::runtime_error("CVODE: out of memory");
    void* memory = memory_.get();
    N_VConst(0.0, y_.get());
    check(CVodeInit(memory, cvode_rhs, 0.0, y_.get()), "CVodeInit");
    check(CVodeSetLinearSolver(memory, solver_.get(), matrix_.get()), "CVodeSetLinearSolver");
    check(CVodeRootInit(memory, 3, cvode_roots), "CVodeRootInit");
    int directions[3] = {+1, -1, -1};  // lift-off rising; fall and reversal falling
    check(CVodeSetRootDirection(memory, directions), "CVodeSetRootDirection");
    check(CVodeSetMaxNumSteps(memory, 1000000), "CVodeSetMaxNumSteps");
    // Lift-off's l - l0 is zero at a SLIP touchdown (negative when SLIPic pre-compresses); the
    // direction filter handles it.
    check(CVodeSetNoInactiveRootWarn(memory), "CVodeSetNoInactiveRootWarn");
  }
  CvodeStance(const CvodeStance&) = delete;
  CvodeStance& operator=(const CvodeStance&) = delete;

  StanceOutcome integrate(const StanceProblem& p, const StanceSampling* sampling) override {
    for (StanceEnd e : stance_events::all)
      if (stance_events::at_start(e, p)) return {e, 0.0, p.start};

    problem_ = p;
    void* memory = memory_.get();
    sunrealtype* y = N_VGetArrayPointer(y_.get());
    for (int i = 0; i < 4; ++i) y[i] = p.start[i];
    check(CVodeReInit(memory, 0.0, y_.get()), "CVodeReInit");
    check(CVodeSetUserData(memory, &problem_), "CVodeSetUserData");
    check(CVodeSStolerances(memory, p.rtol, p.atol), "CVodeSStolerances");
    check(CVodeSetStopTime(memory, p.horizon), "CVodeSetStopTime");

    int sample_index = 0;
    StanceState s;
    while (true) {
      double t_out = sampling ? sampling->first + sample_index * sampling->dt : p.horizon;
      t_out = std::min(t_out, p.horizon);
      sunrealtype t = 0;
      int flag = CVode(memory, t_out, y_.get(), &t, CV_NORMAL);
      for (int i = 0; i < 4; ++i) s[i] = y[i];
      if (flag < 0 || !stance_events::finite(s)) return {StanceEnd::diverged, t, s};
      if (flag == CV_ROOT_RETURN) {
        int found[3] = {0, 0, 0};
        check(CVodeGetRootInfo(memory, found), "CVodeGetRootInfo");
        for (int i = 0; i < 3; ++i)
          if (found[i]) return {stance_events::all[i], t, s};
      }
      if (t >= p.horizon) return {StanceEnd::horizon, t, s};
      sampling->emit(t, s);
      ++sample_index;
    }
  }

 private:
  // Declared in the order of creation, so they are freed in reverse (the context last).
  sundials::Context context_;
  sundials::Vector y_;
  sundials::Matrix matrix_;
  sundials::Solver solver_;
  sundials::CvodeMemory memory_;
  StanceProblem problem_;
};

}  // namespace

std::unique_ptr<StanceIntegrator> make_cvode_stance() {
  return std::make_unique<CvodeStance>();
}

}  // namespace hoplab
