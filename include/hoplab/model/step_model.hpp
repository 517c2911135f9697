#pragma once
// The step interface: one apex-to-apex step of a hybrid hopping model (analytic flight ->
// touchdown reset -> stance -> lift-off -> flight to the next apex). The analysis (apex map,
// fixed points, stability, basins; analysis/return_map.hpp) and the dead-beat planner are written
// once against it, and SLIP, SLIPic and the simulated leg implement it.
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hoplab/core/parameter_table.hpp"
#include "hoplab/core/terrain.hpp"
#include "hoplab/core/trace.hpp"

namespace hoplab {

// Apex: top of the flight parabola (vy = 0); y is the absolute CoG height.
struct Apex {
  double x = 0.0;
  double y = 0.0;
  double vx = 0.0;
};

// x within +-kMaxPosition (core/units.hpp), y finite, vx >= 0 and finite; throws
// InputError("x" | "y" | "vx").
void check_apex(const Apex& apex);

// Physical outcomes of a step that did not reach the next apex. Never errors.
enum class Failure {
  none,
  fall,                  // CoG reached the ground during stance
  no_touchdown,          // the foot never met the terrain within the flight horizon
  no_liftoff,            // stance did not end within the stance horizon
  reversal,              // forward speed turned negative during stance
  apex_below_touchdown,  // the apex is too low for the leg to be placed at alpha
  no_apex,               // lift-off with downward velocity: there is no next apex
  diverged,              // a simulation went numerically unstable
  edge_contact,          // touchdown on a riser's face or within the foot radius of a step edge
  in_gap,                // touchdown inside a gap of the terrain, where no foothold is allowed
  beyond_reach,          // the stance rest length l0+ lies beyond the leg's reach (simulation)
  no_rest_length,        // no stance rest length stores loss + dE (rectified spring, simulation)
  torque_saturated,      // a joint torque demand beyond its motor (simulation, on_saturation fail)
  infeasible,            // the planner found no command for the hop (a run)
  command_error,         // the hop's command law failed (a run)
  interrupted,           // Ctrl-C stopped the run
};
// The name of a failure ("fall", the Lua `failure` field) and its standard reason text.
const char* failure_name(Failure failure);
const char* failure_text(Failure failure);

// What the controller sets for one step.
struct StepCommand {
  double alpha = 0.0;       // angle of attack from the vertical, + with the foot ahead (rad)
  std::optional<double> k;  // leg stiffness for this stance (N/m); the model's when unset
  double dE = 0.0;          // commanded energy change through pre-compression (J, SLIPic)
};

// alpha (rules::angle_of_attack), k (a stiffness when given), dE (finite)
template <>
const ParameterTable<StepCommand>& parameter_table<StepCommand>();
// The table's rules; throws InputError("alpha" | "k" | "dE").
void validate(const StepCommand& command);

// State of the CoG at an event, with the foot point.
struct EventState {
  double t = 0.0;  // time since the start apex (s)
  double x = 0.0, y = 0.0, vx = 0.0, vy = 0.0;
  double foot_x = 0.0, foot_y = 0.0;
};

struct StepResult {
  bool ok = false;
  Failure failure = Failure::none;
  std::string detail;                           // human-readable reason when !ok
  Apex apex;                                    // the next apex (valid when ok)
  double stance_time = 0.0, flight_time = 0.0;  // flight_time: both flight phases together
  EventState touchdown, liftoff;
  // Impact compensation (SLIPic): rest-length change, impact loss, stance rest length.
  double dl = 0.0, loss = 0.0, l0_stance = 0.0;
};

// Samples a step for trajectories: the model appends rows to `trace` every `dt` of time and
// exactly at each event, with its own columns (slip: t, x, y, vx, vy, phase, ...). Time in the
// rows is `t_offset` + time since the step's start apex.
struct StepRecorder {
  Trace* trace = nullptr;
  double dt = 1e-3;
  double t_offset = 0.0;
  bool include_start = true;  // false: the start apex row is already in the trace
};

// A model's workspace: what a step changes (integrator memory, a simulated world, the state a
// continuous map goes on from). Made by the model (StepModel::make_data), one per thread; a
// model itself is const parameters and may be shared by any number of threads.
class StepData {
 public:
  virtual ~StepData() = default;

  // This data as the workspace type D of the model stepping it; throws std::invalid_argument
  // for data made by another kind of model (a programming error, never bad user input).
  template <typename D>
  D& as(const char* model_name) {
    if (auto* data = dynamic_cast<D*>(this)) return *data;
    throw_foreign(model_name);
  }

 private:
  [[noreturn]] static void throw_foreign(const char* model_name);
};

class StepModel {
 public:
  virtual ~StepModel() = default;
  // A fresh workspace for this model's steps.
  virtual std::unique_ptr<StepData> make_data() const = 0;
  // One apex-to-apex step from `start` (vy = 0 there) in `data` (made by make_data of this
  // model or an equal one). Physical failures come back as !ok; bad input (alpha outside
  // (-pi/2, pi/2), ...) throws InputError.
  virtual StepResult step(StepData& data, const Apex& start, const StepCommand& command,
                          const Terrain& terrain, StepRecorder* recorder = nullptr) const = 0;

  virtual double mass() const = 0;              // kg (whole body)
  virtual double gravity() const = 0;           // m/s^2
  virtual double stiffness() const = 0;         // N/m, the default k of a step
  virtual double touchdown_length() const = 0;  // m, CoG-foot distance at touchdown (l0, l0-)
  virtual std::string name() const = 0;         // "slip", "slipic", ...
  // Column names a recorder's trace must have for this model.
  virtual std::vector<std::string> trajectory_columns() const = 0;
  virtual nlohmann::json parameters() const = 0;  // for CSV sidecars and leg:params()
  // False when two data of the model must not step on several threads at once (an ODE build
  // without thread support); studies then use one thread.
  virtual bool thread_safe() const { return true; }
};

}  // namespace hoplab
