# cmake -DBUILD_DIR=... -DCONSUMER_DIR=... -DWORK_DIR=... -DREADME=... -DSWEEP=...
#       -P consume_installed.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

# The README's library snippet, exactly as printed, becomes a program of the consumer:
# its #include lines first, the statements inside main.
file(READ "${README}" readme)
string(REGEX MATCH "## Using the library.*```cpp\n([^`]*)```" found "${readme}")
if(NOT found)
  message(FATAL_ERROR "no ```cpp block under '## Using the library' in ${README}")
endif()
set(code "${CMAKE_MATCH_1}")
string(REGEX MATCHALL "#include [^\n]*\n" includes "${code}")
string(REGEX REPLACE "#include [^\n]*\n" "" statements "${code}")
if(NOT includes OR NOT statements MATCHES "frictune::")
  message(FATAL_ERROR "the README's snippet has no #include or no frictune:: statement")
endif()
string(CONCAT snippet "// Generated from README.md by consume_installed.cmake.\n" ${includes}
       "\nint main() {\n${statements}  return 0;\n}\n")
file(WRITE "${WORK_DIR}/readme_snippet.cc" "${snippet}")

function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "command failed (${code}): ${ARGV}\n${out}\n${err}")
  endif()
  message("${out}")
endfunction()

run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
run(${CMAKE_COMMAND} -S "${CONSUMER_DIR}" -B "${WORK_DIR}/build"
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DREADME_SNIPPET=${WORK_DIR}/readme_snippet.cc)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/consumer")
# The snippet reads sweep.csv from where it runs.
configure_file("${SWEEP}" "${WORK_DIR}/sweep.csv" COPYONLY)
execute_process(COMMAND "${WORK_DIR}/build/readme_snippet" WORKING_DIRECTORY "${WORK_DIR}"
                RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the README's library snippet failed (${code}): ${err}")
endif()
message("readme snippet: built and ran")
