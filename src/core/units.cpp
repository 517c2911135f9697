#include "hoplab/core/units.hpp"

#include <unordered_map>

namespace hoplab {

std::string unit_of_column(const std::string& name) {
  static const std::unordered_map<std::string, std::string> exact = {
      {"t", "s"},
      {"phase", ""},
      {"hop", ""},
      {"l", "m"},
      {"F_leg", "N"},
      {"dl", "m"},
      {"loss", "J"},
      {"alpha", "rad"},
      {"k", "N/m"},
      {"E", "J"},
      {"dE", "J"},
      {"slope", ""},
      {"stable", ""},
      {"stance_time", "s"},
      {"flight_time", "s"},
      {"l0_stance", "m"},
      {"knee_deflection", "rad"},
  };
  if (auto it = exact.find(name); it != exact.end()) return it->second;
  auto starts = [&](const char* prefix) { return name.rfind(prefix, 0) == 0; };
  auto ends = [&](const std::string& suffix) {
    return name.size() >= suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (starts("E_")) return "J";
  if (starts("tau_")) return "N m";
  if (starts("phi_")) return ends("_rate") ? "rad/s" : "rad";
  if (starts("F_") || ends("_fx") || ends("_fy")) return "N";
  if (name == "vx" || name == "vy" || ends("_vx") || ends("_vy")) return "m/s";
  if (name == "x" || name == "y" || ends("_x") || ends("_y") || starts("y_")) return "m";
  return "";
}

bool is_count_column(const std::string& name) {
  static const char* const counts[] = {"hop",  "phase",       "stable",       "n_fixed",
                                       "knee", "slipping",    "viable",       "in_kernel",
                                       "job",  "n_solutions", "edge_contact", "ok"};
  for (const char* count : counts)
    if (name == count) return true;
  return false;
}

}  // namespace hoplab
