#include "fe_thermal/thermal_command.h"

#include "common/errors.h"

namespace fe_thermal {

int thermal_command(const std::vector<std::string>&) {
  throw common::InputError("'brake-judder thermal' is not available yet in this build");
}

} // namespace fe_thermal
