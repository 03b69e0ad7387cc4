# SPDX-License-Identifier: Apache-2.0
if(IGMPC_BUILD_COMMAND)
  add_subdirectory(cli)
endif()
if(IGMPC_BUILD_RUNTIME)
  add_subdirectory(coordinator)
endif()
