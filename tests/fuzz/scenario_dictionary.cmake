# SPDX-License-Identifier: Apache-2.0
# cmake -DPROTO=scenario.proto -DOUT=scenario.dict -P scenario_dictionary.cmake
# Writes a libFuzzer dictionary for scenario text: every field name of the schema (so the fuzzer
# need not guess them byte by byte) and the tokens of Protobuf text format and of its numbers.
file(READ "${PROTO}" proto)
# Comments name fields too ("fixed_roll_deg: 20"): drop them so only declarations count.
string(REGEX REPLACE "//[^\n]*" "" proto "${proto}")
string(REGEX MATCHALL "[A-Za-z_][A-Za-z0-9_]*[ \t]*=[ \t]*[0-9]+" declarations "${proto}")
set(names "")
foreach(declaration IN LISTS declarations)
  string(REGEX MATCH "^[A-Za-z_][A-Za-z0-9_]*" name "${declaration}")
  list(APPEND names "${name}")
endforeach()
list(REMOVE_DUPLICATES names)
list(SORT names)
set(text "# Generated from ${PROTO} by tests/fuzz/scenario_dictionary.cmake.\n")
foreach(name IN LISTS names)
  string(APPEND text "\"${name}\"\n")
endforeach()
foreach(token "{" "}" "[" "]" ":" "," "#" "\\\"" "-" "nan" "inf" "-inf" "1e308" "1e-308"
              "2147483648" "-2147483649" "18446744073709551616" "0x" "true" "false")
  string(APPEND text "\"${token}\"\n")
endforeach()
file(WRITE "${OUT}" "${text}")
