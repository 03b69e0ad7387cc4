# ctest checks of the igmpc binary, run as
#   cmake -DIGMPC=<igmpc> -DMODE=<mode> [-DSCENARIO=..] [-DOUT=..] [-DEXPECTED=..] -P cli_test.cmake
# MODE run:     `igmpc run SCENARIO --steps 5 --out OUT` exits 0 and OUT/run.json parses as a
#               five-step geolocation record.
# MODE splam:   the same for a SPLAM scenario (3 steps, greedy).
# MODE refine: `--refine ipopt --steps 2 --horizon 2` tries the Ipopt refiner at both steps.
# MODE bad:     `igmpc run SCENARIO` exits 2 with exactly the line in EXPECTED (where "FILE" is
#               the scenario path) on stderr and nothing on stdout.
# MODE options: `--options 4` beyond a scenario's 3 options exits 2 with a one-line error.
# MODE help:    `igmpc run --help` exits 0 and names every flag.
# MODE input:   /dev/zero, a FIFO and a file over the size cap, as the scenario of `igmpc run`
#               and of a runtime binary (SIMULATOR), as its --qos file, and as the run record of
#               `igmpc report`: each exits 2 at once with one line saying what the path is.
# MODE seed:    out-of-range or malformed --seed values are refused (exit 2, one line) by
#               `igmpc run`, `igmpc experiment` and SIMULATOR; 2^64 - 1 is accepted, and "010"
#               is seed 10, not octal 8.
# MODE fleet:   SIMULATOR (as every runtime binary, which share the loader) refuses the corpus
#               files in BAD_DIR that the fleet could not carry or run, exit 2 with the same
#               message as `igmpc run`.
# MODE escape:  `igmpc report` on a binary file and `igmpc run` on a path holding a bidi
#               override print one line of printable ASCII naming what failed.
cmake_minimum_required(VERSION 3.25)

function(fail message)
  message(FATAL_ERROR "${message}")
endfunction()

function(json_length out json)
  string(JSON length ERROR_VARIABLE error LENGTH "${json}" ${ARGN})
  if(error)
    fail("run.json: ${ARGN}: ${error}")
  endif()
  set(${out} ${length} PARENT_SCOPE)
endfunction()

function(json_get out json)
  string(JSON value ERROR_VARIABLE error GET "${json}" ${ARGN})
  if(error)
    fail("run.json: ${ARGN}: ${error}")
  endif()
  set(${out} "${value}" PARENT_SCOPE)
endfunction()

function(expect_equal what actual expected)
  if(NOT "${actual}" STREQUAL "${expected}")
    fail("${what}: expected '${expected}', got '${actual}'")
  endif()
endfunction()

