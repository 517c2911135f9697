// Reference stance path: SUNDIALS CVODE (Adams-Moulton, Newton with a dense linear solver) with
// its root finding (CVodeRootInit) for the lift-off, fall and reversal events. The CVODE memory
// is the workspace of this object and is re-initialised for every stance.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <stdexcept>

#include "hoplab/slip/stance.hpp"
#include "stance_events.hpp"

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
    check(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
    y_ = N_VNew_Serial(4, context_);
    matrix_ = SUNDenseMatrix(4, 4, context_);
    solver_ = SUNLinSol_Dense(y_, matrix_, context_);
    memory_ = CVodeCreate(CV_ADAMS, context_);
    if (!y_ || !matrix_ || !solver_ || !memory_) throw std::runtime_error("CVODE: out of memory");
    N_VConst(0.0, y_);
    check(CVodeInit(memory_, cvode_rhs, 0.0, y_), "CVodeInit");
    check(CVodeSetLinearSolver(memory_, solver_, matrix_), "CVodeSetLinearSolver");
    check(CVodeRootInit(memory_, 3, cvode_roots), "CVodeRootInit");
    int directions[3] = {+1, -1, -1};  // lift-off rising; fall and reversal falling
    check(CVodeSetRootDirection(memory_, directions), "CVodeSetRootDirection");
    check(CVodeSetMaxNumSteps(memory_, 1000000), "CVodeSetMaxNumSteps");
    // Lift-off's l - l0 is zero at a SLIP touchdown (negative when SLIPic pre-compresses); the
    // direction filter handles it.
    check(CVodeSetNoInactiveRootWarn(memory_), "CVodeSetNoInactiveRootWarn");
  }
  ~CvodeStance() override {
    CVodeFree(&memory_);
    SUNLinSolFree(solver_);
    SUNMatDestroy(matrix_);
    N_VDestroy(y_);
    SUNContext_Free(&context_);
  }
  CvodeStance(const CvodeStance&) = delete;
  CvodeStance& operator=(const CvodeStance&) = delete;

  StanceOutcome integrate(const StanceProblem& p, const StanceSampling* sampling) override {
    for (StanceEnd e : stance_events::all)
      if (stance_events::at_start(e, p)) return {e, 0.0, p.start};

    problem_ = p;
    sunrealtype* y = N_VGetArrayPointer(y_);
    for (int i = 0; i < 4; ++i) y[i] = p.start[i];
    check(CVodeReInit(memory_, 0.0, y_), "CVodeReInit");
    check(CVodeSetUserData(memory_, &problem_), "CVodeSetUserData");
    check(CVodeSStolerances(memory_, p.rtol, p.atol), "CVodeSStolerances");
    check(CVodeSetStopTime(memory_, p.horizon), "CVodeSetStopTime");

    int sample_index = 0;
    StanceState s;
    while (true) {
      double t_out = sampling ? sampling->first + sample_index * sampling->dt : p.horizon;
      t_out = std::min(t_out, p.horizon);
      sunrealtype t = 0;
      int flag = CVode(memory_, t_out, y_, &t, CV_NORMAL);
      for (int i = 0; i < 4; ++i) s[i] = y[i];
      if (flag < 0 || !stance_events::finite(s)) return {StanceEnd::diverged, t, s};
      if (flag == CV_ROOT_RETURN) {
        int found[3] = {0, 0, 0};
        check(CVodeGetRootInfo(memory_, found), "CVodeGetRootInfo");
        for (int i = 0; i < 3; ++i)
          if (found[i]) return {stance_events::all[i], t, s};
      }
      if (t >= p.horizon) return {StanceEnd::horizon, t, s};
      sampling->emit(t, s);
      ++sample_index;
    }
  }

  std::unique_ptr<StanceIntegrator> clone() const override {
    return std::make_unique<CvodeStance>();
  }

 private:
  SUNContext context_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  void* memory_ = nullptr;
  StanceProblem problem_;
};

}  // namespace

std::unique_ptr<StanceIntegrator> make_cvode_stance() {
  return std::make_unique<CvodeStance>();
}

}  // namespace hoplab
