#pragma once
// The --dtv option of judder and synth against the Excitation entries it replaces.
#include "common/parameter_handler.h"

#include <string>

namespace judder {

/// `--dtv file` makes the DTV0 the file's: Excitation/DTV0 source = file, DTV0 file = file. The
/// parameters (prm, as the parameter file and --set gave them; `parameters` names those) must
/// not say otherwise: DTV0 source = none, DTV0 harmonics other than its default (with a source
/// other than file), or another DTV0 file would be dropped without a word. InputError naming the
/// entry, its value, the file and where the parameters came from.
void require_dtv_option_agrees(common::ParameterHandler& prm,
                               const std::string& file,
                               const std::string& parameters);

} // namespace judder
