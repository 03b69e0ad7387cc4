# SPDX-License-Identifier: Apache-2.0
# The npm client of the viewer's Foxglove test (foxglove_client.mjs): package.json and
# package-lock.json pin @foxglove/ws-protocol and ws; `npm ci` installs them into the build tree
# (node_modules is never in the source tree). Needs node and npm (deploy/bootstrap.sh) and the
# npm registry at build time.
find_program(IGMPC_NODE node)
find_program(IGMPC_NPM npm)
if(NOT IGMPC_NODE OR NOT IGMPC_NPM)
  message(WARNING "igmpc: node or npm not found: the viewer's Foxglove client test is left out "
                  "(Debian: nodejs npm)")
  return()
endif()
set(client_dir ${CMAKE_CURRENT_BINARY_DIR}/foxglove_client)
add_custom_command(
  OUTPUT ${client_dir}/node_modules/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${client_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${CMAKE_CURRENT_SOURCE_DIR}/foxglove_client.mjs
          ${client_dir}
  COMMAND ${IGMPC_NPM} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${client_dir}
  DEPENDS package.json package-lock.json foxglove_client.mjs
  COMMENT "npm ci: the viewer's Foxglove test client (@foxglove/ws-protocol 0.8.0)")
add_custom_target(igmpc_viewer_foxglove_client ALL
                  DEPENDS ${client_dir}/node_modules/.package-lock.json)
set(IGMPC_VIEWER_FOXGLOVE_CLIENT ${client_dir}/foxglove_client.mjs PARENT_SCOPE)
set(IGMPC_NODE ${IGMPC_NODE} PARENT_SCOPE)
