# Examples: one executable per file. Add a line to the list below for a new example.
set(storesep_examples
  torque_free_drift   # report 003 B.3: drift of |L| with every native integrator
)
foreach(example IN LISTS storesep_examples)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE storesep::compiled storesep_warnings)
endforeach()

# ---------------------------------------------------------------------------
# Case files: the runner, the policy comparison and the dt study. The compiled integrator x
# controller pairs are the library's (storesep/io/case_file/registry.hpp, src/registry_*.cpp).
# ---------------------------------------------------------------------------
# A program that runs case files: links the compiled library (the registry is in it); knows
# where the plot scripts are.
function(storesep_case_program target source)
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE storesep::compiled storesep_warnings)
  target_compile_definitions(${target} PRIVATE
    STORESEP_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot.sh"
    STORESEP_PLOTS_DIR="${PROJECT_SOURCE_DIR}/examples/plots")
endfunction()
storesep_case_program(storesep_run      run_case.cpp)          # runs one case file
storesep_case_program(storesep_compare  compare_policies.cpp)  # every integrator x controller
storesep_case_program(storesep_dt_study dt_study.cpp)          # reports 000 and 003 dt study
storesep_case_program(storesep_compare_aero compare_aero_models.cpp)  # aero models on one release
target_compile_definitions(storesep_compare_aero PRIVATE
  STORESEP_CASES_DIR="${PROJECT_SOURCE_DIR}/examples/cases")
