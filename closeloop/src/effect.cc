#include "closeloop/effect.h"

namespace closeloop {

bool Effect::is_active() const {
  for (const auto& p : parameters())
    if (p.value != p.neutral)
      return true;
  return false;
}

nlohmann::json Effect::to_json() const {
  nlohmann::json j;
  j["effect"] = name();
  j["active"] = is_active();
  nlohmann::json p = nlohmann::json::object();
  for (const auto& q : parameters())
    p[q.name] = {{"value", q.value},
                 {"unit", q.unit},
                 {"lower", q.lower},
                 {"upper", q.upper},
                 {"neutral", q.neutral}};
  j["parameters"] = p;
  j["affected_channels"] = affected_channels();
  return j;
}

} // namespace closeloop
