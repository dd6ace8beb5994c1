#include "gw/eval/partner_roles.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace gw::eval {

std::string partner_role_summary(const std::vector<FrameResult>& results) {
  using debug::AgentFrameRole;
  constexpr std::array<std::pair<AgentFrameRole, const char*>, 6> kWords{
      {{AgentFrameRole::Neighbour, "a neighbour"},
       {AgentFrameRole::Trimmed, "trimmed by K"},
       {AgentFrameRole::OutsideTau, "outside tau"},
       {AgentFrameRole::Excluded, "excluded"},
       {AgentFrameRole::NotNeighbour, "not a neighbour"},
       {AgentFrameRole::Absent, "not yet in the frame"}}};
  std::vector<std::string> methods;
  for (const FrameResult& r : results) {
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end())
      methods.push_back(r.method);
  }
  std::string out;
  for (const std::string& m : methods) {
    std::array<int, kWords.size()> count{};
    int colliding = 0;
    for (const FrameResult& r : results) {
      if (r.method != m || r.partner_id < 0) continue;
      ++colliding;
      for (std::size_t i = 0; i < kWords.size(); ++i) count[i] += r.partner_role == kWords[i].first;
    }
    int known = 0;
    for (int c : count) known += c;
    if (known == 0) continue;
    std::string line = m + ": " + std::to_string(colliding) + " colliding frames; the partner was";
    bool first = true;
    for (std::size_t i = 0; i < kWords.size(); ++i) {
      if (count[i] == 0) continue;
      line +=
          std::string(first ? " " : ", ") + kWords[i].second + " in " + std::to_string(count[i]);
      first = false;
    }
    if (known < colliding) line += ", unknown in " + std::to_string(colliding - known);
    out += "- " + line + "\n";  // a list item: one line per method in Markdown too
  }
  return out.empty() ? out : "What ECIG made of the agent each colliding plan hit first:\n" + out;
}

}  // namespace gw::eval
