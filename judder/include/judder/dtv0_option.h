#pragma once
// The DTV0 given from outside the judder's parameters (--dtv of judder and synth, the case's
// DTV0 under `run`) against the Excitation entries it replaces.
#include "common/face_runout.h"
#include "common/parameter_handler.h"

#include <filesystem>
#include <string>

namespace judder {

/// `d`, the DTV0 given from outside the parameters, sets Excitation/DTV0 source, harmonics or
/// file. The parameters (prm, as the parameter file and --set gave them; `parameters` names
/// those) must not say otherwise: a DTV0 source other than its default and d's, DTV0 harmonics
/// other than their default and d's (with a source other than file), or another DTV0 file would
/// be dropped without a word. InputError naming the entry, its value, `given_by` (how d is named:
/// "--dtv 'x.csv'", "Inputs/DTV0 harmonics = '2:46:0'") and the remedy (`remedy_prefix` + " that
/// entry").
void require_dtv0_entries_agree(common::ParameterHandler& prm,
                                const common::Dtv0Input& d,
                                const std::string& given_by,
                                const std::string& parameters,
                                const std::string& remedy_prefix);

/// `--dtv file`: require_dtv0_entries_agree for the file (Excitation/DTV0 source = file, DTV0
/// file = file), named "--dtv 'file'".
void require_dtv_option_agrees(common::ParameterHandler& prm,
                               const std::string& file,
                               const std::string& parameters);

/// The same for the thermal table given from outside the parameters (`--dtvT`, the thermal
/// stage's dtvT.csv under `run`): Excitation/Thermal table must be empty or the same file.
void require_thermal_table_entry_agrees(common::ParameterHandler& prm,
                                        const std::filesystem::path& table,
                                        const std::string& given_by,
                                        const std::string& parameters,
                                        const std::string& remedy_prefix);

} // namespace judder
