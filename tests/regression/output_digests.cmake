# Runs one shipped scenario with the cartpole binary and compares the SHA-256 of its
# telemetry.csv and metrics.json with the digests recorded in tests/golden/output_digests.txt.
# The restructurings of the code base must not change a single byte of what a run writes; a
# deliberate change of the outputs re-records the digests (RECORD=1) in the same commit.
# Arguments: -DCARTPOLE=<binary> -DSCENARIO=<name> -DOUT=<dir> -DDIGESTS=<file> [-DRECORD=1]
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CARTPOLE} run scenarios/${SCENARIO}.yaml --out ${OUT} --quiet
  RESULT_VARIABLE code OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT code EQUAL 0 AND NOT code EQUAL 3)
  message(FATAL_ERROR "cartpole run scenarios/${SCENARIO}.yaml exited ${code}:\n${output}")
endif()
set(mismatches "")
if(NOT RECORD)
  file(STRINGS ${DIGESTS} recorded REGEX "^${SCENARIO}/")
endif()
foreach(name telemetry.csv metrics.json)
  file(SHA256 ${OUT}/${name} actual)
  set(line "${SCENARIO}/${name} ${actual}")
  if(RECORD)
    list(APPEND new_lines "${line}")
  else()
    list(FIND recorded "${line}" found)
    if(found EQUAL -1)
      string(APPEND mismatches "  ${SCENARIO}/${name}: got ${actual}\n")
    endif()
  endif()
endforeach()
if(RECORD)
  list(JOIN new_lines "\n" text)
  file(APPEND ${DIGESTS} "${text}\n")
elseif(mismatches)
  string(REPLACE ";" "\n  " expected "${recorded}")
  message(FATAL_ERROR "outputs of scenarios/${SCENARIO}.yaml differ from the recorded digests:\n${mismatches}"
    "recorded (tests/golden/output_digests.txt):\n  ${expected}")
endif()
