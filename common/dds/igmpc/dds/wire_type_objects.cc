// SPDX-License-Identifier: Apache-2.0
#include "igmpc/dds/wire_type_objects.h"

#include <mutex>

#include "typeobject/igmpcTypeObject.h"

namespace igmpc::dds {

void registerWireTypeObjects() {
  static std::once_flag registered;
  std::call_once(registered, [] { registerigmpcTypes(); });
}

}  // namespace igmpc::dds
