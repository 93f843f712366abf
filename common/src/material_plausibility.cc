#include "common/material_plausibility.h"

#include <cmath>
#include <cstdio>

namespace common {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A unit a value is often written in by mistake: value [that unit] * factor = value [the
// entry's unit].
struct Slip {
  double factor;
  const char* unit;
};

struct Band {
  const char* entry;
  const char* unit;         // the entry's unit as the parameter file writes it
  const char* value_prefix; // between the number and the unit ("x " for "12 x 1e-6/K")
  double low, high;
  const char* examples; // what the band is made of
  Slip below;           // a slip that makes the value too small (factor 0: none)
  Slip above;           // ... too large
};

// The bands (docs/fe_thermal.md, "Plausibility of material properties"). Each is wide enough for
// every material a brake's part is made of, and narrow enough that the unit slips a user makes
// (a factor of 100 to 1e6) fall outside it.
//
// Disc and backplate: grey cast iron, steel, aluminium (and Al-SiC composites), titanium and
// magnesium alloys, carbon-carbon and carbon-ceramic (C/SiC) discs.
//  - Density 1000-25000 kg/m^3: from Mg 1740, C/C 1800, C/SiC 2000-2450, Al 2700, Ti 4500,
//    cast iron 7200, steel 7850 up to W 19300. g/cm^3 (kg/dm^3, t/m^3) is the usual slip: 7.2
//    for 7200.
//  - Young's modulus 10-500 GPa: C/C 10-100, Mg 45, Al 70, cast iron 90-170, steel 210, W 400.
//    The entry is in GPa; a value in MPa (120000) or Pa is beyond the declared range (1e4).
//  - Specific heat 100-2000 J/(kg K): W 134, steel 480, cast iron 535, Al 900, Mg 1020, C/C
//    700-1400 hot. kJ/(kg K) (= J/(g K)) is the slip: 0.5 for 500 (below 1 refused already).
//  - Conductivity 5-500 W/(m K): Ti alloys 7, stainless steel 15, cast iron 40-60, Al 120-240,
//    C/C up to 200, Cu 400. W/(cm K) is the slip of handbooks in cgs: 0.52 for 52.
//  - Thermal expansion 0.5-50 x 1e-6/K: C/C 0.5-2, C/SiC 2-3, Ti 9, cast iron 11-13, steel 12,
//    Al 23, Mg 26. SI (1/K) is the slip the paper's Table 2 invites (NOTES erratum 11): 1.2e-5
//    for 12. (0, a body that does not expand, is outside too: no solid is, and it silently
//    removes the thermo-mechanical effect.)
// Lining: resin-bound organic (NAO), semi-metallic and sintered (Cu/Fe based) friction material.
//  - Density 1000-8000 kg/m^3: organic 1500-2500, semi-metallic 2500-4500, sintered up to
//    6500. The same g/cm^3 slip: 3.6 for 3600.
//  - Young's modulus 0.05-30 GPa: the compressive modulus of organic linings 0.1-1 GPa (the
//    paper 0.5, docs/fe_thermal-mechanism-map.md sweeps 0.15-5), sintered up to 10-20 GPa.
//    MPa is the slip (a lining's modulus is usually quoted in MPa): 500 for 0.5, inside the
//    declared range (1e4).
//  - Specific heat 300-2500 J/(kg K): sintered 400-600, organic 800-1500. kJ/(kg K): 1.034
//    for 1034, inside the declared range.
//  - Conductivity 0.1-50 W/(m K): organic 0.3-2, semi-metallic 2-10, sintered 10-40.
//    W/(cm K): 0.0206 for 2.06.
//  - Thermal expansion 0.5-50 x 1e-6/K: filled resin composites 10-40, sintered 10-20. 1/K:
//    2e-5 for 20.
const Band metal_bands[] = {
    {"Density",
     "kg/m^3",
     "",
     1000,
     25000,
     "cast iron 7200, steel 7850, aluminium 2700, titanium 4500, C/SiC 2000-2450",
     {1000, "g/cm^3"},
     {0, ""}},
    {"Young modulus",
     "GPa",
     "",
     10,
     500,
     "cast iron 90-170, steel 210, aluminium 70, C/C 10-100",
     {0, ""},
     {1e-3, "MPa"}},
    {"Specific heat",
     "J/(kg K)",
     "",
     100,
     2000,
     "cast iron 535, steel 480, aluminium 900",
     {1000, "kJ/(kg K)"},
     {0, ""}},
    {"Thermal conductivity",
     "W/(m K)",
     "",
     5,
     500,
     "cast iron 40-60, steel 15-50, aluminium 120-240, titanium 7",
     {100, "W/(cm K)"},
     {1e-3, "mW/(m K)"}},
    {"Thermal expansion",
     "1e-6/K",
     "x ",
     0.5,
     50,
     "cast iron and steel 11-13, aluminium 23, titanium 9, C/SiC 2-3",
     {1e6, "1/K"},
     {0, ""}},
};
const Band lining_bands[] = {
    {"Density",
     "kg/m^3",
     "",
     1000,
     8000,
     "organic 1500-2500, semi-metallic 2500-4500, sintered up to 6500",
     {1000, "g/cm^3"},
     {0, ""}},
    {"Young modulus",
     "GPa",
     "",
     0.05,
     30,
     "organic 0.1-1, sintered up to 10-20",
     {0, ""},
     {1e-3, "MPa"}},
    {"Specific heat",
     "J/(kg K)",
     "",
     300,
     2500,
     "organic 800-1500, sintered 400-600",
     {1000, "kJ/(kg K)"},
     {0, ""}},
    {"Thermal conductivity",
     "W/(m K)",
     "",
     0.1,
     50,
     "organic 0.3-2, semi-metallic 2-10, sintered 10-40",
     {100, "W/(cm K)"},
     {1e-3, "mW/(m K)"}},
    {"Thermal expansion",
     "1e-6/K",
     "x ",
     0.5,
     50,
     "resin-bound 10-40, sintered 10-20",
     {1e6, "1/K"},
     {0, ""}},
};

const char* material_name(BrakeMaterial m) {
  return m == BrakeMaterial::friction_lining ? "a brake pad's friction lining"
                                             : "a brake disc's or backplate's metal";
}

const char* const parts[] = {"Disc", "Lining", "Backplate"};

} // namespace

BrakeMaterial brake_material_of(const std::string& part) {
  return part == "Lining" ? BrakeMaterial::friction_lining : BrakeMaterial::disc_or_backplate_metal;
}

std::string material_plausibility_warning(const std::string& part,
                                          const std::string& entry,
                                          double value,
                                          const std::string& shown) {
  const BrakeMaterial material = brake_material_of(part);
  const Band* band = nullptr;
  for (const Band& b : material == BrakeMaterial::friction_lining ? lining_bands : metal_bands)
    if (entry == b.entry)
      band = &b;
  if (!band || !std::isfinite(value) || (value >= band->low && value <= band->high))
    return "";
  const std::string unit = std::string(band->value_prefix) + band->unit;
  std::string w = (shown.empty() ? "Materials/" + part + "/" + entry : shown) + " = " +
                  number(value) + " " + unit + " is outside the plausible band of " +
                  material_name(material) + ", " + number(band->low) + " to " + number(band->high) +
                  " " + unit + " (" + band->examples + ")";
  const Slip& slip = value < band->low ? band->below : band->above;
  const double corrected = value * slip.factor;
  if (slip.factor > 0 && corrected >= band->low && corrected <= band->high)
    w += ": is it in " + std::string(slip.unit) + "? (" + number(value) + " " + slip.unit + " = " +
         number(corrected) + " " + unit + "); if so, set " + number(corrected);
  return w + "; the value is used as given";
}

std::vector<std::string> material_plausibility_warnings(ParameterHandler& prm) {
  std::vector<std::string> warnings;
  if (!prm.has_subsection("Materials"))
    return warnings;
  prm.enter_subsection("Materials");
  for (const char* part : parts) {
    if (!prm.has_subsection(part))
      continue;
    prm.enter_subsection(part);
    for (const Band& b : metal_bands) // (the same entries in both tables)
      if (prm.has_entry(b.entry)) {
        const std::string w = material_plausibility_warning(part, b.entry, prm.get_double(b.entry));
        if (!w.empty())
          warnings.push_back(w);
      }
    prm.leave_subsection();
  }
  prm.leave_subsection();
  return warnings;
}

} // namespace common
