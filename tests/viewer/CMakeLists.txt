# SPDX-License-Identifier: Apache-2.0
# The npm client of the viewer's Foxglove tests (foxglove_client.mjs): package.json and
# package-lock.json pin @foxglove/ws-protocol and ws. The test fixture
# Viewer.NpmClientIsInstalled installs them with `npm ci` into the build tree (node_modules is
# never in the source tree) before the viewer's system tests run: at test time, so that a build
# without network access still succeeds. Needs node and npm (deploy/bootstrap.sh) and the npm
# registry.
find_program(IGMPC_NODE node)
find_program(IGMPC_NPM npm)
if(NOT IGMPC_NODE OR NOT IGMPC_NPM)
  message(WARNING "igmpc: node or npm not found: the viewer's Foxglove client tests are left out "
                  "(Debian: nodejs npm)")
  return()
endif()
set(client_dir ${CMAKE_CURRENT_BINARY_DIR}/foxglove_client)
add_test(NAME Viewer.NpmClientIsInstalled
  COMMAND sh -c "mkdir -p '${client_dir}' && cp package.json package-lock.json foxglove_client.mjs '${client_dir}' && cd '${client_dir}' && '${IGMPC_NPM}' ci --no-audit --no-fund --loglevel=error"
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(Viewer.NpmClientIsInstalled PROPERTIES
  LABELS system TIMEOUT 300 FIXTURES_SETUP igmpc_viewer_npm_client RESOURCE_LOCK npm_foxglove_client)
set(IGMPC_VIEWER_FOXGLOVE_CLIENT ${client_dir}/foxglove_client.mjs PARENT_SCOPE)
set(IGMPC_NODE ${IGMPC_NODE} PARENT_SCOPE)
