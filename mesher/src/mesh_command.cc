#include "mesher/mesh_command.h"

#include "common/errors.h"

namespace mesher {

int mesh_command(const std::vector<std::string>&) {
  throw common::InputError("'brake-judder mesh' is not available yet in this build");
}

} // namespace mesher
