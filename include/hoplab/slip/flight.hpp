#pragma once
// Closed-form flight phases: apex -> touchdown with the leg held at alpha, and lift-off -> next
// apex. Ballistic motion under gravity (0, -g).
#include "hoplab/core/terrain.hpp"
#include "hoplab/model/step_model.hpp"

namespace hoplab {

struct TouchdownOutcome {
  Failure failure = Failure::none;  // apex_below_touchdown or no_touchdown when not none
  EventState state;                 // CoG and foot at touchdown, t since the apex
};

// The foot, at CoG + l0 (sin alpha, -cos alpha), falls with the CoG until it first meets the
// terrain (Terrain::first_contact) within `horizon` seconds.
TouchdownOutcome flight_to_touchdown(const Apex& apex, double alpha, double l0, double g,
                                     const Terrain& terrain, double horizon);

struct ApexOutcome {
  Failure failure = Failure::none;  // no_apex when the lift-off velocity points down
  Apex apex;
  double rise_time = 0.0;  // s from lift-off to the apex
};

ApexOutcome flight_to_apex(const EventState& liftoff, double g);

}  // namespace hoplab
