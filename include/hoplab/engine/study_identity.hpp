#pragma once
// What a study's results depend on, as JSON for its checkpoint (engine/checkpoint.hpp): a
// checkpoint written for another study is refused instead of mixed in. A part that hoplab
// cannot compare (a C function it does not know, a userdata that is no hoplab object) is marked
// unverified(why): a journal of such a study resumes only when the caller trusts it. The
// identities of models and terrains are analysis/model_identity.hpp's.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hoplab {

// The mark of a part that cannot be compared: {"unverified": why}.
nlohmann::json unverified(const std::string& why);
// Every marked part of `identity`, as "/json/pointer: why", in document order.
std::vector<std::string> unverified_parts(const nlohmann::json& identity);

}  // namespace hoplab
