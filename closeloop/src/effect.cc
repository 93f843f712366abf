#include "closeloop/effect.h"

namespace closeloop {

std::string to_string(EffectStage s) {
  switch (s) {
  case EffectStage::judder_inputs:
    return "judder inputs";
  case EffectStage::thermal_inputs:
    return "thermal inputs";
  case EffectStage::temperature_feedback:
    return "temperature feedback";
  case EffectStage::true_signals:
    return "true signals";
  case EffectStage::measurement:
    return "measurement";
  }
  return "?";
}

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
  j["stage"] = to_string(stage());
  nlohmann::json p = nlohmann::json::object();
  for (const auto& q : parameters())
    p[q.name] = {{"value", q.value},     {"unit", q.unit},
                 {"lower", q.lower},     {"upper", q.upper},
                 {"neutral", q.neutral}, {"plausible", {q.plausible_lo(), q.plausible_hi()}}};
  j["parameters"] = p;
  j["affected_channels"] = affected_channels();
  return j;
}

} // namespace closeloop
