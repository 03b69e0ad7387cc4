# SPDX-License-Identifier: Apache-2.0
# Run at every build (cmake -P, from cmake/igmpc_version.cmake): writes OUTPUT from TEMPLATE with
# the git commit of SOURCE_DIR and whether its tracked files differ from it. configure_file
# leaves OUTPUT untouched when nothing changed, so the binaries relink only after a commit or an
# edit. Outside a git checkout (a source tarball) the commit and the tree are "unknown".
set(IGMPC_GIT_COMMIT unknown)
set(IGMPC_GIT_TREE unknown)
find_program(GIT_EXECUTABLE git)
if(GIT_EXECUTABLE)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} rev-parse --verify HEAD
                  OUTPUT_VARIABLE commit RESULT_VARIABLE failed ERROR_QUIET
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT failed)
    set(IGMPC_GIT_COMMIT ${commit})
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} status --porcelain
                            --untracked-files=no
                    OUTPUT_VARIABLE status RESULT_VARIABLE failed ERROR_QUIET)
    if(NOT failed)
      if(status STREQUAL "")
        set(IGMPC_GIT_TREE clean)
      else()
        set(IGMPC_GIT_TREE dirty)
      endif()
    endif()
  endif()
endif()
set(IGMPC_VERSION ${VERSION})
set(IGMPC_BUILD_TYPE ${BUILD_TYPE})
if(IGMPC_BUILD_TYPE STREQUAL "")
  set(IGMPC_BUILD_TYPE none)
endif()
configure_file(${TEMPLATE} ${OUTPUT} @ONLY)
