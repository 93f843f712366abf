#include "judder/judder_command.h"

#include "common/errors.h"

namespace judder {

int judder_command(const std::vector<std::string>&) {
  throw common::InputError("'brake-judder judder' is not available yet in this build");
}

} // namespace judder
