#include "closeloop/effect_library.h"

#include "closeloop/caliper_mount_resonance.h"
#include "closeloop/convection_error.h"
#include "closeloop/disc_radiation.h"
#include "closeloop/friction_fade.h"
#include "closeloop/heat_share_error.h"
#include "closeloop/hub_runout.h"
#include "closeloop/pad_stiffness_pressure.h"
#include "closeloop/scalar_effect.h"
#include "closeloop/temperature_dependent_properties.h"
#include "closeloop/thermo_mechanical_dtv.h"
#include "closeloop/torque_transducer_lag.h"
#include "closeloop/transducer_gain_offset.h"
#include "common/errors.h"
#include "common/text.h"

#include <cstdio>

namespace closeloop {

const std::vector<EffectEntry>& effect_library() {
  static const std::vector<EffectEntry> list = {
      {"a",
       "thermo_mechanical_dtv",
       "Thermo-mechanical DTV",
       {"Amplitude"},
       ThermoMechanicalDtv::declare_parameters,
       [](common::ParameterHandler& prm, const judder::JudderRunParameters&) {
         return std::make_shared<ThermoMechanicalDtv>(ThermoMechanicalDtv::from_parameters(prm));
       }},
      {"b",
       "disc_radiation",
       "Disc radiation",
       {"Emissivity"},
       DiscRadiation::declare_parameters,
       [](common::ParameterHandler& prm, const judder::JudderRunParameters&) {
         return std::make_shared<DiscRadiation>(DiscRadiation::from_parameters(prm));
       }},
      {"c",
       "friction_fade",
       "Friction fade",
       {"Coefficient"},
       FrictionFade::declare_parameters,
       [](common::ParameterHandler& prm, const judder::JudderRunParameters&) {
         return std::make_shared<FrictionFade>(FrictionFade::from_parameters(prm));
       }},
      {"d",
       "convection_error",
       "Convection error",
       {"Scale"},
       ConvectionError::declare_parameters,
       [](common::ParameterHandler& prm, const judder::JudderRunParameters&) {
         return std::make_shared<ConvectionError>(ConvectionError::from_parameters(prm));
       }},
      {"e",
       "heat_share_error",
       "Heat share error",
       {"Scale"},
       HeatShareError::declare_parameters,
       [](common::ParameterHandler& prm, const judder::JudderRunParameters&) {
         return std::make_shared<HeatShareError>(HeatShareError::from_parameters(prm));
       }},
      {"f",
       "temperature_dependent_properties",
       "Temperature dependent properties",
       {"Conductivity slope", "Specific heat slope"},
       TemperatureDependentProperties::declare_parameters,
       [](common::ParameterHandler& prm, const judder::JudderRunParameters&) {
         return std::make_shared<TemperatureDependentProperties>(
             TemperatureDependentProperties::from_parameters(prm));
       }},
      {"g",
       "caliper_mount_resonance",
       "Caliper mount",
       {"Compliance", "Frequency", "Damping ratio"},
       CaliperMountResonance::declare_parameters,
       [](common::ParameterHandler& prm, const judder::JudderRunParameters& j) {
         return std::make_shared<CaliperMountResonance>(
             CaliperMountResonance::from_parameters(prm, j.brake.effective_radius_m()));
       }},
      {"h",
       "hub_runout",
       "Hub run-out",
       {"Amplitude", "Phase"},
       HubRunout::declare_parameters,
       [](common::ParameterHandler& prm, const judder::JudderRunParameters& j) {
         return std::make_shared<HubRunout>(HubRunout::from_parameters(prm, j.model_parameters()));
       }},
      {"i",
       "pad_stiffness_pressure",
       "Pad stiffness pressure",
       {"Sensitivity"},
       PadStiffnessPressure::declare_parameters,
       [](common::ParameterHandler& prm, const judder::JudderRunParameters&) {
         return std::make_shared<PadStiffnessPressure>(PadStiffnessPressure::from_parameters(prm));
       }},
      {"j",
       "transducer_gain_offset",
       "Transducer gain offset",
       {"Pressure gain", "Pressure offset", "Torque gain", "Torque offset"},
       TransducerGainOffset::declare_parameters,
       [](common::ParameterHandler& prm, const judder::JudderRunParameters&) {
         return std::make_shared<TransducerGainOffset>(TransducerGainOffset::from_parameters(prm));
       }},
      // Test effects outside the library (synth only).
      {"t1",
       "torque_transducer_lag",
       "Torque transducer lag",
       {"Lag"},
       TorqueTransducerLag::declare_parameters,
       [](common::ParameterHandler& prm, const judder::JudderRunParameters&) {
         return std::make_shared<TorqueTransducerLag>(TorqueTransducerLag::from_parameters(prm));
       },
       false},
      {"t2",
       "thermo_mechanical_dtv_order3",
       "Third-order DTV growth",
       {"Amplitude"},
       [](common::ParameterHandler& prm) {
         declare_effect_entry(prm, "Third-order DTV growth", "Amplitude", "0", -150, 150,
                              "[um] 3rd-order DTV_T amplitude at the end of the stop, growing "
                              "like effect (a) in phase with DTV0's 3rd order (a test effect "
                              "outside the close-loop's library); 0 = none");
       },
       [](common::ParameterHandler& prm, const judder::JudderRunParameters&) {
         return std::make_shared<ThermoMechanicalDtv>(
             get_effect_entry(prm, "Third-order DTV growth", "Amplitude"), 3);
       },
       false},
  };
  return list;
}

void declare_effect_parameters(common::ParameterHandler& prm) {
  for (const auto& e : effect_library())
    e.declare(prm);
}

const EffectEntry* find_effect_entry(const std::string& key) {
  for (const auto& e : effect_library())
    if (e.letter == key || e.name == key)
      return &e;
  return nullptr;
}

std::vector<std::shared_ptr<Effect>> make_effects(common::ParameterHandler& prm,
                                                  const judder::JudderRunParameters& judder,
                                                  const std::vector<std::string>& selection,
                                                  bool include_test_effects) {
  std::vector<const EffectEntry*> chosen;
  for (const auto& key : selection) {
    const EffectEntry* e = find_effect_entry(key);
    if (!e) {
      std::string known;
      for (const auto& x : effect_library())
        known += (known.empty() ? "" : ", ") + x.letter + " (" + x.name + ")";
      throw common::InputError("unknown effect " + common::shown_value(key) +
                               "; known effects: " + known);
    }
    if (!e->candidate && !include_test_effects)
      throw common::InputError("effect '" + key + "' (" + e->name +
                               ") is a test effect of the synth, not a close-loop candidate");
    if (std::find(chosen.begin(), chosen.end(), e) == chosen.end())
      chosen.push_back(e);
  }
  std::vector<std::shared_ptr<Effect>> out;
  for (const auto& e : effect_library())
    if ((selection.empty() && (e.candidate || include_test_effects)) ||
        std::find(chosen.begin(), chosen.end(), &e) != chosen.end())
      out.push_back(e.make(prm, judder));
  return out;
}

std::string effects_as_prm(const std::vector<std::shared_ptr<Effect>>& effects) {
  std::string s = "subsection Effects\n";
  char buf[160];
  for (const auto& e : effects) {
    const EffectEntry* entry = find_effect_entry(e->name());
    if (!entry)
      continue;
    s += "  subsection " + entry->subsection + "\n";
    const auto p = e->parameters();
    for (std::size_t i = 0; i < p.size() && i < entry->entries.size(); ++i) {
      std::snprintf(buf, sizeof buf, "    set %s = %.10g\n", entry->entries[i].c_str(), p[i].value);
      s += buf;
    }
    s += "  end\n";
  }
  s += "end\n";
  return s;
}

} // namespace closeloop
