#pragma once
// The report's section "What could produce the paper's with-T-M growth" (issue 13, item 4),
// drawn from the run's own numbers: the gap (the 2nd-order DTV_T the FE predicts against what the
// paper's with-T-M BPV needs with this run's gain), the thermoelastic-instability margin of the
// run's conditions (tei_margin.h) and, when the run made several coupling passes, the two-way
// gain. What is not computed for the run (the mechanism map of the parameters) is said so.
#include "pipeline/tei_margin.h"

#include <nlohmann/json.hpp>

#include <string>

namespace pipeline {

struct GrowthOutlook {
  std::string markdown; ///< the section's body (no heading)
  nlohmann::json json;  ///< the same figures for summary.json
};

/// `trace`: the report's trace_with_tm (fe_final_dtv_T_second_order_peak_to_peak_um,
/// dtv_T_needed_for_paper_bpv_um); `passes`: the run's coupling_passes table (array, may be
/// null or have one entry; each entry's final_dtv_T_second_order_peak_to_peak_um).
GrowthOutlook growth_outlook(const TeiMargin& tei,
                             const nlohmann::json& trace,
                             const nlohmann::json& passes);

} // namespace pipeline