if(MODE STREQUAL "run" OR MODE STREQUAL "splam")
  file(REMOVE_RECURSE "${OUT}")
  if(MODE STREQUAL "run")
    set(flags --steps 5)
    set(steps 5)
  else()
    set(flags --steps 3 --strategy greedy)
    set(steps 3)
  endif()
  execute_process(COMMAND "${IGMPC}" run "${SCENARIO}" ${flags} --out "${OUT}"
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect_equal("exit code (stderr: ${err})" "${code}" "0")
  if(NOT EXISTS "${OUT}/run.json")
    fail("${OUT}/run.json was not written")
  endif()
  if(NOT out MATCHES "run record +${OUT}/run.json")
    fail("the summary does not name run.json: ${out}")
  endif()
  file(READ "${OUT}/run.json" json)
  json_get(version "${json}" version)
  expect_equal("version" "${version}" "3")
  json_get(steps_written "${json}" steps)
  expect_equal("steps" "${steps_written}" "${steps}")
  json_length(planned "${json}" planning_seconds)
  expect_equal("planning_seconds entries" "${planned}" "${steps}")
  foreach(field deadline_seconds deadline_met deadline_overrun_seconds)
    json_length(deadline_entries "${json}" ${field})
    expect_equal("${field} entries" "${deadline_entries}" "${steps}")
  endforeach()
  json_length(objective_values "${json}" objective_values)
  math(EXPR expected_values "${steps} + 1")
  expect_equal("objective_values entries" "${objective_values}" "${expected_values}")
  json_get(mission "${json}" mission)
  json_get(pose_size "${json}" robots 0 pose_size)
  json_length(poses "${json}" robots 0 poses)
  math(EXPR expected_poses "(${steps} + 1) * ${pose_size}")
  expect_equal("robots[0].poses numbers" "${poses}" "${expected_poses}")
  if(MODE STREQUAL "run")
    expect_equal("mission" "${mission}" "geolocation")
    expect_equal("pose_size" "${pose_size}" "5")
    json_length(robots "${json}" robots)
    expect_equal("robots" "${robots}" "2")
  else()
    expect_equal("mission" "${mission}" "splam")
    expect_equal("pose_size" "${pose_size}" "3")
    json_get(strategy "${json}" strategy)
    expect_equal("strategy" "${strategy}" "greedy")
  endif()
elseif(MODE STREQUAL "refine")
  file(REMOVE_RECURSE "${OUT}")
  execute_process(COMMAND "${IGMPC}" run "${SCENARIO}" --refine ipopt --steps 2 --horizon 2
                          --out "${OUT}"
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect_equal("exit code (stderr: ${err})" "${code}" "0")
  file(READ "${OUT}/run.json" json)
  json_get(tried "${json}" refinements_tried)
  expect_equal("refinements_tried" "${tried}" "2")
  if(NOT out MATCHES "refinements +2 tried")
    fail("the summary does not report the refinements: ${out}")
  endif()
elseif(MODE STREQUAL "bad")
  execute_process(COMMAND "${IGMPC}" run "${SCENARIO}"
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect_equal("exit code" "${code}" "2")
  expect_equal("stdout" "${out}" "")
  file(READ "${EXPECTED}" expected)
  string(STRIP "${expected}" expected)
  get_filename_component(name "${SCENARIO}" NAME)
  # The .expected files name the scenario by its file name; the binary was given a full path.
  string(REPLACE "${name}" "${SCENARIO}" expected "${expected}")
  expect_equal("stderr" "${err}" "${expected}\n")
elseif(MODE STREQUAL "options")
  execute_process(COMMAND "${IGMPC}" run "${SCENARIO}" --options 4 --steps 1 --out /nonexistent/x
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect_equal("exit code" "${code}" "2")
  expect_equal("stderr" "${err}"
               "${SCENARIO}: --options: must be in [1, 3] (the options of geolocation.robots[0]), got 4\n")
elseif(MODE STREQUAL "help")
  execute_process(COMMAND "${IGMPC}" run --help
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect_equal("exit code" "${code}" "0")
  foreach(flag --strategy --horizon --options --refine --steps --seed --out --log-level)
    string(FIND "${out}" "${flag}" at)
    if(at EQUAL -1)
      fail("--help does not document ${flag}:\n${out}")
    endif()
  endforeach()
elseif(MODE STREQUAL "input")
  file(REMOVE_RECURSE "${OUT}")
  file(MAKE_DIRECTORY "${OUT}")
  execute_process(COMMAND mkfifo "${OUT}/fifo" RESULT_VARIABLE made)
  expect_equal("mkfifo" "${made}" "0")
  execute_process(COMMAND truncate -s 5000000 "${OUT}/huge.textproto" RESULT_VARIABLE made)
  expect_equal("truncate" "${made}" "0")
  # Each case: the subcommand and its path, then the line expected on stderr.
  set(case_0 run /dev/zero)
  set(expected_0 "/dev/zero: not a regular file (a character device); a scenario is read from a regular file only")
  set(case_1 run "${OUT}/fifo")
  set(expected_1 "${OUT}/fifo: not a regular file (a FIFO); a scenario is read from a regular file only")
  set(case_2 run "${OUT}/huge.textproto")
  set(expected_2 "${OUT}/huge.textproto: larger than the 4194304 bytes a scenario may have (5000000 bytes)")
  set(case_3 report /dev/zero)
  set(expected_3 "/dev/zero: not a regular file (a character device); a run record is read from a regular file only")
  set(case_4 report "${OUT}/fifo")
  set(expected_4 "${OUT}/fifo: not a regular file (a FIFO); a run record is read from a regular file only")
  foreach(i RANGE 4)
    execute_process(COMMAND "${IGMPC}" ${case_${i}} TIMEOUT 5
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    expect_equal("igmpc ${case_${i}}: exit code (stderr: ${err})" "${code}" "2")
    expect_equal("igmpc ${case_${i}}: stderr" "${err}" "${expected_${i}}\n")
  endforeach()
  foreach(scenario_and_qos "/dev/zero;${SCENARIO}" "${OUT}/fifo;${SCENARIO}"
                           "${SCENARIO};${OUT}/fifo")
    list(GET scenario_and_qos 0 scenario)
    list(GET scenario_and_qos 1 qos)
    set(qos_flag)
    if(NOT qos STREQUAL SCENARIO)
      set(qos_flag --qos "${qos}")
    endif()
    execute_process(COMMAND "${SIMULATOR}" "${scenario}" ${qos_flag} --list-robots TIMEOUT 5
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(code EQUAL 0)
      fail("igmpc-simulator ${scenario} ${qos_flag}: exit 0")
    endif()
    if(NOT err MATCHES "not a regular file \\((a FIFO|a character device)\\)")
      fail("igmpc-simulator ${scenario} ${qos_flag}: stderr does not say what the file is: ${err}")
    endif()
  endforeach()
elseif(MODE STREQUAL "seed")
  foreach(seed -1 18446744073709551616 12345678901234567890123 0x10 1e3 " 7")
    execute_process(COMMAND "${IGMPC}" run "${SCENARIO}" --seed "${seed}" --steps 1
                            --out "${OUT}/refused"
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    expect_equal("--seed '${seed}': exit code" "${code}" "2")
    if(NOT err MATCHES "^--seed: must be a whole number in \\[0, 18446744073709551615\\], got ")
      fail("--seed '${seed}': stderr: ${err}")
    endif()
    # The runtime binaries exit with CLI11's code for a usage error.
    execute_process(COMMAND "${SIMULATOR}" "${SCENARIO}" --seed "${seed}" --list-robots
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(code EQUAL 0 OR NOT err MATCHES "^--seed: must be a whole number in ")
      fail("igmpc-simulator --seed '${seed}': exit ${code}, stderr: ${err}")
    endif()
  endforeach()
  execute_process(COMMAND "${IGMPC}" experiment table2 --seed 18446744073709551615 --trials 2
                          --out "${OUT}/experiment"
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect_equal("experiment --seed 2^64-1 --trials 2: exit code" "${code}" "2")
  expect_equal("experiment --seed 2^64-1 --trials 2: stderr" "${err}"
               "igmpc experiment table2: --seed 18446744073709551615 with --trials 2: the last trial's seed would exceed 2^64 - 1\n")
  foreach(seed_and_written "18446744073709551615;18446744073709551615" "010;10")
    list(GET seed_and_written 0 seed)
    list(GET seed_and_written 1 written)
    file(REMOVE_RECURSE "${OUT}/run")
    execute_process(COMMAND "${IGMPC}" run "${SCENARIO}" --seed "${seed}" --steps 1
                            --out "${OUT}/run"
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    expect_equal("--seed ${seed}: exit code (stderr: ${err})" "${code}" "0")
    file(READ "${OUT}/run/run.json" json)
    json_get(seed_read "${json}" seed)
    expect_equal("--seed ${seed}: run.json seed" "${seed_read}" "${written}")
  endforeach()
elseif(MODE STREQUAL "fleet")
  foreach(name name_too_long too_many_targets arc_samples_too_many camera_stddev_underflows
               turn_rate_overflows)
    file(READ "${BAD_DIR}/${name}.expected" expected)
    string(STRIP "${expected}" expected)
    string(REPLACE "${name}.textproto" "${BAD_DIR}/${name}.textproto" expected "${expected}")
    execute_process(COMMAND "${SIMULATOR}" "${BAD_DIR}/${name}.textproto" --list-robots
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    expect_equal("igmpc-simulator ${name}: exit code (stderr: ${err})" "${code}" "2")
    string(FIND "${err}" "${expected}" at)
    if(at EQUAL -1)
      fail("igmpc-simulator ${name}: stderr lacks '${expected}': ${err}")
    endif()
  endforeach()
elseif(MODE STREQUAL "escape")
  file(REMOVE_RECURSE "${OUT}")
  file(MAKE_DIRECTORY "${OUT}")
  # Every byte value once, newlines and escape sequences included.
  set(bytes)
  foreach(code RANGE 1 255)
    string(ASCII ${code} byte)
    string(APPEND bytes "${byte}")
  endforeach()
  string(ASCII 27 escape)
  file(WRITE "${OUT}/binary.json" "${escape}[31m${bytes}")
  string(ASCII 226 128 174 bidi)  # U+202E RIGHT-TO-LEFT OVERRIDE in UTF-8
  set(case_0 report "${OUT}/binary.json")
  set(case_1 run "${OUT}/${bidi}txt.textproto")
  foreach(i RANGE 1)
    set(command ${case_${i}})
    execute_process(COMMAND "${IGMPC}" ${command}
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    expect_equal("igmpc ${command}: exit code" "${code}" "2")
    string(LENGTH "${err}" length)
    math(EXPR body "${length} - 1")
    string(SUBSTRING "${err}" 0 ${body} line)
    string(SUBSTRING "${err}" ${body} 1 end)
    expect_equal("igmpc ${command}: stderr ends" "${end}" "\n")
    if(NOT line MATCHES "^[ -~]+$")
      fail("igmpc ${command}: stderr is not one line of printable ASCII: ${err}")
    endif()
  endforeach()
  if(NOT line STREQUAL "${OUT}/\\u202etxt.textproto: cannot open: No such file or directory")
    fail("the bidi override is not shown as \\u202e: ${line}")
  endif()
else()
  fail("unknown MODE '${MODE}'")
endif()
