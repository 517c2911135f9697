#include "hoplab/engine/study_identity.hpp"

namespace hoplab {
namespace {

constexpr const char* kUnverified = "unverified";

// A JSON pointer's token: "~" as "~0", "/" as "~1".
std::string escaped(const std::string& key) {
  std::string out;
  for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}

void collect_unverified(const nlohmann::json& node, const std::string& where,
                        std::vector<std::string>& out) {
  if (node.is_object() && node.size() == 1 && node.contains(kUnverified) &&
      node[kUnverified].is_string()) {
    out.push_back(where + ": " + node[kUnverified].get<std::string>());
    return;
  }
  if (node.is_object())
    for (const auto& [key, value] : node.items())
      collect_unverified(value, where + "/" + escaped(key), out);
  else if (node.is_array())
    for (std::size_t i = 0; i < node.size(); ++i)
      collect_unverified(node[i], where + "/" + std::to_string(i), out);
}

}  // namespace

nlohmann::json unverified(const std::string& why) {
  return {{kUnverified, why}};
}

std::vector<std::string> unverified_parts(const nlohmann::json& identity) {
  std::vector<std::string> out;
  collect_unverified(identity, "", out);
  return out;
}

}  // namespace hoplab
