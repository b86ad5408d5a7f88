# Control of scripts/check_layers.sh: a copy of include/ where core/frames.hpp includes the
# simulator must make the check fail and name that include.
file(REMOVE_RECURSE ${WORK_DIR})
file(COPY ${SOURCE_DIR}/include DESTINATION ${WORK_DIR})
file(COPY ${SOURCE_DIR}/scripts/check_layers.sh DESTINATION ${WORK_DIR}/scripts)
file(APPEND ${WORK_DIR}/include/storesep/core/frames.hpp "#include \"storesep/simulator.hpp\"\n")
execute_process(COMMAND ${WORK_DIR}/scripts/check_layers.sh ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(rc EQUAL 0)
  message(FATAL_ERROR "check_layers.sh passed a header that includes a layer above its own")
endif()
